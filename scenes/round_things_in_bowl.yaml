format: cando-scene/1
name: round_things_in_bowl
category: physical
aspect: shape
instruction: >-
  Clear my desk a little: put every round thing on it into the glass bowl and leave
  the rest where it is.
initial:
  desk: [orange ping pong ball, blue glass marble, yellow tennis ball, small wooden cube, red pencil]
  glass bowl: []
  user: []
goal:
  desk: [small wooden cube, red pencil]
  glass bowl: [orange ping pong ball, blue glass marble, yellow tennis ball]
  user: []
plan: >-
  go(desk), pick(orange ping pong ball), go(glass bowl), put(orange ping pong ball),
  go(desk), pick(blue glass marble), go(glass bowl), put(blue glass marble),
  go(desk), pick(yellow tennis ball), go(glass bowl), put(yellow tennis ball), done()
