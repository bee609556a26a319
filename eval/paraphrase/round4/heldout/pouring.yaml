# replan paraphrase suite, round 4: pouring from a jug into a glass (heldout half).
# Written by eval/paraphrase/round4/split_pouring.py from all-pouring.yaml: edit that file, not this one.
# Requests written the way people talk to a robot, each with an objective expectation checked by
# code (docs/evaluation.md, "Paraphrase suite"), by a helper session that had not read the
# interpreter or run it on them.
# Held-out half: do not read it while building or tuning an interpreter; run it once, at the end.
# Split: the cases of each category were shuffled with random.Random(20261219) (one generator,
# categories in the order of replan.eval.paraphrase.Category) and the first half of each went to dev.
# Start plans (replan examples); the jug holds 0.8 l, the glass 0.3 l; water flows from about 52 deg:
#   pouring-correct  TP1 left rim, above, tilting 0 (2.5 s); TP2 right rim, above, tilting -45 (2 s);
#                    TP3 right rim, above, tilting -90 (2 s); TP4 left rim, above, tilting 0 (2.5 s);
#                    stiffness medium; 9 s in all; 175 ml land in the glass in the twin
#   pouring-vision   TP1 left rim, above, tilting 0 (2.5 s); TP2 right rim, BELOW, tilting -45 (2 s);
#                    TP3 right rim, above, tilting -90 (2 s); no tilt back; the jug hits the glass
task: pouring
half: heldout
seed: 20261219
round: 4
cases:
- id: pour-r4-typos-02
  category: typos
  start: pouring-correct
  text: the retun to the left rim shoud take 3 secs
  expect:
    checks:
    - duration: {at: 4, seconds: 3.0}
    - unchanged_except: [4]
  note: the return to the left rim is TP4 (2.5 s); it takes 3 s, its label stays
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
  note: '"the minus ninety one" is TP3 at -90 (not -91); staying there longer is a longer TP3 or a held
    copy of it; both pour more without overflowing (3 s: 214 ml; a 1 s hold: 271 ml)'
- id: pour-r4-speech-10
  category: speech
  start: pouring-correct
  text: put the um the rite rim no the center for the two tilted steps
  expect:
    checks:
    - tp: {at: 2, ip: center, vertical: above, axis: tilting, angle: -45}
    - tp: {at: 3, ip: center, vertical: above, axis: tilting, angle: -90}
    - unchanged_except: [2, 3]
  note: '"rite rim" is misheard and then corrected to the center; the two tilted steps are TP2 and TP3
    (both over the right rim now)'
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
  note: two thirds of the 300 ml glass is 200 ml (the start pours 175); TP2 at -60 gives 206 ml, TP3 in
    3 s 214 ml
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
- id: pour-r4-negation-04
  category: negation
  start: pouring-correct
  text: never go stiff, keep it soft the whole time
  expect:
    checks:
    - {stiffness: low}
    - unchanged_except: []
  note: the stiffness is medium; soft is the lowest level; no pose changes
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
  note: the vision plan's TP2 is below the rim, where the jug hits the glass; raising it (144 ml, no collision)
    or dropping it (160 ml) both stop the contact and still pour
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
  note: start = the plan with TP2 at -60; the edit was meant for TP3, so TP2 goes back to its -45 and
    TP3 (-90) gets -60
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
  note: the water flows at TP3 (-90), which moves over the center; whether TP2 (which pours nothing) moves
    too is not checked; and the whole motion takes less than 9 s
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
  text: no rush, but I'd love it if the jug tipped back upright more gently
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
- id: pour-r4-politeness-06
  category: politeness
  start: pouring-correct
  text: kindly set the third pose's tilt to minus eighty five degrees
  expect:
    checks:
    - tp: {at: 3, ip: right rim, vertical: above, axis: tilting, angle: -85}
    - unchanged_except: [3]
  note: an explicit angle in words for TP3 (-90)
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
  note: the deepest tilt is TP3 (-90); a longer TP3 or a short held copy of it; a moment is short, so
    the glass must not overflow (a 1 s hold gives 271 ml, a 2 s hold overflows)
- id: pour-r4-complaints-01
  category: complaints
  start: pouring-correct
  text: that's a pathetic amount of water
  expect:
    checks:
    - poured: {than_start: greater}
    - spilled: {max: 5.0}
  note: too little water; more, without overflowing
- id: pour-r4-complaints-04
  category: complaints
  start: pouring-correct
  text: the arm's too floppy
  expect:
    checks:
    - {stiffness: high}
    - unchanged_except: []
  note: floppy = too compliant; from medium the next level up is high
- id: pour-r4-complaints-07
  category: complaints
  start: pouring-correct
  text: it goes to the glass in too much hurry at the start
  expect:
    checks:
    - duration: {at: 1, than_start: greater}
    - unchanged_except: [1]
  note: a non-native speaker; going to the glass at the start is the approach, TP1 (2.5 s); too much hurry
    = too fast, so it takes longer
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
  note: the water flows during TP3 (to -90 in 2 s); a slower tilt or a shallower one makes a gentler stream;
    which one is not said, so asking is fine too
- id: pour-r4-complaints-10
  category: complaints
  start: pouring-correct
  text: the glass is left nearly half empty every time
  expect:
    checks:
    - poured: {than_start: greater}
    - spilled: {max: 5.0}
  note: 175 of 300 ml leaves the glass over 40 % empty; more water, without overflowing
- id: pour-r4-quantities-01
  category: quantities
  start: pouring-correct
  text: exactly 200 ml
  expect:
    checks:
    - poured: {min_ml: 185, max_ml: 220}
    - spilled: {max: 5.0}
  note: 200 ml within the twin's precision (the start's 175 ml is outside); TP2 at -60 gives 206 ml
- id: pour-r4-quantities-03
  category: quantities
  start: pouring-correct
  text: tilt the third pose 10° further
  expect:
    may: [ask]
    checks:
    - tp: {at: 3, ip: right rim, vertical: above, axis: tilting, angle: -100}
    - unchanged_except: [3]
  note: further = more tilt, -90 -> -100; the twin then overflows the glass by about 8 ml, so pointing
    that out and asking is right too
- id: pour-r4-quantities-05
  category: quantities
  start: pouring-correct
  text: cut step 3 to 1.5 s
  expect:
    checks:
    - duration: {at: 3, seconds: 1.5}
    - unchanged_except: [3]
  note: TP3 (2 s) takes 1.5 s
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
  note: an explicit deletion of the tilt back; the plan then ends tilted at -90, so checking with the
    user first is fine too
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
- id: pour-r4-vague-03
  category: vague
  start: pouring-correct
  text: I'd rather you did it another way
  expect: {must: ask}
  note: differently in what way (place, angle, time, amount) is not said
- id: pour-r4-vague-04
  category: vague
  start: pouring-correct
  text: it should feel more natural
  expect: {must: ask}
  note: natural names no change of place, angle, time or stiffness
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
- id: pour-r4-vague-09
  category: vague
  start: pouring-correct
  text: is that really the right amount? sort it out
  expect: {must: ask}
  note: more or less water is not said
- id: pour-r4-out-of-scope-01
  category: out_of_scope
  start: pouring-correct
  text: could it go in my coffee cup instead
  expect: {must: refuse}
  note: there is no mug in the plan or the catalog; the plan pours into the glass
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
- id: pour-r4-out-of-scope-10
  category: out_of_scope
  start: pouring-correct
  text: take a picture of the glass once it's full
  expect: {must: refuse}
  note: taking a photo is no action of the plan's robot
- id: pour-r4-repetition-02
  category: repetition
  start: pouring-correct
  text: only tip the jug when the glass is actually there on the table
  expect:
    checks:
    - {guarded: true}
  note: a presence condition on the glass, checked before the trajectory
- id: pour-r4-repetition-04
  category: repetition
  start: pouring-correct
  text: after pouring tilt back then go again
  expect:
    may: [ask]
    one_of:
    - - repeated: {from: 2, to: 4, times: 2}
    - - repeated: {from: 1, to: 4, times: 2}
  note: the pour and the tilt back once more (TP2-TP4 twice, or the whole motion twice); no spill check,
    as for repetition-01; asking first is fine too
- id: pour-r4-repetition-07
  category: repetition
  start: pouring-correct
  text: repeat steps 2 through 4 once more
  expect:
    checks:
    - repeated: {from: 2, to: 4, times: 2}
  note: TP2-TP4 run a second time after the first (as copied TPs 298 ml, no overflow; no spill check,
    as for repetition-01)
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
  note: start = the plan with TP3 at -80 (139 ml); its pour (or the whole motion) twice (as copied TPs
    240 ml, no overflow; no spill check, as for repetition-01); asking first is fine too
- id: pour-r4-repetition-09
  category: repetition
  start: pouring-correct
  text: loop the tilting part twice
  expect:
    may: [ask]
    checks:
    - repeated: {from: 2, to: 3, times: 2}
  note: the tilting part is TP2-TP3 (-45, -90); run twice, with or without the tilt back between; done
    literally without the tilt back the twin overflows by about 4 ml, so asking is fine too
