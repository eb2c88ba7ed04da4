"""The default robot: a mobile manipulator built from actuated joints, composed with dm_control.mjcf.

Kinematic chain (all joints position-actuated):

  world ─ base_x (slide x) ─ base_y (slide y) ─ base_yaw (hinge z)
        └ mast (fixed) ─ lift (slide z) ─ arm (slide, telescoping forward)
          └ wrist_yaw (hinge z) ─ wrist_pitch (hinge about the jaw axis, WRIST_DROP below the beam)
            └ wrist_roll (hinge about the hand's own axis, the pitch axis to the grip centre)
              └ palm ─ left/right finger (slides, coupled), the grip centre HAND_REACH from the pitch axis

The base "drives" by its planar slides: no wheels, so a ``go`` is a position target for
(x, y, yaw). The lift, arm and wrist give analytic kinematics (see :meth:`Robot.reach`):
the beam's end sits at ``base + R(yaw) @ (MAST_X + ARM_OFFSET + arm, 0, lift)``, and the grip
centre :func:`grip_offset` from it (GRIP_DROP straight below with the hand hanging).

The two fingers are coupled by an equality constraint so the jaws self-centre on what
they grasp, and the grip actuator is force-limited.

A robot profile (:mod:`cando_sim.physics.profiles`) sets the grip's squeeze, and bounds
what the primitives may grasp, lift and reach: its payload, its gripper aperture and its
hand heights are checked at the thing (:mod:`cando_sim.physics.limits`). The mechanism
itself keeps its full ranges: this hand reaches in from above and clamps a plate across,
where a real one (Stretch) takes a plate by its rim. Where there is no room above (a
microwave), the wrist pitches a quarter turn (LEVEL_PITCH) and the hand works level, the
fingers pointing ahead (:meth:`.Workspace.needs_level`). Every robot geom is in
:data:`ROBOT_GEOM_GROUP` and carries its own contact type bit, so robot-to-world
contacts are easy to flag.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from cando_sim.physics.mj import mjcf
from cando_sim.physics.profiles import RobotProfile, load_profile

__all__ = ["Robot", "RobotPose", "ROBOT_CONTYPE", "ROBOT_GEOM_GROUP", "grip_offset", "lift_for"]

#: Contact bit of robot geoms (world geoms use bit 0), so contacts can be told apart.
ROBOT_CONTYPE = 2
#: Geom group of robot geoms in renders.
ROBOT_GEOM_GROUP = 1

BASE_SIZE = (0.18, 0.18, 0.05)  # half extents, metres
BASE_HEIGHT = 0.06  # base centre above the floor, metres
MAST_X = -0.10  # mast position behind the base centre, metres
MAST_HALF = 0.03  # half width of the mast, metres
ARM_OFFSET = 0.10  # gripper centre ahead of the mast with the arm retracted, metres
LIFT_RANGE = (0.05, 2.59)  # the beam, metres above the floor: the hand comes in from above a 1.8 m cupboard shelf
ARM_RANGE = (0.0, 0.78)  # telescoping extension, metres
FINGER_RANGE = (0.0, 0.25)  # each finger's opening from the centre line, metres: a cushion or a pan fits
# metres: Stretch 3's gripper finger runs 0.178 m from its joint to its fingertip (Hello Robot's
# model, stretch_ros2 stretch_description/urdf/stretch_tool_sg3.xacro, joint_gripper_fingertip)
FINGER_LENGTH = 0.18
FINGER_HALF_DEPTH = 0.012  # a finger's half size along the approach, metres
HOME_LIFT = 1.0  # gripper carriage height at home, metres above the floor
GRIP_FORCE_N = 20.0  # force limit of the grip actuator, newtons
PAD_FRICTION = (2.0, 0.05, 0.002)  # higher than any object: MuJoCo combines friction with max
PAD_SOLIMP = (0.97, 0.995, 0.001)  # stiffer than the default contact, so a heavy grasp creeps less
PITCH_RANGE = (-2.2, 2.2)  # wrist pitch, radians: past a right angle, to pour
#: The wrist pitch of a level hand, radians: a quarter turn, the fingers pointing ahead along the
#: arm and the palm behind the grip, as Stretch's gripper reaches into a microwave or an oven.
LEVEL_PITCH = -math.pi / 2
PALM_HALF = (0.025, 0.03, 0.02)  # half extents of the palm, metres
PALM_Z = 0.03  # the palm's centre above the fingers' root, metres
#: The wrist's pitch axis below the beam's centre line, metres. In Hello Robot's model of
#: Stretch 3 with its dex wrist (stretch_urdf, SE3/stretch_description_SE3_eoa_wrist_dw3_tool_sg3.urdf,
#: forward kinematics of joint_wrist_yaw to joint_wrist_pitch) the pitch axis is 0.061 m below
#: the arm's link_arm_l0.
WRIST_DROP = 0.061
#: From the pitch axis to the grip centre (the middle of the pads), metres: in the same model
#: the fingertips hang 0.255 m below the pitch axis with the gripper pointing down, and the
#: grip centre is FINGER_LENGTH / 2 above them. The pitch turns the hand about that axis, so a
#: level hand's grip is HAND_REACH ahead of the wrist and WRIST_DROP below the beam.
HAND_REACH = 0.165
#: The grip centre below the beam's centre line with the hand hanging, metres.
GRIP_DROP = WRIST_DROP + HAND_REACH
#: The fingertips below the beam with the hand hanging, metres.
TIPS_DROP = GRIP_DROP + FINGER_LENGTH / 2
#: Half thickness of the beam's geom, metres.
BEAM_HALF = 0.015
#: Wrist roll, radians: Stretch 3's dex wrist rolls the gripper about its own axis, below the pitch.
ROLL_RANGE = (-2.2, 2.2)
BASE_KP, LIFT_KP, ARM_KP, WRIST_KP, PITCH_KP, ROLL_KP, GRIP_KP = 4000.0, 6000.0, 3000.0, 40.0, 80.0, 80.0, 400.0


@dataclasses.dataclass(frozen=True)
class RobotPose:
    """Joint targets of the robot (metres and radians, world frame for the base)."""

    x: float
    y: float
    yaw: float
    lift: float
    arm: float
    wrist: float
    grip: float  # finger opening from the centre line, metres
    pitch: float = 0.0  # wrist pitch about the jaw axis, radians (positive tips the hand forward)
    roll: float = 0.0  # wrist roll about the gripper's own axis, radians (the jaws turn about it)


class Robot:
    """The mobile manipulator as an MJCF entity. Attach :attr:`mjcf_model` to an arena."""

    def __init__(self, profile: RobotProfile | str | None = None, name: str = "robot"):
        self.profile = profile if isinstance(profile, RobotProfile) else load_profile(profile)
        self.lift_range = LIFT_RANGE
        self.finger_range = FINGER_RANGE
        self.grip_force = self.profile.grip_force_n
        m = mjcf.RootElement(model=name)
        m.compiler.angle = "radian"
        m.default.joint.armature = 0.05
        m.default.geom.contype = ROBOT_CONTYPE
        m.default.geom.conaffinity = 1  # touches the world, not itself
        m.default.geom.group = ROBOT_GEOM_GROUP
        grey = m.asset.add("material", name="body", rgba=(0.35, 0.37, 0.40, 1))
        dark = m.asset.add("material", name="dark", rgba=(0.12, 0.12, 0.14, 1))
        accent = m.asset.add("material", name="accent", rgba=(0.95, 0.55, 0.10, 1))

        base = m.worldbody.add("body", name="base", pos=(0, 0, BASE_HEIGHT))
        self.base_x = base.add("joint", name="base_x", type="slide", axis=(1, 0, 0), damping=400)
        self.base_y = base.add("joint", name="base_y", type="slide", axis=(0, 1, 0), damping=400)
        self.base_yaw = base.add("joint", name="base_yaw", type="hinge", axis=(0, 0, 1), damping=200)
        # The base glides on its slides; it must not collide with the floor it glides over.
        base.add("geom", name="base", type="box", size=BASE_SIZE, material=grey, mass=30, contype=0, conaffinity=0)
        mast_h = self.lift_range[1] - BASE_HEIGHT + 0.1
        base.add("geom", name="mast", type="box", size=(MAST_HALF, MAST_HALF, mast_h / 2), pos=(MAST_X, 0, mast_h / 2),
                 material=dark, mass=3)  # fmt: skip

        # The moving parts float on gravity compensation, so the lift does not sag under its
        # own weight and the fingertips stop where they are sent (a flat knife needs millimetres).
        carriage = base.add("body", name="carriage", pos=(MAST_X, 0, 0), gravcomp=1)
        self.lift = carriage.add(
            "joint", name="lift", type="slide", axis=(0, 0, 1), range=(self.lift_range[0] - BASE_HEIGHT,
            self.lift_range[1] - BASE_HEIGHT), damping=300, limited=True,
        )  # fmt: skip
        carriage.add("geom", name="carriage", type="box", size=(0.05, 0.05, 0.04), material=accent, mass=1)
        arm = carriage.add("body", name="arm", pos=(0, 0, 0), gravcomp=1)
        self._navigating = (base, carriage, arm)
        self.arm = arm.add("joint", name="arm", type="slide", axis=(1, 0, 0), range=ARM_RANGE, damping=200,
                           limited=True)  # fmt: skip
        arm.add("geom", name="arm", type="box", size=(0.2, 0.02, BEAM_HALF), pos=(-0.1, 0, 0), material=grey, mass=1)
        # The outer sleeve the beam telescopes out of: drawn only, so it never drags on anything.
        carriage.add("geom", name="sleeve", type="box", size=(0.2, 0.024, 0.019), pos=(-0.1, 0, 0), material=dark,
                     contype=0, conaffinity=0, mass=0.5)  # fmt: skip

        wrist = arm.add("body", name="wrist", pos=(ARM_OFFSET, 0, 0), gravcomp=1)
        self.wrist = wrist.add("joint", name="wrist_yaw", type="hinge", axis=(0, 0, 1), range=(-3.0, 3.0),
                               damping=2, limited=True)  # fmt: skip
        wrist.add("geom", name="wrist_hub", type="cylinder", size=(0.02, 0.01), pos=(0, 0, 0.06), material=accent,
                  contype=0, conaffinity=0, mass=0.05)  # fmt: skip
        # The wrist's servos hang under the beam's end down to the pitch axis; the hand (its
        # roll link, the gripper's body, the palm and the fingers) turns about that axis, so a
        # quarter turn (LEVEL_PITCH) swings the grip HAND_REACH ahead of the wrist.
        root = HAND_REACH - FINGER_LENGTH / 2  # the fingers' root below the pitch axis
        link = root - PALM_Z - PALM_HALF[2]  # from the pitch axis down to the palm's top
        column = WRIST_DROP - BEAM_HALF  # from the beam's underside down to the pitch axis
        wrist.add("geom", name="wrist_column", type="box", size=(0.02, 0.025, column / 2),
                  pos=(0, 0, -BEAM_HALF - column / 2), material=dark, mass=0.25)  # fmt: skip
        hand = wrist.add("body", name="hand", pos=(0, 0, -WRIST_DROP), gravcomp=1)
        self.pitch = hand.add("joint", name="wrist_pitch", type="hinge", axis=(0, 1, 0), pos=(0, 0, 0),
                             range=PITCH_RANGE, damping=4, limited=True)  # fmt: skip
        hand.add("geom", name="hand_link", type="box", size=(0.02, 0.025, link / 2), pos=(0, 0, -link / 2),
                 material=dark, mass=0.15)  # fmt: skip
        # Below the pitch the gripper rolls about its own axis (the line from the pitch axis to
        # the grip centre), as Stretch 3's dex wrist does (joint_wrist_roll, after the pitch).
        # Hanging, a quarter roll against a quarter yaw leaves the jaws where they were and
        # turns the pitch axis across them, so a pitch tips a held cup by the pads' pressure.
        hand = hand.add("body", name="gripper", gravcomp=1)
        self.roll = hand.add("joint", name="wrist_roll", type="hinge", axis=(0, 0, 1), pos=(0, 0, 0),
                             range=ROLL_RANGE, damping=4, limited=True)  # fmt: skip
        # A narrow palm that collides, and the wide finger rail as a visual only, so the hand
        # fits into bowls and between neighbours.
        hand.add("geom", name="palm", type="box", size=PALM_HALF, pos=(0, 0, -root + PALM_Z), material=dark, mass=0.3)
        hand.add("geom", name="rail", type="box", size=(0.01, self.finger_range[1] + 0.01, 0.008),
                 pos=(0, 0, -root + 0.012), material=dark, contype=0, conaffinity=0, mass=0.05)  # fmt: skip
        # The grip centre is the middle of the pads; the fingertips are FINGER_LENGTH / 2 below it.
        self.grip_site = hand.add("site", name="grip", pos=(0, 0, -HAND_REACH), size=(0.01,), group=4)

        self.fingers = []
        for side, sign in (("left", 1), ("right", -1)):
            f = hand.add("body", name=f"finger_{side}", pos=(0, 0, -root), gravcomp=1)
            j = f.add("joint", name=f"finger_{side}", type="slide", axis=(0, sign, 0), range=self.finger_range,
                      damping=5, limited=True, armature=0.2)  # fmt: skip
            # The finger stops short of the pad's tip, so a pinch at the support is made by the pad.
            f.add("geom", name=f"finger_{side}", type="box", size=(FINGER_HALF_DEPTH, 0.006, FINGER_LENGTH / 2 - 0.004),
                  pos=(0, sign * 0.009, -FINGER_LENGTH / 2 + 0.004), material=grey, mass=0.05)  # fmt: skip
            # Pads run down to the fingertips, so flat things (a phone, a fork) can be pinched.
            f.add("geom", name=f"pad_{side}", type="box", size=(FINGER_HALF_DEPTH, 0.003, FINGER_LENGTH / 2),
                  pos=(0, 0, -FINGER_LENGTH / 2), friction=PAD_FRICTION, condim=4, solimp=PAD_SOLIMP,
                  material=accent, mass=0.01)  # fmt: skip
            self.fingers.append(j)
        # The jaws move together, so a grasp centres the object between them.
        m.equality.add("joint", name="finger_coupling", joint1=self.fingers[0], joint2=self.fingers[1],
                       polycoef=(0, 1, 0, 0, 0))  # fmt: skip

        act = m.actuator
        self.actuators = {
            "x": act.add("position", name="x", joint=self.base_x, kp=BASE_KP, ctrlrange=(-20, 20)),
            "y": act.add("position", name="y", joint=self.base_y, kp=BASE_KP, ctrlrange=(-20, 20)),
            "yaw": act.add("position", name="yaw", joint=self.base_yaw, kp=BASE_KP, ctrlrange=(-50, 50)),
            "lift": act.add(
                "position", name="lift", joint=self.lift, kp=LIFT_KP, ctrlrange=self.lift.range
            ),  # fmt: skip
            "arm": act.add("position", name="arm", joint=self.arm, kp=ARM_KP, ctrlrange=ARM_RANGE),
            "wrist": act.add("position", name="wrist", joint=self.wrist, kp=WRIST_KP, ctrlrange=(-3, 3)),
            "pitch": act.add("position", name="pitch", joint=self.pitch, kp=PITCH_KP, ctrlrange=PITCH_RANGE),
            "roll": act.add("position", name="roll", joint=self.roll, kp=ROLL_KP, ctrlrange=ROLL_RANGE),
            "grip": act.add(
                "position",
                name="grip",
                joint=self.fingers[0],
                kp=GRIP_KP,
                ctrlrange=self.finger_range,
                forcerange=(-self.grip_force, self.grip_force),
                forcelimited=True,
            ),  # fmt: skip
        }
        self.pad_geoms = [m.find("geom", "pad_left"), m.find("geom", "pad_right")]
        self.mjcf_model = m

    # -- poses ---------------------------------------------------------------------------
    def navigating_bodies(self) -> tuple:
        """The bodies that move with the base and the beam, not the hand: the base (with its
        mast), the lift carriage and the telescoping beam."""
        return self._navigating

    def home_pose(self) -> RobotPose:
        """Arm retracted and raised, jaws open: clear of every fixture at the ring's centre."""
        lift = min(HOME_LIFT, self.lift_range[1]) - BASE_HEIGHT
        return RobotPose(0.0, 0.0, 0.0, lift, 0.0, 0.0, self.finger_range[1] / 2)

    def joints(self) -> dict[str, object]:
        return {"x": self.base_x, "y": self.base_y, "yaw": self.base_yaw, "lift": self.lift, "arm": self.arm,
                "wrist": self.wrist, "pitch": self.pitch, "roll": self.roll, "grip": self.fingers[0]}  # fmt: skip

    def set_pose(self, physics, pose: RobotPose) -> None:
        """Puts the joints at ``pose`` and holds them there (actuator targets = pose)."""
        for key, joint in self.joints().items():
            value = getattr(pose, key)
            physics.bind(joint).qpos = value
            physics.bind(self.actuators[key]).ctrl = value
        physics.bind(self.fingers[1]).qpos = pose.grip

    def pose(self, physics) -> RobotPose:
        """The current joint positions."""
        return RobotPose(**{k: float(np.ravel(physics.bind(j).qpos)[0]) for k, j in self.joints().items()})

    # -- kinematics ------------------------------------------------------------------
    @staticmethod
    def reach(target: np.ndarray, approach_yaw: float, standoff: float, pitch: float = 0.0) -> RobotPose:
        """Analytic inverse kinematics: a pose that puts the gripper centre at ``target``.

        Args:
            target: gripper centre in the world frame, metres.
            approach_yaw: the base heading, radians (the arm extends along it).
            standoff: horizontal distance from the base centre to the target, metres;
                the arm takes up what the mast offset and the hand's reach ahead leave.
            pitch: the wrist's pitch, radians (the wrist's yaw straight, the hand along the arm).
        """
        ahead, drop = grip_offset(pitch)
        direction = np.array([np.cos(approach_yaw), np.sin(approach_yaw)])
        base_xy = np.asarray(target[:2]) - standoff * direction
        arm = float(np.clip(standoff - MAST_X - ARM_OFFSET - ahead, *ARM_RANGE))
        lift = float(np.clip(target[2] + drop, *LIFT_RANGE)) - BASE_HEIGHT
        return RobotPose(float(base_xy[0]), float(base_xy[1]), approach_yaw, lift, arm, 0.0, FINGER_RANGE[1], pitch)

    @staticmethod
    def forward(pose: RobotPose) -> np.ndarray:
        """Gripper centre in the world frame for a pose, metres (inverse of :meth:`reach`)."""
        ahead, drop = grip_offset(pose.pitch)
        reach = MAST_X + ARM_OFFSET + pose.arm
        hand = pose.yaw + pose.wrist  # the hand's forward axis
        return np.array(
            [
                pose.x + reach * np.cos(pose.yaw) + ahead * np.cos(hand),
                pose.y + reach * np.sin(pose.yaw) + ahead * np.sin(hand),
                pose.lift + BASE_HEIGHT - drop,
            ]
        )


def grip_offset(pitch: float = 0.0) -> tuple[float, float]:
    """Where the grip centre is from the beam's end at a wrist ``pitch``: (ahead along the
    hand's forward axis, below the beam's centre line), metres. Hanging (0): GRIP_DROP straight
    below; level (LEVEL_PITCH): HAND_REACH ahead and WRIST_DROP below."""
    return -HAND_REACH * math.sin(pitch), WRIST_DROP + HAND_REACH * math.cos(pitch)


def lift_for(grip_z: float, pitch: float = 0.0) -> float:
    """The lift joint's target that puts the grip centre at ``grip_z`` (metres above the floor)
    with the wrist at ``pitch``."""
    return grip_z + grip_offset(pitch)[1] - BASE_HEIGHT
