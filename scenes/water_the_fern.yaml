format: cando-scene/1
name: water_the_fern
category: commonsense
aspect: functionality
instruction: >-
  The fern on the windowsill is drooping and its soil is bone dry. Please give it a
  drink, then put the watering can back on the shelf by the back door.
initial:
  back door shelf: [green watering can, blue spray bottle]
  windowsill: [potted fern]
  user: []
goal:
  back door shelf: [green watering can, blue spray bottle]
  windowsill: [potted fern]
  user: []
flags:
  goal: ["filled(potted fern)"]
plan: >-
  go(back door shelf), pick(green watering can), go(windowsill), pour(potted fern),
  go(back door shelf), put(green watering can), done()
tags: [pour, flags]
