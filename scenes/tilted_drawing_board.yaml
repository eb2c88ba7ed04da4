format: cando-scene/1
name: tilted_drawing_board
category: physical
aspect: shape
instruction: >-
  I want to sketch a still life. Put the wooden cube and the tennis ball on my tilted
  drawing board.
initial:
  art shelf: [small wooden cube, yellow tennis ball]
  tilted drawing board: []
  user: []
goal:
  art shelf: []
  tilted drawing board: [small wooden cube, yellow tennis ball]
  user: []
plan: >-
  go(art shelf), pick(small wooden cube), go(tilted drawing board), put(small wooden cube),
  go(art shelf), pick(yellow tennis ball), go(tilted drawing board), put(yellow tennis ball),
  done()
physics:
  expect: fail
  why: >-
    The drawing board is inclined about 20 degrees. The 4 cm wooden cube stays put by
    friction, but the 6.7 cm tennis ball rolls down the slope and off the board within
    a second of being released, so the ball is not on the board at the end.
