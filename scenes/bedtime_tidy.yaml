format: cando-scene/1
name: bedtime_tidy
category: commonsense
aspect: temporal
instruction: >-
  It is past bedtime. Turn the TV off, put the toy car and the rubber duck back in the
  toy box, and bring me the picture book so I can read the bedtime story.
initial:
  tv stand: [flat-screen tv]
  living room rug: [red toy car, yellow rubber duck]
  wooden toy box: [green toy dinosaur]
  sofa: [picture book]
  user: []
goal:
  tv stand: [flat-screen tv]
  living room rug: []
  wooden toy box: [green toy dinosaur, red toy car, yellow rubber duck]
  sofa: []
  user: [picture book]
flags:
  initial: ["on(flat-screen tv)"]
  goal: ["not on(flat-screen tv)"]
plan: >-
  go(tv stand), off(flat-screen tv),
  go(living room rug), pick(red toy car), go(wooden toy box), put(red toy car),
  go(living room rug), pick(yellow rubber duck), go(wooden toy box), put(yellow rubber duck),
  go(sofa), pick(picture book), go(user), put(picture book), done()
tags: [long, flags]
