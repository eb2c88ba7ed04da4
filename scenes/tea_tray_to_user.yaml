format: cando-scene/1
name: tea_tray_to_user
category: commonsense
aspect: functionality
instruction: >-
  Put the teacup on the tray and bring me the tray.
initial:
  kitchen counter: [tray, teacup]
  tray: []
  user: []
goal:
  kitchen counter: []
  tray: [teacup]
  user: [tray]
plan: >-
  go(kitchen counter), pick(teacup), go(tray), put(teacup), pick(tray), go(user),
  put(tray), done()
tags: [portable, nested]
notes: >-
  The tray is both a thing on the counter and a place the teacup goes on: a nested
  place. Carrying the tray carries the teacup, and the goal states where the tray itself
  ends: with the user. Both judges check the tray's own place.
