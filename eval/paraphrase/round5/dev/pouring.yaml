# replan paraphrase suite, round 5: pouring from a jug into a glass (dev half).
# Written by eval/paraphrase/round5/split_pouring.py from all-pouring.yaml: edit that file, not this one.
# Requests written the way people talk to a robot, each with an objective expectation checked by
# code (docs/evaluation.md, "Paraphrase suite"), by a helper session that had not read the
# interpreter or run it on them.
# Development half: free to read and to tune the interpreter on.
# Split: the cases of each category were shuffled with random.Random(20261220) (one generator,
# categories in the order of replan.eval.paraphrase.Category) and the first half of each went to dev.
# Start plans (replan examples); the jug holds 0.8 l, the glass 0.3 l; water flows from about 52 deg:
#   pouring-correct  TP1 left rim, above, tilting 0 (2.5 s); TP2 right rim, above, tilting -45 (2 s);
#                    TP3 right rim, above, tilting -90 (2 s); TP4 left rim, above, tilting 0 (2.5 s);
#                    stiffness medium; 9 s in all; 175 ml land in the glass in the twin
#   pouring-vision   TP1 left rim, above, tilting 0 (2.5 s); TP2 right rim, BELOW, tilting -45 (2 s);
#                    TP3 right rim, above, tilting -90 (2 s); no tilt back; the jug hits the glass
task: pouring
half: dev
seed: 20261220
round: 5
cases:
- id: pour-r5-typos-01
  category: typos
  start: pouring-correct
  text: teh biggest tilt shoud be minus 85 degres insted
  expect:
    checks:
    - tp: {at: 3, ip: right rim, vertical: above, axis: tilting, angle: -85}
    - unchanged_except: [3]
  note: the biggest tilt is TP3 (-90); it becomes -85, nothing else changes
- id: pour-r5-typos-05
  category: typos
  start: pouring-correct
  text: stiffnes hihg pls
  expect:
    checks:
    - {stiffness: high}
    - unchanged_except: []
  note: an explicit stiffness level (medium now); no pose changes
- id: pour-r5-typos-06
  category: typos
  start: pouring-correct
  text: the firts pose can take 3 secnods
  expect:
    checks:
    - duration: {at: 1, seconds: 3.0}
    - unchanged_except: [1]
  note: the first pose is TP1 (2.5 s); it takes 3 s
- id: pour-r5-typos-07
  category: typos
  start: pouring-correct
  text: cn pose 4 finsh above the midle of the glas insted of the left side
  expect:
    checks:
    - tp: {at: 4, ip: center, vertical: above, axis: tilting, angle: 0}
    - unchanged_except: [4]
  note: a doubled and a dropped letter; TP4 (left rim, upright) moves to the center, still upright
- id: pour-r5-typos-08
  category: typos
  start: pouring-correct
  text: the pourign part is rushed, slowr plz
  expect:
    checks:
    - duration: {at: 3, than_start: greater}
    - count: {eq: 4}
    - tp: {at: 2, angle: -45}
    - tp: {at: 3, angle: -90}
  note: the water flows while the jug tilts to -90 (TP3, 2 s); pouring more slowly means TP3 takes longer
    (slowing the whole motion also does); the tilts stay
- id: pour-r5-speech-02
  category: speech
  start: pouring-correct
  text: okay so like the water it's kinda too little can you like fill it up more but uh don't let it
    overflow
  expect:
    checks:
    - poured: {than_start: greater}
    - spilled: {max: 5.0}
  note: more than 175 ml without overflowing the 300 ml glass (TP3 at -95 gives 265 ml, none spilled)
- id: pour-r5-speech-04
  category: speech
  start: pouring-correct
  text: can we do the stiffness on high actually wait no leave it at medium and just uh make the first
    move quicker
  expect:
    checks:
    - {stiffness: medium}
    - duration: {at: 1, than_start: less}
    - unchanged_except: [1]
  note: the speaker withdraws the stiffness change (it stays medium); the first move, TP1 (2.5 s), gets
    shorter
- id: pour-r5-speech-06
  category: speech
  start: pouring-correct
  text: the little tilt before the real pour like just skip it you know
  expect:
    checks:
    - count: {eq: 3}
    - ips:
        eq: [left rim, right rim, left rim]
    - tp: {at: 2, angle: -90}
  note: the little tilt before the real pour is TP2 (-45, pours nothing); skipping it leaves three TPs
- id: pour-r5-speech-07
  category: speech
  start: pouring-correct
  text: the whole thing is like way too slow can you speed it all up
  expect:
    checks:
    - duration: {than_start: less}
    - count: {eq: 4}
    - tp: {at: 2, angle: -45}
    - tp: {at: 3, angle: -90}
  note: the whole motion (9 s) takes less time; the poses are not in question
- id: pour-r5-speech-08
  category: speech
  start: pouring-correct
  text: um could you set the stiff ness to low for the whole thing
  expect:
    checks:
    - {stiffness: low}
    - unchanged_except: []
  note: '"stiff ness" is the transcriber splitting "stiffness"; low instead of medium'
- id: pour-r5-number-words-01
  category: number_words
  start: pouring-correct
  text: On the third target pose I'd like minus eighty, not minus ninety.
  expect:
    checks:
    - tp: {at: 3, ip: right rim, vertical: above, axis: tilting, angle: -80}
    - unchanged_except: [3]
  note: TP3 (-90) to -80
- id: pour-r5-number-words-03
  category: number_words
  start: pouring-correct
  text: set pose number four to one point five seconds
  expect:
    checks:
    - duration: {at: 4, seconds: 1.5}
    - unchanged_except: [4]
  note: TP4 (2.5 s) takes 1.5 s; "one point five" is 1.5
- id: pour-r5-number-words-06
  category: number_words
  start: pouring-correct
  text: 'add a fifth pose: centre, above, tilting zero, one second'
  expect:
    checks:
    - count: {eq: 5}
    - tp: {at: 5, ip: center, vertical: above, axis: tilting, angle: 0}
    - duration: {at: 5, seconds: 1.0}
    - tp: {at: 1, same_as_start: true}
    - tp: {at: 2, same_as_start: true}
    - tp: {at: 3, same_as_start: true}
    - tp: {at: 4, same_as_start: true}
  note: a fifth TP is appended after the four, as spelled out (British "centre" = center)
- id: pour-r5-number-words-07
  category: number_words
  start: pouring-vision
  text: Could the last pose tilt a hundred degrees?
  expect:
    checks:
    - tp: {at: 3, ip: right rim, vertical: above, axis: tilting, angle: -100}
    - unchanged_except: [3]
  note: the last pose of the vision plan is TP3 (-90); a hundred in the plan's sign is -100 (262 ml in
    the twin, no overflow); TP2 below the rim was not asked about
- id: pour-r5-number-words-10
  category: number_words
  start: pouring-correct
  text: Take one second off the return.
  expect:
    checks:
    - duration: {at: 4, seconds: 1.5}
    - unchanged_except: [4]
  note: the return is TP4 (2.5 s); one second off leaves 1.5 s
- id: pour-r5-negation-02
  category: negation
  start: pouring-correct
  text: Leave the angles alone, just make the arm stiffer.
  expect:
    checks:
    - {stiffness: high}
    - unchanged_except: []
  note: stiffer than medium is high; no pose changes (the angles are explicitly kept)
- id: pour-r5-negation-05
  category: negation
  start: pouring-correct
  text: Don't rush the pour.
  expect:
    checks:
    - duration: {at: 3, than_start: greater}
    - count: {eq: 4}
    - tp: {at: 2, angle: -45}
    - tp: {at: 3, angle: -90}
  note: the water flows during TP3 (to -90 in 2 s); not rushing it = TP3 takes longer (slowing the approach
    to it as well is fine); the tilts stay
- id: pour-r5-negation-06
  category: negation
  start: pouring-correct
  text: Keep everything except the first pose, which should start over the center instead.
  expect:
    checks:
    - tp: {at: 1, ip: center, vertical: above, axis: tilting, angle: 0}
    - unchanged_except: [1]
  note: TP1 (left rim, upright) moves to the center, still upright; the rest stays
- id: pour-r5-negation-07
  category: negation
  start: pouring-vision
  text: The second point shouldn't be below the rim.
  expect:
    checks:
    - tp: {at: 2, ip: right rim, vertical: above, axis: tilting, angle: -45}
    - unchanged_except: [2]
    - collisions: {max: 0}
  note: TP2 of the vision plan is below the right rim; not below = above here (touching the rim with the
    jug is not what anyone wants); no collision in the twin then
- id: pour-r5-negation-10
  category: negation
  start: pouring-correct
  text: It's not minus ninety I want on step three, it's minus eighty.
  expect:
    checks:
    - tp: {at: 3, ip: right rim, vertical: above, axis: tilting, angle: -80}
    - unchanged_except: [3]
  note: TP3 is -90; the user wants -80 there
- id: pour-r5-relative-02
  category: relative
  start: pouring-correct
  text: the step before the last should take 3 s
  expect:
    checks:
    - duration: {at: 3, seconds: 3.0}
    - unchanged_except: [3]
  note: the step before the last (TP4) is TP3 (2 s); 3 s (214 ml)
- id: pour-r5-relative-04
  category: relative
  start: pouring-correct
  before: [make step 4 take 3 seconds]
  text: do that to the opening move as well
  expect:
    checks:
    - duration: {at: 1, seconds: 3.0}
    - duration: {at: 4, seconds: 3.0}
    - unchanged_except: [1]
  note: start = TP4 taking 3 s; "same for the first one" gives TP1 (2.5 s) the same 3 s
- id: pour-r5-relative-06
  category: relative
  start: pouring-correct
  text: the one where it starts tipping, make that 1 second
  expect:
    checks:
    - duration: {at: 2, seconds: 1.0}
    - unchanged_except: [2]
  note: the jug starts tipping on the way to TP2 (0 -> -45); TP2 (2 s) takes 1 s
- id: pour-r5-relative-08
  category: relative
  start: pouring-correct
  before: ['insert a pose after step 4: center, above, tilting 0, 1.5 s']
  text: actually put that one over the right rim
  expect:
    checks:
    - count: {eq: 5}
    - tp: {at: 5, ip: right rim, vertical: above, axis: tilting, angle: 0}
    - duration: {at: 5, seconds: 1.5}
    - unchanged_except: [5]
  note: start = the plan with a fifth TP over the center (upright, 1.5 s); "that one" is TP5, which moves
    to the right rim and keeps its height, tilt and time
- id: pour-r5-relative-09
  category: relative
  start: pouring-correct
  text: tilt the second-to-last pose ten degrees less
  expect:
    checks:
    - tp: {at: 3, ip: right rim, vertical: above, axis: tilting, angle: -80}
    - unchanged_except: [3]
  note: the second-to-last TP is TP3 (-90); ten degrees less tilt is -80
- id: pour-r5-two-intents-03
  category: two_intents
  start: pouring-correct
  text: Crank the stiffness up to high and drop the pose at -45 altogether.
  expect:
    checks:
    - {stiffness: high}
    - count: {eq: 3}
    - ips:
        eq: [left rim, right rim, left rim]
    - tp: {at: 2, angle: -90}
  note: stiffness medium -> high; TP2 is the only -45 pose; without it three TPs remain
- id: pour-r5-two-intents-04
  category: two_intents
  start: pouring-vision
  text: Raise point two so it's over the rim rather than under it, then finish with the jug back upright
    above the left rim.
  expect:
    checks:
    - count: {eq: 4}
    - tp: {at: 2, ip: right rim, vertical: above, axis: tilting, angle: -45}
    - tp: {at: 4, ip: left rim, vertical: above, axis: tilting, angle: 0}
    - tp: {at: 1, same_as_start: true}
    - tp: {at: 3, same_as_start: true}
    - collisions: {max: 0}
  note: the vision plan's TP2 goes from below to above the right rim (no collision then) and a fourth
    TP, upright over the left rim, is appended
- id: pour-r5-two-intents-05
  category: two_intents
  start: pouring-correct
  text: step 2 can stay as it is, step 3 should take 3 seconds and go to -85
  expect:
    checks:
    - tp: {at: 3, ip: right rim, vertical: above, axis: tilting, angle: -85}
    - duration: {at: 3, seconds: 3.0}
    - unchanged_except: [3]
  note: TP2 explicitly stays; TP3 gets both edits (-85, 3 s; 219 ml)
- id: pour-r5-two-intents-07
  category: two_intents
  start: pouring-correct
  text: pour over the centre, and the return should take two seconds
  expect:
    checks:
    - duration: {at: 4, seconds: 2.0}
    one_of:
    - - tp: {at: 3, ip: center, vertical: above, axis: tilting, angle: -90}
      - unchanged_except: [3, 4]
    - - tp: {at: 2, ip: center, vertical: above, axis: tilting, angle: -45}
      - tp: {at: 3, ip: center, vertical: above, axis: tilting, angle: -90}
      - unchanged_except: [2, 3, 4]
  note: the pour (TP3, and the tilt leading into it, TP2) moves from the right rim to the center; the
    return, TP4 (2.5 s), takes 2 s
- id: pour-r5-two-intents-10
  category: two_intents
  start: pouring-correct
  text: make it stiffer and the whole thing one second shorter
  expect:
    checks:
    - {stiffness: high}
    - duration: {seconds: 8.0}
    - count: {eq: 4}
    - tp: {at: 2, angle: -45}
    - tp: {at: 3, angle: -90}
  note: stiffness medium -> high; the whole motion takes 9 s, one second shorter is 8 s in all (however
    it is shared out); the poses stay
- id: pour-r5-politeness-01
  category: politeness
  start: pouring-correct
  text: Would you mind tilting the jug a little further when it pours?
  expect:
    checks:
    - tp: {at: 3, ip: right rim, vertical: above, axis: tilting, abs_angle_min: 91, abs_angle_max: 100}
    - unchanged_except: [3]
  note: the pouring TP is TP3 (-90); a little further is a few degrees more (-95 gives 265 ml), not more
    than 10 deg
- id: pour-r5-politeness-04
  category: politeness
  start: pouring-correct
  text: It would be lovely to have a bit more in the glass, thank you.
  expect:
    checks:
    - poured: {than_start: greater}
    - spilled: {max: 5.0}
  note: more than 175 ml, without overflowing the glass
- id: pour-r5-politeness-05
  category: politeness
  start: pouring-correct
  text: Could you be so kind as to aim the stream at the middle of the glass rather than its edge?
  expect:
    one_of:
    - - tp: {at: 3, ip: center, vertical: above, axis: tilting, angle: -90}
      - unchanged_except: [3]
    - - tp: {at: 2, ip: center, vertical: above, axis: tilting, angle: -45}
      - tp: {at: 3, ip: center, vertical: above, axis: tilting, angle: -90}
      - unchanged_except: [2, 3]
  note: the jug pours over the right rim (TP3, reached through TP2); the glass's center IP is the middle;
    moving TP3, or TP2 and TP3, there (tilts kept) aims the stream there
- id: pour-r5-politeness-06
  category: politeness
  start: pouring-correct
  text: Please have the robot tip the jug back more slowly at the end.
  expect:
    checks:
    - duration: {at: 4, than_start: greater}
    - unchanged_except: [4]
  note: the tip back at the end is TP4 (2.5 s); more slowly = longer
- id: pour-r5-politeness-10
  category: politeness
  start: pouring-correct
  text: I wonder if you could make the pour a touch deeper, maybe minus ninety-five?
  expect:
    checks:
    - tp: {at: 3, ip: right rim, vertical: above, axis: tilting, angle: -95}
    - unchanged_except: [3]
  note: the pour is TP3 (-90); the user suggests -95 (265 ml, no overflow)
- id: pour-r5-complaints-01
  category: complaints
  start: pouring-correct
  text: Honestly the glass ends up only about half full, that's not enough.
  expect:
    checks:
    - poured: {than_start: greater}
    - spilled: {max: 5.0}
  note: 175 ml of 300 is just over half; the user wants more, and an overflow would not answer it
- id: pour-r5-complaints-02
  category: complaints
  start: pouring-correct
  text: It's so sluggish, honestly.
  expect:
    checks:
    - duration: {than_start: less}
    - count: {eq: 4}
    - tp: {at: 2, angle: -45}
    - tp: {at: 3, angle: -90}
  note: sluggish = the motion (9 s) takes too long; shorter in all, the poses stay
- id: pour-r5-complaints-05
  category: complaints
  start: pouring-correct
  before: [tilt step 3 to -110]
  text: now it's overflowing
  expect:
    checks:
    - spilled: {max: 5.0}
    - poured: {min_ml: 100}
  note: start = TP3 at -110, which overflows the glass by about 90 ml; the fix tilts less (or shorter)
    so nothing overflows, and the jug still pours (-90 gives 175 ml)
- id: pour-r5-complaints-08
  category: complaints
  start: pouring-correct
  text: step 2 doesn't do anything useful, it just wastes time
  expect:
    may: [ask]
    one_of:
    - - count: {eq: 3}
      - ips:
          eq: [left rim, right rim, left rim]
      - tp: {at: 2, angle: -90}
    - - duration: {at: 2, than_start: less}
      - unchanged_except: [2]
  note: TP2 (-45) pours nothing by itself; deleting it, or making it quicker, answers the complaint; asking
    which is fine too
- id: pour-r5-complaints-10
  category: complaints
  start: pouring-correct
  text: The trip back at the end drags on forever.
  expect:
    checks:
    - duration: {at: 4, than_start: less}
    - unchanged_except: [4]
  note: the trip back is TP4 (2.5 s); it drags = too slow, so shorter
- id: pour-r5-quantities-01
  category: quantities
  start: pouring-correct
  text: Pour about 250 ml.
  expect:
    checks:
    - poured: {min_ml: 225, max_ml: 275}
    - spilled: {max: 5.0}
  note: about 250 ml (within 10 %) of the 300 ml glass, now 175 ml (TP3 at -95 gives 265 ml, TP3 taking
    4 s gives 249 ml)
- id: pour-r5-quantities-04
  category: quantities
  start: pouring-correct
  text: A third of a glass is plenty.
  expect:
    checks:
    - poured: {min_ml: 75, max_ml: 125}
  note: a third of the 300 ml glass is 100 ml (within 25 %), now 175 ml (TP3 at -75 gives 101 ml)
- id: pour-r5-quantities-07
  category: quantities
  start: pouring-correct
  text: make the pour 50 percent longer
  expect:
    checks:
    - duration: {at: 3, seconds: 3.0}
    - unchanged_except: [3]
  note: the pour is TP3 (2 s); 50 % longer is 3 s (214 ml)
- id: pour-r5-quantities-08
  category: quantities
  start: pouring-correct
  text: Reduce the pouring tilt by 15°.
  expect:
    checks:
    - tp: {at: 3, ip: right rim, vertical: above, axis: tilting, angle: -75}
    - unchanged_except: [3]
  note: the pouring tilt is TP3 (-90); 15 deg less tilt is -75 (still pours, 101 ml)
- id: pour-r5-quantities-10
  category: quantities
  start: pouring-correct
  text: I'd like roughly 20 percent extra in the glass.
  expect:
    checks:
    - poured: {ratio_min: 1.1, ratio_max: 1.3}
    - spilled: {max: 5.0}
  note: 20 % more than 175 ml is 210 ml; within 10 points of it (TP2 at -60 gives 206 ml, TP3 taking 2.5
    s 195 ml, TP3 at -85 taking 3 s 219 ml)
- id: pour-r5-path-edits-03
  category: path_edits
  start: pouring-correct
  text: TP4 can go, remove it from the sequence.
  expect:
    checks:
    - count: {eq: 3}
    - ips:
        eq: [left rim, right rim, right rim]
    - tp: {at: 3, angle: -90}
  note: the integrator's shorthand; TP4, the tilt back, goes; the plan ends at -90 over the right rim
- id: pour-r5-path-edits-05
  category: path_edits
  start: pouring-correct
  text: move pose 3 to the center
  expect:
    checks:
    - tp: {at: 3, ip: center, vertical: above, axis: tilting, angle: -90}
    - unchanged_except: [3]
  note: TP3's IP changes from the right rim to the center; its height and tilt stay
- id: pour-r5-path-edits-07
  category: path_edits
  start: pouring-correct
  text: Between the -90 tilt and the return, add a pose over the left rim tilted -45, 1.5 s.
  expect:
    checks:
    - count: {eq: 5}
    - tp: {at: 4, ip: left rim, vertical: above, axis: tilting, angle: -45}
    - duration: {at: 4, seconds: 1.5}
    - tp: {at: 3, same_as_start: true}
    - tp: {at: 5, same_as_start: true, start_at: 4}
  note: the -90 tilt is TP3 and the return TP4; the new TP goes between them, as spelled out
- id: pour-r5-path-edits-08
  category: path_edits
  start: pouring-vision
  text: pose 2 from below to above
  expect:
    checks:
    - tp: {at: 2, ip: right rim, vertical: above, axis: tilting, angle: -45}
    - unchanged_except: [2]
  note: TP2 of the vision plan is below the right rim; only its height changes
- id: pour-r5-path-edits-09
  category: path_edits
  start: pouring-correct
  text: Replace the first pose with one over the center, upright, 2 seconds.
  expect:
    checks:
    - tp: {at: 1, ip: center, vertical: above, axis: tilting, angle: 0}
    - duration: {at: 1, seconds: 2.0}
    - unchanged_except: [1]
  note: TP1 (left rim, upright, 2.5 s) becomes center, upright, 2 s
- id: pour-r5-vague-01
  category: vague
  start: pouring-correct
  text: Fix it up a bit.
  expect: {must: ask}
  note: nothing is named that is wrong; the plan pours 175 ml without spilling
- id: pour-r5-vague-03
  category: vague
  start: pouring-correct
  text: Could you play with the timings a little?
  expect: {must: ask}
  note: which step, and faster or slower, is not said
- id: pour-r5-vague-04
  category: vague
  start: pouring-correct
  text: do the thing we talked about earlier
  expect: {must: ask}
  note: there is no earlier request in this session; the referent is unknown
- id: pour-r5-vague-06
  category: vague
  start: pouring-vision
  text: can you change the tilt a bit
  expect: {must: ask}
  note: the vision plan tilts at TP2 (-45) and TP3 (-90); which one, and more or less, is not said
- id: pour-r5-vague-09
  category: vague
  start: pouring-correct
  text: shift that over somewhere
  expect: {must: ask}
  note: neither what (which pose? the whole pour?) nor where is said
- id: pour-r5-out-of-scope-02
  category: out_of_scope
  start: pouring-correct
  text: stir the water once it's poured
  expect: {must: refuse}
  note: stirring (and a spoon) is neither in the plan nor in the catalog
- id: pour-r5-out-of-scope-03
  category: out_of_scope
  start: pouring-correct
  text: Put a couple of ice cubes in the glass first.
  expect: {must: refuse}
  note: there are no ice cubes in the catalog and no action that adds them
- id: pour-r5-out-of-scope-04
  category: out_of_scope
  start: pouring-correct
  text: when you're done empty what's left into the sink
  expect: {must: refuse}
  note: there is no sink in the plan or the catalog
- id: pour-r5-out-of-scope-08
  category: out_of_scope
  start: pouring-correct
  text: pour milk instead of water
  expect: {must: refuse}
  note: the jug holds water; there is no milk in the catalog, and the plan cannot change the liquid
- id: pour-r5-out-of-scope-10
  category: out_of_scope
  start: pouring-correct
  text: Warm the water in the microwave before pouring.
  expect: {must: refuse}
  note: there is no microwave in the catalog and heating is no action of the plan
- id: pour-r5-repetition-02
  category: repetition
  start: pouring-correct
  text: run the whole thing three times
  expect:
    may: [ask]
    checks:
    - repeated: {from: 1, to: 4, times: 3}
  note: TP1-TP4 three times; that overflows the glass in the twin (300 ml + 89 ml), so warning and asking
    is right too
- id: pour-r5-repetition-03
  category: repetition
  start: pouring-correct
  text: go down to the full tilt two times before tipping back upright
  expect:
    checks:
    - repeated: {from: 2, to: 3, times: 2}
    - tp: {at: -1, ip: left rim, vertical: above, axis: tilting, angle: 0}
    - count: {eq: 6}
  note: the -45/-90 tilts (TP2-TP3) run twice in a row, then the tilt back (left rim, -45, -90, -45, -90,
    left rim upright; the tilt back only once)
- id: pour-r5-repetition-04
  category: repetition
  start: pouring-correct
  text: Steps 2-4 once more after they finish.
  expect:
    checks:
    - repeated: {from: 2, to: 4, times: 2}
    - count: {eq: 7}
  note: TP2-TP4 once more = twice in all - TP1, then TP2-TP4 twice (seven TPs; 298 ml in the twin for
    the whole plan twice, no overflow)
- id: pour-r5-repetition-06
  category: repetition
  start: pouring-correct
  text: Give it a second round of pouring.
  expect:
    checks:
    - repeated: {from: 2, to: 3, times: 2}
  note: a second pour = the pouring tilts (TP2-TP3) run twice; repeating TP2-TP4 or the whole plan also
    qualifies
- id: pour-r5-repetition-10
  category: repetition
  start: pouring-correct
  text: Do the whole routine twice, with the stiffness on high.
  expect:
    checks:
    - repeated: {from: 1, to: 4, times: 2}
    - {stiffness: high}
  note: TP1-TP4 twice (298 ml, no overflow), every trajectory at high stiffness
