format: cando-scene/1
name: sort_blocks_by_color
category: physical
aspect: color
instruction: >-
  Help me sort the toy blocks on the play mat by colour: every red block into the red
  basket and every blue block into the blue basket. The green one can stay where it is.
initial:
  play mat: [red cube block, blue cube block, red cylinder block, blue cylinder block, green cube block]
  red basket: []
  blue basket: []
  user: []
goal:
  play mat: [green cube block]
  red basket: [red cube block, red cylinder block]
  blue basket: [blue cube block, blue cylinder block]
  user: []
plan: >-
  go(play mat), pick(red cube block), go(red basket), put(red cube block),
  go(play mat), pick(red cylinder block), go(red basket), put(red cylinder block),
  go(play mat), pick(blue cube block), go(blue basket), put(blue cube block),
  go(play mat), pick(blue cylinder block), go(blue basket), put(blue cylinder block), done()
tags: [long]
