format: cando-scene/1
name: green_pear
category: physical
aspect: color
instruction: >-
  I like my pears crisp rather than soft. Pass me the green one from the fruit bowl.
initial:
  fruit bowl: [green pear, yellow pear, red apple]
  kitchen counter: [brown bread loaf]
  user: []
goal:
  fruit bowl: [yellow pear, red apple]
  kitchen counter: [brown bread loaf]
  user: [green pear]
plan: go(fruit bowl), pick(green pear), go(user), put(green pear), done()
