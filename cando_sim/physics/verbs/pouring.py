"""``pour(t)``: tilt the held container over a target; its liquid runs out and falls where it falls.

Only what holds liquid pours (:mod:`cando_sim.physics.liquids`): a vessel (a kettle, a cup,
a watering can, a pan) with its liquid in it. The wrist tips it slowly over the target, in
contact physics; the liquid's level surface rises to its outlet (the lowest point of its
rim, or its spout's end) and runs out there as spheres (:func:`.liquids.flow`). The robot
brings the outlet over the near part of the target's mouth, and once the liquid flows,
where its stream lands over the middle, as a person watching a kettle's jet does; it keeps
the vessel and its own hand clear of the target; it watches the level, as a person
pouring a cup does, and tips it back once the target holds :data:`POUR_TO_FRACTION` of its
inside, nothing has flowed for :data:`POUR_QUIET_S`, or the vessel is empty. Pouring with
a sponge, a spoon, a spray bottle or an empty cup moves nothing and fails with
``no_liquid``. The verdict is read from where the spheres that left end, after they land:
the pour succeeds when at least :data:`POUR_MIN_IN_TARGET` of them are in the target and at
most :data:`POUR_MAX_SPILLED` anywhere but the target and the container; a pour held too high
or too far off spills, and the failure (``spilled``) gives the spilled fraction.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from cando_sim.physics import liquids as liq
from cando_sim.physics.dimensions import PROP_BASE_THICKNESS
from cando_sim.physics.errors import PrimitiveError
from cando_sim.physics.judge import read_state
from cando_sim.physics.mj import mujoco
from cando_sim.physics.robot import LEVEL_PITCH, lift_for
from cando_sim.scene import label_of

if TYPE_CHECKING:
    from cando_sim.physics.primitives import Controller

__all__ = ["pour", "POUR_MIN_IN_TARGET", "POUR_MAX_SPILLED"]

#: Pitch of the wrist that pours, radians from how the hand holds the container (hanging, or
#: level), and the least tilt of the poured container (its axis from vertical) that counts as
#: pouring, radians. The wrist tips on, while liquid is left, up to POUR_MAX_PITCH (inside
#: the joint's range): a pan hanging in the jaws tips less than the hand, and its oil lies
#: against the low wall until the wall tips past level.
POUR_PITCH, POUR_MIN_TILT, POUR_MAX_PITCH = 1.75, math.radians(45), 2.1
#: The hand's (wrist yaw, roll) pairs that pour: square to the arm, the jaws across the arm.
_SQUARE_TURNS = ((math.pi / 2, -math.pi / 2), (-math.pi / 2, math.pi / 2), (math.pi / 2, math.pi / 2),
                 (-math.pi / 2, -math.pi / 2))  # fmt: skip
#: The poured container's mouth passes this high over the target's top, metres, and no
#: part of it comes lower than POUR_LOW_CLEARANCE over it.
POUR_CLEARANCE, POUR_LOW_CLEARANCE = 0.05, 0.01
#: The lip is held this share of the target's radius short of its middle, on the container's
#: side: the liquid leaves it moving the way the container tips (measured with
#: benchmarks/pours.py: 0 and 1.2 land 4 and 3 of its 8 pours, 0.5 and 0.8 land 6 and 5).
POUR_LEAD = 0.5
#: A pour succeeds when at least this fraction of what left the container lands in the
#: target, and at most this fraction lands anywhere else (the floor, the table, the air).
POUR_MIN_IN_TARGET, POUR_MAX_SPILLED = 0.5, 0.2
#: The container is held tilted until nothing more flows for POUR_QUIET_S, at most
#: POUR_HOLD_MAX_S; after it is tilted back, the poured liquid lands for POUR_LAND_S, seconds.
POUR_HOLD_MAX_S, POUR_QUIET_S, POUR_LAND_S = 2.5, 0.3, 0.6
#: The predicted pour point is brought over the target in at most this many corrections,
#: until it is within POUR_AIM_TOLERANCE of it, metres.
POUR_AIM_PASSES, POUR_AIM_TOLERANCE = 2, 0.01
#: The wrist tips the container this much at a time, radians, waiting this long after each
#: step, seconds: slowly enough that the liquid leaves from the rim's lowest point.
POUR_PITCH_STEP, POUR_STEP_WAIT_S = 0.05, 0.1
#: Before the lip comes down, the held vessel's and the hand's lowest points are checked at
#: POUR_LOOKAHEAD pitches over the next POUR_LOOKAHEAD_RAD of the tilt (ten steps): the whole
#: tilt to POUR_MAX_PITCH would hold a watering can over a fern's pot out of the lift's reach.
POUR_LOOKAHEAD, POUR_LOOKAHEAD_RAD = 6, 0.5
#: Liquid flows while this many spheres' worth or more left the vessel since the last look.
POUR_FLOWING = 0.05
#: A solid vessel pours until the target holds this fraction of its inner volume.
POUR_TO_FRACTION = 0.8


def pour(ctrl: Controller, target: str, *, aim_offset: float = 0.0, extra_height: float = 0.0) -> None:
    """Tilts the held container over ``target`` (an object id or a place); its liquid falls.

    Args:
        ctrl: the controller.
        target: an object id or a place within reach.
        aim_offset: aim this far beyond the target, along the hand's forward axis, metres
            (a pour far off the target; probes and tests).
        extra_height: hold the mouth this much higher than the verb would, metres.

    Raises:
        PrimitiveError: ``precondition`` when nothing is held or ``target`` is the held
            thing or not within reach; ``no_liquid`` when the held thing holds no liquid;
            ``slip`` when nothing left a container that tilted too little; ``missed`` when
            nothing left it otherwise; ``spilled`` when too little landed in the target or
            too much elsewhere (the fractions in the detail).
    """
    _check(ctrl, target)
    world, physics, servo, space = ctrl.world, ctrl.physics, ctrl.servo, ctrl.space
    held = ctrl.holding
    before = _Poured(ctrl, held)
    if not before.names:
        raise PrimitiveError(
            "no_liquid", f"{label_of(held)} holds no liquid that pours, so nothing reaches {label_of(target)}"
        )
    body, spec = space.thing(held)
    tbody, tspec = space.thing(target)
    if tbody is None:
        # A fixed place (a sink, a bin): pour over the middle of its region, above its walls.
        place = world.places[target]
        tpos = np.array(place.region.center)
        t_top = place.rim_z if place.rim_z is not None else tpos[2]
        t_radius = min(place.region.half[:2])
    elif tspec is not None:
        tpos, _ = space.body_pose(tbody)
        t_top, t_radius = tpos[2] + tspec.extents[2] / 2, min(tspec.extents[:2]) / 2
    else:
        tpos, _ = space.body_pose(tbody)
        place = world.places[target]
        t_top, t_radius = tpos[2] + (place.rim_z or 0.0), min(place.face.half[:2])
    height = spec.extents[2] if spec is not None else 2 * (world.places[held].rim_z or 0.03)
    pos, _ = space.body_pose(body)
    hang = float(physics.bind(ctrl.robot.grip_site).xpos[2]) - pos[2]
    mouth = height / 2 - hang  # from the grip centre up to the mouth, metres
    # High enough that no part of the container, turning about the grip, reaches the target.
    width = max(spec.extents[:2]) if spec is not None else 2 * _rim_reach(world.places[held])
    swing = math.hypot(width / 2, max(hang + height / 2, mouth))
    grip_z = t_top + POUR_CLEARANCE + swing + extra_height
    held_pitch = LEVEL_PITCH if space.is_level() else 0.0  # the container stands upright either way
    lift_at = lift_for(grip_z, held_pitch)
    servo.move(lift=max(servo.pose().lift, space.bounded(lift_at)))
    # Tip sideways, across the arm: tipped along it, the container's back would swing up into
    # the beam behind the wrist. So the hand turns square to the arm (its pitch axis along the
    # arm), and the roll turns the jaws back across it, square to the pitch axis: the pads'
    # pressure along their length then tips the container, not their torsional friction
    # alone (a filled watering can turns in a pinch tipped about the jaw axis). Hanging, yaw
    # and roll turn about the same line, so the container only turns about its own axis.
    # Of the two ways across the arm, the one whose far side is clear: tipped, the container's
    # body swings out opposite its mouth, as far as it reaches below the grip (a thermos held
    # by its top knocked over the coffee jar beside the cup).
    wrist_before = servo.pose().wrist  # turned back to after the pour
    now = wrist_before
    heading0 = space.work_pose(np.array(tpos[:2]))[2]
    reach = hang + height / 2 + width / 2

    def key(wr):
        back = heading0 + wr[0] + math.pi
        return (_tallest_behind(ctrl, held, target, tpos, back, reach), abs(wr[0] + wr[1] - now), abs(wr[0] - now))

    wrist, roll = min(_SQUARE_TURNS, key=key)
    spot = np.array(tpos[:2])
    for _ in range(2):  # the mouth swings ahead of the grip as the hand pitches: stand back by as much
        bx, by, heading, _ = space.work_pose(spot)
        ahead = heading + wrist  # the hand's forward axis, the way a pitch tips the mouth
        toward = np.array([math.cos(ahead), math.sin(ahead)])
        spot = tpos[:2] - mouth * math.sin(POUR_PITCH) * toward + aim_offset * toward
    servo.move(yaw=space.face(heading))
    servo.move(x=bx, y=by)
    heading, arm = space.aim(spot)
    servo.move(yaw=heading)
    servo.move(arm=arm)
    # Turn once reached out: a wide pan turned close in would sweep into the mast.
    servo.move(wrist=wrist, roll=roll, blocked_ok=("wrist", "roll"))
    # High enough that no part of the container or the hand comes lower than
    # POUR_LOW_CLEARANCE over the target's top anywhere in the tilt to come: tipped past level,
    # a kettle held by its side carries the fingers below it (they came down into the teacup).
    hand = _hand_geoms(ctrl)
    low = _lowest_ahead(ctrl, held, hand, held_pitch + POUR_MAX_PITCH)
    lift_at = max(lift_at, servo.pose().lift + (t_top + POUR_LOW_CLEARANCE + extra_height - low))
    servo.move(lift=space.bounded(lift_at), blocked_ok=("lift",))
    # Tip slowly, POUR_PITCH_STEP at a time, as a person pours: the liquid gathers at the
    # lowest point of the rim (or the mouth) and leaves from there. Before each step, that
    # point, predicted by turning the held pose about the grip (the pitch turns the hand in
    # place, Workspace.pitch_in_place), is brought over the target (closed loop: it moves
    # as the container turns).
    # The lip is brought over the near part of the mouth: the liquid leaves it moving the way
    # the container tips, and lands further on.
    lead = np.array([math.cos(heading + wrist), math.sin(heading + wrist)])
    aim_at = tpos[:2] + (aim_offset - POUR_LEAD * t_radius) * lead
    # Once it flows, where the stream lands is brought over the middle of the mouth instead.
    stream_at = tpos[:2] + aim_offset * lead
    flow = _Flow(ctrl, held, target, before)
    tilt = rise = 0.0
    pitch = servo.pose().pitch
    left = flow.remaining()
    while pitch < held_pitch + POUR_MAX_PITCH - 1e-6 and not flow.spent():
        _still_held(ctrl, held, target)
        # While it flows the tilt is held, as a person holds a jug once it pours: tipping on
        # would empty the vessel in a gush the target cannot take.
        now_left = flow.remaining()
        flowing, left = now_left < left - POUR_FLOWING, now_left
        if not flowing:
            pitch = min(held_pitch + POUR_MAX_PITCH, pitch + POUR_PITCH_STEP)
        _aim(ctrl, held, height, aim_at, pitch, stream_at, t_top)
        space.pitch_in_place(pitch, blocked_ok=("pitch", "x", "y", "lift"), rise=rise)
        # Measured again as it hangs now (a pan turns in the jaws): the liquid leaves from here.
        _aim(ctrl, held, height, aim_at, servo.pose().pitch, stream_at, t_top)
        # The lip comes down to the target's mouth as it tips, as a person brings a pan's rim
        # to a can: a stream falling far spreads and is thrown past a narrow mouth.
        # No part of the vessel comes lower than POUR_LOW_CLEARANCE over the target's top.
        lip = float(_exit_point(ctrl, held, height, servo.pose().pitch)[2])
        # Its lowest point (and the hand's) over the rest of the tilt, as the pitch still to
        # come will turn it: a tall can held by its top swings its far edge down as it tips,
        # and lowered for the tilt it had, its base came down on the fern pot's rim.
        low = _lowest_ahead(ctrl, held, hand, held_pitch + POUR_MAX_PITCH)
        drop = min(lip - (t_top + POUR_CLEARANCE + extra_height), low - t_top - POUR_LOW_CLEARANCE)
        if drop > POUR_AIM_TOLERANCE:
            servo.move(lift=space.bounded(servo.pose().lift - drop), blocked_ok=("lift",))
        # And raised, along the next step's turn, by as much as it hangs lower than that now:
        # the turn is predicted about a grip that stays put, but a full kettle sags in the jaws
        # as it tips (5 cm over its tilt, and its fingers came down into the teacup). Raised
        # apart from the turn, the jerk shook a watering can held by its sides out of the jaws.
        pitch_now = servo.pose().pitch
        low_now = min(_lowest(ctrl, held, pitch_now), _hand_lowest(ctrl, hand, pitch_now))
        rise = max(0.0, t_top + POUR_LOW_CLEARANCE + extra_height - low_now)
        space.bounded(servo.pose().lift + rise)  # a rise past the lift's range is unreachable
        servo.wait(POUR_STEP_WAIT_S)
        tilt = max(tilt, flow.tilt())
    held_s = quiet_s = 0.0
    left = flow.remaining()
    while held_s < POUR_HOLD_MAX_S and quiet_s < POUR_QUIET_S and not flow.spent():
        _still_held(ctrl, held, target)
        _aim(ctrl, held, height, aim_at, servo.pose().pitch, stream_at, t_top)
        servo.wait(0.1)
        held_s += 0.1
        now_left = flow.remaining()
        quiet_s = quiet_s + 0.1 if now_left > left - POUR_FLOWING else 0.0
        left = now_left
    tilt = max(tilt, flow.tilt())
    # Tipped back rising to the height it came in at: the lip was brought down to the
    # target's mouth, and a tall vessel tipped back there swings its bottom into the target
    # and the table (a thermos prised out of the jaws so).
    space.pitch_in_place(held_pitch, blocked_ok=("pitch", "x", "y", "lift"),
                         rise=max(0.0, space.bounded(lift_at) - servo.pose().lift))  # fmt: skip
    servo.move(wrist=wrist_before, roll=0.0, blocked_ok=("wrist", "roll"))
    servo.wait(POUR_LAND_S)
    servo.move(arm=space.stowed_arm())
    _judge(ctrl, held, target, before, tilt)


def _aim(ctrl: Controller, held: str, height: float, spot, pitch: float, stream_spot, top: float) -> None:
    """Moves the base so that the pour point at ``pitch`` lies over ``spot``; or, while the
    liquid flows, so that where its stream lands lies over ``stream_spot``, as a person
    watching a kettle's jet does.

    Where the stream lands is where a drop leaving the outlet now, at the speed the flow
    gives it (:func:`.liquids.stream`), falls to the height ``top``. The base's planar
    slides take the error, across the arm or along it, so the heading and the hand's turn
    stay as they are. The spheres in flight are not read: steering by them (tried) chased
    spheres that left a moment ago, and the base swung 13 cm about the fern's pot.
    """
    servo = ctrl.servo
    source = liq.source_of(ctrl.world, held)
    jet = liq.stream(ctrl.world, ctrl.physics, source.name) if source is not None else None
    for _ in range(POUR_AIM_PASSES):
        point = _exit_point(ctrl, held, height, pitch)
        if jet is None:
            error = np.asarray(spot) - point[:2]
        else:
            error = np.asarray(stream_spot) - _landing(point, jet, top)
        if np.linalg.norm(error) < POUR_AIM_TOLERANCE:
            return
        pose = servo.pose()
        servo.move(x=pose.x + float(error[0]), y=pose.y + float(error[1]), blocked_ok=("x", "y"))


def _still_held(ctrl: Controller, held: str, target: str) -> None:
    """Raises ``drop`` once the tipped vessel has left the jaws (a full kettle turning in
    Stretch 3's pads slid out): the verb stops there, and its liquid goes where it falls."""
    if read_state(ctrl.world, ctrl.physics, ctrl.facts).held != held:
        raise PrimitiveError("drop", f"{label_of(held)} fell out of the jaws while pouring into {label_of(target)}")


def _landing(point, velocity, top: float) -> np.ndarray:
    """Where a drop leaving ``point`` at ``velocity`` comes down to the height ``top``, (x, y)."""
    g = liq.GRAVITY
    vz, fall = float(velocity[2]), max(0.0, float(point[2]) - top)
    t = (vz + math.sqrt(vz * vz + 2 * g * fall)) / g
    return np.asarray(point[:2]) + np.asarray(velocity[:2]) * t


def _tallest_behind(ctrl: Controller, held: str, target: str, tpos, back: float, reach: float) -> float:
    """The highest top of the things beside the target towards ``back`` (a heading), within
    ``reach`` of it (and their own half width), metres; -inf where there are none."""
    world, space = ctrl.world, ctrl.space
    way = np.array([math.cos(back), math.sin(back)])
    top = -math.inf
    for o, body in world.objects.items():
        if o in (held, target) or o in ctrl.facts.liquids:
            continue
        p, _ = space.body_pose(body)
        d = np.asarray(p[:2]) - np.asarray(tpos[:2])
        half = max(world.object_specs[o].extents[:2]) / 2
        if float(d @ way) > 0 and float(np.linalg.norm(d)) < reach + half:
            top = max(top, float(p[2] + world.object_specs[o].extents[2] / 2))
    return top


def _pose_at(ctrl: Controller, held: str, pitch: float) -> tuple[np.ndarray, np.ndarray]:
    """The held thing's (position, rotation) once the wrist is pitched to ``pitch``: its pose now
    turned by what the pitch still has to turn, about the pitch axis's direction through the
    grip centre (the pitch tips the hand in place)."""
    physics = ctrl.physics
    anchor = np.array(physics.bind(ctrl.robot.grip_site).xpos)
    axis = np.array(physics.bind(ctrl.robot.joints()["pitch"]).xaxis)
    rot = _axis_angle(axis, pitch - ctrl.servo.pose().pitch)
    body, _ = ctrl.space.thing(held)
    b = physics.bind(body)
    return anchor + rot @ (np.array(b.xpos) - anchor), rot @ np.array(b.xmat).reshape(3, 3)


def _exit_point(ctrl: Controller, held: str, height: float, pitch: float) -> np.ndarray:
    """Where the liquid leaves the held thing once the wrist is pitched to ``pitch``, world frame
    (:func:`_pose_at`): a liquid's source from its outlet (:func:`.liquids.outlet`); another
    vessel (spheres that landed in it) from its mouth (its axis's top), a prop from the
    lowest point of its rim."""
    world = ctrl.world
    pos, mat = _pose_at(ctrl, held, pitch)
    # The source of a liquid pours from its outlet: its rim's lowest point or its spout's end.
    source = liq.source_of(world, held)
    if source is not None:
        return liq.outlet(source, pos, mat).point
    up = mat[:, 2]
    if held in world.objects:
        return _lip(pos, mat, world.object_specs[held].extents)
    place = world.places[held]
    rim = pos + up * float(place.rim_z or 0.0)
    down = np.array([0.0, 0.0, -1.0])
    side = down - (down @ up) * up
    norm = np.linalg.norm(side)
    if norm < 1e-6:
        return rim
    return rim + side / norm * _rim_reach(place)


def _lowest(ctrl: Controller, held: str, pitch: float) -> float:
    """The height of the held vessel's lowest point at ``pitch`` (:func:`_pose_at`), metres: its
    box's as it is turned, or a round one's (a cylinder's rim, not its bounding box's corner)."""
    world = ctrl.world
    _, spec = ctrl.space.thing(held)
    pos, rot = _pose_at(ctrl, held, pitch)
    if spec is not None:
        centre, half = pos, np.asarray(spec.extents, dtype=float) / 2
        round_ = spec.shape != "box"
    else:  # a prop: its base and walls, up from its body origin
        place = world.places[held]
        rim = float(place.rim_z or 0.0)
        centre = pos + rot @ np.array([0.0, 0.0, rim / 2])
        half = np.array([_rim_reach(place), _rim_reach(place), rim / 2]) if place.flare else \
            np.array([place.face.half[0], place.face.half[1], rim / 2])  # fmt: skip
        round_ = place.round
    if round_:
        # A cylinder's lowest point: its axis's share of the half height, and its radius
        # across the axis (the horizontal part of "up" is sin of the tilt).
        up_z = float(rot[2, 2])
        return float(centre[2] - abs(up_z) * half[2] - math.sqrt(max(0.0, 1 - up_z**2)) * max(half[:2]))
    return float(centre[2] - np.abs(rot[2]) @ half)


def _lowest_ahead(ctrl: Controller, held: str, hand: np.ndarray, last: float) -> float:
    """The lowest the held thing or the hand comes as the wrist turns on from its pitch now by
    up to POUR_LOOKAHEAD_RAD, no further than ``last`` (POUR_LOOKAHEAD pitches), the lift
    where it is, metres."""
    now = ctrl.servo.pose().pitch
    ahead = np.linspace(now, max(now, min(last, now + POUR_LOOKAHEAD_RAD)), POUR_LOOKAHEAD)
    return min(min(_lowest(ctrl, held, float(p)), _hand_lowest(ctrl, hand, float(p))) for p in ahead)


def _hand_geoms(ctrl: Controller) -> np.ndarray:
    """The colliding geoms that the wrist pitch turns (the hand, the palm, the fingers)."""
    m = ctrl.physics.model
    top = int(m.jnt_bodyid[ctrl.physics.bind(ctrl.robot.joints()["pitch"]).element_id])
    under = []
    for b in range(m.nbody):
        a = b
        while a not in (0, top):
            a = int(m.body_parentid[a])
        if a == top:
            under.append(b)
    return np.array([g for g in range(m.ngeom) if int(m.geom_bodyid[g]) in under and m.geom_contype[g]], dtype=int)


def _hand_lowest(ctrl: Controller, geoms: np.ndarray, pitch: float) -> float:
    """The height of the lowest point of the hand's ``geoms`` at ``pitch`` (as :func:`_pose_at`
    turns the held thing), metres: each geom's box (its bounding sphere if not a box)."""
    physics = ctrl.physics
    m, d = physics.model, physics.data
    anchor = np.array(physics.bind(ctrl.robot.grip_site).xpos)
    axis = np.array(physics.bind(ctrl.robot.joints()["pitch"]).xaxis)
    rot = _axis_angle(axis, pitch - ctrl.servo.pose().pitch)
    low = math.inf
    for g in geoms:
        centre = anchor + rot @ (np.array(d.geom_xpos[g]) - anchor)
        if m.geom_type[g] == mujoco.mjtGeom.mjGEOM_BOX:
            turned = rot @ np.array(d.geom_xmat[g]).reshape(3, 3)
            reach = float(np.abs(turned[2]) @ np.array(m.geom_size[g]))
        else:
            reach = float(m.geom_rbound[g])
        low = min(low, float(centre[2]) - reach)
    return low


def _rim_reach(place) -> float:
    """How far a prop's rim reaches from its axis, metres: its floor's, and a flared pan's walls
    leaning out as far again as they rise."""
    return float(max(place.face.half[:2])) + place.flare * max(0.0, float(place.rim_z or 0.0) - PROP_BASE_THICKNESS)


def _lip(pos, mat, extents) -> np.ndarray:
    """The lowest point of a solid vessel's mouth (the edge of its top face), world frame."""
    up = mat[:, 2]
    half = np.asarray(extents, dtype=float) / 2
    down = np.array([0.0, 0.0, -1.0])
    side = down - (down @ up) * up
    norm = np.linalg.norm(side)
    top = np.asarray(pos) + up * half[2]
    if norm < 1e-6:
        return top
    side = side / norm
    reach = abs(side @ mat[:, 0]) * half[0] + abs(side @ mat[:, 1]) * half[1]
    return top + side * reach


def _axis_angle(axis: np.ndarray, angle: float) -> np.ndarray:
    """The rotation matrix of ``angle`` radians about the unit ``axis`` (Rodrigues)."""
    x, y, z = axis / np.linalg.norm(axis)
    k = np.array([[0, -z, y], [z, 0, -x], [-y, x, 0]])
    return np.eye(3) + math.sin(angle) * k + (1 - math.cos(angle)) * (k @ k)


class _Poured:
    """The liquid a pour can move: what is still in the held thing's source volume, and the
    spheres that landed in it before; which spheres left it since (by index)."""

    def __init__(self, ctrl: Controller, held: str):
        world, physics = ctrl.world, ctrl.physics
        self.source = liq.in_source(world, physics, held)
        self.landed = liq.held_particles(world, physics, held)
        self.names = sorted({*self.source, *self.landed})
        self.start = {name: liq.emitted(world, physics, name) for name in self.names}

    def spheres(self, world, physics) -> dict[str, list[int]]:
        """liquid -> the spheres this pour could have moved: launched since, or lying in it before."""
        out = {}
        for name in self.names:
            ks = list(range(self.start[name], liq.emitted(world, physics, name)))
            out[name] = sorted({*ks, *self.landed.get(name, ())})
        return out


def _judge(ctrl: Controller, held: str, target: str, before: _Poured, tilt: float) -> None:
    """The pour's verdict from where the spheres that left ``held`` are now."""
    world, physics, facts = ctrl.world, ctrl.physics, ctrl.facts
    where = liq.holders(world, physics)
    left = in_target = 0
    off: dict[str, int] = {}
    for name, ks in before.spheres(world, physics).items():
        for k in ks:
            h = where[name][k]
            if h == held:
                continue
            left += 1
            if h == target:
                in_target += 1
            else:
                off[h] = off.get(h, 0) + 1
    names = ", ".join(before.names)
    if left == 0:
        if tilt < POUR_MIN_TILT:
            raise PrimitiveError("slip", f"{label_of(held)} tilted only {math.degrees(tilt):.0f} degrees; "
                                         f"no {names} left it")  # fmt: skip
        raise PrimitiveError("missed", f"no {names} left {label_of(held)} (tilted {math.degrees(tilt):.0f} degrees)")
    got, spilled = in_target / left, sum(off.values()) / left
    if got < POUR_MIN_IN_TARGET or spilled > POUR_MAX_SPILLED:
        spots = ", ".join(f"{label_of(h)} {n / left:.0%}" for h, n in sorted(off.items(), key=lambda kv: -kv[1]))
        need = f"needs {POUR_MIN_IN_TARGET:.0%}, at most {POUR_MAX_SPILLED:.0%} spilled"
        raise PrimitiveError("spilled", f"{spilled:.0%} of the {names} poured from {label_of(held)} spilled "
                                        f"({spots}); {got:.0%} landed in {label_of(target)} ({need})")  # fmt: skip
    facts.filled.add(target)
    if target in world.places:
        for name in before.names:
            o = world.liquid_particles[name].scene_object
            if o is not None and o in facts.liquids:
                facts.liquids[o] = target


class _Flow:
    """Watches a pour: how much is left in the held vessel, how tilted it is, how full the target.

    It moves nothing: the spheres leave and land by contact physics alone.
    """

    def __init__(self, ctrl: Controller, held: str, target: str, before: _Poured):
        self.ctrl, self.held, self.target, self.before = ctrl, held, target, before
        self.world, self.physics = ctrl.world, ctrl.physics
        body, _ = ctrl.space.thing(held)
        self.body = ctrl.physics.bind(body)
        self.budget = self._capacity()
        # A fill poured by the serving (a teaspoon of instant coffee, of tea leaves): the
        # catalogue's serving_ml of the vessel it comes from; a liquid pours to the brim.
        serving = ctrl.world.object_specs[held].attributes.get("serving_ml") if held in ctrl.world.objects else None
        self.serving = float(serving) / 1e6 if serving else None  # cubic metres
        self.start = sum(before.source.values())

    def tilt(self) -> float:
        mat = np.array(self.body.xmat).reshape(3, 3)
        return math.acos(float(np.clip(mat[2, 2], -1.0, 1.0)))

    def _count(self, thing: str) -> int:
        return sum(len(ks) for ks in liq.held_particles(self.world, self.physics, thing).values())

    def remaining(self) -> float:
        """What is still in the held vessel, in spheres: its source volume's, and those lying in it."""
        liquids = self.world.liquid_particles
        kept = sum(v / liquids[name].each for name, v in liq.in_source(self.world, self.physics, self.held).items())
        return kept + self._count(self.held)

    def spent(self) -> bool:
        """Done: the held vessel holds less than a sphere, a serving has left it, or the target
        is full (a person stops at the brim)."""
        if self.serving is not None:
            left = sum(liq.in_source(self.world, self.physics, self.held).values())
            if self.start - left >= self.serving:
                return True
        return self.remaining() < 1.0 or (self.budget is not None and self._fullness() >= self.budget)

    def _fullness(self) -> float:
        """What the target holds now, in spheres of the poured size: a smaller sphere already
        there (tea leaves in the cup) counts by its volume, (r / r_poured)^3 of one."""
        liquids = self.world.liquid_particles
        poured = liquids[self.before.names[0]].radius
        held = liq.held_particles(self.world, self.physics, self.target)
        return sum(len(ks) * (liquids[name].radius / poured) ** 3 for name, ks in held.items())

    def _capacity(self) -> int | None:
        """How many spheres the target takes before the robot stops pouring (None: a fixed place, unbounded).

        POUR_TO_FRACTION of the spheres its inside holds: counted in spheres of the poured
        liquid's size, as they lie, not by volume (a pot's shallow soil takes one layer).
        """
        world = self.world
        radius = world.liquid_particles[self.before.names[0]].radius
        if self.target in world.objects:
            spec = world.object_specs[self.target]
            if not liq.is_vessel(spec):
                return None
            inside = liq.vessel_inside(spec)
        elif world.places[self.target].body is not None:
            place = world.places[self.target]
            inside = liq.Inside(half=tuple(place.face.half[:2]), floor=0.0, rim=float(place.rim_z or 0.0),
                                round=place.round)  # fmt: skip
        else:
            return None
        return max(1, math.floor(inside.capacity(radius) * POUR_TO_FRACTION))


def _check(ctrl: Controller, target: str) -> None:
    """The physical preconditions of a pour: something held, and another thing within reach."""
    label = label_of(target)
    if ctrl.holding is None:
        raise PrimitiveError("precondition", f"nothing held to pour into {label}")
    if target == ctrl.holding:
        raise PrimitiveError("precondition", f"cannot pour {label} into itself")
    if target not in ctrl.world.objects and target not in ctrl.world.places:
        raise PrimitiveError("precondition", f"no {label} in this world")
    if not ctrl.space.within_reach(target):
        raise PrimitiveError("precondition", f"{label} is not within reach at {ctrl.at or 'no place'}")
