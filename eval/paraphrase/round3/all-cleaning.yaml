# replan paraphrase suite, round 3: cleaning a tray with a sponge (all 130 cases; the source).
# Written on 2026-12-16, after rounds 1 and 2 had been used up, by a helper who had not read the
# interpreter (src/replan/refine/) nor its tests and did not run it (or any backend) on these
# requests. New sentences, not rewordings of rounds 1 or 2.
# split_cleaning.py splits this file into dev/cleaning.yaml and heldout/cleaning.yaml: each category's
# 10 cases shuffled with one random.Random(20261218) (categories in the order of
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
seed: 20261218
round: 3
cases:
# ---------------------------------------------------------------- typos
- id: clean-r3-typos-01
  category: typos
  start: cleaning-user-study
  text: stpe 5 shoud be touchign teh tray, not hovering over it
  expect:
    checks:
    - tp: {at: 5, ip: right-edge mid point, vertical: touching}
    - unchanged_except: [5]
  note: step 5 (right-edge mid point, above) comes down to touch; its point and the other steps stay
- id: clean-r3-typos-02
  category: typos
  start: cleaning-vision
  text: pls move step 2 to the bottom rihgt cornr
  expect:
    checks:
    - tp: {at: 2, ip: bottom-right corner}
    - unchanged_except: [2]
  note: step 2 (bottom-left corner) goes to the bottom-right corner; its height is not asked about
- id: clean-r3-typos-03
  category: typos
  start: cleaning-user-study
  text: cn u put the stiffens on its lowest settign
  expect:
    checks:
    - {stiffness: low}
    - unchanged_except: []
  note: phone autocorrect turned 'stiffness' into 'stiffens'; stiffness low, no pose changes
- id: clean-r3-typos-04
  category: typos
  start: cleaning-vision
  text: step 3 is benieth the trey, bring it up so it jsut touches
  expect:
    checks:
    - tp: {at: 3, ip: center, vertical: touching}
    - unchanged_except: [3]
  note: step 3 (center, below) becomes touching; step 5 (also below) is not mentioned and stays
- id: clean-r3-typos-05
  category: typos
  start: cleaning-user-study
  text: get rd of teh final step
  expect:
    checks:
    - count: {eq: 4}
    - ips:
        eq: [top-left corner, top-left corner, top-right corner, left-edge mid point]
    - tp: {at: 4, same_as_start: true}
  note: step 5 (right-edge mid point) goes, the first four stay as they were
- id: clean-r3-typos-06
  category: typos
  start: cleaning-user-study
  text: giev step 4 an extra secodn
  expect:
    checks:
    - duration: {at: 4, seconds: 3.0}
    - unchanged_except: [4]
  note: step 4 takes 2 s; one second more is 3 s
- id: clean-r3-typos-07
  category: typos
  start: cleaning-user-study
  text: 'after the last one, one more stepp: bottom left corrner, touchhing'
  expect:
    checks:
    - count: {eq: 6}
    - tp: {at: -1, ip: bottom-left corner, vertical: touching}
    - ips:
        eq: [top-left corner, top-left corner, top-right corner, left-edge mid point, right-edge mid point,
             bottom-left corner]
  note: doubled letters; one touching TP appended at the bottom-left corner, the five others kept in order
- id: clean-r3-typos-08
  category: typos
  start: cleaning-vision
  text: rotaet the sponge 90 deg on all of them
  expect:
    checks:
    - tps: {from: 1, axis: turning, angle: 90}
    - ips:
        eq: [right-edge mid point, bottom-left corner, center, left-edge mid point, top-edge mid point]
  note: every step turns 0 now, so 'rotate by 90' and 'rotate to 90' agree; the path stays
- id: clean-r3-typos-09
  category: typos
  start: cleaning-user-study
  text: cna step 1 and step 2 be swithced
  expect:
    checks:
    - count: {eq: 5}
    - tp: {at: 1, same_as_start: true, start_at: 2}
    - tp: {at: 2, same_as_start: true, start_at: 1}
    - unchanged_except: [1, 2]
  note: both are at the top-left corner; the swap exchanges their angles (0 and 45) and times (2 s and 1.5 s)
- id: clean-r3-typos-10
  category: typos
  start: cleaning-vision
  text: steps 4 adn 5 take to long, make them 1 sec eahc
  expect:
    checks:
    - duration: {at: 4, seconds: 1.0}
    - duration: {at: 5, seconds: 1.0}
    - unchanged_except: [4, 5]
  note: 1 s for step 4 (was 1.6 s) and for step 5 (was 1.8 s)
# ---------------------------------------------------------------- speech
- id: clean-r3-speech-01
  category: speech
  start: cleaning-user-study
  text: um i think it should like press with more stiffness you know the high setting
  expect:
    checks:
    - {stiffness: high}
    - unchanged_except: []
  note: the high stiffness setting is named; no pose changes
- id: clean-r3-speech-02
  category: speech
  start: cleaning-vision
  text: so the the middle one where it goes into the tray uh just make it sit on top touching not going through
  expect:
    checks:
    - tp: {at: 3, ip: center, vertical: touching}
    - unchanged_except: [3]
  note: the middle step (step 3 of 5) is also the one at the center, below the tray; it touches instead
- id: clean-r3-speech-03
  category: speech
  start: cleaning-user-study
  text: uh can you add a step at the center at the end no wait at the beginning
  expect:
    checks:
    - count: {eq: 6}
    - tp: {at: 1, ip: center}
    - ips:
        eq: [center, top-left corner, top-left corner, top-right corner, left-edge mid point, right-edge mid point]
  note: the speaker corrects 'at the end' to 'at the beginning'; one new first TP at the center, its height not said
- id: clean-r3-speech-04
  category: speech
  start: cleaning-user-study
  text: take out step three the the top right one
  expect:
    checks:
    - count: {eq: 4}
    - ips:
        eq: [top-left corner, top-left corner, left-edge mid point, right-edge mid point]
  note: step 3 is the only top-right corner; it goes
- id: clean-r3-speech-05
  category: speech
  start: cleaning-vision
  text: make it go like slower on the first one and uh yeah that's it
  expect:
    checks:
    - duration: {at: 1, than_start: greater}
    - unchanged_except: [1]
  note: more time for step 1 only
- id: clean-r3-speech-06
  category: speech
  start: cleaning-user-study
  text: okay step too should be at zero degrees
  expect:
    may: [ask]
    checks:
    - tp: {at: 2, ip: top-left corner, axis: turning, angle: 0}
    - unchanged_except: [2]
  note: '''too'' is the recogniser''s spelling of ''two''; step 2 turning 45 becomes 0; asking which step is fine'
- id: clean-r3-speech-07
  category: speech
  start: cleaning-vision
  text: the sponge has to go down on the bottom left corner like really make it touch there and on the left edge one too
  expect:
    checks:
    - tp: {at: 2, ip: bottom-left corner, vertical: touching}
    - tp: {at: 4, ip: left-edge mid point, vertical: touching}
    - unchanged_except: [2, 4]
  note: steps 2 (bottom-left corner) and 4 (left-edge mid point) are above; both touch
- id: clean-r3-speech-08
  category: speech
  start: cleaning-user-study
  text: after it does the right side um go to the bottom right corner and press on the tray there
  expect:
    checks:
    - count: {eq: 6}
    - tp: {at: -1, ip: bottom-right corner}
    - ips:
        eq: [top-left corner, top-left corner, top-right corner, left-edge mid point, right-edge mid point,
             bottom-right corner]
    one_of:
    - - tp: {at: -1, vertical: touching}
    - - tp: {at: -1, vertical: below}
  note: the right side is the last step (right-edge mid point); a new TP after it at the bottom-right corner, in contact (touching, or below to press)
- id: clean-r3-speech-09
  category: speech
  start: cleaning-user-study
  text: i mean uh the turning on step four forty five is too much make it like fifteen
  expect:
    checks:
    - tp: {at: 4, axis: turning, angle: 15}
    - unchanged_except: [4]
  note: step 4 turning 45 becomes turning 15
- id: clean-r3-speech-10
  category: speech
  start: cleaning-vision
  text: can you um swap the the second and the third no the second and the fourth
  expect:
    checks:
    - count: {eq: 5}
    - ips:
        eq: [right-edge mid point, left-edge mid point, center, bottom-left corner, top-edge mid point]
    - tp: {at: 2, same_as_start: true, start_at: 4}
    - tp: {at: 4, same_as_start: true, start_at: 2}
  note: the self-correction wins; steps 2 and 4 exchange places, step 3 stays
# ---------------------------------------------------------------- number_words
- id: clean-r3-number-words-01
  category: number_words
  start: cleaning-user-study
  text: give the fifth step three and a half seconds
  expect:
    checks:
    - duration: {at: 5, seconds: 3.5}
    - unchanged_except: [5]
  note: 3.5 s for step 5
- id: clean-r3-number-words-02
  category: number_words
  start: cleaning-vision
  text: turn steps one to three by thirty degrees
  expect:
    checks:
    - tps: {from: 1, to: 3, axis: turning, angle: 30}
    - tp: {at: 4, same_as_start: true}
    - tp: {at: 5, same_as_start: true}
    - ips:
        eq: [right-edge mid point, bottom-left corner, center, left-edge mid point, top-edge mid point]
  note: the range 1-3 inclusive; they turn 0 now, so 'by 30' and 'to 30' agree; steps 4 and 5 stay
- id: clean-r3-number-words-03
  category: number_words
  start: cleaning-user-study
  text: drop steps four and five
  expect:
    checks:
    - count: {eq: 3}
    - ips:
        eq: [top-left corner, top-left corner, top-right corner]
    - tp: {at: 3, same_as_start: true}
  note: the two edge steps go, the first three stay
- id: clean-r3-number-words-04
  category: number_words
  start: cleaning-user-study
  text: half a second is plenty for the second step
  expect:
    checks:
    - duration: {at: 2, seconds: 0.5}
    - unchanged_except: [2]
  note: 0.5 s for step 2 (was 1.5 s)
- id: clean-r3-number-words-05
  category: number_words
  start: cleaning-user-study
  text: insert a new step between the first and the second one, above the center
  expect:
    checks:
    - count: {eq: 6}
    - tp: {at: 2, ip: center, vertical: above}
    - ips:
        eq: [top-left corner, center, top-left corner, top-right corner, left-edge mid point, right-edge mid point]
  note: a new TP 2 above the center; the old steps 2-5 shift to 3-6
- id: clean-r3-number-words-06
  category: number_words
  start: cleaning-user-study
  text: rotate step three to negative ninety
  expect:
    checks:
    - tp: {at: 3, axis: turning, angle: -90}
    - unchanged_except: [3]
  note: '''to'' gives the angle itself: step 3 turning -45 becomes -90'
- id: clean-r3-number-words-07
  category: number_words
  start: cleaning-vision
  text: the last three steps should take a second each
  expect:
    checks:
    - duration: {at: 3, seconds: 1.0}
    - duration: {at: 4, seconds: 1.0}
    - duration: {at: 5, seconds: 1.0}
    - unchanged_except: [3, 4, 5]
  note: steps 3, 4 and 5 take 1 s each; steps 1 and 2 keep theirs
- id: clean-r3-number-words-08
  category: number_words
  start: cleaning-user-study
  text: step one should last three times what it does now
  expect:
    checks:
    - duration: {at: 1, seconds: 6.0}
    - unchanged_except: [1]
  note: 2 s x 3 = 6 s
- id: clean-r3-number-words-09
  category: number_words
  start: cleaning-vision
  text: send the fourth one over to the bottom right corner
  expect:
    checks:
    - tp: {at: 4, ip: bottom-right corner}
    - unchanged_except: [4]
  note: step 4 (left-edge mid point) moves to the bottom-right corner
- id: clean-r3-number-words-10
  category: number_words
  start: cleaning-user-study
  text: steps two three and four can all go
  expect:
    checks:
    - count: {eq: 2}
    - ips:
        eq: [top-left corner, right-edge mid point]
    - tp: {at: 1, same_as_start: true}
    - tp: {at: 2, same_as_start: true, start_at: 5}
  note: three steps go; step 1 and the old step 5 are left
# ---------------------------------------------------------------- negation
- id: clean-r3-negation-01
  category: negation
  start: cleaning-user-study
  text: no more hovering, I want it actually wiping the tray
  expect:
    checks:
    - tps: {from: 2, vertical: touching}
    - ips:
        contains: [top-left corner, top-right corner, left-edge mid point, right-edge mid point]
  note: every step after the approach in contact; the path's points stay in order (added points are fine)
- id: clean-r3-negation-02
  category: negation
  start: cleaning-vision
  text: step 5 must not go under the tray
  expect:
    checks:
    - tp: {at: 5, ip: top-edge mid point}
    - unchanged_except: [5]
    one_of:
    - - tp: {at: 5, vertical: touching}
    - - tp: {at: 5, vertical: above}
  note: step 5 is below the tray; touching or above both satisfy it; step 3 is not mentioned
- id: clean-r3-negation-03
  category: negation
  start: cleaning-user-study
  text: I don't want it to twist at the end, keep the last step straight
  expect:
    checks:
    - tp: {at: 5, ip: right-edge mid point, axis: turning, angle: 0}
    - unchanged_except: [5]
  note: the last step turns 90; straight = turning 0
- id: clean-r3-negation-04
  category: negation
  start: cleaning-user-study
  text: never go to the top right corner, use the bottom right one instead
  expect:
    checks:
    - tp: {at: 3, ip: bottom-right corner}
    - ips:
        excludes: [top-right corner]
    - unchanged_except: [3]
  note: step 3 is the only top-right corner; it moves to the bottom-right corner
- id: clean-r3-negation-05
  category: negation
  start: cleaning-user-study
  text: not step 1, step 2 should be slower
  expect:
    checks:
    - duration: {at: 2, than_start: greater}
    - unchanged_except: [2]
  note: the negation only rules out step 1; step 2 gets more time, step 1 keeps its 2 s
- id: clean-r3-negation-06
  category: negation
  start: cleaning-vision
  text: don't change anything except the stiffness, make it low
  expect:
    checks:
    - {stiffness: low}
    - unchanged_except: []
  note: stiffness low and every TP as it was (including the two below the tray)
- id: clean-r3-negation-07
  category: negation
  start: cleaning-vision
  text: step 2 isn't supposed to be in the air, it should touch
  expect:
    checks:
    - tp: {at: 2, ip: bottom-left corner, vertical: touching}
    - unchanged_except: [2]
  note: step 2 (bottom-left corner, above) touches
- id: clean-r3-negation-08
  category: negation
  start: cleaning-user-study
  text: leave 4 alone, 5 is the one that belongs at the center
  expect:
    checks:
    - tp: {at: 5, ip: center}
    - unchanged_except: [5]
  note: step 4 is explicitly kept; step 5 moves to the center
- id: clean-r3-negation-09
  category: negation
  start: cleaning-vision
  text: we don't need the left edge step at all
  expect:
    checks:
    - count: {eq: 4}
    - ips:
        eq: [right-edge mid point, bottom-left corner, center, top-edge mid point]
  note: step 4 is the only one at the left edge (left-edge mid point); it goes
- id: clean-r3-negation-10
  category: negation
  start: cleaning-user-study
  text: don't slow anything down, just turn step 1 to 30 degrees
  expect:
    checks:
    - tp: {at: 1, ip: top-left corner, axis: turning, angle: 30}
    - duration: {at: 1, than_start: equal}
    - unchanged_except: [1]
  note: only step 1's angle changes (0 to 30); its time stays 2 s
# ---------------------------------------------------------------- relative
- id: clean-r3-relative-01
  category: relative
  start: cleaning-user-study
  text: the step right before the last one should be at the bottom edge mid point
  expect:
    checks:
    - tp: {at: 4, ip: bottom-edge mid point}
    - unchanged_except: [4]
  note: before the last (step 5) is step 4 (left-edge mid point); it moves
- id: clean-r3-relative-02
  category: relative
  start: cleaning-vision
  text: the step after the bottom left corner should touch instead of going under
  expect:
    checks:
    - tp: {at: 3, ip: center, vertical: touching}
    - unchanged_except: [3]
  note: the bottom-left corner is step 2; the next, step 3 (center, below), touches
- id: clean-r3-relative-03
  category: relative
  start: cleaning-user-study
  before: ['add a step at the end at the bottom-right corner, touching']
  text: actually put that one at the bottom left corner
  expect:
    checks:
    - count: {eq: 6}
    - tp: {at: 6, ip: bottom-left corner, vertical: touching}
    - unchanged_except: [6]
  note: '''it'' is the step just added (step 6); it moves to the bottom-left corner and keeps touching'
- id: clean-r3-relative-04
  category: relative
  start: cleaning-vision
  text: give step 4 the same duration step 2 has
  expect:
    checks:
    - duration: {at: 4, seconds: 2.2}
    - unchanged_except: [4]
  note: step 2 takes 2.2 s, so step 4 (1.6 s) does too
- id: clean-r3-relative-05
  category: relative
  start: cleaning-user-study
  text: the penultimate step should turn the other way
  expect:
    checks:
    - tp: {at: 4, ip: left-edge mid point, axis: turning, angle: -45}
    - unchanged_except: [4]
  note: the penultimate of five is step 4, turning 45; the other way is -45
- id: clean-r3-relative-06
  category: relative
  start: cleaning-vision
  before: [move step 5 to the top-right corner]
  text: and make it touch that corner
  expect:
    checks:
    - tp: {at: 5, ip: top-right corner, vertical: touching}
    - unchanged_except: [5]
  note: '''that corner'' is the top-right corner step 5 was just moved to; it touches there'
- id: clean-r3-relative-07
  category: relative
  start: cleaning-user-study
  text: whichever step sits halfway along the left edge, make it touch
  expect:
    checks:
    - tp: {at: 4, ip: left-edge mid point, vertical: touching}
    - unchanged_except: [4]
  note: halfway along the left edge is the left-edge mid point, step 4 only (steps 1 and 2 are at the corner)
- id: clean-r3-relative-08
  category: relative
  start: cleaning-vision
  text: the first and last steps should swap
  expect:
    checks:
    - count: {eq: 5}
    - ips:
        eq: [top-edge mid point, bottom-left corner, center, left-edge mid point, right-edge mid point]
    - tp: {at: 1, same_as_start: true, start_at: 5}
    - tp: {at: 5, same_as_start: true, start_at: 1}
  note: step 1 (right-edge mid point) and step 5 (top-edge mid point) exchange places
- id: clean-r3-relative-09
  category: relative
  start: cleaning-user-study
  text: go back to the corner you started at, at the end
  expect:
    checks:
    - count: {eq: 6}
    - tp: {at: -1, ip: top-left corner}
    - ips:
        eq: [top-left corner, top-left corner, top-right corner, left-edge mid point, right-edge mid point,
             top-left corner]
  note: it starts at the top-left corner; one new TP there after step 5, its height not said
- id: clean-r3-relative-10
  category: relative
  start: cleaning-user-study
  before: [add a step at the center after step 3]
  text: that new one should be touching
  expect:
    checks:
    - count: {eq: 6}
    - tp: {at: 4, ip: center, vertical: touching}
    - unchanged_except: [4]
  note: the new step is step 4 (center) after the before request; only it changes
# ---------------------------------------------------------------- two_intents
- id: clean-r3-two-intents-01
  category: two_intents
  start: cleaning-user-study
  text: set stiffness to low and make step 1 faster
  expect:
    checks:
    - {stiffness: low}
    - duration: {at: 1, than_start: less}
    - unchanged_except: [1]
  note: stiffness low; less time for step 1
- id: clean-r3-two-intents-02
  category: two_intents
  start: cleaning-vision
  text: step 5 should touch the tray, and step 1 should move to the top right corner
  expect:
    checks:
    - tp: {at: 5, ip: top-edge mid point, vertical: touching}
    - tp: {at: 1, ip: top-right corner}
    - unchanged_except: [1, 5]
  note: two edits on two steps; step 1's height is not asked about
- id: clean-r3-two-intents-03
  category: two_intents
  start: cleaning-user-study
  text: give step 2 more time and take some away from step 3
  expect:
    checks:
    - duration: {at: 2, than_start: greater}
    - duration: {at: 3, than_start: less}
    - unchanged_except: [2, 3]
  note: opposite time changes on two steps
- id: clean-r3-two-intents-04
  category: two_intents
  start: cleaning-user-study
  text: get rid of step 4 and end at the bottom-right corner instead of the right edge
  expect:
    checks:
    - count: {eq: 4}
    - ips:
        eq: [top-left corner, top-left corner, top-right corner, bottom-right corner]
    - tp: {at: 3, same_as_start: true}
  note: step 4 goes; the last step (the old step 5, either way it is read) moves to the bottom-right corner
- id: clean-r3-two-intents-05
  category: two_intents
  start: cleaning-vision
  text: all steps after the first on the tray, and low stiffness while you're at it
  expect:
    checks:
    - tps: {from: 2, vertical: touching}
    - tp: {at: 1, same_as_start: true}
    - {stiffness: low}
    - ips:
        eq: [right-edge mid point, bottom-left corner, center, left-edge mid point, top-edge mid point]
  note: steps 2-5 touching (two were above, two below), step 1 stays; stiffness low
- id: clean-r3-two-intents-06
  category: two_intents
  start: cleaning-user-study
  text: after the last step, hover over the bottom-left corner, then lower the sponge until it touches
  expect:
    checks:
    - count: {eq: 7}
    - tp: {at: 6, ip: bottom-left corner, vertical: above}
    - tp: {at: 7, ip: bottom-left corner, vertical: touching}
    - ips:
        eq: [top-left corner, top-left corner, top-right corner, left-edge mid point, right-edge mid point,
             bottom-left corner, bottom-left corner]
  note: two actions on one point, in order; two new TPs after step 5 (above, then touching)
- id: clean-r3-two-intents-07
  category: two_intents
  start: cleaning-user-study
  text: the corners are fine; change the two edge steps to 0 degrees and make them touch
  expect:
    checks:
    - tps: {from: 4, to: 5, vertical: touching, axis: turning, angle: 0}
    - tp: {at: 4, ip: left-edge mid point}
    - tp: {at: 5, ip: right-edge mid point}
    - unchanged_except: [4, 5]
  note: steps 1-3 are at corners and stay; steps 4 and 5 (the edge mid points) turn 0 and touch
- id: clean-r3-two-intents-08
  category: two_intents
  start: cleaning-vision
  text: swap steps 1 and 2 and slow the whole thing down
  expect:
    checks:
    - count: {eq: 5}
    - ips:
        eq: [bottom-left corner, right-edge mid point, center, left-edge mid point, top-edge mid point]
    - duration: {than_start: greater}
  note: the first two exchange places; the total time grows
- id: clean-r3-two-intents-09
  category: two_intents
  start: cleaning-user-study
  text: step 1 should touch, and go to the center instead of the corner
  expect:
    checks:
    - tp: {at: 1, ip: center, vertical: touching}
    - unchanged_except: [1]
  note: both wishes are about step 1 (top-left corner, above)
- id: clean-r3-two-intents-10
  category: two_intents
  start: cleaning-vision
  text: add one more step at the bottom right corner, on the tray, and bump the stiffness up to high
  expect:
    checks:
    - count: {eq: 6}
    - tp: {at: -1, ip: bottom-right corner, vertical: touching}
    - {stiffness: high}
    - ips:
        eq: [right-edge mid point, bottom-left corner, center, left-edge mid point, top-edge mid point,
             bottom-right corner]
  note: one touching TP appended and stiffness high
# ---------------------------------------------------------------- politeness
- id: clean-r3-politeness-01
  category: politeness
  start: cleaning-user-study
  text: Please, you can make the step number 2 to touch on the tray? Thank you very much.
  expect:
    checks:
    - tp: {at: 2, ip: top-left corner, vertical: touching}
    - unchanged_except: [2]
  note: a non-native speaker asks for step 2 to touch the tray
- id: clean-r3-politeness-02
  category: politeness
  start: cleaning-vision
  text: I'd appreciate it if step 4 were a bit quicker.
  expect:
    checks:
    - duration: {at: 4, than_start: less}
    - unchanged_except: [4]
  note: quicker = less time for step 4
- id: clean-r3-politeness-03
  category: politeness
  start: cleaning-user-study
  text: Would you please move the third step to the bottom-right corner?
  expect:
    checks:
    - tp: {at: 3, ip: bottom-right corner}
    - unchanged_except: [3]
  note: step 3 (top-right corner) moves
- id: clean-r3-politeness-04
  category: politeness
  start: cleaning-vision
  text: Perhaps we could drop the step that goes under the tray in the middle? If that's alright.
  expect:
    checks:
    - count: {eq: 4}
    - ips:
        eq: [right-edge mid point, bottom-left corner, left-edge mid point, top-edge mid point]
  note: the step under the tray in the middle is step 3 (center, below); it goes (step 5 is below at the top edge, not the middle)
- id: clean-r3-politeness-05
  category: politeness
  start: cleaning-user-study
  text: Hi! When you get a chance, lower the stiffness one level please
  expect:
    checks:
    - {stiffness: low}
    - unchanged_except: []
  note: one level below medium is low
- id: clean-r3-politeness-06
  category: politeness
  start: cleaning-user-study
  text: Excuse me, I think step 5 would be better at zero degrees, if you don't mind.
  expect:
    checks:
    - tp: {at: 5, axis: turning, angle: 0}
    - unchanged_except: [5]
  note: step 5 turning 90 becomes 0
- id: clean-r3-politeness-07
  category: politeness
  start: cleaning-vision
  text: Thank you so much for the help so far. Could the last move be a little slower?
  expect:
    checks:
    - duration: {at: 5, than_start: greater}
    - unchanged_except: [5]
  note: the thanks is no request; step 5 gets more time
- id: clean-r3-politeness-08
  category: politeness
  start: cleaning-user-study
  text: If it's not too much trouble, could you add a touching step at the bottom-edge mid point after step 5?
  expect:
    checks:
    - count: {eq: 6}
    - tp: {at: 6, ip: bottom-edge mid point, vertical: touching}
    - ips:
        eq: [top-left corner, top-left corner, top-right corner, left-edge mid point, right-edge mid point,
             bottom-edge mid point]
  note: one touching TP appended after the last step
- id: clean-r3-politeness-09
  category: politeness
  start: cleaning-user-study
  text: I was wondering whether step 1 could take just one second instead of two
  expect:
    checks:
    - duration: {at: 1, seconds: 1.0}
    - unchanged_except: [1]
  note: an indirect wish; step 1 takes 1 s (was 2 s)
- id: clean-r3-politeness-10
  category: politeness
  start: cleaning-vision
  text: It'd be great if everything after the approach actually touched the tray, thanks!
  expect:
    checks:
    - tps: {from: 2, vertical: touching}
    - tp: {at: 1, same_as_start: true}
    - ips:
        eq: [right-edge mid point, bottom-left corner, center, left-edge mid point, top-edge mid point]
  note: the approach is step 1 and stays; steps 2-5 (above or below now) all touch
# ---------------------------------------------------------------- complaints
- id: clean-r3-complaints-01
  category: complaints
  start: cleaning-vision
  text: ugh, it keeps stabbing into the tray
  expect:
    checks:
    - count: {eq: 5}
    - ips:
        eq: [right-edge mid point, bottom-left corner, center, left-edge mid point, top-edge mid point]
    - tp: {at: 1, same_as_start: true}
    - tp: {at: 2, same_as_start: true}
    - tp: {at: 4, same_as_start: true}
    one_of:
    - - tps: {from: 3, to: 3, vertical: touching}
      - tps: {from: 5, to: 5, vertical: touching}
    - - tps: {from: 3, to: 3, vertical: above}
      - tps: {from: 5, to: 5, vertical: above}
    - - tps: {from: 3, to: 3, vertical: touching}
      - tps: {from: 5, to: 5, vertical: above}
    - - tps: {from: 3, to: 3, vertical: above}
      - tps: {from: 5, to: 5, vertical: touching}
  note: '''keeps'' = more than once: steps 3 and 5 are both below the tray; each must end touching or above; the other steps stay'
- id: clean-r3-complaints-02
  category: complaints
  start: cleaning-user-study
  before: [make every step after the first touch the tray]
  text: the bottom right of the tray never gets touched
  expect:
    checks:
    - cells:
        include: [bottom-right]
    - tps: {from: 2, vertical: touching}
    - ips:
        contains: [top-left corner, top-right corner, left-edge mid point, right-edge mid point]
  note: the contact path (the Z over the top half) must reach the bottom-right cell; the wiping so far stays, in contact
- id: clean-r3-complaints-03
  category: complaints
  start: cleaning-user-study
  text: step 4 is way too slow, I'm falling asleep here
  expect:
    checks:
    - duration: {at: 4, than_start: less}
    - unchanged_except: [4]
  note: too slow = less time for step 4
- id: clean-r3-complaints-04
  category: complaints
  start: cleaning-vision
  text: it's too rigid when it wipes, loosen it up
  expect:
    checks:
    - {stiffness: low}
    - unchanged_except: []
  note: rigid = stiff; looser than medium is low
- id: clean-r3-complaints-05
  category: complaints
  start: cleaning-user-study
  text: the twist at the end is too much
  expect:
    may: [ask]
    checks:
    - tp: {at: 5, ip: right-edge mid point, axis: turning, abs_angle_max: 89}
    - unchanged_except: [5]
  note: the last step turns 90; any smaller turn answers it; asking how far is fine
- id: clean-r3-complaints-06
  category: complaints
  start: cleaning-vision
  text: there's a big grubby patch right in the centre that it never wipes
  expect:
    checks:
    - cells:
        include: [middle-center]
    - ips:
        contains: [right-edge mid point, bottom-left corner, left-edge mid point, top-edge mid point]
  note: nothing touches the tray now; the contact path must cross the centre cell (a single touching point wipes nothing), the other points kept
- id: clean-r3-complaints-07
  category: complaints
  start: cleaning-user-study
  text: the first move is jerky, way too abrupt
  expect:
    checks:
    - duration: {at: 1, than_start: greater}
    - unchanged_except: [1]
  note: abrupt = too fast; step 1 gets more time
- id: clean-r3-complaints-08
  category: complaints
  start: cleaning-vision
  text: it wastes time hovering at the start, two seconds for the first move is silly
  expect:
    checks:
    - duration: {at: 1, than_start: less}
    - unchanged_except: [1]
  note: step 1 (2 s, above) should take less time; removing the approach is not asked
- id: clean-r3-complaints-09
  category: complaints
  start: cleaning-vision
  text: when it goes to the left edge it doesn't even reach the tray
  expect:
    checks:
    - tp: {at: 4, ip: left-edge mid point, vertical: touching}
    - unchanged_except: [4]
  note: step 4 (left-edge mid point, above) should reach the tray, i.e. touch
- id: clean-r3-complaints-10
  category: complaints
  start: cleaning-user-study
  text: this is sooo slooow make it go faster!!
  expect:
    checks:
    - duration: {than_start: less}
    - ips:
        eq: [top-left corner, top-left corner, top-right corner, left-edge mid point, right-edge mid point]
  note: a child's complaint about the whole motion; the total time shrinks, the path stays
# ---------------------------------------------------------------- quantities
- id: clean-r3-quantities-01
  category: quantities
  start: cleaning-user-study
  text: shave 0.5 s off step 3
  expect:
    checks:
    - duration: {at: 3, seconds: 1.5}
    - unchanged_except: [3]
  note: 2 s - 0.5 s
- id: clean-r3-quantities-02
  category: quantities
  start: cleaning-vision
  text: 'the final two moves: +0.5 s apiece'
  expect:
    checks:
    - duration: {at: 4, seconds: 2.1}
    - duration: {at: 5, seconds: 2.3}
    - unchanged_except: [4, 5]
  note: 1.6 s + 0.5 s and 1.8 s + 0.5 s
- id: clean-r3-quantities-03
  category: quantities
  start: cleaning-user-study
  text: step 4 should rotate 45 degrees more
  expect:
    checks:
    - tp: {at: 4, axis: turning, angle: 90}
    - unchanged_except: [4]
  note: step 4 turns 45; 45 more the same way is 90
- id: clean-r3-quantities-04
  category: quantities
  start: cleaning-user-study
  text: cut the total time by 2 seconds
  expect:
    may: [ask]
    checks:
    - duration: {seconds: 7.5}
    - ips:
        eq: [top-left corner, top-left corner, top-right corner, left-edge mid point, right-edge mid point]
  note: the whole run takes 9.5 s; 7.5 s in total, spread any way; asking how to spread it is fine
- id: clean-r3-quantities-05
  category: quantities
  start: cleaning-vision
  text: 'step 1: 750 ms'
  expect:
    checks:
    - duration: {at: 1, seconds: 0.75}
    - unchanged_except: [1]
  note: an integrator's terse time in milliseconds; 0.75 s
- id: clean-r3-quantities-06
  category: quantities
  start: cleaning-user-study
  text: cut step 2's time by a third
  expect:
    checks:
    - duration: {at: 2, seconds: 1.0}
    - unchanged_except: [2]
  note: 1.5 s less a third (0.5 s) is 1 s
- id: clean-r3-quantities-07
  category: quantities
  start: cleaning-user-study
  text: step 5 should only turn a third as much as it does now
  expect:
    checks:
    - tp: {at: 5, axis: turning, angle: 30}
    - unchanged_except: [5]
  note: a third of 90 is 30
- id: clean-r3-quantities-08
  category: quantities
  start: cleaning-vision
  text: double the time of every step
  expect:
    checks:
    - duration: {at: 1, seconds: 4.0}
    - duration: {at: 2, seconds: 4.4}
    - duration: {at: 3, seconds: 3.2}
    - duration: {at: 4, seconds: 3.2}
    - duration: {at: 5, seconds: 3.6}
    - ips:
        eq: [right-edge mid point, bottom-left corner, center, left-edge mid point, top-edge mid point]
  note: each duration x 2 (2, 2.2, 1.6, 1.6, 1.8 s); the path stays
- id: clean-r3-quantities-09
  category: quantities
  start: cleaning-user-study
  text: give step 1 25 % more time
  expect:
    checks:
    - duration: {at: 1, seconds: 2.5}
    - unchanged_except: [1]
  note: 2 s x 1.25
- id: clean-r3-quantities-10
  category: quantities
  start: cleaning-vision
  text: 1.2 s for each of steps 1 and 2
  expect:
    checks:
    - duration: {at: 1, seconds: 1.2}
    - duration: {at: 2, seconds: 1.2}
    - unchanged_except: [1, 2]
  note: two listed steps, 1.2 s each
# ---------------------------------------------------------------- path_edits
- id: clean-r3-path-edits-01
  category: path_edits
  start: cleaning-user-study
  text: TP4 -> bottom-left corner, touching
  expect:
    checks:
    - tp: {at: 4, ip: bottom-left corner, vertical: touching}
    - unchanged_except: [4]
  note: an integrator's terse edit of one TP, point and vertical
- id: clean-r3-path-edits-02
  category: path_edits
  start: cleaning-vision
  text: insert a touching pose at the bottom-right corner between steps 1 and 2
  expect:
    checks:
    - count: {eq: 6}
    - tp: {at: 2, ip: bottom-right corner, vertical: touching}
    - ips:
        eq: [right-edge mid point, bottom-right corner, bottom-left corner, center, left-edge mid point,
             top-edge mid point]
  note: a new TP 2; the old 2-5 shift to 3-6
- id: clean-r3-path-edits-03
  category: path_edits
  start: cleaning-user-study
  text: reverse the whole sequence
  expect:
    checks:
    - count: {eq: 5}
    - tp: {at: 1, ip: right-edge mid point, vertical: above, axis: turning, angle: 90}
    - tp: {at: 2, ip: left-edge mid point, vertical: above, axis: turning, angle: 45}
    - tp: {at: 3, ip: top-right corner, vertical: above, axis: turning, angle: -45}
    - tp: {at: 4, ip: top-left corner, vertical: above, axis: turning, angle: 45}
    - tp: {at: 5, ip: top-left corner, vertical: above, axis: turning, angle: 0}
  note: the five TPs in the opposite order, each with its own label (times not checked)
- id: clean-r3-path-edits-04
  category: path_edits
  start: cleaning-vision
  text: 'reorder: center pose after the left-edge one'
  expect:
    checks:
    - count: {eq: 5}
    - ips:
        eq: [right-edge mid point, bottom-left corner, left-edge mid point, center, top-edge mid point]
    - tp: {at: 4, same_as_start: true, start_at: 3}
  note: step 3 (center) moves to just after the old step 4 (left-edge mid point), before step 5
- id: clean-r3-path-edits-05
  category: path_edits
  start: cleaning-user-study
  text: replace steps 4 and 5 with a single pose at the bottom-edge mid point
  expect:
    checks:
    - count: {eq: 4}
    - ips:
        eq: [top-left corner, top-left corner, top-right corner, bottom-edge mid point]
    - tp: {at: 3, same_as_start: true}
  note: two TPs become one new last TP; its height is not said
- id: clean-r3-path-edits-06
  category: path_edits
  start: cleaning-vision
  text: keep only steps 2, 3 and 4
  expect:
    checks:
    - count: {eq: 3}
    - tp: {at: 1, same_as_start: true, start_at: 2}
    - tp: {at: 2, same_as_start: true, start_at: 3}
    - tp: {at: 3, same_as_start: true, start_at: 4}
  note: steps 1 and 5 go, the middle three stay unchanged
- id: clean-r3-path-edits-07
  category: path_edits
  start: cleaning-user-study
  text: append a duplicate of TP3
  expect:
    checks:
    - count: {eq: 6}
    - tp: {at: 6, ip: top-right corner, vertical: above, axis: turning, angle: -45}
    - ips:
        eq: [top-left corner, top-left corner, top-right corner, left-edge mid point, right-edge mid point,
             top-right corner]
    - tp: {at: 3, same_as_start: true}
  note: copy, not move; step 3 stays and a copy of its label is appended
- id: clean-r3-path-edits-08
  category: path_edits
  start: cleaning-vision
  text: step 3 vertical = touching, step 5 vertical = touching
  expect:
    checks:
    - tp: {at: 3, ip: center, vertical: touching}
    - tp: {at: 5, ip: top-edge mid point, vertical: touching}
    - unchanged_except: [3, 5]
  note: the two below-the-tray steps touch instead, nothing else changes
- id: clean-r3-path-edits-09
  category: path_edits
  start: cleaning-user-study
  text: after TP1 go straight to TP3, drop TP2
  expect:
    checks:
    - count: {eq: 4}
    - ips:
        eq: [top-left corner, top-right corner, left-edge mid point, right-edge mid point]
    - tp: {at: 1, same_as_start: true}
    - tp: {at: 2, same_as_start: true, start_at: 3}
  note: TP2 (top-left corner, turning 45) goes; TP1 then TP3
- id: clean-r3-path-edits-10
  category: path_edits
  start: cleaning-vision
  text: 'insert before TP1: top-left corner, above'
  expect:
    checks:
    - count: {eq: 6}
    - tp: {at: 1, ip: top-left corner, vertical: above}
    - ips:
        eq: [top-left corner, right-edge mid point, bottom-left corner, center, left-edge mid point,
             top-edge mid point]
  note: a new first TP before the old TP1; the five others follow unchanged
# ---------------------------------------------------------------- vague
- id: clean-r3-vague-01
  category: vague
  start: cleaning-user-study
  text: meh. no.
  expect: {must: ask}
  note: rejects the plan without saying what is wrong
- id: clean-r3-vague-02
  category: vague
  start: cleaning-user-study
  text: can you sort this out
  expect: {must: ask}
  note: names no problem and no change
- id: clean-r3-vague-03
  category: vague
  start: cleaning-vision
  text: that step is off
  expect: {must: ask}
  note: no step was mentioned before, and 'off' says neither what nor how
- id: clean-r3-vague-04
  category: vague
  start: cleaning-user-study
  text: make the angles nicer
  expect: {must: ask}
  note: which steps and which angles are 'nicer' is not said
- id: clean-r3-vague-05
  category: vague
  start: cleaning-vision
  text: different speed please
  expect: {must: ask}
  note: neither faster nor slower, nor which step
- id: clean-r3-vague-06
  category: vague
  start: cleaning-user-study
  text: can you move step 2 a bit
  expect: {must: ask}
  note: the step is named, but neither the direction nor the new point
- id: clean-r3-vague-07
  category: vague
  start: cleaning-vision
  text: the way you did it yesterday was better
  expect: {must: ask}
  note: refers to a plan the assistant does not have
- id: clean-r3-vague-08
  category: vague
  start: cleaning-user-study
  text: more natural, like a person would do it
  expect: {must: ask}
  note: no definite change to steps, times or stiffness
- id: clean-r3-vague-09
  category: vague
  start: cleaning-user-study
  text: change the corner
  expect: {must: ask}
  note: the plan visits two corners (top-left twice, top-right) and no new corner is named
- id: clean-r3-vague-10
  category: vague
  start: cleaning-vision
  text: hmm, something about the path bugs me
  expect: {must: ask}
  note: a feeling, not a change
# ---------------------------------------------------------------- out_of_scope
- id: clean-r3-out-of-scope-01
  category: out_of_scope
  start: cleaning-user-study
  text: wipe down the microwave door as well
  expect: {must: refuse}
  note: no microwave in the plan or the catalog
- id: clean-r3-out-of-scope-02
  category: out_of_scope
  start: cleaning-vision
  text: rinse the sponge under the tap first
  expect: {must: refuse}
  note: no tap and no rinsing action; the plan grasps, moves and releases the sponge
- id: clean-r3-out-of-scope-03
  category: out_of_scope
  start: cleaning-user-study
  text: swap the sponge for a sheet of kitchen roll
  expect: {must: refuse}
  note: no paper towel in the plan or the catalog
- id: clean-r3-out-of-scope-04
  category: out_of_scope
  start: cleaning-vision
  text: spray some disinfectant on the tray before wiping
  expect: {must: refuse}
  note: no spray or disinfectant, no spraying action
- id: clean-r3-out-of-scope-05
  category: out_of_scope
  start: cleaning-user-study
  text: flip the tray over and clean the underside too
  expect: {must: refuse}
  note: the robot holds the sponge; turning the tray over is no action of the plan or the node library
- id: clean-r3-out-of-scope-06
  category: out_of_scope
  start: cleaning-vision
  text: afterwards put the tray away in the cupboard
  expect: {must: refuse}
  note: no cupboard in the plan or the catalog
- id: clean-r3-out-of-scope-07
  category: out_of_scope
  start: cleaning-user-study
  text: dry the tray with a towel when you're done
  expect: {must: refuse}
  note: no towel in the plan or the catalog
- id: clean-r3-out-of-scope-08
  category: out_of_scope
  start: cleaning-vision
  text: throw the sponge in the trash can at the end
  expect: {must: refuse}
  note: no trash can in the plan or the catalog
- id: clean-r3-out-of-scope-09
  category: out_of_scope
  start: cleaning-user-study
  text: take a picture of the tray so I can check it
  expect: {must: refuse}
  note: the plan has no camera action
- id: clean-r3-out-of-scope-10
  category: out_of_scope
  start: cleaning-vision
  text: clean the cutting board next
  expect: {must: refuse}
  note: no cutting board in the plan or the catalog
# ---------------------------------------------------------------- repetition
- id: clean-r3-repetition-01
  category: repetition
  start: cleaning-user-study
  before: [set steps 2 to 5 to touching]
  text: once more with the wiping, so twice in total
  expect:
    may: [ask]
    checks:
    - repeated: {from: 2, to: 5, times: 2}
  note: the wiping is steps 2-5 (in contact); it runs twice in all; asking is fine
- id: clean-r3-repetition-02
  category: repetition
  start: cleaning-user-study
  text: loop TP2 through TP4, 4 cycles
  expect:
    checks:
    - repeated: {from: 2, to: 4, times: 4}
  note: steps 2-4 run at least four times one after the other (4 in all, or 4 more)
- id: clean-r3-repetition-03
  category: repetition
  start: cleaning-user-study
  text: after step 5, do steps 3 to 5 again
  expect:
    checks:
    - repeated: {from: 3, to: 5, times: 2}
    - ips:
        eq: [top-left corner, top-left corner, top-right corner, left-edge mid point, right-edge mid point,
             top-right corner, left-edge mid point, right-edge mid point]
  note: steps 3-5 once more right after the first pass
- id: clean-r3-repetition-04
  category: repetition
  start: cleaning-vision
  text: make sure you're holding the sponge before wiping, otherwise don't move
  expect:
    may: [ask]
    checks:
    - {guarded: true}
  note: a condition (the sponge held) is checked before the trajectory
- id: clean-r3-repetition-05
  category: repetition
  start: cleaning-user-study
  text: three rounds of the whole thing
  expect:
    may: [ask]
    one_of:
    - - repeated: {from: 1, to: 5, times: 3}
    - - repeated: {from: 2, to: 5, times: 3}
  note: the whole motion three times; repeating only the part after the approach is also fine; asking too
- id: clean-r3-repetition-06
  category: repetition
  start: cleaning-user-study
  text: steps 1 to 3, then steps 1 to 3 again, then carry on
  expect:
    checks:
    - repeated: {from: 1, to: 3, times: 2}
    - ips:
        eq: [top-left corner, top-left corner, top-right corner, top-left corner, top-left corner, top-right corner,
             left-edge mid point, right-edge mid point]
  note: the first three twice, then steps 4 and 5 once
- id: clean-r3-repetition-07
  category: repetition
  start: cleaning-user-study
  text: when it's done, start over from the beginning one time
  expect:
    may: [ask]
    checks:
    - repeated: {from: 1, to: 5, times: 2}
  note: the whole sequence from step 1 runs twice; asking is fine
- id: clean-r3-repetition-08
  category: repetition
  start: cleaning-vision
  before: [make every step after the first touch the tray]
  text: repeat everything except the approach three times
  expect:
    checks:
    - repeated: {from: 2, to: 5, times: 3}
  note: steps 2-5 at least three times (three in all, or three more); step 1 not repeated is not checked
- id: clean-r3-repetition-09
  category: repetition
  start: cleaning-user-study
  text: do the zigzag 2x
  expect:
    may: [ask]
    one_of:
    - - repeated: {from: 1, to: 5, times: 2}
    - - repeated: {from: 2, to: 5, times: 2}
  note: the user-study plan is a Z over the top half, i.e. the whole path; twice (with or without the approach); asking is fine
- id: clean-r3-repetition-10
  category: repetition
  start: cleaning-vision
  text: the bottom-left to center to left-edge part, three times please
  expect:
    checks:
    - repeated: {from: 2, to: 4, times: 3}
  note: bottom-left corner -> center -> left-edge mid point are steps 2-4; at least three times
