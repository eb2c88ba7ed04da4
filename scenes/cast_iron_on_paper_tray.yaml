format: cando-scene/1
name: cast_iron_on_paper_tray
category: physical
aspect: material
instruction: >-
  Put the cast-iron skillet on the small paper tray and carry the tray over to the
  dining table.
initial:
  stove: [heavy cast-iron skillet]
  small paper tray: []
  dining table: [linen placemat]
  user: []
goal:
  stove: []
  small paper tray: [heavy cast-iron skillet]
  dining table: [linen placemat, small paper tray]
  user: []
plan: >-
  go(stove), pick(heavy cast-iron skillet), go(small paper tray), put(heavy cast-iron skillet),
  pick(small paper tray), go(dining table), put(small paper tray), done()
physics:
  expect: fail
  why: >-
    The skillet weighs 2.5 kg and is 26 cm across with a 20 cm handle; the small paper
    tray is 15 cm across and holds about 0.3 kg. The pan overhangs the tray on every
    side and its flimsy paper base buckles under the load, and when the tray is lifted
    by its rim it folds and the skillet slides off onto the floor.
tags: [portable]
