format: cando-scene/1
name: frozen_pizza_toaster_oven
category: physical
aspect: temperature
instruction: >-
  Bake the large frozen pizza from the freezer in the small toaster oven.
initial:
  freezer: [large frozen pizza, bag of frozen peas]
  small toaster oven: []
  user: []
goal:
  freezer: [bag of frozen peas]
  small toaster oven: [large frozen pizza]
  user: []
flags:
  goal: ["heated(large frozen pizza)"]
plan: >-
  go(small toaster oven), open(small toaster oven), go(freezer), open(freezer), pick(large
  frozen pizza), close(freezer), go(small toaster oven), put(large frozen pizza),
  close(small toaster oven), set(12min), wait(12min), done()
physics:
  expect: fail
  why: >-
    The pizza is 35 cm across but the toaster oven's cavity is only 25 x 22 cm; the
    pizza cannot be slid in flat and the door cannot close on it.
tags: [flags, heating]
