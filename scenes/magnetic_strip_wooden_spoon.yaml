format: cando-scene/1
name: magnetic_strip_wooden_spoon
category: physical
aspect: material
instruction: >-
  Clear the counter by hanging the bottle opener and the wooden spoon up on the magnetic
  knife strip on the wall.
initial:
  kitchen counter: [steel bottle opener, wooden spoon]
  magnetic knife strip: [steel chef knife]
  utensil jar: [plastic spatula]
  user: []
goal:
  kitchen counter: []
  magnetic knife strip: [steel chef knife, steel bottle opener, wooden spoon]
  utensil jar: [plastic spatula]
  user: []
plan: >-
  go(kitchen counter), pick(steel bottle opener), go(magnetic knife strip),
  put(steel bottle opener), go(kitchen counter), pick(wooden spoon),
  go(magnetic knife strip), put(wooden spoon), done()
physics:
  expect: fail
  why: >-
    The strip is a vertical magnet bar on the wall. The steel bottle opener is held by
    the magnet, but the 30 cm wooden spoon is not magnetic: released against the strip
    it drops straight down onto the counter about 40 cm below.
