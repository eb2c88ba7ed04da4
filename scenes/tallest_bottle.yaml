format: cando-scene/1
name: tallest_bottle
category: physical
aspect: height
instruction: >-
  Hand me the tallest of the bottles on the kitchen shelf.
initial:
  kitchen shelf: [short green soda bottle, medium clear water bottle, tall blue bottle]
  kitchen counter: [red kitchen timer]
  user: []
goal:
  kitchen shelf: [short green soda bottle, medium clear water bottle]
  kitchen counter: [red kitchen timer]
  user: [tall blue bottle]
plan: go(kitchen shelf), pick(tall blue bottle), go(user), put(tall blue bottle), done()
