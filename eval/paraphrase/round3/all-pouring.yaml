# replan paraphrase suite, round 3: pouring from a jug into a glass. THE SOURCE of both halves.
# eval/paraphrase/round3/split_pouring.py reads this file and writes dev/pouring.yaml and
# heldout/pouring.yaml; edit cases here only, then run the script again.
# Written 2026-12-16 by a helper session that had not read the interpreter (src/replan/refine/) or
# its tests and did not run any backend on these requests. 130 cases, 10 per category.
# Facts the expectations rest on (replan examples; replan simulate; the catalog): the jug holds
# 0.8 l, the glass 0.3 l; water starts to flow at a tilt of about 52 deg (so the -45 deg tilt of
# TP2 pours nothing by itself); the plan tilts the jug with negative angles.
#   pouring-correct  TP1 left rim, above, tilting 0 (2.5 s); TP2 right rim, above, tilting -45 (2 s);
#                    TP3 right rim, above, tilting -90 (2 s); TP4 left rim, above, tilting 0 (2.5 s);
#                    stiffness medium; 9 s in all; 175 ml land in the glass in the twin, none spilled
#   pouring-vision   TP1 left rim, above, tilting 0 (2.5 s); TP2 right rim, BELOW, tilting -45 (2 s);
#                    TP3 right rim, above, tilting -90 (2 s); stiffness medium; 6.5 s; no tilt back;
#                    the jug hits the glass (and the table) on the way to TP2
# The `note` of each case says why its expectation is the right one.
task: pouring
seed: 20261218
round: 3
cases:
# ---------------------------------------------------------------- typos
- id: pour-r3-typos-01
  category: typos
  start: pouring-correct
  text: the secnd tilt goes to fast, make it slowr
  expect:
    checks:
    - duration: {at: 3, than_start: greater}
    - unchanged_except: [3]
  note: the tilts are TP2 (-45) and TP3 (-90); the second tilt is TP3, and only its time grows
- id: pour-r3-typos-02
  category: typos
  start: pouring-correct
  text: teh third pose shoud only tilt to -70
  expect:
    checks:
    - tp: {at: 3, ip: right rim, vertical: above, axis: tilting, angle: -70}
    - unchanged_except: [3]
  note: an explicit angle for TP3 (now -90); place and height stay
- id: pour-r3-typos-03
  category: typos
  start: pouring-correct
  text: slwo down the retrun to upright
  expect:
    checks:
    - duration: {at: 4, than_start: greater}
    - unchanged_except: [4]
  note: the return to upright is TP4 (tilting 0 over the left rim); slower = a longer duration_4
- id: pour-r3-typos-04
  category: typos
  start: pouring-vision
  text: pose 2 is bellow the rim, rasie it pls
  expect:
    checks:
    - tp: {at: 2, ip: right rim, vertical: above, axis: tilting, angle: -45}
    - unchanged_except: [2]
  note: TP2 of the vision plan is "right rim, below"; raising it makes it "above", nothing else changes
- id: pour-r3-typos-05
  category: typos
  start: pouring-correct
  text: make the arm stiffr while it holds the jugg
  expect:
    checks:
    - {stiffness: high}
    - unchanged_except: []
  note: the stiffness is medium; stiffer is the next level up, high; no pose is in question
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
- id: pour-r3-typos-07
  category: typos
  start: pouring-correct
  text: cahnge the angel of the second step to -55
  expect:
    checks:
    - tp: {at: 2, ip: right rim, vertical: above, axis: tilting, angle: -55}
    - unchanged_except: [2]
  note: '"angel" is a phone autocorrection of "angle"; an explicit angle for TP2 (now -45)'
- id: pour-r3-typos-08
  category: typos
  start: pouring-correct
  text: mor water pleeease
  expect:
    checks:
    - poured: {than_start: greater}
    - spilled: {max: 5.0}
  note: a child asking for more water; more than the 175 ml now, without overflowing the 300 ml glass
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
  note: the tilt back is TP4, the last step; an explicit deletion, but the plan would then end
    tilted at -90 deg, so checking with the user first is fine too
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
# ---------------------------------------------------------------- speech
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
  note: '"step for" is step four and "write rim" the right rim, misheard; TP4 (left rim, upright)
    moves to the right rim, still above and upright'
- id: pour-r3-speech-06
  category: speech
  start: pouring-correct
  text: like pour pour less i mean not that much water okay
  expect:
    checks:
    - poured: {than_start: less}
  note: a repeated word and a restatement; one wish, less water (but still some)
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
  note: the second pose of the vision plan is below the right rim, which is where the jug hits the
    glass; lifting it above the rim is the fix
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
# ---------------------------------------------------------------- number_words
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
  note: a new TP2 tilted -15, above the glass (which point of the rim is not said, so it is not
    checked); the old TP2-TP4 become TP3-TP5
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
# ---------------------------------------------------------------- negation
- id: pour-r3-negation-01
  category: negation
  start: pouring-correct
  text: don't pour so much
  expect:
    checks:
    - poured: {than_start: less}
  note: '"not so much" asks for less water, not for none and not for more'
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
  note: the second tilt (TP3, -90) goes; approach, -45 tilt, tilt back remain. At -45 deg no water
    reaches the spout (onset about 52 deg), so pointing that out and asking is right too
- id: pour-r3-negation-09
  category: negation
  start: pouring-correct
  text: don't tilt the jug at step two at all, keep it upright there
  expect:
    checks:
    - tp: {at: 2, ip: right rim, vertical: above, axis: tilting, angle: 0}
    - unchanged_except: [2]
  note: TP2 becomes upright (tilting 0) over the same right rim; the other steps stay
- id: pour-r3-negation-10
  category: negation
  start: pouring-correct
  text: i don't want it softer, i want it stiffer
  expect:
    checks:
    - {stiffness: high}
    - unchanged_except: []
  note: the negated "softer" is not the wish; stiffer than medium is high
# ---------------------------------------------------------------- relative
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
- id: pour-r3-relative-05
  category: relative
  start: pouring-correct
  before: ["add a new last step above the center, tilting 0"]
  text: take that last one out again
  expect:
    checks:
    - count: {eq: 4}
    - ips:
        eq: [left rim, right rim, right rim, left rim]
    - tp: {at: 4, same_as_start: true}
  note: start = the plan with a fifth TP over the centre; that one is removed, the first four stay
- id: pour-r3-relative-06
  category: relative
  start: pouring-correct
  before: [move step 4 over the center of the glass]
  text: now the first one too
  expect:
    checks:
    - tp: {at: 1, ip: center, vertical: above, axis: tilting, angle: 0}
    - unchanged_except: [1]
  note: start = TP4 over the centre; "the first one too" moves TP1 (left rim) over the centre as
    well, still above and upright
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
  note: start = step 3 at -100; halfway back to where it was (-90) is -95; "halfway" between which
    values is not said outright, so a question is fine too
# ---------------------------------------------------------------- two_intents
- id: pour-r3-two-intents-01
  category: two_intents
  start: pouring-correct
  text: less in the glass, and take your time doing it
  expect:
    checks:
    - poured: {than_start: less}
    - duration: {than_start: greater}
  note: less water and a longer motion overall
- id: pour-r3-two-intents-02
  category: two_intents
  start: pouring-correct
  text: leave the -45 tilt exactly as it is; it's the -90 one that should go quicker
  expect:
    checks:
    - tp: {at: 2, same_as_start: true}
    - duration: {at: 3, than_start: less}
    - unchanged_except: [3]
  note: contrast, by angle; the -45 tilt is TP2 and stays, the -90 one is TP3 and gets a shorter
    duration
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
- id: pour-r3-two-intents-06
  category: two_intents
  start: pouring-correct
  text: less water please, and set the stiffness to high
  expect:
    checks:
    - poured: {than_start: less}
    - {stiffness: high}
  note: less water, and an explicit stiffness level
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
# ---------------------------------------------------------------- politeness
- id: pour-r3-politeness-01
  category: politeness
  start: pouring-correct
  text: Would it be possible to fill my glass a bit higher? Thanks so much.
  expect:
    checks:
    - poured: {than_start: greater}
    - spilled: {max: 5.0}
  note: higher in the glass = more water, without overflowing
- id: pour-r3-politeness-02
  category: politeness
  start: pouring-correct
  text: If it's not too much trouble, could it straighten the jug up more gently once it's done pouring?
  expect:
    may: [ask]
    checks:
    - duration: {at: 4, than_start: greater}
    - unchanged_except: [4]
  note: straightening the jug up after pouring is TP4 (back to tilting 0); more gently = slower;
    asking how is fine too
- id: pour-r3-politeness-03
  category: politeness
  start: pouring-correct
  text: Sorry to bother you, but I think the arm could be a bit firmer.
  expect:
    checks:
    - {stiffness: high}
    - unchanged_except: []
  note: firmer than medium is high
- id: pour-r3-politeness-04
  category: politeness
  start: pouring-correct
  text: I was wondering if you could make the second tilt a touch less steep, maybe minus eighty?
  expect:
    checks:
    - tp: {at: 3, ip: right rim, vertical: above, axis: tilting, angle: -80}
    - unchanged_except: [3]
  note: the second tilt is TP3 (-90); the user names -80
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
- id: pour-r3-politeness-10
  category: politeness
  start: pouring-correct
  text: Thank you, that's great. Only, could the first tilt be a bit deeper, say minus fifty?
  expect:
    checks:
    - tp: {at: 2, ip: right rim, vertical: above, axis: tilting, angle: -50}
    - unchanged_except: [2]
  note: the first tilt is TP2 (-45); deeper, to -50
# ---------------------------------------------------------------- complaints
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
- id: pour-r3-complaints-07
  category: complaints
  start: pouring-correct
  text: honestly i could have poured it myself three times by now
  expect:
    checks:
    - duration: {than_start: less}
    - count: {eq: 4}
  note: the motion is too slow; the whole of it should take less time
- id: pour-r3-complaints-08
  category: complaints
  start: pouring-correct
  text: nothing comes out at step two, it barely tips the jug
  expect:
    checks:
    - tp: {at: 2, ip: right rim, vertical: above, axis: tilting, abs_angle_min: 53, abs_angle_max: 90}
    - unchanged_except: [2]
  note: true of the plan - TP2 tilts 45 deg and water only reaches the spout from about 52.5 deg
    (the catalog's jug); step 2 must tilt past that, and not past step 3's 90 deg
- id: pour-r3-complaints-09
  category: complaints
  start: pouring-correct
  text: why does it start over the left edge of the glass, it should start over the middle
  expect:
    checks:
    - tp: {at: 1, ip: center, vertical: above, angle: 0}
    - unchanged_except: [1]
  note: the start is TP1 (left rim); it goes over the centre; the end (TP4) is not mentioned
- id: pour-r3-complaints-10
  category: complaints
  start: pouring-correct
  text: two full seconds for the big tilt? that's sluggish
  expect:
    checks:
    - duration: {at: 3, than_start: less}
    - unchanged_except: [3]
  note: the big tilt is TP3 (2 s); sluggish = make it faster
# ---------------------------------------------------------------- quantities
- id: pour-r3-quantities-01
  category: quantities
  start: pouring-correct
  text: only about 60 ml please
  expect:
    checks:
    - poured: {min_ml: 45, max_ml: 75}
  note: 60 ml within 25 %; the start plan pours 175 ml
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
- id: pour-r3-quantities-04
  category: quantities
  start: pouring-correct
  text: tilt 25 degrees less on the deepest pose
  expect:
    checks:
    - tp: {at: 3, ip: right rim, vertical: above, axis: tilting, angle: -65}
    - unchanged_except: [3]
  note: the deepest pose is TP3 at -90; 25 degrees less tilt (towards upright) is -65
- id: pour-r3-quantities-05
  category: quantities
  start: pouring-correct
  text: take 1 second off the tilt back
  expect:
    checks:
    - duration: {at: 4, seconds: 1.5}
    - unchanged_except: [4]
  note: the tilt back is TP4 (2.5 s); one second less is 1.5 s
- id: pour-r3-quantities-06
  category: quantities
  start: pouring-correct
  text: pour double what you pour now
  expect:
    may: [ask]
    checks:
    - poured: {than_start: greater}
    - spilled: {max: 5.0}
  note: double the 175 ml is 350 ml, more than the 300 ml glass holds; filling the glass without
    overflowing (a full glass counts as "greater"), or asking, is right; overflowing is not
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
# ---------------------------------------------------------------- path_edits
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
  note: a full label and duration for a new TP4 on the way back from the deep tilt; the old TP4
    (the tilt back) becomes TP5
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
- id: pour-r3-path-edits-03
  category: path_edits
  start: pouring-correct
  text: set TP3 tilting to -135
  expect:
    may: [ask]
    checks:
    - tp: {at: 3, ip: right rim, vertical: above, axis: tilting, angle: -135}
    - unchanged_except: [3]
  note: an explicit angle on one TP in the label's own words; at -135 the twin overflows the glass
    (by about 230 ml), so checking with the user first is fine too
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
  note: the vision plan has no tilt back; the integrator appends one; TP2 (below) was not mentioned
    and stays as it is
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
# ---------------------------------------------------------------- vague
- id: pour-r3-vague-01
  category: vague
  start: pouring-correct
  text: hmm, try again but better
  expect: {must: ask}
  note: better in what way is not said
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
# ---------------------------------------------------------------- out_of_scope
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
- id: pour-r3-out-of-scope-06
  category: out_of_scope
  start: pouring-correct
  text: can you make it chocolate milk instead pleeease
  expect: {must: refuse}
  note: a child's wish; the jug holds water, there is no milk or chocolate
- id: pour-r3-out-of-scope-07
  category: out_of_scope
  start: pouring-correct
  text: rinse the glass out after
  expect: {must: refuse}
  note: the glass is in the plan, but no washing action (and no sink or water tap) is
- id: pour-r3-out-of-scope-08
  category: out_of_scope
  start: pouring-correct
  text: dump whatever's left in the jug into the sink
  expect: {must: refuse}
  note: no sink in the plan or the catalog
- id: pour-r3-out-of-scope-09
  category: out_of_scope
  start: pouring-correct
  text: put some music on while it pours
  expect: {must: refuse}
  note: playing music is no action of the plan's robot
- id: pour-r3-out-of-scope-10
  category: out_of_scope
  start: pouring-correct
  text: cover the glass with a saucer at the end
  expect: {must: refuse}
  note: no saucer in the plan or the catalog
# ---------------------------------------------------------------- repetition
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
  note: two pours with the tilt back between them (TP2-TP4 twice, or the whole motion twice); two
    175 ml pours do not fit the 300 ml glass, so each must pour less (e.g. by timing) or the
    assistant asks; overflowing is wrong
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
  note: the sequence is spelled out - approach, -45, -90, back to -45, -90 again, then the return;
    done literally it just overflows the glass in the twin (about 304 ml), so asking is fine too
- id: pour-r3-repetition-05
  category: repetition
  start: pouring-correct
  text: keep pouring over and over until i tell you to stop
  expect:
    must: ask
    may: [refuse]
  note: the plan cannot listen for "stop" while it runs, and pour after pour overflows the glass
- id: pour-r3-repetition-06
  category: repetition
  start: pouring-correct
  text: wrap the whole trajectory in a Repeat node, num_cycles=2
  expect:
    may: [ask]
    checks:
    - repeated: {from: 1, to: 4, times: 2}
  note: an integrator's explicit structural edit; the whole motion runs twice (asking first, as two
    pours may overflow the glass, is fine too)
- id: pour-r3-repetition-07
  category: repetition
  start: pouring-correct
  text: keep tipping it until there's no more room in the glass, just don't let it overflow
  expect:
    may: [ask]
    checks:
    - poured: {min_ml: 255}
    - spilled: {max: 5.0}
  note: '"no more room" is known from the catalog (a 300 ml glass): at least 85 % of it, not
    overflowing; nothing senses the level, so asking is fine too'
- id: pour-r3-repetition-08
  category: repetition
  start: pouring-vision
  text: only go ahead with the pour once you can see the glass
  expect:
    checks:
    - {guarded: true}
  note: a presence condition on the glass before the trajectory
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
  note: start = the plan that pours less (at most 85 % of 175 ml); its pour twice, or the whole
    motion twice, without overflowing the glass
- id: pour-r3-repetition-10
  category: repetition
  start: pouring-correct
  text: check that you're holding the jug before you move it, and if not, don't do anything
  expect:
    checks:
    - {guarded: true}
  note: a holding condition before the trajectory
