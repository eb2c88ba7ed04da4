"""Robot profiles: the limits of a real robot (or of an ideal one), as data files.

A profile is a YAML file in ``assets/robots/`` (format ``cando-robot/1``), or any file a
user names. It bounds the simulated robot (:class:`cando_sim.physics.robot.Robot`): the
jaws open at most ``gripper_aperture_m``, the lift keeps the hand within
``hand_height_m``, the grip squeezes with ``grip_force_n``, and a pick refuses a load above
``payload_kg``. A failure that a profile's limit causes names the limit
(:data:`ROBOT_LIMIT_FAILURES`): ``too_heavy``, ``too_wide``, ``out_of_reach``.

``stretch3`` (Hello Robot Stretch 3) is the default: the benchmark claims physical
grounding, so its default robot is a real one. ``ideal`` is an upper bound.
"""

from __future__ import annotations

import dataclasses
import functools
import math
from pathlib import Path

import yaml

from cando_sim.resources import assets_dir

__all__ = [
    "DEFAULT_ROBOT",
    "ROBOT_LIMIT_FAILURES",
    "RobotProfile",
    "ProfileError",
    "available_profiles",
    "load_profile",
]

#: The profile used when none is named.
DEFAULT_ROBOT = "stretch3"
#: Physical failures caused by the robot's limits rather than by the plan.
ROBOT_LIMIT_FAILURES = ("too_heavy", "too_wide", "out_of_reach")
_FORMAT = "cando-robot/1"


class ProfileError(ValueError):
    """A robot profile that cannot be read; the message names the file and the field."""


@dataclasses.dataclass(frozen=True)
class RobotProfile:
    """A robot's limits.

    Attributes:
        name: the profile's name (``stretch3``).
        title: what it is, in words.
        payload_kg: the heaviest load the hand lifts, kilograms; None for no limit.
        gripper_aperture_m: the widest opening between the finger pads, metres.
        hand_height_m: (lowest, highest) height of the grip centre above the floor, metres.
        grip_force_n: the grip's squeeze, newtons.
        base_footprint_m: (depth, width) of the base, metres.
        sources: where each limit comes from.
        path: the file it was read from.
    """

    name: str
    title: str
    payload_kg: float | None
    gripper_aperture_m: float
    hand_height_m: tuple[float, float]
    grip_force_n: float
    base_footprint_m: tuple[float, float]
    sources: tuple[str, ...] = ()
    description: str = ""
    path: str = ""

    def to_dict(self) -> dict:
        return {"name": self.name, "payload_kg": self.payload_kg, "gripper_aperture_m": self.gripper_aperture_m,
                "hand_height_m": list(self.hand_height_m), "grip_force_n": self.grip_force_n}  # fmt: skip


def _profiles_dir() -> Path:
    return assets_dir() / "robots"


def available_profiles() -> tuple[str, ...]:
    """The names of the shipped profiles."""
    return tuple(sorted(p.stem for p in _profiles_dir().glob("*.yaml")))


def _number(data: dict, key: str, src: str, *, positive: bool = True, optional: bool = False) -> float | None:
    value = data.get(key)
    if value is None and optional:
        return None
    if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
        raise ProfileError(f"{src}: {key}: expected a number, got {value!r}")
    if positive and value <= 0:
        raise ProfileError(f"{src}: {key}: must be positive, got {value!r}")
    return float(value)


def _pair(data: dict, key: str, src: str) -> tuple[float, float]:
    value = data.get(key)
    if not (isinstance(value, list) and len(value) == 2 and all(isinstance(v, int | float) for v in value)):
        raise ProfileError(f"{src}: {key}: expected two numbers [low, high], got {value!r}")
    if value[0] >= value[1]:
        raise ProfileError(f"{src}: {key}: the first number must be below the second, got {value!r}")
    return float(value[0]), float(value[1])


def _size(data: dict, key: str, src: str) -> tuple[float, float]:
    value = data.get(key)
    if not (isinstance(value, list) and len(value) == 2 and all(isinstance(v, int | float) and v > 0 for v in value)):
        raise ProfileError(f"{src}: {key}: expected two positive numbers [depth, width], got {value!r}")
    return float(value[0]), float(value[1])


@functools.cache
def load_profile(name_or_path: str | None = None) -> RobotProfile:
    """A robot profile by name (``stretch3``, ``ideal``) or by the path of a YAML file.

    Raises:
        ProfileError: for an unknown name (listing the known ones) or a malformed file
            (naming the file and the field).
    """
    name_or_path = name_or_path or DEFAULT_ROBOT
    path = Path(name_or_path)
    if path.suffix not in (".yaml", ".yml"):
        path = _profiles_dir() / f"{name_or_path}.yaml"
        if not path.is_file():
            raise ProfileError(f"unknown robot {name_or_path!r}; known: {', '.join(available_profiles())}, "
                               "or the path of a profile file (.yaml)")  # fmt: skip
    src = str(path)
    try:
        data = yaml.safe_load(path.read_text(encoding="utf-8"))
    except OSError as err:
        raise ProfileError(f"{src}: cannot read: {err.strerror or err}") from None
    except yaml.YAMLError as err:
        raise ProfileError(f"{src}: not valid YAML: {err}") from None
    if not isinstance(data, dict):
        raise ProfileError(f"{src}: expected a mapping of fields")
    if data.get("format") != _FORMAT:
        raise ProfileError(f"{src}: format: expected {_FORMAT!r}, got {data.get('format')!r}")
    known = {"format", "name", "title", "description", "sources", "payload_kg", "gripper_aperture_m",
             "hand_height_m", "grip_force_n", "base_footprint_m"}  # fmt: skip
    extra = sorted(set(data) - known)
    if extra:
        raise ProfileError(f"{src}: unknown fields {extra}; known: {sorted(known)}")
    name = data.get("name")
    if not isinstance(name, str) or not name:
        raise ProfileError(f"{src}: name: expected a string")
    sources = data.get("sources") or []
    if not isinstance(sources, list) or not all(isinstance(s, str) for s in sources):
        raise ProfileError(f"{src}: sources: expected a list of strings")
    return RobotProfile(
        name=name,
        title=str(data.get("title") or name),
        payload_kg=_number(data, "payload_kg", src, optional=True),
        gripper_aperture_m=_number(data, "gripper_aperture_m", src),
        hand_height_m=_pair(data, "hand_height_m", src),
        grip_force_n=_number(data, "grip_force_n", src),
        base_footprint_m=_size(data, "base_footprint_m", src),
        sources=tuple(sources),
        description=str(data.get("description") or "").strip(),
        path=src,
    )
