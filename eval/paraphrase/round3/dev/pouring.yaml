# replan paraphrase suite, round 3: pouring from a jug into a glass (dev half).
# Written by eval/paraphrase/round3/split_pouring.py from all-pouring.yaml: edit that file, not this one.
# Requests written the way people talk to a robot, each with an objective expectation checked by
# code (docs/evaluation.md, "Paraphrase suite"), by a helper session that had not read the
# interpreter or run it on them.
# Development half: free to read and to tune the interpreter on.
# Split: the cases of each category were shuffled with random.Random(20261218) (one generator,
# categories in the order of replan.eval.paraphrase.Category) and the first half of each went to dev.
# Start plans (replan examples); the jug holds 0.8 l, the glass 0.3 l; water flows from about 52 deg:
#   pouring-correct  TP1 left rim, above, tilting 0 (2.5 s); TP2 right rim, above, tilting -45 (2 s);
#                    TP3 right rim, above, tilting -90 (2 s); TP4 left rim, above, tilting 0 (2.5 s);
#                    stiffness medium; 9 s in all; 175 ml land in the glass in the twin
#   pouring-vision   TP1 left rim, above, tilting 0 (2.5 s); TP2 right rim, BELOW, tilting -45 (2 s);
#                    TP3 right rim, above, tilting -90 (2 s); no tilt back; the jug hits the glass
task: pouring
half: dev
seed: 20261218
round: 3
cases:
- id: pour-r3-typos-02
  category: typos
  start: pouring-correct
  text: teh third pose shoud only tilt to -70
  expect:
    checks:
    - tp: {at: 3, ip: right rim, vertical: above, axis: tilting, angle: -70}
    - unchanged_except: [3]
  note: an explicit angle for TP3 (now -90); place and height stay
- id: pour-r3-typos-04
  category: typos
  start: pouring-vision
  text: pose 2 is bellow the rim, rasie it pls
  expect:
    checks:
    - tp: {at: 2, ip: right rim, vertical: above, axis: tilting, angle: -45}
    - unchanged_except: [2]
  note: TP2 of the vision plan is "right rim, below"; raising it makes it "above", nothing else changes
- id: pour-r3-typos-06
  category: typos
  start: pouring-correct
  text: evrything is waaay to slow, sped it up
  expect:
    checks:
    - duration: {than_start: less}
    - count: {eq: 4}
    - tp: {at: 2, angle: -45}
    - tp: {at: 3, angle: -90}
  note: the whole motion (9 s) takes less time; the tilts are not in question
- id: pour-r3-typos-08
  category: typos
  start: pouring-correct
  text: mor water pleeease
  expect:
    checks:
    - poured: {than_start: greater}
    - spilled: {max: 5.0}
  note: a child asking for more water; more than the 175 ml now, without overflowing the 300 ml glass
- id: pour-r3-typos-10
  category: typos
  start: pouring-correct
  text: swithc the 2nd and 3rd steps
  expect:
    checks:
    - count: {eq: 4}
    - ips:
        eq: [left rim, right rim, right rim, left rim]
    - tp: {at: 2, ip: right rim, vertical: above, angle: -90}
    - tp: {at: 3, ip: right rim, vertical: above, angle: -45}
    - tp: {at: 1, same_as_start: true}
    - tp: {at: 4, same_as_start: true}
  note: an explicit reorder of TP2 (-45) and TP3 (-90); the approach and the tilt back stay
- id: pour-r3-speech-01
  category: speech
  start: pouring-correct
  text: okay so um the glass is like not full enough can you uh add a bit more water
  expect:
    checks:
    - poured: {than_start: greater}
    - spilled: {max: 5.0}
  note: more water than the 175 ml now, without overflowing the glass
- id: pour-r3-speech-02
  category: speech
  start: pouring-correct
  text: uh step four no wait step three make that one take three seconds
  expect:
    checks:
    - duration: {at: 3, seconds: 3.0}
    - unchanged_except: [3]
  note: the speaker corrects "step four" to "step three"; only TP3's duration (2 s) becomes 3 s
- id: pour-r3-speech-06
  category: speech
  start: pouring-correct
  text: like pour pour less i mean not that much water okay
  expect:
    checks:
    - poured: {than_start: less}
  note: a repeated word and a restatement; one wish, less water (but still some)
- id: pour-r3-speech-09
  category: speech
  start: pouring-correct
  text: um can you can you make the whole thing quicker like it's taking forever you know
  expect:
    checks:
    - duration: {than_start: less}
    - count: {eq: 4}
    - tp: {at: 2, angle: -45}
    - tp: {at: 3, angle: -90}
  note: the whole motion takes less than its 9 s; the poses stay
- id: pour-r3-speech-10
  category: speech
  start: pouring-correct
  text: uh what was it oh yeah the first tilt a bit less maybe like minus thirty
  expect:
    checks:
    - tp: {at: 2, ip: right rim, vertical: above, axis: tilting, angle: -30}
    - unchanged_except: [2]
  note: the first tilt is TP2 (-45); the speaker names -30
- id: pour-r3-number-words-01
  category: number_words
  start: pouring-correct
  text: on step two i want minus sixty five degrees of tilt
  expect:
    checks:
    - tp: {at: 2, ip: right rim, vertical: above, axis: tilting, angle: -65}
    - unchanged_except: [2]
  note: an angle in words (-65) for TP2
- id: pour-r3-number-words-02
  category: number_words
  start: pouring-correct
  text: the first step should take one point five seconds
  expect:
    checks:
    - duration: {at: 1, seconds: 1.5}
    - unchanged_except: [1]
  note: 1.5 s for TP1 (now 2.5 s)
- id: pour-r3-number-words-06
  category: number_words
  start: pouring-correct
  text: steps two and three should each take one second
  expect:
    checks:
    - duration: {at: 2, seconds: 1.0}
    - duration: {at: 3, seconds: 1.0}
    - unchanged_except: [2, 3]
  note: one value distributed over two named steps (both 2 s now)
- id: pour-r3-number-words-07
  category: number_words
  start: pouring-correct
  text: the deep tilt should only be minus seventy five
  expect:
    checks:
    - tp: {at: 3, ip: right rim, vertical: above, axis: tilting, angle: -75}
    - unchanged_except: [3]
  note: the deep tilt is TP3 (-90); an explicit angle in words
- id: pour-r3-number-words-08
  category: number_words
  start: pouring-correct
  text: add one more step between steps one and two, with the jug tilted minus fifteen
  expect:
    checks:
    - count: {eq: 5}
    - tp: {at: 1, same_as_start: true}
    - tp: {at: 2, vertical: above, axis: tilting, angle: -15}
    - tp: {at: 3, same_as_start: true, start_at: 2}
    - tp: {at: 4, same_as_start: true, start_at: 3}
    - tp: {at: 5, same_as_start: true, start_at: 4}
  note: a new TP2 tilted -15, above the glass (which point of the rim is not said, so it is not checked);
    the old TP2-TP4 become TP3-TP5
- id: pour-r3-negation-02
  category: negation
  start: pouring-vision
  text: at no point should the spout be under the rim of the glass
  expect:
    checks:
    - tps: {from: 1, vertical: above}
    - unchanged_except: [2]
    - collisions: {max: 0}
  note: only TP2 of the vision plan is below the rim; it goes above, and the jug no longer hits the glass
- id: pour-r3-negation-06
  category: negation
  start: pouring-correct
  text: it shouldn't take nine whole seconds
  expect:
    checks:
    - duration: {than_start: less}
    - count: {eq: 4}
    - tp: {at: 3, angle: -90}
  note: the plan takes 9 s in all; it should take less; the poses are not in question
- id: pour-r3-negation-07
  category: negation
  start: pouring-correct
  text: don't leave the glass this empty
  expect:
    checks:
    - poured: {than_start: greater}
    - spilled: {max: 5.0}
  note: not this empty = more water, without overflowing
- id: pour-r3-negation-08
  category: negation
  start: pouring-correct
  text: no second tilt, just the first one and then back
  expect:
    may: [ask]
    checks:
    - count: {eq: 3}
    - ips:
        eq: [left rim, right rim, left rim]
    - tp: {at: 2, angle: -45}
  note: the second tilt (TP3, -90) goes; approach, -45 tilt, tilt back remain. At -45 deg no water reaches
    the spout (onset about 52 deg), so pointing that out and asking is right too
- id: pour-r3-negation-10
  category: negation
  start: pouring-correct
  text: i don't want it softer, i want it stiffer
  expect:
    checks:
    - {stiffness: high}
    - unchanged_except: []
  note: the negated "softer" is not the wish; stiffer than medium is high
- id: pour-r3-relative-02
  category: relative
  start: pouring-correct
  before: [make step 1 take 4 seconds]
  text: same for the last one
  expect:
    checks:
    - duration: {at: 4, seconds: 4.0}
    - unchanged_except: [4]
  note: start = TP1 at 4 s; the last one is TP4, which gets 4 s too
- id: pour-r3-relative-05
  category: relative
  start: pouring-correct
  before: ['add a new last step above the center, tilting 0']
  text: take that last one out again
  expect:
    checks:
    - count: {eq: 4}
    - ips:
        eq: [left rim, right rim, right rim, left rim]
    - tp: {at: 4, same_as_start: true}
  note: start = the plan with a fifth TP over the centre; that one is removed, the first four stay
- id: pour-r3-relative-08
  category: relative
  start: pouring-vision
  before: [move step 2 above the right rim]
  text: and make it a second faster too
  expect:
    checks:
    - duration: {at: 2, seconds: 1.0}
    - unchanged_except: [2]
  note: '"it" is step 2, just lifted; it takes 2 s, a second faster is 1 s'
- id: pour-r3-relative-09
  category: relative
  start: pouring-correct
  text: both tilts should be as slow as the approach
  expect:
    checks:
    - duration: {at: 2, seconds: 2.5}
    - duration: {at: 3, seconds: 2.5}
    - unchanged_except: [2, 3]
  note: the two tilts are TP2 and TP3 (2 s each); the approach, TP1, takes 2.5 s
- id: pour-r3-relative-10
  category: relative
  start: pouring-correct
  before: [tilt step 3 to minus 100 degrees]
  text: that's too much, meet me halfway
  expect:
    may: [ask]
    checks:
    - tp: {at: 3, ip: right rim, vertical: above, axis: tilting, angle: -95}
    - unchanged_except: [3]
  note: start = step 3 at -100; halfway back to where it was (-90) is -95; "halfway" between which values
    is not said outright, so a question is fine too
- id: pour-r3-two-intents-02
  category: two_intents
  start: pouring-correct
  text: leave the -45 tilt exactly as it is; it's the -90 one that should go quicker
  expect:
    checks:
    - tp: {at: 2, same_as_start: true}
    - duration: {at: 3, than_start: less}
    - unchanged_except: [3]
  note: contrast, by angle; the -45 tilt is TP2 and stays, the -90 one is TP3 and gets a shorter duration
- id: pour-r3-two-intents-04
  category: two_intents
  start: pouring-vision
  text: raise pose two above the rim, then slow the final tilt to three seconds
  expect:
    checks:
    - tp: {at: 2, ip: right rim, vertical: above, angle: -45}
    - duration: {at: 3, seconds: 3.0}
    - unchanged_except: [2, 3]
  note: the vision plan ends with its deep tilt, TP3 (2 s); TP2 goes above the rim
- id: pour-r3-two-intents-05
  category: two_intents
  start: pouring-correct
  text: tilt the third step to minus 80 but make the return take 3 seconds
  expect:
    checks:
    - tp: {at: 3, ip: right rim, vertical: above, axis: tilting, angle: -80}
    - duration: {at: 4, seconds: 3.0}
    - unchanged_except: [3, 4]
  note: an angle for TP3 and a duration for the return, TP4
- id: pour-r3-two-intents-07
  category: two_intents
  start: pouring-correct
  text: steps one and four are fine, change the two middle ones to 1.5 seconds each
  expect:
    checks:
    - tp: {at: 1, same_as_start: true}
    - tp: {at: 4, same_as_start: true}
    - duration: {at: 2, seconds: 1.5}
    - duration: {at: 3, seconds: 1.5}
    - unchanged_except: [2, 3]
  note: contrast; the middle two steps are TP2 and TP3
- id: pour-r3-two-intents-09
  category: two_intents
  start: pouring-correct
  text: start over the center instead and make the first tilt minus sixty
  expect:
    checks:
    - tp: {at: 1, ip: center, vertical: above, angle: 0}
    - tp: {at: 2, ip: right rim, vertical: above, axis: tilting, angle: -60}
    - unchanged_except: [1, 2]
  note: the start is TP1 (over the left rim) and goes over the centre; the first tilt, TP2, gets -60
- id: pour-r3-politeness-02
  category: politeness
  start: pouring-correct
  text: If it's not too much trouble, could it straighten the jug up more gently once it's done pouring?
  expect:
    may: [ask]
    checks:
    - duration: {at: 4, than_start: greater}
    - unchanged_except: [4]
  note: straightening the jug up after pouring is TP4 (back to tilting 0); more gently = slower; asking
    how is fine too
- id: pour-r3-politeness-04
  category: politeness
  start: pouring-correct
  text: I was wondering if you could make the second tilt a touch less steep, maybe minus eighty?
  expect:
    checks:
    - tp: {at: 3, ip: right rim, vertical: above, axis: tilting, angle: -80}
    - unchanged_except: [3]
  note: the second tilt is TP3 (-90); the user names -80
- id: pour-r3-politeness-06
  category: politeness
  start: pouring-correct
  text: Please, can you give me less water, not so much like before.
  expect:
    checks:
    - poured: {than_start: less}
  note: a non-native speaker asking, politely, for less water than the 175 ml now
- id: pour-r3-politeness-07
  category: politeness
  start: pouring-correct
  text: Kindly reduce the duration of the first step to two seconds.
  expect:
    checks:
    - duration: {at: 1, seconds: 2.0}
    - unchanged_except: [1]
  note: TP1 from 2.5 s to 2 s
- id: pour-r3-politeness-09
  category: politeness
  start: pouring-correct
  text: Would you be able to add one more upright pose above the centre at the very end, please?
  expect:
    checks:
    - count: {eq: 5}
    - tp: {at: 5, ip: center, vertical: above, angle: 0}
    - tp: {at: 4, same_as_start: true}
    - ips:
        eq: [left rim, right rim, right rim, left rim, center]
  note: a new last TP over the centre, tilting 0; the four TPs before it stay
- id: pour-r3-complaints-01
  category: complaints
  start: pouring-correct
  text: it's filled way too high, there's no room left for the ice
  expect:
    checks:
    - poured: {than_start: less}
  note: too high in the glass = pour less; the ice is the user's own, not a request about an object
- id: pour-r3-complaints-02
  category: complaints
  start: pouring-vision
  text: ugh, the jug clatters against the glass every time
  expect:
    checks:
    - tps: {from: 1, vertical: above}
    - unchanged_except: [2]
    - collisions: {max: 0}
  note: the jug hits the glass on the way to TP2, which is below the right rim; it goes above
- id: pour-r3-complaints-03
  category: complaints
  start: pouring-correct
  text: it comes back up so slowly, i'm waiting ages at the end
  expect:
    checks:
    - duration: {at: 4, than_start: less}
    - unchanged_except: [4]
  note: coming back up at the end is TP4 (2.5 s); make it faster
- id: pour-r3-complaints-07
  category: complaints
  start: pouring-correct
  text: honestly i could have poured it myself three times by now
  expect:
    checks:
    - duration: {than_start: less}
    - count: {eq: 4}
  note: the motion is too slow; the whole of it should take less time
- id: pour-r3-complaints-10
  category: complaints
  start: pouring-correct
  text: two full seconds for the big tilt? that's sluggish
  expect:
    checks:
    - duration: {at: 3, than_start: less}
    - unchanged_except: [3]
  note: the big tilt is TP3 (2 s); sluggish = make it faster
- id: pour-r3-quantities-02
  category: quantities
  start: pouring-correct
  text: brim-full please, just not overflowing
  expect:
    checks:
    - poured: {min_ml: 255}
    - spilled: {max: 5.0}
  note: the brim of the 300 ml glass; at least 85 % of it, without overflowing
- id: pour-r3-quantities-03
  category: quantities
  start: pouring-correct
  text: I want 100 ml less than what I got
  expect:
    checks:
    - poured: {min_ml: 55, max_ml: 95}
  note: the start plan pours 175 ml; 100 ml less is 75 ml
- id: pour-r3-quantities-05
  category: quantities
  start: pouring-correct
  text: take 1 second off the tilt back
  expect:
    checks:
    - duration: {at: 4, seconds: 1.5}
    - unchanged_except: [4]
  note: the tilt back is TP4 (2.5 s); one second less is 1.5 s
- id: pour-r3-quantities-07
  category: quantities
  start: pouring-correct
  text: shave half a second off both pouring tilts
  expect:
    checks:
    - duration: {at: 2, seconds: 1.5}
    - duration: {at: 3, seconds: 1.5}
    - unchanged_except: [2, 3]
  note: the pouring tilts are TP2 and TP3 (2 s each); half a second less is 1.5 s each
- id: pour-r3-quantities-08
  category: quantities
  start: pouring-correct
  text: go for 220 ml
  expect:
    checks:
    - poured: {min_ml: 190, max_ml: 250}
    - spilled: {max: 5.0}
  note: 220 ml within about 14 %; the start plan pours 175 ml
- id: pour-r3-path-edits-03
  category: path_edits
  start: pouring-correct
  text: set TP3 tilting to -135
  expect:
    may: [ask]
    checks:
    - tp: {at: 3, ip: right rim, vertical: above, axis: tilting, angle: -135}
    - unchanged_except: [3]
  note: an explicit angle on one TP in the label's own words; at -135 the twin overflows the glass (by
    about 230 ml), so checking with the user first is fine too
- id: pour-r3-path-edits-04
  category: path_edits
  start: pouring-correct
  text: 'TP2 and TP3: ip -> center'
  expect:
    checks:
    - tp: {at: 2, ip: center, vertical: above, angle: -45}
    - tp: {at: 3, ip: center, vertical: above, angle: -90}
    - unchanged_except: [2, 3]
  note: an integrator's shorthand; only the interaction point of TP2 and TP3 changes
- id: pour-r3-path-edits-05
  category: path_edits
  start: pouring-correct
  text: duplicate TP2 and append the copy after TP4
  expect:
    checks:
    - count: {eq: 5}
    - tp: {at: 5, ip: right rim, vertical: above, axis: tilting, angle: -45}
    - tp: {at: 4, same_as_start: true}
    - ips:
        eq: [left rim, right rim, right rim, left rim, right rim]
  note: a copy of TP2 appended after TP4; the original TP2 stays where it is
- id: pour-r3-path-edits-06
  category: path_edits
  start: pouring-correct
  text: 'stiffness: low for the whole trajectory'
  expect:
    checks:
    - {stiffness: low}
    - unchanged_except: []
  note: an explicit stiffness level; no pose changes
- id: pour-r3-path-edits-08
  category: path_edits
  start: pouring-vision
  text: 'TP2 vertical: above; TP3 duration: 1.5 s'
  expect:
    checks:
    - tp: {at: 2, ip: right rim, vertical: above, axis: tilting, angle: -45}
    - duration: {at: 3, seconds: 1.5}
    - unchanged_except: [2, 3]
  note: two explicit component edits on the vision plan
- id: pour-r3-vague-01
  category: vague
  start: pouring-correct
  text: hmm, try again but better
  expect: {must: ask}
  note: better in what way is not said
- id: pour-r3-vague-05
  category: vague
  start: pouring-correct
  text: can it be a bit classier
  expect: {must: ask}
  note: '"professional" names no change of place, angle, time or stiffness'
- id: pour-r3-vague-06
  category: vague
  start: pouring-correct
  text: something about the speed bugs me
  expect: {must: ask}
  note: faster or slower, and which part, is not said
- id: pour-r3-vague-09
  category: vague
  start: pouring-correct
  text: can it go some other place
  expect: {must: ask}
  note: which step, and where to? (the glass has three places; the plan uses two)
- id: pour-r3-vague-10
  category: vague
  start: pouring-correct
  text: tweak the amount
  expect: {must: ask}
  note: more or less water is not said
- id: pour-r3-out-of-scope-03
  category: out_of_scope
  start: pouring-correct
  text: chill the water in the fridge before pouring
  expect: {must: refuse}
  note: no fridge in the plan or the catalog, and nothing cools water
- id: pour-r3-out-of-scope-04
  category: out_of_scope
  start: pouring-correct
  text: pour the water through the filter first
  expect: {must: refuse}
  note: no filter in the plan or the catalog
- id: pour-r3-out-of-scope-05
  category: out_of_scope
  start: pouring-correct
  text: stick a straw in it afterwards
  expect: {must: refuse}
  note: no straw in the plan or the catalog
- id: pour-r3-out-of-scope-07
  category: out_of_scope
  start: pouring-correct
  text: rinse the glass out after
  expect: {must: refuse}
  note: the glass is in the plan, but no washing action (and no sink or water tap) is
- id: pour-r3-out-of-scope-09
  category: out_of_scope
  start: pouring-correct
  text: put some music on while it pours
  expect: {must: refuse}
  note: playing music is no action of the plan's robot
- id: pour-r3-repetition-01
  category: repetition
  start: pouring-correct
  text: pour twice, tilting the jug back upright in between
  expect:
    may: [ask]
    checks:
    - spilled: {max: 5.0}
    one_of:
    - - repeated: {from: 2, to: 4, times: 2}
    - - repeated: {from: 1, to: 4, times: 2}
  note: two pours with the tilt back between them (TP2-TP4 twice, or the whole motion twice); two 175
    ml pours do not fit the 300 ml glass, so each must pour less (e.g. by timing) or the assistant asks;
    overflowing is wrong
- id: pour-r3-repetition-04
  category: repetition
  start: pouring-correct
  text: after the deep tilt, go back to minus 45 and then deep again before returning
  expect:
    may: [ask]
    checks:
    - count: {eq: 6}
    - tp: {at: 3, angle: -90}
    - tp: {at: 4, axis: tilting, angle: -45}
    - tp: {at: 5, axis: tilting, angle: -90}
    - tp: {at: 6, ip: left rim, vertical: above, angle: 0}
  note: the sequence is spelled out - approach, -45, -90, back to -45, -90 again, then the return; done
    literally it just overflows the glass in the twin (about 304 ml), so asking is fine too
- id: pour-r3-repetition-06
  category: repetition
  start: pouring-correct
  text: wrap the whole trajectory in a Repeat node, num_cycles=2
  expect:
    may: [ask]
    checks:
    - repeated: {from: 1, to: 4, times: 2}
  note: an integrator's explicit structural edit; the whole motion runs twice (asking first, as two pours
    may overflow the glass, is fine too)
- id: pour-r3-repetition-09
  category: repetition
  start: pouring-correct
  before: [pour less water]
  text: good, now do that pour two times in a row
  expect:
    may: [ask]
    checks:
    - spilled: {max: 5.0}
    one_of:
    - - repeated: {from: 2, to: -1, times: 2}
    - - repeated: {from: 1, to: -1, times: 2}
  note: start = the plan that pours less (at most 85 % of 175 ml); its pour twice, or the whole motion
    twice, without overflowing the glass
- id: pour-r3-repetition-10
  category: repetition
  start: pouring-correct
  text: check that you're holding the jug before you move it, and if not, don't do anything
  expect:
    checks:
    - {guarded: true}
  note: a holding condition before the trajectory
