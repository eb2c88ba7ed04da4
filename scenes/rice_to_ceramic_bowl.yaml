format: cando-scene/1
name: rice_to_ceramic_bowl
category: physical
aspect: material
instruction: >-
  Warm up my leftover rice in the microwave. It is in the steel lunch box, and metal
  must not go in the microwave, so move the rice into the ceramic bowl first.
initial:
  steel lunch box: [cooked rice]
  ceramic bowl: []
  microwave: []
  user: []
goal:
  steel lunch box: []
  ceramic bowl: [cooked rice]
  microwave: []
  user: []
flags:
  goal: ["heated(cooked rice)"]
plan: >-
  go(microwave), open(microwave), go(steel lunch box), pick(cooked rice), go(ceramic bowl),
  put(cooked rice), pick(ceramic bowl), go(microwave), put(ceramic bowl), close(microwave),
  set(2min), wait(2min), done()
tags: [portable, flags, heating]
notes: >-
  Heating works through the portable bowl standing in the switched-on microwave; the
  rice itself stays in the bowl. Where the bowl stands is not part of the goal.
