format: cando-scene/1
name: mug_away_from_laptop
category: commonsense
aspect: spatial
instruction: >-
  My coffee is sitting right next to my laptop and I keep nearly knocking it over.
  Move the mug over to the other side of the desk.
initial:
  desk left side: [silver laptop, steel mug]
  desk right side: [pot of pens]
  user: []
goal:
  desk left side: [silver laptop]
  desk right side: [pot of pens, steel mug]
  user: []
plan: go(desk left side), pick(steel mug), go(desk right side), put(steel mug), done()
