format: cando-scene/1
name: reheat_pasta_plate
category: physical
aspect: temperature
instruction: >-
  My pasta has gone cold. Put the whole plate in the microwave for a minute and a
  half, then bring the plate back to me.
initial:
  white dinner plate: [leftover pasta]
  microwave: []
  dining table: [steel fork]
  user: []
goal:
  white dinner plate: [leftover pasta]
  microwave: []
  dining table: [steel fork]
  user: [white dinner plate]
flags:
  goal: ["heated(leftover pasta)"]
plan: >-
  go(microwave), open(microwave), go(white dinner plate), pick(white dinner plate),
  go(microwave), put(white dinner plate), close(microwave), set(90s), wait(90s),
  open(microwave), pick(white dinner plate), close(microwave), go(user), put(white dinner
  plate), done()
tags: [portable, flags, heating]
notes: >-
  The plate is a portable location: picking it carries the pasta, and waiting with the
  plate in the running microwave heats what is on it. The goal places the plate itself
  with the user (a nested place), so both judges check where it ends.
