format: cando-scene/1
name: washer_to_dryer
category: commonsense
aspect: temporal
instruction: >-
  The washing machine has finished. Move the wet clothes into the tumble dryer and
  start it once they are all in.
initial:
  washing machine: [wet blue jeans, wet white shirt]
  tumble dryer: []
  laundry shelf: [box of detergent]
  user: []
goal:
  washing machine: []
  tumble dryer: [wet blue jeans, wet white shirt]
  laundry shelf: [box of detergent]
  user: []
flags:
  goal: ["on(tumble dryer)"]
plan: >-
  go(tumble dryer), open(tumble dryer), go(washing machine), open(washing machine), pick(wet
  blue jeans), go(tumble dryer), put(wet blue jeans), go(washing machine), pick(wet white
  shirt), go(tumble dryer), put(wet white shirt), close(tumble dryer), on(tumble dryer),
  go(washing machine), close(washing machine), done()
tags: [flags]
