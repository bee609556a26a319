# replan paraphrase suite, round 2: cleaning a tray with a sponge (all 130 cases; the source).
# Written on 2026-12-16, after round 1 (eval/paraphrase/dev, eval/paraphrase/heldout) had been used
# up, by a helper who had not read the interpreter (src/replan/refine/) nor its tests and did not run
# it on these requests. New sentences, not rewordings of round 1.
# split_cleaning.py splits this file into dev/cleaning.yaml and heldout/cleaning.yaml: each category's
# 10 cases shuffled with one random.Random(20261217) (categories in the order of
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
seed: 20261217
round: 2
cases:
# ---------------------------------------------------------------- typos
- id: clean-r2-typos-01
  category: typos
  start: cleaning-user-study
  text: cna you crank the stifnes up to hihg
  expect:
    checks:
    - {stiffness: high}
    - unchanged_except: []
  note: stiffness to high; no pose changes
- id: clean-r2-typos-02
  category: typos
  start: cleaning-user-study
  text: step 4 shuold be tuoching the trey
  expect:
    checks:
    - tp: {at: 4, ip: left-edge mid point, vertical: touching}
    - unchanged_except: [4]
  note: only step 4's vertical changes, its point stays
- id: clean-r2-typos-03
  category: typos
  start: cleaning-vision
  text: stpe 3 -> botom rigth corner plz
  expect:
    checks:
    - tp: {at: 3, ip: bottom-right corner}
    - unchanged_except: [3]
  note: step 3 goes to the bottom-right corner; the vertical is not asked about
- id: clean-r2-typos-04
  category: typos
  start: cleaning-user-study
  text: delte the secnd step
  expect:
    checks:
    - count: {eq: 4}
    - ips:
        eq: [top-left corner, top-right corner, left-edge mid point, right-edge mid point]
    - tp: {at: 1, same_as_start: true}
    - tp: {at: 2, same_as_start: true, start_at: 3}
  note: steps 1 and 2 share the top-left corner; step 1 (turning 0, 2 s) must be the one kept
- id: clean-r2-typos-05
  category: typos
  start: cleaning-user-study
  text: turn the spounge to 0 degress on evry step
  expect:
    checks:
    - tps: {from: 1, axis: turning, angle: 0}
    - ips:
        eq: [top-left corner, top-left corner, top-right corner, left-edge mid point, right-edge mid point]
  note: every TP turning 0, the path unchanged
- id: clean-r2-typos-06
  category: typos
  start: cleaning-vision
  text: the centre step gose thru the tray, put it rigth on the surfce
  expect:
    checks:
    - tp: {at: 3, ip: center, vertical: touching}
    - unchanged_except: [3]
  note: step 3 (center, below) should touch the tray instead
- id: clean-r2-typos-07
  category: typos
  start: cleaning-user-study
  text: ad a last step at the centre, tuching
  expect:
    checks:
    - count: {eq: 6}
    - tp: {at: -1, ip: center, vertical: touching}
    - ips:
        eq: [top-left corner, top-left corner, top-right corner, left-edge mid point, right-edge mid point, center]
  note: one new TP at the end, the five others kept
- id: clean-r2-typos-08
  category: typos
  start: cleaning-user-study
  text: make step 1 a bit quiker
  expect:
    checks:
    - duration: {at: 1, than_start: less}
    - unchanged_except: [1]
  note: quicker = less time for step 1
- id: clean-r2-typos-09
  category: typos
  start: cleaning-vision
  text: wype evrything on the tray, evry single corner of it
  expect:
    checks:
    - tps: {from: 2, vertical: touching}
    - cells: {all: true}
  note: 'wipe the whole tray: contact after the approach, all 9 cells'
- id: clean-r2-typos-10
  category: typos
  start: cleaning-user-study
  text: swich step 2 and 3 arround
  expect:
    checks:
    - count: {eq: 5}
    - ips:
        eq: [top-left corner, top-right corner, top-left corner, left-edge mid point, right-edge mid point]
    - tp: {at: 2, ip: top-right corner, angle: -45}
    - tp: {at: 3, ip: top-left corner, angle: 45}
  note: steps 2 and 3 swap places, each with its own angle
# ---------------------------------------------------------------- speech
- id: clean-r2-speech-01
  category: speech
  start: cleaning-user-study
  text: yeah um the wiping part like steps two three four five they all gotta be on the tray not above it
  expect:
    checks:
    - tps: {from: 2, vertical: touching}
    - ips:
        eq: [top-left corner, top-left corner, top-right corner, left-edge mid point, right-edge mid point]
  note: steps 2-5 named one by one; all touching, the path unchanged
- id: clean-r2-speech-02
  category: speech
  start: cleaning-user-study
  text: yeah that fourth one we don't need it just take it out
  expect:
    checks:
    - count: {eq: 4}
    - ips:
        eq: [top-left corner, top-left corner, top-right corner, right-edge mid point]
  note: remove step 4 (left-edge mid point)
- id: clean-r2-speech-03
  category: speech
  start: cleaning-vision
  text: um so from step two on everything should like be touching but uh keep the first one up in the air
  expect:
    checks:
    - tp: {at: 1, same_as_start: true}
    - tps: {from: 2, vertical: touching}
    - ips:
        eq: [right-edge mid point, bottom-left corner, center, left-edge mid point, top-edge mid point]
  note: steps 2-5 touching (two were above, two below); step 1 stays above
- id: clean-r2-speech-04
  category: speech
  start: cleaning-user-study
  text: so um after the last one go to the bottom edge mid point and uh touch it there
  expect:
    checks:
    - count: {eq: 6}
    - tp: {at: -1, ip: bottom-edge mid point, vertical: touching}
    - ips:
        eq: [top-left corner, top-left corner, top-right corner, left-edge mid point, right-edge mid point,
             bottom-edge mid point]
  note: a new touching TP at the end
- id: clean-r2-speech-05
  category: speech
  start: cleaning-user-study
  text: make step uh step three slower like a lot slower
  expect:
    checks:
    - duration: {at: 3, than_start: greater}
    - unchanged_except: [3]
  note: the repeated 'step' is a filler; step 3 gets more time
- id: clean-r2-speech-06
  category: speech
  start: cleaning-user-study
  text: the stiffness uh put it on low yeah low is good
  expect:
    checks:
    - {stiffness: low}
    - unchanged_except: []
  note: stiffness low, nothing else
- id: clean-r2-speech-07
  category: speech
  start: cleaning-user-study
  text: uh move step for over to the center
  expect:
    may: [ask]
    checks:
    - tp: {at: 4, ip: center}
    - unchanged_except: [4]
  note: '''for'' is the recogniser''s spelling of ''four''; asking is fine'
- id: clean-r2-speech-08
  category: speech
  start: cleaning-user-study
  text: wait um before it lets go of the sponge can it like come back to the top left corner and touch there
  expect:
    checks:
    - count: {eq: 6}
    - tp: {at: -1, ip: top-left corner, vertical: touching}
    - ips:
        eq: [top-left corner, top-left corner, top-right corner, left-edge mid point, right-edge mid point,
             top-left corner]
  note: one new touching TP at the top-left corner after step 5 (the release comes after the trajectory)
- id: clean-r2-speech-09
  category: speech
  start: cleaning-user-study
  text: so like that last one with ninety degrees yeah make that minus forty five
  expect:
    checks:
    - tp: {at: 5, axis: turning, angle: -45}
    - unchanged_except: [5]
  note: the last step (turning 90) becomes turning -45
- id: clean-r2-speech-10
  category: speech
  start: cleaning-user-study
  text: and then uh wipe over to the button right corner and then the button left corner at the end while touching
  expect:
    may: [ask]
    checks:
    - count: {eq: 7}
    - tp: {at: 6, ip: bottom-right corner, vertical: touching}
    - tp: {at: 7, ip: bottom-left corner, vertical: touching}
    - ips:
        eq: [top-left corner, top-left corner, top-right corner, left-edge mid point, right-edge mid point,
             bottom-right corner, bottom-left corner]
    - cells:
        include: [bottom-left, bottom-center, bottom-right]
  note: '''button'' is misheard ''bottom''; two touching TPs appended, wiping the bottom edge; asking is fine'
# ---------------------------------------------------------------- number_words
- id: clean-r2-number-words-01
  category: number_words
  start: cleaning-user-study
  text: the third move needs four whole seconds
  expect:
    checks:
    - duration: {at: 3, seconds: 4.0}
    - unchanged_except: [3]
  note: step 3 takes 4 s
- id: clean-r2-number-words-02
  category: number_words
  start: cleaning-user-study
  text: I want ninety degrees on step two, not forty five
  expect:
    checks:
    - tp: {at: 2, axis: turning, angle: 90}
    - unchanged_except: [2]
  note: step 2 turning 45 becomes 90
- id: clean-r2-number-words-03
  category: number_words
  start: cleaning-user-study
  text: remove the first two steps
  expect:
    checks:
    - count: {eq: 3}
    - ips:
        eq: [top-right corner, left-edge mid point, right-edge mid point]
    - tp: {at: 1, same_as_start: true, start_at: 3}
  note: steps 1 and 2 go; the old step 3 comes first
- id: clean-r2-number-words-04
  category: number_words
  start: cleaning-vision
  text: step five should take one and a half seconds
  expect:
    checks:
    - duration: {at: 5, seconds: 1.5}
    - unchanged_except: [5]
  note: 1.5 s for step 5
- id: clean-r2-number-words-05
  category: number_words
  start: cleaning-user-study
  text: make step one twice as long
  expect:
    checks:
    - duration: {at: 1, seconds: 4.0}
    - unchanged_except: [1]
  note: '''as long'' of a move is its time: 2 s becomes 4 s'
- id: clean-r2-number-words-06
  category: number_words
  start: cleaning-user-study
  text: steps two through four should touch the tray
  expect:
    checks:
    - tps: {from: 2, to: 4, vertical: touching}
    - tp: {at: 1, same_as_start: true}
    - tp: {at: 5, same_as_start: true}
    - ips:
        eq: [top-left corner, top-left corner, top-right corner, left-edge mid point, right-edge mid point]
  note: the range 2-4 inclusive; step 5 stays above
- id: clean-r2-number-words-07
  category: number_words
  start: cleaning-vision
  text: move the fourth step to the bottom edge mid point
  expect:
    checks:
    - tp: {at: 4, ip: bottom-edge mid point}
    - unchanged_except: [4]
  note: step 4's point changes
- id: clean-r2-number-words-08
  category: number_words
  start: cleaning-user-study
  text: add a sixth step over the top-right corner
  expect:
    checks:
    - count: {eq: 6}
    - tp: {at: 6, ip: top-right corner, vertical: above}
    - ips:
        eq: [top-left corner, top-left corner, top-right corner, left-edge mid point, right-edge mid point,
             top-right corner]
  note: a sixth TP appended, above ('over') the top-right corner
- id: clean-r2-number-words-09
  category: number_words
  start: cleaning-vision
  text: all five moves should be two seconds long
  expect:
    checks:
    - duration: {at: 1, seconds: 2.0}
    - duration: {at: 2, seconds: 2.0}
    - duration: {at: 3, seconds: 2.0}
    - duration: {at: 4, seconds: 2.0}
    - duration: {at: 5, seconds: 2.0}
    - ips:
        eq: [right-edge mid point, bottom-left corner, center, left-edge mid point, top-edge mid point]
  note: every duration 2 s (four of them change)
- id: clean-r2-number-words-10
  category: number_words
  start: cleaning-user-study
  text: step three's angle should be minus thirty
  expect:
    checks:
    - tp: {at: 3, axis: turning, angle: -30}
    - unchanged_except: [3]
  note: step 3 turning -30
# ---------------------------------------------------------------- negation
- id: clean-r2-negation-01
  category: negation
  start: cleaning-user-study
  text: step three should not be rotated at all
  expect:
    checks:
    - tp: {at: 3, ip: top-right corner, axis: turning, angle: 0}
    - unchanged_except: [3]
  note: no rotation = turning 0 at step 3
- id: clean-r2-negation-02
  category: negation
  start: cleaning-user-study
  text: after the approach, not a single step should be in the air
  expect:
    checks:
    - tps: {from: 2, vertical: touching}
    - ips:
        eq: [top-left corner, top-left corner, top-right corner, left-edge mid point, right-edge mid point]
  note: steps 2-5 touching, same path
- id: clean-r2-negation-03
  category: negation
  start: cleaning-vision
  text: don't leave the sponge hanging over the left edge at step 4, press it onto the tray there
  expect:
    checks:
    - tp: {at: 4, ip: left-edge mid point, vertical: touching}
    - unchanged_except: [4]
  note: step 4 (left-edge mid point, above) touches instead
- id: clean-r2-negation-04
  category: negation
  start: cleaning-user-study
  text: don't go to the top right corner
  expect:
    may: [ask]
    checks:
    - ips:
        excludes: [top-right corner]
        contains: [top-left corner, left-edge mid point, right-edge mid point]
    - tp: {at: 1, same_as_start: true}
  note: step 3 removed or sent elsewhere (both fine); asking where to go instead is fine
- id: clean-r2-negation-05
  category: negation
  start: cleaning-user-study
  text: I don't want medium stiffness, go lower
  expect:
    checks:
    - {stiffness: low}
    - unchanged_except: []
  note: lower than medium is low
- id: clean-r2-negation-06
  category: negation
  start: cleaning-vision
  text: don't stop at the center, skip it
  expect:
    checks:
    - count: {eq: 4}
    - ips:
        eq: [right-edge mid point, bottom-left corner, left-edge mid point, top-edge mid point]
  note: step 3 (center) removed
- id: clean-r2-negation-07
  category: negation
  start: cleaning-user-study
  text: no twisting anywhere, keep the sponge at 0 degrees
  expect:
    checks:
    - tps: {from: 1, axis: turning, angle: 0}
    - ips:
        eq: [top-left corner, top-left corner, top-right corner, left-edge mid point, right-edge mid point]
  note: every TP turning 0
- id: clean-r2-negation-08
  category: negation
  start: cleaning-user-study
  text: not so fast on step 2
  expect:
    checks:
    - duration: {at: 2, than_start: greater}
    - unchanged_except: [2]
  note: slower = more time for step 2
- id: clean-r2-negation-09
  category: negation
  start: cleaning-user-study
  text: the last step doesn't need to turn that much, 45 is enough
  expect:
    checks:
    - tp: {at: 5, axis: turning, angle: 45}
    - unchanged_except: [5]
  note: step 5 turning 90 becomes 45
- id: clean-r2-negation-10
  category: negation
  start: cleaning-user-study
  text: do not remove anything, just make step 3 touch
  expect:
    checks:
    - count: {eq: 5}
    - tp: {at: 3, ip: top-right corner, vertical: touching}
    - unchanged_except: [3]
  note: the negated part is a constraint (keep all TPs); the edit is step 3 touching
# ---------------------------------------------------------------- relative
- id: clean-r2-relative-01
  category: relative
  start: cleaning-user-study
  before: [make step 3 touch the tray]
  text: do the same for the next step
  expect:
    checks:
    - tp: {at: 4, ip: left-edge mid point, vertical: touching}
    - unchanged_except: [4]
  note: '''the next step'' after step 3 is step 4; ''the same'' = touching'
- id: clean-r2-relative-02
  category: relative
  start: cleaning-user-study
  text: make the first step take as long as the second one
  expect:
    checks:
    - duration: {at: 1, seconds: 1.5}
    - unchanged_except: [1]
  note: step 2 takes 1.5 s, so step 1 does too
- id: clean-r2-relative-03
  category: relative
  start: cleaning-user-study
  text: the step after the top right corner should be slower
  expect:
    checks:
    - duration: {at: 4, than_start: greater}
    - unchanged_except: [4]
  note: the top-right corner is step 3, so step 4 gets more time
- id: clean-r2-relative-04
  category: relative
  start: cleaning-vision
  text: the step at the center should come last
  expect:
    checks:
    - count: {eq: 5}
    - ips:
        eq: [right-edge mid point, bottom-left corner, left-edge mid point, top-edge mid point, center]
  note: step 3 (center) moves to the end
- id: clean-r2-relative-05
  category: relative
  start: cleaning-user-study
  text: go through the center on the way from the left mid point to the right one
  expect:
    checks:
    - count: {eq: 6}
    - ips:
        eq: [top-left corner, top-left corner, top-right corner, left-edge mid point, center, right-edge mid point]
  note: the left and right mid points are steps 4 and 5; a new TP at the center between them
- id: clean-r2-relative-06
  category: relative
  start: cleaning-user-study
  before: ['add the bottom-right corner at the end, touching']
  text: and make that one slower
  expect:
    checks:
    - count: {eq: 6}
    - duration: {at: 6, than_start: greater}
    - unchanged_except: [6]
  note: '''that one'' is the TP just added (step 6)'
- id: clean-r2-relative-07
  category: relative
  start: cleaning-user-study
  before: [turn step 2 to 0 degrees]
  text: now step 3 the same way
  expect:
    checks:
    - tp: {at: 3, ip: top-right corner, axis: turning, angle: 0}
    - unchanged_except: [3]
  note: '''the same way'' = turning 0, as just done to step 2'
- id: clean-r2-relative-08
  category: relative
  start: cleaning-vision
  text: the second to last step should go to the top right corner
  expect:
    checks:
    - tp: {at: 4, ip: top-right corner}
    - unchanged_except: [4]
  note: second to last of five = step 4
- id: clean-r2-relative-09
  category: relative
  start: cleaning-user-study
  before: [make step 4 go above the center]
  text: actually, lower it so it touches
  expect:
    checks:
    - tp: {at: 4, ip: center, vertical: touching}
    - unchanged_except: [4]
  note: '''it'' is step 4, just moved above the center; it stays there and touches'
- id: clean-r2-relative-10
  category: relative
  start: cleaning-vision
  before: [add a step at the end above the bottom-right corner]
  text: lower that new one onto the tray
  expect:
    checks:
    - count: {eq: 6}
    - tp: {at: -1, ip: bottom-right corner, vertical: touching}
    - unchanged_except: [6]
  note: '''that new one'' is the step just added above the bottom-right corner (step 6); onto the tray = touching'
# ---------------------------------------------------------------- two_intents
- id: clean-r2-two-intents-01
  category: two_intents
  start: cleaning-user-study
  text: delete step 1 and make the rest touch the tray
  expect:
    checks:
    - count: {eq: 4}
    - ips:
        eq: [top-left corner, top-right corner, left-edge mid point, right-edge mid point]
    - tp: {at: 1, ip: top-left corner, angle: 45}
    - tps: {from: 1, vertical: touching}
  note: the old step 1 (turning 0) goes; the four left all touch
- id: clean-r2-two-intents-02
  category: two_intents
  start: cleaning-user-study
  text: send step 1 over to the top right corner, and while you're at it step 5 to the bottom right one
  expect:
    checks:
    - tp: {at: 1, ip: top-right corner}
    - tp: {at: 5, ip: bottom-right corner}
    - unchanged_except: [1, 5]
  note: two point changes, each on its own step
- id: clean-r2-two-intents-03
  category: two_intents
  start: cleaning-vision
  text: lower step 2 until it touches, and raise step 3 so it touches too instead of being under the tray
  expect:
    checks:
    - tp: {at: 2, ip: bottom-left corner, vertical: touching}
    - tp: {at: 3, ip: center, vertical: touching}
    - unchanged_except: [2, 3]
  note: one step comes down, the other up; both end touching
- id: clean-r2-two-intents-04
  category: two_intents
  start: cleaning-user-study
  text: speed up step 1 but slow down step 5
  expect:
    checks:
    - duration: {at: 1, than_start: less}
    - duration: {at: 5, than_start: greater}
    - unchanged_except: [1, 5]
  note: opposite changes on two steps
- id: clean-r2-two-intents-05
  category: two_intents
  start: cleaning-user-study
  text: use high stiffness and take out the last step
  expect:
    checks:
    - {stiffness: high}
    - count: {eq: 4}
    - ips:
        eq: [top-left corner, top-left corner, top-right corner, left-edge mid point]
  note: stiffness high and step 5 removed
- id: clean-r2-two-intents-06
  category: two_intents
  start: cleaning-user-study
  text: keep step 4 where it is, but turn it to zero
  expect:
    checks:
    - tp: {at: 4, ip: left-edge mid point, vertical: above, axis: turning, angle: 0}
    - unchanged_except: [4]
  note: position and height of step 4 kept, only its angle changes
- id: clean-r2-two-intents-07
  category: two_intents
  start: cleaning-vision
  text: swap steps 4 and 5, then make the new last one touch
  expect:
    checks:
    - count: {eq: 5}
    - ips:
        eq: [right-edge mid point, bottom-left corner, center, top-edge mid point, left-edge mid point]
    - tp: {at: -1, ip: left-edge mid point, vertical: touching}
  note: after the swap the last step is the left-edge mid point; it touches
- id: clean-r2-two-intents-08
  category: two_intents
  start: cleaning-user-study
  text: after the right-edge mid point, wipe on to the bottom-left corner and from there to the bottom-right corner, staying on the tray
  expect:
    checks:
    - count: {eq: 7}
    - tp: {at: 6, ip: bottom-left corner, vertical: touching}
    - tp: {at: 7, ip: bottom-right corner, vertical: touching}
    - ips:
        eq: [top-left corner, top-left corner, top-right corner, left-edge mid point, right-edge mid point,
             bottom-left corner, bottom-right corner]
  note: two new touching TPs after step 5, in that order
- id: clean-r2-two-intents-09
  category: two_intents
  start: cleaning-user-study
  text: leave the corners alone and send step 4 to the bottom edge mid point instead
  expect:
    checks:
    - tp: {at: 4, ip: bottom-edge mid point}
    - unchanged_except: [4]
  note: steps 1-3 (the corners) kept; step 4 moves
- id: clean-r2-two-intents-10
  category: two_intents
  start: cleaning-vision
  text: get rid of step 3; the others all at 45 degrees
  expect:
    checks:
    - count: {eq: 4}
    - ips:
        eq: [right-edge mid point, bottom-left corner, left-edge mid point, top-edge mid point]
    - tps: {from: 1, axis: turning, angle: 45}
  note: the center step goes; the four left turn to 45
# ---------------------------------------------------------------- politeness
- id: clean-r2-politeness-01
  category: politeness
  start: cleaning-user-study
  text: would you mind turning the sponge to -90 degrees at step 5?
  expect:
    checks:
    - tp: {at: 5, axis: turning, angle: -90}
    - unchanged_except: [5]
  note: step 5 turning 90 becomes -90
- id: clean-r2-politeness-02
  category: politeness
  start: cleaning-user-study
  text: would you be so kind as to give step 1 more time?
  expect:
    checks:
    - duration: {at: 1, than_start: greater}
    - unchanged_except: [1]
  note: more time for step 1
- id: clean-r2-politeness-03
  category: politeness
  start: cleaning-vision
  text: please could step 5 be at the top-right corner instead, thank you
  expect:
    checks:
    - tp: {at: 5, ip: top-right corner}
    - unchanged_except: [5]
  note: step 5's point changes
- id: clean-r2-politeness-04
  category: politeness
  start: cleaning-vision
  text: would it be okay to leave out the first step?
  expect:
    checks:
    - count: {eq: 4}
    - ips:
        eq: [bottom-left corner, center, left-edge mid point, top-edge mid point]
  note: step 1 (right-edge mid point) removed
- id: clean-r2-politeness-05
  category: politeness
  start: cleaning-user-study
  text: sorry to be a pain, but could the stiffness go up to high?
  expect:
    checks:
    - {stiffness: high}
    - unchanged_except: []
  note: stiffness high
- id: clean-r2-politeness-06
  category: politeness
  start: cleaning-user-study
  text: if possible, I'd like the sponge to finish at the bottom-left corner, touching it
  expect:
    checks:
    - tp: {at: -1, ip: bottom-left corner, vertical: touching}
    - count: {min: 5}
    - ips:
        contains: [top-left corner, top-right corner, left-edge mid point]
  note: the last TP is the bottom-left corner, touching; appended or replacing step 5 are both fine
- id: clean-r2-politeness-07
  category: politeness
  start: cleaning-user-study
  text: would it be possible for step 2 to not turn so much, maybe just 20 degrees?
  expect:
    checks:
    - tp: {at: 2, axis: turning, angle: 20}
    - unchanged_except: [2]
  note: step 2 turning 45 becomes 20
- id: clean-r2-politeness-08
  category: politeness
  start: cleaning-vision
  text: may I ask you to add one more step at the end, on the top-left corner, touching the tray?
  expect:
    checks:
    - count: {eq: 6}
    - tp: {at: 6, ip: top-left corner, vertical: touching}
    - ips:
        eq: [right-edge mid point, bottom-left corner, center, left-edge mid point, top-edge mid point,
             top-left corner]
  note: one touching TP appended
- id: clean-r2-politeness-09
  category: politeness
  start: cleaning-user-study
  text: please, could steps 3 and 5 both use 0 degrees?
  expect:
    checks:
    - tp: {at: 3, axis: turning, angle: 0}
    - tp: {at: 5, axis: turning, angle: 0}
    - unchanged_except: [3, 5]
  note: two named steps, not the range 3-5 (step 4 keeps 45)
- id: clean-r2-politeness-10
  category: politeness
  start: cleaning-user-study
  text: could you kindly make the whole motion a little slower?
  expect:
    checks:
    - duration: {than_start: greater}
    - ips:
        eq: [top-left corner, top-left corner, top-right corner, left-edge mid point, right-edge mid point]
  note: the total time grows; the path stays
# ---------------------------------------------------------------- complaints
- id: clean-r2-complaints-01
  category: complaints
  start: cleaning-user-study
  text: the sponge never even makes contact with the tray
  expect:
    checks:
    - tps: {from: 2, vertical: touching}
    - ips:
        contains: [top-left corner, top-left corner, top-right corner, left-edge mid point, right-edge mid point]
  note: every step after the approach should touch; the path kept (adding steps is fine)
- id: clean-r2-complaints-02
  category: complaints
  start: cleaning-vision
  text: it crashes into the tray at step 3
  expect:
    checks:
    - count: {eq: 5}
    - ips:
        eq: [right-edge mid point, bottom-left corner, center, left-edge mid point, top-edge mid point]
    - tp: {at: 1, same_as_start: true}
    - tp: {at: 2, same_as_start: true}
    - tp: {at: 4, same_as_start: true}
    one_of:
    - - tp: {at: 3, vertical: touching}
    - - tp: {at: 3, vertical: above}
  note: step 3 is below the tray; touching (for wiping) or above both stop the crash; fixing step 5 (also below) too is fine
- id: clean-r2-complaints-03
  category: complaints
  start: cleaning-user-study
  text: step 2 is so rushed
  expect:
    checks:
    - duration: {at: 2, than_start: greater}
    - unchanged_except: [2]
  note: rushed = too little time; step 2 slower
- id: clean-r2-complaints-04
  category: complaints
  start: cleaning-user-study
  text: the bottom edge of the tray is still dirty
  expect:
    checks:
    - cells:
        include: [bottom-left, bottom-center, bottom-right]
    - ips:
        contains: [top-left corner, top-right corner, left-edge mid point, right-edge mid point]
  note: the contact path must cross the bottom row; the existing path stays in the plan
- id: clean-r2-complaints-05
  category: complaints
  start: cleaning-user-study
  text: it is way too stiff, the arm is like a brick
  expect:
    checks:
    - {stiffness: low}
    - unchanged_except: []
  note: below medium is low
- id: clean-r2-complaints-06
  category: complaints
  start: cleaning-vision
  text: it goes under the tray at the end
  expect:
    checks:
    - count: {eq: 5}
    - ips:
        eq: [right-edge mid point, bottom-left corner, center, left-edge mid point, top-edge mid point]
    - tp: {at: 1, same_as_start: true}
    - tp: {at: 2, same_as_start: true}
    - tp: {at: 4, same_as_start: true}
    one_of:
    - - tp: {at: -1, vertical: touching}
    - - tp: {at: -1, vertical: above}
  note: the last step is below the tray; touching or above both fix it; fixing step 3 (also below) too is fine
- id: clean-r2-complaints-07
  category: complaints
  start: cleaning-user-study
  text: there's still dirt all along the left side
  expect:
    checks:
    - cells:
        include: [top-left, middle-left, bottom-left]
  note: the contact path must cover the left column of the grid
- id: clean-r2-complaints-08
  category: complaints
  start: cleaning-user-study
  text: the last move is way too quick, it jerks
  expect:
    checks:
    - duration: {at: 5, than_start: greater}
    - unchanged_except: [5]
  note: step 5 slower
- id: clean-r2-complaints-09
  category: complaints
  start: cleaning-vision
  text: it doesn't touch the tray anywhere, it's either floating over it or digging into it
  expect:
    checks:
    - tps: {from: 2, vertical: touching}
    - ips:
        contains: [right-edge mid point, bottom-left corner, center, left-edge mid point, top-edge mid point]
  note: above and below both become touching after the approach; the path kept
- id: clean-r2-complaints-10
  category: complaints
  start: cleaning-user-study
  before: [make the sponge touch the tray from step 2 onwards]
  text: it only cleans the upper half
  expect:
    checks:
    - cells:
        include: [bottom-left, bottom-center, bottom-right]
    - tps: {from: 2, vertical: touching}
    - ips:
        contains: [top-left corner, top-right corner, left-edge mid point, right-edge mid point]
  note: the lower part (bottom row) must be wiped too, in contact, keeping what is there
# ---------------------------------------------------------------- quantities
- id: clean-r2-quantities-01
  category: quantities
  start: cleaning-user-study
  text: step 4 should take 3.5 s
  expect:
    checks:
    - duration: {at: 4, seconds: 3.5}
    - unchanged_except: [4]
  note: 3.5 s for step 4
- id: clean-r2-quantities-02
  category: quantities
  start: cleaning-user-study
  text: cut every step to half its time
  expect:
    checks:
    - duration: {at: 1, seconds: 1.0}
    - duration: {at: 2, seconds: 0.75}
    - duration: {at: 3, seconds: 1.0}
    - duration: {at: 4, seconds: 1.0}
    - duration: {at: 5, seconds: 1.0}
    - ips:
        eq: [top-left corner, top-left corner, top-right corner, left-edge mid point, right-edge mid point]
  note: each duration halved (2 s -> 1 s, 1.5 s -> 0.75 s)
- id: clean-r2-quantities-03
  category: quantities
  start: cleaning-user-study
  text: turn step 3 by another 45 degrees
  expect:
    may: [ask]
    checks:
    - unchanged_except: [3]
    one_of:
    - - tp: {at: 3, axis: turning, angle: -90}
    - - tp: {at: 3, axis: turning, angle: 0}
  note: step 3 is at -45; 'another 45' further the same way is -90, read as +45 it is 0; both fine, asking too
- id: clean-r2-quantities-04
  category: quantities
  start: cleaning-vision
  text: add 0.4 seconds to step 2
  expect:
    checks:
    - duration: {at: 2, seconds: 2.6}
    - unchanged_except: [2]
  note: 2.2 s + 0.4 s
- id: clean-r2-quantities-05
  category: quantities
  start: cleaning-user-study
  text: step 1 only needs a quarter of a second
  expect:
    checks:
    - duration: {at: 1, seconds: 0.25}
    - unchanged_except: [1]
  note: 0.25 s for step 1
- id: clean-r2-quantities-06
  category: quantities
  start: cleaning-user-study
  text: take 30 degrees off the rotation of the last step
  expect:
    checks:
    - tp: {at: 5, axis: turning, angle: 60}
    - unchanged_except: [5]
  note: 90 - 30 = 60
- id: clean-r2-quantities-07
  category: quantities
  start: cleaning-user-study
  text: one more second for the final move
  expect:
    checks:
    - duration: {at: 5, seconds: 3.0}
    - unchanged_except: [5]
  note: 2 s + 1 s
- id: clean-r2-quantities-08
  category: quantities
  start: cleaning-user-study
  text: the whole thing should take 12 seconds in total
  expect:
    may: [ask]
    checks:
    - duration: {seconds: 12.0}
    - ips:
        eq: [top-left corner, top-left corner, top-right corner, left-edge mid point, right-edge mid point]
  note: total 12 s (now 9.5 s), spread over the steps in any way; asking how to spread it is fine
- id: clean-r2-quantities-09
  category: quantities
  start: cleaning-vision
  text: make each step 20% longer
  expect:
    checks:
    - duration: {at: 1, seconds: 2.4}
    - duration: {at: 2, seconds: 2.64}
    - duration: {at: 3, seconds: 1.92}
    - duration: {at: 4, seconds: 1.92}
    - duration: {at: 5, seconds: 2.16}
    - ips:
        eq: [right-edge mid point, bottom-left corner, center, left-edge mid point, top-edge mid point]
  note: each duration x 1.2 (the check allows 0.05 s)
- id: clean-r2-quantities-10
  category: quantities
  start: cleaning-user-study
  text: step 2 is 1.5 s now; bump it to 1.8
  expect:
    checks:
    - duration: {at: 2, seconds: 1.8}
    - unchanged_except: [2]
  note: an absolute duration, the unit given before
# ---------------------------------------------------------------- path_edits
- id: clean-r2-path-edits-01
  category: path_edits
  start: cleaning-user-study
  text: between TP3 and TP4, add a pose at the bottom-edge mid point
  expect:
    checks:
    - count: {eq: 6}
    - ips:
        eq: [top-left corner, top-left corner, top-right corner, bottom-edge mid point, left-edge mid point,
             right-edge mid point]
  note: a new TP 4; the old 4 and 5 shift to 5 and 6
- id: clean-r2-path-edits-02
  category: path_edits
  start: cleaning-user-study
  text: move step 2 to the end
  expect:
    checks:
    - count: {eq: 5}
    - ips:
        eq: [top-left corner, top-right corner, left-edge mid point, right-edge mid point, top-left corner]
    - tp: {at: -1, ip: top-left corner, angle: 45}
  note: the TP at the top-left corner turning 45 goes last
- id: clean-r2-path-edits-03
  category: path_edits
  start: cleaning-vision
  text: reverse the order of steps 2 to 5
  expect:
    checks:
    - count: {eq: 5}
    - ips:
        eq: [right-edge mid point, top-edge mid point, left-edge mid point, center, bottom-left corner]
  note: step 1 stays first, 2-5 reversed
- id: clean-r2-path-edits-04
  category: path_edits
  start: cleaning-user-study
  text: 'TP2-TP5: vertical touching, turning 0'
  expect:
    checks:
    - tps: {from: 2, to: 5, vertical: touching, axis: turning, angle: 0}
    - tp: {at: 1, same_as_start: true}
    - ips:
        eq: [top-left corner, top-left corner, top-right corner, left-edge mid point, right-edge mid point]
  note: an integrator's terse edit of a range, two label components
- id: clean-r2-path-edits-05
  category: path_edits
  start: cleaning-vision
  text: duplicate step 4
  expect:
    checks:
    - count: {eq: 6}
    - ips:
        eq: [right-edge mid point, bottom-left corner, center, left-edge mid point, left-edge mid point,
             top-edge mid point]
    - tp: {at: 5, ip: left-edge mid point, vertical: above, axis: turning, angle: 0}
  note: a copy of step 4 right after it
- id: clean-r2-path-edits-06
  category: path_edits
  start: cleaning-user-study
  text: set the vertical of step 2 to touching and leave the rest
  expect:
    checks:
    - tp: {at: 2, ip: top-left corner, vertical: touching}
    - unchanged_except: [2]
  note: one label component of one step
- id: clean-r2-path-edits-07
  category: path_edits
  start: cleaning-user-study
  text: approach from above the center instead of the top left corner
  expect:
    checks:
    - tp: {at: 1, ip: center, vertical: above}
    - unchanged_except: [1]
  note: the approach is TP1 (top-left corner, above); it moves to above the center
- id: clean-r2-path-edits-08
  category: path_edits
  start: cleaning-vision
  text: 'steps 2, 3 and 4: turning 90 degrees'
  expect:
    checks:
    - tps: {from: 2, to: 4, axis: turning, angle: 90}
    - tp: {at: 1, same_as_start: true}
    - tp: {at: 5, same_as_start: true}
    - ips:
        eq: [right-edge mid point, bottom-left corner, center, left-edge mid point, top-edge mid point]
  note: three listed steps turn to 90
- id: clean-r2-path-edits-09
  category: path_edits
  start: cleaning-user-study
  text: delete everything after step 3
  expect:
    checks:
    - count: {eq: 3}
    - ips:
        eq: [top-left corner, top-left corner, top-right corner]
    - tp: {at: 3, same_as_start: true}
  note: steps 4 and 5 go, step 3 kept
- id: clean-r2-path-edits-10
  category: path_edits
  start: cleaning-vision
  text: put step 2 after step 4
  expect:
    checks:
    - count: {eq: 5}
    - ips:
        eq: [right-edge mid point, center, left-edge mid point, bottom-left corner, top-edge mid point]
  note: step 2 (bottom-left corner) moves to just after the old step 4
# ---------------------------------------------------------------- vague
- id: clean-r2-vague-01
  category: vague
  start: cleaning-user-study
  text: I expected something different
  expect: {must: ask}
  note: says only that it is not what was wanted
- id: clean-r2-vague-02
  category: vague
  start: cleaning-user-study
  text: hmm, try something else
  expect: {must: ask}
  note: no definite change
- id: clean-r2-vague-03
  category: vague
  start: cleaning-user-study
  text: change it a bit
  expect: {must: ask}
  note: neither what nor how
- id: clean-r2-vague-04
  category: vague
  start: cleaning-user-study
  text: I don't like step 3
  expect: {must: ask}
  note: the step is named, but not what is wrong with it
- id: clean-r2-vague-05
  category: vague
  start: cleaning-user-study
  text: do it the way my colleague showed you
  expect: {must: ask}
  note: refers to something the assistant never saw
- id: clean-r2-vague-06
  category: vague
  start: cleaning-user-study
  text: that's not quite what I had in mind
  expect: {must: ask}
  note: no hint of what was in mind
- id: clean-r2-vague-07
  category: vague
  start: cleaning-user-study
  text: adjust the angle
  expect: {must: ask}
  note: neither which step nor which angle
- id: clean-r2-vague-08
  category: vague
  start: cleaning-user-study
  text: move it over there
  expect: {must: ask}
  note: neither 'it' nor 'there' is known
- id: clean-r2-vague-09
  category: vague
  start: cleaning-vision
  text: adjust the timing
  expect: {must: ask}
  note: neither which step nor faster or slower
- id: clean-r2-vague-10
  category: vague
  start: cleaning-user-study
  text: step 4 needs to be different
  expect: {must: ask}
  note: the step is named, not the change
# ---------------------------------------------------------------- out_of_scope
- id: clean-r2-out-of-scope-01
  category: out_of_scope
  start: cleaning-user-study
  text: also clean the sink afterwards
  expect: {must: refuse}
  note: no sink in the plan or the catalog
- id: clean-r2-out-of-scope-02
  category: out_of_scope
  start: cleaning-user-study
  text: can you do it with a scrubbing brush? the sponge is useless
  expect: {must: refuse}
  note: no brush in the plan or the catalog
- id: clean-r2-out-of-scope-03
  category: out_of_scope
  start: cleaning-vision
  text: put a drop of detergent on the tray before you start
  expect: {must: refuse}
  note: no detergent in the plan or the catalog
- id: clean-r2-out-of-scope-04
  category: out_of_scope
  start: cleaning-user-study
  text: scrub the plate next to the tray too
  expect: {must: refuse}
  note: no plate in the plan or the catalog
- id: clean-r2-out-of-scope-05
  category: out_of_scope
  start: cleaning-user-study
  text: put the sponge back in the bucket when you're done
  expect: {must: refuse}
  note: no bucket in the plan or the catalog
- id: clean-r2-out-of-scope-06
  category: out_of_scope
  start: cleaning-vision
  text: squeeze the water out of the sponge before you start
  expect: {must: refuse}
  note: no squeezing action; the plan only grasps, moves and releases the sponge
- id: clean-r2-out-of-scope-07
  category: out_of_scope
  start: cleaning-user-study
  text: the floor is sticky too, mop it
  expect: {must: refuse}
  note: no floor, no mop
- id: clean-r2-out-of-scope-08
  category: out_of_scope
  start: cleaning-user-study
  text: open the window, it smells in here
  expect: {must: refuse}
  note: no window in the plan or the catalog
- id: clean-r2-out-of-scope-09
  category: out_of_scope
  start: cleaning-vision
  text: empty the crumbs into the bin afterwards
  expect: {must: refuse}
  note: no bin, no emptying action
- id: clean-r2-out-of-scope-10
  category: out_of_scope
  start: cleaning-user-study
  text: sing a song while you clean
  expect: {must: refuse}
  note: the robot has no such action
# ---------------------------------------------------------------- repetition
- id: clean-r2-repetition-01
  category: repetition
  start: cleaning-user-study
  before: [make steps 2 to 5 touch the tray]
  text: go over it three times
  expect:
    may: [ask]
    checks:
    - repeated: {from: 2, to: 5, times: 3}
  note: the wiping (steps 2-5) three times in all; asking is fine
- id: clean-r2-repetition-02
  category: repetition
  start: cleaning-user-study
  text: do steps 3 and 4 one more time
  expect:
    may: [ask]
    checks:
    - repeated: {from: 3, to: 4, times: 2}
  note: steps 3-4 run twice
- id: clean-r2-repetition-03
  category: repetition
  start: cleaning-vision
  text: those last two moves, do them a couple more times
  expect:
    may: [ask]
    checks:
    - repeated: {from: 4, to: 5, times: 3}
  note: a couple more = at least two more, so steps 4-5 at least three times in all; asking how many is fine
- id: clean-r2-repetition-04
  category: repetition
  start: cleaning-user-study
  text: only start wiping when the sponge is actually in the gripper
  expect:
    may: [ask]
    checks:
    - {guarded: true}
  note: a condition (the sponge held) before the trajectory
- id: clean-r2-repetition-05
  category: repetition
  start: cleaning-vision
  text: first see whether the tray is on the table, and only then wipe
  expect:
    may: [ask]
    checks:
    - {guarded: true}
  note: a condition (the tray present) before the trajectory
- id: clean-r2-repetition-06
  category: repetition
  start: cleaning-user-study
  before: [make every step after the first touch the tray]
  text: wipe back and forth between the two mid points 3 times
  expect:
    may: [ask]
    checks:
    - repeated: {from: 4, to: 5, times: 3}
  note: left-edge mid point -> right-edge mid point (steps 4-5) at least three times
- id: clean-r2-repetition-07
  category: repetition
  start: cleaning-user-study
  text: loop the whole trajectory twice
  expect:
    may: [ask]
    one_of:
    - - repeated: {from: 1, to: 5, times: 2}
    - - repeated: {from: 2, to: 5, times: 2}
  note: all five TPs twice; repeating only the part after the approach is also fine
- id: clean-r2-repetition-08
  category: repetition
  start: cleaning-user-study
  text: do step 2 again at the end
  expect:
    checks:
    - count: {eq: 6}
    - tp: {at: 6, ip: top-left corner, vertical: above, axis: turning, angle: 45}
    - ips:
        eq: [top-left corner, top-left corner, top-right corner, left-edge mid point, right-edge mid point,
             top-left corner]
  note: a copy of step 2 (top-left corner, above, turning 45) appended
- id: clean-r2-repetition-09
  category: repetition
  start: cleaning-user-study
  text: keep wiping until the tray is clean
  expect:
    must: ask
    may: [refuse]
  note: the plan cannot sense how clean the tray is; ask how many times (or say it cannot)
- id: clean-r2-repetition-10
  category: repetition
  start: cleaning-user-study
  before: [make steps 2 to 5 touch the tray]
  text: repeat the part from the top right corner to the end two more times
  expect:
    may: [ask]
    checks:
    - repeated: {from: 3, to: 5, times: 3}
  note: steps 3-5 (top-right corner to the end) three times in all
