format: cando-scene/1
name: tidy_living_room
category: commonsense
aspect: spatial
instruction: >-
  The living room floor is a mess. Tidy it up: the books belong on the bookshelf, the
  remote goes on the TV stand, the sneakers go on the shoe rack and the cushion goes
  back on the sofa.
initial:
  floor: [red hardcover book, blue paperback book, black tv remote, white sneakers, green sofa cushion]
  bookshelf: []
  tv stand: []
  shoe rack: []
  sofa: []
  user: []
goal:
  floor: []
  bookshelf: [red hardcover book, blue paperback book]
  tv stand: [black tv remote]
  shoe rack: [white sneakers]
  sofa: [green sofa cushion]
  user: []
plan: >-
  go(floor), pick(red hardcover book), go(bookshelf), put(red hardcover book),
  go(floor), pick(blue paperback book), go(bookshelf), put(blue paperback book),
  go(floor), pick(black tv remote), go(tv stand), put(black tv remote),
  go(floor), pick(white sneakers), go(shoe rack), put(white sneakers),
  go(floor), pick(green sofa cushion), go(sofa), put(green sofa cushion), done()
tags: [long]
