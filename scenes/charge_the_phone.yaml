format: cando-scene/1
name: charge_the_phone
category: commonsense
aspect: functionality
instruction: >-
  My phone is nearly flat and I need it for a call later. Can you get it charging?
initial:
  sofa: [black smartphone, grey tv remote]
  wireless charging pad: []
  bookshelf: [green paperback book]
  user: []
goal:
  sofa: [grey tv remote]
  wireless charging pad: [black smartphone]
  bookshelf: [green paperback book]
  user: []
plan: go(sofa), pick(black smartphone), go(wireless charging pad), put(black smartphone), done()
