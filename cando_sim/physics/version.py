"""The version of the physics: bumped on every change to dynamics or judging.

Results record it (``cando run --json``, ``cando judge --json``, every eval row), so a
number is never compared across physics that judged differently. History:

* 1: contact primitives for every verb, the pose-and-contact predicates (stop 10).
* 2: the physical judge: strict regions and supports, upright rule, settling before every
  check, physics executed independently of the symbolic verdict, flags read from joints.
* 3: primitive fixes from the re-measure: a put keeps the released fingers inside a prop's
  inner walls (round ones as circles) and keeps clear of neighbours by their outlines (a
  floor lamp by where it stands, not its centre); with no room beside a neighbour taller
  than ``DROP_INTO_MAX`` it is a ``precondition`` (so is operating with a full hand there);
  a thing that falls from the jaws during a later verb is a ``drop`` at that step; a
  carried prop is judged to pour by its mouth, not its base; the judge counts a thing
  wedged against a container's inner walls as in it.
* 4: nested places: a prop that starts in another place (a tray on the counter) is built
  there, and the judge places props as it places objects (on their own stand, held, or in
  a place), so a pick or put of a prop is checked like an object's; ``go`` to a prop that
  was moved drives to the fixed place it stands in now, not to its stand.
* 5: robot profiles and real masses and heights: the robot is a profile's (``stretch3`` by
  default, ``ideal`` as an upper bound), whose payload, gripper aperture and hand heights a
  pick, a put and a switch are checked against (``too_heavy``, ``too_wide``,
  ``out_of_reach``); masses are the catalogue's with no cap (a prop's too); support heights
  are never cut down to 1.1 m; wall-mounted cupboards (``mount_height_m``) are built at
  their height, open at the front.
* 6: physical doors: a fixture that opens at its front (a container whose articulation is
  a ``door``: a fridge, a cupboard, a pantry; an appliance with a door and a ``cavity_m``) is
  a cavity behind a hinged door that collides with what the hand carries (``blocked``);
  ``open``/``close`` swing it by its handle, the robot walking round the hinge, or push it
  shut with a full hand; the verdict reads its hinge (``DOOR_OPEN_RAD``); a heater with a
  door does not run open; the ring keeps room for a door's swing; a hand under a roof or a
  shelf rises as high as the room there allows; every catalogue thing's mass is its cited one.
* 7: furniture built from its parts (a table's top on legs, a chair's backrest, a sofa's
  arms and back, a bed's headboard, open shelving, a base unit's carcass): every part
  collides, contents start clear of backrests and arms; fixtures wear their material's
  texture; a wall-mounted surface (a towel hook) at its mount height; a bookcase's contents on
  its middle board; an open bin's rim at its catalogue height, its floor 12 cm below; a
  fixture's drawer under its top, any other a base unit's top drawer (0.72 m).
  Physical drawers (a box on a slide in a carcass, pulled out and pushed in by its handle,
  its contents riding in it) and lids (hinged on a bin's rim, lifted through their arc by a
  handle bar): shut, they stop what the hand carries in (``blocked``); the verdict reads the
  slide (``DRAWER_OPEN_M``) and the hinge (``LID_OPEN_RAD``).
* 8: countertop fixtures (a toaster, a bread bin, a knife block: catalogue ``stands_on``)
  stand on the surface they name, a base unit under a 0.90 m worktop, not on the floor.
* 9: the level hand: the microwave stands on a counter, a 21 cm cavity behind a hinged door
  with its dials on a panel beside it; where a hanging hand has no room (``TOP_DOWN_ROOM``)
  the pick, told where the plan puts the thing next, turns the wrist a quarter turn and takes
  it from the front, and the put slides it in under the roof; a motion stopped by a closed
  door is ``blocked`` whatever else it touches; a raised fixture's door handle and span are
  in world heights.
* 10: the real wrist: the hand hangs from a pitch axis below the beam, as Stretch 3's dex
  wrist does (the grip 0.226 m below the beam, its fingertips 0.316 m; level, 0.165 m ahead
  of the beam's end), so a hanging hand needs 0.362 m of room, more over a tall thing (the
  release's 30-32 cm fridge shelves are worked level; a bookcase's boards are set for it), and
  reaches 0.276 m below a bin's rim; an open bin's floor is its bottom (a sink's bowl 0.20 m
  deep), a put lets go over a deeper one and a pick of what lies deeper is ``out_of_reach``;
  a pour tips the container in place about the pitch axis; a door grasp that closes on
  nothing reaches again for the handle; a level hand is backed off and turned away before
  the base walks round a door.
* 11: only a thing that holds a liquid pours: an object with a catalogue ``fill`` (a kettle's
  water, a coffee jar's coffee), a portable place the scene fills (a pan of oil), or what a
  pour filled; pouring with anything else (a spray bottle, a sponge, an empty cup) fails as
  ``no_liquid`` before the hand moves.
* 12: a spill is a patch of thin pieces, and a wipe takes up those under the held tool's
  contact footprint, read from its contacts with the surface while it sweeps; the spill is
  wiped when the tool took up ``WIPE_MIN_FRACTION`` of it, and a tool that never touched the
  surface wipes nothing; the strokes stay on the surface; results carry ``physical.liquids``.
* 13: liquids pour in physics: in its vessel a liquid is a volume with a level surface (its
  weight in the vessel's body), and what stands above the vessel's outlet (its rim's lowest
  point, or a spout's end) runs out at a weir's (a spout's) rate as spheres that fall, land
  and settle by contacts alone; a pour is judged by where they land; vessels are hollow
  where something pours, a frying pan's walls flare, the wrist rolls (Stretch 3's dex
  wrist), and a tool that wipes is taken by its upper part.
"""

PHYSICS_VERSION = 13
