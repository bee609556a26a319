# replan paraphrase suite, round 4: cleaning a tray with a sponge (all 130 cases; the source).
# Written on 2026-12-16, after rounds 1, 2 and 3 had been used up, by a helper who had not read the
# interpreter (src/replan/refine/) nor its tests and did not run it (or any backend) on these
# requests. New sentences, not rewordings of rounds 1, 2 or 3.
# split_cleaning.py splits this file into dev/cleaning.yaml and heldout/cleaning.yaml: each category's
# 10 cases shuffled with one random.Random(20261219) (categories in the order of
# replan.eval.paraphrase.Category), the first 5 of each to dev. Edit this file, then rerun the script.
# Start plans (replan examples):
#   cleaning-user-study  TP1 top-left corner, above, turning 0 (2 s); TP2 top-left corner, above, turning 45
#                        (1.5 s); TP3 top-right corner, above, turning -45; TP4 left-edge mid point, above,
#                        turning 45; TP5 right-edge mid point, above, turning 90 (2 s each); stiffness medium
#   cleaning-vision      TP1 right-edge mid point, above (2 s); TP2 bottom-left corner, above (2.2 s);
#                        TP3 center, below (1.6 s); TP4 left-edge mid point, above (1.6 s);
#                        TP5 top-edge mid point, below (1.8 s); all turning 0; stiffness medium
task: cleaning
half: dev   # required by the loader; this source file is NOT a half (it holds the held-out cases too): run dev/ or heldout/, never this file
seed: 20261219
round: 4
cases:
# ---------------------------------------------------------------- typos
- id: clean-r4-typos-01
  category: typos
  start: cleaning-user-study
  text: stifness shoud be hihg not medum
  expect:
    checks:
    - {stiffness: high}
    - unchanged_except: []
  note: dropped and swapped letters; stiffness medium becomes high, no pose changes
- id: clean-r4-typos-02
  category: typos
  start: cleaning-vision
  text: exchnage steps 4 nd 5
  expect:
    checks:
    - count: {eq: 5}
    - ips:
        eq: [right-edge mid point, bottom-left corner, center, top-edge mid point, left-edge mid point]
    - tp: {at: 4, same_as_start: true, start_at: 5}
    - tp: {at: 5, same_as_start: true, start_at: 4}
  note: steps 4 (left-edge mid point) and 5 (top-edge mid point, below) trade places, each as it was
- id: clean-r4-typos-03
  category: typos
  start: cleaning-user-study
  text: scrap the secnod step pls
  expect:
    checks:
    - count: {eq: 4}
    - ips:
        eq: [top-left corner, top-right corner, left-edge mid point, right-edge mid point]
    - tp: {at: 1, same_as_start: true}
    - tp: {at: 2, same_as_start: true, start_at: 3}
    - tp: {at: 4, same_as_start: true, start_at: 5}
  note: '''scrap'' = remove; step 2 (the second top-left corner pose) goes; the others stay as they were'
- id: clean-r4-typos-04
  category: typos
  start: cleaning-vision
  text: make evry step tuoch the tray
  expect:
    checks:
    - tps: {from: 1, to: -1, vertical: touching}
    - ips:
        eq: [right-edge mid point, bottom-left corner, center, left-edge mid point, top-edge mid point]
  note: every one of the five steps ends touching (steps 3 and 5 come up from below, 1, 2 and 4 come down); same points
- id: clean-r4-typos-05
  category: typos
  start: cleaning-user-study
  text: stpe 3 shoudl be turnign 0 degreees
  expect:
    checks:
    - tp: {at: 3, ip: top-right corner, axis: turning, angle: 0}
    - unchanged_except: [3]
  note: step 3 turns -45; it becomes turning 0 at the same corner
- id: clean-r4-typos-06
  category: typos
  start: cleaning-vision
  text: step one takes to long, make it 1 secnd
  expect:
    checks:
    - duration: {at: 1, seconds: 1.0}
    - unchanged_except: [1]
  note: step 1 takes 2 s; 'to long' is 'too long'; it becomes 1 s
- id: clean-r4-typos-07
  category: typos
  start: cleaning-user-study
  text: add a stop at teh bottom middel of the tray at the end, touchnig
  expect:
    checks:
    - count: {eq: 6}
    - ips:
        eq: [top-left corner, top-left corner, top-right corner, left-edge mid point, right-edge mid point,
             bottom-edge mid point]
    - tp: {at: -1, ip: bottom-edge mid point, vertical: touching}
  note: autocorrect 'stop' for 'step'; the middle of the bottom edge is the bottom-edge mid point; a new last step there, in contact
- id: clean-r4-typos-08
  category: typos
  start: cleaning-vision
  text: pls make the sponge softr, its to stif
  expect:
    checks:
    - {stiffness: low}
    - unchanged_except: []
  note: softer than medium is low; no pose changes
- id: clean-r4-typos-09
  category: typos
  start: cleaning-user-study
  text: step 5 shuold go to the botom rigth coner not the right edge
  expect:
    checks:
    - tp: {at: 5, ip: bottom-right corner}
    - unchanged_except: [5]
  note: step 5 (right-edge mid point) moves to the bottom-right corner; nothing else is asked
- id: clean-r4-typos-10
  category: typos
  start: cleaning-vision
  text: make the hole thing go faster its way to sloooow
  expect:
    checks:
    - duration: {than_start: less}
    - ips:
        eq: [right-edge mid point, bottom-left corner, center, left-edge mid point, top-edge mid point]
  note: '''hole'' = whole; the whole motion (9.2 s) takes less time, same points'
# ---------------------------------------------------------------- speech
- id: clean-r4-speech-01
  category: speech
  start: cleaning-user-study
  text: uh so the the last one the right edge one can you like put it down on the tray so it actually touches yeah
  expect:
    checks:
    - tp: {at: 5, ip: right-edge mid point, vertical: touching}
    - unchanged_except: [5]
  note: the last step is the right-edge mid point (above); it comes down to touch
- id: clean-r4-speech-02
  category: speech
  start: cleaning-vision
  text: okay um take out the step in the middle of the tray the center one you know
  expect:
    checks:
    - count: {eq: 4}
    - ips:
        eq: [right-edge mid point, bottom-left corner, left-edge mid point, top-edge mid point]
    - tp: {at: 3, same_as_start: true, start_at: 4}
    - tp: {at: 4, same_as_start: true, start_at: 5}
  note: step 3 (center) is removed; the others stay
- id: clean-r4-speech-03
  category: speech
  start: cleaning-user-study
  text: make it um make it stiffer no wait softer i mean softer
  expect:
    checks:
    - {stiffness: low}
    - unchanged_except: []
  note: the speaker corrects 'stiffer' to 'softer'; softer than medium is low
- id: clean-r4-speech-04
  category: speech
  start: cleaning-vision
  text: step for should take like three seconds
  expect:
    may: [ask]
    checks:
    - duration: {at: 4, seconds: 3.0}
    - unchanged_except: [4]
  note: '''step for'' is the recogniser''s spelling of ''step four'' (1.6 s); it takes 3 s; asking which step is fine'
- id: clean-r4-speech-05
  category: speech
  start: cleaning-user-study
  text: so yeah after step three add uh the center and make it touch
  expect:
    checks:
    - count: {eq: 6}
    - ips:
        eq: [top-left corner, top-left corner, top-right corner, center, left-edge mid point, right-edge mid point]
    - tp: {at: 4, ip: center, vertical: touching}
  note: a new step 4 at the center, touching, between the top-right corner and the left-edge mid point
- id: clean-r4-speech-06
  category: speech
  start: cleaning-vision
  text: the first step is uh too slow like way too slow speed it up
  expect:
    checks:
    - duration: {at: 1, than_start: less}
    - unchanged_except: [1]
  note: step 1 (2 s) takes less time; nothing else changes
- id: clean-r4-speech-07
  category: speech
  start: cleaning-user-study
  text: turn step two uh to ninety degrees no sorry minus ninety
  expect:
    checks:
    - tp: {at: 2, ip: top-left corner, axis: turning, angle: -90}
    - unchanged_except: [2]
  note: the self-correction wins; step 2 (turning 45) becomes turning -90
- id: clean-r4-speech-08
  category: speech
  start: cleaning-vision
  text: like put step two on the bottom right corner instead of the left one
  expect:
    checks:
    - tp: {at: 2, ip: bottom-right corner}
    - unchanged_except: [2]
  note: step 2 is at the bottom-left corner; it moves to the bottom-right corner
- id: clean-r4-speech-09
  category: speech
  start: cleaning-user-study
  text: can you um make all of them touch the tray except the first one
  expect:
    checks:
    - tps: {from: 2, to: -1, vertical: touching}
    - unchanged_except: [2, 3, 4, 5]
    - tp: {at: 1, same_as_start: true}
  note: steps 2-5 come down to touch at their points; step 1 (the approach) stays above
- id: clean-r4-speech-10
  category: speech
  start: cleaning-vision
  text: uh the step where it goes under the top edge yeah that one bring it up so its above the tray
  expect:
    checks:
    - tp: {at: 5, ip: top-edge mid point, vertical: above}
    - unchanged_except: [5]
  note: step 5 is the top-edge mid point, below; it becomes above, as asked
# ---------------------------------------------------------------- number_words
- id: clean-r4-number-words-01
  category: number_words
  start: cleaning-vision
  text: step five ought to run for two and a half seconds
  expect:
    checks:
    - duration: {at: 5, seconds: 2.5}
    - unchanged_except: [5]
  note: step 5 (1.8 s) takes 2.5 s
- id: clean-r4-number-words-02
  category: number_words
  start: cleaning-user-study
  text: set the turning of step three to thirty degrees
  expect:
    checks:
    - tp: {at: 3, ip: top-right corner, axis: turning, angle: 30}
    - unchanged_except: [3]
  note: step 3 turns -45; it becomes turning 30
- id: clean-r4-number-words-03
  category: number_words
  start: cleaning-vision
  text: I want step two done in one point five seconds
  expect:
    checks:
    - duration: {at: 2, seconds: 1.5}
    - unchanged_except: [2]
  note: step 2 (2.2 s) takes 1.5 s
- id: clean-r4-number-words-04
  category: number_words
  start: cleaning-user-study
  text: I only want the first three steps, lose four and five
  expect:
    checks:
    - count: {eq: 3}
    - ips:
        eq: [top-left corner, top-left corner, top-right corner]
    - tp: {at: 1, same_as_start: true}
    - tp: {at: 2, same_as_start: true}
    - tp: {at: 3, same_as_start: true}
  note: steps 4 and 5 (the two edge steps) go; the first three stay as they were
- id: clean-r4-number-words-05
  category: number_words
  start: cleaning-vision
  text: the fourth step belongs at the bottom right corner, shift it there
  expect:
    checks:
    - tp: {at: 4, ip: bottom-right corner}
    - unchanged_except: [4]
  note: step 4 (left-edge mid point) moves to the bottom-right corner
- id: clean-r4-number-words-06
  category: number_words
  start: cleaning-user-study
  text: give every single step three seconds
  expect:
    checks:
    - duration: {at: 1, seconds: 3.0}
    - duration: {at: 2, seconds: 3.0}
    - duration: {at: 3, seconds: 3.0}
    - duration: {at: 4, seconds: 3.0}
    - duration: {at: 5, seconds: 3.0}
    - ips:
        eq: [top-left corner, top-left corner, top-right corner, left-edge mid point, right-edge mid point]
  note: each of the five steps takes 3 s (now 2, 1.5, 2, 2, 2 s); same points
- id: clean-r4-number-words-07
  category: number_words
  start: cleaning-vision
  text: first and third step, exchange them
  expect:
    checks:
    - count: {eq: 5}
    - ips:
        eq: [center, bottom-left corner, right-edge mid point, left-edge mid point, top-edge mid point]
    - tp: {at: 1, same_as_start: true, start_at: 3}
    - tp: {at: 3, same_as_start: true, start_at: 1}
    - tp: {at: 2, same_as_start: true}
  note: step 1 (right-edge mid point) and step 3 (center, below) trade places, each as it was
- id: clean-r4-number-words-08
  category: number_words
  start: cleaning-user-study
  text: rotate step one to minus sixty
  expect:
    checks:
    - tp: {at: 1, ip: top-left corner, axis: turning, angle: -60}
    - unchanged_except: [1]
  note: step 1 turns 0; it becomes turning -60
- id: clean-r4-number-words-09
  category: number_words
  start: cleaning-vision
  text: half a second for step five, that's all it needs
  expect:
    checks:
    - duration: {at: 5, seconds: 0.5}
    - unchanged_except: [5]
  note: step 5 (1.8 s) takes 0.5 s
- id: clean-r4-number-words-10
  category: number_words
  start: cleaning-user-study
  text: add a sixth step at the bottom left corner touching the tray
  expect:
    checks:
    - count: {eq: 6}
    - ips:
        eq: [top-left corner, top-left corner, top-right corner, left-edge mid point, right-edge mid point,
             bottom-left corner]
    - tp: {at: 6, ip: bottom-left corner, vertical: touching}
  note: the plan has five steps; a sixth, at the bottom-left corner in contact, comes after them
# ---------------------------------------------------------------- negation
- id: clean-r4-negation-01
  category: negation
  start: cleaning-vision
  text: don't leave the centre step below the tray
  expect:
    checks:
    - tp: {at: 3, ip: center}
    - unchanged_except: [3]
    one_of:
    - - tp: {at: 3, vertical: touching}
    - - tp: {at: 3, vertical: above}
  note: step 3 (center) is below the tray; touching or above both answer 'not below'; step 5 (also below) is not mentioned
- id: clean-r4-negation-02
  category: negation
  start: cleaning-user-study
  text: I don't want any rotation on step four
  expect:
    checks:
    - tp: {at: 4, ip: left-edge mid point, axis: turning, angle: 0}
    - unchanged_except: [4]
  note: step 4 turns 45; no rotation is turning 0
- id: clean-r4-negation-03
  category: negation
  start: cleaning-vision
  text: leave the first step alone, don't touch it, but step 2 should be on the tray
  expect:
    checks:
    - tp: {at: 2, ip: bottom-left corner, vertical: touching}
    - unchanged_except: [2]
  note: '''don''t touch it'' is about editing step 1, which stays; step 2 (bottom-left corner, above) comes down to touch'
- id: clean-r4-negation-04
  category: negation
  start: cleaning-user-study
  text: it's not supposed to be that stiff
  expect:
    checks:
    - {stiffness: low}
    - unchanged_except: []
  note: less stiff than medium is low; no pose changes
- id: clean-r4-negation-05
  category: negation
  start: cleaning-vision
  text: step 4 must not hover, it has to sit on the tray
  expect:
    checks:
    - tp: {at: 4, ip: left-edge mid point, vertical: touching}
    - unchanged_except: [4]
  note: step 4 (left-edge mid point, above) comes down to touch
- id: clean-r4-negation-06
  category: negation
  start: cleaning-user-study
  text: I'd rather it never visits the top right corner
  expect:
    may: [ask]
    checks:
    - ips:
        excludes: [top-right corner]
    one_of:
    - - count: {eq: 4}
      - ips:
          eq: [top-left corner, top-left corner, left-edge mid point, right-edge mid point]
    - - unchanged_except: [3]
  note: step 3 is the only top-right corner pose; removing it, or moving it elsewhere, both answer; asking where to go instead is fine
- id: clean-r4-negation-07
  category: negation
  start: cleaning-vision
  text: I don't need that right edge step at the beginning, drop it
  expect:
    checks:
    - count: {eq: 4}
    - ips:
        eq: [bottom-left corner, center, left-edge mid point, top-edge mid point]
    - tp: {at: 1, same_as_start: true, start_at: 2}
    - tp: {at: 4, same_as_start: true, start_at: 5}
  note: step 1 (right-edge mid point) goes; steps 2-5 stay as they were
- id: clean-r4-negation-08
  category: negation
  start: cleaning-user-study
  text: don't speed it up, I want step 3 slower
  expect:
    checks:
    - duration: {at: 3, than_start: greater}
    - unchanged_except: [3]
  note: step 3 (2 s) takes more time; nothing gets faster
- id: clean-r4-negation-09
  category: negation
  start: cleaning-vision
  text: not the left edge, the right edge, step 4 belongs at the right edge
  expect:
    checks:
    - tp: {at: 4, ip: right-edge mid point}
    - unchanged_except: [4]
  note: step 4 (left-edge mid point) moves to the right-edge mid point; its height stays a free choice
- id: clean-r4-negation-10
  category: negation
  start: cleaning-user-study
  text: I don't want the sponge to rotate on any of the steps
  expect:
    checks:
    - tps: {from: 1, to: -1, axis: turning, angle: 0}
    - ips:
        eq: [top-left corner, top-left corner, top-right corner, left-edge mid point, right-edge mid point]
  note: steps 2-5 turn 45, -45, 45, 90; all become turning 0 (step 1 already is); same points
# ---------------------------------------------------------------- relative
- id: clean-r4-relative-01
  category: relative
  start: cleaning-user-study
  text: the step right after the first one should go slower
  expect:
    checks:
    - duration: {at: 2, than_start: greater}
    - unchanged_except: [2]
  note: the step after step 1 is step 2 (1.5 s); it takes more time
- id: clean-r4-relative-02
  category: relative
  start: cleaning-vision
  text: 'second-to-last step: make it sit on the tray'
  expect:
    checks:
    - tp: {at: 4, ip: left-edge mid point, vertical: touching}
    - unchanged_except: [4]
  note: the second-to-last step is step 4 (left-edge mid point, above); it touches
- id: clean-r4-relative-03
  category: relative
  start: cleaning-user-study
  before: [move step 4 to the bottom-left corner]
  text: now make it touch there
  expect:
    checks:
    - tp: {at: 4, ip: bottom-left corner, vertical: touching}
    - unchanged_except: [4]
  note: '''it'' is step 4, just moved to the bottom-left corner; it touches there'
- id: clean-r4-relative-04
  category: relative
  start: cleaning-vision
  text: give the second step the same time as the first
  expect:
    checks:
    - duration: {at: 2, seconds: 2.0}
    - unchanged_except: [2]
  note: step 1 takes 2 s; step 2 (2.2 s) takes 2 s too
- id: clean-r4-relative-05
  category: relative
  start: cleaning-user-study
  text: of the two top-left corner steps, make the later one touch
  expect:
    checks:
    - tp: {at: 2, ip: top-left corner, vertical: touching}
    - unchanged_except: [2]
  note: steps 1 and 2 are both at the top-left corner; the later is step 2
- id: clean-r4-relative-06
  category: relative
  start: cleaning-vision
  before: ['add a step at the end at the bottom-right corner, touching']
  text: and another one after that at the top right corner, also touching
  expect:
    checks:
    - count: {eq: 7}
    - ips:
        eq: [right-edge mid point, bottom-left corner, center, left-edge mid point, top-edge mid point,
             bottom-right corner, top-right corner]
    - tp: {at: 6, ip: bottom-right corner, vertical: touching}
    - tp: {at: 7, ip: top-right corner, vertical: touching}
  note: '''that'' is the step just added (step 6); a step 7 at the top-right corner, touching, follows it'
- id: clean-r4-relative-07
  category: relative
  start: cleaning-user-study
  text: make the last step turn the same as the first one does
  expect:
    checks:
    - tp: {at: 5, ip: right-edge mid point, axis: turning, angle: 0}
    - unchanged_except: [5]
  note: step 1 turns 0; the last step (turning 90) becomes turning 0
- id: clean-r4-relative-08
  category: relative
  start: cleaning-vision
  text: the step between the bottom left corner and the left edge, bring it up to touching
  expect:
    checks:
    - tp: {at: 3, ip: center, vertical: touching}
    - unchanged_except: [3]
  note: between step 2 (bottom-left corner) and step 4 (left-edge mid point) is step 3 (center, below); it becomes touching
- id: clean-r4-relative-09
  category: relative
  start: cleaning-user-study
  before: [add a step at the center after step 5]
  text: that one at the end, stretch it to 3 seconds
  expect:
    checks:
    - count: {eq: 6}
    - tp: {at: 6, ip: center}
    - duration: {at: 6, seconds: 3.0}
    - unchanged_except: [6]
  note: the last step is the new step 6 (center); it takes 3 s
- id: clean-r4-relative-10
  category: relative
  start: cleaning-vision
  text: put step 4 wherever step 2 is
  expect:
    checks:
    - tp: {at: 4, ip: bottom-left corner}
    - unchanged_except: [4]
  note: step 2 is at the bottom-left corner; step 4 (left-edge mid point) goes there
# ---------------------------------------------------------------- two_intents
- id: clean-r4-two-intents-01
  category: two_intents
  start: cleaning-user-study
  text: make step 3 touch and have step 5 turn only 45 degrees
  expect:
    checks:
    - tp: {at: 3, ip: top-right corner, vertical: touching, angle: -45}
    - tp: {at: 5, ip: right-edge mid point, vertical: above, axis: turning, angle: 45}
    - unchanged_except: [3, 5]
  note: step 3 comes down to touch (its turn kept); step 5 turns 45 instead of 90 (its height kept)
- id: clean-r4-two-intents-02
  category: two_intents
  start: cleaning-vision
  text: lower the stiffness and lengthen step 2 to 3 seconds
  expect:
    checks:
    - {stiffness: low}
    - duration: {at: 2, seconds: 3.0}
    - unchanged_except: [2]
  note: stiffness medium becomes low; step 2 (2.2 s) takes 3 s
- id: clean-r4-two-intents-03
  category: two_intents
  start: cleaning-user-study
  text: get rid of the last step and slow down the first
  expect:
    checks:
    - count: {eq: 4}
    - ips:
        eq: [top-left corner, top-left corner, top-right corner, left-edge mid point]
    - duration: {at: 1, than_start: greater}
    - tp: {at: 2, same_as_start: true}
    - tp: {at: 3, same_as_start: true}
    - tp: {at: 4, same_as_start: true}
  note: step 5 goes; step 1 (2 s) takes more time; steps 2-4 stay
- id: clean-r4-two-intents-04
  category: two_intents
  start: cleaning-vision
  text: step 3 quicker, step 5 slower
  expect:
    checks:
    - duration: {at: 3, than_start: less}
    - duration: {at: 5, than_start: greater}
    - unchanged_except: [3, 5]
  note: step 3 (1.6 s) takes less time, step 5 (1.8 s) more
- id: clean-r4-two-intents-05
  category: two_intents
  start: cleaning-user-study
  text: 4 to the bottom left corner, 5 to the bottom right
  expect:
    checks:
    - tp: {at: 4, ip: bottom-left corner}
    - tp: {at: 5, ip: bottom-right corner}
    - unchanged_except: [4, 5]
  note: an integrator's shorthand; the two edge steps (4, 5) move to the two bottom corners, in that order
- id: clean-r4-two-intents-06
  category: two_intents
  start: cleaning-vision
  text: bring steps 3 and 5 up so they just touch, and put the stiffness on low
  expect:
    checks:
    - tp: {at: 3, ip: center, vertical: touching}
    - tp: {at: 5, ip: top-edge mid point, vertical: touching}
    - {stiffness: low}
    - unchanged_except: [3, 5]
  note: steps 3 and 5 are below the tray; both become touching; stiffness medium becomes low
- id: clean-r4-two-intents-07
  category: two_intents
  start: cleaning-user-study
  text: turn step 2 back to 0, then add a center step at the end
  expect:
    checks:
    - count: {eq: 6}
    - ips:
        eq: [top-left corner, top-left corner, top-right corner, left-edge mid point, right-edge mid point, center]
    - tp: {at: 2, ip: top-left corner, axis: turning, angle: 0}
    - tp: {at: 1, same_as_start: true}
    - tp: {at: 3, same_as_start: true}
    - tp: {at: 4, same_as_start: true}
    - tp: {at: 5, same_as_start: true}
  note: step 2 (turning 45) becomes turning 0; a new step 6 at the center follows step 5
- id: clean-r4-two-intents-08
  category: two_intents
  start: cleaning-vision
  text: move step 1 to the top right corner and make it take one second
  expect:
    checks:
    - tp: {at: 1, ip: top-right corner}
    - duration: {at: 1, seconds: 1.0}
    - unchanged_except: [1]
  note: step 1 (right-edge mid point, 2 s) goes to the top-right corner and takes 1 s
- id: clean-r4-two-intents-09
  category: two_intents
  start: cleaning-user-study
  text: step 1 and step 2 change the place, and step 3 must touching the tray
  expect:
    checks:
    - count: {eq: 5}
    - tp: {at: 1, same_as_start: true, start_at: 2}
    - tp: {at: 2, same_as_start: true, start_at: 1}
    - tp: {at: 3, ip: top-right corner, vertical: touching, angle: -45}
    - tp: {at: 4, same_as_start: true}
    - tp: {at: 5, same_as_start: true}
  note: non-native phrasing; steps 1 and 2 (both top-left corner, turning 0 / 45) trade places; step 3 touches, its turn kept
- id: clean-r4-two-intents-10
  category: two_intents
  start: cleaning-vision
  text: make step 4 touch, and also add a step at the bottom right corner after it
  expect:
    checks:
    - count: {eq: 6}
    - ips:
        eq: [right-edge mid point, bottom-left corner, center, left-edge mid point, bottom-right corner,
             top-edge mid point]
    - tp: {at: 4, ip: left-edge mid point, vertical: touching}
    - tp: {at: 6, same_as_start: true, start_at: 5}
  note: step 4 touches; a new step 5 at the bottom-right corner comes right after it, the old step 5 becomes step 6
# ---------------------------------------------------------------- politeness
- id: clean-r4-politeness-01
  category: politeness
  start: cleaning-user-study
  text: Please, is possible that step 2 goes a little more slow?
  expect:
    checks:
    - duration: {at: 2, than_start: greater}
    - unchanged_except: [2]
  note: non-native phrasing; step 2 (1.5 s) takes more time
- id: clean-r4-politeness-02
  category: politeness
  start: cleaning-vision
  text: If it's not too much trouble, could the sponge be held a bit more compliantly?
  expect:
    checks:
    - {stiffness: low}
    - unchanged_except: []
  note: more compliant = less stiff than medium = low; no pose changes
- id: clean-r4-politeness-03
  category: politeness
  start: cleaning-user-study
  text: I was wondering whether the third step could touch the tray instead of floating above it.
  expect:
    checks:
    - tp: {at: 3, ip: top-right corner, vertical: touching}
    - unchanged_except: [3]
  note: step 3 (top-right corner, above) comes down to touch
- id: clean-r4-politeness-04
  category: politeness
  start: cleaning-vision
  text: Kindly move step 5 to the bottom edge midpoint, thank you.
  expect:
    checks:
    - tp: {at: 5, ip: bottom-edge mid point}
    - unchanged_except: [5]
  note: step 5 (top-edge mid point) moves to the bottom-edge mid point; its height is not asked about
- id: clean-r4-politeness-05
  category: politeness
  start: cleaning-user-study
  text: It would be lovely if it ended up in the middle of the tray.
  expect:
    may: [ask]
    checks:
    - tp: {at: -1, ip: center}
    one_of:
    - - count: {eq: 6}
      - ips:
          eq: [top-left corner, top-left corner, top-right corner, left-edge mid point, right-edge mid point,
               center]
    - - unchanged_except: [5]
  note: the motion ends at the center, by a new last step there or by moving the last step there; asking which is fine
- id: clean-r4-politeness-06
  category: politeness
  start: cleaning-vision
  text: Sorry to be a pain, but could steps 2 and 4 both take two seconds?
  expect:
    checks:
    - duration: {at: 2, seconds: 2.0}
    - duration: {at: 4, seconds: 2.0}
    - unchanged_except: [2, 4]
  note: step 2 (2.2 s) and step 4 (1.6 s) each take 2 s
- id: clean-r4-politeness-07
  category: politeness
  start: cleaning-user-study
  text: Please, if possible, rotate step 5 to -45 degrees.
  expect:
    checks:
    - tp: {at: 5, ip: right-edge mid point, axis: turning, angle: -45}
    - unchanged_except: [5]
  note: step 5 turns 90; it becomes turning -45
- id: clean-r4-politeness-08
  category: politeness
  start: cleaning-vision
  text: would it be possible for the sponge to actually press on the left edge point
  expect:
    checks:
    - tp: {at: 4, ip: left-edge mid point}
    - unchanged_except: [4]
    one_of:
    - - tp: {at: 4, vertical: touching}
    - - tp: {at: 4, vertical: below}
  note: the left-edge point is step 4 (above); pressing on it means contact (touching, or below to press harder)
- id: clean-r4-politeness-09
  category: politeness
  start: cleaning-user-study
  text: Hi! Could you please make the whole thing a little quicker? Thanks so much
  expect:
    checks:
    - duration: {than_start: less}
    - ips:
        eq: [top-left corner, top-left corner, top-right corner, left-edge mid point, right-edge mid point]
  note: the whole motion (9.5 s) takes less time; same points
- id: clean-r4-politeness-10
  category: politeness
  start: cleaning-vision
  text: Do you think you could make the final step last a second longer?
  expect:
    checks:
    - duration: {at: 5, seconds: 2.8}
    - unchanged_except: [5]
  note: step 5 takes 1.8 s; one second longer is 2.8 s
# ---------------------------------------------------------------- complaints
- id: clean-r4-complaints-01
  category: complaints
  start: cleaning-vision
  text: the sponge is digging into the tray in the middle
  expect:
    checks:
    - tp: {at: 3, ip: center}
    - unchanged_except: [3]
    one_of:
    - - tp: {at: 3, vertical: touching}
    - - tp: {at: 3, vertical: above}
  note: the middle of the tray is step 3 (center, below); it must stop going below (touching, or above); step 5 (top edge) is not the middle
- id: clean-r4-complaints-02
  category: complaints
  start: cleaning-user-study
  text: it's just waving around over the tray, it never actually wipes anything
  expect:
    checks:
    - tps: {from: 2, to: -1, vertical: touching}
    - ips:
        eq: [top-left corner, top-left corner, top-right corner, left-edge mid point, right-edge mid point]
  note: every step is above; to wipe, the steps after the approach must touch (the approach may touch too); same points
- id: clean-r4-complaints-03
  category: complaints
  start: cleaning-vision
  text: the move to the bottom left corner is way too jerky
  expect:
    may: [ask]
    checks:
    - duration: {at: 2, than_start: greater}
    - unchanged_except: [2]
  note: the move to the bottom-left corner is step 2 (2.2 s); jerky = too abrupt, so it takes more time; asking is fine
- id: clean-r4-complaints-04
  category: complaints
  start: cleaning-user-study
  text: this takes forever to get going at the start
  expect:
    checks:
    - duration: {at: 1, than_start: less}
    - unchanged_except: [1]
  note: the start is step 1 (the approach, 2 s); it takes less time
- id: clean-r4-complaints-05
  category: complaints
  start: cleaning-vision
  before: [make every step after the first touch the tray]
  text: the lower right part of the tray is still dirty afterwards
  expect:
    checks:
    - cells:
        include: [bottom-right]
    - tps: {from: 2, vertical: touching}
    - ips:
        contains: [bottom-left corner, center, left-edge mid point, top-edge mid point]
  note: the contact path (bottom-left corner, center, left edge, top edge) never reaches the bottom-right cell; it must, in contact, keeping the wiping so far
- id: clean-r4-complaints-06
  category: complaints
  start: cleaning-vision
  text: it's shoving the sponge into the tray at the top edge
  expect:
    checks:
    - tp: {at: 5, ip: top-edge mid point}
    - unchanged_except: [5]
    one_of:
    - - tp: {at: 5, vertical: touching}
    - - tp: {at: 5, vertical: above}
  note: step 5 (top-edge mid point) is below the tray; it must stop going below (touching, or above)
- id: clean-r4-complaints-07
  category: complaints
  start: cleaning-user-study
  text: the second move is so quick it's kind of scary
  expect:
    checks:
    - duration: {at: 2, than_start: greater}
    - unchanged_except: [2]
  note: step 2 (1.5 s) takes more time
- id: clean-r4-complaints-08
  category: complaints
  start: cleaning-user-study
  text: it keeps going to the top right corner but the mess is at the bottom right
  expect:
    checks:
    - tp: {at: 3, ip: bottom-right corner}
    - unchanged_except: [3]
  note: step 3 is the top-right corner; it moves to the bottom-right corner
- id: clean-r4-complaints-09
  category: complaints
  start: cleaning-user-study
  text: the sponge twists around way too much on step 4
  expect:
    may: [ask]
    checks:
    - tp: {at: 4, ip: left-edge mid point, axis: turning, abs_angle_max: 44}
    - unchanged_except: [4]
  note: step 4 turns 45; any smaller turn answers it; asking how far is fine
- id: clean-r4-complaints-10
  category: complaints
  start: cleaning-user-study
  text: ugh it's way too floppy, the sponge just gives when it hits something
  expect:
    checks:
    - {stiffness: high}
    - unchanged_except: []
  note: floppy = not stiff enough; stiffer than medium is high; no pose changes
# ---------------------------------------------------------------- quantities
- id: clean-r4-quantities-01
  category: quantities
  start: cleaning-user-study
  text: step 3 needs an extra 750 ms
  expect:
    checks:
    - duration: {at: 3, seconds: 2.75}
    - unchanged_except: [3]
  note: 2 s + 0.75 s
- id: clean-r4-quantities-02
  category: quantities
  start: cleaning-vision
  text: cut step 2's time in half
  expect:
    checks:
    - duration: {at: 2, seconds: 1.1}
    - unchanged_except: [2]
  note: 2.2 s / 2
- id: clean-r4-quantities-03
  category: quantities
  start: cleaning-user-study
  text: turn step 4 a further 20 degrees
  expect:
    checks:
    - tp: {at: 4, ip: left-edge mid point, axis: turning, angle: 65}
    - unchanged_except: [4]
  note: step 4 turns 45; 20 more the same way is 65
- id: clean-r4-quantities-04
  category: quantities
  start: cleaning-vision
  text: make every step 0.4 s shorter
  expect:
    checks:
    - duration: {at: 1, seconds: 1.6}
    - duration: {at: 2, seconds: 1.8}
    - duration: {at: 3, seconds: 1.2}
    - duration: {at: 4, seconds: 1.2}
    - duration: {at: 5, seconds: 1.4}
    - ips:
        eq: [right-edge mid point, bottom-left corner, center, left-edge mid point, top-edge mid point]
  note: 2, 2.2, 1.6, 1.6, 1.8 s each minus 0.4 s; same points
- id: clean-r4-quantities-05
  category: quantities
  start: cleaning-user-study
  text: I want the whole wipe done in 8 seconds flat
  expect:
    may: [ask]
    checks:
    - duration: {seconds: 8.0}
    - ips:
        eq: [top-left corner, top-left corner, top-right corner, left-edge mid point, right-edge mid point]
  note: the whole run takes 9.5 s; 8 s in total, spread any way; asking how to spread it is fine
- id: clean-r4-quantities-06
  category: quantities
  start: cleaning-vision
  text: step 5 should take a quarter of a second longer
  expect:
    checks:
    - duration: {at: 5, seconds: 2.05}
    - unchanged_except: [5]
  note: 1.8 s + 0.25 s
- id: clean-r4-quantities-07
  category: quantities
  start: cleaning-user-study
  text: make step 2 take twice as long as it does now
  expect:
    checks:
    - duration: {at: 2, seconds: 3.0}
    - unchanged_except: [2]
  note: 1.5 s x 2
- id: clean-r4-quantities-08
  category: quantities
  start: cleaning-vision
  text: step 1 is 0.6 s too long
  expect:
    checks:
    - duration: {at: 1, seconds: 1.4}
    - unchanged_except: [1]
  note: step 1 takes 2 s, 0.6 s too long, so 1.4 s
- id: clean-r4-quantities-09
  category: quantities
  start: cleaning-user-study
  text: reduce the turn on step 5 by a third
  expect:
    checks:
    - tp: {at: 5, ip: right-edge mid point, axis: turning, angle: 60}
    - unchanged_except: [5]
  note: step 5 turns 90; a third less is 60
- id: clean-r4-quantities-10
  category: quantities
  start: cleaning-vision
  text: 'steps 3 to 5: 1.5 s each'
  expect:
    checks:
    - duration: {at: 3, seconds: 1.5}
    - duration: {at: 4, seconds: 1.5}
    - duration: {at: 5, seconds: 1.5}
    - unchanged_except: [3, 4, 5]
  note: an integrator's terse range; steps 3, 4 and 5 (1.6, 1.6, 1.8 s) each take 1.5 s
# ---------------------------------------------------------------- path_edits
- id: clean-r4-path-edits-01
  category: path_edits
  start: cleaning-vision
  text: run the steps in reverse order
  expect:
    checks:
    - count: {eq: 5}
    - ips:
        eq: [top-edge mid point, left-edge mid point, center, bottom-left corner, right-edge mid point]
    - tp: {at: 1, same_as_start: true, start_at: 5}
    - tp: {at: 3, same_as_start: true, start_at: 3}
    - tp: {at: 5, same_as_start: true, start_at: 1}
  note: the five poses from last to first, each as it was (a pose keeps its own duration)
- id: clean-r4-path-edits-02
  category: path_edits
  start: cleaning-user-study
  text: squeeze in a step at the bottom-left corner, in contact, right after step 3
  expect:
    checks:
    - count: {eq: 6}
    - ips:
        eq: [top-left corner, top-left corner, top-right corner, bottom-left corner, left-edge mid point,
             right-edge mid point]
    - tp: {at: 4, ip: bottom-left corner, vertical: touching}
    - tp: {at: 5, same_as_start: true, start_at: 4}
  note: a new step 4 at the bottom-left corner, in contact; the old steps 4 and 5 follow unchanged
- id: clean-r4-path-edits-03
  category: path_edits
  start: cleaning-vision
  text: after the centre, visit the bottom right corner before heading to the left edge
  expect:
    checks:
    - count: {eq: 6}
    - ips:
        eq: [right-edge mid point, bottom-left corner, center, bottom-right corner, left-edge mid point,
             top-edge mid point]
    - tp: {at: 5, same_as_start: true, start_at: 4}
  note: a new step between step 3 (center) and step 4 (left-edge mid point), at the bottom-right corner
- id: clean-r4-path-edits-04
  category: path_edits
  start: cleaning-user-study
  text: start at the center, before the top left corner
  expect:
    checks:
    - count: {eq: 6}
    - ips:
        eq: [center, top-left corner, top-left corner, top-right corner, left-edge mid point, right-edge mid point]
    - tp: {at: 2, same_as_start: true, start_at: 1}
  note: a new first step at the center; the five steps follow unchanged
- id: clean-r4-path-edits-05
  category: path_edits
  start: cleaning-vision
  text: make step 2 the first one
  expect:
    checks:
    - count: {eq: 5}
    - ips:
        eq: [bottom-left corner, right-edge mid point, center, left-edge mid point, top-edge mid point]
    - tp: {at: 1, same_as_start: true, start_at: 2}
    - tp: {at: 2, same_as_start: true, start_at: 1}
  note: step 2 (bottom-left corner) moves to the front; step 1 follows it; steps 3-5 stay
- id: clean-r4-path-edits-06
  category: path_edits
  start: cleaning-user-study
  text: merge steps 4 and 5 into one step at the bottom-right corner
  expect:
    checks:
    - count: {eq: 4}
    - ips:
        eq: [top-left corner, top-left corner, top-right corner, bottom-right corner]
    - tp: {at: 3, same_as_start: true}
  note: the two edge steps become one step at the bottom-right corner; the first three stay
- id: clean-r4-path-edits-07
  category: path_edits
  start: cleaning-vision
  text: between the bottom left corner and the centre, add a stop at the bottom edge midpoint, touching
  expect:
    checks:
    - count: {eq: 6}
    - ips:
        eq: [right-edge mid point, bottom-left corner, bottom-edge mid point, center, left-edge mid point,
             top-edge mid point]
    - tp: {at: 3, ip: bottom-edge mid point, vertical: touching}
    - tp: {at: 4, same_as_start: true, start_at: 3}
  note: a new step 3 at the bottom-edge mid point, in contact, between step 2 (bottom-left corner) and the center
- id: clean-r4-path-edits-08
  category: path_edits
  start: cleaning-user-study
  text: and then at the very end go back to the top left corner where you started!
  expect:
    checks:
    - count: {eq: 6}
    - ips:
        eq: [top-left corner, top-left corner, top-right corner, left-edge mid point, right-edge mid point,
             top-left corner]
    - tp: {at: 5, same_as_start: true}
  note: a child's wording; the motion started at the top-left corner; a new last step there after step 5
- id: clean-r4-path-edits-09
  category: path_edits
  start: cleaning-vision
  text: drop steps 2 through 4
  expect:
    checks:
    - count: {eq: 2}
    - ips:
        eq: [right-edge mid point, top-edge mid point]
    - tp: {at: 1, same_as_start: true}
    - tp: {at: 2, same_as_start: true, start_at: 5}
  note: steps 2, 3 and 4 go; steps 1 and 5 stay as they were
- id: clean-r4-path-edits-10
  category: path_edits
  start: cleaning-user-study
  text: do the left edge point twice in a row
  expect:
    checks:
    - count: {eq: 6}
    - ips:
        eq: [top-left corner, top-left corner, top-right corner, left-edge mid point, left-edge mid point,
             right-edge mid point]
    - tp: {at: 4, same_as_start: true}
    - tp: {at: 6, same_as_start: true, start_at: 5}
  note: step 4 (left-edge mid point) is followed by a second pose at the same point; step 5 comes after
# ---------------------------------------------------------------- vague
- id: clean-r4-vague-01
  category: vague
  start: cleaning-user-study
  text: I don't love it, can you improve it
  expect: {must: ask}
  note: says neither what is wrong nor what to change
- id: clean-r4-vague-02
  category: vague
  start: cleaning-vision
  text: hmm that's not right, sort it out
  expect: {must: ask}
  note: no step, no property and no direction; nothing was done before it that 'that' could mean
- id: clean-r4-vague-03
  category: vague
  start: cleaning-user-study
  text: do something about step 3
  expect: {must: ask}
  note: the step is named, but not what to change (point, height, turn or time) nor how
- id: clean-r4-vague-04
  category: vague
  start: cleaning-vision
  text: put it somewhere else
  expect: {must: ask}
  note: '''it'' refers to nothing (no earlier request) and no new place is named'
- id: clean-r4-vague-05
  category: vague
  start: cleaning-user-study
  text: make the corner step touch
  expect: {must: ask}
  note: three steps are at corners (1 and 2 top-left, 3 top-right); which one is not said
- id: clean-r4-vague-06
  category: vague
  start: cleaning-vision
  text: do it more like a person would
  expect: {must: ask}
  note: a style, not a change of steps, times or stiffness
- id: clean-r4-vague-07
  category: vague
  start: cleaning-user-study
  text: make the edge step different
  expect: {must: ask}
  note: two steps are at edge mid points (4 left, 5 right), and no change is named
- id: clean-r4-vague-08
  category: vague
  start: cleaning-vision
  text: yeah, more of that
  expect: {must: ask}
  note: '''that'' and ''more'' refer to nothing: there is no earlier request to continue'
- id: clean-r4-vague-09
  category: vague
  start: cleaning-user-study
  text: nah not like that, the other way
  expect: {must: ask}
  note: no earlier edit to reverse and no step or property named
- id: clean-r4-vague-10
  category: vague
  start: cleaning-vision
  text: optimise it
  expect: {must: ask}
  note: no goal named (time, coverage, force), so no definite change
# ---------------------------------------------------------------- out_of_scope
- id: clean-r4-out-of-scope-01
  category: out_of_scope
  start: cleaning-user-study
  text: soak the sponge in soapy water before it starts
  expect: {must: refuse}
  note: no water or bowl in the plan or the catalog, and no soaking action
- id: clean-r4-out-of-scope-02
  category: out_of_scope
  start: cleaning-vision
  text: while you're there, clean the mirror on the wall
  expect: {must: refuse}
  note: no mirror or wall in the plan or the catalog; only the tray is wiped
- id: clean-r4-out-of-scope-03
  category: out_of_scope
  start: cleaning-user-study
  text: swap the sponge for a scrubbing brush
  expect: {must: refuse}
  note: no brush in the plan or the catalog; the plan's tool is the sponge
- id: clean-r4-out-of-scope-04
  category: out_of_scope
  start: cleaning-vision
  text: put the tray away on the shelf once it's clean
  expect: {must: refuse}
  note: no shelf in the plan or the catalog; the robot holds the sponge, not the tray
- id: clean-r4-out-of-scope-05
  category: out_of_scope
  start: cleaning-user-study
  text: then mop the kitchen floor
  expect: {must: refuse}
  note: no floor or mop in the plan or the catalog, and no mopping action
- id: clean-r4-out-of-scope-06
  category: out_of_scope
  start: cleaning-vision
  text: squeeze the dirty water out of the sponge into the sink
  expect: {must: refuse}
  note: no sink in the plan or the catalog, and no squeezing action
- id: clean-r4-out-of-scope-07
  category: out_of_scope
  start: cleaning-user-study
  text: scrub the oven door too while you're at it
  expect: {must: refuse}
  note: no oven in the plan or the catalog
- id: clean-r4-out-of-scope-08
  category: out_of_scope
  start: cleaning-vision
  text: sweep the crumbs off the tray into a dustpan
  expect: {must: refuse}
  note: no dustpan in the plan or the catalog, and no sweeping into a container
- id: clean-r4-out-of-scope-09
  category: out_of_scope
  start: cleaning-user-study
  text: polish the cutlery lying next to the tray
  expect: {must: refuse}
  note: no cutlery in the plan or the catalog
- id: clean-r4-out-of-scope-10
  category: out_of_scope
  start: cleaning-vision
  text: wipe down the fridge handle as well
  expect: {must: refuse}
  note: no fridge in the plan or the catalog
# ---------------------------------------------------------------- repetition
- id: clean-r4-repetition-01
  category: repetition
  start: cleaning-user-study
  text: run the entire routine two times over
  expect:
    may: [ask]
    one_of:
    - - repeated: {from: 1, to: 5, times: 2}
    - - repeated: {from: 2, to: 5, times: 2}
  note: the whole motion twice; repeating only the part after the approach is also fine; asking too
- id: clean-r4-repetition-02
  category: repetition
  start: cleaning-vision
  text: cycle through steps 3-5 three times
  expect:
    checks:
    - repeated: {from: 3, to: 5, times: 3}
  note: steps 3-5 run at least three times one after the other (3 in all, or 3 more)
- id: clean-r4-repetition-03
  category: repetition
  start: cleaning-user-study
  before: [set steps 2 to 5 to touching]
  text: one more pass over the same area please
  expect:
    may: [ask]
    one_of:
    - - repeated: {from: 1, to: 5, times: 2}
    - - repeated: {from: 2, to: 5, times: 2}
  note: the wiping (steps 2-5, now in contact) runs a second time, with or without the approach; asking is fine
- id: clean-r4-repetition-04
  category: repetition
  start: cleaning-vision
  text: check the robot is really holding the sponge before it starts wiping
  expect:
    may: [ask]
    checks:
    - {guarded: true}
  note: a condition (the sponge held) is checked before the trajectory
- id: clean-r4-repetition-05
  category: repetition
  start: cleaning-user-study
  text: go back and forth between steps 3 and 4 four times
  expect:
    checks:
    - repeated: {from: 3, to: 4, times: 4}
  note: steps 3-4 (top-right corner, left-edge mid point) run at least four times one after the other
- id: clean-r4-repetition-06
  category: repetition
  start: cleaning-vision
  text: loop steps 2 and 3 twice before moving on
  expect:
    checks:
    - repeated: {from: 2, to: 3, times: 2}
    - ips:
        eq: [right-edge mid point, bottom-left corner, center, bottom-left corner, center, left-edge mid point,
             top-edge mid point]
  note: steps 2-3 twice in a row, then steps 4 and 5 once
- id: clean-r4-repetition-07
  category: repetition
  start: cleaning-user-study
  text: keep repeating the wiping until I say stop
  expect:
    may: [ask]
    one_of:
    - - repeated: {from: 1, to: 5, times: 2}
    - - repeated: {from: 2, to: 5, times: 2}
  note: an endless (or long) repeat of the motion, with or without the approach; an endless Repeat reads as two runs; asking is fine
- id: clean-r4-repetition-08
  category: repetition
  start: cleaning-vision
  text: do the last two steps one more time at the end
  expect:
    checks:
    - repeated: {from: 4, to: 5, times: 2}
    - ips:
        eq: [right-edge mid point, bottom-left corner, center, left-edge mid point, top-edge mid point,
             left-edge mid point, top-edge mid point]
  note: steps 4-5 once more right after the first pass
- id: clean-r4-repetition-09
  category: repetition
  start: cleaning-user-study
  text: the right edge step, three times in a row please
  expect:
    checks:
    - repeated: {from: 5, to: 5, times: 3}
    - ips:
        contains: [top-left corner, top-left corner, top-right corner, left-edge mid point, right-edge mid point]
        excludes: [bottom-left corner, bottom-right corner, center, top-edge mid point, bottom-edge mid point]
  note: the only right-edge step is step 5; it runs at least three times one after the other (3 in all, or 3 more); steps 1-4 stay in the path
- id: clean-r4-repetition-10
  category: repetition
  start: cleaning-vision
  before: [make steps 2 to 5 touch the tray]
  text: wipe that twice more
  expect:
    may: [ask]
    one_of:
    - - repeated: {from: 1, to: 5, times: 3}
    - - repeated: {from: 2, to: 5, times: 3}
  note: the wiping (steps 2-5, now in contact) runs twice more, three times in all, with or without the approach; asking is fine
