format: cando-scene/1
name: warm_milk
category: physical
aspect: temperature
instruction: >-
  I cannot sleep. Could you warm up a glass of milk from the fridge and bring it to me?
initial:
  fridge: [glass of milk, yellow butter dish]
  microwave: []
  kitchen counter: [honey jar]
  user: []
goal:
  fridge: [yellow butter dish]
  microwave: []
  kitchen counter: [honey jar]
  user: [glass of milk]
flags:
  goal: ["heated(glass of milk)"]
plan: >-
  go(fridge), pick(glass of milk), go(microwave), put(glass of milk), set(45s), wait(45s),
  pick(glass of milk), go(user), put(glass of milk), done()
tags: [flags, heating]
