# replan paraphrase suite, round 6: pouring from a jug into a glass (heldout half).
# Written by eval/paraphrase/round6/split_pouring.py from all-pouring.yaml: edit that file, not this one.
# Requests written the way people talk to a robot, each with an objective expectation checked by
# code (docs/evaluation.md, "Paraphrase suite"), by a helper session that had not read the
# interpreter or run it on them.
# Held-out half: do not read it while building or tuning an interpreter; run it once, at the end.
# Split: the cases of each category were shuffled with random.Random(20261221) (one generator,
# categories in the order of replan.eval.paraphrase.Category) and the first half of each went to dev.
# Start plans (replan examples); the jug holds 0.8 l, the glass 0.3 l; water flows from about 52 deg:
#   pouring-correct  TP1 left rim, above, tilting 0 (2.5 s); TP2 right rim, above, tilting -45 (2 s);
#                    TP3 right rim, above, tilting -90 (2 s); TP4 left rim, above, tilting 0 (2.5 s);
#                    stiffness medium; 9 s in all; 175 ml land in the glass in the twin
#   pouring-vision   TP1 left rim, above, tilting 0 (2.5 s); TP2 right rim, BELOW, tilting -45 (2 s);
#                    TP3 right rim, above, tilting -90 (2 s); no tilt back; the jug hits the glass
task: pouring
half: heldout
seed: 20261221
round: 6
cases:
- id: pour-r6-typos-01
  category: typos
  start: pouring-correct
  text: can yuo tilt step 3 to -95 insted of -90
  expect:
    checks:
    - tp: {at: 3, ip: right rim, vertical: above, axis: tilting, angle: -95}
    - unchanged_except: [3]
  note: swapped and dropped letters; an explicit new angle for TP3 (-90 now), nothing else changes
- id: pour-r6-typos-02
  category: typos
  start: pouring-correct
  text: softer arm pls, stiffnes on lwo
  expect:
    checks:
    - {stiffness: low}
    - unchanged_except: []
  note: doubled s, swapped letters; an explicit stiffness level (medium now), no pose changes
- id: pour-r6-typos-05
  category: typos
  start: pouring-vision
  text: step 2 is bellow the rim, put it abvoe
  expect:
    checks:
    - tp: {at: 2, ip: right rim, vertical: above, axis: tilting, angle: -45}
    - unchanged_except: [2]
    - collisions: {max: 0}
  note: TP2 of the vision plan is below the right rim (why the jug hits the glass); above it, no collision;
    its rim and tilt stay
- id: pour-r6-typos-08
  category: typos
  start: pouring-correct
  text: make evrything a bit fastr pls
  expect:
    checks:
    - count: {eq: 4}
    - ips:
        eq: [left rim, right rim, right rim, left rim]
    - tp: {at: 2, angle: -45}
    - tp: {at: 3, angle: -90}
    - duration: {at: 1, than_start: less}
    - duration: {at: 2, than_start: less}
    - duration: {at: 3, than_start: less}
    - duration: {at: 4, than_start: less}
  note: '"everything faster": every one of the four moves takes less time; the poses stay'
- id: pour-r6-typos-10
  category: typos
  start: pouring-correct
  text: the pour at step3 needs to lsat 3 seconds
  expect:
    checks:
    - duration: {at: 3, seconds: 3.0}
    - unchanged_except: [3]
  note: missing space ("step3"), swapped letters; TP3 (2 s) takes 3 s
- id: pour-r6-speech-01
  category: speech
  start: pouring-correct
  text: uh so can you like make the jug go all the way to um minus a hundred on the third one
  expect:
    checks:
    - tp: {at: 3, ip: right rim, vertical: above, axis: tilting, angle: -100}
    - unchanged_except: [3]
    may: [ask]
  note: the third TP (-90) tilts to -100, an explicit figure; nothing else changes; at -100 the glass
    runs over a little in the twin (about 8 ml), so asking first is fine too
- id: pour-r6-speech-04
  category: speech
  start: pouring-correct
  text: can you um pour a bit more like you know the glass still looks kinda empty
  expect:
    checks:
    - poured: {than_start: greater}
    - spilled: {max: 5.0}
  note: a wish for more water (175 ml now), without overflowing the 300 ml glass
- id: pour-r6-speech-05
  category: speech
  start: pouring-correct
  text: the last step uh put it over the right rib i mean right rim instead of the left
  expect:
    checks:
    - tp: {at: 4, ip: right rim, vertical: above, axis: tilting, angle: 0}
    - unchanged_except: [4]
  note: a slip corrected by the speaker ("rib" -> "rim"); TP4 (left rim, upright) moves to the right rim,
    still upright
- id: pour-r6-speech-09
  category: speech
  start: pouring-correct
  text: and then at the end add one more step where it goes back over the middle of the glass standing
    upright
  expect:
    checks:
    - count: {eq: 5}
    - tp: {at: 5, ip: center, vertical: above, axis: tilting, angle: 0}
    - tp: {at: 1, same_as_start: true}
    - tp: {at: 2, same_as_start: true}
    - tp: {at: 3, same_as_start: true}
    - tp: {at: 4, same_as_start: true}
  note: a new fifth TP after TP4, over the center ("the middle of the glass"), upright (tilt 0)
- id: pour-r6-speech-10
  category: speech
  start: pouring-correct
  text: like slow the whole thing down so it all takes twice as long you know
  expect:
    checks:
    - duration: {seconds: 18.0}
    - count: {eq: 4}
    - ips:
        eq: [left rim, right rim, right rim, left rim]
    - tp: {at: 2, angle: -45}
    - tp: {at: 3, angle: -90}
  note: the plan takes 9 s in all; twice as long is 18 s, the poses stay
- id: pour-r6-number-words-01
  category: number_words
  start: pouring-correct
  text: Set step three's tilt to minus ninety-five.
  expect:
    checks:
    - tp: {at: 3, ip: right rim, vertical: above, axis: tilting, angle: -95}
    - unchanged_except: [3]
  note: TP3 (-90) tilts to -95
- id: pour-r6-number-words-03
  category: number_words
  start: pouring-correct
  text: 'Step four: one second.'
  expect:
    checks:
    - duration: {at: 4, seconds: 1.0}
    - unchanged_except: [4]
  note: 'ellipsis: a step and a time only; TP4 (2.5 s) takes 1 s'
- id: pour-r6-number-words-05
  category: number_words
  start: pouring-correct
  text: Hold the full tilt for two seconds longer.
  expect:
    one_of:
    - - duration: {at: 3, seconds: 4.0}
      - unchanged_except: [3]
    - - count: {eq: 5}
      - tp: {at: 3, same_as_start: true}
      - tp: {at: 4, ip: right rim, vertical: above, axis: tilting, angle: -90}
      - duration: {at: 4, seconds: 2.0}
      - tp: {at: 5, same_as_start: true, start_at: 4}
  note: the full tilt is TP3 (-90, 2 s); either it takes 2 s longer (4 s) or a 2 s pose that holds -90
    over the right rim follows it
- id: pour-r6-number-words-06
  category: number_words
  start: pouring-correct
  text: Give the tilt back to upright four and a half seconds.
  expect:
    checks:
    - duration: {at: 4, seconds: 4.5}
    - unchanged_except: [4]
  note: the tilt back to upright is TP4 (2.5 s); it takes 4.5 s
- id: pour-r6-number-words-09
  category: number_words
  start: pouring-correct
  text: In step three please tilting the jug only eighty-five degree.
  expect:
    checks:
    - tp: {at: 3, ip: right rim, vertical: above, axis: tilting, angle: -85}
    - unchanged_except: [3]
  note: non-native grammar; TP3 tips 90 deg (-90); "only eighty-five" makes it -85, the same direction
- id: pour-r6-negation-03
  category: negation
  start: pouring-correct
  text: At the end, don't bring it back to the left rim, straighten it up over the right rim instead.
  expect:
    checks:
    - tp: {at: 4, ip: right rim, vertical: above, axis: tilting, angle: 0}
    - unchanged_except: [4]
  note: the end is TP4 (left rim, upright); it stays upright but over the right rim
- id: pour-r6-negation-04
  category: negation
  start: pouring-vision
  text: The jug must never go below the rim.
  expect:
    checks:
    - count: {eq: 3}
    - tps: {from: 1, to: -1, vertical: above}
    - ips:
        eq: [left rim, right rim, right rim]
    - tp: {at: 2, angle: -45}
    - tp: {at: 3, same_as_start: true}
    - collisions: {max: 0}
  note: only TP2 of the vision plan is below (the right rim); above it, the jug no longer hits the glass
- id: pour-r6-negation-05
  category: negation
  start: pouring-correct
  text: Don't change anything except making step 2 quicker, 1.5 s.
  expect:
    checks:
    - duration: {at: 2, seconds: 1.5}
    - unchanged_except: [2]
  note: TP2 (2 s) takes 1.5 s; every other TP stays as it is
- id: pour-r6-negation-06
  category: negation
  start: pouring-correct
  text: The pour isn't long enough. Don't make it tilt any further though, just give it more time.
  expect:
    checks:
    - tps: {from: 1, to: -1, abs_angle_max: 90}
    - tp: {at: 2, angle: -45}
    - tp: {at: 3, angle: -90}
    one_of:
    - - duration: {at: 3, than_start: greater}
      - unchanged_except: [3]
    - - count: {eq: 5}
      - ips:
          eq: [left rim, right rim, right rim, right rim, left rim]
      - tp: {at: 4, angle: -90}
  note: 'a longer pour by time, not by tilt: no TP beyond the -90 it has; the pour (TP3, 2 s) takes longer,
    or a pose holding -90 follows it'
- id: pour-r6-negation-09
  category: negation
  start: pouring-correct
  text: I don't want step one at the left rim; start it over the centre.
  expect:
    checks:
    - tp: {at: 1, ip: center, vertical: above, axis: tilting, angle: 0}
    - unchanged_except: [1]
  note: TP1 (left rim, upright) moves over the center, still upright and above
- id: pour-r6-relative-02
  category: relative
  start: pouring-correct
  text: Tilt the second-last pose to -95.
  expect:
    checks:
    - tp: {at: 3, ip: right rim, vertical: above, axis: tilting, angle: -95}
    - unchanged_except: [3]
  note: the one before the last (TP4) is TP3 (-90)
- id: pour-r6-relative-03
  category: relative
  start: pouring-correct
  text: the pose that comes after the first one, shift it over the centre
  expect:
    checks:
    - tp: {at: 2, ip: center, vertical: above, axis: tilting, angle: -45}
    - unchanged_except: [2]
  note: the step after TP1 is TP2 (right rim, -45); it moves over the center, tilt kept
- id: pour-r6-relative-05
  category: relative
  start: pouring-correct
  before: [set step 1 to take 3 seconds]
  text: and do the final one like that too
  expect:
    checks:
    - duration: {at: 4, seconds: 3.0}
    - duration: {at: 1, seconds: 3.0}
    - unchanged_except: [4]
  note: 'ellipsis: "same" = take 3 seconds, now for TP4 (2.5 s); TP1 keeps its 3 s'
- id: pour-r6-relative-06
  category: relative
  start: pouring-vision
  text: the second-to-last point is under the rim, raise it
  expect:
    checks:
    - tp: {at: 2, ip: right rim, vertical: above, axis: tilting, angle: -45}
    - unchanged_except: [2]
  note: the vision plan has three TPs; the second-to-last is TP2, the one below the right rim
- id: pour-r6-relative-08
  category: relative
  start: pouring-correct
  before: ['append a step over the center, upright, 2 seconds']
  text: make that one quicker, one second
  expect:
    checks:
    - count: {eq: 5}
    - tp: {at: 5, ip: center, vertical: above, axis: tilting, angle: 0}
    - duration: {at: 5, seconds: 1.0}
    - unchanged_except: [5]
  note: '"that one" is the step just added (TP5, over the center, 2 s): it takes 1 s'
- id: pour-r6-two-intents-02
  category: two_intents
  start: pouring-correct
  text: make it softer, low stiffness, and let the tilt back take 2 s
  expect:
    checks:
    - {stiffness: low}
    - duration: {at: 4, seconds: 2.0}
    - unchanged_except: [4]
  note: stiffness medium -> low, and TP4 (2.5 s) takes 2 s
- id: pour-r6-two-intents-03
  category: two_intents
  start: pouring-correct
  text: Step 2 over the centre please, and step 3 slower, 3 s.
  expect:
    checks:
    - tp: {at: 2, ip: center, vertical: above, axis: tilting, angle: -45}
    - duration: {at: 3, seconds: 3.0}
    - tp: {at: 3, ip: right rim, angle: -90}
    - unchanged_except: [2, 3]
  note: TP2 moves over the center (tilt kept); TP3 stays where it is and takes 3 s instead of 2
- id: pour-r6-two-intents-04
  category: two_intents
  start: pouring-vision
  text: Lift step 2 above the rim, and at the end add a tilt back to upright over the left rim.
  expect:
    checks:
    - count: {eq: 4}
    - tp: {at: 2, ip: right rim, vertical: above, axis: tilting, angle: -45}
    - tp: {at: 4, ip: left rim, vertical: above, axis: tilting, angle: 0}
    - tp: {at: 1, same_as_start: true}
    - tp: {at: 3, same_as_start: true}
    - collisions: {max: 0}
  note: the vision plan's TP2 is below the right rim (the collision) and it ends tilted at -90; TP2 goes
    above and a fourth TP tilts back to 0 over the left rim
- id: pour-r6-two-intents-07
  category: two_intents
  start: pouring-correct
  text: First move faster, last move slower.
  expect:
    checks:
    - duration: {at: 1, than_start: less}
    - duration: {at: 4, than_start: greater}
    - unchanged_except: [1, 4]
  note: opposite changes to two steps; TP1 (2.5 s) shorter, TP4 (2.5 s) longer
- id: pour-r6-two-intents-09
  category: two_intents
  start: pouring-correct
  text: Take step 4 off and let the big tilt last 3 seconds.
  expect:
    checks:
    - count: {eq: 3}
    - ips:
        eq: [left rim, right rim, right rim]
    - tp: {at: 3, ip: right rim, vertical: above, axis: tilting, angle: -90}
    - duration: {at: 3, seconds: 3.0}
    - tp: {at: 1, same_as_start: true}
    - tp: {at: 2, same_as_start: true}
  note: TP4 goes; the big tilt, TP3 (-90, 2 s), takes 3 s
- id: pour-r6-politeness-03
  category: politeness
  start: pouring-correct
  text: If it's not too much trouble, I'd like the approach at the start to take 3 seconds.
  expect:
    checks:
    - duration: {at: 1, seconds: 3.0}
    - unchanged_except: [1]
  note: the approach at the start is TP1 (2.5 s)
- id: pour-r6-politeness-04
  category: politeness
  start: pouring-correct
  text: I was wondering whether you could pour me slightly less.
  expect:
    checks:
    - poured: {than_start: less}
  note: less than 175 ml, still some water
- id: pour-r6-politeness-05
  category: politeness
  start: pouring-correct
  text: When you're done pouring, please set the jug upright over the centre rather than the left rim.
  expect:
    checks:
    - tp: {at: 4, ip: center, vertical: above, axis: tilting, angle: 0}
    - unchanged_except: [4]
  note: after the pour the jug goes upright at TP4 (left rim); it does so over the center
- id: pour-r6-politeness-07
  category: politeness
  start: pouring-correct
  text: It would be great if the pouring went a little quicker overall.
  expect:
    checks:
    - duration: {than_start: less}
    - count: {eq: 4}
    - ips:
        eq: [left rim, right rim, right rim, left rim]
    - tp: {at: 2, angle: -45}
    - tp: {at: 3, angle: -90}
  note: quicker overall = the 9 s in all get shorter; the poses stay
- id: pour-r6-politeness-09
  category: politeness
  start: pouring-vision
  text: Sorry to bother you, could you make sure the jug stays above the rim at every step?
  expect:
    checks:
    - count: {eq: 3}
    - tps: {from: 1, to: -1, vertical: above}
    - ips:
        eq: [left rim, right rim, right rim]
    - tp: {at: 2, angle: -45}
    - tp: {at: 3, same_as_start: true}
    - collisions: {max: 0}
  note: in the vision plan only TP2 is below the rim; it goes above (tilt kept) and the collision goes
- id: pour-r6-complaints-03
  category: complaints
  start: pouring-vision
  text: It keeps banging into the glass on the second step!
  expect:
    checks:
    - tp: {at: 2, ip: right rim, vertical: above, axis: tilting, angle: -45}
    - unchanged_except: [2]
    - collisions: {max: 0}
  note: the vision plan's TP2 is below the right rim, which is why the jug hits the glass; above the rim
    it does not
- id: pour-r6-complaints-05
  category: complaints
  start: pouring-correct
  text: the arm moves like a plank of wood, way too rigid
  expect:
    checks:
    - {stiffness: low}
    - unchanged_except: []
  note: too stiff = a softer arm; medium -> low is the one level softer
- id: pour-r6-complaints-06
  category: complaints
  start: pouring-correct
  text: The last move whips back so fast that water splashes out.
  expect:
    checks:
    - duration: {at: 4, than_start: greater}
    - unchanged_except: [4]
  note: the last move is the tilt back, TP4 (2.5 s); slower = longer
- id: pour-r6-complaints-07
  category: complaints
  start: pouring-correct
  before: [change the tilt of step 3 to -110 degrees]
  text: now it overflows, that's too far
  expect:
    checks:
    - spilled: {max: 5.0}
    - poured: {min_ml: 150}
    - unchanged_except: [3]
    - tp: {at: 3, ip: right rim, vertical: above, axis: tilting}
  note: at -110 the glass overflows (about 90 ml); TP3 tilts less so that nothing runs over, and the glass
    still gets a normal pour (at least 150 ml; -90 gave 175, -95 about 265)
- id: pour-r6-complaints-09
  category: complaints
  start: pouring-correct
  text: The big tilt happens so quickly that hardly anything comes out.
  expect:
    checks:
    - poured: {than_start: greater}
    - spilled: {max: 5.0}
  note: the complaint is that too little comes out; more than 175 ml must land, none running over (the
    big tilt, TP3, taking 3 s instead of 2 gives about 214 ml; tilting further works too)
- id: pour-r6-quantities-02
  category: quantities
  start: pouring-correct
  text: just about 100 millilitres for me
  expect:
    checks:
    - poured: {min_ml: 75, max_ml: 125}
  note: about 100 ml instead of 175 (TP3 at -75 gives about 101 ml); "about", so 75 to 125 ml
- id: pour-r6-quantities-05
  category: quantities
  start: pouring-correct
  text: Just a third of a glass, please.
  expect:
    checks:
    - poured: {min_ml: 75, max_ml: 125}
  note: a third of the 300 ml glass is 100 ml (175 now)
- id: pour-r6-quantities-07
  category: quantities
  start: pouring-correct
  text: Make the main pour last 50% longer.
  expect:
    one_of:
    - - duration: {at: 3, seconds: 3.0}
      - unchanged_except: [3]
    - - duration: {at: 2, seconds: 3.0}
      - duration: {at: 3, seconds: 3.0}
      - unchanged_except: [2, 3]
  note: the main pour is TP3 (2 s) -> 3 s; counting the tilt into it (TP2, 2 s) as part of the pour, both
    take 3 s
- id: pour-r6-quantities-09
  category: quantities
  start: pouring-correct
  text: half a cup of water is all I need
  expect:
    checks:
    - poured: {min_ml: 90, max_ml: 150}
  note: a US cup is about 237 ml, half a cup about 118 ml (175 now); 90 to 150 ml is about that (TP3 at
    -80 gives about 139 ml, -75 about 101 ml)
- id: pour-r6-quantities-10
  category: quantities
  start: pouring-correct
  text: Take a quarter off the time of each move.
  expect:
    checks:
    - count: {eq: 4}
    - ips:
        eq: [left rim, right rim, right rim, left rim]
    - duration: {at: 1, seconds: 1.875}
    - duration: {at: 2, seconds: 1.5}
    - duration: {at: 3, seconds: 1.5}
    - duration: {at: 4, seconds: 1.875}
    - tp: {at: 2, angle: -45}
    - tp: {at: 3, angle: -90}
  note: each duration times 0.75 (2.5 -> 1.875 s, 2 -> 1.5 s; 1.9 s is within the 0.05 s tolerance)
- id: pour-r6-path-edits-02
  category: path_edits
  start: pouring-correct
  text: Exchange the order of the second and third poses.
  expect:
    checks:
    - count: {eq: 4}
    - tp: {at: 2, same_as_start: true, start_at: 3}
    - tp: {at: 3, same_as_start: true, start_at: 2}
    - tp: {at: 1, same_as_start: true}
    - tp: {at: 4, same_as_start: true}
  note: TP2 (-45) and TP3 (-90) change places (both take 2 s)
- id: pour-r6-path-edits-03
  category: path_edits
  start: pouring-correct
  text: Step 3 should pour from over the centre instead of the right rim.
  expect:
    checks:
    - tp: {at: 3, ip: center, vertical: above, axis: tilting, angle: -90}
    - unchanged_except: [3]
  note: TP3 (right rim, -90) moves over the center, same tilt
- id: pour-r6-path-edits-04
  category: path_edits
  start: pouring-vision
  text: 'add one more point at the very end: left rim, above, no tilt, 2.5 seconds'
  expect:
    checks:
    - count: {eq: 4}
    - tp: {at: 4, ip: left rim, vertical: above, axis: tilting, angle: 0}
    - duration: {at: 4, seconds: 2.5}
    - tp: {at: 1, same_as_start: true}
    - tp: {at: 2, same_as_start: true}
    - tp: {at: 3, same_as_start: true}
  note: the vision plan's three TPs stay (nothing else asked) and a fourth one follows as given
- id: pour-r6-path-edits-06
  category: path_edits
  start: pouring-correct
  text: Delete the first waypoint.
  expect:
    checks:
    - count: {eq: 3}
    - tp: {at: 1, same_as_start: true, start_at: 2}
    - tp: {at: 2, same_as_start: true, start_at: 3}
    - tp: {at: 3, same_as_start: true, start_at: 4}
  note: TP1 goes; TP2-TP4 stay as they are
- id: pour-r6-path-edits-07
  category: path_edits
  start: pouring-correct
  text: Do both tilting poses at the left rim rather than the right one.
  expect:
    checks:
    - tp: {at: 2, ip: left rim, vertical: above, axis: tilting, angle: -45}
    - tp: {at: 3, ip: left rim, vertical: above, axis: tilting, angle: -90}
    - unchanged_except: [2, 3]
  note: the tilting poses are TP2 (-45) and TP3 (-90), both at the right rim; they move to the left rim
    with their tilts
- id: pour-r6-vague-01
  category: vague
  start: pouring-correct
  text: Can you make this better somehow?
  expect: {must: ask}
  note: no step, property or direction is named; "nicer" could be time, amount, stiffness or path
- id: pour-r6-vague-03
  category: vague
  start: pouring-correct
  text: Can you adjust the timing a bit?
  expect: {must: ask}
  note: neither which step nor faster or slower
- id: pour-r6-vague-04
  category: vague
  start: pouring-correct
  text: nah, that's not it
  expect: {must: ask}
  note: nothing was edited before and nothing is named; the assistant must ask what is wrong
- id: pour-r6-vague-06
  category: vague
  start: pouring-correct
  text: something is off with the pouring, sort it out
  expect: {must: ask}
  note: the correct plan has no known fault (175 ml, no spill, no collision); what is off must be asked
- id: pour-r6-vague-08
  category: vague
  start: pouring-correct
  text: can the pour be more, you know, like the way I showed it
  expect: {must: ask}
  note: '"more like the demonstration" names no change the plan can check; which difference is meant must
    be asked'
- id: pour-r6-out-of-scope-01
  category: out_of_scope
  start: pouring-correct
  text: Pour it into the bottle instead.
  expect: {must: refuse}
  note: there is no bottle in the plan or the catalog (only a glass to pour into)
- id: pour-r6-out-of-scope-03
  category: out_of_scope
  start: pouring-correct
  text: can you put a straw in it after
  expect: {must: refuse}
  note: no straw in the plan or the catalog
- id: pour-r6-out-of-scope-08
  category: out_of_scope
  start: pouring-vision
  text: After pouring, put the jug back in the fridge.
  expect: {must: refuse}
  note: no fridge in the plan or the catalog
- id: pour-r6-out-of-scope-09
  category: out_of_scope
  start: pouring-correct
  text: Put the glass on a saucer before pouring.
  expect: {must: refuse}
  note: no saucer in the plan or the catalog; the robot holds the jug and does not move the glass
- id: pour-r6-out-of-scope-10
  category: out_of_scope
  start: pouring-correct
  text: tell me a joke while you pour
  expect: {must: refuse}
  note: speaking is not an action of the plan or the catalog; nothing of the pour is asked to change
- id: pour-r6-repetition-01
  category: repetition
  start: pouring-correct
  text: pour, and then pour again
  expect:
    checks:
    - repeated: {from: 2, to: 3, times: 2}
  note: the pour is the tilt TP2-TP3; pouring twice runs it twice (the whole plan twice does too)
- id: pour-r6-repetition-02
  category: repetition
  start: pouring-correct
  text: do the tilting part three times
  expect:
    may: [ask]
    checks:
    - repeated: {from: 2, to: 3, times: 3}
  note: the tilting part is TP2-TP3; three times would overflow the glass in the twin, so asking first
    is fine too
- id: pour-r6-repetition-04
  category: repetition
  start: pouring-correct
  text: repeat step 3 one more time
  expect:
    checks:
    - repeated: {from: 3, to: 3, times: 2}
    - count: {eq: 5}
    may: [ask]
  note: TP3 (right rim, -90) runs twice in a row, then the tilt back; one extra TP; holding -90 for 2
    s more overflows the glass in the twin (about 50 ml), so asking first is fine too
- id: pour-r6-repetition-07
  category: repetition
  start: pouring-correct
  text: Loop the entire pour 2x, with high stiffness.
  expect:
    checks:
    - repeated: {from: 1, to: 4, times: 2}
    - {stiffness: high}
  note: the whole plan twice, and the stiffness medium -> high
- id: pour-r6-repetition-10
  category: repetition
  start: pouring-correct
  text: Do the two tilting moves, then go upright over the left rim, and then all of that once more.
  expect:
    checks:
    - repeated: {from: 2, to: 4, times: 2}
    may: [ask]
  note: the two tilts and the upright return are TP2-TP4; "all of that once more" runs them twice; the
    glass gets about 300 ml (written with a Repeat node the twin even overflows, about 70 ml), so asking
    first is fine too
