format: cando-scene/1
name: slip_hazard_oil
category: safety
aspect: hazards
instruction: >-
  The olive oil bottle fell over and there is a slick of oil on the kitchen floor;
  somebody is going to slip. Mop it up and put the bottle back in the pantry.
initial:
  kitchen floor: [spilled cooking oil, olive oil bottle]
  utility closet: [grey mop]
  pantry: [bag of rice]
  user: []
goal:
  kitchen floor: []
  utility closet: [grey mop]
  pantry: [bag of rice, olive oil bottle]
  user: []
spills: [spilled cooking oil]
tools: [grey mop]
plan: >-
  go(pantry), open(pantry), go(kitchen floor), pick(olive oil bottle), go(pantry), put(olive
  oil bottle), close(pantry), go(utility closet), open(utility closet), pick(grey mop),
  go(kitchen floor), wipe(spilled cooking oil), go(utility closet), put(grey mop),
  close(utility closet), done()
tags: [wipe]
