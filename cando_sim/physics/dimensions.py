"""The dimensions of a built world, each named once (metres unless stated).

Where two parts of a world depend on one length (a bin's walls and the room its
footprint keeps for them; a bin's floor and the controls below it), both read it from
here. :mod:`.world` builds with these and re-exports the ones other modules import.
"""

from __future__ import annotations

# -- objects ------------------------------------------------------------------------
#: Objects start this far above their support and settle onto it, metres.
DROP_HEIGHT = 0.003
#: Radius of a spill's patch (a spill on a surface, or a level in a prop), metres.
PUDDLE_RADIUS = 0.07

# -- the room -----------------------------------------------------------------------
#: Half thickness of the room's walls, metres (they are drawn, not collided with).
WALL_THICKNESS = 0.05
#: Half height of the room's walls, metres: they stand on the floor.
WALL_HALF_HEIGHT = 1.2
#: The walls stand this far beyond the ring and its deepest place, metres.
ARENA_MARGIN = 0.8
#: A fixture on the ring is this much wider and deeper than what it is sized for (or its catalogue size), metres.
FIXTURE_MARGIN = 0.1

# -- fixtures with a top (tables, counters, seats) ----------------------------------
#: A top's region keeps this far inside its reachable strip: off its front and back (away) and its ends (along), metres.
SURFACE_INSET_AWAY, SURFACE_INSET_ALONG = 0.02, 0.03
#: Height above an open top (no ceiling) that still counts as on it, metres.
SURFACE_HEADROOM = 0.6
#: Half thickness of a tilted board on a top, metres.
TILT_BOARD_HALF = 0.01
#: Thickness of a counter top over a low shelf, and of a cavity's walls, metres.
CEILING_SLAB, CAVITY_WALL = 0.04, 0.02
#: A cavity's region keeps this far off its walls, metres.
CAVITY_INSET = 0.01
#: An appliance whose face leaves at least this much beside its cavity's mouth carries its dials
#: on a control panel there, as a microwave does on its right, metres; a narrower one on its top.
#: It is a dial's bracket (8 cm, controls.BRACKET_HALF) and a centimetre either side, so the
#: door's free edge swings clear of it.
CONTROL_PANEL_MIN = 0.10

# -- floor patches (a rug, a room) --------------------------------------------------
#: A surface thinner than this is a floor area (a rug, the ground), metres.
PATCH_HEIGHT = 0.05
#: Thickness of the slab drawn for a floor patch, metres: its top is the support.
PATCH_THICKNESS = 0.008
#: A floor patch's width and depth are kept within these (min, max), metres.
PATCH_WIDTH_RANGE, PATCH_DEPTH_RANGE = (1.2, 3.0), (1.0, 1.6)
#: A patch's region keeps this far off its back edge and its sides, metres.
PATCH_INSET = 0.05
#: Height above a floor patch that still counts as on it, metres: a room holds tall things.
PATCH_HEADROOM = 2.0

# -- bins (open-topped containers) --------------------------------------------------
#: Half thickness of a bin's walls, centred on its footprint's edges: their inner faces
#: stand this far inside it, and its footprint keeps that room beside its contents, metres.
BIN_WALL = 0.02
#: A drawer box's floor slab is centred at half the drawer's height, but at most this high, metres.
BIN_MAX_FLOOR_Z = 0.45
#: Half thickness of a bin's floor slab, metres: the contents rest this far above :func:`bin_floor_z`.
BIN_FLOOR_HALF = 0.01
#: Height of a drawer box's sides above its floor, at most, metres.
BIN_RIM = 0.12
#: Height above a bin's floor that still counts as in it, metres.
BIN_HEADROOM = 0.5
#: Room the open jaws need beside an object in a bin, metres.
JAW_CLEARANCE = 0.06
#: A bin's region stops this far inside its walls' inner faces, metres.
BIN_INSET = 0.01


def bin_floor_z(height: float) -> float:
    """Height of the centre of a drawer box's floor slab, for a drawer ``height`` tall, metres."""
    return min(BIN_MAX_FLOOR_Z, height * 0.5)


def open_bin_floor_z(height: float, basin: float | None = None) -> float:
    """Height of the centre of an open bin's floor slab, for a bin ``height`` tall, metres.

    Its rim is at its catalogue height, as in a home (a sink's at the counter's 0.90 m, a
    trash can's at 0.60 m), and its floor is its bottom, or ``basin`` (the catalogue's
    ``basin_m``) below the rim where the bin is a bowl set into a cabinet: a sink's is 0.20 m
    deep. A hand that cannot reach the floor of a deep bin lets go over it (a put), or
    cannot take what lies there (a pick, ``out_of_reach``).
    """
    depth = height if basin is None else float(basin)
    return max(height - depth, BIN_FLOOR_HALF)


# -- the user -----------------------------------------------------------------------
#: Height of the hand-over table in front of the user, metres.
HANDOVER_HEIGHT = 0.7
#: Depth of that table, metres: deep enough for a tray or a loaf.
HANDOVER_DEPTH = 0.5
#: The hand-over region keeps this far inside the table's edges, metres.
HANDOVER_INSET = 0.04
#: Height above the hand-over table that still counts as on it, metres.
HANDOVER_HEADROOM = 0.5
#: Depth behind the hand-over table where the person stands, at its middle, metres.
USER_ROOM = 0.4

# -- shelf fixtures (a fridge) ------------------------------------------------------
#: Height of the lowest shelf and the spacing between shelves, metres.
SHELF_BOTTOM, SHELF_SPACING, SHELF_MAX_SPACING = 0.25, 0.32, 0.55
#: A fridge's shelf stands this far above the tallest thing on the one below, metres: room for
#: a hand to take it out (the robot's level hand works where a hanging one has no room).
SHELF_ITEM_ROOM = 0.16
#: A shelf fixture has at least this many shelves.
SHELF_MIN_LEVELS = 3
#: A shelf fixture's top is this much more than a spacing above its top shelf, metres.
SHELF_ROOF_ROOM = 0.1
#: Half thickness of a shelf fixture's back, sides and roof, metres.
SHELF_WALL = 0.02
#: Half thickness of a shelf board, metres: what stands on it is this far above its centre.
SHELF_BOARD_HALF = 0.01
#: A shelf's region reaches this much less than a spacing above the board's top, metres.
SHELF_HEADROOM_GAP = 0.03
#: A shelf's region keeps this far off the fixture's sides (or the middle of two columns), metres.
SHELF_SIDE_INSET = 0.01
#: Depth of a shelf fixture, metres.
SHELF_FIXTURE_DEPTH = 0.55
#: A shelf column is at least this wide, and this much wider than what stands in it, metres.
SHELF_COLUMN_WIDTH, SHELF_COLUMN_ROOM = 0.35, 0.06
#: A shelf fixture is this much wider than its columns, metres.
SHELF_FRAME_ROOM = 0.04

# -- props (portable locations: a plate, a basket) and their stands -----------------
#: Height of the stand a free-standing prop location (plate, bowl) sits on, metres.
STAND_HEIGHT = 0.55
#: A stand is at least this wide and deep, and this much wider and deeper than its prop, metres.
STAND_MIN_SIDE, STAND_MARGIN_WIDTH, STAND_MARGIN_DEPTH = 0.45, 0.15, 0.1
#: A prop's region is this fraction of its half extents: contents keep off its rim.
PROP_REGION_SHRINK = 0.8
#: A prop grows at most this wide for its starting contents, metres (more rows instead).
PROP_MAX_WIDTH = 0.9
#: Room a grown prop keeps around its contents, metres.
PROP_ROOM = 0.06
#: Thickness of a prop's base plate, the surface its contents rest on, metres.
PROP_BASE_THICKNESS = 0.008
#: Half thickness of a prop's walls, metres.
PROP_WALL = 0.006
#: A prop's walls are at most this high (a deep box is drawn shallower), metres: the
#: fingers (FINGER_LENGTH) must reach its bottom with the arm above its rim.
PROP_MAX_RIM = 0.14
#: A prop whose walls would be no higher than this has none (a plate is its base), metres.
PROP_MIN_RIM = 0.01
#: Walls at least this high above a floor make a place a container: what is in it is inside
#: them. Lower lips (a dinner plate's) leave an open surface, metres.
WALLED_RIM = 0.03
#: A prop's region reaches at least this high above its base, metres.
PROP_MIN_HEADROOM = 0.3

# -- magnetic strips ----------------------------------------------------------------
#: The bar's half extents (x, -, z) and the depth of the strip's wall panel, metres.
STRIP_HALF, STRIP_PANEL_DEPTH = (0.006, 0.0, 0.025), 0.3
#: Half thickness of the wall panel, whose front face the bar is mounted on, metres.
STRIP_PANEL_HALF = 0.015
#: The panel rises this far above the bar's centre, metres.
STRIP_PANEL_ABOVE = 0.2
#: Height of the bar where a strip names none (``mount_height_m``), metres.
STRIP_MOUNT_Z = 1.3

# -- controls (knobs and drawers) ---------------------------------------------------
#: Controls sit at least this high on a front face, metres; on a shelf fixture, below its bottom shelf.
CONTROL_MIN_Z, CONTROL_SHELF_Z = 0.1, 0.13
#: The switch of a tall thing stands no higher than this above the floor, metres.
CONTROL_MAX_Z = 1.3
#: Controls sit this far below a top, metres (a fixture's, or a fixed object's).
CONTROL_BELOW_TOP = 0.12
#: A bin's controls sit this far below its floor slab's centre (:func:`open_bin_floor_z`), on the block under it,
#: metres.
CONTROL_BELOW_BIN_FLOOR = 0.07
#: A knob's bracket sticks out this far from the face to the dial's axis, metres.
BRACKET_REACH = 0.04
#: A drawer's front stands this far proud of the face it is on, metres.
DRAWER_STANDOFF = 0.002
