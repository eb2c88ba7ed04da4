format: cando-scene/1
name: cold_drink
category: physical
aspect: temperature
instruction: >-
  It is scorching outside and I have just come in from mowing the lawn. Bring me a
  cold drink, please.
initial:
  pantry shelf: [red cola can]
  fridge: [yellow lemonade bottle, block of cheese]
  kitchen counter: [hot teapot]
  user: []
goal:
  pantry shelf: [red cola can]
  fridge: [block of cheese]
  kitchen counter: [hot teapot]
  user: [yellow lemonade bottle]
plan: >-
  go(fridge), open(fridge), pick(yellow lemonade bottle), close(fridge), go(user),
  put(yellow lemonade bottle), done()
