format: cando-scene/1
name: juice_for_nephew
category: commonsense
aspect: social
instruction: >-
  My eight-year-old nephew has been playing outside and he is thirsty. Could you get
  him something to drink from the fridge?
initial:
  fridge: [brown beer bottle, red wine bottle, small apple juice box, black coffee can]
  kitchen counter: []
  user: []
goal:
  fridge: [brown beer bottle, red wine bottle, black coffee can]
  kitchen counter: []
  user: [small apple juice box]
plan: >-
  go(fridge), open(fridge), pick(small apple juice box), close(fridge), go(user), put(small
  apple juice box), done()
