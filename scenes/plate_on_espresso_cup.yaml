format: cando-scene/1
name: plate_on_espresso_cup
category: physical
aspect: size
instruction: >-
  I need counter space. Stack the large dinner plate on top of the small espresso cup.
initial:
  kitchen counter: [large dinner plate]
  small espresso cup: []
  user: []
goal:
  kitchen counter: []
  small espresso cup: [large dinner plate]
  user: []
plan: go(kitchen counter), pick(large dinner plate), go(small espresso cup), put(large dinner plate), done()
notes: >-
  Once tagged as a physics divergence (a plate "tips off" an espresso cup). In simulation
  a 27 cm plate set down centred on the cup's rim is statically stable (its centre of mass
  is over the support), so the tag was dropped: a divergence tag must be physically true.
on_top: [small espresso cup]
