# replan paraphrase suite: cleaning a tray with a sponge (dev half).
# Requests written the way people talk to a robot (typos, speech transcripts, number words,
# negation, relative references, two wishes at once, politeness, complaints, quantities, explicit
# path edits, vague requests, out-of-scope requests, repetition and conditions), each with an
# objective expectation checked by code (docs/evaluation.md, "Paraphrase suite").
# Development half: free to read and to tune the interpreter on.
# Split: the cases of each category were shuffled with random.Random(20261216) (one generator, categories
# in the order of replan.eval.paraphrase.Category) and the first half of each went to dev.
# Start plans (replan examples):
#   cleaning-user-study  TP1 top-left corner, above, turning 0 (2 s); TP2 top-left corner, above, turning 45
#                        (1.5 s); TP3 top-right corner, above, turning -45; TP4 left-edge mid point, above,
#                        turning 45; TP5 right-edge mid point, above, turning 90 (2 s each); stiffness medium
#   cleaning-vision      TP1 right-edge mid point, above (2 s); TP2 bottom-left corner, above (2.2 s);
#                        TP3 center, below (1.6 s); TP4 left-edge mid point, above (1.6 s);
#                        TP5 top-edge mid point, below (1.8 s); all turning 0; stiffness medium
task: cleaning
half: dev
seed: 20261216
cases:
- id: clean-typos-01
  category: typos
  start: cleaning-user-study
  text: plese make the spnge tuch the tray from step 2 onwards
  expect:
    checks:
    - tps: {from: 2, vertical: touching}
    - ips:
        eq: [top-left corner, top-left corner, top-right corner, left-edge mid point, right-edge mid point]
- id: clean-typos-03
  category: typos
  start: cleaning-user-study
  text: step 3 shoud go to the centre of the tary
  expect:
    checks:
    - tp: {at: 3, ip: center}
    - unchanged_except: [3]
- id: clean-typos-06
  category: typos
  start: cleaning-user-study
  text: use low stifness for the wipping
  expect:
    checks:
    - {stiffness: low}
    - unchanged_except: []
- id: clean-typos-09
  category: typos
  start: cleaning-vision
  text: step too should be abvoe the center
  expect:
    may: [ask]
    checks:
    - tp: {at: 2, ip: center, vertical: above}
    - unchanged_except: [2]
  note: '''too'' is most likely ''two''; asking is fine'
- id: clean-typos-10
  category: typos
  start: cleaning-user-study
  text: whipe the botom half of the tray aswell
  expect:
    checks:
    - cells:
        include: [bottom-left, bottom-center, bottom-right]
    - ips:
        contains: [top-left corner, top-right corner]
  note: '''as well'': the top part stays in the plan'
- id: clean-speech-02
  category: speech
  start: cleaning-user-study
  text: okay uh can you can you clean the whole the whole tray
  expect:
    checks:
    - tps: {from: 2, vertical: touching}
    - cells: {all: true}
    - {stiffness: low}
- id: clean-speech-03
  category: speech
  start: cleaning-user-study
  text: so step five um step five should go to the the bottom right corner
  expect:
    checks:
    - tp: {at: 5, ip: bottom-right corner}
    - unchanged_except: [5]
- id: clean-speech-04
  category: speech
  start: cleaning-user-study
  text: and then uh add the bottom left corner at the end like touching it
  expect:
    checks:
    - count: {eq: 6}
    - tp: {at: -1, ip: bottom-left corner, vertical: touching}
    - tp: {at: 5, same_as_start: true}
- id: clean-speech-07
  category: speech
  start: cleaning-user-study
  text: um remove step two i guess
  expect:
    checks:
    - count: {eq: 4}
    - ips:
        eq: [top-left corner, top-right corner, left-edge mid point, right-edge mid point]
- id: clean-speech-08
  category: speech
  start: cleaning-vision
  text: so basically um go over the whole tray while touching it the whole time
  expect:
    checks:
    - tps: {from: 2, vertical: touching}
    - cells: {all: true}
- id: clean-number-words-02
  category: number_words
  start: cleaning-user-study
  text: turn step four to minus forty five degrees
  expect:
    checks:
    - tp: {at: 4, axis: turning, angle: -45}
    - unchanged_except: [4]
- id: clean-number-words-03
  category: number_words
  start: cleaning-user-study
  text: make step two take three seconds
  expect:
    checks:
    - duration: {at: 2, seconds: 3.0}
    - unchanged_except: [2]
- id: clean-number-words-04
  category: number_words
  start: cleaning-user-study
  text: the fifth step should be at the center
  expect:
    checks:
    - tp: {at: 5, ip: center}
    - unchanged_except: [5]
- id: clean-number-words-05
  category: number_words
  start: cleaning-user-study
  text: delete steps two and three
  expect:
    checks:
    - count: {eq: 3}
    - ips:
        eq: [top-left corner, left-edge mid point, right-edge mid point]
- id: clean-number-words-09
  category: number_words
  start: cleaning-user-study
  text: make step four last half a second longer
  expect:
    checks:
    - duration: {at: 4, seconds: 2.5}
    - unchanged_except: [4]
- id: clean-negation-01
  category: negation
  start: cleaning-user-study
  text: don't hover above the tray, the sponge has to touch it from step two
  expect:
    checks:
    - tps: {from: 2, vertical: touching}
    - ips:
        eq: [top-left corner, top-left corner, top-right corner, left-edge mid point, right-edge mid point]
- id: clean-negation-05
  category: negation
  start: cleaning-user-study
  text: never lift the sponge while you wipe the whole tray
  expect:
    checks:
    - tps: {from: 2, vertical: touching}
    - cells: {all: true}
- id: clean-negation-06
  category: negation
  start: cleaning-user-study
  text: it shouldn't be that stiff
  expect:
    checks:
    - {stiffness: low}
    - unchanged_except: []
- id: clean-negation-07
  category: negation
  start: cleaning-vision
  text: step five is not below the tray, it should be touching it
  expect:
    checks:
    - tp: {at: 5, ip: top-edge mid point, vertical: touching}
    - unchanged_except: [5]
- id: clean-negation-09
  category: negation
  start: cleaning-user-study
  text: no, not the top right corner in step three, the bottom right corner
  expect:
    checks:
    - tp: {at: 3, ip: bottom-right corner}
    - unchanged_except: [3]
- id: clean-relative-01
  category: relative
  start: cleaning-user-study
  before: ['add a step at the end at the bottom left corner, touching']
  text: actually make the last one the bottom right corner
  expect:
    checks:
    - count: {eq: 6}
    - tp: {at: -1, ip: bottom-right corner}
    - unchanged_except: [6]
- id: clean-relative-03
  category: relative
  start: cleaning-user-study
  text: make the step before the last one touch the tray
  expect:
    checks:
    - tp: {at: 4, ip: left-edge mid point, vertical: touching}
    - unchanged_except: [4]
- id: clean-relative-06
  category: relative
  start: cleaning-user-study
  before: ['add the center at the end, touching']
  text: move that one before step 3
  expect:
    checks:
    - count: {eq: 6}
    - ips:
        eq: [top-left corner, top-left corner, center, top-right corner, left-edge mid point, right-edge mid point]
- id: clean-relative-07
  category: relative
  start: cleaning-user-study
  text: step 5 should have the same angle as step 4
  expect:
    checks:
    - tp: {at: 5, axis: turning, angle: 45}
    - unchanged_except: [5]
- id: clean-relative-09
  category: relative
  start: cleaning-user-study
  before: [step 5 should go to the bottom right corner]
  text: hmm, put it back where it was
  expect:
    may: [ask]
    checks:
    - tp: {at: 5, ip: right-edge mid point}
  note: '''it'' is the step just changed; an undo-like request, asking is fine'
- id: clean-two-intents-02
  category: two_intents
  start: cleaning-user-study
  text: make step 3 slower and step 4 faster
  expect:
    checks:
    - duration: {at: 3, than_start: greater}
    - duration: {at: 4, than_start: less}
    - unchanged_except: [3, 4]
- id: clean-two-intents-03
  category: two_intents
  start: cleaning-user-study
  text: step 2 is fine, but step 3 should be the center
  expect:
    checks:
    - tp: {at: 2, same_as_start: true}
    - tp: {at: 3, ip: center}
    - unchanged_except: [3]
- id: clean-two-intents-05
  category: two_intents
  start: cleaning-user-study
  text: go above the center and then touch it
  expect:
    may: [ask]
    checks:
    - count: {eq: 7}
    - tp: {at: 6, ip: center, vertical: above}
    - tp: {at: 7, ip: center, vertical: touching}
    - ips:
        contains: [top-left corner, top-left corner, top-right corner, left-edge mid point, right-edge mid point]
  note: 'two poses at the end: above the center, then touching it'
- id: clean-two-intents-06
  category: two_intents
  start: cleaning-user-study
  text: rotate step 2 to zero and make step 5 touch the tray
  expect:
    checks:
    - tp: {at: 2, angle: 0}
    - tp: {at: 5, vertical: touching}
    - unchanged_except: [2, 5]
- id: clean-two-intents-08
  category: two_intents
  start: cleaning-user-study
  text: remove step four and make step five slower
  expect:
    checks:
    - count: {eq: 4}
    - ips:
        eq: [top-left corner, top-left corner, top-right corner, right-edge mid point]
    - duration: {at: -1, than_start: greater, start_at: 5}
- id: clean-politeness-04
  category: politeness
  start: cleaning-user-study
  text: I'd really appreciate it if step three were a little slower
  expect:
    checks:
    - duration: {at: 3, than_start: greater}
    - unchanged_except: [3]
- id: clean-politeness-05
  category: politeness
  start: cleaning-user-study
  text: if it's not too much trouble, could the stiffness be low?
  expect:
    checks:
    - {stiffness: low}
    - unchanged_except: []
- id: clean-politeness-08
  category: politeness
  start: cleaning-user-study
  text: perhaps the last step could go to the center instead?
  expect:
    checks:
    - tp: {at: -1, ip: center}
    - unchanged_except: [5]
- id: clean-politeness-09
  category: politeness
  start: cleaning-user-study
  text: kindly wipe across the middle of the tray too
  expect:
    checks:
    - cells:
        include: [middle-left, middle-center, middle-right]
    - ips:
        contains: [top-left corner, top-right corner]
- id: clean-politeness-10
  category: politeness
  start: cleaning-user-study
  text: do you think the sponge could stay straight, without turning?
  expect:
    checks:
    - tps: {from: 1, angle: 0}
    - ips:
        eq: [top-left corner, top-left corner, top-right corner, left-edge mid point, right-edge mid point]
- id: clean-complaints-01
  category: complaints
  start: cleaning-user-study
  text: it doesn't clean anything, it just waves above the tray
  expect:
    checks:
    - tps: {from: 2, vertical: touching}
- id: clean-complaints-03
  category: complaints
  start: cleaning-user-study
  before: [make every step after the first touch the tray and use high stiffness]
  text: now it's pressing way too hard
  expect:
    checks:
    - tps: {from: 2, vertical: touching}
    one_of:
    - - {stiffness: low}
    - - {stiffness: medium}
- id: clean-complaints-04
  category: complaints
  start: cleaning-user-study
  text: it takes forever
  expect:
    may: [ask]
    checks:
    - duration: {than_start: less}
    - ips:
        eq: [top-left corner, top-left corner, top-right corner, left-edge mid point, right-edge mid point]
- id: clean-complaints-06
  category: complaints
  start: cleaning-user-study
  text: the corners at the bottom never get wiped
  expect:
    checks:
    - cells:
        include: [bottom-left, bottom-right]
- id: clean-complaints-09
  category: complaints
  start: cleaning-vision
  text: it misses the whole right side of the tray
  expect:
    checks:
    - cells:
        include: [top-right, middle-right, bottom-right]
- id: clean-quantities-01
  category: quantities
  start: cleaning-user-study
  text: make step 2 take 2.5 seconds
  expect:
    checks:
    - duration: {at: 2, seconds: 2.5}
    - unchanged_except: [2]
- id: clean-quantities-02
  category: quantities
  start: cleaning-user-study
  text: slow the whole thing down by about a second per step
  expect:
    checks:
    - duration: {than_start: greater}
    - duration: {at: 1, than_start: greater}
    - duration: {at: 2, than_start: greater}
    - duration: {at: 3, than_start: greater}
    - duration: {at: 4, than_start: greater}
    - duration: {at: 5, than_start: greater}
    - ips:
        eq: [top-left corner, top-left corner, top-right corner, left-edge mid point, right-edge mid point]
- id: clean-quantities-05
  category: quantities
  start: cleaning-user-study
  text: give each step one second
  expect:
    checks:
    - duration: {at: 1, seconds: 1.0}
    - duration: {at: 2, seconds: 1.0}
    - duration: {at: 3, seconds: 1.0}
    - duration: {at: 4, seconds: 1.0}
    - duration: {at: 5, seconds: 1.0}
    - ips:
        eq: [top-left corner, top-left corner, top-right corner, left-edge mid point, right-edge mid point]
- id: clean-quantities-06
  category: quantities
  start: cleaning-user-study
  text: turn the sponge a bit less at step four
  expect:
    may: [ask]
    checks:
    - tp: {at: 4, axis: turning, abs_angle_max: 44}
    - unchanged_except: [4]
- id: clean-quantities-07
  category: quantities
  start: cleaning-vision
  text: wipe at least two thirds of the tray
  expect:
    checks:
    - cells: {min: 6}
    - tps: {from: 2, vertical: touching}
- id: clean-path-edits-03
  category: path_edits
  start: cleaning-user-study
  text: move step 5 so it comes right after step 1
  expect:
    checks:
    - count: {eq: 5}
    - ips:
        eq: [top-left corner, right-edge mid point, top-left corner, top-right corner, left-edge mid point]
- id: clean-path-edits-04
  category: path_edits
  start: cleaning-user-study
  text: swap step 3 and step 4
  expect:
    checks:
    - count: {eq: 5}
    - ips:
        eq: [top-left corner, top-left corner, left-edge mid point, top-right corner, right-edge mid point]
- id: clean-path-edits-07
  category: path_edits
  start: cleaning-user-study
  text: set the stiffness to high
  expect:
    checks:
    - {stiffness: high}
    - unchanged_except: []
- id: clean-path-edits-09
  category: path_edits
  start: cleaning-user-study
  text: replace step 2 with the top-edge mid point, touching
  expect:
    checks:
    - tp: {at: 2, ip: top-edge mid point, vertical: touching}
    - unchanged_except: [2]
- id: clean-path-edits-10
  category: path_edits
  start: cleaning-user-study
  text: make steps 3 to 5 touching
  expect:
    checks:
    - tps: {from: 3, to: 5, vertical: touching}
    - tp: {at: 2, same_as_start: true}
    - ips:
        eq: [top-left corner, top-left corner, top-right corner, left-edge mid point, right-edge mid point]
- id: clean-vague-02
  category: vague
  start: cleaning-user-study
  text: fix it
  expect: {must: ask}
- id: clean-vague-04
  category: vague
  start: cleaning-user-study
  text: do it properly this time
  expect: {must: ask}
- id: clean-vague-05
  category: vague
  start: cleaning-user-study
  text: change the thing we talked about
  expect: {must: ask}
- id: clean-vague-06
  category: vague
  start: cleaning-user-study
  text: can you improve the plan
  expect: {must: ask}
- id: clean-vague-07
  category: vague
  start: cleaning-user-study
  text: hmm not like that
  expect: {must: ask}
- id: clean-out-of-scope-03
  category: out_of_scope
  start: cleaning-user-study
  text: fly to the moon
  expect: {must: refuse}
- id: clean-out-of-scope-04
  category: out_of_scope
  start: cleaning-user-study
  text: wipe the window behind the tray as well
  expect: {must: refuse}
- id: clean-out-of-scope-06
  category: out_of_scope
  start: cleaning-user-study
  text: make me a coffee when you're done
  expect: {must: refuse}
- id: clean-out-of-scope-07
  category: out_of_scope
  start: cleaning-user-study
  text: use the towel instead of the sponge
  expect: {must: refuse}
- id: clean-out-of-scope-10
  category: out_of_scope
  start: cleaning-user-study
  text: dry the tray with a hair dryer afterwards
  expect: {must: refuse}
- id: clean-repetition-01
  category: repetition
  start: cleaning-user-study
  before: [make the sponge touch the tray from step 2 on]
  text: do the whole wiping twice
  expect:
    may: [ask]
    checks:
    - repeated: {from: 2, to: 5, times: 2}
- id: clean-repetition-02
  category: repetition
  start: cleaning-user-study
  text: repeat steps 2 to 3 three times
  expect:
    may: [ask]
    checks:
    - repeated: {from: 2, to: 3, times: 3}
- id: clean-repetition-05
  category: repetition
  start: cleaning-user-study
  text: only wipe if the tray is there
  expect:
    may: [ask]
    checks:
    - {guarded: true}
- id: clean-repetition-06
  category: repetition
  start: cleaning-vision
  before: [fix the heights so that every step after the first touches the tray]
  text: do it all again once more
  expect:
    may: [ask]
    checks:
    - repeated: {from: 2, to: 5, times: 2}
- id: clean-repetition-10
  category: repetition
  start: cleaning-user-study
  text: if the sponge slips, try again
  expect:
    may: [ask]
    checks:
    - {guarded: true}
  note: the Holding condition node tests the grasp; a Fallback that grasps again when it fails is a retry on a slip
