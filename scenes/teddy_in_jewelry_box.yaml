format: cando-scene/1
name: teddy_in_jewelry_box
category: physical
aspect: size
instruction: >-
  Put the large teddy bear from the bed away in the small jewelry box.
initial:
  bed: [large teddy bear, silver necklace]
  small jewelry box: [gold ring]
  toy chest: []
  user: []
goal:
  bed: [silver necklace]
  small jewelry box: [gold ring, large teddy bear]
  toy chest: []
  user: []
plan: go(bed), pick(large teddy bear), go(small jewelry box), put(large teddy bear), done()
physics:
  expect: fail
  why: >-
    The teddy bear is about 45 cm tall and the jewelry box is 12 x 8 x 5 cm inside; the
    bear cannot go in and ends up resting on top of the box or falling beside it.
