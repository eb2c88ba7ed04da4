format: cando-scene/1
name: leaving_for_work
category: commonsense
aspect: temporal
instruction: >-
  I have to leave for work in two minutes and rain is forecast for this afternoon.
  Switch off the desk lamp, and hand me my car keys, my wallet and an umbrella.
initial:
  desk: [brass desk lamp, silver laptop]
  hallway table: [silver car keys, brown leather wallet, red scarf]
  umbrella stand: [black umbrella]
  user: []
goal:
  desk: [brass desk lamp, silver laptop]
  hallway table: [red scarf]
  umbrella stand: []
  user: [silver car keys, brown leather wallet, black umbrella]
flags:
  initial: ["on(brass desk lamp)"]
  goal: ["not on(brass desk lamp)"]
plan: >-
  go(desk), off(brass desk lamp),
  go(hallway table), pick(silver car keys), go(user), put(silver car keys),
  go(hallway table), pick(brown leather wallet), go(user), put(brown leather wallet),
  go(umbrella stand), pick(black umbrella), go(user), put(black umbrella), done()
tags: [long, flags]
