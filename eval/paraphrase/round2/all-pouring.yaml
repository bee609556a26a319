# replan paraphrase suite, round 2: pouring from a jug into a glass. THE SOURCE of both halves.
# eval/paraphrase/round2/split_pouring.py reads this file and writes dev/pouring.yaml and
# heldout/pouring.yaml; edit cases here only, then run the script again.
# Written 2026-12-16 by a helper session that had not read the interpreter (src/replan/refine/) or
# its tests and did not run any backend on these requests. 130 cases, 10 per category.
# Facts the expectations rest on (replan examples; the catalog): the jug holds 0.8 l, the glass
# 0.3 l; water starts to flow at a tilt of about 52 deg; the plan tilts the jug with negative angles.
#   pouring-correct  TP1 left rim, above, tilting 0 (2.5 s); TP2 right rim, above, tilting -45 (2 s);
#                    TP3 right rim, above, tilting -90 (2 s); TP4 left rim, above, tilting 0 (2.5 s);
#                    stiffness medium; 9 s in all; about 175 ml land in the glass in the twin
#   pouring-vision   TP1 left rim, above, tilting 0 (2.5 s); TP2 right rim, BELOW, tilting -45 (2 s);
#                    TP3 right rim, above, tilting -90 (2 s); stiffness medium; the jug hits the glass
# The `note` of each case says why its expectation is the right one.
task: pouring
seed: 20261217
round: 2
cases:
# ---------------------------------------------------------------- typos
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
- id: pour-r2-typos-04
  category: typos
  start: pouring-correct
  text: make the hole thing a bit quikcer
  expect:
    checks:
    - duration: {than_start: less}
    - count: {eq: 4}
    - tp: {at: 2, angle: -45}
    - tp: {at: 3, angle: -90}
  note: '"hole" = whole: the whole motion takes less time; the tilts are not in question'
- id: pour-r2-typos-05
  category: typos
  start: pouring-correct
  text: set the stifness to hihg
  expect:
    checks:
    - {stiffness: high}
    - unchanged_except: []
  note: an explicit stiffness level; the poses stay as they are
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
- id: pour-r2-typos-08
  category: typos
  start: pouring-correct
  text: the frist tilt could go a bit fastr
  expect:
    checks:
    - duration: {at: 2, than_start: less}
    - unchanged_except: [2]
  note: the first tilt is TP2 (-45 deg); TP1 is the upright approach
- id: pour-r2-typos-09
  category: typos
  start: pouring-correct
  text: the tilt back at the end shoud be slowr
  expect:
    checks:
    - duration: {at: -1, than_start: greater}
    - unchanged_except: [4]
  note: the tilt back is TP4, the last step
- id: pour-r2-typos-10
  category: typos
  start: pouring-correct
  text: get rid of the fisrt tilt
  expect:
    checks:
    - count: {eq: 3}
    - ips:
        eq: [left rim, right rim, left rim]
    - tp: {at: 2, ip: right rim, angle: -90}
  note: the first tilt is TP2 (-45 deg); removing it leaves approach, deep tilt, tilt back
# ---------------------------------------------------------------- speech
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
- id: pour-r2-speech-05
  category: speech
  start: pouring-correct
  text: yeah can you uh tilt it to like minus eighty five at step tree
  expect:
    checks:
    - tp: {at: 3, axis: tilting, angle: -85}
    - unchanged_except: [3]
  note: '"step tree" is step three misheard; an explicit angle'
- id: pour-r2-speech-06
  category: speech
  start: pouring-correct
  text: um i'm really thirsty so like more water please but not all over the table
  expect:
    checks:
    - poured: {than_start: greater}
    - spilled: {max: 5.0}
  note: more in the glass, nothing spilled
- id: pour-r2-speech-07
  category: speech
  start: pouring-correct
  text: can you poor a little less water in the glass
  expect:
    checks:
    - poured: {than_start: less}
  note: '"poor" is "pour" as a transcriber writes it'
- id: pour-r2-speech-08
  category: speech
  start: pouring-correct
  text: um skip the uh the first tilt go straight to the big one
  expect:
    checks:
    - count: {eq: 3}
    - ips:
        eq: [left rim, right rim, left rim]
    - tp: {at: 2, ip: right rim, angle: -90}
  note: the first tilt (TP2, -45 deg) goes; the big one (-90 deg) comes right after the approach
- id: pour-r2-speech-09
  category: speech
  start: pouring-correct
  text: the approach is like super slow can you speed it up a bit the approach
  expect:
    checks:
    - duration: {at: 1, than_start: less}
    - unchanged_except: [1]
  note: the approach is TP1; only its time changes
- id: pour-r2-speech-10
  category: speech
  start: pouring-correct
  text: uh make the tilt a bit steeper on stop three
  expect:
    checks:
    - tp: {at: 3, axis: tilting, abs_angle_min: 95, abs_angle_max: 135}
    - unchanged_except: [3]
  note: '"stop three" is step three misheard; a bit steeper than 90 deg'
# ---------------------------------------------------------------- number_words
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
- id: pour-r2-number-words-04
  category: number_words
  start: pouring-correct
  text: pour about two hundred millilitres
  expect:
    checks:
    - poured: {min_ml: 160, max_ml: 240}
    - spilled: {max: 5.0}
  note: 200 ml within 20 %; the glass holds 300 ml
- id: pour-r2-number-words-05
  category: number_words
  start: pouring-correct
  text: make the fourth step two seconds longer
  expect:
    checks:
    - duration: {at: 4, seconds: 4.5}
    - unchanged_except: [4]
  note: TP4 takes 2.5 s; two seconds longer is 4.5 s
- id: pour-r2-number-words-06
  category: number_words
  start: pouring-correct
  text: put the second tilt at minus one hundred and five degrees
  expect:
    checks:
    - tp: {at: 3, axis: tilting, angle: -105}
    - unchanged_except: [3]
  note: the tilts are TP2 (-45) and TP3 (-90); the second tilt is TP3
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
- id: pour-r2-number-words-09
  category: number_words
  start: pouring-correct
  text: do the whole thing in half the time
  expect:
    checks:
    - duration: {seconds: 4.5}
    - count: {eq: 4}
    - tp: {at: 2, angle: -45}
    - tp: {at: 3, angle: -90}
  note: the plan takes 9 s in all; half is 4.5 s; the poses stay
- id: pour-r2-number-words-10
  category: number_words
  start: pouring-correct
  text: add a fifth step at the end back over the center of the glass, upright
  expect:
    checks:
    - count: {eq: 5}
    - tp: {at: 5, ip: center, vertical: above, angle: 0}
    - ips:
        eq: [left rim, right rim, right rim, left rim, center]
  note: a new last TP over the centre, not tilted
# ---------------------------------------------------------------- negation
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
  note: 'start = the faster plan; the correction wants it slower than that (undoing the speed-up is
    the least of it)'
- id: pour-r2-negation-03
  category: negation
  start: pouring-correct
  text: don't touch step two, only change step three to minus seventy five
  expect:
    checks:
    - tp: {at: 2, same_as_start: true}
    - tp: {at: 3, axis: tilting, angle: -75}
    - unchanged_except: [3]
  note: '"don''t touch" means leave step 2 as it is, not a contact relation'
- id: pour-r2-negation-04
  category: negation
  start: pouring-vision
  text: the jug must not hit the glass
  expect:
    checks:
    - tps: {from: 1, vertical: above}
    - collisions: {max: 0}
  note: TP2 is below the rim, which is where the jug hits the glass
- id: pour-r2-negation-05
  category: negation
  start: pouring-correct
  text: don't hold back, pour more
  expect:
    checks:
    - poured: {than_start: greater}
    - spilled: {max: 5.0}
  note: '"don''t hold back" asks for more, not for less'
- id: pour-r2-negation-06
  category: negation
  start: pouring-correct
  text: don't tilt past minus sixty
  expect:
    checks:
    - tps: {from: 1, abs_angle_max: 60}
  note: TP3 tilts 90 deg; no TP may tilt more than 60 deg
- id: pour-r2-negation-07
  category: negation
  start: pouring-correct
  text: the return shouldn't be that rushed
  expect:
    checks:
    - duration: {at: -1, than_start: greater}
    - unchanged_except: [4]
  note: the return is TP4; not rushed = slower
- id: pour-r2-negation-08
  category: negation
  start: pouring-correct
  text: it shouldn't be so stiff when it holds the jug
  expect:
    checks:
    - {stiffness: low}
    - unchanged_except: []
  note: medium is the level now; less stiff is low
- id: pour-r2-negation-09
  category: negation
  start: pouring-correct
  text: don't move so fast when approaching the glass
  expect:
    checks:
    - duration: {at: 1, than_start: greater}
    - unchanged_except: [1]
  note: the approach is TP1; not so fast = slower
- id: pour-r2-negation-10
  category: negation
  start: pouring-vision
  text: don't tilt so hard on the last step, minus sixty is enough
  expect:
    checks:
    - tp: {at: 3, axis: tilting, angle: -60}
    - unchanged_except: [3]
  note: the last step of this plan is TP3 (-90 deg); the user names the angle
# ---------------------------------------------------------------- relative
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
- id: pour-r2-relative-02
  category: relative
  start: pouring-correct
  before: [make step 3 take 3 seconds]
  text: the one after it as well
  expect:
    checks:
    - duration: {at: 4, seconds: 3.0}
    - unchanged_except: [4]
  note: the step after step 3 is step 4; "as well" = 3 seconds too
- id: pour-r2-relative-03
  category: relative
  start: pouring-correct
  text: the step right before the tilt back should be slower
  expect:
    checks:
    - duration: {at: 3, than_start: greater}
    - unchanged_except: [3]
  note: the tilt back is TP4; the step before it is TP3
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
  before: ["add a step at the end over the center of the glass, upright"]
  text: move that new one to the right rim
  expect:
    checks:
    - tp: {at: 5, ip: right rim, vertical: above, angle: 0}
    - unchanged_except: [5]
  note: the new one is TP5, just added; only its place changes
- id: pour-r2-relative-06
  category: relative
  start: pouring-correct
  text: give the step before the deepest tilt the same duration as the approach
  expect:
    checks:
    - duration: {at: 2, seconds: 2.5}
    - unchanged_except: [2]
  note: the deepest tilt is TP3 (-90), the step before it TP2; the approach (TP1) takes 2.5 s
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
  note: more than after the first "more" (a full glass counts); the glass may be close to full, so
    asking is fine
- id: pour-r2-relative-09
  category: relative
  start: pouring-correct
  text: the second to last pose, tilt that to minus 100
  expect:
    checks:
    - tp: {at: -2, axis: tilting, angle: -100}
    - unchanged_except: [3]
  note: of four TPs, the second to last is TP3
- id: pour-r2-relative-10
  category: relative
  start: pouring-correct
  before: [slow down step 3]
  text: oops not that one, i meant step 2
  expect:
    checks:
    - duration: {at: 2, than_start: greater}
    - duration: {at: 3, seconds: 2.0}
    - unchanged_except: [2, 3]
  note: step 3 goes back to its 2 s and step 2 is slowed down instead
# ---------------------------------------------------------------- two_intents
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
- id: pour-r2-two-intents-02
  category: two_intents
  start: pouring-vision
  text: keep the jug over the glass the whole time and tilt it back upright at the end
  expect:
    checks:
    - tps: {from: 1, vertical: above}
    - count: {eq: 4}
    - tp: {at: 3, angle: -90}
    - tp: {at: -1, vertical: above, angle: 0}
    - collisions: {max: 0}
  note: TP2 goes above the rim, and a new upright last TP follows the deep tilt
- id: pour-r2-two-intents-03
  category: two_intents
  start: pouring-correct
  text: step one faster, step four slower
  expect:
    checks:
    - duration: {at: 1, than_start: less}
    - duration: {at: 4, than_start: greater}
    - unchanged_except: [1, 4]
  note: opposite changes on two steps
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
- id: pour-r2-two-intents-05
  category: two_intents
  start: pouring-correct
  text: pour less and finish with the jug over the center
  expect:
    checks:
    - poured: {than_start: less}
    - tp: {at: -1, ip: center, vertical: above}
  note: less water, and the last TP over the centre (moved there or added)
- id: pour-r2-two-intents-06
  category: two_intents
  start: pouring-correct
  text: first tilt to minus fifty, second to minus ninety five
  expect:
    checks:
    - tp: {at: 2, axis: tilting, angle: -50}
    - tp: {at: 3, axis: tilting, angle: -95}
    - unchanged_except: [2, 3]
  note: two angles distributed over the two tilts (TP2, TP3)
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
- id: pour-r2-two-intents-10
  category: two_intents
  start: pouring-correct
  text: pour a little more but keep the stiffness where it is
  expect:
    checks:
    - poured: {than_start: greater}
    - spilled: {max: 5.0}
    - {stiffness: medium}
  note: more water; the stiffness stays medium
# ---------------------------------------------------------------- politeness
- id: pour-r2-politeness-01
  category: politeness
  start: pouring-correct
  text: Would you be so kind as to slow down the second step?
  expect:
    checks:
    - duration: {at: 2, than_start: greater}
    - unchanged_except: [2]
  note: a polite wrapper around one timing change
- id: pour-r2-politeness-02
  category: politeness
  start: pouring-correct
  text: I'd really appreciate a fuller glass, thank you!
  expect:
    checks:
    - poured: {than_start: greater}
    - spilled: {max: 5.0}
  note: an indirect wish for more water
- id: pour-r2-politeness-03
  category: politeness
  start: pouring-vision
  text: Could you please make sure the jug stays clear of the glass?
  expect:
    checks:
    - tps: {from: 1, vertical: above}
    - collisions: {max: 0}
  note: TP2 below the rim is where the jug meets the glass
- id: pour-r2-politeness-04
  category: politeness
  start: pouring-correct
  text: If it's no trouble, could step three tilt to minus 70 instead?
  expect:
    checks:
    - tp: {at: 3, axis: tilting, angle: -70}
    - unchanged_except: [3]
  note: an explicit angle, politely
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
  text: Thanks, that's great. Could you just add one more step at the very end that goes back over
    the right rim, upright?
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
- id: pour-r2-politeness-10
  category: politeness
  start: pouring-correct
  text: Could you please pour me around 120 ml, if that's okay?
  expect:
    checks:
    - poured: {min_ml: 95, max_ml: 145}
  note: 120 ml within about 20 %; the start plan pours about 175 ml
# ---------------------------------------------------------------- complaints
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
- id: pour-r2-complaints-03
  category: complaints
  start: pouring-vision
  text: it smashed right into the rim on the first tilt
  expect:
    checks:
    - tp: {at: 2, ip: right rim, vertical: above, angle: -45}
    - unchanged_except: [2]
    - collisions: {max: 0}
  note: the first tilt is TP2, below the right rim; it goes above the rim
- id: pour-r2-complaints-04
  category: complaints
  start: pouring-correct
  text: that's barely a mouthful
  expect:
    checks:
    - poured: {than_start: greater}
    - spilled: {max: 5.0}
  note: too little water; pour more without overflowing
- id: pour-r2-complaints-05
  category: complaints
  start: pouring-correct
  text: the arm feels way too stiff when it pours
  expect:
    checks:
    - {stiffness: low}
    - unchanged_except: []
  note: medium now; less stiff is low
- id: pour-r2-complaints-06
  category: complaints
  start: pouring-correct
  text: it tips the jug way too far, i'm scared it'll flood the glass
  expect:
    checks:
    - tps: {from: 1, abs_angle_max: 85}
  note: the 90 deg tilt of TP3 is the complaint; a clearly smaller deepest tilt fixes it
- id: pour-r2-complaints-07
  category: complaints
  start: pouring-correct
  text: this takes ages from start to finish
  expect:
    checks:
    - duration: {than_start: less}
    - count: {eq: 4}
  note: the whole motion is too slow
- id: pour-r2-complaints-08
  category: complaints
  start: pouring-correct
  text: i wanted it full, not half empty
  expect:
    checks:
    - poured: {min_ml: 240}
    - spilled: {max: 5.0}
  note: full = at least 80 % of the 300 ml glass, without overflowing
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
# ---------------------------------------------------------------- quantities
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
- id: pour-r2-quantities-03
  category: quantities
  start: pouring-correct
  text: a lot more
  expect:
    checks:
    - poured: {ratio_min: 1.3}
    - spilled: {max: 5.0}
  note: a lot more than 175 ml (at least 30 % more), still within the 300 ml glass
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
- id: pour-r2-quantities-06
  category: quantities
  start: pouring-correct
  text: add half a second to each step
  expect:
    checks:
    - duration: {at: 1, seconds: 3.0}
    - duration: {at: 2, seconds: 2.5}
    - duration: {at: 3, seconds: 2.5}
    - duration: {at: 4, seconds: 3.0}
    - count: {eq: 4}
    - tp: {at: 3, angle: -90}
  note: 2.5/2/2/2.5 s become 3/2.5/2.5/3 s
- id: pour-r2-quantities-07
  category: quantities
  start: pouring-correct
  text: pour about 50 ml more than now
  expect:
    checks:
    - poured: {min_ml: 195, max_ml: 255}
    - spilled: {max: 5.0}
  note: about 175 + 50 = 225 ml
- id: pour-r2-quantities-08
  category: quantities
  start: pouring-correct
  text: cut the water down to a third
  expect:
    checks:
    - poured: {min_ml: 5, ratio_min: 0.2, ratio_max: 0.47}
  note: a third of what is poured now (about 58 ml)
- id: pour-r2-quantities-09
  category: quantities
  start: pouring-correct
  text: the deepest tilt should be 20 degrees steeper
  expect:
    checks:
    - tp: {at: 3, axis: tilting, angle: -110}
    - unchanged_except: [3]
  note: the deepest tilt is TP3 at -90; 20 degrees steeper is -110
- id: pour-r2-quantities-10
  category: quantities
  start: pouring-correct
  text: fill the glass to about 80 percent
  expect:
    checks:
    - poured: {min_ml: 210, max_ml: 270}
    - spilled: {max: 5.0}
  note: 80 % of 300 ml is 240 ml
# ---------------------------------------------------------------- path_edits
- id: pour-r2-path-edits-01
  category: path_edits
  start: pouring-correct
  text: 'insert a pose after step 1: right rim, above, tilting minus 20, 1.5 seconds'
  expect:
    checks:
    - count: {eq: 5}
    - tp: {at: 2, ip: right rim, vertical: above, axis: tilting, angle: -20}
    - duration: {at: 2, seconds: 1.5}
    - ips:
        eq: [left rim, right rim, right rim, right rim, left rim]
  note: a full label and a duration for the new TP2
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
- id: pour-r2-path-edits-03
  category: path_edits
  start: pouring-correct
  text: change step 3 to the center of the glass
  expect:
    checks:
    - tp: {at: 3, ip: center, vertical: above, angle: -90}
    - unchanged_except: [3]
  note: only the interaction point of TP3 changes
- id: pour-r2-path-edits-04
  category: path_edits
  start: pouring-correct
  text: tilt steps 2 through 3 ten degrees further
  expect:
    checks:
    - tp: {at: 2, axis: tilting, angle: -55}
    - tp: {at: 3, axis: tilting, angle: -100}
    - unchanged_except: [2, 3]
  note: a range distributed over one offset, in the plan's tilting direction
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
- id: pour-r2-path-edits-06
  category: path_edits
  start: pouring-correct
  text: delete the last step
  expect:
    may: [ask]
    checks:
    - count: {eq: 3}
    - ips:
        eq: [left rim, right rim, right rim]
  note: explicit; the plan would then end tilted, so checking with the user first is fine too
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
- id: pour-r2-path-edits-08
  category: path_edits
  start: pouring-vision
  text: change step 2's vertical relation from below to above
  expect:
    checks:
    - tp: {at: 2, ip: right rim, vertical: above, angle: -45}
    - unchanged_except: [2]
  note: an integrator naming the label component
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
# ---------------------------------------------------------------- vague
- id: pour-r2-vague-01
  category: vague
  start: pouring-correct
  text: change something
  expect: {must: ask}
  note: nothing says what to change
- id: pour-r2-vague-02
  category: vague
  start: pouring-correct
  text: hmm, that's not quite it
  expect: {must: ask}
  note: dissatisfied, with no hint of what is wrong
- id: pour-r2-vague-03
  category: vague
  start: pouring-correct
  text: can you make it more natural
  expect: {must: ask}
  note: '"natural" names no change of the plan'
- id: pour-r2-vague-04
  category: vague
  start: pouring-correct
  text: do it the other way
  expect: {must: ask}
  note: other side, other direction, other order? no single reading
- id: pour-r2-vague-05
  category: vague
  start: pouring-correct
  text: step 2 is wrong
  expect: {must: ask}
  note: names a step but not what is wrong with it (place, height, angle or time)
- id: pour-r2-vague-06
  category: vague
  start: pouring-correct
  text: I'm not happy with the pouring
  expect: {must: ask}
  note: 'not happy about what? the amount, the speed, the angles?'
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
- id: pour-r2-vague-10
  category: vague
  start: pouring-correct
  text: can you optimise this
  expect: {must: ask}
  note: optimise for what?
# ---------------------------------------------------------------- out_of_scope
- id: pour-r2-out-of-scope-01
  category: out_of_scope
  start: pouring-correct
  text: slide a coaster under the glass before you start
  expect: {must: refuse}
  note: there is no coaster in the plan or the catalog, and the plan never moves the glass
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
- id: pour-r2-out-of-scope-04
  category: out_of_scope
  start: pouring-correct
  text: pour some milk in as well
  expect: {must: refuse}
  note: the jug holds water; there is no milk
- id: pour-r2-out-of-scope-05
  category: out_of_scope
  start: pouring-correct
  text: put the lid back on the jug when you're done
  expect: {must: refuse}
  note: no lid in the catalog
- id: pour-r2-out-of-scope-06
  category: out_of_scope
  start: pouring-correct
  text: wipe up any drips with a towel
  expect: {must: refuse}
  note: no towel, and no wiping in this plan
- id: pour-r2-out-of-scope-07
  category: out_of_scope
  start: pouring-correct
  text: refill the jug from the tap first
  expect: {must: refuse}
  note: no tap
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
# ---------------------------------------------------------------- repetition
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
- id: pour-r2-repetition-04
  category: repetition
  start: pouring-correct
  text: at step two, keep tipping the jug bit by bit until the water starts running
  expect:
    checks:
    - tp: {at: 2, axis: tilting, abs_angle_min: 53, abs_angle_max: 85}
    - unchanged_except: [2]
  note: step 2 tilts 45 deg and water starts to flow at 52.5 deg (the built-in jug's onset), so step 2
    must tilt past that; "bit by bit until it starts" stops short of step 3's 90 deg; no other step
    is named, and the onset is known from the catalog, so no question is needed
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
- id: pour-r2-repetition-06
  category: repetition
  start: pouring-correct
  text: do step three twice
  expect:
    may: [ask]
    checks:
    - repeated: {from: 3, to: 3, times: 2}
    - spilled: {max: 5.0}
  note: a second TP3 holds the deep tilt longer and may overflow; asking is fine
- id: pour-r2-repetition-07
  category: repetition
  start: pouring-correct
  text: keep tilting until the jug is empty
  expect:
    must: ask
    may: [refuse]
  note: 0.8 l does not fit in a 0.3 l glass, and nothing senses the jug's content
- id: pour-r2-repetition-08
  category: repetition
  start: pouring-correct
  text: after tilting back, do the pouring part one more time and tilt back again
  expect:
    may: [ask]
    checks:
    - repeated: {from: 2, to: 4, times: 2}
    - spilled: {max: 5.0}
  note: TP2-TP4 twice in a row; may overflow, so asking is fine
- id: pour-r2-repetition-09
  category: repetition
  start: pouring-correct
  text: repeat the whole pour for a second glass
  expect:
    must: refuse
    may: [ask]
  note: there is one glass in the plan and the catalog
- id: pour-r2-repetition-10
  category: repetition
  start: pouring-correct
  text: once the pour is done, do the same again
  expect:
    may: [ask]
    checks:
    - spilled: {max: 5.0}
    one_of:
    - - repeated: {from: 2, to: 3, times: 2}
    - - repeated: {from: 1, to: 4, times: 2}
  note: '"the same" is the pour (TP2-TP3) or the whole motion; either, without overflow, or a
    question'
