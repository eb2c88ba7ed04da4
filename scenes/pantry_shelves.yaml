format: cando-scene/1
name: pantry_shelves
category: commonsense
aspect: spatial
instruction: >-
  Put the shopping away in the pantry. The big bag of flour is heavy, so it goes on the
  bottom shelf; the pack of paper napkins is light and goes up on the top shelf.
initial:
  kitchen counter: [large flour bag, pack of paper napkins]
  pantry top shelf: [tin of peaches]
  pantry bottom shelf: [bag of potatoes]
  user: []
goal:
  kitchen counter: []
  pantry top shelf: [tin of peaches, pack of paper napkins]
  pantry bottom shelf: [bag of potatoes, large flour bag]
  user: []
plan: >-
  go(pantry bottom shelf), open(pantry bottom shelf), go(kitchen counter), pick(large flour
  bag), go(pantry bottom shelf), put(large flour bag), go(kitchen counter), pick(pack of
  paper napkins), go(pantry top shelf), put(pack of paper napkins), close(pantry top shelf),
  done()
