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
"""

PHYSICS_VERSION = 4
