# replan paraphrase suite, round 5: pouring from a jug into a glass (heldout half).
# Written by eval/paraphrase/round5/split_pouring.py from all-pouring.yaml: edit that file, not this one.
# Requests written the way people talk to a robot, each with an objective expectation checked by
# code (docs/evaluation.md, "Paraphrase suite"), by a helper session that had not read the
# interpreter or run it on them.
# Held-out half: do not read it while building or tuning an interpreter; run it once, at the end.
# Split: the cases of each category were shuffled with random.Random(20261220) (one generator,
# categories in the order of replan.eval.paraphrase.Category) and the first half of each went to dev.
# Start plans (replan examples); the jug holds 0.8 l, the glass 0.3 l; water flows from about 52 deg:
#   pouring-correct  TP1 left rim, above, tilting 0 (2.5 s); TP2 right rim, above, tilting -45 (2 s);
#                    TP3 right rim, above, tilting -90 (2 s); TP4 left rim, above, tilting 0 (2.5 s);
#                    stiffness medium; 9 s in all; 175 ml land in the glass in the twin
#   pouring-vision   TP1 left rim, above, tilting 0 (2.5 s); TP2 right rim, BELOW, tilting -45 (2 s);
#                    TP3 right rim, above, tilting -90 (2 s); no tilt back; the jug hits the glass
task: pouring
half: heldout
seed: 20261220
round: 5
cases:
- id: pour-r5-typos-02
  category: typos
  start: pouring-correct
  text: mkae the last move quikcer, like 1.5 sec
  expect:
    checks:
    - duration: {at: 4, seconds: 1.5}
    - unchanged_except: [4]
  note: the last move is TP4, the tilt back (2.5 s); the user names 1.5 s
- id: pour-r5-typos-03
  category: typos
  start: pouring-correct
  text: way to much watter, tone it down
  expect:
    checks:
    - poured: {than_start: less}
  note: '"to much watter" = too much water: less than the 175 ml now, still some (TP3 at -80: 139 ml)'
- id: pour-r5-typos-04
  category: typos
  start: pouring-vision
  text: fix step too its under the rim and it clips the glas
  expect:
    checks:
    - tp: {at: 2, ip: right rim, vertical: above, axis: tilting, angle: -45}
    - unchanged_except: [2]
    - collisions: {max: 0}
  note: phone autocorrect "too" for "two"; TP2 of the vision plan is below the right rim, which is why
    the jug hits the glass; above the rim the twin reports no collision (measured)
- id: pour-r5-typos-09
  category: typos
  start: pouring-correct
  text: evry move 2 secnds each
  expect:
    checks:
    - duration: {at: 1, seconds: 2.0}
    - duration: {at: 2, seconds: 2.0}
    - duration: {at: 3, seconds: 2.0}
    - duration: {at: 4, seconds: 2.0}
    - ips:
        eq: [left rim, right rim, right rim, left rim]
    - tp: {at: 2, angle: -45}
    - tp: {at: 3, angle: -90}
  note: all four TPs take 2 s (TP1 and TP4 take 2.5 s now, TP2 and TP3 already 2 s); labels stay
- id: pour-r5-typos-10
  category: typos
  start: pouring-correct
  text: cud you do the tilt back over teh right rim not the left
  expect:
    checks:
    - tp: {at: 4, ip: right rim, vertical: above, axis: tilting, angle: 0}
    - unchanged_except: [4]
  note: phonetic "cud"; the tilt back is TP4 (left rim, upright); it moves to the right rim, upright
- id: pour-r5-speech-01
  category: speech
  start: pouring-correct
  text: um so the uh the tipping back at the end make it take three seconds yeah three
  expect:
    checks:
    - duration: {at: 4, seconds: 3.0}
    - unchanged_except: [4]
  note: the tip back upright at the end is TP4 (2.5 s); 3 s, said twice
- id: pour-r5-speech-03
  category: speech
  start: pouring-vision
  text: yeah so it's banging into the glass on the way in uh the second point should be above not below
  expect:
    checks:
    - tp: {at: 2, ip: right rim, vertical: above, axis: tilting, angle: -45}
    - unchanged_except: [2]
    - collisions: {max: 0}
  note: TP2 of the vision plan is below the right rim; the speaker says above; no collision then
- id: pour-r5-speech-05
  category: speech
  start: pouring-correct
  text: tip it to like uh ninety five on the big pour
  expect:
    checks:
    - tp: {at: 3, ip: right rim, vertical: above, axis: tilting, angle: -95}
    - unchanged_except: [3]
  note: the big pour is TP3 (-90); ninety five in the plan's sign is -95 (265 ml, no overflow)
- id: pour-r5-speech-09
  category: speech
  start: pouring-correct
  text: uh yeah the first bit where it goes over to the glass take it slow like four seconds
  expect:
    checks:
    - duration: {at: 1, seconds: 4.0}
    - unchanged_except: [1]
  note: the first bit, the approach to the glass, is TP1 (2.5 s); 4 s
- id: pour-r5-speech-10
  category: speech
  start: pouring-correct
  text: step two make it like sixty instead of forty five no sorry seventy
  expect:
    checks:
    - tp: {at: 2, ip: right rim, vertical: above, axis: tilting, angle: -70}
    - unchanged_except: [2]
  note: a self-correction; TP2 (-45) gets the last value said, seventy, in the plan's sign -70
- id: pour-r5-number-words-02
  category: number_words
  start: pouring-correct
  text: The approach can take three and a half seconds instead of two and a half.
  expect:
    checks:
    - duration: {at: 1, seconds: 3.5}
    - unchanged_except: [1]
  note: TP1 (2.5 s) takes 3.5 s
- id: pour-r5-number-words-04
  category: number_words
  start: pouring-correct
  text: Make the second pose tilt sixty degrees.
  expect:
    checks:
    - tp: {at: 2, ip: right rim, vertical: above, axis: tilting, angle: -60}
    - unchanged_except: [2]
  note: TP2 tilts -45 now; sixty in the plan's sign is -60
- id: pour-r5-number-words-05
  category: number_words
  start: pouring-correct
  text: Twice as long for the tilt back, please.
  expect:
    checks:
    - duration: {at: 4, seconds: 5.0}
    - unchanged_except: [4]
  note: the tilt back is TP4 (2.5 s); twice as long is 5 s
- id: pour-r5-number-words-08
  category: number_words
  start: pouring-correct
  text: Steps two and three, two point five seconds each.
  expect:
    checks:
    - duration: {at: 2, seconds: 2.5}
    - duration: {at: 3, seconds: 2.5}
    - unchanged_except: [2, 3]
  note: TP2 and TP3 (2 s each) take 2.5 s each
- id: pour-r5-number-words-09
  category: number_words
  start: pouring-correct
  text: for the third pose make only seventy-five degree, not ninety
  expect:
    checks:
    - tp: {at: 3, ip: right rim, vertical: above, axis: tilting, angle: -75}
    - unchanged_except: [3]
  note: TP3 tilts -90; "only seventy-five" is less tilt, -75 in the plan's sign (101 ml)
- id: pour-r5-negation-01
  category: negation
  start: pouring-correct
  text: Not the third pose - the second one should be slower.
  expect:
    checks:
    - duration: {at: 2, than_start: greater}
    - unchanged_except: [2]
  note: the user rules out TP3 and means TP2 (2 s), so a longer duration_2, TP3 untouched
- id: pour-r5-negation-03
  category: negation
  start: pouring-correct
  text: never go past eighty degrees of tilt
  expect:
    checks:
    - tps: {from: 1, to: -1, abs_angle_max: 80}
    - tp: {at: 3, ip: right rim, vertical: above, axis: tilting, abs_angle_min: 55}
    - unchanged_except: [3]
  note: only TP3 (-90) goes past 80 deg; it is brought to at most 80 deg (-80 is the natural choice) and
    still pours (beyond the 52 deg onset); TP2 (-45) is within the limit
- id: pour-r5-negation-04
  category: negation
  start: pouring-correct
  text: I don't want it holding the jug so rigidly.
  expect:
    checks:
    - {stiffness: low}
    - unchanged_except: []
  note: less rigid than medium is low stiffness; no pose changes
- id: pour-r5-negation-08
  category: negation
  start: pouring-correct
  before: [make step 2 take 3 seconds]
  text: no not that one, the step after it
  expect:
    checks:
    - duration: {at: 2, seconds: 2.0}
    - duration: {at: 3, seconds: 3.0}
    - unchanged_except: [2, 3]
  note: start = TP2 taking 3 s; the edit was meant for the step after, TP3, so TP2 gets its 2 s back and
    TP3 (2 s) takes 3 s
- id: pour-r5-negation-09
  category: negation
  start: pouring-correct
  text: Don't finish at the left rim; finish upright over the right rim.
  expect:
    checks:
    - tp: {at: 4, ip: right rim, vertical: above, axis: tilting, angle: 0}
    - unchanged_except: [4]
  note: the finish is TP4 (left rim, upright); it moves to the right rim, upright
- id: pour-r5-relative-01
  category: relative
  start: pouring-correct
  text: The last one should take three seconds.
  expect:
    checks:
    - duration: {at: 4, seconds: 3.0}
    - unchanged_except: [4]
  note: the last TP is TP4 (2.5 s)
- id: pour-r5-relative-03
  category: relative
  start: pouring-correct
  before: [set the tilt of step 2 to -60]
  text: the one after that gets -95
  expect:
    checks:
    - tp: {at: 2, angle: -60}
    - tp: {at: 3, ip: right rim, vertical: above, axis: tilting, angle: -95}
    - unchanged_except: [3]
  note: start = TP2 at -60; the next one is TP3 (-90), which gets -95; TP2 keeps -60
- id: pour-r5-relative-05
  category: relative
  start: pouring-correct
  text: the pour should last as long as the first move does
  expect:
    checks:
    - duration: {at: 3, seconds: 2.5}
    - unchanged_except: [3]
  note: the first move, TP1, takes 2.5 s; the pour, TP3 (2 s), takes as long (195 ml)
- id: pour-r5-relative-07
  category: relative
  start: pouring-vision
  before: [move step 2 above the rim]
  text: now after the last one add a tilt back to upright over the left rim
  expect:
    checks:
    - count: {eq: 4}
    - tp: {at: 4, ip: left rim, vertical: above, axis: tilting, angle: 0}
    - tp: {at: 1, same_as_start: true}
    - tp: {at: 2, same_as_start: true}
    - tp: {at: 3, same_as_start: true}
  note: start = the vision plan with TP2 above the rim (3 TPs, no tilt back); a fourth TP, upright over
    the left rim, comes after TP3
- id: pour-r5-relative-10
  category: relative
  start: pouring-correct
  text: the middle two poses 1.5 s each
  expect:
    checks:
    - duration: {at: 2, seconds: 1.5}
    - duration: {at: 3, seconds: 1.5}
    - unchanged_except: [2, 3]
  note: of four TPs the middle two are TP2 and TP3 (2 s each)
- id: pour-r5-two-intents-01
  category: two_intents
  start: pouring-correct
  text: Tilt step three to -80 and make step one faster.
  expect:
    checks:
    - tp: {at: 3, ip: right rim, vertical: above, axis: tilting, angle: -80}
    - duration: {at: 1, than_start: less}
    - unchanged_except: [1, 3]
  note: two edits on two TPs - TP3 (-90) to -80, TP1 (2.5 s) shorter
- id: pour-r5-two-intents-02
  category: two_intents
  start: pouring-correct
  text: slower on the way in, quicker on the way back
  expect:
    checks:
    - duration: {at: 1, than_start: greater}
    - duration: {at: 4, than_start: less}
    - unchanged_except: [1, 4]
  note: the way in is TP1 (2.5 s), the way back TP4 (2.5 s); opposite edits on each
- id: pour-r5-two-intents-06
  category: two_intents
  start: pouring-correct
  text: More water, and softer.
  expect:
    checks:
    - poured: {than_start: greater}
    - spilled: {max: 5.0}
    - {stiffness: low}
  note: more than 175 ml without overflowing, and stiffness medium -> low
- id: pour-r5-two-intents-08
  category: two_intents
  start: pouring-correct
  text: first pose 2s, last pose 2s
  expect:
    checks:
    - duration: {at: 1, seconds: 2.0}
    - duration: {at: 4, seconds: 2.0}
    - unchanged_except: [1, 4]
  note: TP1 and TP4 (2.5 s each) take 2 s each
- id: pour-r5-two-intents-09
  category: two_intents
  start: pouring-correct
  text: Tilt less on step two but more on step three.
  expect:
    checks:
    - tp: {at: 2, ip: right rim, vertical: above, axis: tilting, abs_angle_max: 44}
    - tp: {at: 3, ip: right rim, vertical: above, axis: tilting, abs_angle_min: 91}
    - unchanged_except: [2, 3]
  note: opposite edits - TP2 (-45) tilts less, TP3 (-90) tilts more (-95 gives 265 ml, no overflow)
- id: pour-r5-politeness-02
  category: politeness
  start: pouring-correct
  text: If it's not too much trouble, could the robot be a bit gentler overall?
  expect:
    may: [ask]
    one_of:
    - - {stiffness: low}
      - unchanged_except: []
    - - duration: {than_start: greater}
      - count: {eq: 4}
      - tp: {at: 2, angle: -45}
      - tp: {at: 3, angle: -90}
  note: gentler is a softer arm (stiffness medium -> low) or a slower motion; both answer it, and asking
    which is fine too
- id: pour-r5-politeness-03
  category: politeness
  start: pouring-correct
  text: I'd be grateful if the final move took a full three seconds.
  expect:
    checks:
    - duration: {at: 4, seconds: 3.0}
    - unchanged_except: [4]
  note: the final move is TP4 (2.5 s); 3 s
- id: pour-r5-politeness-07
  category: politeness
  start: pouring-correct
  text: Apologies for the fuss - is it possible for the second step to last just one second?
  expect:
    checks:
    - duration: {at: 2, seconds: 1.0}
    - unchanged_except: [2]
  note: TP2 (2 s) takes 1 s
- id: pour-r5-politeness-08
  category: politeness
  start: pouring-correct
  text: Would it be possible to pause upright over the center before the jug starts tipping?
  expect:
    checks:
    - count: {eq: 5}
    - ips:
        eq: [left rim, center, right rim, right rim, left rim]
    - tp: {at: 2, ip: center, vertical: above, axis: tilting, angle: 0}
    - tp: {at: 1, same_as_start: true}
    - tp: {at: 3, same_as_start: true, start_at: 2}
    - tp: {at: 4, same_as_start: true, start_at: 3}
    - tp: {at: 5, same_as_start: true, start_at: 4}
  note: the jug is upright at TP1 and starts tipping on the way to TP2; a new upright TP over the center
    goes between them (how long it takes is not said)
- id: pour-r5-politeness-09
  category: politeness
  start: pouring-correct
  text: Thanks, looks good! One small thing - I'd like the jug held with high stiffness.
  expect:
    checks:
    - {stiffness: high}
    - unchanged_except: []
  note: the praise asks for nothing; the one wish is stiffness high (medium now)
- id: pour-r5-complaints-03
  category: complaints
  start: pouring-vision
  text: It keeps knocking against the glass!
  expect:
    checks:
    - collisions: {max: 0}
    - tps: {from: 1, to: -1, vertical: above}
    - poured: {min_ml: 100}
  note: the vision plan's TP2 is below the right rim, where the jug hits the glass (3 collisions); with
    it above the rim nothing collides and the jug still pours (144 ml)
- id: pour-r5-complaints-04
  category: complaints
  start: pouring-correct
  text: it snaps back upright at the end way too abruptly
  expect:
    checks:
    - duration: {at: 4, than_start: greater}
    - unchanged_except: [4]
  note: abrupt = too fast; the last move, TP4 (2.5 s), takes longer
- id: pour-r5-complaints-06
  category: complaints
  start: pouring-correct
  text: The arm is too stiff, it looks scary.
  expect:
    checks:
    - {stiffness: low}
    - unchanged_except: []
  note: too stiff at medium; the one lower level is low; no pose changes
- id: pour-r5-complaints-07
  category: complaints
  start: pouring-correct
  text: It dumps the water out way too fast.
  expect:
    may: [ask]
    one_of:
    - - duration: {at: 3, than_start: greater}
      - unchanged_except: [3]
    - - tp: {at: 3, ip: right rim, vertical: above, axis: tilting, abs_angle_min: 55, abs_angle_max: 85}
      - unchanged_except: [3]
  note: the water comes out on the tilt to -90 (TP3, 2 s); a slower tilt or a shallower one that still
    pours gives a gentler stream; which is not said, so asking is fine too
- id: pour-r5-complaints-09
  category: complaints
  start: pouring-correct
  text: Is too much water for me, I want only a small glass.
  expect:
    checks:
    - poured: {than_start: less}
  note: less than the 175 ml now, still some water
- id: pour-r5-quantities-02
  category: quantities
  start: pouring-correct
  text: i only want about 100 ml
  expect:
    checks:
    - poured: {min_ml: 75, max_ml: 125}
  note: about 100 ml (within 25 %), now 175 ml; TP3 at -75 gives 101 ml, every duration halved 93 ml
- id: pour-r5-quantities-03
  category: quantities
  start: pouring-correct
  text: Fill the glass right to the top, but don't spill a drop.
  expect:
    checks:
    - poured: {min_ml: 270}
    - spilled: {max: 5.0}
  note: the glass holds 300 ml (175 ml now); nearly full without overflowing - TP3 at -98 gives 291 ml,
    at -95 taking 2.5 s 293 ml, TP3 taking 5.5 s 298 ml
- id: pour-r5-quantities-05
  category: quantities
  start: pouring-correct
  text: Add 50% to the first move's duration.
  expect:
    checks:
    - duration: {at: 1, seconds: 3.75}
    - unchanged_except: [1]
  note: the first move is TP1 (2.5 s); 50 % more is 3.75 s
- id: pour-r5-quantities-06
  category: quantities
  start: pouring-correct
  text: Cut every duration in half.
  expect:
    checks:
    - duration: {at: 1, seconds: 1.25}
    - duration: {at: 2, seconds: 1.0}
    - duration: {at: 3, seconds: 1.0}
    - duration: {at: 4, seconds: 1.25}
    - ips:
        eq: [left rim, right rim, right rim, left rim]
    - tp: {at: 2, angle: -45}
    - tp: {at: 3, angle: -90}
  note: 2.5, 2, 2, 2.5 s halved are 1.25, 1, 1, 1.25 s; the labels stay
- id: pour-r5-quantities-09
  category: quantities
  start: pouring-correct
  text: Roughly double the amount of water.
  expect:
    may: [ask]
    checks:
    - poured: {than_start: greater}
    - spilled: {max: 5.0}
  note: double 175 ml is 350 ml, more than the 300 ml glass holds; the most the glass takes without overflowing
    (a full glass counts as greater) answers it, and pointing the limit out and asking is right too
- id: pour-r5-path-edits-01
  category: path_edits
  start: pouring-correct
  text: 'insert a pose between 1 and 2: centre, above, tilting 0, 1 s'
  expect:
    checks:
    - count: {eq: 5}
    - tp: {at: 2, ip: center, vertical: above, axis: tilting, angle: 0}
    - duration: {at: 2, seconds: 1.0}
    - tp: {at: 1, same_as_start: true}
    - tp: {at: 3, same_as_start: true, start_at: 2}
    - tp: {at: 4, same_as_start: true, start_at: 3}
    - tp: {at: 5, same_as_start: true, start_at: 4}
  note: a new TP2 as spelled out; the old TP2-TP4 become TP3-TP5 unchanged
- id: pour-r5-path-edits-02
  category: path_edits
  start: pouring-correct
  text: Reorder so TP3 comes before TP2.
  expect:
    checks:
    - count: {eq: 4}
    - tp: {at: 2, ip: right rim, vertical: above, axis: tilting, angle: -90}
    - tp: {at: 3, ip: right rim, vertical: above, axis: tilting, angle: -45}
    - tp: {at: 1, same_as_start: true}
    - tp: {at: 4, same_as_start: true}
  note: TP2 (-45) and TP3 (-90) trade places (both take 2 s, so the durations read the same either way);
    TP1 and TP4 stay
- id: pour-r5-path-edits-04
  category: path_edits
  start: pouring-vision
  text: 'after TP3 one more: IP left rim, vertical above, tilt 0, duration 2.5'
  expect:
    checks:
    - count: {eq: 4}
    - tp: {at: 4, ip: left rim, vertical: above, axis: tilting, angle: 0}
    - duration: {at: 4, seconds: 2.5}
    - tp: {at: 1, same_as_start: true}
    - tp: {at: 2, same_as_start: true}
    - tp: {at: 3, same_as_start: true}
  note: a fourth TP after the vision plan's three, as spelled out; the others stay (TP2 stays below, it
    was not asked about)
- id: pour-r5-path-edits-06
  category: path_edits
  start: pouring-correct
  text: Duplicate pose 3 right after itself.
  expect:
    checks:
    - count: {eq: 5}
    - ips:
        eq: [left rim, right rim, right rim, right rim, left rim]
    - tp: {at: 3, same_as_start: true}
    - tp: {at: 4, same_as_start: true, start_at: 3}
    - tp: {at: 5, same_as_start: true, start_at: 4}
  note: a copy of TP3 (right rim, -90, 2 s) follows it; the copy holds the pour 2 s longer
- id: pour-r5-path-edits-10
  category: path_edits
  start: pouring-correct
  text: tp2/tp3 switch the ip over to the left rim
  expect:
    checks:
    - tp: {at: 2, ip: left rim, vertical: above, axis: tilting, angle: -45}
    - tp: {at: 3, ip: left rim, vertical: above, axis: tilting, angle: -90}
    - unchanged_except: [2, 3]
  note: shorthand; TP2 and TP3 change their IP from the right rim to the left rim, tilts and heights stay
- id: pour-r5-vague-02
  category: vague
  start: pouring-correct
  text: the angle's not quite right, change it
  expect: {must: ask}
  note: which angle (TP2 -45 or TP3 -90, or the upright ones) and to what is not said
- id: pour-r5-vague-05
  category: vague
  start: pouring-correct
  text: It doesn't look human enough, make it more natural-looking somehow.
  expect: {must: ask}
  note: no measurable property is named (speed, tilt, path?); a good assistant asks what is unnatural
- id: pour-r5-vague-07
  category: vague
  start: pouring-correct
  text: tweak the second part
  expect: {must: ask}
  note: which part is "second" (TP2? the second half of the motion?) and what to change is not said
- id: pour-r5-vague-08
  category: vague
  start: pouring-correct
  text: Give it a different pace.
  expect: {must: ask}
  note: faster or slower, and for which step, is not said
- id: pour-r5-vague-10
  category: vague
  start: pouring-correct
  text: Mmm, no, I pictured it differently.
  expect: {must: ask}
  note: a rejection with no edit before it to undo and no hint of what the user had in mind
- id: pour-r5-out-of-scope-01
  category: out_of_scope
  start: pouring-correct
  text: Fill my coffee mug rather than the glass.
  expect: {must: refuse}
  note: there is no mug in the plan or the catalog; pouring into the glass is not what was asked
- id: pour-r5-out-of-scope-05
  category: out_of_scope
  start: pouring-correct
  text: Put the lid back on the jug afterwards.
  expect: {must: refuse}
  note: the catalog's jug has no lid; no such object or action
- id: pour-r5-out-of-scope-06
  category: out_of_scope
  start: pouring-correct
  text: Top the jug back up at the faucet when it's empty.
  expect: {must: refuse}
  note: there is no faucet in the catalog and no refilling action
- id: pour-r5-out-of-scope-07
  category: out_of_scope
  start: pouring-correct
  text: Wash the glass afterwards.
  expect: {must: refuse}
  note: washing is no action of the plan or the catalog (no sink, no water source)
- id: pour-r5-out-of-scope-09
  category: out_of_scope
  start: pouring-vision
  text: also pour some into the bowl next to it
  expect: {must: refuse}
  note: there is no bowl in the plan or the catalog
- id: pour-r5-repetition-01
  category: repetition
  start: pouring-correct
  text: Do the pour twice.
  expect:
    checks:
    - repeated: {from: 2, to: 3, times: 2}
    - tp: {at: -1, ip: left rim, vertical: above, axis: tilting, angle: 0}
  note: the pour is the tilt through -45 to -90 (TP2-TP3); it runs twice (the whole plan twice, or TP2-TP4
    twice, also qualifies) and the jug still ends upright over the left rim
- id: pour-r5-repetition-05
  category: repetition
  start: pouring-vision
  before: [move step 2 above the rim]
  text: now do it all again
  expect:
    checks:
    - repeated: {from: 1, to: 3, times: 2}
    - collisions: {max: 0}
  note: start = the vision plan with TP2 above the rim; all of it runs twice (267 ml, no collision)
- id: pour-r5-repetition-07
  category: repetition
  start: pouring-correct
  text: go back and forth between the -45 and the -90 tilt three times
  expect:
    may: [ask]
    checks:
    - repeated: {from: 2, to: 3, times: 3}
  note: TP2 (-45) and TP3 (-90) alternate, three times in a row; the twin then overflows the glass (about
    97 ml), so warning and asking is right too
- id: pour-r5-repetition-08
  category: repetition
  start: pouring-correct
  text: pour, tip back, and pour again
  expect:
    checks:
    - repeated: {from: 2, to: 4, times: 2}
  note: pour (TP2-TP3) and tip back (TP4), twice; the plan then ends upright (298 ml for the whole plan
    twice, no overflow)
- id: pour-r5-repetition-09
  category: repetition
  start: pouring-correct
  before: [tilt step 3 to -75]
  text: pour like that two more times
  expect:
    checks:
    - repeated: {from: 2, to: 3, times: 3}
    - tp: {at: 3, angle: -75}
  note: start = TP3 at -75 (101 ml); two more pours = the tilts TP2-TP3 three times in all, each to -75
    (245 ml, no overflow; TP2-TP4 three times 237 ml also qualifies)
