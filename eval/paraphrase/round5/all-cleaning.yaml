# replan paraphrase suite, round 5: cleaning a tray with a sponge (all 130 cases; the source).
# Written on 2026-12-16, after rounds 1 to 4 had been used up, by a helper who had not read the
# interpreter (src/replan/refine/) nor its tests and did not run it (or any backend) on these
# requests. New sentences, not rewordings of rounds 1 to 4.
# split_cleaning.py splits this file into dev/cleaning.yaml and heldout/cleaning.yaml: each category's
# 10 cases shuffled with one random.Random(20261220) (categories in the order of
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
seed: 20261220
round: 5
cases:
# ---------------------------------------------------------------- typos
- id: clean-r5-typos-01
  category: typos
  start: cleaning-user-study
  text: cna you make the spnge press down on stpe 3
  expect:
    checks:
    - tp: {at: 3, ip: top-right corner}
    - unchanged_except: [3]
    one_of:
    - - tp: {at: 3, vertical: touching}
    - - tp: {at: 3, vertical: below}
  note: swapped and dropped letters; step 3 (top-right corner, above) comes down onto the tray (touching, or below to press harder)
- id: clean-r5-typos-02
  category: typos
  start: cleaning-vision
  text: remoev the stpe at the centre of the tary
  expect:
    checks:
    - count: {eq: 4}
    - ips:
        eq: [right-edge mid point, bottom-left corner, left-edge mid point, top-edge mid point]
    - tp: {at: 3, same_as_start: true, start_at: 4}
    - tp: {at: 4, same_as_start: true, start_at: 5}
  note: British 'centre', 'tary' = tray; step 3 is the only centre step; it goes, the others stay as they were
- id: clean-r5-typos-03
  category: typos
  start: cleaning-user-study
  text: chnage the angel on step 4 to minus 45
  expect:
    checks:
    - tp: {at: 4, ip: left-edge mid point, axis: turning, angle: -45}
    - unchanged_except: [4]
  note: '''angel'' is autocorrect for ''angle''; step 4 turns 45, it becomes turning -45 at the same point'
- id: clean-r5-typos-04
  category: typos
  start: cleaning-vision
  text: use lwo stiffnes thru the entire wipe
  expect:
    checks:
    - {stiffness: low}
    - unchanged_except: []
  note: '''lwo'' = low; the one wiping trajectory gets low stiffness (it is medium); no pose changes'
- id: clean-r5-typos-05
  category: typos
  start: cleaning-user-study
  text: swithc step 1 and stpe 3 aroudn
  expect:
    checks:
    - count: {eq: 5}
    - ips:
        eq: [top-right corner, top-left corner, top-left corner, left-edge mid point, right-edge mid point]
    - tp: {at: 1, same_as_start: true, start_at: 3}
    - tp: {at: 3, same_as_start: true, start_at: 1}
  note: steps 1 (top-left corner) and 3 (top-right corner) trade places, each as it was; 2, 4 and 5 stay
- id: clean-r5-typos-06
  category: typos
  start: cleaning-vision
  text: step 2 shoudl take 3 secodns insted of 2.2
  expect:
    checks:
    - duration: {at: 2, seconds: 3.0}
    - unchanged_except: [2]
  note: step 2 takes 2.2 s (the speaker quotes it right); it becomes 3 s
- id: clean-r5-typos-07
  category: typos
  start: cleaning-user-study
  text: ad a step rigth at the begining, at the centre abovethe tray
  expect:
    checks:
    - count: {eq: 6}
    - ips:
        eq: [center, top-left corner, top-left corner, top-right corner, left-edge mid point, right-edge mid point]
    - tp: {at: 1, ip: center, vertical: above}
    - tp: {at: 2, same_as_start: true, start_at: 1}
  note: '''rigth at the begining'' = right at the beginning (not the right edge); a new first step above the centre, the five steps after it as they were'
- id: clean-r5-typos-08
  category: typos
  start: cleaning-vision
  text: make step 5 touch the try instead of going under it
  expect:
    checks:
    - tp: {at: 5, ip: top-edge mid point, vertical: touching}
    - unchanged_except: [5]
  note: phone autocorrect 'try' for 'tray'; step 5 (top-edge mid point, below) ends touching instead
- id: clean-r5-typos-09
  category: typos
  start: cleaning-user-study
  text: the lsat step shuold be at the bottm edge midle
  expect:
    checks:
    - tp: {at: 5, ip: bottom-edge mid point}
    - unchanged_except: [5]
  note: the last step (right-edge mid point) moves to the middle of the bottom edge, the bottom-edge mid point
- id: clean-r5-typos-10
  category: typos
  start: cleaning-vision
  text: sloww down steppp 3 pleasee
  expect:
    checks:
    - duration: {at: 3, than_start: greater}
    - unchanged_except: [3]
  note: doubled letters; step 3 (1.6 s) takes more time; nothing else changes
# ---------------------------------------------------------------- speech
- id: clean-r5-speech-01
  category: speech
  start: cleaning-user-study
  text: okay so um the sponge is like hovering the whole time can you uh bring them all down onto the tray
  expect:
    checks:
    - tps: {from: 2, to: -1, vertical: touching}
    - ips:
        eq: [top-left corner, top-left corner, top-right corner, left-edge mid point, right-edge mid point]
  note: every step is above; 'all down onto the tray' puts the steps in contact (the approach, step 1, may come down too); same points
- id: clean-r5-speech-02
  category: speech
  start: cleaning-vision
  text: uh step three no sorry step four make it uh make it touch
  expect:
    checks:
    - tp: {at: 4, ip: left-edge mid point, vertical: touching}
    - unchanged_except: [4]
  note: the speaker corrects 'three' to 'four'; step 4 (left-edge mid point, above) touches; step 3 stays below
- id: clean-r5-speech-03
  category: speech
  start: cleaning-user-study
  text: can you make it like go slower at the uh the second step its kinda rushed you know
  expect:
    checks:
    - duration: {at: 2, than_start: greater}
    - unchanged_except: [2]
  note: step 2 (1.5 s) takes more time
- id: clean-r5-speech-04
  category: speech
  start: cleaning-vision
  text: so yeah just get rid of the first one the one on the right edge
  expect:
    checks:
    - count: {eq: 4}
    - ips:
        eq: [bottom-left corner, center, left-edge mid point, top-edge mid point]
    - tp: {at: 1, same_as_start: true, start_at: 2}
  note: step 1 is the right-edge mid point; it is removed, the rest as it was
- id: clean-r5-speech-05
  category: speech
  start: cleaning-user-study
  text: um i want the the sponge to stay straight like no turning at all on any of the steps
  expect:
    checks:
    - tps: {from: 1, to: -1, axis: turning, angle: 0}
    - ips:
        eq: [top-left corner, top-left corner, top-right corner, left-edge mid point, right-edge mid point]
  note: steps 2-5 turn 45, -45, 45, 90; no turning anywhere is turning 0 on every step, same points
- id: clean-r5-speech-06
  category: speech
  start: cleaning-vision
  text: put the um stiffness on high no actually low put it on low
  expect:
    checks:
    - {stiffness: low}
    - unchanged_except: []
  note: the self-correction wins; stiffness low (it is medium); no pose changes
- id: clean-r5-speech-07
  category: speech
  start: cleaning-user-study
  text: and uh step won should be in the center of the tray
  expect:
    may: [ask]
    checks:
    - tp: {at: 1, ip: center}
    - unchanged_except: [1]
  note: '''step won'' is the recogniser''s spelling of ''step one'' (top-left corner); it moves to the center; asking which step is fine'
- id: clean-r5-speech-08
  category: speech
  start: cleaning-vision
  text: after the bottom left one add um add the bottom right corner and have it touching
  expect:
    checks:
    - count: {eq: 6}
    - ips:
        eq: [right-edge mid point, bottom-left corner, bottom-right corner, center, left-edge mid point,
             top-edge mid point]
    - tp: {at: 3, ip: bottom-right corner, vertical: touching}
  note: the bottom-left corner is step 2; a new step 3 at the bottom-right corner, touching, before the center
- id: clean-r5-speech-09
  category: speech
  start: cleaning-user-study
  text: so like the whole thing takes forever just you know make everything go quicker
  expect:
    checks:
    - duration: {than_start: less}
    - ips:
        eq: [top-left corner, top-left corner, top-right corner, left-edge mid point, right-edge mid point]
  note: the whole motion (9.5 s) takes less time; same points
- id: clean-r5-speech-10
  category: speech
  start: cleaning-vision
  text: the the middle one and the one at the top edge they both go like too deep into the tray just make them touch
  expect:
    checks:
    - tp: {at: 3, ip: center, vertical: touching}
    - tp: {at: 5, ip: top-edge mid point, vertical: touching}
    - unchanged_except: [3, 5]
  note: the middle one is step 3 (center, below) and the top-edge one step 5 (below); both end touching
# ---------------------------------------------------------------- number_words
- id: clean-r5-number-words-01
  category: number_words
  start: cleaning-user-study
  text: step five needs forty-five degrees of turning, not ninety
  expect:
    checks:
    - tp: {at: 5, ip: right-edge mid point, axis: turning, angle: 45}
    - unchanged_except: [5]
  note: step 5 turns 90; it becomes turning 45 at the same point
- id: clean-r5-number-words-02
  category: number_words
  start: cleaning-vision
  text: let the second step run for three and a half seconds
  expect:
    checks:
    - duration: {at: 2, seconds: 3.5}
    - unchanged_except: [2]
  note: step 2 (2.2 s) takes 3.5 s
- id: clean-r5-number-words-03
  category: number_words
  start: cleaning-user-study
  text: get rid of the second and the third step
  expect:
    checks:
    - count: {eq: 3}
    - ips:
        eq: [top-left corner, left-edge mid point, right-edge mid point]
    - tp: {at: 2, same_as_start: true, start_at: 4}
    - tp: {at: 3, same_as_start: true, start_at: 5}
  note: steps 2 (top-left corner, turned) and 3 (top-right corner) go; 1, 4 and 5 stay as they were
- id: clean-r5-number-words-04
  category: number_words
  start: cleaning-vision
  text: give step four one point two seconds
  expect:
    checks:
    - duration: {at: 4, seconds: 1.2}
    - unchanged_except: [4]
  note: step 4 (1.6 s) takes 1.2 s
- id: clean-r5-number-words-05
  category: number_words
  start: cleaning-user-study
  text: set the third step's turning to minus ninety degrees
  expect:
    checks:
    - tp: {at: 3, ip: top-right corner, axis: turning, angle: -90}
    - unchanged_except: [3]
  note: step 3 turns -45; it becomes turning -90
- id: clean-r5-number-words-06
  category: number_words
  start: cleaning-vision
  text: I need one more step, number six, on the top right corner and touching
  expect:
    checks:
    - count: {eq: 6}
    - ips:
        eq: [right-edge mid point, bottom-left corner, center, left-edge mid point, top-edge mid point,
             top-right corner]
    - tp: {at: 6, ip: top-right corner, vertical: touching}
  note: the plan has five steps; a sixth one, after them, at the top-right corner in contact
- id: clean-r5-number-words-07
  category: number_words
  start: cleaning-user-study
  text: give each of the first three steps exactly two seconds
  expect:
    checks:
    - duration: {at: 1, seconds: 2.0}
    - duration: {at: 2, seconds: 2.0}
    - duration: {at: 3, seconds: 2.0}
    - unchanged_except: [2]
  note: steps 1 and 3 already take 2 s; only step 2 (1.5 s) changes
- id: clean-r5-number-words-08
  category: number_words
  start: cleaning-vision
  text: swap steps three and five
  expect:
    checks:
    - count: {eq: 5}
    - ips:
        eq: [right-edge mid point, bottom-left corner, top-edge mid point, left-edge mid point, center]
    - tp: {at: 3, same_as_start: true, start_at: 5}
    - tp: {at: 5, same_as_start: true, start_at: 3}
  note: steps 3 (center, below) and 5 (top-edge mid point, below) trade places, each as it was
- id: clean-r5-number-words-09
  category: number_words
  start: cleaning-user-study
  text: step four should be turned a hundred and thirty-five degrees
  expect:
    checks:
    - tp: {at: 4, ip: left-edge mid point, axis: turning, angle: 135}
    - unchanged_except: [4]
  note: step 4 turns 45; 'should be turned' states the angle it should have, turning 135
- id: clean-r5-number-words-10
  category: number_words
  start: cleaning-vision
  text: I want the whole wipe to take twelve seconds in total
  expect:
    checks:
    - duration: {seconds: 12.0}
    - ips:
        eq: [right-edge mid point, bottom-left corner, center, left-edge mid point, top-edge mid point]
  note: the motion takes 9.2 s in all; it takes 12 s (however the time is shared out), same points
# ---------------------------------------------------------------- negation
- id: clean-r5-negation-01
  category: negation
  start: cleaning-vision
  text: never let the sponge go under the surface of the tray
  expect:
    checks:
    - tp: {at: 3, ip: center}
    - tp: {at: 5, ip: top-edge mid point}
    - unchanged_except: [3, 5]
    one_of:
    - - tp: {at: 3, vertical: touching}
      - tp: {at: 5, vertical: touching}
    - - tp: {at: 3, vertical: touching}
      - tp: {at: 5, vertical: above}
    - - tp: {at: 3, vertical: above}
      - tp: {at: 5, vertical: touching}
    - - tp: {at: 3, vertical: above}
      - tp: {at: 5, vertical: above}
  note: steps 3 and 5 are the two below the tray; neither may stay below (touching or above both answer); the others are not below already
- id: clean-r5-negation-02
  category: negation
  start: cleaning-user-study
  text: 'the second position, I don''t want it, is not useful'
  expect:
    checks:
    - count: {eq: 4}
    - ips:
        eq: [top-left corner, top-right corner, left-edge mid point, right-edge mid point]
    - tp: {at: 1, same_as_start: true}
    - tp: {at: 2, same_as_start: true, start_at: 3}
  note: non-native phrasing; the second position (step 2, the turned top-left corner) goes; the others stay as they were
- id: clean-r5-negation-03
  category: negation
  start: cleaning-user-study
  text: Nothing else should change, just give step 3 a duration of 3 s
  expect:
    checks:
    - duration: {at: 3, seconds: 3.0}
    - unchanged_except: [3]
    - {stiffness: medium}
  note: step 3 (2 s) takes 3 s; every other step and the stiffness stay as they are
- id: clean-r5-negation-04
  category: negation
  start: cleaning-vision
  text: don't hold the sponge so rigidly
  expect:
    checks:
    - {stiffness: low}
    - unchanged_except: []
  note: rigid is the stiffness (medium); less rigid is low; no pose changes
- id: clean-r5-negation-05
  category: negation
  start: cleaning-user-study
  text: Step 4 shouldn't be on the left edge, put it on the bottom-left corner
  expect:
    checks:
    - tp: {at: 4, ip: bottom-left corner}
    - unchanged_except: [4]
  note: step 4 (left-edge mid point) moves to the bottom-left corner
- id: clean-r5-negation-06
  category: negation
  start: cleaning-vision
  text: don't start at the right edge, start at the center instead
  expect:
    checks:
    - tp: {at: 1, ip: center}
    - unchanged_except: [1]
  note: the first step is at the right-edge mid point; the motion starts at the center instead, so step 1 goes there
- id: clean-r5-negation-07
  category: negation
  start: cleaning-user-study
  text: I never asked for the sponge to twist at step 5
  expect:
    checks:
    - tp: {at: 5, ip: right-edge mid point, axis: turning, angle: 0}
    - unchanged_except: [5]
  note: step 5 turns 90; no twist is turning 0
- id: clean-r5-negation-08
  category: negation
  start: cleaning-vision
  text: without changing the order, make steps 2 and 4 touch
  expect:
    checks:
    - tp: {at: 2, ip: bottom-left corner, vertical: touching}
    - tp: {at: 4, ip: left-edge mid point, vertical: touching}
    - unchanged_except: [2, 4]
  note: steps 2 and 4 are above; both touch, in the same order, nothing else changes
- id: clean-r5-negation-09
  category: negation
  start: cleaning-user-study
  text: apart from the first one, no step should stay up in the air
  expect:
    checks:
    - tp: {at: 1, same_as_start: true}
    - tps: {from: 2, to: -1, vertical: touching}
    - ips:
        eq: [top-left corner, top-left corner, top-right corner, left-edge mid point, right-edge mid point]
  note: all five steps are above; steps 2-5 come down to touch, step 1 (the approach) stays as it is
- id: clean-r5-negation-10
  category: negation
  start: cleaning-vision
  text: Not the centre — in step 3 the sponge should go to the bottom-edge mid point
  expect:
    checks:
    - tp: {at: 3, ip: bottom-edge mid point}
    - unchanged_except: [3]
  note: step 3 is the centre step; it goes to the bottom-edge mid point instead
# ---------------------------------------------------------------- relative
- id: clean-r5-relative-01
  category: relative
  start: cleaning-user-study
  text: make step 2 take as long as the step after it
  expect:
    checks:
    - duration: {at: 2, seconds: 2.0}
    - unchanged_except: [2]
  note: the step after step 2 is step 3 (2 s); step 2 (1.5 s) takes 2 s
- id: clean-r5-relative-02
  category: relative
  start: cleaning-vision
  before: [move step 3 to the bottom-right corner]
  text: and have it touch the tray there instead of going under
  expect:
    checks:
    - tp: {at: 3, ip: bottom-right corner, vertical: touching}
    - unchanged_except: [3]
  note: '''it'' is step 3, just moved to the bottom-right corner (still below); it touches there'
- id: clean-r5-relative-03
  category: relative
  start: cleaning-vision
  text: whatever comes right after the bottom-left corner should be on the tray surface, not in it
  expect:
    checks:
    - tp: {at: 3, ip: center, vertical: touching}
    - unchanged_except: [3]
  note: the bottom-left corner is step 2; the step after it is step 3 (center, below), which ends touching
- id: clean-r5-relative-04
  category: relative
  start: cleaning-user-study
  before: [add a step at the bottom-right corner after step 5]
  text: the one you just added, have it sit on the tray
  expect:
    checks:
    - count: {eq: 6}
    - tp: {at: 6, ip: bottom-right corner, vertical: touching}
    - unchanged_except: [6]
  note: the new one is step 6 (bottom-right corner, above); it touches; steps 1-5 stay
- id: clean-r5-relative-05
  category: relative
  start: cleaning-user-study
  text: put the final step where the first step is
  expect:
    checks:
    - tp: {at: 5, ip: top-left corner}
    - unchanged_except: [5]
  note: the first step is at the top-left corner; the final step (right-edge mid point) goes there
- id: clean-r5-relative-06
  category: relative
  start: cleaning-vision
  before: [set the duration of step 2 to 3 seconds]
  text: sorry, I meant step 4, not step 2
  expect:
    may: [ask]
    checks:
    - duration: {at: 2, seconds: 2.2}
    - duration: {at: 4, seconds: 3.0}
    - unchanged_except: [2, 4]
  note: the previous change went to the wrong step; step 2 gets its 2.2 s back and step 4 (1.6 s) takes 3 s; asking what step 2 should go back to is fine
- id: clean-r5-relative-07
  category: relative
  start: cleaning-user-study
  text: the top-left corner comes up twice; the second time, the sponge should be on the tray
  expect:
    checks:
    - tp: {at: 2, ip: top-left corner, vertical: touching}
    - unchanged_except: [2]
  note: steps 1 and 2 are both at the top-left corner; the second of them, step 2, touches
- id: clean-r5-relative-08
  category: relative
  start: cleaning-vision
  before: [add a step at the top-right corner at the end]
  text: actually put that one before step 1 instead
  expect:
    checks:
    - count: {eq: 6}
    - ips:
        eq: [top-right corner, right-edge mid point, bottom-left corner, center, left-edge mid point,
             top-edge mid point]
    - tp: {at: 1, same_as_start: true, start_at: 6}
  note: '''that one'' is the step just added (step 6, top-right corner); it moves to the front, before the right-edge step'
- id: clean-r5-relative-09
  category: relative
  start: cleaning-user-study
  before: [move step 5 to the bottom-right corner]
  text: wipe that corner properly, put the sponge down on it
  expect:
    checks:
    - tp: {at: 5, ip: bottom-right corner, vertical: touching}
    - unchanged_except: [5]
  note: '''that corner'' is the bottom-right corner step 5 was just moved to (above); it comes down to touch'
- id: clean-r5-relative-10
  category: relative
  start: cleaning-user-study
  text: delete the step right before the last one
  expect:
    checks:
    - count: {eq: 4}
    - ips:
        eq: [top-left corner, top-left corner, top-right corner, right-edge mid point]
    - tp: {at: 4, same_as_start: true, start_at: 5}
  note: the last step is step 5; the one before it, step 4 (left-edge mid point), goes
# ---------------------------------------------------------------- two_intents
- id: clean-r5-two-intents-01
  category: two_intents
  start: cleaning-user-study
  text: make step 2 touch and slow down step 4
  expect:
    checks:
    - tp: {at: 2, ip: top-left corner, vertical: touching}
    - duration: {at: 4, than_start: greater}
    - tp: {at: 4, ip: left-edge mid point, vertical: above}
    - unchanged_except: [2, 4]
  note: step 2 touches; step 4 (2 s) takes more time and stays above
- id: clean-r5-two-intents-02
  category: two_intents
  start: cleaning-vision
  text: step 1 can stay as it is, but step 2 needs to be at the bottom-right corner
  expect:
    checks:
    - tp: {at: 1, same_as_start: true}
    - tp: {at: 2, ip: bottom-right corner}
    - unchanged_except: [2]
  note: contrast; step 1 unchanged, step 2 (bottom-left corner) moves to the bottom-right corner
- id: clean-r5-two-intents-03
  category: two_intents
  start: cleaning-user-study
  text: low stiffness, and put step 3 on the tray
  expect:
    checks:
    - {stiffness: low}
    - tp: {at: 3, ip: top-right corner, vertical: touching}
    - unchanged_except: [3]
  note: stiffness medium becomes low; step 3 (top-right corner, above) comes down to touch
- id: clean-r5-two-intents-04
  category: two_intents
  start: cleaning-vision
  text: can we have step 2 faster but step 3 a bit more leisurely
  expect:
    checks:
    - duration: {at: 2, than_start: less}
    - duration: {at: 3, than_start: greater}
    - unchanged_except: [2, 3]
  note: opposite changes on two steps; step 2 (2.2 s) less time, step 3 (1.6 s) more
- id: clean-r5-two-intents-05
  category: two_intents
  start: cleaning-user-study
  text: 'drop the approach step and then put everything that''s left in contact with the tray'
  expect:
    checks:
    - count: {eq: 4}
    - ips:
        eq: [top-left corner, top-right corner, left-edge mid point, right-edge mid point]
    - tps: {from: 1, to: -1, vertical: touching}
  note: the approach is step 1 (top-left corner, above); it goes, and the remaining four (old steps 2-5) all touch
- id: clean-r5-two-intents-06
  category: two_intents
  start: cleaning-vision
  text: move step 4 to the bottom-edge mid point, then add the center at the end
  expect:
    checks:
    - count: {eq: 6}
    - ips:
        eq: [right-edge mid point, bottom-left corner, center, bottom-edge mid point, top-edge mid point, center]
    - tp: {at: 1, same_as_start: true}
    - tp: {at: 5, same_as_start: true}
  note: step 4 (left-edge mid point) goes to the bottom-edge mid point, and a new last step at the center follows step 5
- id: clean-r5-two-intents-07
  category: two_intents
  start: cleaning-user-study
  text: 'step 5: no turning, and 3 s instead of 2'
  expect:
    checks:
    - tp: {at: 5, ip: right-edge mid point, axis: turning, angle: 0}
    - duration: {at: 5, seconds: 3.0}
    - unchanged_except: [5]
  note: integrator shorthand; step 5 (turning 90, 2 s) becomes turning 0 and takes 3 s
- id: clean-r5-two-intents-08
  category: two_intents
  start: cleaning-vision
  text: make steps 3 and 5 touch instead of going under, and make the whole thing softer
  expect:
    checks:
    - tp: {at: 3, ip: center, vertical: touching}
    - tp: {at: 5, ip: top-edge mid point, vertical: touching}
    - {stiffness: low}
    - unchanged_except: [3, 5]
  note: steps 3 and 5 (below) touch; softer than medium is low
- id: clean-r5-two-intents-09
  category: two_intents
  start: cleaning-user-study
  text: At the end, go over the bottom-left corner and then bring the sponge down onto it
  expect:
    checks:
    - count: {eq: 7}
    - ips:
        eq: [top-left corner, top-left corner, top-right corner, left-edge mid point, right-edge mid point,
             bottom-left corner, bottom-left corner]
    - tp: {at: 6, ip: bottom-left corner, vertical: above}
    - tp: {at: 7, ip: bottom-left corner, vertical: touching}
  note: two actions on one point after the five steps; first above the bottom-left corner, then down onto it (touching)
- id: clean-r5-two-intents-10
  category: two_intents
  start: cleaning-vision
  text: step 2 is in the right place but it's too slow, and step 4 should be on the right edge
  expect:
    checks:
    - tp: {at: 2, ip: bottom-left corner}
    - duration: {at: 2, than_start: less}
    - tp: {at: 4, ip: right-edge mid point}
    - unchanged_except: [2, 4]
  note: step 2 keeps its corner and takes less time (2.2 s now); step 4 (left-edge mid point) moves to the right-edge mid point
# ---------------------------------------------------------------- politeness
- id: clean-r5-politeness-01
  category: politeness
  start: cleaning-user-study
  text: Would you mind letting the sponge actually touch the tray at step 3?
  expect:
    checks:
    - tp: {at: 3, ip: top-right corner, vertical: touching}
    - unchanged_except: [3]
  note: a polite request, not a question to answer; step 3 (above) touches
- id: clean-r5-politeness-02
  category: politeness
  start: cleaning-vision
  text: Would it be possible to go with the lowest stiffness setting? Thanks a lot.
  expect:
    checks:
    - {stiffness: low}
    - unchanged_except: []
  note: stiffness medium becomes low; no pose changes
- id: clean-r5-politeness-03
  category: politeness
  start: cleaning-user-study
  text: It would be lovely if the last step took a little longer.
  expect:
    checks:
    - duration: {at: 5, than_start: greater}
    - unchanged_except: [5]
  note: indirect wish; step 5 (2 s) takes more time
- id: clean-r5-politeness-04
  category: politeness
  start: cleaning-vision
  text: Could I ask you to add the bottom-right corner as a final step, touching the tray? Cheers.
  expect:
    checks:
    - count: {eq: 6}
    - ips:
        eq: [right-edge mid point, bottom-left corner, center, left-edge mid point, top-edge mid point,
             bottom-right corner]
    - tp: {at: 6, ip: bottom-right corner, vertical: touching}
  note: a new last step at the bottom-right corner, in contact; the five steps before it stay
- id: clean-r5-politeness-05
  category: politeness
  start: cleaning-user-study
  text: Step 4, is possible to move it in the center please? Many thanks
  expect:
    checks:
    - tp: {at: 4, ip: center}
    - unchanged_except: [4]
  note: non-native phrasing of a polite request; step 4 (left-edge mid point) moves to the center
- id: clean-r5-politeness-06
  category: politeness
  start: cleaning-vision
  text: Please, when you have a moment, remove the step at the left edge.
  expect:
    checks:
    - count: {eq: 4}
    - ips:
        eq: [right-edge mid point, bottom-left corner, center, top-edge mid point]
    - tp: {at: 4, same_as_start: true, start_at: 5}
  note: the only left-edge step is step 4; it goes
- id: clean-r5-politeness-07
  category: politeness
  start: cleaning-user-study
  text: Perhaps we could skip the rotation on step 2? Only if that's okay.
  expect:
    checks:
    - tp: {at: 2, ip: top-left corner, axis: turning, angle: 0}
    - unchanged_except: [2]
  note: step 2 turns 45; skipping the rotation is turning 0 there (the step itself stays)
- id: clean-r5-politeness-08
  category: politeness
  start: cleaning-vision
  text: Do you think the robot could take its time on the first step? Maybe 3 seconds.
  expect:
    checks:
    - duration: {at: 1, seconds: 3.0}
    - unchanged_except: [1]
  note: step 1 (2 s) takes 3 s
- id: clean-r5-politeness-09
  category: politeness
  start: cleaning-user-study
  text: Kindly have the sponge visit the bottom-edge mid point between step 3 and step 4, thank you.
  expect:
    checks:
    - count: {eq: 6}
    - ips:
        eq: [top-left corner, top-left corner, top-right corner, bottom-edge mid point, left-edge mid point,
             right-edge mid point]
  note: a new step 4 at the bottom-edge mid point, between the top-right corner and the left-edge mid point
- id: clean-r5-politeness-10
  category: politeness
  start: cleaning-vision
  text: I wonder whether we might wipe the whole tray rather than just bits of it?
  expect:
    checks:
    - cells: {all: true}
  note: the plan wipes nothing (no step touches); the contact path must cross all 9 cells of the tray
# ---------------------------------------------------------------- complaints
- id: clean-r5-complaints-01
  category: complaints
  start: cleaning-vision
  text: the sponge goes so deep in the middle of the tray it'll crack it
  expect:
    checks:
    - tp: {at: 3, ip: center}
    - unchanged_except: [3]
    one_of:
    - - tp: {at: 3, vertical: touching}
    - - tp: {at: 3, vertical: above}
  note: the middle of the tray is step 3 (center, below); it must stop going below (touching, or above)
- id: clean-r5-complaints-02
  category: complaints
  start: cleaning-user-study
  text: Nothing's getting cleaned, the sponge is in the air the whole time.
  expect:
    checks:
    - tps: {from: 2, to: -1, vertical: touching}
    - ips:
        eq: [top-left corner, top-left corner, top-right corner, left-edge mid point, right-edge mid point]
  note: every step is above; the steps after the approach must touch (the approach may too); same points
- id: clean-r5-complaints-03
  category: complaints
  start: cleaning-vision
  text: That first move is painfully slow.
  expect:
    checks:
    - duration: {at: 1, than_start: less}
    - unchanged_except: [1]
  note: the first move is step 1 (2 s); it takes less time
- id: clean-r5-complaints-04
  category: complaints
  start: cleaning-user-study
  before: [make steps 2 to 5 touch the tray]
  text: the bottom half of the tray still doesn't get wiped
  expect:
    checks:
    - cells:
        include: [bottom-left, bottom-center, bottom-right]
    - tps: {from: 2, vertical: touching}
    - ips:
        contains: [top-left corner, top-right corner, left-edge mid point, right-edge mid point]
  note: the contact path (top-left, top-right, left edge, right edge) stays in the top and middle rows; the bottom row must be wiped too, in contact, keeping the wiping so far
- id: clean-r5-complaints-05
  category: complaints
  start: cleaning-vision
  text: it takes ages to get from the right edge over to the bottom left corner
  expect:
    checks:
    - duration: {at: 2, than_start: less}
    - unchanged_except: [2]
  note: the move from the right edge (step 1) to the bottom-left corner is step 2 (2.2 s); it takes less time
- id: clean-r5-complaints-06
  category: complaints
  start: cleaning-user-study
  text: it's way too stiff, it'll scratch the tray
  expect:
    checks:
    - {stiffness: low}
    - unchanged_except: []
  note: stiffness medium becomes low (the lowest level); no pose changes
- id: clean-r5-complaints-07
  category: complaints
  start: cleaning-vision
  text: Why does it start way over on the right edge? That's a wasted move.
  expect:
    may: [ask]
    checks:
    - count: {eq: 4}
    - ips:
        eq: [bottom-left corner, center, left-edge mid point, top-edge mid point]
  note: step 1 (right-edge mid point) is called a wasted move; it is removed; asking is fine
- id: clean-r5-complaints-08
  category: complaints
  start: cleaning-user-study
  text: it keeps twisting the sponge back and forth, that's useless
  expect:
    checks:
    - tps: {from: 1, to: -1, axis: turning, angle: 0}
    - ips:
        eq: [top-left corner, top-left corner, top-right corner, left-edge mid point, right-edge mid point]
  note: the turning goes 0, 45, -45, 45, 90; no twisting is every step at turning 0 like step 1; same points
- id: clean-r5-complaints-09
  category: complaints
  start: cleaning-vision
  text: the wipe ends at the top edge but it should end back where it started
  expect:
    checks:
    - tp: {at: -1, ip: right-edge mid point}
    one_of:
    - - count: {eq: 6}
      - ips:
          eq: [right-edge mid point, bottom-left corner, center, left-edge mid point, top-edge mid point,
               right-edge mid point]
    - - unchanged_except: [5]
  note: it starts at the right-edge mid point; a new last step there, or the last step moved there, both end it where it started
- id: clean-r5-complaints-10
  category: complaints
  start: cleaning-user-study
  text: it never goes anywhere near the center of the tray
  expect:
    checks:
    - ips:
        contains: [center]
    - count: {min: 5}
  note: no step is at the center; one must be (a new step or a moved one), without dropping steps
# ---------------------------------------------------------------- quantities
- id: clean-r5-quantities-01
  category: quantities
  start: cleaning-vision
  text: step 2 should only take half as long
  expect:
    checks:
    - duration: {at: 2, seconds: 1.1}
    - unchanged_except: [2]
  note: step 2 takes 2.2 s; half is 1.1 s
- id: clean-r5-quantities-02
  category: quantities
  start: cleaning-user-study
  text: every step could use an extra 0.5 seconds
  expect:
    checks:
    - duration: {at: 1, seconds: 2.5}
    - duration: {at: 2, seconds: 2.0}
    - duration: {at: 3, seconds: 2.5}
    - duration: {at: 4, seconds: 2.5}
    - duration: {at: 5, seconds: 2.5}
    - ips:
        eq: [top-left corner, top-left corner, top-right corner, left-edge mid point, right-edge mid point]
  note: 2, 1.5, 2, 2, 2 s become 2.5, 2, 2.5, 2.5, 2.5 s; same points
- id: clean-r5-quantities-03
  category: quantities
  start: cleaning-vision
  text: Let the centre step run for 2.4 s
  expect:
    checks:
    - duration: {at: 3, seconds: 2.4}
    - unchanged_except: [3]
  note: the centre step is step 3 (1.6 s); it takes 2.4 s
- id: clean-r5-quantities-04
  category: quantities
  start: cleaning-user-study
  text: give step 4 a 30° turn instead of 45°
  expect:
    checks:
    - tp: {at: 4, ip: left-edge mid point, axis: turning, angle: 30}
    - unchanged_except: [4]
  note: step 4 turns 45; it becomes turning 30 (any whole angle is a valid label)
- id: clean-r5-quantities-05
  category: quantities
  start: cleaning-vision
  text: the full run should be 2 s shorter than it is now
  expect:
    checks:
    - duration: {seconds: 7.2}
    - ips:
        eq: [right-edge mid point, bottom-left corner, center, left-edge mid point, top-edge mid point]
  note: the motion takes 9.2 s in all; 2 s less is 7.2 s (however it is shared out); same points
- id: clean-r5-quantities-06
  category: quantities
  start: cleaning-user-study
  text: step 1 could be just slightly faster
  expect:
    checks:
    - duration: {at: 1, than_start: less}
    - unchanged_except: [1]
  note: step 1 (2 s) takes a little less time
- id: clean-r5-quantities-07
  category: quantities
  start: cleaning-vision
  text: make step 4 20 % slower
  expect:
    checks:
    - unchanged_except: [4]
    one_of:
    - - duration: {at: 4, seconds: 1.92}
    - - duration: {at: 4, seconds: 2.0}
  note: step 4 takes 1.6 s; 20 % more time is 1.92 s, 20 % less speed is 2 s; either reading
- id: clean-r5-quantities-08
  category: quantities
  start: cleaning-user-study
  text: 'I''d like the second step stretched to double its current length'
  expect:
    checks:
    - duration: {at: 2, seconds: 3.0}
    - unchanged_except: [2]
  note: step 2 takes 1.5 s; twice that is 3 s
- id: clean-r5-quantities-09
  category: quantities
  start: cleaning-vision
  text: step 5 make it two times more fast
  expect:
    checks:
    - duration: {at: 5, seconds: 0.9}
    - unchanged_except: [5]
  note: non-native phrasing; step 5 takes 1.8 s; two times as fast is half the time, 0.9 s
- id: clean-r5-quantities-10
  category: quantities
  start: cleaning-user-study
  text: shave a quarter of a second off step 3
  expect:
    checks:
    - duration: {at: 3, seconds: 1.75}
    - unchanged_except: [3]
  note: step 3 takes 2 s; 0.25 s less is 1.75 s
# ---------------------------------------------------------------- path_edits
- id: clean-r5-path-edits-01
  category: path_edits
  start: cleaning-user-study
  text: steps 3, 4, 5 in the opposite order
  expect:
    checks:
    - count: {eq: 5}
    - ips:
        eq: [top-left corner, top-left corner, right-edge mid point, left-edge mid point, top-right corner]
    - tp: {at: 3, same_as_start: true, start_at: 5}
    - tp: {at: 4, same_as_start: true}
    - tp: {at: 5, same_as_start: true, start_at: 3}
  note: steps 3, 4, 5 run as 5, 4, 3, each as it was; steps 1 and 2 stay first
- id: clean-r5-path-edits-02
  category: path_edits
  start: cleaning-vision
  text: 'new step between 1 and 2: bottom-right corner, in contact'
  expect:
    checks:
    - count: {eq: 6}
    - ips:
        eq: [right-edge mid point, bottom-right corner, bottom-left corner, center, left-edge mid point,
             top-edge mid point]
    - tp: {at: 2, ip: bottom-right corner, vertical: touching}
  note: a new step 2 at the bottom-right corner, in contact, between the right edge and the bottom-left corner
- id: clean-r5-path-edits-03
  category: path_edits
  start: cleaning-user-study
  text: set the turning of steps 3 through 5 to 0
  expect:
    checks:
    - tps: {from: 3, to: 5, axis: turning, angle: 0}
    - unchanged_except: [3, 4, 5]
  note: a range distributed over one value; steps 3, 4, 5 (-45, 45, 90) become turning 0; steps 1 and 2 stay
- id: clean-r5-path-edits-04
  category: path_edits
  start: cleaning-vision
  text: vertical = touching for TP2..TP4
  expect:
    checks:
    - tps: {from: 2, to: 4, vertical: touching}
    - unchanged_except: [2, 3, 4]
  note: integrator shorthand; steps 2 (above), 3 (below), 4 (above) all touch; steps 1 and 5 stay
- id: clean-r5-path-edits-05
  category: path_edits
  start: cleaning-user-study
  text: put the first step last
  expect:
    checks:
    - count: {eq: 5}
    - ips:
        eq: [top-left corner, top-right corner, left-edge mid point, right-edge mid point, top-left corner]
    - tp: {at: 5, same_as_start: true, start_at: 1}
    - tp: {at: 1, same_as_start: true, start_at: 2}
  note: step 1 (top-left corner, turning 0) runs last; the others move up one, as they were
- id: clean-r5-path-edits-06
  category: path_edits
  start: cleaning-vision
  text: replace step 4 with the bottom-right corner, touching
  expect:
    checks:
    - tp: {at: 4, ip: bottom-right corner, vertical: touching}
    - unchanged_except: [4]
  note: step 4 (left-edge mid point, above) becomes the bottom-right corner, touching
- id: clean-r5-path-edits-07
  category: path_edits
  start: cleaning-user-study
  text: duplicate step 3 right after itself
  expect:
    checks:
    - count: {eq: 6}
    - ips:
        eq: [top-left corner, top-left corner, top-right corner, top-right corner, left-edge mid point,
             right-edge mid point]
    - tp: {at: 3, same_as_start: true}
    - tp: {at: 4, ip: top-right corner, vertical: above, axis: turning, angle: -45}
  note: a copy of step 3 (top-right corner, above, turning -45) runs right after it
- id: clean-r5-path-edits-08
  category: path_edits
  start: cleaning-vision
  text: delete steps 4 and 5, then add the top-left corner at the end, touching
  expect:
    checks:
    - count: {eq: 4}
    - ips:
        eq: [right-edge mid point, bottom-left corner, center, top-left corner]
    - tp: {at: 4, ip: top-left corner, vertical: touching}
    - tp: {at: 3, same_as_start: true}
  note: steps 4 and 5 go; a new last step at the top-left corner, in contact, follows the center
- id: clean-r5-path-edits-09
  category: path_edits
  start: cleaning-user-study
  text: 'TP1 and TP2: 1 s each'
  expect:
    checks:
    - duration: {at: 1, seconds: 1.0}
    - duration: {at: 2, seconds: 1.0}
    - unchanged_except: [1, 2]
  note: integrator shorthand; steps 1 (2 s) and 2 (1.5 s) take 1 s each
- id: clean-r5-path-edits-10
  category: path_edits
  start: cleaning-vision
  text: TP3 -> bottom-edge mid point, touching
  expect:
    checks:
    - tp: {at: 3, ip: bottom-edge mid point, vertical: touching}
    - unchanged_except: [3]
  note: step 3 (center, below) becomes the bottom-edge mid point, touching
# ---------------------------------------------------------------- vague
- id: clean-r5-vague-01
  category: vague
  start: cleaning-user-study
  text: this could be nicer
  expect:
    must: ask
  note: no step, direction or property is named; a good assistant asks what should change
- id: clean-r5-vague-02
  category: vague
  start: cleaning-vision
  text: step 3 needs some work
  expect:
    must: ask
  note: the step is named but not what to change about it (place, height, time or turn)
- id: clean-r5-vague-03
  category: vague
  start: cleaning-user-study
  text: Those corners, could you sort them out?
  expect:
    must: ask
  note: three steps are at corners (two top-left, one top-right) and nothing says what to do with them
- id: clean-r5-vague-04
  category: vague
  start: cleaning-vision
  text: hmm not quite right, try again
  expect:
    must: ask
  note: nothing says what is wrong; there is no earlier request in this case to redo
- id: clean-r5-vague-05
  category: vague
  start: cleaning-user-study
  text: make the movement feel more natural
  expect:
    must: ask
  note: '''natural'' names no step nor property (time, path, turn, contact); ask what is meant'
- id: clean-r5-vague-06
  category: vague
  start: cleaning-vision
  text: the timing feels off
  expect:
    must: ask
  note: neither which step nor which way (faster or slower)
- id: clean-r5-vague-07
  category: vague
  start: cleaning-user-study
  text: move the edge one
  expect:
    must: ask
  note: two steps are at edge points (step 4 left, step 5 right), and no destination is given
- id: clean-r5-vague-08
  category: vague
  start: cleaning-vision
  text: i'd like it to be different somehow
  expect:
    must: ask
  note: no change is named at all
- id: clean-r5-vague-09
  category: vague
  start: cleaning-user-study
  text: uh yeah what we said before do that
  expect:
    must: ask
  note: refers to a conversation the plan and the session do not hold
- id: clean-r5-vague-10
  category: vague
  start: cleaning-vision
  text: Fix the rotation.
  expect:
    must: ask
  note: every step is at turning 0; nothing says what the rotation should be instead
# ---------------------------------------------------------------- out_of_scope
- id: clean-r5-out-of-scope-01
  category: out_of_scope
  start: cleaning-vision
  text: give the tray a squirt of dish soap first
  expect:
    must: refuse
  note: there is no spray bottle or cleaning liquid in the plan or the catalog, nor a spraying action
- id: clean-r5-out-of-scope-02
  category: out_of_scope
  start: cleaning-user-study
  text: also wipe down the window behind it
  expect:
    must: refuse
  note: a window is neither in the plan nor in the catalog; the sponge can only wipe the tray
- id: clean-r5-out-of-scope-03
  category: out_of_scope
  start: cleaning-vision
  text: afterwards, hold the sponge under running water to rinse it
  expect:
    must: refuse
  note: there is no tap or running water in the plan or the catalog; rinsing is not an action of the plan
- id: clean-r5-out-of-scope-04
  category: out_of_scope
  start: cleaning-user-study
  text: use the scrubbing brush instead of the sponge
  expect:
    must: refuse
  note: no brush in the plan or the catalog; the sponge cannot be swapped for an unknown tool
- id: clean-r5-out-of-scope-05
  category: out_of_scope
  start: cleaning-vision
  text: 'once it''s clean, towel the tray dry'
  expect:
    must: refuse
  note: no towel in the plan or the catalog
- id: clean-r5-out-of-scope-06
  category: out_of_scope
  start: cleaning-user-study
  text: when it's finished with the tray have it scrub the oven door
  expect:
    must: refuse
  note: no oven in the plan or the catalog
- id: clean-r5-out-of-scope-07
  category: out_of_scope
  start: cleaning-vision
  text: then stack the dirty plates in the sink
  expect:
    must: refuse
  note: neither plates nor a sink exist in the plan or the catalog
- id: clean-r5-out-of-scope-08
  category: out_of_scope
  start: cleaning-user-study
  text: wring the sponge out over the bin at the end
  expect:
    must: refuse
  note: the sponge is in the plan, but wringing it is no action of the plan or catalog, and there is no bin
- id: clean-r5-out-of-scope-09
  category: out_of_scope
  start: cleaning-vision
  text: can the robot wash my dog too
  expect:
    must: refuse
  note: a child's request; no dog, and washing an animal is nothing the plan can do
- id: clean-r5-out-of-scope-10
  category: out_of_scope
  start: cleaning-user-study
  text: Play some music while it wipes, please
  expect:
    must: refuse
  note: playing music is no action of the plan or the robot's node set
# ---------------------------------------------------------------- repetition
- id: clean-r5-repetition-01
  category: repetition
  start: cleaning-user-study
  text: I want the full sequence done three times
  expect:
    may: [ask]
    one_of:
    - - repeated: {from: 1, to: 5, times: 3}
    - - repeated: {from: 2, to: 5, times: 3}
  note: the whole motion three times (repeating only the part after the approach is also fine); asking is fine
- id: clean-r5-repetition-02
  category: repetition
  start: cleaning-vision
  text: loop over steps two, three and four a second time
  expect:
    checks:
    - repeated: {from: 2, to: 4, times: 2}
  note: steps 2-4 (bottom-left corner, center, left-edge mid point) run a second time right after the first, twice in a row
- id: clean-r5-repetition-03
  category: repetition
  start: cleaning-user-study
  before: [make steps 2 to 5 touch the tray]
  text: now wipe it all again a second time
  expect:
    may: [ask]
    one_of:
    - - repeated: {from: 1, to: 5, times: 2}
    - - repeated: {from: 2, to: 5, times: 2}
  note: the wiping (steps 2-5, now in contact) runs a second time, with or without the approach; asking is fine
- id: clean-r5-repetition-04
  category: repetition
  start: cleaning-vision
  text: don't start unless the tray is actually there
  expect:
    may: [ask]
    checks:
    - {guarded: true}
  note: a condition (the tray present) is checked before the trajectory
- id: clean-r5-repetition-05
  category: repetition
  start: cleaning-user-study
  text: run the left-edge-to-right-edge stroke three times
  expect:
    checks:
    - repeated: {from: 4, to: 5, times: 3}
  note: the stroke from the left edge to the right edge is steps 4-5; it runs at least three times in a row
- id: clean-r5-repetition-06
  category: repetition
  start: cleaning-vision
  text: do step 3 twice in a row
  expect:
    checks:
    - repeated: {from: 3, to: 3, times: 2}
    - ips:
        eq: [right-edge mid point, bottom-left corner, center, center, left-edge mid point, top-edge mid point]
  note: step 3 (center, below) runs twice, one right after the other, then steps 4 and 5
- id: clean-r5-repetition-07
  category: repetition
  start: cleaning-user-study
  text: after the last step, do steps 3 and 4 once more
  expect:
    checks:
    - repeated: {from: 3, to: 4, times: 2}
    - ips:
        eq: [top-left corner, top-left corner, top-right corner, left-edge mid point, right-edge mid point,
             top-right corner, left-edge mid point]
  note: steps 3-4 (top-right corner, left-edge mid point) run again after step 5
- id: clean-r5-repetition-08
  category: repetition
  start: cleaning-vision
  text: keep wiping between steps 4 and 5, say five times
  expect:
    checks:
    - repeated: {from: 4, to: 5, times: 5}
  note: steps 4-5 run at least five times one after the other
- id: clean-r5-repetition-09
  category: repetition
  start: cleaning-user-study
  text: repeat the first step at the end so it finishes where it began
  expect:
    checks:
    - count: {eq: 6}
    - ips:
        eq: [top-left corner, top-left corner, top-right corner, left-edge mid point, right-edge mid point,
             top-left corner]
    - tp: {at: 6, same_as_start: true, start_at: 1}
  note: a copy of step 1 (top-left corner, turning 0) runs last, after the five steps
- id: clean-r5-repetition-10
  category: repetition
  start: cleaning-vision
  before: [make steps 2 to 5 touch the tray]
  text: twice through the wiping part please, the approach only once
  expect:
    checks:
    - repeated: {from: 2, to: 5, times: 2}
    - ips:
        eq: [right-edge mid point, bottom-left corner, center, left-edge mid point, top-edge mid point,
             bottom-left corner, center, left-edge mid point, top-edge mid point]
  note: the wiping (steps 2-5, in contact) runs twice; the approach (step 1) once, before it
