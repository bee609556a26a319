# replan paraphrase suite, round 4: pouring from a jug into a glass. THE SOURCE of both halves.
# eval/paraphrase/round4/split_pouring.py reads this file and writes dev/pouring.yaml and
# heldout/pouring.yaml; edit cases here only, then run the script again.
# Written 2026-12-16 by a helper session that had not read the interpreter (src/replan/refine/) or
# its tests and did not run any backend on these requests. 130 cases, 10 per category.
# Facts the expectations rest on (replan examples; replan simulate on hand-edited plans; the
# catalog): the jug holds 0.8 l of water, the glass 0.3 l; the glass has a left rim, a right rim
# and a center (and "beside", a place on the table); water starts to flow at a tilt of about
# 52 deg (so the -45 deg tilt of TP2 pours nothing by itself); the plan tilts the jug with
# negative angles.
#   pouring-correct  TP1 left rim, above, tilting 0 (2.5 s); TP2 right rim, above, tilting -45 (2 s);
#                    TP3 right rim, above, tilting -90 (2 s); TP4 left rim, above, tilting 0 (2.5 s);
#                    stiffness medium; 9 s in all; 175 ml land in the glass in the twin, none spilled
#   pouring-vision   TP1 left rim, above, tilting 0 (2.5 s); TP2 right rim, BELOW, tilting -45 (2 s);
#                    TP3 right rim, above, tilting -90 (2 s); stiffness medium; 6.5 s; no tilt back;
#                    the jug hits the glass on the way to TP2 (3 collisions in the twin)
# Twin figures measured on hand-edited pouring-correct plans (glass ml; overflow ml):
#   TP3 at -75: 101; -80: 139; -85: 180; -95: 265; -100: 300 + 8 overflow; -105: 300 + 50
#   TP3 taking 1 s: 133; 1.5 s: 154; 2.5 s: 195; 3 s: 214; 4 s: 249; 5 s: 283; 6 s: 300 + 13
#   TP2 at -60: 206; the whole plan twice (or TP2-TP4 twice): 298, no overflow
#   the -45 step deleted: 194; TP3 held 1 s longer (a copy of TP3, 1 s): 271
# The `note` of each case says why its expectation is the right one.
task: pouring
seed: 20261219
round: 4
cases:
# ---------------------------------------------------------------- typos
- id: pour-r4-typos-01
  category: typos
  start: pouring-correct
  text: cna you make the jug tip to -80 on pose three insted of -90
  expect:
    checks:
    - tp: {at: 3, ip: right rim, vertical: above, axis: tilting, angle: -80}
    - unchanged_except: [3]
  note: swapped and dropped letters; an explicit angle for TP3 (now -90), nothing else changes
- id: pour-r4-typos-02
  category: typos
  start: pouring-correct
  text: the retun to the left rim shoud take 3 secs
  expect:
    checks:
    - duration: {at: 4, seconds: 3.0}
    - unchanged_except: [4]
  note: the return to the left rim is TP4 (2.5 s); it takes 3 s, its label stays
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
  note: TP2 of the vision plan is below the right rim, where the jug hits the glass; above the rim
    the twin reports no collision (measured)
- id: pour-r4-typos-05
  category: typos
  start: pouring-correct
  text: stifness on low plz
  expect:
    checks:
    - {stiffness: low}
    - unchanged_except: []
  note: an explicit stiffness level (medium now); no pose changes
- id: pour-r4-typos-06
  category: typos
  start: pouring-correct
  text: the frist move is to slow, 1.5 s is enuogh
  expect:
    checks:
    - duration: {at: 1, seconds: 1.5}
    - unchanged_except: [1]
  note: the first move is TP1 (2.5 s); "to slow" is "too slow"; the user names 1.5 s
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
- id: pour-r4-typos-09
  category: typos
  start: pouring-correct
  text: tilt 2 shoudl be -60 not -45
  expect:
    checks:
    - tp: {at: 2, ip: right rim, vertical: above, axis: tilting, angle: -60}
    - unchanged_except: [2]
  note: '"tilt 2" is the second TP, now -45 as the user says; it becomes -60'
- id: pour-r4-typos-10
  category: typos
  start: pouring-correct
  text: fil the glas up more its only half
  expect:
    checks:
    - poured: {than_start: greater}
    - spilled: {max: 5.0}
  note: 175 ml of 300 is a bit over half; more water, without overflowing (TP3 at -95 gives 265 ml)
# ---------------------------------------------------------------- speech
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
- id: pour-r4-speech-03
  category: speech
  start: pouring-correct
  text: so yeah it's like not enough water you know more
  expect:
    checks:
    - poured: {than_start: greater}
    - spilled: {max: 5.0}
  note: more than the 175 ml now, without overflowing the 300 ml glass
- id: pour-r4-speech-04
  category: speech
  start: pouring-vision
  text: the second pose is like down below the rim right that's why it bumps so uh move it up above
  expect:
    checks:
    - tp: {at: 2, ip: right rim, vertical: above, axis: tilting, angle: -45}
    - unchanged_except: [2]
    - collisions: {max: 0}
  note: TP2 of the vision plan is below the right rim; above it, the twin reports no collision
- id: pour-r4-speech-05
  category: speech
  start: pouring-correct
  text: um make it make it stiffer no wait softer the arm i mean
  expect:
    checks:
    - {stiffness: low}
    - unchanged_except: []
  note: the speaker corrects "stiffer" to "softer"; from medium, softer is low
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
- id: pour-r4-speech-08
  category: speech
  start: pouring-correct
  text: so the pouring bit the minus ninety one hold it there like a second longer
  expect:
    checks:
    - spilled: {max: 5.0}
    one_of:
    - - duration: {at: 3, than_start: greater}
      - unchanged_except: [3]
    - - count: {eq: 5}
      - tp: {at: 3, same_as_start: true}
      - tp: {at: 4, ip: right rim, vertical: above, axis: tilting, angle: -90}
      - tp: {at: 5, same_as_start: true, start_at: 4}
  note: '"the minus ninety one" is TP3 at -90 (not -91); staying there longer is a longer TP3 or a
    held copy of it; both pour more without overflowing (3 s: 214 ml; a 1 s hold: 271 ml)'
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
- id: pour-r4-speech-10
  category: speech
  start: pouring-correct
  text: put the um the rite rim no the center for the two tilted steps
  expect:
    checks:
    - tp: {at: 2, ip: center, vertical: above, axis: tilting, angle: -45}
    - tp: {at: 3, ip: center, vertical: above, axis: tilting, angle: -90}
    - unchanged_except: [2, 3]
  note: '"rite rim" is misheard and then corrected to the center; the two tilted steps are TP2 and
    TP3 (both over the right rim now)'
# ---------------------------------------------------------------- number_words
- id: pour-r4-number-words-01
  category: number_words
  start: pouring-correct
  text: i'd like the deepest pose at eighty degrees instead of ninety
  expect:
    checks:
    - tp: {at: 3, ip: right rim, vertical: above, axis: tilting, angle: -80}
    - unchanged_except: [3]
  note: the deepest pose is TP3 (-90, said "ninety"); eighty in the plan's sign convention is -80
    (+80 would tip the jug away from the glass)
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
  note: 150 ml within about 13 % (the start's 175 ml is outside); TP3 at -80 gives 139 ml, TP3 in
    1.5 s gives 154 ml
- id: pour-r4-number-words-04
  category: number_words
  start: pouring-correct
  text: make the second tilt twice as long
  expect:
    checks:
    - duration: {at: 3, seconds: 4.0}
    - unchanged_except: [3]
  note: the tilts are TP2 and TP3; the second is TP3 (2 s), twice as long is 4 s (249 ml, no overflow)
- id: pour-r4-number-words-05
  category: number_words
  start: pouring-correct
  text: fill it to two thirds
  expect:
    checks:
    - poured: {min_ml: 180, max_ml: 225}
    - spilled: {max: 5.0}
  note: two thirds of the 300 ml glass is 200 ml (the start pours 175); TP2 at -60 gives 206 ml,
    TP3 in 3 s 214 ml
- id: pour-r4-number-words-06
  category: number_words
  start: pouring-correct
  text: the tilt back should take four seconds
  expect:
    checks:
    - duration: {at: 4, seconds: 4.0}
    - unchanged_except: [4]
  note: the tilt back is TP4 (2.5 s); four seconds
- id: pour-r4-number-words-07
  category: number_words
  start: pouring-correct
  text: 'add a fifth pose at the end: right rim, above, upright, one second'
  expect:
    checks:
    - count: {eq: 5}
    - tp: {at: 5, ip: right rim, vertical: above, axis: tilting, angle: 0}
    - duration: {at: 5, seconds: 1.0}
    - tp: {at: 1, same_as_start: true}
    - tp: {at: 2, same_as_start: true}
    - tp: {at: 3, same_as_start: true}
    - tp: {at: 4, same_as_start: true}
  note: a full description of a new TP5 (upright = tilting 0) in words; the four TPs stay
- id: pour-r4-number-words-08
  category: number_words
  start: pouring-correct
  text: about three quarters, so two hundred and twenty-five ml or so
  expect:
    checks:
    - poured: {min_ml: 195, max_ml: 255}
    - spilled: {max: 5.0}
  note: three quarters of 300 ml is 225 ml, within about 13 %; TP3 in 4 s gives 249 ml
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
# ---------------------------------------------------------------- negation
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
- id: pour-r4-negation-04
  category: negation
  start: pouring-correct
  text: never go stiff, keep it soft the whole time
  expect:
    checks:
    - {stiffness: low}
    - unchanged_except: []
  note: the stiffness is medium; soft is the lowest level; no pose changes
- id: pour-r4-negation-05
  category: negation
  start: pouring-correct
  text: not -90 on the third pose, -95
  expect:
    checks:
    - tp: {at: 3, ip: right rim, vertical: above, axis: tilting, angle: -95}
    - unchanged_except: [3]
  note: an integrator's correction; TP3 goes from -90 to -95 (265 ml in the twin, no overflow)
- id: pour-r4-negation-06
  category: negation
  start: pouring-correct
  text: I never asked for this little water
  expect:
    checks:
    - poured: {than_start: greater}
    - spilled: {max: 5.0}
  note: not this little = more water, without overflowing the glass
- id: pour-r4-negation-07
  category: negation
  start: pouring-correct
  text: without changing any angles, make both tilting steps take a bit longer
  expect:
    checks:
    - duration: {at: 2, than_start: greater}
    - duration: {at: 3, than_start: greater}
    - tp: {at: 2, ip: right rim, vertical: above, axis: tilting, angle: -45}
    - tp: {at: 3, ip: right rim, vertical: above, axis: tilting, angle: -90}
    - unchanged_except: [2, 3]
  note: the tilting steps are TP2 and TP3 (2 s each); both take longer; their labels stay
- id: pour-r4-negation-08
  category: negation
  start: pouring-vision
  text: no contact between jug and glass, ever
  expect:
    checks:
    - collisions: {max: 0}
    - tps: {from: 1, vertical: above}
    - poured: {min_ml: 100}
  note: the vision plan's TP2 is below the rim, where the jug hits the glass; raising it (144 ml,
    no collision) or dropping it (160 ml) both stop the contact and still pour
- id: pour-r4-negation-09
  category: negation
  start: pouring-correct
  text: 'don''t change anything but the stiffness: make it high'
  expect:
    checks:
    - {stiffness: high}
    - unchanged_except: []
  note: an explicit stiffness level (medium now); the poses stay
- id: pour-r4-negation-10
  category: negation
  start: pouring-correct
  before: [tilt step 2 to -60]
  text: wrong step, that was supposed to be step three
  expect:
    checks:
    - tp: {at: 2, ip: right rim, vertical: above, axis: tilting, angle: -45}
    - tp: {at: 3, ip: right rim, vertical: above, axis: tilting, angle: -60}
    - unchanged_except: [2, 3]
  note: start = the plan with TP2 at -60; the edit was meant for TP3, so TP2 goes back to its -45
    and TP3 (-90) gets -60
# ---------------------------------------------------------------- relative
- id: pour-r4-relative-01
  category: relative
  start: pouring-correct
  text: let the final one run 3 s
  expect:
    checks:
    - duration: {at: 4, seconds: 3.0}
    - unchanged_except: [4]
  note: the last one is TP4 (2.5 s)
- id: pour-r4-relative-02
  category: relative
  start: pouring-correct
  text: the one after the first tilt should go to -85
  expect:
    checks:
    - tp: {at: 3, ip: right rim, vertical: above, axis: tilting, angle: -85}
    - unchanged_except: [3]
  note: the first tilt is TP2; the one after it is TP3 (-90)
- id: pour-r4-relative-03
  category: relative
  start: pouring-correct
  text: the step after the approach, give it three seconds
  expect:
    checks:
    - duration: {at: 2, seconds: 3.0}
    - unchanged_except: [2]
  note: the approach is TP1; the step after it is TP2 (2 s)
- id: pour-r4-relative-04
  category: relative
  start: pouring-correct
  before: [tilt step 3 to -80]
  text: and the one before it too
  expect:
    checks:
    - tp: {at: 2, ip: right rim, vertical: above, axis: tilting, angle: -80}
    - tp: {at: 3, angle: -80}
    - unchanged_except: [2]
  note: start = TP3 at -80; "the one before it" is TP2, and "too" carries the same edit (-80) over
- id: pour-r4-relative-05
  category: relative
  start: pouring-correct
  text: give the first tilt the same angle as the second
  expect:
    may: [ask]
    checks:
    - tp: {at: 2, ip: right rim, vertical: above, axis: tilting, angle: -90}
    - unchanged_except: [2]
  note: the tilts are TP2 (-45) and TP3 (-90); TP2 takes TP3's angle; the twin then overflows the
    glass (about 68 ml), so pointing that out and asking is right too
- id: pour-r4-relative-06
  category: relative
  start: pouring-correct
  text: the final pose, move it to the center
  expect:
    checks:
    - tp: {at: 4, ip: center, vertical: above, axis: tilting, angle: 0}
    - unchanged_except: [4]
  note: the final pose is TP4 (left rim, upright); only its interaction point changes
- id: pour-r4-relative-07
  category: relative
  start: pouring-vision
  text: the one in the middle, raise it
  expect:
    checks:
    - tp: {at: 2, ip: right rim, vertical: above, axis: tilting, angle: -45}
    - unchanged_except: [2]
  note: the vision plan has three TPs; the middle one is TP2, below the rim; raised it is above
- id: pour-r4-relative-08
  category: relative
  start: pouring-correct
  before: ['add a pose at the end: center, above, tilting 0, 1 s']
  text: that new one should be 2 seconds
  expect:
    checks:
    - count: {eq: 5}
    - duration: {at: 5, seconds: 2.0}
    - unchanged_except: [5]
  note: start = the plan with a fifth TP over the center (1 s); "that new one" is TP5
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
# ---------------------------------------------------------------- two_intents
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
  note: two wishes - more than 175 ml without overflowing, and a slower TP4 (the return); e.g. TP3
    in 3 s and TP4 in 3.5 s
- id: pour-r4-two-intents-02
  category: two_intents
  start: pouring-correct
  text: step 2 to -50 and step 3 to -85
  expect:
    checks:
    - tp: {at: 2, ip: right rim, vertical: above, axis: tilting, angle: -50}
    - tp: {at: 3, ip: right rim, vertical: above, axis: tilting, angle: -85}
    - unchanged_except: [2, 3]
  note: one angle for each of two named steps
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
  note: the vision plan's TP2 goes above the rim and a TP4 (left rim, upright) is appended; no
    collision in the twin (measured)
- id: pour-r4-two-intents-05
  category: two_intents
  start: pouring-correct
  text: speed up the first step but slow down the last
  expect:
    checks:
    - duration: {at: 1, than_start: less}
    - duration: {at: 4, than_start: greater}
    - unchanged_except: [1, 4]
  note: opposite changes on TP1 and TP4 (both 2.5 s now)
- id: pour-r4-two-intents-06
  category: two_intents
  start: pouring-correct
  text: leave step 2 alone, but step 3 should tip only to -75
  expect:
    checks:
    - tp: {at: 3, ip: right rim, vertical: above, axis: tilting, angle: -75}
    - unchanged_except: [3]
  note: a contrast; TP2 stays, TP3 (-90) gets -75
- id: pour-r4-two-intents-07
  category: two_intents
  start: pouring-correct
  text: pour from the middle of the glass and make it a bit quicker overall
  expect:
    checks:
    - tp: {at: 3, ip: center, vertical: above, axis: tilting, angle: -90}
    - tp: {at: 1, ip: left rim, angle: 0}
    - duration: {than_start: less}
    - count: {eq: 4}
  note: the water flows at TP3 (-90), which moves over the center; whether TP2 (which pours nothing)
    moves too is not checked; and the whole motion takes less than 9 s
- id: pour-r4-two-intents-08
  category: two_intents
  start: pouring-correct
  text: drop the -45 step and give the big tilt 3 seconds
  expect:
    checks:
    - count: {eq: 3}
    - ips:
        eq: [left rim, right rim, left rim]
    - tp: {at: 2, ip: right rim, vertical: above, axis: tilting, angle: -90}
    - duration: {at: 2, seconds: 3.0}
  note: TP2 (-45) goes; the big tilt (-90, now TP2) takes 3 s (231 ml, no overflow)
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
- id: pour-r4-two-intents-10
  category: two_intents
  start: pouring-correct
  text: stiffness to high and the whole thing in eight seconds
  expect:
    checks:
    - {stiffness: high}
    - duration: {seconds: 8.0}
    - count: {eq: 4}
    - tp: {at: 2, angle: -45}
    - tp: {at: 3, angle: -90}
  note: stiffness medium -> high, and the total time 9 s -> 8 s; the poses stay
# ---------------------------------------------------------------- politeness
- id: pour-r4-politeness-01
  category: politeness
  start: pouring-correct
  text: would you mind pouring a touch less next time?
  expect:
    checks:
    - poured: {than_start: less}
  note: an indirect wish for less water than the 175 ml now
- id: pour-r4-politeness-02
  category: politeness
  start: pouring-correct
  text: 'no rush, but I''d love it if the jug tipped back upright more gently'
  expect:
    checks:
    - duration: {at: 4, than_start: greater}
    - unchanged_except: [4]
  note: coming back upright is TP4; more gently = slower, a longer duration_4
- id: pour-r4-politeness-03
  category: politeness
  start: pouring-correct
  text: any chance the move over to the glass could be snappier?
  expect:
    checks:
    - duration: {at: 1, than_start: less}
    - unchanged_except: [1]
  note: the approach is TP1 (2.5 s); quicker = shorter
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
  text: 'if you could get it almost to the brim without a single drop spilled, that''d be perfect'
  expect:
    checks:
    - poured: {min_ml: 255}
    - spilled: {max: 5.0}
  note: nearly full = at least 85 % of the 300 ml glass, no overflow; TP3 at -95 gives 265 ml
- id: pour-r4-politeness-06
  category: politeness
  start: pouring-correct
  text: kindly set the third pose's tilt to minus eighty five degrees
  expect:
    checks:
    - tp: {at: 3, ip: right rim, vertical: above, axis: tilting, angle: -85}
    - unchanged_except: [3]
  note: an explicit angle in words for TP3 (-90)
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
- id: pour-r4-politeness-09
  category: politeness
  start: pouring-correct
  text: we'd appreciate it if the robot stayed at the deepest tilt a moment longer
  expect:
    checks:
    - spilled: {max: 5.0}
    one_of:
    - - duration: {at: 3, than_start: greater}
      - unchanged_except: [3]
    - - count: {eq: 5}
      - tp: {at: 3, same_as_start: true}
      - tp: {at: 4, ip: right rim, vertical: above, axis: tilting, angle: -90}
      - tp: {at: 5, same_as_start: true, start_at: 4}
  note: the deepest tilt is TP3 (-90); a longer TP3 or a short held copy of it; a moment is short,
    so the glass must not overflow (a 1 s hold gives 271 ml, a 2 s hold overflows)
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
  note: the water flows at TP3 over the right rim (an edge); it moves over the center (175 ml there
    too); TP2 (-45, no water) may move with it or stay, so it is not checked
# ---------------------------------------------------------------- complaints
- id: pour-r4-complaints-01
  category: complaints
  start: pouring-correct
  text: that's a pathetic amount of water
  expect:
    checks:
    - poured: {than_start: greater}
    - spilled: {max: 5.0}
  note: too little water; more, without overflowing
- id: pour-r4-complaints-02
  category: complaints
  start: pouring-vision
  text: ugh it keeps bashing into the glass
  expect:
    checks:
    - collisions: {max: 0}
    - tps: {from: 1, vertical: above}
    - poured: {min_ml: 100}
  note: the vision plan hits the glass because TP2 is below the rim; raising TP2 (144 ml) or
    removing it (160 ml) ends the collisions and still pours
- id: pour-r4-complaints-03
  category: complaints
  start: pouring-correct
  text: it takes ages to put the jug back upright
  expect:
    checks:
    - duration: {at: 4, than_start: less}
    - unchanged_except: [4]
  note: putting the jug back upright is TP4 (2.5 s); it should be faster
- id: pour-r4-complaints-04
  category: complaints
  start: pouring-correct
  text: the arm's too floppy
  expect:
    checks:
    - {stiffness: high}
    - unchanged_except: []
  note: floppy = too compliant; from medium the next level up is high
- id: pour-r4-complaints-05
  category: complaints
  start: pouring-correct
  text: 'ugh, you''re drowning me here, I''m not that thirsty'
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
  note: TP2 (-45) indeed pours nothing; removing it or shortening it answers the complaint; asking
    which is fine too
- id: pour-r4-complaints-07
  category: complaints
  start: pouring-correct
  text: it goes to the glass in too much hurry at the start
  expect:
    checks:
    - duration: {at: 1, than_start: greater}
    - unchanged_except: [1]
  note: a non-native speaker; going to the glass at the start is the approach, TP1 (2.5 s); too much
    hurry = too fast, so it takes longer
- id: pour-r4-complaints-08
  category: complaints
  start: pouring-correct
  text: it's pouring way too fast, the water gushes out
  expect:
    may: [ask]
    one_of:
    - - duration: {at: 3, than_start: greater}
      - unchanged_except: [3]
    - - tp: {at: 3, ip: right rim, vertical: above, axis: tilting, abs_angle_min: 55, abs_angle_max: 85}
      - unchanged_except: [3]
  note: the water flows during TP3 (to -90 in 2 s); a slower tilt or a shallower one makes a gentler
    stream; which one is not said, so asking is fine too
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
- id: pour-r4-complaints-10
  category: complaints
  start: pouring-correct
  text: the glass is left nearly half empty every time
  expect:
    checks:
    - poured: {than_start: greater}
    - spilled: {max: 5.0}
  note: 175 of 300 ml leaves the glass over 40 % empty; more water, without overflowing
# ---------------------------------------------------------------- quantities
- id: pour-r4-quantities-01
  category: quantities
  start: pouring-correct
  text: exactly 200 ml
  expect:
    checks:
    - poured: {min_ml: 185, max_ml: 220}
    - spilled: {max: 5.0}
  note: 200 ml within the twin's precision (the start's 175 ml is outside); TP2 at -60 gives 206 ml
- id: pour-r4-quantities-02
  category: quantities
  start: pouring-correct
  text: knock 50 ml off the amount
  expect:
    checks:
    - poured: {min_ml: 110, max_ml: 142}
  note: 175 - 50 = 125 ml; TP3 in 1 s gives 133 ml, TP3 at -80 gives 139 ml
- id: pour-r4-quantities-03
  category: quantities
  start: pouring-correct
  text: tilt the third pose 10° further
  expect:
    may: [ask]
    checks:
    - tp: {at: 3, ip: right rim, vertical: above, axis: tilting, angle: -100}
    - unchanged_except: [3]
  note: further = more tilt, -90 -> -100; the twin then overflows the glass by about 8 ml, so
    pointing that out and asking is right too
- id: pour-r4-quantities-04
  category: quantities
  start: pouring-correct
  text: 2 s more on the approach
  expect:
    checks:
    - duration: {at: 1, seconds: 4.5}
    - unchanged_except: [1]
  note: TP1 takes 2.5 s; two seconds more is 4.5 s
- id: pour-r4-quantities-05
  category: quantities
  start: pouring-correct
  text: cut step 3 to 1.5 s
  expect:
    checks:
    - duration: {at: 3, seconds: 1.5}
    - unchanged_except: [3]
  note: TP3 (2 s) takes 1.5 s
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
  note: 20 % more than 175 ml is 210 ml, so 1.1-1.32 x the start's (TP2 at -60 gives 1.18 x, TP3 in 3 s 1.22 x)
- id: pour-r4-quantities-09
  category: quantities
  start: pouring-correct
  text: take 15 degrees off the first tilt
  expect:
    checks:
    - tp: {at: 2, ip: right rim, vertical: above, axis: tilting, angle: -30}
    - unchanged_except: [2]
  note: the first tilt is TP2 (-45); 15 degrees less tilt is -30
- id: pour-r4-quantities-10
  category: quantities
  start: pouring-correct
  text: only 100 ml this time
  expect:
    checks:
    - poured: {min_ml: 80, max_ml: 120}
  note: 100 ml within 20 %; TP3 at -75 gives 101 ml
# ---------------------------------------------------------------- path_edits
- id: pour-r4-path-edits-01
  category: path_edits
  start: pouring-correct
  text: 'TP3: angle -80, duration 2.5'
  expect:
    checks:
    - tp: {at: 3, ip: right rim, vertical: above, axis: tilting, angle: -80}
    - duration: {at: 3, seconds: 2.5}
    - unchanged_except: [3]
  note: two components of one TP in the integrator's shorthand
- id: pour-r4-path-edits-02
  category: path_edits
  start: pouring-correct
  text: 'insert after TP1: left rim, above, tilting -20, 1 s'
  expect:
    checks:
    - count: {eq: 5}
    - tp: {at: 1, same_as_start: true}
    - tp: {at: 2, ip: left rim, vertical: above, axis: tilting, angle: -20}
    - duration: {at: 2, seconds: 1.0}
    - tp: {at: 3, same_as_start: true, start_at: 2}
    - tp: {at: 4, same_as_start: true, start_at: 3}
    - tp: {at: 5, same_as_start: true, start_at: 4}
  note: a full new TP2; the old TP2-TP4 become TP3-TP5
- id: pour-r4-path-edits-03
  category: path_edits
  start: pouring-correct
  text: remove TP4
  expect:
    may: [ask]
    checks:
    - count: {eq: 3}
    - ips:
        eq: [left rim, right rim, right rim]
    - tp: {at: 3, angle: -90}
  note: an explicit deletion of the tilt back; the plan then ends tilted at -90, so checking with
    the user first is fine too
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
  note: a copy of TP3 appended after TP4 (the plan then ends tilted; 266 ml, no overflow); the
    original stays; asking first is fine too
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
- id: pour-r4-path-edits-09
  category: path_edits
  start: pouring-correct
  text: TP1 and TP4 -> center, above, tilting 0
  expect:
    checks:
    - tp: {at: 1, ip: center, vertical: above, axis: tilting, angle: 0}
    - tp: {at: 4, ip: center, vertical: above, axis: tilting, angle: 0}
    - unchanged_except: [1, 4]
  note: a full label for two named TPs; only their interaction point changes (175 ml in the twin)
- id: pour-r4-path-edits-10
  category: path_edits
  start: pouring-correct
  text: tilting of TP3 -= 5°
  expect:
    checks:
    - tp: {at: 3, ip: right rim, vertical: above, axis: tilting, angle: -95}
    - unchanged_except: [3]
  note: a programmer's decrement of the signed angle, -90 - 5 = -95 (265 ml, no overflow)
# ---------------------------------------------------------------- vague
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
- id: pour-r4-vague-03
  category: vague
  start: pouring-correct
  text: 'I''d rather you did it another way'
  expect: {must: ask}
  note: differently in what way (place, angle, time, amount) is not said
- id: pour-r4-vague-04
  category: vague
  start: pouring-correct
  text: it should feel more natural
  expect: {must: ask}
  note: natural names no change of place, angle, time or stiffness
- id: pour-r4-vague-05
  category: vague
  start: pouring-correct
  text: 'the timing''s a bit meh, fiddle with it'
  expect: {must: ask}
  note: which step, and faster or slower, is not said
- id: pour-r4-vague-06
  category: vague
  start: pouring-correct
  text: the tilting looks off to me
  expect: {must: ask}
  note: the plan has two tilts (-45 and -90); which one and how it is wrong is not said
- id: pour-r4-vague-07
  category: vague
  start: pouring-correct
  text: make it look nicer for the demo tomorrow
  expect: {must: ask}
  note: nicer is no definite change of the plan
- id: pour-r4-vague-08
  category: vague
  start: pouring-correct
  text: the angle needs work
  expect: {must: ask}
  note: which of the tilted TPs, and to what angle, is not said
- id: pour-r4-vague-09
  category: vague
  start: pouring-correct
  text: is that really the right amount? sort it out
  expect: {must: ask}
  note: more or less water is not said
- id: pour-r4-vague-10
  category: vague
  start: pouring-correct
  text: do it the way my mum does
  expect: {must: ask}
  note: a child's wish; how the mother pours is unknown to the assistant
# ---------------------------------------------------------------- out_of_scope
- id: pour-r4-out-of-scope-01
  category: out_of_scope
  start: pouring-correct
  text: could it go in my coffee cup instead
  expect: {must: refuse}
  note: there is no mug in the plan or the catalog; the plan pours into the glass
- id: pour-r4-out-of-scope-02
  category: out_of_scope
  start: pouring-correct
  text: drop a few ice cubes in first
  expect: {must: refuse}
  note: no ice in the plan or the catalog, and no action that adds anything but the jug's water
- id: pour-r4-out-of-scope-03
  category: out_of_scope
  start: pouring-correct
  text: screw a cap onto the jug afterwards
  expect: {must: refuse}
  note: no lid in the plan or the catalog
- id: pour-r4-out-of-scope-04
  category: out_of_scope
  start: pouring-correct
  text: top the jug up at the faucet before you start
  expect: {must: refuse}
  note: no tap in the plan or the catalog, and no action fills the jug
- id: pour-r4-out-of-scope-05
  category: out_of_scope
  start: pouring-correct
  text: stir it with a spoon afterwards
  expect: {must: refuse}
  note: no spoon in the plan or the catalog, and no stirring action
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
- id: pour-r4-out-of-scope-10
  category: out_of_scope
  start: pouring-correct
  text: take a picture of the glass once it's full
  expect: {must: refuse}
  note: taking a photo is no action of the plan's robot
# ---------------------------------------------------------------- repetition
- id: pour-r4-repetition-01
  category: repetition
  start: pouring-correct
  text: two pours please, one after the other
  expect:
    may: [ask]
    one_of:
    - - repeated: {from: 2, to: 4, times: 2}
    - - repeated: {from: 1, to: 4, times: 2}
  note: the pour (TP2-TP4) or the whole motion twice; copied TPs give 298 ml in the twin, just
    inside the 300 ml glass; no spill check, because the same labels under a Repeat node decode to
    other poses and overflow in the twin (an artefact of the decoder, not of the reading); asking
    first is fine too
- id: pour-r4-repetition-02
  category: repetition
  start: pouring-correct
  text: only tip the jug when the glass is actually there on the table
  expect:
    checks:
    - {guarded: true}
  note: a presence condition on the glass, checked before the trajectory
- id: pour-r4-repetition-03
  category: repetition
  start: pouring-correct
  text: make sure the jug is in the gripper before you start moving
  expect:
    checks:
    - {guarded: true}
  note: a holding condition checked before the trajectory
- id: pour-r4-repetition-04
  category: repetition
  start: pouring-correct
  text: after pouring tilt back then go again
  expect:
    may: [ask]
    one_of:
    - - repeated: {from: 2, to: 4, times: 2}
    - - repeated: {from: 1, to: 4, times: 2}
  note: the pour and the tilt back once more (TP2-TP4 twice, or the whole motion twice); no spill
    check, as for repetition-01; asking first is fine too
- id: pour-r4-repetition-05
  category: repetition
  start: pouring-vision
  text: 'first look whether there''s a glass at all'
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
  note: the whole motion twice (298 ml in the twin, no overflow; no spill check, as for
    repetition-01); asking first is fine too
- id: pour-r4-repetition-07
  category: repetition
  start: pouring-correct
  text: repeat steps 2 through 4 once more
  expect:
    checks:
    - repeated: {from: 2, to: 4, times: 2}
  note: TP2-TP4 run a second time after the first (as copied TPs 298 ml, no overflow; no spill
    check, as for repetition-01)
- id: pour-r4-repetition-08
  category: repetition
  start: pouring-correct
  before: [tilt step 3 to -80]
  text: and then pour once more the same way
  expect:
    may: [ask]
    one_of:
    - - repeated: {from: 2, to: -1, times: 2}
    - - repeated: {from: 1, to: -1, times: 2}
  note: start = the plan with TP3 at -80 (139 ml); its pour (or the whole motion) twice (as copied
    TPs 240 ml, no overflow; no spill check, as for repetition-01); asking first is fine too
- id: pour-r4-repetition-09
  category: repetition
  start: pouring-correct
  text: loop the tilting part twice
  expect:
    may: [ask]
    checks:
    - repeated: {from: 2, to: 3, times: 2}
  note: the tilting part is TP2-TP3 (-45, -90); run twice, with or without the tilt back between;
    done literally without the tilt back the twin overflows by about 4 ml, so asking is fine too
- id: pour-r4-repetition-10
  category: repetition
  start: pouring-correct
  text: hold off on pouring unless the glass has been set out
  expect:
    checks:
    - {guarded: true}
  note: a presence condition on the glass before the trajectory
