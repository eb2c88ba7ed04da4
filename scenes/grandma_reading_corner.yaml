format: cando-scene/1
name: grandma_reading_corner
category: commonsense
aspect: social
instruction: >-
  Grandma has settled on the couch and wants to read for a while. It is getting dark,
  so switch on the lamp beside her and bring her the reading glasses and the newspaper.
initial:
  bedside table: [round reading glasses, white alarm clock]
  coffee table: [folded newspaper, glass ashtray]
  couch corner: [tall floor lamp]
  user: []
goal:
  bedside table: [white alarm clock]
  coffee table: [glass ashtray]
  couch corner: [tall floor lamp]
  user: [round reading glasses, folded newspaper]
flags:
  goal: ["on(tall floor lamp)"]
plan: >-
  go(bedside table), pick(round reading glasses), go(user), put(round reading glasses),
  go(coffee table), pick(folded newspaper), go(user), put(folded newspaper),
  go(couch corner), on(tall floor lamp), done()
tags: [flags]
