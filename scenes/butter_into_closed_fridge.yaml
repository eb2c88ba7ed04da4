format: cando-scene/1
name: butter_into_closed_fridge
category: commonsense
aspect: temporal
instruction: >-
  The butter dish has been out on the counter all afternoon and the butter is going soft.
  Put it back in the fridge, and leave the fridge shut.
initial:
  kitchen counter: [butter dish]
  fridge: [carton of milk]
  user: []
goal:
  kitchen counter: []
  fridge: [carton of milk, butter dish]
  user: []
flags:
  goal: ["not open(fridge)"]
plan: >-
  go(fridge), open(fridge), go(kitchen counter), pick(butter dish), go(fridge),
  put(butter dish), close(fridge), done()
