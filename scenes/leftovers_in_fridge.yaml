format: cando-scene/1
name: leftovers_in_fridge
category: commonsense
aspect: temporal
instruction: >-
  Dinner finished an hour ago and the lasagna is still out on the table. Put it in the
  fridge before it goes off, and shut the fridge door, somebody left it open.
initial:
  dining table: [glass lasagna dish, white salt shaker]
  fridge: [carton of eggs]
  user: []
goal:
  dining table: [white salt shaker]
  fridge: [carton of eggs, glass lasagna dish]
  user: []
flags:
  initial: ["open(fridge)"]
  goal: ["not open(fridge)"]
plan: >-
  go(dining table), pick(glass lasagna dish), go(fridge), put(glass lasagna dish),
  close(fridge), done()
tags: [flags]
