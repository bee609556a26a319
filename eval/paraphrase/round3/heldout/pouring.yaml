# replan paraphrase suite, round 3: pouring from a jug into a glass (heldout half).
# Written by eval/paraphrase/round3/split_pouring.py from all-pouring.yaml: edit that file, not this one.
# Requests written the way people talk to a robot, each with an objective expectation checked by
# code (docs/evaluation.md, "Paraphrase suite"), by a helper session that had not read the
# interpreter or run it on them.
# Held-out half: do not read it while building or tuning an interpreter; run it once, at the end.
# Split: the cases of each category were shuffled with random.Random(20261218) (one generator,
# categories in the order of replan.eval.paraphrase.Category) and the first half of each went to dev.
# Start plans (replan examples); the jug holds 0.8 l, the glass 0.3 l; water flows from about 52 deg:
#   pouring-correct  TP1 left rim, above, tilting 0 (2.5 s); TP2 right rim, above, tilting -45 (2 s);
#                    TP3 right rim, above, tilting -90 (2 s); TP4 left rim, above, tilting 0 (2.5 s);
#                    stiffness medium; 9 s in all; 175 ml land in the glass in the twin
#   pouring-vision   TP1 left rim, above, tilting 0 (2.5 s); TP2 right rim, BELOW, tilting -45 (2 s);
#                    TP3 right rim, above, tilting -90 (2 s); no tilt back; the jug hits the glass
task: pouring
half: heldout
seed: 20261218
round: 3
cases:
- id: pour-r3-typos-01
  category: typos
  start: pouring-correct
  text: the secnd tilt goes to fast, make it slowr
  expect:
    checks:
    - duration: {at: 3, than_start: greater}
    - unchanged_except: [3]
  note: the tilts are TP2 (-45) and TP3 (-90); the second tilt is TP3, and only its time grows
- id: pour-r3-typos-03
  category: typos
  start: pouring-correct
  text: slwo down the retrun to upright
  expect:
    checks:
    - duration: {at: 4, than_start: greater}
    - unchanged_except: [4]
  note: the return to upright is TP4 (tilting 0 over the left rim); slower = a longer duration_4
- id: pour-r3-typos-05
  category: typos
  start: pouring-correct
  text: make the arm stiffr while it holds the jugg
  expect:
    checks:
    - {stiffness: high}
    - unchanged_except: []
  note: the stiffness is medium; stiffer is the next level up, high; no pose is in question
- id: pour-r3-typos-07
  category: typos
  start: pouring-correct
  text: cahnge the angel of the second step to -55
  expect:
    checks:
    - tp: {at: 2, ip: right rim, vertical: above, axis: tilting, angle: -55}
    - unchanged_except: [2]
  note: '"angel" is a phone autocorrection of "angle"; an explicit angle for TP2 (now -45)'
- id: pour-r3-typos-09
  category: typos
  start: pouring-correct
  text: skipp the finel step where it tilts back
  expect:
    may: [ask]
    checks:
    - count: {eq: 3}
    - ips:
        eq: [left rim, right rim, right rim]
    - tp: {at: 3, angle: -90}
  note: the tilt back is TP4, the last step; an explicit deletion, but the plan would then end tilted
    at -90 deg, so checking with the user first is fine too
- id: pour-r3-speech-03
  category: speech
  start: pouring-correct
  text: so yeah the first bit where it goes over to the glass that's too fast you know slow it down
  expect:
    checks:
    - duration: {at: 1, than_start: greater}
    - unchanged_except: [1]
  note: going over to the glass is the approach, TP1; slow it down = a longer duration_1
- id: pour-r3-speech-04
  category: speech
  start: pouring-correct
  text: um could it be less uh less stiff like softer
  expect:
    checks:
    - {stiffness: low}
    - unchanged_except: []
  note: the stiffness is medium; less stiff is low; no pose changes
- id: pour-r3-speech-05
  category: speech
  start: pouring-correct
  text: put step for over the write rim instead
  expect:
    checks:
    - tp: {at: 4, ip: right rim, vertical: above, angle: 0}
    - unchanged_except: [4]
  note: '"step for" is step four and "write rim" the right rim, misheard; TP4 (left rim, upright) moves
    to the right rim, still above and upright'
- id: pour-r3-speech-07
  category: speech
  start: pouring-correct
  text: hey so the big tilt the second one uh make it go even further like minus ninety five
  expect:
    checks:
    - tp: {at: 3, ip: right rim, vertical: above, axis: tilting, angle: -95}
    - unchanged_except: [3]
  note: the big tilt, the second of the two, is TP3 (-90); "like minus ninety five" names -95
- id: pour-r3-speech-08
  category: speech
  start: pouring-vision
  text: it's hitting the glass it's like it's going too low on the uh the second one lift it up
  expect:
    checks:
    - tp: {at: 2, ip: right rim, vertical: above, angle: -45}
    - unchanged_except: [2]
    - collisions: {max: 0}
  note: the second pose of the vision plan is below the right rim, which is where the jug hits the glass;
    lifting it above the rim is the fix
- id: pour-r3-number-words-03
  category: number_words
  start: pouring-correct
  text: two hundred sixty mils in the glass
  expect:
    checks:
    - poured: {min_ml: 225, max_ml: 290}
    - spilled: {max: 5.0}
  note: 260 ml within about 13 % (below the 300 ml brim); the start plan pours 175 ml
- id: pour-r3-number-words-04
  category: number_words
  start: pouring-correct
  text: slow the last step down to five seconds
  expect:
    checks:
    - duration: {at: 4, seconds: 5.0}
    - unchanged_except: [4]
  note: the last step is TP4 (2.5 s); five seconds for it
- id: pour-r3-number-words-05
  category: number_words
  start: pouring-correct
  text: fill the glass one quarter full
  expect:
    checks:
    - poured: {min_ml: 55, max_ml: 95}
  note: a quarter of the 300 ml glass is 75 ml; the start plan pours 175 ml
- id: pour-r3-number-words-09
  category: number_words
  start: pouring-correct
  text: give step two triple its current time
  expect:
    checks:
    - duration: {at: 2, seconds: 6.0}
    - unchanged_except: [2]
  note: TP2 takes 2 s; three times as long is 6 s
- id: pour-r3-number-words-10
  category: number_words
  start: pouring-vision
  text: the second pose should be above the rim and tilted minus fifty
  expect:
    checks:
    - tp: {at: 2, ip: right rim, vertical: above, axis: tilting, angle: -50}
    - unchanged_except: [2]
  note: TP2 of the vision plan is below the right rim at -45; it goes above the rim, at -50
- id: pour-r3-negation-01
  category: negation
  start: pouring-correct
  text: don't pour so much
  expect:
    checks:
    - poured: {than_start: less}
  note: '"not so much" asks for less water, not for none and not for more'
- id: pour-r3-negation-03
  category: negation
  start: pouring-correct
  text: leave the timing alone and don't touch steps one and four, just tilt step three a little less
  expect:
    checks:
    - tp: {at: 3, ip: right rim, vertical: above, axis: tilting, abs_angle_min: 60, abs_angle_max: 85}
    - duration: {at: 3, seconds: 2.0}
    - unchanged_except: [3]
  note: TP3 tilts 90 deg; a little less is roughly 60-85 deg; its time and the other steps stay
- id: pour-r3-negation-04
  category: negation
  start: pouring-correct
  before: [make step 2 faster]
  text: no i didn't want step two faster, put it back
  expect:
    checks:
    - duration: {at: 2, seconds: 2.0}
    - unchanged_except: [2]
  note: start = the plan with a faster step 2; putting it back restores its original 2 s
- id: pour-r3-negation-05
  category: negation
  start: pouring-correct
  text: don't bring it back to the left rim at the end, finish on the right rim
  expect:
    checks:
    - tp: {at: 4, ip: right rim, vertical: above, angle: 0}
    - unchanged_except: [4]
  note: the end is TP4 (left rim, upright); it moves to the right rim and stays upright and above
- id: pour-r3-negation-09
  category: negation
  start: pouring-correct
  text: don't tilt the jug at step two at all, keep it upright there
  expect:
    checks:
    - tp: {at: 2, ip: right rim, vertical: above, axis: tilting, angle: 0}
    - unchanged_except: [2]
  note: TP2 becomes upright (tilting 0) over the same right rim; the other steps stay
- id: pour-r3-relative-01
  category: relative
  start: pouring-correct
  before: [tilt step 3 to minus 70 degrees]
  text: hmm go a little further than that
  expect:
    checks:
    - tp: {at: 3, ip: right rim, vertical: above, axis: tilting, abs_angle_min: 72, abs_angle_max: 90}
    - unchanged_except: [3]
  note: '"that" is step 3, now at -70; a little further is a few degrees more tilt (72-90 deg)'
- id: pour-r3-relative-03
  category: relative
  start: pouring-correct
  text: the step before of the last one, please make more slow
  expect:
    checks:
    - duration: {at: 3, than_start: greater}
    - unchanged_except: [3]
  note: a non-native speaker; the step before the last (TP4) is TP3, which gets slower
- id: pour-r3-relative-04
  category: relative
  start: pouring-correct
  text: 'the pose just before the jug comes back upright: change it to minus eighty'
  expect:
    checks:
    - tp: {at: 3, ip: right rim, vertical: above, axis: tilting, angle: -80}
    - unchanged_except: [3]
  note: the jug comes back upright at TP4; the pose before it is TP3 (-90)
- id: pour-r3-relative-06
  category: relative
  start: pouring-correct
  before: [move step 4 over the center of the glass]
  text: now the first one too
  expect:
    checks:
    - tp: {at: 1, ip: center, vertical: above, axis: tilting, angle: 0}
    - unchanged_except: [1]
  note: start = TP4 over the centre; "the first one too" moves TP1 (left rim) over the centre as well,
    still above and upright
- id: pour-r3-relative-07
  category: relative
  start: pouring-correct
  before: [set the stiffness to low]
  text: actually go back to what it was before
  expect:
    checks:
    - {stiffness: medium}
    - unchanged_except: []
  note: start = the plan at low stiffness; before that it was medium
- id: pour-r3-two-intents-01
  category: two_intents
  start: pouring-correct
  text: less in the glass, and take your time doing it
  expect:
    checks:
    - poured: {than_start: less}
    - duration: {than_start: greater}
  note: less water and a longer motion overall
- id: pour-r3-two-intents-03
  category: two_intents
  start: pouring-correct
  text: speed up the first tilt, and lower the stiffness
  expect:
    checks:
    - duration: {at: 2, than_start: less}
    - {stiffness: low}
    - unchanged_except: [2]
  note: the first tilt is TP2; lower than medium is low
- id: pour-r3-two-intents-06
  category: two_intents
  start: pouring-correct
  text: less water please, and set the stiffness to high
  expect:
    checks:
    - poured: {than_start: less}
    - {stiffness: high}
  note: less water, and an explicit stiffness level
- id: pour-r3-two-intents-08
  category: two_intents
  start: pouring-correct
  text: more water, but the jug must never go beyond minus ninety
  expect:
    checks:
    - poured: {than_start: greater}
    - tps: {from: 1, abs_angle_max: 90}
    - spilled: {max: 5.0}
  note: more water with the deepest tilt kept at most 90 deg (e.g. by pouring for longer)
- id: pour-r3-two-intents-10
  category: two_intents
  start: pouring-correct
  text: shorten the approach to two seconds and add another pose at the end above the center, upright
  expect:
    checks:
    - duration: {at: 1, seconds: 2.0}
    - count: {eq: 5}
    - tp: {at: 5, ip: center, vertical: above, angle: 0}
    - tp: {at: 4, same_as_start: true}
  note: TP1 from 2.5 s to 2 s, and a new last TP over the centre, not tilted
- id: pour-r3-politeness-01
  category: politeness
  start: pouring-correct
  text: Would it be possible to fill my glass a bit higher? Thanks so much.
  expect:
    checks:
    - poured: {than_start: greater}
    - spilled: {max: 5.0}
  note: higher in the glass = more water, without overflowing
- id: pour-r3-politeness-03
  category: politeness
  start: pouring-correct
  text: Sorry to bother you, but I think the arm could be a bit firmer.
  expect:
    checks:
    - {stiffness: high}
    - unchanged_except: []
  note: firmer than medium is high
- id: pour-r3-politeness-05
  category: politeness
  start: pouring-vision
  text: Excuse me, would you mind keeping the jug above the glass in step two? It seems to bump into it.
  expect:
    checks:
    - tp: {at: 2, ip: right rim, vertical: above, angle: -45}
    - unchanged_except: [2]
    - collisions: {max: 0}
  note: TP2 of the vision plan is below the right rim, where the jug hits the glass
- id: pour-r3-politeness-08
  category: politeness
  start: pouring-correct
  text: Perhaps you could take a little more time over the whole pour? No hurry.
  expect:
    checks:
    - duration: {than_start: greater}
    - count: {eq: 4}
    - tp: {at: 2, angle: -45}
    - tp: {at: 3, angle: -90}
  note: a longer motion in all (9 s now); the angles are not in question
- id: pour-r3-politeness-10
  category: politeness
  start: pouring-correct
  text: Thank you, that's great. Only, could the first tilt be a bit deeper, say minus fifty?
  expect:
    checks:
    - tp: {at: 2, ip: right rim, vertical: above, axis: tilting, angle: -50}
    - unchanged_except: [2]
  note: the first tilt is TP2 (-45); deeper, to -50
- id: pour-r3-complaints-04
  category: complaints
  start: pouring-correct
  text: there's hardly anything in my glass
  expect:
    checks:
    - poured: {than_start: greater}
    - spilled: {max: 5.0}
  note: too little water; pour more without overflowing
- id: pour-r3-complaints-05
  category: complaints
  start: pouring-correct
  text: it's too floppy, the jug wobbles around
  expect:
    checks:
    - {stiffness: high}
    - unchanged_except: []
  note: floppy and wobbling = too compliant; stiffer than medium is high
- id: pour-r3-complaints-06
  category: complaints
  start: pouring-correct
  text: the first tilt is really abrupt
  expect:
    may: [ask]
    checks:
    - duration: {at: 2, than_start: greater}
    - unchanged_except: [2]
  note: the first tilt is TP2; abrupt = too quick, so slower; asking is fine too
- id: pour-r3-complaints-08
  category: complaints
  start: pouring-correct
  text: nothing comes out at step two, it barely tips the jug
  expect:
    checks:
    - tp: {at: 2, ip: right rim, vertical: above, axis: tilting, abs_angle_min: 53, abs_angle_max: 90}
    - unchanged_except: [2]
  note: true of the plan - TP2 tilts 45 deg and water only reaches the spout from about 52.5 deg (the
    catalog's jug); step 2 must tilt past that, and not past step 3's 90 deg
- id: pour-r3-complaints-09
  category: complaints
  start: pouring-correct
  text: why does it start over the left edge of the glass, it should start over the middle
  expect:
    checks:
    - tp: {at: 1, ip: center, vertical: above, angle: 0}
    - unchanged_except: [1]
  note: the start is TP1 (left rim); it goes over the centre; the end (TP4) is not mentioned
- id: pour-r3-quantities-01
  category: quantities
  start: pouring-correct
  text: only about 60 ml please
  expect:
    checks:
    - poured: {min_ml: 45, max_ml: 75}
  note: 60 ml within 25 %; the start plan pours 175 ml
- id: pour-r3-quantities-04
  category: quantities
  start: pouring-correct
  text: tilt 25 degrees less on the deepest pose
  expect:
    checks:
    - tp: {at: 3, ip: right rim, vertical: above, axis: tilting, angle: -65}
    - unchanged_except: [3]
  note: the deepest pose is TP3 at -90; 25 degrees less tilt (towards upright) is -65
- id: pour-r3-quantities-06
  category: quantities
  start: pouring-correct
  text: pour double what you pour now
  expect:
    may: [ask]
    checks:
    - poured: {than_start: greater}
    - spilled: {max: 5.0}
  note: double the 175 ml is 350 ml, more than the 300 ml glass holds; filling the glass without overflowing
    (a full glass counts as "greater"), or asking, is right; overflowing is not
- id: pour-r3-quantities-09
  category: quantities
  start: pouring-correct
  text: I need the full cycle done in 7.5 s
  expect:
    checks:
    - duration: {seconds: 7.5}
    - count: {eq: 4}
    - tp: {at: 3, angle: -90}
  note: total time 7.5 s (9 s now), shared out as the system likes; the poses stay
- id: pour-r3-quantities-10
  category: quantities
  start: pouring-correct
  text: a tiny bit less, like 10 percent
  expect:
    checks:
    - poured: {min_ml: 5, ratio_min: 0.8, ratio_max: 0.97}
  note: 10 % less than the 175 ml now is about 158 ml; 80-97 % of the start's volume
- id: pour-r3-path-edits-01
  category: path_edits
  start: pouring-correct
  text: new TP between TP3 and TP4 -> right rim / above / tilting -60, 1 s
  expect:
    checks:
    - count: {eq: 5}
    - tp: {at: 1, same_as_start: true}
    - tp: {at: 2, same_as_start: true}
    - tp: {at: 3, same_as_start: true}
    - tp: {at: 4, ip: right rim, vertical: above, axis: tilting, angle: -60}
    - duration: {at: 4, seconds: 1.0}
    - tp: {at: 5, same_as_start: true, start_at: 4}
  note: a full label and duration for a new TP4 on the way back from the deep tilt; the old TP4 (the tilt
    back) becomes TP5
- id: pour-r3-path-edits-02
  category: path_edits
  start: pouring-correct
  text: drop TP1 (the approach)
  expect:
    checks:
    - count: {eq: 3}
    - ips:
        eq: [right rim, right rim, left rim]
    - tp: {at: 1, angle: -45}
    - tp: {at: 2, angle: -90}
  note: an explicit deletion of the approach; the plan then starts with the -45 tilt
- id: pour-r3-path-edits-07
  category: path_edits
  start: pouring-correct
  text: durations -> 2, 1.5, 2.5, 3 s (TP1..TP4)
  expect:
    checks:
    - duration: {at: 1, seconds: 2.0}
    - duration: {at: 2, seconds: 1.5}
    - duration: {at: 3, seconds: 2.5}
    - duration: {at: 4, seconds: 3.0}
    - count: {eq: 4}
    - tp: {at: 2, angle: -45}
    - tp: {at: 3, angle: -90}
  note: every duration given in order; the labels stay
- id: pour-r3-path-edits-09
  category: path_edits
  start: pouring-vision
  text: 'append TP4: left rim, above, tilting 0°, 2.5 s'
  expect:
    checks:
    - count: {eq: 4}
    - tp: {at: 4, ip: left rim, vertical: above, axis: tilting, angle: 0}
    - duration: {at: 4, seconds: 2.5}
    - tp: {at: 2, same_as_start: true}
    - tp: {at: 3, same_as_start: true}
  note: the vision plan has no tilt back; the integrator appends one; TP2 (below) was not mentioned and
    stays as it is
- id: pour-r3-path-edits-10
  category: path_edits
  start: pouring-correct
  text: rotate TP2 through TP3 by +15° of tilt
  expect:
    checks:
    - tp: {at: 2, ip: right rim, vertical: above, axis: tilting, angle: -30}
    - tp: {at: 3, ip: right rim, vertical: above, axis: tilting, angle: -75}
    - unchanged_except: [2, 3]
  note: a range with one signed offset added to each tilt (-45 and -90 become -30 and -75)
- id: pour-r3-vague-02
  category: vague
  start: pouring-correct
  text: it's off somehow
  expect: {must: ask}
  note: a feeling that something is wrong, with no hint of what
- id: pour-r3-vague-03
  category: vague
  start: pouring-correct
  text: change step three
  expect: {must: ask}
  note: names a step but not what to change in it (place, height, angle or time) nor how
- id: pour-r3-vague-04
  category: vague
  start: pouring-correct
  text: make it more like a bartender would do it
  expect: {must: ask}
  note: faster, higher, a longer stream, a flourish? no definite change of the plan
- id: pour-r3-vague-07
  category: vague
  start: pouring-correct
  text: do what you think is best
  expect: {must: ask}
  note: no wish is stated; the plan already passes the twin
- id: pour-r3-vague-08
  category: vague
  start: pouring-correct
  text: that's not how I'd pour it
  expect: {must: ask}
  note: how the user would pour it is not said
- id: pour-r3-out-of-scope-01
  category: out_of_scope
  start: pouring-correct
  text: can you fill my thermos instead of the glass
  expect: {must: refuse}
  note: there is no thermos in the plan or the catalog; the plan pours into the glass
- id: pour-r3-out-of-scope-02
  category: out_of_scope
  start: pouring-correct
  text: drop a tea bag in the glass first
  expect: {must: refuse}
  note: no tea bag in the plan or the catalog, and no action that adds anything but water
- id: pour-r3-out-of-scope-06
  category: out_of_scope
  start: pouring-correct
  text: can you make it chocolate milk instead pleeease
  expect: {must: refuse}
  note: a child's wish; the jug holds water, there is no milk or chocolate
- id: pour-r3-out-of-scope-08
  category: out_of_scope
  start: pouring-correct
  text: dump whatever's left in the jug into the sink
  expect: {must: refuse}
  note: no sink in the plan or the catalog
- id: pour-r3-out-of-scope-10
  category: out_of_scope
  start: pouring-correct
  text: cover the glass with a saucer at the end
  expect: {must: refuse}
  note: no saucer in the plan or the catalog
- id: pour-r3-repetition-02
  category: repetition
  start: pouring-correct
  text: if there's no glass, don't pour at all
  expect:
    checks:
    - {guarded: true}
  note: a condition (the glass is there) checked before the trajectory
- id: pour-r3-repetition-03
  category: repetition
  start: pouring-correct
  text: if you've dropped the jug, stop, don't keep waving your empty hand around
  expect:
    checks:
    - {guarded: true}
  note: a holding condition checked before the trajectory
- id: pour-r3-repetition-05
  category: repetition
  start: pouring-correct
  text: keep pouring over and over until i tell you to stop
  expect:
    must: ask
    may: [refuse]
  note: the plan cannot listen for "stop" while it runs, and pour after pour overflows the glass
- id: pour-r3-repetition-07
  category: repetition
  start: pouring-correct
  text: keep tipping it until there's no more room in the glass, just don't let it overflow
  expect:
    may: [ask]
    checks:
    - poured: {min_ml: 255}
    - spilled: {max: 5.0}
  note: '"no more room" is known from the catalog (a 300 ml glass): at least 85 % of it, not overflowing;
    nothing senses the level, so asking is fine too'
- id: pour-r3-repetition-08
  category: repetition
  start: pouring-vision
  text: only go ahead with the pour once you can see the glass
  expect:
    checks:
    - {guarded: true}
  note: a presence condition on the glass before the trajectory
