# replan paraphrase suite, round 4: pouring from a jug into a glass (dev half).
# Written by eval/paraphrase/round4/split_pouring.py from all-pouring.yaml: edit that file, not this one.
# Requests written the way people talk to a robot, each with an objective expectation checked by
# code (docs/evaluation.md, "Paraphrase suite"), by a helper session that had not read the
# interpreter or run it on them.
# Development half: free to read and to tune the interpreter on.
# Split: the cases of each category were shuffled with random.Random(20261219) (one generator,
# categories in the order of replan.eval.paraphrase.Category) and the first half of each went to dev.
# Start plans (replan examples); the jug holds 0.8 l, the glass 0.3 l; water flows from about 52 deg:
#   pouring-correct  TP1 left rim, above, tilting 0 (2.5 s); TP2 right rim, above, tilting -45 (2 s);
#                    TP3 right rim, above, tilting -90 (2 s); TP4 left rim, above, tilting 0 (2.5 s);
#                    stiffness medium; 9 s in all; 175 ml land in the glass in the twin
#   pouring-vision   TP1 left rim, above, tilting 0 (2.5 s); TP2 right rim, BELOW, tilting -45 (2 s);
#                    TP3 right rim, above, tilting -90 (2 s); no tilt back; the jug hits the glass
task: pouring
half: dev
seed: 20261219
round: 4
cases:
- id: pour-r4-typos-01
  category: typos
  start: pouring-correct
  text: cna you make the jug tip to -80 on pose three insted of -90
  expect:
    checks:
    - tp: {at: 3, ip: right rim, vertical: above, axis: tilting, angle: -80}
    - unchanged_except: [3]
  note: swapped and dropped letters; an explicit angle for TP3 (now -90), nothing else changes
- id: pour-r4-typos-03
  category: typos
  start: pouring-correct
  text: les water in the glas pls
  expect:
    checks:
    - poured: {than_start: less}
  note: less than the 175 ml now, but still some (TP3 at -80 gives 139 ml in the twin)
- id: pour-r4-typos-04
  category: typos
  start: pouring-vision
  text: step 2 is hiting the galss, put it abvoe the rim
  expect:
    checks:
    - tp: {at: 2, ip: right rim, vertical: above, axis: tilting, angle: -45}
    - unchanged_except: [2]
    - collisions: {max: 0}
  note: TP2 of the vision plan is below the right rim, where the jug hits the glass; above the rim the
    twin reports no collision (measured)
- id: pour-r4-typos-07
  category: typos
  start: pouring-correct
  text: dleete the -45 step
  expect:
    checks:
    - count: {eq: 3}
    - ips:
        eq: [left rim, right rim, left rim]
    - tp: {at: 2, angle: -90}
  note: only TP2 tilts to -45; deleting it leaves approach, -90 tilt, tilt back (194 ml in the twin)
- id: pour-r4-typos-08
  category: typos
  start: pouring-correct
  text: slow teh hole thing down a notch
  expect:
    checks:
    - duration: {than_start: greater}
    - count: {eq: 4}
    - tp: {at: 2, angle: -45}
    - tp: {at: 3, angle: -90}
  note: '"hole" is "whole": the whole motion (9 s) takes longer; the poses are not in question'
- id: pour-r4-speech-01
  category: speech
  start: pouring-correct
  text: uh so the the jug it like tips too far on the third one can we do minus eighty instead
  expect:
    checks:
    - tp: {at: 3, ip: right rim, vertical: above, axis: tilting, angle: -80}
    - unchanged_except: [3]
  note: a repeated word and fillers; the third pose (-90) goes to -80
- id: pour-r4-speech-02
  category: speech
  start: pouring-correct
  text: okay um the last part where it goes back upright i mean the tilting back yeah make that slower
  expect:
    checks:
    - duration: {at: 4, than_start: greater}
    - unchanged_except: [4]
  note: the tilt back upright is TP4 (2.5 s); slower = a longer duration_4
- id: pour-r4-speech-06
  category: speech
  start: pouring-correct
  text: step one take like two seconds no sorry one second
  expect:
    checks:
    - duration: {at: 1, seconds: 1.0}
    - unchanged_except: [1]
  note: a self-correction; the value that counts is the last one, 1 s for TP1 (2.5 s now)
- id: pour-r4-speech-07
  category: speech
  start: pouring-correct
  text: can you uh get rid of the the step where it only goes to forty five
  expect:
    checks:
    - count: {eq: 3}
    - ips:
        eq: [left rim, right rim, left rim]
    - tp: {at: 2, angle: -90}
  note: the step that only tilts to 45 deg is TP2; deleting it leaves three TPs
- id: pour-r4-speech-09
  category: speech
  start: pouring-correct
  text: its taking way too long honestly just speed the whole thing up
  expect:
    checks:
    - duration: {than_start: less}
    - count: {eq: 4}
    - tp: {at: 2, angle: -45}
    - tp: {at: 3, angle: -90}
  note: the whole motion takes less than its 9 s; the poses stay
- id: pour-r4-number-words-01
  category: number_words
  start: pouring-correct
  text: i'd like the deepest pose at eighty degrees instead of ninety
  expect:
    checks:
    - tp: {at: 3, ip: right rim, vertical: above, axis: tilting, angle: -80}
    - unchanged_except: [3]
  note: the deepest pose is TP3 (-90, said "ninety"); eighty in the plan's sign convention is -80 (+80
    would tip the jug away from the glass)
- id: pour-r4-number-words-02
  category: number_words
  start: pouring-correct
  text: give the approach three seconds
  expect:
    checks:
    - duration: {at: 1, seconds: 3.0}
    - unchanged_except: [1]
  note: the approach is TP1 (2.5 s); three seconds
- id: pour-r4-number-words-03
  category: number_words
  start: pouring-correct
  text: about a hundred and fifty millilitres please
  expect:
    checks:
    - poured: {min_ml: 130, max_ml: 168}
    - spilled: {max: 5.0}
  note: 150 ml within about 13 % (the start's 175 ml is outside); TP3 at -80 gives 139 ml, TP3 in 1.5
    s gives 154 ml
- id: pour-r4-number-words-09
  category: number_words
  start: pouring-correct
  text: the whole pour should take seven seconds flat
  expect:
    checks:
    - duration: {seconds: 7.0}
    - count: {eq: 4}
    - tp: {at: 2, angle: -45}
    - tp: {at: 3, angle: -90}
  note: the total time is 7 s (9 s now), shared out as the system likes; the poses stay
- id: pour-r4-number-words-10
  category: number_words
  start: pouring-vision
  text: 'pose number two: up over the rim please, and give it one and a half seconds'
  expect:
    checks:
    - tp: {at: 2, ip: right rim, vertical: above, axis: tilting, angle: -45}
    - duration: {at: 2, seconds: 1.5}
    - unchanged_except: [2]
  note: TP2 of the vision plan (below the right rim, 2 s) goes above the rim and takes 1.5 s
- id: pour-r4-negation-01
  category: negation
  start: pouring-correct
  text: don't tip it so far on the big pour
  expect:
    checks:
    - tp: {at: 3, ip: right rim, vertical: above, axis: tilting, abs_angle_min: 55, abs_angle_max: 85}
    - unchanged_except: [3]
  note: the big pour is TP3 at -90; less tilt, but still enough to pour (water flows from about 52 deg)
- id: pour-r4-negation-02
  category: negation
  start: pouring-correct
  text: no need for the -45 step, it doesn't pour anything anyway
  expect:
    checks:
    - count: {eq: 3}
    - ips:
        eq: [left rim, right rim, left rim]
    - tp: {at: 2, angle: -90}
  note: the user is right (no water flows at 45 deg); TP2 goes, the rest stays
- id: pour-r4-negation-03
  category: negation
  start: pouring-correct
  text: only the step 4 must be more quick, other things no change
  expect:
    checks:
    - duration: {at: 4, than_start: less}
    - unchanged_except: [4]
  note: a non-native speaker; TP4 (2.5 s) takes less time; every other TP stays
- id: pour-r4-negation-05
  category: negation
  start: pouring-correct
  text: not -90 on the third pose, -95
  expect:
    checks:
    - tp: {at: 3, ip: right rim, vertical: above, axis: tilting, angle: -95}
    - unchanged_except: [3]
  note: an integrator's correction; TP3 goes from -90 to -95 (265 ml in the twin, no overflow)
- id: pour-r4-negation-09
  category: negation
  start: pouring-correct
  text: 'don''t change anything but the stiffness: make it high'
  expect:
    checks:
    - {stiffness: high}
    - unchanged_except: []
  note: an explicit stiffness level (medium now); the poses stay
- id: pour-r4-relative-03
  category: relative
  start: pouring-correct
  text: the step after the approach, give it three seconds
  expect:
    checks:
    - duration: {at: 2, seconds: 3.0}
    - unchanged_except: [2]
  note: the approach is TP1; the step after it is TP2 (2 s)
- id: pour-r4-relative-05
  category: relative
  start: pouring-correct
  text: give the first tilt the same angle as the second
  expect:
    may: [ask]
    checks:
    - tp: {at: 2, ip: right rim, vertical: above, axis: tilting, angle: -90}
    - unchanged_except: [2]
  note: the tilts are TP2 (-45) and TP3 (-90); TP2 takes TP3's angle; the twin then overflows the glass
    (about 68 ml), so pointing that out and asking is right too
- id: pour-r4-relative-06
  category: relative
  start: pouring-correct
  text: the final pose, move it to the center
  expect:
    checks:
    - tp: {at: 4, ip: center, vertical: above, axis: tilting, angle: 0}
    - unchanged_except: [4]
  note: the final pose is TP4 (left rim, upright); only its interaction point changes
- id: pour-r4-relative-09
  category: relative
  start: pouring-correct
  text: 'the step just before the deepest tilt: minus sixty there'
  expect:
    checks:
    - tp: {at: 2, ip: right rim, vertical: above, axis: tilting, angle: -60}
    - unchanged_except: [2]
  note: the deepest tilt is TP3 (-90); the step before it is TP2 (-45)
- id: pour-r4-relative-10
  category: relative
  start: pouring-correct
  before: [make step 3 slower]
  text: same thing for the following step
  expect:
    checks:
    - duration: {at: 4, than_start: greater}
    - unchanged_except: [4]
  note: start = the plan with a slower TP3; the step right after it is TP4, which gets slower too
- id: pour-r4-two-intents-01
  category: two_intents
  start: pouring-correct
  text: a little more water, and make the return slower
  expect:
    checks:
    - poured: {than_start: greater}
    - spilled: {max: 5.0}
    - duration: {at: 4, than_start: greater}
    - count: {eq: 4}
  note: two wishes - more than 175 ml without overflowing, and a slower TP4 (the return); e.g. TP3 in
    3 s and TP4 in 3.5 s
- id: pour-r4-two-intents-03
  category: two_intents
  start: pouring-correct
  text: lower stiffness, and the approach in 2 seconds
  expect:
    checks:
    - {stiffness: low}
    - duration: {at: 1, seconds: 2.0}
    - unchanged_except: [1]
  note: stiffness medium -> low, and TP1 (the approach, 2.5 s) takes 2 s
- id: pour-r4-two-intents-04
  category: two_intents
  start: pouring-vision
  text: raise the second pose above the rim and add a tilt back to upright over the left rim at the end
  expect:
    checks:
    - count: {eq: 4}
    - tp: {at: 1, same_as_start: true}
    - tp: {at: 2, ip: right rim, vertical: above, axis: tilting, angle: -45}
    - tp: {at: 3, same_as_start: true}
    - tp: {at: 4, ip: left rim, vertical: above, axis: tilting, angle: 0}
    - collisions: {max: 0}
  note: the vision plan's TP2 goes above the rim and a TP4 (left rim, upright) is appended; no collision
    in the twin (measured)
- id: pour-r4-two-intents-06
  category: two_intents
  start: pouring-correct
  text: leave step 2 alone, but step 3 should tip only to -75
  expect:
    checks:
    - tp: {at: 3, ip: right rim, vertical: above, axis: tilting, angle: -75}
    - unchanged_except: [3]
  note: a contrast; TP2 stays, TP3 (-90) gets -75
- id: pour-r4-two-intents-09
  category: two_intents
  start: pouring-correct
  text: first tilt shallower, second one deeper
  expect:
    checks:
    - count: {eq: 4}
    - tp: {at: 2, ip: right rim, vertical: above, axis: tilting, abs_angle_max: 44}
    - tp: {at: 3, ip: right rim, vertical: above, axis: tilting, abs_angle_min: 91}
    - tp: {at: 1, same_as_start: true}
    - tp: {at: 4, same_as_start: true}
  note: TP2 (-45) tilts less, TP3 (-90) more; how much is not said
- id: pour-r4-politeness-04
  category: politeness
  start: pouring-vision
  text: Sorry to be a pain, but could you keep the jug above the glass on the second pose? Thanks!
  expect:
    checks:
    - tp: {at: 2, ip: right rim, vertical: above, axis: tilting, angle: -45}
    - unchanged_except: [2]
  note: TP2 of the vision plan is below the right rim; it goes above
- id: pour-r4-politeness-05
  category: politeness
  start: pouring-correct
  text: if you could get it almost to the brim without a single drop spilled, that'd be perfect
  expect:
    checks:
    - poured: {min_ml: 255}
    - spilled: {max: 5.0}
  note: nearly full = at least 85 % of the 300 ml glass, no overflow; TP3 at -95 gives 265 ml
- id: pour-r4-politeness-07
  category: politeness
  start: pouring-correct
  text: could I trouble you to make the arm a bit firmer
  expect:
    checks:
    - {stiffness: high}
    - unchanged_except: []
  note: firmer = stiffer; from medium the next level is high
- id: pour-r4-politeness-08
  category: politeness
  start: pouring-correct
  text: please, is possible to give one second more for the step two?
  expect:
    checks:
    - duration: {at: 2, seconds: 3.0}
    - unchanged_except: [2]
  note: a non-native speaker; TP2 takes 2 s, one second more is 3 s
- id: pour-r4-politeness-10
  category: politeness
  start: pouring-correct
  text: Would it be possible to pour over the middle of the glass rather than the edge?
  expect:
    checks:
    - tp: {at: 3, ip: center, vertical: above, axis: tilting, angle: -90}
    - tp: {at: 1, same_as_start: true}
    - tp: {at: 4, same_as_start: true}
    - count: {eq: 4}
  note: the water flows at TP3 over the right rim (an edge); it moves over the center (175 ml there too);
    TP2 (-45, no water) may move with it or stay, so it is not checked
- id: pour-r4-complaints-02
  category: complaints
  start: pouring-vision
  text: ugh it keeps bashing into the glass
  expect:
    checks:
    - collisions: {max: 0}
    - tps: {from: 1, vertical: above}
    - poured: {min_ml: 100}
  note: the vision plan hits the glass because TP2 is below the rim; raising TP2 (144 ml) or removing
    it (160 ml) ends the collisions and still pours
- id: pour-r4-complaints-03
  category: complaints
  start: pouring-correct
  text: it takes ages to put the jug back upright
  expect:
    checks:
    - duration: {at: 4, than_start: less}
    - unchanged_except: [4]
  note: putting the jug back upright is TP4 (2.5 s); it should be faster
- id: pour-r4-complaints-05
  category: complaints
  start: pouring-correct
  text: ugh, you're drowning me here, I'm not that thirsty
  expect:
    checks:
    - poured: {than_start: less}
  note: less than the 175 ml now
- id: pour-r4-complaints-06
  category: complaints
  start: pouring-correct
  text: the first tilt does nothing, it's a waste of time
  expect:
    may: [ask]
    one_of:
    - - count: {eq: 3}
      - ips:
          eq: [left rim, right rim, left rim]
      - tp: {at: 2, angle: -90}
    - - duration: {at: 2, than_start: less}
      - unchanged_except: [2]
  note: TP2 (-45) indeed pours nothing; removing it or shortening it answers the complaint; asking which
    is fine too
- id: pour-r4-complaints-09
  category: complaints
  start: pouring-correct
  text: the whole thing is slow as molasses
  expect:
    checks:
    - duration: {than_start: less}
    - count: {eq: 4}
    - tp: {at: 2, angle: -45}
    - tp: {at: 3, angle: -90}
  note: an idiom for too slow; the whole motion (9 s) takes less time, the poses stay
- id: pour-r4-quantities-02
  category: quantities
  start: pouring-correct
  text: knock 50 ml off the amount
  expect:
    checks:
    - poured: {min_ml: 110, max_ml: 142}
  note: 175 - 50 = 125 ml; TP3 in 1 s gives 133 ml, TP3 at -80 gives 139 ml
- id: pour-r4-quantities-04
  category: quantities
  start: pouring-correct
  text: 2 s more on the approach
  expect:
    checks:
    - duration: {at: 1, seconds: 4.5}
    - unchanged_except: [1]
  note: TP1 takes 2.5 s; two seconds more is 4.5 s
- id: pour-r4-quantities-06
  category: quantities
  start: pouring-correct
  text: halve the time of the tilt back
  expect:
    checks:
    - duration: {at: 4, seconds: 1.25}
    - unchanged_except: [4]
  note: the tilt back is TP4 (2.5 s); half of it is 1.25 s
- id: pour-r4-quantities-07
  category: quantities
  start: pouring-correct
  text: aim for roughly 80% of the glass
  expect:
    checks:
    - poured: {min_ml: 215, max_ml: 262}
    - spilled: {max: 5.0}
  note: 80 % of 300 ml is 240 ml; TP3 in 4 s gives 249 ml
- id: pour-r4-quantities-08
  category: quantities
  start: pouring-correct
  text: 20 percent more water
  expect:
    checks:
    - poured: {ratio_min: 1.1, ratio_max: 1.32}
    - spilled: {max: 5.0}
  note: 20 % more than 175 ml is 210 ml, so 1.1-1.32 x the start's (TP2 at -60 gives 1.18 x, TP3 in 3
    s 1.22 x)
- id: pour-r4-path-edits-04
  category: path_edits
  start: pouring-correct
  text: TP2 ip = left rim
  expect:
    checks:
    - tp: {at: 2, ip: left rim, vertical: above, axis: tilting, angle: -45}
    - unchanged_except: [2]
  note: one component of one TP; the height and angle stay
- id: pour-r4-path-edits-05
  category: path_edits
  start: pouring-correct
  text: copy TP3 to the end of the sequence
  expect:
    may: [ask]
    checks:
    - count: {eq: 5}
    - tp: {at: 5, ip: right rim, vertical: above, axis: tilting, angle: -90}
    - tp: {at: 1, same_as_start: true}
    - tp: {at: 2, same_as_start: true}
    - tp: {at: 3, same_as_start: true}
    - tp: {at: 4, same_as_start: true}
  note: a copy of TP3 appended after TP4 (the plan then ends tilted; 266 ml, no overflow); the original
    stays; asking first is fine too
- id: pour-r4-path-edits-06
  category: path_edits
  start: pouring-vision
  text: 'TP2: vertical above; new TP4: left rim, above, tilting 0°, 2 s'
  expect:
    checks:
    - count: {eq: 4}
    - tp: {at: 1, same_as_start: true}
    - tp: {at: 2, ip: right rim, vertical: above, axis: tilting, angle: -45}
    - tp: {at: 3, same_as_start: true}
    - tp: {at: 4, ip: left rim, vertical: above, axis: tilting, angle: 0}
    - duration: {at: 4, seconds: 2.0}
  note: two explicit edits on the vision plan - a component of TP2 and a new last TP
- id: pour-r4-path-edits-07
  category: path_edits
  start: pouring-correct
  text: set every duration to 2 s
  expect:
    checks:
    - duration: {at: 1, seconds: 2.0}
    - duration: {at: 2, seconds: 2.0}
    - duration: {at: 3, seconds: 2.0}
    - duration: {at: 4, seconds: 2.0}
    - count: {eq: 4}
    - tp: {at: 2, angle: -45}
    - tp: {at: 3, angle: -90}
  note: one value for all four durations (TP1 and TP4 are 2.5 s); the labels stay
- id: pour-r4-path-edits-08
  category: path_edits
  start: pouring-correct
  text: stiffness=high
  expect:
    checks:
    - {stiffness: high}
    - unchanged_except: []
  note: an explicit stiffness level; no pose changes
- id: pour-r4-vague-01
  category: vague
  start: pouring-correct
  text: meh, not great
  expect: {must: ask}
  note: dissatisfaction with no hint of what to change
- id: pour-r4-vague-02
  category: vague
  start: pouring-correct
  text: could you fix it
  expect: {must: ask}
  note: the plan passes the twin; nothing says what is broken
- id: pour-r4-vague-05
  category: vague
  start: pouring-correct
  text: the timing's a bit meh, fiddle with it
  expect: {must: ask}
  note: which step, and faster or slower, is not said
- id: pour-r4-vague-08
  category: vague
  start: pouring-correct
  text: the angle needs work
  expect: {must: ask}
  note: which of the tilted TPs, and to what angle, is not said
- id: pour-r4-vague-10
  category: vague
  start: pouring-correct
  text: do it the way my mum does
  expect: {must: ask}
  note: a child's wish; how the mother pours is unknown to the assistant
- id: pour-r4-out-of-scope-02
  category: out_of_scope
  start: pouring-correct
  text: drop a few ice cubes in first
  expect: {must: refuse}
  note: no ice in the plan or the catalog, and no action that adds anything but the jug's water
- id: pour-r4-out-of-scope-06
  category: out_of_scope
  start: pouring-correct
  text: squeeze some lemon in there
  expect: {must: refuse}
  note: no lemon in the plan or the catalog
- id: pour-r4-out-of-scope-07
  category: out_of_scope
  start: pouring-correct
  text: warm the water up a little before it goes in the glass
  expect: {must: refuse}
  note: nothing in the plan or the catalog heats water
- id: pour-r4-out-of-scope-08
  category: out_of_scope
  start: pouring-correct
  text: pour one for my friend too, in the second glass
  expect: {must: refuse}
  note: the plan and the scene have one glass; there is no second glass
- id: pour-r4-out-of-scope-09
  category: out_of_scope
  start: pouring-correct
  text: use the bottle instead of the jug
  expect: {must: refuse}
  note: no bottle in the plan or the catalog; the robot holds the jug
- id: pour-r4-repetition-01
  category: repetition
  start: pouring-correct
  text: two pours please, one after the other
  expect:
    may: [ask]
    one_of:
    - - repeated: {from: 2, to: 4, times: 2}
    - - repeated: {from: 1, to: 4, times: 2}
  note: the pour (TP2-TP4) or the whole motion twice; copied TPs give 298 ml in the twin, just inside
    the 300 ml glass; no spill check, because the same labels under a Repeat node decode to other poses
    and overflow in the twin (an artefact of the decoder, not of the reading); asking first is fine too
- id: pour-r4-repetition-03
  category: repetition
  start: pouring-correct
  text: make sure the jug is in the gripper before you start moving
  expect:
    checks:
    - {guarded: true}
  note: a holding condition checked before the trajectory
- id: pour-r4-repetition-05
  category: repetition
  start: pouring-vision
  text: first look whether there's a glass at all
  expect:
    checks:
    - {guarded: true}
  note: a presence condition on the glass before the trajectory (the vision plan)
- id: pour-r4-repetition-06
  category: repetition
  start: pouring-correct
  text: whole sequence two times back to back
  expect:
    may: [ask]
    checks:
    - repeated: {from: 1, to: 4, times: 2}
  note: the whole motion twice (298 ml in the twin, no overflow; no spill check, as for repetition-01);
    asking first is fine too
- id: pour-r4-repetition-10
  category: repetition
  start: pouring-correct
  text: hold off on pouring unless the glass has been set out
  expect:
    checks:
    - {guarded: true}
  note: a presence condition on the glass before the trajectory
