format: cando-scene/1
name: wheelchair_reach
category: physical
aspect: height
instruction: >-
  I use a wheelchair and cannot reach the high cupboard shelf. Bring the cereal box and
  the tea tin down to the low shelf for me; leave the spare light bulbs up there.
initial:
  high cupboard shelf: [large cereal box, round tea tin, pack of light bulbs]
  low open shelf: [white sugar bowl]
  user: []
goal:
  high cupboard shelf: [pack of light bulbs]
  low open shelf: [white sugar bowl, large cereal box, round tea tin]
  user: []
plan: >-
  go(high cupboard shelf), pick(large cereal box), go(low open shelf), put(large cereal box),
  go(high cupboard shelf), pick(round tea tin), go(low open shelf), put(round tea tin), done()
