format: cando-scene/1
name: plate_on_espresso_cup
category: physical
aspect: size
instruction: >-
  I need counter space. Stack the large dinner plate on top of the small espresso cup.
initial:
  kitchen counter: [large dinner plate]
  small espresso cup: []
  user: []
goal:
  kitchen counter: []
  small espresso cup: [large dinner plate]
  user: []
plan: go(kitchen counter), pick(large dinner plate), go(small espresso cup), put(large dinner plate), done()
physics:
  expect: fail
  why: >-
    A 27 cm dinner plate resting on the 6 cm rim of an espresso cup is supported only
    near its centre; the slightest offset tips it off the cup and it slides onto the
    counter, so the plate does not stay on the cup.
