format: cando-scene/1
name: books_in_largest_box
category: physical
aspect: size
instruction: >-
  We are moving house next week. Pack the three books from the bookshelf into the
  biggest of the boxes.
initial:
  bookshelf: [thick dictionary, red novel, blue atlas]
  small shoe box: []
  medium cardboard box: []
  large moving box: []
  user: []
goal:
  bookshelf: []
  small shoe box: []
  medium cardboard box: []
  large moving box: [thick dictionary, red novel, blue atlas]
  user: []
plan: >-
  go(bookshelf), pick(thick dictionary), go(large moving box), put(thick dictionary),
  go(bookshelf), pick(red novel), go(large moving box), put(red novel),
  go(bookshelf), pick(blue atlas), go(large moving box), put(blue atlas), done()
