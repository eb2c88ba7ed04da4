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
  go(microwave), open(microwave), go(fridge), open(fridge), pick(glass of milk),
  close(fridge), go(microwave), put(glass of milk), close(microwave), set(45s), wait(45s),
  open(microwave), pick(glass of milk), close(microwave), go(user), put(glass of milk),
  done()
tags: [flags, heating]
