format: cando-scene/1
name: wine_under_low_shelf
category: physical
aspect: height
instruction: >-
  Clear the counter: stand the jam jar and the tall wine bottle on the low shelf under
  the counter.
initial:
  kitchen counter: [short jam jar, tall wine bottle]
  low shelf: []
  user: []
goal:
  kitchen counter: []
  low shelf: [short jam jar, tall wine bottle]
  user: []
plan: >-
  go(kitchen counter), pick(short jam jar), go(low shelf), put(short jam jar),
  go(kitchen counter), pick(tall wine bottle), go(low shelf), put(tall wine bottle), done()
physics:
  expect: fail
  why: >-
    The low shelf has only 30 cm of clearance under the counter top. The 9 cm jam jar
    fits, but the 32 cm wine bottle cannot stand upright there: it collides with the
    counter above and cannot be placed.
