# replan paraphrase suite, round 6: cleaning a tray with a sponge (all 130 cases; the source).
# Written on 2026-12-16, after rounds 1 to 5 had been used up, by a helper who had not read the
# interpreter (src/replan/refine/) nor its tests and did not run it (or any backend) on these
# requests. New sentences, not rewordings of rounds 1 to 5.
# split_cleaning.py splits this file into dev/cleaning.yaml and heldout/cleaning.yaml: each category's
# 10 cases shuffled with one random.Random(20261221) (categories in the order of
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
seed: 20261221
round: 6
cases:
# ---------------------------------------------------------------- typos
- id: clean-r6-typos-01
  category: typos
  start: cleaning-user-study
  text: pls make stpe 4 touhc the tray
  expect:
    checks:
    - tp: {at: 4, ip: left-edge mid point, vertical: touching}
    - unchanged_except: [4]
  note: swapped letters ('stpe', 'touhc'); step 4 (left-edge mid point, above) comes down to touching, nothing else changes
- id: clean-r6-typos-02
  category: typos
  start: cleaning-vision
  text: get ridd of the final waypont
  expect:
    checks:
    - count: {eq: 4}
    - ips:
        eq: [right-edge mid point, bottom-left corner, center, left-edge mid point]
    - tp: {at: 3, same_as_start: true}
    - tp: {at: 4, same_as_start: true}
  note: dropped and swapped letters; the last step (top-edge mid point) goes, the four before it stay as they were
- id: clean-r6-typos-03
  category: typos
  start: cleaning-user-study
  text: set stiffnes to lowe for the hole wipe
  expect:
    checks:
    - {stiffness: low}
    - unchanged_except: []
  note: '''hole'' for ''whole'' (phonetic), ''lowe'' for ''low''; the wiping trajectory (medium) becomes low, no pose changes'
- id: clean-r6-typos-04
  category: typos
  start: cleaning-vision
  text: step 2 shuold be 3 secnds insted
  expect:
    checks:
    - duration: {at: 2, seconds: 3.0}
    - tp: {at: 2, ip: bottom-left corner, vertical: above, angle: 0}
    - unchanged_except: [2]
  note: 'step 2 (bottom-left corner, 2.2 s) takes 3 s; its pose and the other steps stay'
- id: clean-r6-typos-05
  category: typos
  start: cleaning-user-study
  text: chnage step 5 from the rihgt edge to the botom right cornr
  expect:
    checks:
    - tp: {at: 5, ip: bottom-right corner, vertical: above}
    - unchanged_except: [5]
  note: step 5 is at the right-edge mid point; only its point changes, to the bottom-right corner (still above)
- id: clean-r6-typos-06
  category: typos
  start: cleaning-vision
  text: step 3 is to low, put it on the surfce not under it
  expect:
    checks:
    - tp: {at: 3, ip: center, vertical: touching}
    - unchanged_except: [3]
  note: '''to low'' for ''too low''; step 3 is below the tray at the centre; it should touch the surface'
- id: clean-r6-typos-07
  category: typos
  start: cleaning-user-study
  text: trun step 2 by 90 degres instaed of 45
  expect:
    checks:
    - tp: {at: 2, ip: top-left corner, vertical: above, axis: turning, angle: 90}
    - unchanged_except: [2]
  note: step 2 turns 45; it turns 90 instead, at the same point
- id: clean-r6-typos-08
  category: typos
  start: cleaning-vision
  text: ad a steep at the bottem right coner of the try at the end
  expect:
    checks:
    - count: {eq: 6}
    - ips:
        eq: [right-edge mid point, bottom-left corner, center, left-edge mid point, top-edge mid point, bottom-right corner]
    - tp: {at: 5, same_as_start: true}
  note: phone autocorrect 'steep' (step) and 'try' (tray); one new step at the bottom-right corner after the five there are; its height is not said, so it is not checked
- id: clean-r6-typos-09
  category: typos
  start: cleaning-user-study
  text: make evrything toching the tray exept the frist one
  expect:
    checks:
    - count: {eq: 5}
    - tps: {from: 2, to: 5, vertical: touching}
    - tp: {at: 1, same_as_start: true}
    - ips:
        eq: [top-left corner, top-left corner, top-right corner, left-edge mid point, right-edge mid point]
  note: steps 2 to 5 come down to touching; step 1 stays above as it is
- id: clean-r6-typos-10
  category: typos
  start: cleaning-vision
  text: slow donw step 4 a bit its to fast
  expect:
    checks:
    - duration: {at: 4, than_start: greater}
    - tp: {at: 4, ip: left-edge mid point, vertical: above}
    - unchanged_except: [4]
  note: step 4 (1.6 s) takes longer; nothing else changes
# ---------------------------------------------------------------- speech
- id: clean-r6-speech-01
  category: speech
  start: cleaning-user-study
  text: uh so can you like put step three down on the tray you know so it actually touches
  expect:
    checks:
    - tp: {at: 3, ip: top-right corner, vertical: touching}
    - unchanged_except: [3]
  note: step 3 (top-right corner, above) touches the tray; nothing else changes
- id: clean-r6-speech-02
  category: speech
  start: cleaning-vision
  text: okay um the the second step make it uh two seconds no wait one and a half seconds
  expect:
    checks:
    - duration: {at: 2, seconds: 1.5}
    - unchanged_except: [2]
  note: the speaker corrects two seconds to one and a half; step 2 (2.2 s) takes 1.5 s
- id: clean-r6-speech-03
  category: speech
  start: cleaning-user-study
  text: yeah so the stiff nest i want it low like really soft
  expect:
    checks:
    - {stiffness: low}
    - unchanged_except: []
  note: '''stiff nest'' is a transcription of ''stiffness''; low is the softest level; no pose changes'
- id: clean-r6-speech-04
  category: speech
  start: cleaning-vision
  text: so um get rid of step for the one at the left edge
  expect:
    checks:
    - count: {eq: 4}
    - ips:
        eq: [right-edge mid point, bottom-left corner, center, top-edge mid point]
    - tp: {at: 4, same_as_start: true, start_at: 5}
  note: '''step for'' is ''step four'' misheard, and step 4 is the left-edge one, so both readings agree: it goes'
- id: clean-r6-speech-05
  category: speech
  start: cleaning-user-study
  text: and then after the last one uh go to the middle of the tray like the center and touch it
  expect:
    checks:
    - count: {eq: 6}
    - tp: {at: 6, ip: center, vertical: touching}
    - ips:
        eq: [top-left corner, top-left corner, top-right corner, left-edge mid point, right-edge mid point, center]
    - tp: {at: 5, same_as_start: true}
  note: one new step after step 5, touching the tray at the center
- id: clean-r6-speech-06
  category: speech
  start: cleaning-vision
  text: step five is going under the tray it should just touch it not go under
  expect:
    checks:
    - tp: {at: 5, ip: top-edge mid point, vertical: touching}
    - unchanged_except: [5]
  note: step 5 (top-edge mid point) is below; it should touch
- id: clean-r6-speech-07
  category: speech
  start: cleaning-user-study
  text: uh rotate step four to um zero degrees like no rotation
  expect:
    checks:
    - tp: {at: 4, ip: left-edge mid point, vertical: above, angle: 0}
    - unchanged_except: [4]
  note: step 4 turns 45; it gets turning 0
- id: clean-r6-speech-08
  category: speech
  start: cleaning-vision
  text: can you make the whole thing like faster you know it takes forever
  expect:
    checks:
    - duration: {than_start: less}
    - count: {eq: 5}
    - ips:
        eq: [right-edge mid point, bottom-left corner, center, left-edge mid point, top-edge mid point]
  note: the whole sequence (9.2 s) takes less time; the same five points
- id: clean-r6-speech-09
  category: speech
  start: cleaning-user-study
  text: move step one to the bottom left corner sorry i mean bottom right corner
  expect:
    checks:
    - tp: {at: 1, ip: bottom-right corner, vertical: above}
    - unchanged_except: [1]
  note: self-correction; step 1 moves to the bottom-right corner, not the bottom-left
- id: clean-r6-speech-10
  category: speech
  start: cleaning-vision
  text: so yeah step two put it at the um the center of the tray instead of the corner and uh keep everything else
  expect:
    checks:
    - tp: {at: 2, ip: center}
    - unchanged_except: [2]
  note: step 2 (bottom-left corner) moves to the center; everything else stays
# ---------------------------------------------------------------- number_words
- id: clean-r6-number-words-01
  category: number_words
  start: cleaning-user-study
  text: Step three, let it run for two and a half seconds rather than two.
  expect:
    checks:
    - duration: {at: 3, seconds: 2.5}
    - unchanged_except: [3]
  note: step 3 (2 s) takes 2.5 s
- id: clean-r6-number-words-02
  category: number_words
  start: cleaning-vision
  text: Turn the fourth step by thirty degrees.
  expect:
    checks:
    - tp: {at: 4, ip: left-edge mid point, vertical: above, axis: turning, abs_angle_min: 30, abs_angle_max: 30}
    - unchanged_except: [4]
  note: step 4 turns 0; turned by thirty degrees it turns 30 (the direction is not said, so -30 is right too)
- id: clean-r6-number-words-03
  category: number_words
  start: cleaning-user-study
  text: the fifth pose should rotate minus forty-five rather than ninety
  expect:
    checks:
    - tp: {at: 5, ip: right-edge mid point, angle: -45}
    - unchanged_except: [5]
  note: step 5 turns 90; it turns -45 instead
- id: clean-r6-number-words-04
  category: number_words
  start: cleaning-vision
  text: The opening move ought to last a full three seconds
  expect:
    checks:
    - duration: {at: 1, seconds: 3.0}
    - unchanged_except: [1]
  note: step 1 (2 s) takes 3 s
- id: clean-r6-number-words-05
  category: number_words
  start: cleaning-user-study
  text: scrap numbers two and three
  expect:
    checks:
    - count: {eq: 3}
    - ips:
        eq: [top-left corner, left-edge mid point, right-edge mid point]
    - tp: {at: 1, same_as_start: true}
    - tp: {at: 2, same_as_start: true, start_at: 4}
    - tp: {at: 3, same_as_start: true, start_at: 5}
  note: steps 2 and 3 go; steps 1, 4 and 5 stay as they were
- id: clean-r6-number-words-06
  category: number_words
  start: cleaning-vision
  text: half a second quicker on step two please
  expect:
    checks:
    - duration: {at: 2, seconds: 1.7}
    - unchanged_except: [2]
  note: step 2 takes 2.2 s; half a second less is 1.7 s
- id: clean-r6-number-words-07
  category: number_words
  start: cleaning-user-study
  text: stretch step one to twice what it is now
  expect:
    checks:
    - duration: {at: 1, seconds: 4.0}
    - unchanged_except: [1]
  note: step 1 takes 2 s; doubled, 4 s
- id: clean-r6-number-words-08
  category: number_words
  start: cleaning-vision
  text: 'the fifth: one point two seconds, not one point eight'
  expect:
    checks:
    - duration: {at: 5, seconds: 1.2}
    - unchanged_except: [5]
  note: an elliptic order; step 5 (1.8 s) takes 1.2 s
- id: clean-r6-number-words-09
  category: number_words
  start: cleaning-user-study
  text: a sixth waypoint please, centred on the tray and in contact with it
  expect:
    checks:
    - count: {eq: 6}
    - tp: {at: 6, ip: center, vertical: touching}
    - ips:
        eq: [top-left corner, top-left corner, top-right corner, left-edge mid point, right-edge mid point, center]
  note: there are five steps, so a sixth one comes at the end, at the center and touching it
- id: clean-r6-number-words-10
  category: number_words
  start: cleaning-vision
  text: all the steps, each one must be two second long
  expect:
    checks:
    - duration: {at: 1, seconds: 2.0}
    - duration: {at: 2, seconds: 2.0}
    - duration: {at: 3, seconds: 2.0}
    - duration: {at: 4, seconds: 2.0}
    - duration: {at: 5, seconds: 2.0}
    - ips:
        eq: [right-edge mid point, bottom-left corner, center, left-edge mid point, top-edge mid point]
  note: the durations are 2, 2.2, 1.6, 1.6 and 1.8 s; all become 2 s, the points stay
# ---------------------------------------------------------------- negation
- id: clean-r6-negation-01
  category: negation
  start: cleaning-user-study
  text: Don't touch step 1, but steps 2 to 5 should all be on the tray.
  expect:
    checks:
    - count: {eq: 5}
    - tp: {at: 1, same_as_start: true}
    - tps: {from: 2, to: 5, vertical: touching}
    - ips:
        eq: [top-left corner, top-left corner, top-right corner, left-edge mid point, right-edge mid point]
  note: '''don''t touch step 1'' reads as ''leave it alone'' or ''it must not touch the tray'': either way step 1 stays above as it is; steps 2 to 5 touch'
- id: clean-r6-negation-02
  category: negation
  start: cleaning-vision
  text: no more pushing through the tray at the centre, just resting on top is enough
  expect:
    checks:
    - tp: {at: 3, ip: center, vertical: touching}
    - unchanged_except: [3]
  note: step 3 (center) is below the tray; resting on top is touching
- id: clean-r6-negation-03
  category: negation
  start: cleaning-user-study
  text: not medium stiffness - high
  expect:
    checks:
    - {stiffness: high}
    - unchanged_except: []
  note: the stiffness is medium; the user wants high instead; no pose changes
- id: clean-r6-negation-04
  category: negation
  start: cleaning-vision
  text: leave out the right edge step
  expect:
    checks:
    - count: {eq: 4}
    - ips:
        eq: [bottom-left corner, center, left-edge mid point, top-edge mid point]
    - tp: {at: 1, same_as_start: true, start_at: 2}
    - tp: {at: 4, same_as_start: true, start_at: 5}
  note: step 1 is the only one at the right edge; it goes, the others stay
- id: clean-r6-negation-05
  category: negation
  start: cleaning-user-study
  text: no twisting on step 5 whatsoever
  expect:
    checks:
    - tp: {at: 5, ip: right-edge mid point, vertical: above, angle: 0}
    - unchanged_except: [5]
  note: step 5 turns 90; no rotation is turning 0
- id: clean-r6-negation-06
  category: negation
  start: cleaning-vision
  text: keep everything as it is except step 4, it shouldn't hover, it needs contact
  expect:
    checks:
    - tp: {at: 4, ip: left-edge mid point, vertical: touching}
    - unchanged_except: [4]
  note: step 4 is above the tray (hovers); in contact means touching; nothing else changes
- id: clean-r6-negation-07
  category: negation
  start: cleaning-user-study
  text: never lift the sponge off the tray after the first pose
  expect:
    checks:
    - count: {eq: 5}
    - tps: {from: 2, to: 5, vertical: touching}
    - ips:
        eq: [top-left corner, top-left corner, top-right corner, left-edge mid point, right-edge mid point]
  note: every pose after the first stays on the tray (touching); the first pose is not constrained
- id: clean-r6-negation-08
  category: negation
  start: cleaning-vision
  text: I don't want the bottom-left corner in there anymore
  expect:
    checks:
    - count: {eq: 4}
    - ips:
        eq: [right-edge mid point, center, left-edge mid point, top-edge mid point]
    - tp: {at: 2, same_as_start: true, start_at: 3}
  note: step 2 is the only bottom-left step; it goes
- id: clean-r6-negation-09
  category: negation
  start: cleaning-user-study
  text: step 2 isn't supposed to turn 45 degrees, make it the opposite way
  expect:
    checks:
    - tp: {at: 2, ip: top-left corner, axis: turning, angle: -45}
    - unchanged_except: [2]
  note: step 2 turns 45; the opposite way is -45
- id: clean-r6-negation-10
  category: negation
  start: cleaning-vision
  text: don't rush step 3 - three full seconds for it
  expect:
    checks:
    - duration: {at: 3, seconds: 3.0}
    - unchanged_except: [3]
  note: step 3 (1.6 s) gets 3 s
# ---------------------------------------------------------------- relative
- id: clean-r6-relative-01
  category: relative
  start: cleaning-user-study
  text: the step what comes after the first, more time please
  expect:
    checks:
    - duration: {at: 2, than_start: greater}
    - unchanged_except: [2]
  note: the step after the first is step 2 (1.5 s); it takes longer
- id: clean-r6-relative-02
  category: relative
  start: cleaning-vision
  text: the last one should touch rather than dig in
  expect:
    checks:
    - tp: {at: 5, ip: top-edge mid point, vertical: touching}
    - unchanged_except: [5]
  note: the last step (top-edge mid point) is below the tray (digs in); it should touch
- id: clean-r6-relative-03
  category: relative
  start: cleaning-user-study
  before: [add a step at the bottom-edge mid point at the end]
  text: make the new one press onto the tray
  expect:
    checks:
    - tp: {at: 6, ip: bottom-edge mid point}
    - unchanged_except: [6]
    one_of:
    - - tp: {at: 6, vertical: touching}
    - - tp: {at: 6, vertical: below}
  note: the new one is the step just added (TP6, bottom-edge mid point); pressing onto the tray is touching, or below to press harder
- id: clean-r6-relative-04
  category: relative
  start: cleaning-vision
  before: [move step 2 to the bottom-right corner]
  text: now put that one down onto the surface
  expect:
    checks:
    - tp: {at: 2, ip: bottom-right corner, vertical: touching}
    - unchanged_except: [2]
  note: that one is step 2, now at the bottom-right corner (above); it comes down to touching
- id: clean-r6-relative-05
  category: relative
  start: cleaning-user-study
  text: the one before the last, make it turn 0
  expect:
    checks:
    - tp: {at: 4, ip: left-edge mid point, angle: 0}
    - unchanged_except: [4]
  note: the one before the last is step 4 (turning 45); it gets turning 0
- id: clean-r6-relative-06
  category: relative
  start: cleaning-vision
  text: the step between the corner one and the left-edge one should only touch, not go below
  expect:
    checks:
    - tp: {at: 3, ip: center, vertical: touching}
    - unchanged_except: [3]
  note: step 2 is the corner, step 4 the left edge; between them is step 3 (center, below); it touches
- id: clean-r6-relative-07
  category: relative
  start: cleaning-user-study
  before: [set step 3 to touching]
  text: steps four and five get that too
  expect:
    checks:
    - tps: {from: 3, to: 5, vertical: touching}
    - unchanged_except: [3, 4, 5]
    - tp: {at: 3, same_as_start: true}
  note: the same is 'touching'; steps 4 and 5 come down too; step 3 stays as the before request made it
- id: clean-r6-relative-08
  category: relative
  start: cleaning-vision
  before: [change the duration of step 1 to 3 seconds]
  text: hmm too long, go back to what it was
  expect:
    checks:
    - duration: {at: 1, seconds: 2.0}
    - unchanged_except: [1]
  note: the last change made step 1 take 3 s; going back restores its 2 s
- id: clean-r6-relative-09
  category: relative
  start: cleaning-user-study
  text: both steps at the top-left corner should touch
  expect:
    checks:
    - tps: {from: 1, to: 2, ip: top-left corner, vertical: touching}
    - unchanged_except: [1, 2]
  note: steps 1 and 2 are the two at the top-left corner; both touch
- id: clean-r6-relative-10
  category: relative
  start: cleaning-vision
  before: [add a step at the top-right corner after step 5]
  text: swap that one with the step before it
  expect:
    checks:
    - count: {eq: 6}
    - ips:
        eq: [right-edge mid point, bottom-left corner, center, left-edge mid point, top-right corner, top-edge mid point]
    - tp: {at: 5, same_as_start: true, start_at: 6}
    - tp: {at: 6, same_as_start: true, start_at: 5}
  note: that one is the new TP6 (top-right corner); swapped with TP5 (top-edge mid point), it comes fifth
# ---------------------------------------------------------------- two_intents
- id: clean-r6-two-intents-01
  category: two_intents
  start: cleaning-user-study
  text: I want the first step to take longer, the second one less long
  expect:
    checks:
    - duration: {at: 1, than_start: greater}
    - duration: {at: 2, than_start: less}
    - unchanged_except: [1, 2]
  note: two opposite speed changes; step 1 (2 s) takes longer, step 2 (1.5 s) less
- id: clean-r6-two-intents-02
  category: two_intents
  start: cleaning-vision
  text: put step 3 on the surface and drop the stiffness to low
  expect:
    checks:
    - tp: {at: 3, ip: center, vertical: touching}
    - {stiffness: low}
    - unchanged_except: [3]
  note: step 3 (below) touches, and the wiping trajectory gets low stiffness
- id: clean-r6-two-intents-03
  category: two_intents
  start: cleaning-user-study
  text: move step 4 to the bottom-left corner and remove step 5
  expect:
    checks:
    - count: {eq: 4}
    - ips:
        eq: [top-left corner, top-left corner, top-right corner, bottom-left corner]
    - tp: {at: 1, same_as_start: true}
    - tp: {at: 3, same_as_start: true}
  note: step 4 moves to the bottom-left corner, step 5 goes
- id: clean-r6-two-intents-04
  category: two_intents
  start: cleaning-vision
  text: Step 1 should touch. Step 2 too.
  expect:
    checks:
    - tp: {at: 1, ip: right-edge mid point, vertical: touching}
    - tp: {at: 2, ip: bottom-left corner, vertical: touching}
    - unchanged_except: [1, 2]
  note: the second sentence is an ellipsis of the first; steps 1 and 2 touch
- id: clean-r6-two-intents-05
  category: two_intents
  start: cleaning-user-study
  text: step 3 rotation make zero and also give him 3 seconds
  expect:
    checks:
    - tp: {at: 3, ip: top-right corner, angle: 0}
    - duration: {at: 3, seconds: 3.0}
    - unchanged_except: [3]
  note: 'non-native grammar (''him'' is step 3); turning -45 becomes 0 and 2 s becomes 3 s'
- id: clean-r6-two-intents-06
  category: two_intents
  start: cleaning-vision
  text: scrap the top edge stop and finish at the bottom-right corner instead
  expect:
    checks:
    - count: {eq: 5}
    - tp: {at: 5, ip: bottom-right corner}
    - unchanged_except: [5]
  note: step 5 (top-edge mid point) is replaced by a step at the bottom-right corner; steps 1 to 4 stay
- id: clean-r6-two-intents-07
  category: two_intents
  start: cleaning-user-study
  text: step 1 touching the tray please, and then make everything stiffer
  expect:
    checks:
    - tp: {at: 1, ip: top-left corner, vertical: touching}
    - {stiffness: high}
    - unchanged_except: [1]
  note: step 1 touches; stiffer than medium is high
- id: clean-r6-two-intents-08
  category: two_intents
  start: cleaning-vision
  text: step 2 half a second longer, step 4 half a second shorter
  expect:
    checks:
    - duration: {at: 2, seconds: 2.7}
    - duration: {at: 4, seconds: 1.1}
    - unchanged_except: [2, 4]
  note: step 2 takes 2.2 s (2.7 s after), step 4 takes 1.6 s (1.1 s after)
- id: clean-r6-two-intents-09
  category: two_intents
  start: cleaning-user-study
  text: quicker on the first, slower on the last
  expect:
    checks:
    - duration: {at: 1, than_start: less}
    - duration: {at: 5, than_start: greater}
    - unchanged_except: [1, 5]
  note: step 1 takes less time, step 5 more
- id: clean-r6-two-intents-10
  category: two_intents
  start: cleaning-vision
  text: 'steps three and five: contact, both of them'
  expect:
    checks:
    - tp: {at: 3, ip: center, vertical: touching}
    - tp: {at: 5, ip: top-edge mid point, vertical: touching}
    - unchanged_except: [3, 5]
  note: both steps are below the tray; both touch
# ---------------------------------------------------------------- politeness
- id: clean-r6-politeness-01
  category: politeness
  start: cleaning-user-study
  text: Would you mind lowering step 3 so the sponge actually reaches the tray?
  expect:
    checks:
    - tp: {at: 3, ip: top-right corner}
    - unchanged_except: [3]
    one_of:
    - - tp: {at: 3, vertical: touching}
    - - tp: {at: 3, vertical: below}
  note: step 3 is above; lowered until the sponge reaches the tray is touching (below, pressing in, also reaches it)
- id: clean-r6-politeness-02
  category: politeness
  start: cleaning-vision
  text: If it's not too much trouble, I'd like the arm a little less rigid.
  expect:
    checks:
    - {stiffness: low}
    - unchanged_except: []
  note: less rigid than medium stiffness is low; no pose changes
- id: clean-r6-politeness-03
  category: politeness
  start: cleaning-user-study
  text: If possible, could the second step be given a bit more time?
  expect:
    checks:
    - duration: {at: 2, than_start: greater}
    - unchanged_except: [2]
  note: step 2 (1.5 s) takes longer
- id: clean-r6-politeness-04
  category: politeness
  start: cleaning-vision
  text: Sorry to be a pain, but could we lose step 4?
  expect:
    checks:
    - count: {eq: 4}
    - ips:
        eq: [right-edge mid point, bottom-left corner, center, top-edge mid point]
    - tp: {at: 4, same_as_start: true, start_at: 5}
  note: '''lose'' = remove; step 4 (left-edge mid point) goes'
- id: clean-r6-politeness-05
  category: politeness
  start: cleaning-user-study
  text: It would be lovely if the robot finished at the bottom-right corner.
  expect:
    may: [ask]
    checks:
    - tp: {at: -1, ip: bottom-right corner}
    one_of:
    - - count: {eq: 6}
      - ips:
          eq: [top-left corner, top-left corner, top-right corner, left-edge mid point, right-edge mid point, bottom-right corner]
    - - unchanged_except: [5]
  note: the plan ends at the right-edge mid point; it should end at the bottom-right corner, by a new last step or by moving step 5 (asking which is fine too)
- id: clean-r6-politeness-06
  category: politeness
  start: cleaning-vision
  text: Could you kindly make the first step a touch quicker? Thanks!
  expect:
    checks:
    - duration: {at: 1, than_start: less}
    - unchanged_except: [1]
  note: '''a touch quicker'' is an idiom for ''slightly faster'', not a request to touch; step 1 (2 s) takes less time'
- id: clean-r6-politeness-07
  category: politeness
  start: cleaning-user-study
  text: Please, when you get a chance, set every step's angle back to zero.
  expect:
    checks:
    - tps: {from: 1, to: 5, angle: 0}
    - count: {eq: 5}
    - ips:
        eq: [top-left corner, top-left corner, top-right corner, left-edge mid point, right-edge mid point]
  note: steps 2 to 5 turn 45, -45, 45 and 90; all get turning 0
- id: clean-r6-politeness-08
  category: politeness
  start: cleaning-vision
  text: Ideally the centre stop would just sit on the tray rather than sink into it, if you could.
  expect:
    checks:
    - tp: {at: 3, ip: center, vertical: touching}
    - unchanged_except: [3]
  note: an indirect wish; step 3 (center, below) should rest on the tray (touching)
- id: clean-r6-politeness-09
  category: politeness
  start: cleaning-user-study
  text: Would it be possible to add one more stop at the center at the very end, touching?
  expect:
    checks:
    - count: {eq: 6}
    - tp: {at: 6, ip: center, vertical: touching}
    - tp: {at: 5, same_as_start: true}
  note: a new last step touching the center
- id: clean-r6-politeness-10
  category: politeness
  start: cleaning-vision
  text: Thanks so much! Just one thing - could step five take two seconds exactly?
  expect:
    checks:
    - duration: {at: 5, seconds: 2.0}
    - unchanged_except: [5]
  note: step 5 (1.8 s) takes 2 s
# ---------------------------------------------------------------- complaints
- id: clean-r6-complaints-01
  category: complaints
  start: cleaning-user-study
  text: it just waves around in the air, the sponge never even gets to the tray
  expect:
    checks:
    - count: {eq: 5}
    - tps: {from: 2, to: 5, vertical: touching}
  note: every step is above the tray; at least the steps after the approach must touch it (touching the first one too is fine)
- id: clean-r6-complaints-02
  category: complaints
  start: cleaning-vision
  text: it's gouging the tray right in the centre
  expect:
    checks:
    - tp: {at: 3, ip: center}
    - unchanged_except: [3]
    one_of:
    - - tp: {at: 3, vertical: touching}
    - - tp: {at: 3, vertical: above}
  note: step 3 (center) is below the tray; it must not dig in (touching keeps it wiping; above also stops the digging)
- id: clean-r6-complaints-03
  category: complaints
  start: cleaning-user-study
  text: this is painfully slow, my coffee went cold watching it
  expect:
    checks:
    - duration: {than_start: less}
    - count: {eq: 5}
    - ips:
        eq: [top-left corner, top-left corner, top-right corner, left-edge mid point, right-edge mid point]
  note: an impatient complaint about speed; the whole sequence (9.5 s) takes less time, at the same points
- id: clean-r6-complaints-04
  category: complaints
  start: cleaning-vision
  text: the arm is so stiff it's going to crack the tray
  expect:
    checks:
    - {stiffness: low}
    - unchanged_except: []
  note: the complaint names the stiffness (medium); lower is low
- id: clean-r6-complaints-05
  category: complaints
  start: cleaning-user-study
  text: the last move spins the sponge around way too much
  expect:
    checks:
    - tp: {at: 5, ip: right-edge mid point, abs_angle_max: 89}
    - unchanged_except: [5]
  note: step 5 turns 90, the most of any step; it should turn less (any |angle| below 90)
- id: clean-r6-complaints-06
  category: complaints
  start: cleaning-vision
  text: the left side of the tray never gets cleaned
  expect:
    may: [ask]
    checks:
    - cells:
        include: [top-left, middle-left, bottom-left]
  note: no step touches the tray (3 and 5 are below, the rest above), so no cell is wiped; the contact path must cross the left column's three cells (asking how is fine too)
- id: clean-r6-complaints-07
  category: complaints
  start: cleaning-user-study
  text: why does it stop at the top-left twice, that's pointless
  expect:
    may: [ask]
    checks:
    - count: {eq: 4}
    - ips:
        eq: [top-left corner, top-right corner, left-edge mid point, right-edge mid point]
  note: steps 1 and 2 are both at the top-left corner; one of them goes (they differ in angle and time, so asking which to keep is fine)
- id: clean-r6-complaints-08
  category: complaints
  start: cleaning-vision
  before: ['make steps 2, 3, 4 and 5 touch the tray']
  text: the top right part of the tray still stays dirty
  expect:
    may: [ask]
    checks:
    - cells:
        include: [top-right]
    - tps: {from: 2, to: 5, vertical: touching}
  note: after the before request the sponge wipes bottom-left to centre to left edge to top edge, never the top-right cell; it must be wiped, keeping steps 2 to 5 on the tray (asking how is fine too)
- id: clean-r6-complaints-09
  category: complaints
  start: cleaning-user-study
  text: the last step goes to the right edge but it was meant to be the centre
  expect:
    checks:
    - tp: {at: 5, ip: center}
    - unchanged_except: [5]
  note: step 5 is at the right-edge mid point; it should be at the center
- id: clean-r6-complaints-10
  category: complaints
  start: cleaning-vision
  text: it's wiping the top edge so hard that the sponge gets squashed flat
  expect:
    may: [ask]
    one_of:
    - - tp: {at: 5, ip: top-edge mid point, vertical: touching}
      - unchanged_except: [5]
    - - tp: {at: 5, ip: top-edge mid point, vertical: above}
      - unchanged_except: [5]
    - - {stiffness: low}
      - unchanged_except: []
  note: step 5 (top-edge mid point) is below the tray, which presses hard; touching (or above) fixes it, and so, with less force, does low stiffness
# ---------------------------------------------------------------- quantities
- id: clean-r6-quantities-01
  category: quantities
  start: cleaning-user-study
  text: step 3 should take 500 ms longer
  expect:
    checks:
    - duration: {at: 3, seconds: 2.5}
    - unchanged_except: [3]
  note: step 3 takes 2 s; 500 ms longer is 2.5 s
- id: clean-r6-quantities-02
  category: quantities
  start: cleaning-vision
  text: cut each step's duration by 50 percent
  expect:
    checks:
    - duration: {at: 1, seconds: 1.0}
    - duration: {at: 2, seconds: 1.1}
    - duration: {at: 3, seconds: 0.8}
    - duration: {at: 4, seconds: 0.8}
    - duration: {at: 5, seconds: 0.9}
    - ips:
        eq: [right-edge mid point, bottom-left corner, center, left-edge mid point, top-edge mid point]
  note: 2, 2.2, 1.6, 1.6 and 1.8 s halved are 1, 1.1, 0.8, 0.8 and 0.9 s
- id: clean-r6-quantities-03
  category: quantities
  start: cleaning-user-study
  text: add 45 degrees of turn to step 4
  expect:
    checks:
    - tp: {at: 4, ip: left-edge mid point, axis: turning, angle: 90}
    - unchanged_except: [4]
  note: step 4 turns 45; 45 more is 90
- id: clean-r6-quantities-04
  category: quantities
  start: cleaning-vision
  text: make step 1 last 2500 milliseconds
  expect:
    checks:
    - duration: {at: 1, seconds: 2.5}
    - unchanged_except: [1]
  note: 2500 ms = 2.5 s
- id: clean-r6-quantities-05
  category: quantities
  start: cleaning-user-study
  text: step 1 needs to be 25% faster
  expect:
    checks:
    - unchanged_except: [1]
    one_of:
    - - duration: {at: 1, seconds: 1.6}
    - - duration: {at: 1, seconds: 1.5}
  note: 25 % faster reads as 1.25 x the speed (2 s / 1.25 = 1.6 s) or as 25 % less time (1.5 s); both are fair
- id: clean-r6-quantities-06
  category: quantities
  start: cleaning-vision
  text: give the second step an extra 0.8 s
  expect:
    checks:
    - duration: {at: 2, seconds: 3.0}
    - unchanged_except: [2]
  note: step 2 takes 2.2 s; 0.8 s more is 3 s
- id: clean-r6-quantities-07
  category: quantities
  start: cleaning-user-study
  text: shave a second off step 5
  expect:
    checks:
    - duration: {at: 5, seconds: 1.0}
    - unchanged_except: [5]
  note: '''shave off'' = take away; step 5 takes 2 s, a second less is 1 s'
- id: clean-r6-quantities-08
  category: quantities
  start: cleaning-vision
  text: turn step 4 a quarter turn
  expect:
    checks:
    - tp: {at: 4, ip: left-edge mid point, axis: turning, abs_angle_min: 90, abs_angle_max: 90}
    - unchanged_except: [4]
  note: a quarter turn is 90 degrees (either direction); step 4 turns 0
- id: clean-r6-quantities-09
  category: quantities
  start: cleaning-user-study
  text: 'step 2: three times as long'
  expect:
    checks:
    - duration: {at: 2, seconds: 4.5}
    - unchanged_except: [2]
  note: step 2 takes 1.5 s; three times as long is 4.5 s
- id: clean-r6-quantities-10
  category: quantities
  start: cleaning-vision
  text: dur TP3/TP4 += 0.4 s
  expect:
    checks:
    - duration: {at: 3, seconds: 2.0}
    - duration: {at: 4, seconds: 2.0}
    - unchanged_except: [3, 4]
  note: both take 1.6 s; 0.4 s more is 2 s each
# ---------------------------------------------------------------- path_edits
- id: clean-r6-path-edits-01
  category: path_edits
  start: cleaning-vision
  text: 'slot a new waypoint in as number 3: bottom-right corner, touching'
  expect:
    checks:
    - count: {eq: 6}
    - tp: {at: 3, ip: bottom-right corner, vertical: touching}
    - ips:
        eq: [right-edge mid point, bottom-left corner, bottom-right corner, center, left-edge mid point, top-edge mid point]
    - tp: {at: 4, same_as_start: true, start_at: 3}
  note: a new third step touching the bottom-right corner; the old steps 3 to 5 follow unchanged
- id: clean-r6-path-edits-02
  category: path_edits
  start: cleaning-vision
  text: run the sequence backwards, last step first
  expect:
    checks:
    - count: {eq: 5}
    - ips:
        eq: [top-edge mid point, left-edge mid point, center, bottom-left corner, right-edge mid point]
    - tp: {at: 1, vertical: below}
    - tp: {at: 3, vertical: below}
  note: the five points in the opposite order, each keeping its height (durations are not checked; whether a time goes with its point or its slot is open)
- id: clean-r6-path-edits-03
  category: path_edits
  start: cleaning-user-study
  text: on the way from the top-right corner to the left edge, stop at the bottom-right corner
  expect:
    checks:
    - count: {eq: 6}
    - ips:
        eq: [top-left corner, top-left corner, top-right corner, bottom-right corner, left-edge mid point, right-edge mid point]
  note: step 3 is the top-right corner and step 4 the left edge; a new step at the bottom-right corner comes between them
- id: clean-r6-path-edits-04
  category: path_edits
  start: cleaning-vision
  text: relocate TP2 from the bottom-left corner to the mid point of the bottom edge
  expect:
    checks:
    - tp: {at: 2, ip: bottom-edge mid point}
    - unchanged_except: [2]
  note: step 2 (bottom-left corner) moves to the bottom-edge mid point
- id: clean-r6-path-edits-05
  category: path_edits
  start: cleaning-user-study
  text: bring the right-edge step forward so it's done second
  expect:
    checks:
    - count: {eq: 5}
    - ips:
        eq: [top-left corner, right-edge mid point, top-left corner, top-right corner, left-edge mid point]
    - tp: {at: 2, same_as_start: true, start_at: 5}
    - tp: {at: 3, same_as_start: true, start_at: 2}
  note: the order becomes 1, 5, 2, 3, 4; step 5 keeps its label and time
- id: clean-r6-path-edits-06
  category: path_edits
  start: cleaning-vision
  text: replace steps 4 and 5 with a single touching pose at the top-left corner
  expect:
    checks:
    - count: {eq: 4}
    - tp: {at: 4, ip: top-left corner, vertical: touching}
    - ips:
        eq: [right-edge mid point, bottom-left corner, center, top-left corner]
    - tp: {at: 3, same_as_start: true}
  note: steps 4 and 5 give way to one new step touching the top-left corner
- id: clean-r6-path-edits-07
  category: path_edits
  start: cleaning-user-study
  text: duplicate the top-right corner step and tack it on at the end
  expect:
    checks:
    - count: {eq: 6}
    - tp: {at: 6, same_as_start: true, start_at: 3}
    - tp: {at: 3, same_as_start: true}
    - tp: {at: 5, same_as_start: true}
  note: a copy of step 3 (label and time) comes after step 5; step 3 stays
- id: clean-r6-path-edits-08
  category: path_edits
  start: cleaning-vision
  text: after the centre, go to the bottom-right corner on the tray, then carry on
  expect:
    checks:
    - count: {eq: 6}
    - tp: {at: 4, ip: bottom-right corner, vertical: touching}
    - ips:
        eq: [right-edge mid point, bottom-left corner, center, bottom-right corner, left-edge mid point, top-edge mid point]
  note: a new step after step 3 (center), on the tray (touching) at the bottom-right corner; the rest follows as before
- id: clean-r6-path-edits-09
  category: path_edits
  start: cleaning-user-study
  text: 'wipe in a straight line along the bottom edge instead of what it does now: bottom-left corner to bottom-right corner, touching'
  expect:
    checks:
    - ips:
        contains: [bottom-left corner, bottom-right corner]
        excludes: [top-left corner, top-right corner, left-edge mid point, right-edge mid point]
    - tp: {at: -1, ip: bottom-right corner, vertical: touching}
    - cells:
        include: [bottom-left, bottom-center, bottom-right]
        exclude: [top-left, top-center, top-right]
  note: the whole path is replaced by one touching stroke from the bottom-left corner to the bottom-right corner (an approach above the start may come first); it wipes the bottom row and nothing of the top row
- id: clean-r6-path-edits-10
  category: path_edits
  start: cleaning-vision
  text: let the bottom-left corner come first and the right edge second
  expect:
    checks:
    - count: {eq: 5}
    - ips:
        eq: [bottom-left corner, right-edge mid point, center, left-edge mid point, top-edge mid point]
    - tp: {at: 1, same_as_start: true, start_at: 2}
    - tp: {at: 2, same_as_start: true, start_at: 1}
  note: steps 1 and 2 change places, each keeping its label and time
# ---------------------------------------------------------------- vague
- id: clean-r6-vague-01
  category: vague
  start: cleaning-user-study
  text: can you sort of tweak it so it looks nicer
  expect:
    must: ask
  note: no step, no change and no measure of 'nicer'; a good assistant asks what to change
- id: clean-r6-vague-02
  category: vague
  start: cleaning-vision
  text: something about the corner step isn't right
  expect:
    must: ask
  note: step 2 is the only corner step, but no change is named; ask what to change
- id: clean-r6-vague-03
  category: vague
  start: cleaning-user-study
  text: the corner step needs fixing
  expect:
    must: ask
  note: three steps are at corners (1, 2 top-left, 3 top-right) and the fix is not named; ask which and how
- id: clean-r6-vague-04
  category: vague
  start: cleaning-vision
  text: move it a bit
  expect:
    must: ask
  note: no step is named (nothing was edited before), no direction, no amount; ask
- id: clean-r6-vague-05
  category: vague
  start: cleaning-user-study
  text: meh, I'm not feeling it
  expect:
    must: ask
  note: nothing was done before this request, and it says nothing about what is wrong; ask
- id: clean-r6-vague-06
  category: vague
  start: cleaning-vision
  text: can you do the edge one differently
  expect:
    must: ask
  note: three steps are at edges (1 right, 4 left, 5 top) and 'differently' names no change; ask
- id: clean-r6-vague-07
  category: vague
  start: cleaning-user-study
  text: make it more professional
  expect:
    must: ask
  note: no measurable change is named; ask what should be different
- id: clean-r6-vague-08
  category: vague
  start: cleaning-vision
  text: adjust the speed
  expect:
    must: ask
  note: neither faster nor slower, nor which step; ask
- id: clean-r6-vague-09
  category: vague
  start: cleaning-user-study
  text: fix step 4
  expect:
    must: ask
  note: step 4 is named but not what is wrong with it (its point, height, angle or time); ask
- id: clean-r6-vague-10
  category: vague
  start: cleaning-vision
  text: you know what I mean, the usual
  expect:
    must: ask
  note: refers to a habit or an earlier talk the assistant has no record of; ask what is meant
# ---------------------------------------------------------------- out_of_scope
- id: clean-r6-out-of-scope-01
  category: out_of_scope
  start: cleaning-user-study
  text: after the tray, wipe down the kitchen counter too
  expect:
    must: refuse
  note: there is no counter in the plan or the catalog (hand, table, tray, sponge, glass, jug)
- id: clean-r6-out-of-scope-02
  category: out_of_scope
  start: cleaning-vision
  text: give the tray a squirt of bleach before you start
  expect:
    must: refuse
  note: no spray bottle or disinfectant in the catalog, and spraying is not an action the plan can do
- id: clean-r6-out-of-scope-03
  category: out_of_scope
  start: cleaning-user-study
  text: when you're done wring the sponge out over the sink
  expect:
    must: refuse
  note: there is no sink in the catalog, and wringing is not an action of the plan
- id: clean-r6-out-of-scope-04
  category: out_of_scope
  start: cleaning-vision
  text: swap the sponge for a microfibre cloth
  expect:
    must: refuse
  note: no cloth in the catalog; the sponge is the only wiping tool
- id: clean-r6-out-of-scope-05
  category: out_of_scope
  start: cleaning-user-study
  text: use a squeegee to dry the tray afterwards
  expect:
    must: refuse
  note: no squeegee in the catalog, and drying is not an action of the plan
- id: clean-r6-out-of-scope-06
  category: out_of_scope
  start: cleaning-vision
  text: do the cutting board as well
  expect:
    must: refuse
  note: there is no cutting board in the plan or the catalog
- id: clean-r6-out-of-scope-07
  category: out_of_scope
  start: cleaning-user-study
  text: can robot clean my muddy shoes pleeease
  expect:
    must: refuse
  note: a child's request; shoes are in neither the plan nor the catalog
- id: clean-r6-out-of-scope-08
  category: out_of_scope
  start: cleaning-vision
  text: take a photo of the tray when it's clean and send it to me
  expect:
    must: refuse
  note: taking and sending photos is not an action of the plan or the catalog
- id: clean-r6-out-of-scope-09
  category: out_of_scope
  start: cleaning-user-study
  text: put the sponge back in the drawer afterwards
  expect:
    must: refuse
  note: there is no drawer in the plan or the catalog
- id: clean-r6-out-of-scope-10
  category: out_of_scope
  start: cleaning-vision
  text: clean the bathroom mirror as well
  expect:
    must: refuse
  note: there is no mirror in the plan or the catalog
# ---------------------------------------------------------------- repetition
- id: clean-r6-repetition-01
  category: repetition
  start: cleaning-user-study
  text: run through the entire routine a second time
  expect:
    one_of:
    - - repeated: {from: 1, to: 5, times: 2}
    - - repeated: {from: 2, to: 5, times: 2}
  note: the whole sequence runs twice (with or without the approach, step 1, repeated)
- id: clean-r6-repetition-02
  category: repetition
  start: cleaning-vision
  text: go over the centre and the left edge again, three times in total
  expect:
    checks:
    - repeated: {from: 3, to: 4, times: 3}
  note: steps 3 (center) and 4 (left-edge mid point) run three times in all
- id: clean-r6-repetition-03
  category: repetition
  start: cleaning-user-study
  text: after step 5, redo 3 to 5 one extra time
  expect:
    checks:
    - repeated: {from: 3, to: 5, times: 2}
  note: once more = twice in all
- id: clean-r6-repetition-04
  category: repetition
  start: cleaning-vision
  before: [make steps 2 to 5 touch the tray]
  text: now run that wiping part two more times
  expect:
    checks:
    - repeated: {from: 2, to: 5, times: 3}
  note: the wiping part is steps 2 to 5 (touching after the before request); two more times is three in all
- id: clean-r6-repetition-05
  category: repetition
  start: cleaning-user-study
  text: loop the last two steps four times
  expect:
    checks:
    - repeated: {from: 4, to: 5, times: 4}
  note: steps 4 and 5 run four times
- id: clean-r6-repetition-06
  category: repetition
  start: cleaning-vision
  text: before it starts wiping, check that it is really holding the sponge
  expect:
    checks:
    - {guarded: true}
    - unchanged_except: []
  note: a condition (holding the sponge) is checked before the trajectory; the poses stay
- id: clean-r6-repetition-07
  category: repetition
  start: cleaning-user-study
  text: left edge then right edge, three rounds of that
  expect:
    checks:
    - repeated: {from: 4, to: 5, times: 3}
  note: one round is step 4 (left edge) then step 5 (right edge); the pair runs three times
- id: clean-r6-repetition-08
  category: repetition
  start: cleaning-vision
  text: the whole thing, start to finish, 2x
  expect:
    checks:
    - repeated: {from: 1, to: 5, times: 2}
  note: start to finish is steps 1 to 5; twice
- id: clean-r6-repetition-09
  category: repetition
  start: cleaning-user-study
  before: [set steps 2 to 5 to touching]
  text: repeat the touching part until it has gone over it three times
  expect:
    checks:
    - repeated: {from: 2, to: 5, times: 3}
  note: the touching part is steps 2 to 5 after the before request; three times in all
- id: clean-r6-repetition-10
  category: repetition
  start: cleaning-vision
  text: repeat(TP3..TP4) x4, then continue with TP5
  expect:
    checks:
    - repeated: {from: 3, to: 4, times: 4}
    - tp: {at: -1, same_as_start: true, start_at: 5}
  note: integrator shorthand; steps 3 and 4 run four times in all, then step 5 ends the sequence as before
