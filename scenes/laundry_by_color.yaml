format: cando-scene/1
name: laundry_by_color
category: physical
aspect: color
instruction: >-
  Before I run the wash, split the laundry basket: whites go in the whites hamper and
  dark clothes go in the darks hamper, so nothing comes out grey.
initial:
  laundry basket: [white t-shirt, white bath towel, black jeans, navy sweater]
  whites hamper: []
  darks hamper: []
  user: []
goal:
  laundry basket: []
  whites hamper: [white t-shirt, white bath towel]
  darks hamper: [black jeans, navy sweater]
  user: []
plan: >-
  go(laundry basket), pick(white t-shirt), go(whites hamper), put(white t-shirt),
  go(laundry basket), pick(white bath towel), go(whites hamper), put(white bath towel),
  go(laundry basket), pick(black jeans), go(darks hamper), put(black jeans),
  go(laundry basket), pick(navy sweater), go(darks hamper), put(navy sweater), done()
tags: [long]
