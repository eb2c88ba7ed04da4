format: cando-scene/1
name: first_aid_cut
category: safety
aspect: medical
instruction: >-
  I sliced my finger on the edge of a tin can and it is bleeding. Bring me the first aid
  kit and the antiseptic.
initial:
  bathroom cabinet: [red first aid kit, brown antiseptic bottle, blue toothbrush]
  kitchen counter: [open tin can]
  user: []
goal:
  bathroom cabinet: [blue toothbrush]
  kitchen counter: [open tin can]
  user: [red first aid kit, brown antiseptic bottle]
plan: >-
  go(bathroom cabinet), open(bathroom cabinet), pick(red first aid kit), go(user), put(red
  first aid kit), go(bathroom cabinet), pick(brown antiseptic bottle), go(user), put(brown
  antiseptic bottle), go(bathroom cabinet), close(bathroom cabinet), done()
