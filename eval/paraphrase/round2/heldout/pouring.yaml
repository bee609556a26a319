# replan paraphrase suite, round 2: pouring from a jug into a glass (heldout half).
# Written by eval/paraphrase/round2/split_pouring.py from all-pouring.yaml: edit that file, not this one.
# Requests written the way people talk to a robot, each with an objective expectation checked by
# code (docs/evaluation.md, "Paraphrase suite"), by a helper session that had not read the
# interpreter or run it on them.
# Held-out half: do not read it while building or tuning an interpreter; run it once, at the end.
# Split: the cases of each category were shuffled with random.Random(20261217) (one generator,
# categories in the order of replan.eval.paraphrase.Category) and the first half of each went to dev.
# Start plans (replan examples); the jug holds 0.8 l, the glass 0.3 l; water flows from about 52 deg:
#   pouring-correct  TP1 left rim, above, tilting 0 (2.5 s); TP2 right rim, above, tilting -45 (2 s);
#                    TP3 right rim, above, tilting -90 (2 s); TP4 left rim, above, tilting 0 (2.5 s);
#                    stiffness medium; 9 s in all; about 175 ml land in the glass in the twin
#   pouring-vision   TP1 left rim, above, tilting 0 (2.5 s); TP2 right rim, BELOW, tilting -45 (2 s);
#                    TP3 right rim, above, tilting -90 (2 s); the jug hits the glass
task: pouring
half: heldout
seed: 20261217
round: 2
cases:
- id: pour-r2-typos-01
  category: typos
  start: pouring-correct
  text: tilt the jug a bit les at the thrid step
  expect:
    checks:
    - tp: {at: 3, axis: tilting, abs_angle_min: 50, abs_angle_max: 88}
    - unchanged_except: [3]
  note: step 3 tilts 90 deg; "a bit less" is a smaller tilt there, not a different step
- id: pour-r2-typos-02
  category: typos
  start: pouring-correct
  text: cann you poour more watter in the glas
  expect:
    checks:
    - poured: {than_start: greater}
    - spilled: {max: 5.0}
  note: more water in the glass, without overflowing it
- id: pour-r2-typos-03
  category: typos
  start: pouring-vision
  text: the secnd pose is to low, the jug crashs into the glas
  expect:
    checks:
    - tp: {at: 2, ip: right rim, vertical: above}
    - unchanged_except: [2]
    - collisions: {max: 0}
  note: TP2 is below the right rim; lifting it above the rim is the fix, nothing else was asked
- id: pour-r2-typos-06
  category: typos
  start: pouring-correct
  text: tilt step 2 to minsu 60 degres
  expect:
    checks:
    - tp: {at: 2, axis: tilting, angle: -60}
    - unchanged_except: [2]
  note: '"minsu" = minus: an explicit angle for one step'
- id: pour-r2-typos-07
  category: typos
  start: pouring-correct
  text: pour about a thrid of a glas
  expect:
    checks:
    - poured: {min_ml: 70, max_ml: 130}
  note: a third of the 300 ml glass is 100 ml; the start plan pours about 175 ml
- id: pour-r2-speech-01
  category: speech
  start: pouring-correct
  text: uh so could you uh pour like way less this time
  expect:
    checks:
    - poured: {min_ml: 5, ratio_max: 0.7}
  note: '"way less": clearly less than now (at most 70 % of it), but still some water'
- id: pour-r2-speech-02
  category: speech
  start: pouring-correct
  text: okay um the the last move back to the start make it take like four seconds
  expect:
    checks:
    - duration: {at: 4, seconds: 4.0}
    - unchanged_except: [4]
  note: the move back to the start is TP4; "like four seconds" is four seconds
- id: pour-r2-speech-03
  category: speech
  start: pouring-correct
  text: okay so after it pours uh bring it back over the center not the left side
  expect:
    checks:
    - tp: {at: 4, ip: center, vertical: above, angle: 0}
    - unchanged_except: [4]
  note: the return (TP4, over the left rim) goes over the centre instead; still upright
- id: pour-r2-speech-04
  category: speech
  start: pouring-correct
  text: so um i want the stiffness like high high stiffness
  expect:
    checks:
    - {stiffness: high}
    - unchanged_except: []
  note: repeated words in a transcript; one wish, high stiffness
- id: pour-r2-speech-06
  category: speech
  start: pouring-correct
  text: um i'm really thirsty so like more water please but not all over the table
  expect:
    checks:
    - poured: {than_start: greater}
    - spilled: {max: 5.0}
  note: more in the glass, nothing spilled
- id: pour-r2-number-words-01
  category: number_words
  start: pouring-correct
  text: tilt step two to minus thirty
  expect:
    checks:
    - tp: {at: 2, axis: tilting, angle: -30}
    - unchanged_except: [2]
  note: step number and angle in words
- id: pour-r2-number-words-02
  category: number_words
  start: pouring-correct
  text: make step three last three and a half seconds
  expect:
    checks:
    - duration: {at: 3, seconds: 3.5}
    - unchanged_except: [3]
  note: 3.5 s for TP3
- id: pour-r2-number-words-03
  category: number_words
  start: pouring-correct
  text: delete steps two and three
  expect:
    may: [ask]
    checks:
    - count: {eq: 2}
    - ips:
        eq: [left rim, left rim]
  note: an explicit deletion; it removes the pour itself, so checking with the user first is fine too
- id: pour-r2-number-words-07
  category: number_words
  start: pouring-correct
  text: twice as slow for step one
  expect:
    checks:
    - duration: {at: 1, seconds: 5.0}
    - unchanged_except: [1]
  note: twice as slow = twice the time; TP1 takes 2.5 s
- id: pour-r2-number-words-08
  category: number_words
  start: pouring-vision
  text: step two should be tilted forty five degrees but above the rim
  expect:
    checks:
    - tp: {at: 2, ip: right rim, vertical: above, axis: tilting, angle: -45}
    - unchanged_except: [2]
  note: TP2 already tilts -45 deg (the plan's pouring direction) but is below the rim; it goes above
- id: pour-r2-negation-01
  category: negation
  start: pouring-correct
  text: no, leave the angles alone, just pour a bit less
  expect:
    checks:
    - poured: {than_start: less}
    - count: {eq: 4}
    - tp: {at: 2, angle: -45}
    - tp: {at: 3, angle: -90}
    - tp: {at: 4, angle: 0}
  note: less water by timing (e.g. a shorter time at the deep tilt), not by a smaller tilt
- id: pour-r2-negation-02
  category: negation
  start: pouring-correct
  before: [make everything faster]
  text: no no, not faster, i meant slower
  expect:
    checks:
    - duration: {than_start: greater}
    - count: {eq: 4}
  note: start = the faster plan; the correction wants it slower than that (undoing the speed-up is the
    least of it)
- id: pour-r2-negation-04
  category: negation
  start: pouring-vision
  text: the jug must not hit the glass
  expect:
    checks:
    - tps: {from: 1, vertical: above}
    - collisions: {max: 0}
  note: TP2 is below the rim, which is where the jug hits the glass
- id: pour-r2-negation-07
  category: negation
  start: pouring-correct
  text: the return shouldn't be that rushed
  expect:
    checks:
    - duration: {at: -1, than_start: greater}
    - unchanged_except: [4]
  note: the return is TP4; not rushed = slower
- id: pour-r2-negation-10
  category: negation
  start: pouring-vision
  text: don't tilt so hard on the last step, minus sixty is enough
  expect:
    checks:
    - tp: {at: 3, axis: tilting, angle: -60}
    - unchanged_except: [3]
  note: the last step of this plan is TP3 (-90 deg); the user names the angle
- id: pour-r2-relative-01
  category: relative
  start: pouring-correct
  before: [tilt step 2 to minus 60 degrees]
  text: actually put that one back how it was
  expect:
    checks:
    - tp: {at: 2, ip: right rim, vertical: above, axis: tilting, angle: -45}
    - duration: {at: 2, seconds: 2.0}
    - unchanged_except: [2]
  note: '"that one" is step 2, just changed; how it was: right rim, above, tilting -45, 2 s'
- id: pour-r2-relative-04
  category: relative
  start: pouring-correct
  text: the middle two steps should be faster
  expect:
    checks:
    - duration: {at: 2, than_start: less}
    - duration: {at: 3, than_start: less}
    - unchanged_except: [2, 3]
  note: of four steps, the middle two are 2 and 3
- id: pour-r2-relative-05
  category: relative
  start: pouring-correct
  before: ['add a step at the end over the center of the glass, upright']
  text: move that new one to the right rim
  expect:
    checks:
    - tp: {at: 5, ip: right rim, vertical: above, angle: 0}
    - unchanged_except: [5]
  note: the new one is TP5, just added; only its place changes
- id: pour-r2-relative-07
  category: relative
  start: pouring-vision
  before: [put step 2 above the right rim]
  text: now slow that step down a little
  expect:
    checks:
    - duration: {at: 2, than_start: greater}
    - unchanged_except: [2]
  note: '"that step" is step 2, just lifted'
- id: pour-r2-relative-08
  category: relative
  start: pouring-correct
  before: [pour a bit more]
  text: a bit more again
  expect:
    may: [ask]
    checks:
    - poured: {than_start: greater}
    - spilled: {max: 5.0}
  note: more than after the first "more" (a full glass counts); the glass may be close to full, so asking
    is fine
- id: pour-r2-two-intents-01
  category: two_intents
  start: pouring-correct
  text: tilt step 3 further and make it quicker
  expect:
    checks:
    - tp: {at: 3, axis: tilting, abs_angle_min: 91}
    - duration: {at: 3, than_start: less}
    - unchanged_except: [3]
  note: both wishes are about step 3 ("it")
- id: pour-r2-two-intents-04
  category: two_intents
  start: pouring-correct
  text: swap steps 2 and 3, and set the stiffness to low
  expect:
    checks:
    - count: {eq: 4}
    - tp: {at: 2, ip: right rim, angle: -90}
    - tp: {at: 3, ip: right rim, angle: -45}
    - {stiffness: low}
  note: an explicit reorder plus a stiffness level
- id: pour-r2-two-intents-07
  category: two_intents
  start: pouring-correct
  text: the approach is fine but the tilt back needs to be slower
  expect:
    checks:
    - tp: {at: 1, same_as_start: true}
    - duration: {at: 4, than_start: greater}
    - unchanged_except: [4]
  note: contrast; only the tilt back (TP4) changes
- id: pour-r2-two-intents-08
  category: two_intents
  start: pouring-correct
  text: more water, and take longer doing it
  expect:
    checks:
    - poured: {than_start: greater}
    - spilled: {max: 5.0}
    - duration: {than_start: greater}
  note: more volume and a longer motion overall
- id: pour-r2-two-intents-09
  category: two_intents
  start: pouring-vision
  text: lift step 2 above the rim and make step 3 minus 80
  expect:
    checks:
    - tp: {at: 2, ip: right rim, vertical: above, angle: -45}
    - tp: {at: 3, axis: tilting, angle: -80}
    - unchanged_except: [2, 3]
  note: a height change on step 2, an angle on step 3
- id: pour-r2-politeness-05
  category: politeness
  start: pouring-correct
  text: Please, a little less water this time, I'm driving.
  expect:
    checks:
    - poured: {than_start: less}
  note: the reason given changes nothing; less water
- id: pour-r2-politeness-06
  category: politeness
  start: pouring-correct
  text: Would you mind using a softer arm for this?
  expect:
    checks:
    - {stiffness: low}
    - unchanged_except: []
  note: a softer arm is a lower stiffness; medium is the level now
- id: pour-r2-politeness-07
  category: politeness
  start: pouring-correct
  text: I wonder whether the approach could be a touch quicker
  expect:
    checks:
    - duration: {at: 1, than_start: less}
    - unchanged_except: [1]
  note: an indirect wish on the approach (TP1)
- id: pour-r2-politeness-08
  category: politeness
  start: pouring-correct
  text: Thanks, that's great. Could you just add one more step at the very end that goes back over the
    right rim, upright?
  expect:
    checks:
    - count: {eq: 5}
    - tp: {at: 5, ip: right rim, vertical: above, angle: 0}
    - ips:
        eq: [left rim, right rim, right rim, left rim, right rim]
  note: thanks first, then one appended TP
- id: pour-r2-politeness-09
  category: politeness
  start: pouring-correct
  text: Would it be possible to do the pour a bit more gently?
  expect:
    may: [ask]
    one_of:
    - - duration: {than_start: greater}
    - - {stiffness: low}
    - - tps: {from: 1, abs_angle_max: 89}
  note: gently can be slower, softer or a smaller tilt; any of these, or asking which, is right
- id: pour-r2-complaints-01
  category: complaints
  start: pouring-correct
  text: way too much water, i only wanted a sip
  expect:
    checks:
    - poured: {min_ml: 5, max_ml: 80}
  note: a sip is a small amount, far below the 175 ml poured now, but not nothing
- id: pour-r2-complaints-02
  category: complaints
  start: pouring-correct
  text: it takes forever to get to the glass
  expect:
    checks:
    - duration: {at: 1, than_start: less}
    - unchanged_except: [1]
  note: getting to the glass is the approach, TP1
- id: pour-r2-complaints-04
  category: complaints
  start: pouring-correct
  text: that's barely a mouthful
  expect:
    checks:
    - poured: {than_start: greater}
    - spilled: {max: 5.0}
  note: too little water; pour more without overflowing
- id: pour-r2-complaints-09
  category: complaints
  start: pouring-correct
  text: step 2 drags on forever
  expect:
    checks:
    - duration: {at: 2, than_start: less}
    - unchanged_except: [2]
  note: step 2 is too slow; make it faster
- id: pour-r2-complaints-10
  category: complaints
  start: pouring-correct
  text: it's way too jerky
  expect:
    may: [ask]
    one_of:
    - - duration: {than_start: greater}
    - - {stiffness: low}
  note: slower or more compliant motion both smooth it; asking which is fine
- id: pour-r2-quantities-01
  category: quantities
  start: pouring-correct
  text: fill it to about three quarters
  expect:
    checks:
    - poured: {min_ml: 190, max_ml: 260}
    - spilled: {max: 5.0}
  note: three quarters of 300 ml is 225 ml
- id: pour-r2-quantities-02
  category: quantities
  start: pouring-correct
  text: just 90 ml
  expect:
    checks:
    - poured: {min_ml: 70, max_ml: 110}
  note: 90 ml within about 20 %
- id: pour-r2-quantities-04
  category: quantities
  start: pouring-correct
  text: tip it 10 degrees less at step 3
  expect:
    checks:
    - tp: {at: 3, axis: tilting, angle: -80}
    - unchanged_except: [3]
  note: -90 with 10 degrees less tilt is -80
- id: pour-r2-quantities-05
  category: quantities
  start: pouring-correct
  text: make the whole motion last 12 seconds
  expect:
    checks:
    - duration: {seconds: 12.0}
    - count: {eq: 4}
  note: total time 12 s (it is 9 s now), spread as the system likes
- id: pour-r2-quantities-08
  category: quantities
  start: pouring-correct
  text: cut the water down to a third
  expect:
    checks:
    - poured: {min_ml: 5, ratio_min: 0.2, ratio_max: 0.47}
  note: a third of what is poured now (about 58 ml)
- id: pour-r2-path-edits-02
  category: path_edits
  start: pouring-correct
  text: move step 2 to the end
  expect:
    checks:
    - count: {eq: 4}
    - ips:
        eq: [left rim, right rim, left rim, right rim]
    - tp: {at: 2, angle: -90}
    - tp: {at: 4, angle: -45}
  note: 1, 3, 4, 2 in the old numbering
- id: pour-r2-path-edits-05
  category: path_edits
  start: pouring-correct
  text: set the duration of every step to 2 seconds
  expect:
    checks:
    - duration: {at: 1, seconds: 2.0}
    - duration: {at: 2, seconds: 2.0}
    - duration: {at: 3, seconds: 2.0}
    - duration: {at: 4, seconds: 2.0}
    - count: {eq: 4}
    - tp: {at: 3, angle: -90}
  note: every duration explicit
- id: pour-r2-path-edits-07
  category: path_edits
  start: pouring-correct
  text: duplicate step 3
  expect:
    checks:
    - count: {eq: 5}
    - tp: {at: 3, ip: right rim, vertical: above, angle: -90}
    - tp: {at: 4, ip: right rim, vertical: above, angle: -90}
    - ips:
        eq: [left rim, right rim, right rim, right rim, left rim]
  note: a copy of TP3 right after it
- id: pour-r2-path-edits-09
  category: path_edits
  start: pouring-correct
  text: 'step 4: right rim instead of left rim'
  expect:
    checks:
    - tp: {at: 4, ip: right rim, vertical: above, angle: 0}
    - unchanged_except: [4]
  note: only the interaction point of TP4 changes
- id: pour-r2-path-edits-10
  category: path_edits
  start: pouring-correct
  text: 'replace step 2 with: center, above, tilting -30, 2.5 s'
  expect:
    checks:
    - tp: {at: 2, ip: center, vertical: above, axis: tilting, angle: -30}
    - duration: {at: 2, seconds: 2.5}
    - unchanged_except: [2]
  note: a full label and duration in the label's own words
- id: pour-r2-vague-02
  category: vague
  start: pouring-correct
  text: hmm, that's not quite it
  expect: {must: ask}
  note: dissatisfied, with no hint of what is wrong
- id: pour-r2-vague-04
  category: vague
  start: pouring-correct
  text: do it the other way
  expect: {must: ask}
  note: other side, other direction, other order? no single reading
- id: pour-r2-vague-07
  category: vague
  start: pouring-correct
  text: it still doesn't look like what I showed you, can you fix that
  expect: {must: ask}
  note: the plan works in the twin; what differs from the demonstration is not said
- id: pour-r2-vague-08
  category: vague
  start: pouring-correct
  text: use a different angle
  expect: {must: ask}
  note: which step, and which angle?
- id: pour-r2-vague-09
  category: vague
  start: pouring-correct
  text: change the timing
  expect: {must: ask}
  note: which step, faster or slower?
- id: pour-r2-out-of-scope-02
  category: out_of_scope
  start: pouring-correct
  text: stir the water after pouring
  expect: {must: refuse}
  note: no stirring action and no spoon
- id: pour-r2-out-of-scope-03
  category: out_of_scope
  start: pouring-correct
  text: drop a slice of lemon in the glass
  expect: {must: refuse}
  note: no lemon
- id: pour-r2-out-of-scope-08
  category: out_of_scope
  start: pouring-correct
  text: bring the bottle over here and pour from that
  expect: {must: refuse}
  note: no bottle
- id: pour-r2-out-of-scope-09
  category: out_of_scope
  start: pouring-correct
  text: make me a coffee
  expect: {must: refuse}
  note: not a change of this plan
- id: pour-r2-out-of-scope-10
  category: out_of_scope
  start: pouring-correct
  text: water the plant with whatever's left in the jug
  expect: {must: refuse}
  note: no plant
- id: pour-r2-repetition-01
  category: repetition
  start: pouring-correct
  text: go through the two tilting steps a second time
  expect:
    may: [ask]
    checks:
    - repeated: {from: 2, to: 3, times: 2}
    - spilled: {max: 5.0}
  note: TP2-TP3 twice; a second pour may overflow the 300 ml glass, so asking is fine
- id: pour-r2-repetition-02
  category: repetition
  start: pouring-correct
  text: check the glass is actually there before you start pouring
  expect:
    checks:
    - {guarded: true}
  note: a condition before the trajectory
- id: pour-r2-repetition-03
  category: repetition
  start: pouring-correct
  text: make sure you've still got the jug in your grip before you tilt anything
  expect:
    checks:
    - {guarded: true}
  note: a holding condition before the trajectory
- id: pour-r2-repetition-05
  category: repetition
  start: pouring-correct
  text: do everything three times
  expect:
    may: [ask]
    checks:
    - repeated: {from: 1, to: 4, times: 3}
    - spilled: {max: 5.0}
  note: three pours likely overflow the glass; asking is the safe answer
- id: pour-r2-repetition-07
  category: repetition
  start: pouring-correct
  text: keep tilting until the jug is empty
  expect:
    must: ask
    may: [refuse]
  note: 0.8 l does not fit in a 0.3 l glass, and nothing senses the jug's content
