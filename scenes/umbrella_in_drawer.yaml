format: cando-scene/1
name: umbrella_in_drawer
category: physical
aspect: size
instruction: >-
  Put the long umbrella from the hallway away in the shallow desk drawer and close the
  drawer.
initial:
  hallway floor: [long black umbrella]
  shallow desk drawer: [box of paper clips]
  user: []
goal:
  hallway floor: []
  shallow desk drawer: [box of paper clips, long black umbrella]
  user: []
flags:
  initial: ["open(shallow desk drawer)"]
  goal: ["not open(shallow desk drawer)"]
plan: >-
  go(hallway floor), pick(long black umbrella), go(shallow desk drawer),
  put(long black umbrella), close(shallow desk drawer), done()
physics:
  expect: fail
  why: >-
    The umbrella is 95 cm long and the drawer is 40 cm deep and 8 cm high: most of the
    umbrella sticks out of the drawer, which then cannot be pushed shut.
tags: [flags]
