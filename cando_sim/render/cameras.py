"""Cameras and lights added to a world's MJCF model, and a pinhole projection that matches MuJoCo's.

Views:
  * ``overview``: the whole room from above one side, fitted so that every place, object
    and the robot project inside the frame (the fit uses :class:`CameraPose`, the same
    projection that places the set-of-marks labels);
  * one view per location: a camera on the room-centre side of the place, looking at its
    region, tilted by the kind of place (low into shelves, steep into bins);
  * ``robot``: an egocentric camera on the robot's mast, looking ahead and down.

Camera frames follow MuJoCo: a camera looks along its -z axis with +y up. All lengths are
metres and all positions are in the world frame.
"""

from __future__ import annotations

import dataclasses
import math
import re
from collections.abc import Sequence

import numpy as np

__all__ = [
    "CameraPose",
    "View",
    "VIEW_TOKENS",
    "add_cameras",
    "add_lights",
    "look_at",
    "resolve_views",
]

#: View tokens accepted by :func:`resolve_views` (plus ``location:NAME`` for one location).
VIEW_TOKENS = ("overview", "locations", "robot")

OVERVIEW_FOVY_DEG = 45.0
LOCATION_FOVY_DEG = 50.0
ROBOT_FOVY_DEG = 70.0
#: Overview camera: heading from the target to the camera, and the elevations tried, lowest
#: first, until the camera fits inside the walls (then no wall can hide the room), degrees.
OVERVIEW_AZIMUTH_DEG = -90.0
OVERVIEW_ELEVATIONS_DEG = (55.0, 60.0, 65.0, 70.0, 75.0, 80.0, 89.0)
#: Fraction of the image kept free at each border of the overview.
OVERVIEW_MARGIN = 0.04
#: Height of the robot's mast top and of a standing user's head, metres (see physics.robot/world).
ROBOT_TOP_M, USER_TOP_M = 1.55, 1.75
#: Room above a support surface shown at least, metres (taller contents get more).
CONTENT_HEIGHT_M = 0.35
#: Headroom shown above the tallest thing a place holds, metres.
HEADROOM_M = 0.05
#: Margin around a location's region in its view, metres.
LOCATION_MARGIN_M = 0.15
#: A location camera stands at least this far from its target, metres.
LOCATION_MIN_DISTANCE_M = 0.7
#: Camera elevation above the horizontal for each kind of place, degrees: low to see into
#: shelves, steep to see into bins and onto floor patches.
LOCATION_ELEVATION_DEG = {
    "shelf": 12.0,
    "container": 55.0,
    "prop": 50.0,
    "user": 12.0,
    "room": 55.0,
    "floor": 55.0,
}
DEFAULT_ELEVATION_DEG = 40.0
#: A region whose support is lower than this is a floor patch, metres.
FLOOR_PATCH_Z_M = 0.05
#: The egocentric camera: position on the robot's base body (behind the centre, near the
#: mast top) and its downward pitch, metres and degrees.
ROBOT_CAMERA_POS = (-0.05, 0.0, 1.42)
ROBOT_CAMERA_PITCH_DEG = 35.0
#: The walls' inner faces stand this far inside the floor's edge, metres (world.WALL_THICKNESS).
WALL_INSET_M = 0.05
#: Extra clearance between the overview camera and the walls, metres.
WALL_CLEARANCE_M = 0.1


@dataclasses.dataclass(frozen=True)
class View:
    """One rendered view.

    Attributes:
        name: a file-safe name (``overview``, ``robot``, ``loc-kitchen-table``).
        kind: ``overview``, ``location`` or ``robot``.
        camera: the camera's name in the compiled model.
        location: the location a location view frames, else None.
        show_walls: whether the walls (geom group 3) are drawn.
        show_robot: whether the robot (its geom group) is drawn.
    """

    name: str
    kind: str
    camera: str
    location: str | None = None
    show_walls: bool = True
    show_robot: bool = True


@dataclasses.dataclass(frozen=True)
class CameraPose:
    """A pinhole camera as MuJoCo renders it.

    Attributes:
        pos: camera position, metres, world frame.
        rot: 3x3 matrix whose columns are the camera's x (right), y (up) and z (backwards)
            axes in the world frame (MuJoCo's ``cam_xmat``).
        fovy_deg: vertical field of view, degrees.
        width, height: image size, pixels.
    """

    pos: np.ndarray
    rot: np.ndarray
    fovy_deg: float
    width: int
    height: int

    @property
    def focal_px(self) -> float:
        """Focal length in pixels (square pixels, as MuJoCo renders)."""
        return self.height / (2.0 * math.tan(math.radians(self.fovy_deg) / 2.0))

    def intrinsics(self) -> np.ndarray:
        """The OpenCV camera matrix K (x right, y down, z forward)."""
        f = self.focal_px
        return np.array([[f, 0.0, self.width / 2.0], [0.0, f, self.height / 2.0], [0.0, 0.0, 1.0]])

    def project(self, points) -> tuple[np.ndarray, np.ndarray]:
        """Projects world points to pixels.

        Args:
            points: (N, 3) or (3,) world points, metres.

        Returns:
            ``(uv, depth)``: (N, 2) pixel coordinates (u right, v down, pixel centres at
            half-integers) and (N,) depth along the viewing axis, metres; a point behind
            the camera has depth <= 0 and a meaningless uv.
        """
        pts = np.atleast_2d(np.asarray(points, dtype=float))
        local = (pts - self.pos) @ self.rot  # camera-frame coordinates
        depth = -local[:, 2]
        safe = np.where(depth > 1e-9, depth, 1e-9)
        f = self.focal_px
        u = self.width / 2.0 + f * local[:, 0] / safe
        v = self.height / 2.0 - f * local[:, 1] / safe
        return np.stack([u, v], axis=1), depth

    def to_dict(self) -> dict:
        return {
            "pos": [round(float(x), 6) for x in self.pos],
            "xmat": [round(float(x), 6) for x in self.rot.ravel()],
            "fovy_deg": self.fovy_deg,
            "K": [[round(float(x), 4) for x in row] for row in self.intrinsics()],
        }


def look_at(pos, target, up=(0.0, 0.0, 1.0)) -> np.ndarray:
    """The camera rotation (columns x, y, z) of a camera at ``pos`` looking at ``target``."""
    forward = np.asarray(target, dtype=float) - np.asarray(pos, dtype=float)
    forward /= np.linalg.norm(forward)
    right = np.cross(forward, up)
    if np.linalg.norm(right) < 1e-6:  # looking straight down: any heading will do
        right = np.cross(forward, (0.0, 1.0, 0.0))
    right /= np.linalg.norm(right)
    cam_up = np.cross(right, forward)
    return np.stack([right, cam_up, -forward], axis=1)


def _xyaxes(rot: np.ndarray) -> tuple[float, ...]:
    return tuple(float(v) for v in np.concatenate([rot[:, 0], rot[:, 1]]))


def _slug(name: str) -> str:
    return re.sub(r"[^a-z0-9]+", "-", name.lower()).strip("-") or "place"


# -- view tokens --------------------------------------------------------------------------
def resolve_views(tokens: Sequence[str], locations: Sequence[str]) -> tuple[tuple[str, str | None], ...]:
    """Expands view tokens into ``(kind, location)`` pairs, in order, without repeats.

    Args:
        tokens: ``overview``, ``robot``, ``locations`` (every location) or ``location:NAME``.
        locations: the scene's locations, in order.

    Raises:
        ValueError: naming an unknown token or location.
    """
    out: list[tuple[str, str | None]] = []
    for token in tokens:
        if token in ("overview", "robot"):
            items = [(token, None)]
        elif token == "locations":
            items = [("location", loc) for loc in locations]
        elif token.startswith("location:"):
            loc = token.split(":", 1)[1]
            if loc not in locations:
                raise ValueError(f"unknown location {loc!r} in view {token!r}; the scene has {list(locations)}")
            items = [("location", loc)]
        else:
            raise ValueError(f"unknown view {token!r}; expected one of {', '.join(VIEW_TOKENS)} or location:NAME")
        out += [item for item in items if item not in out]
    return tuple(out)


# -- lights -------------------------------------------------------------------------------
#: The key light: a lamp high over the room's middle, the only light that casts shadows.
#: From there the walls' shadows fall outside the room (a tilted directional light lays dark
#: bands along two walls) and every other shadow points slightly outwards. The lamp hangs
#: high so that its cone is narrow: a wide cone spreads the shadow map thin and speckles
#: surfaces with shadow acne. Diffuse, and the height as a multiple of the room's half width
#: (at least KEY_MIN_HEIGHT_M, metres).
KEY_DIFFUSE = 0.24
KEY_HEIGHT_PER_SPAN, KEY_MIN_HEIGHT_M = 3.0, 10.0
#: A ring of low fill lights from four sides, so that every vertical face is lit alike:
#: (elevation in degrees, diffuse of each).
FILL_LIGHTS = (30.0, 0.12)
#: The camera headlight: ambient lifts every shadow, diffuse lights what the camera faces.
#: Upward faces sum to about 1 (ambient + headlight + key + fills) and walls to about 0.75,
#: so light colours stay light without washing out. The world's own lamp is switched off.
HEADLIGHT_AMBIENT, HEADLIGHT_DIFFUSE = 0.42, 0.14
#: Shadow map size in fine mode, texels: the main cost on a CPU (4096, MuJoCo's default, halves the frame rate).
SHADOW_SIZE = 2048
#: Multisampling in fine mode (MuJoCo's default); fast mode renders without.
OFFSCREEN_SAMPLES = 4
#: Sky colours (top, horizon) seen above the walls, RGB in [0, 1].
SKY_RGB = ((0.86, 0.90, 0.95), (0.97, 0.97, 0.97))


def add_lights(world, *, fast: bool) -> None:
    """Even, bright lighting and a pale sky; shadows and anti-aliasing only when not ``fast``.

    Args:
        world: the built world; its MJCF root is modified in place, before compiling.
        fast: skip shadows and multisampling (several times the frame rate on a CPU).
    """
    root = world.root
    head = root.visual.headlight
    head.ambient = (HEADLIGHT_AMBIENT,) * 3
    head.diffuse = (HEADLIGHT_DIFFUSE,) * 3
    head.specular = (0.05,) * 3
    quality = root.visual.quality
    quality.shadowsize = 0 if fast else SHADOW_SIZE
    quality.offsamples = 0 if fast else OFFSCREEN_SAMPLES
    for light in root.find_all("light"):
        light.active = False  # the world's own lamp: these lights replace it
    root.asset.add("texture", name="render_sky", type="skybox", builtin="gradient", rgb1=SKY_RGB[0],
                   rgb2=SKY_RGB[1], width=64, height=64)  # fmt: skip
    span = _room_half_span(world)
    height = max(KEY_MIN_HEIGHT_M, KEY_HEIGHT_PER_SPAN * span)
    cutoff = math.degrees(math.atan2(span * math.sqrt(2), height)) + 3  # the cone reaches the room's corners
    root.worldbody.add("light", name="render_key", type="spot", pos=(0, 0, height), dir=(0, 0, -1),
                       cutoff=cutoff, exponent=0, diffuse=(KEY_DIFFUSE,) * 3, specular=(0.1,) * 3,
                       castshadow=not fast)  # fmt: skip
    elevation, diffuse = FILL_LIGHTS
    for k in range(4):
        az = math.radians(45 + 90 * k)
        el = math.radians(elevation)
        d = (-math.cos(el) * math.cos(az), -math.cos(el) * math.sin(az), -math.sin(el))
        root.worldbody.add("light", name=f"render_fill_{k}", type="directional", pos=(0, 0, 6), dir=d,
                           diffuse=(diffuse,) * 3, specular=(0.0,) * 3, castshadow=False)  # fmt: skip


# -- cameras ------------------------------------------------------------------------------
def _room_half_span(world) -> float:
    floor = world.root.find("geom", "floor")
    return float(floor.size[0]) if floor is not None else world.ring_radius + 2.0


def _content_height(world, loc: str) -> float:
    """Height above its support that a location's view must show: its tallest object, metres."""
    tallest = max((float(world.object_specs[o].extents[2]) for o in world.scene.initial.contents.get(loc, ())
                   if o in world.object_specs), default=0.0)  # fmt: skip
    return max(CONTENT_HEIGHT_M, tallest + HEADROOM_M)


def _scene_points(world) -> np.ndarray:
    """Points that the overview must show: place footprints up to their tops, objects, the robot."""
    pts: list[np.ndarray] = []
    tops: dict[tuple[float, float], float] = {}
    for place in world.places.values():
        if place.placement is None:
            continue
        top = USER_TOP_M if place.kind == "user" else place.region.center[2] + _content_height(world, place.name)
        key = tuple(place.placement.center)
        tops[key] = max(tops.get(key, 0.0), top)
    for _, placement, fp in world.layout:
        top = tops.get(tuple(placement.center), CONTENT_HEIGHT_M)
        for sx in (-1, 1):
            for sy in (-1, 1):
                xy = placement.to_world(np.array([sx * fp.depth / 2, sy * fp.width / 2]))
                pts += [np.array([xy[0], xy[1], 0.0]), np.array([xy[0], xy[1], top])]
    for oid, body in world.objects.items():
        if body.pos is not None:
            half = float(world.object_specs[oid].extents[2]) / 2
            pts += [np.asarray(body.pos, dtype=float) + (0.0, 0.0, dz) for dz in (-half, half)]
    r = 0.25  # the robot's base, at home in the middle
    pts += [np.array([sx * r, sy * r, 0.0]) for sx in (-1, 1) for sy in (-1, 1)]
    pts.append(np.array([0.0, 0.0, ROBOT_TOP_M]))
    return np.array(pts)


def _fits(pose: CameraPose, pts: np.ndarray, margin: float) -> bool:
    uv, depth = pose.project(pts)
    mx, my = margin * pose.width, margin * pose.height
    return bool(
        np.all(depth > 0.05)
        and np.all((uv[:, 0] >= mx) & (uv[:, 0] <= pose.width - mx))
        and np.all((uv[:, 1] >= my) & (uv[:, 1] <= pose.height - my))
    )


def fit_overview(world, size: tuple[int, int]) -> CameraPose:
    """The overview camera: the closest pose at a fixed heading that shows every scene point.

    The target is re-centred on the points' projection so that the room fills the frame.
    The lowest elevation whose camera stands inside the walls wins.
    """
    width, height = size
    pts = _scene_points(world)
    limit = _room_half_span(world) - WALL_INSET_M - WALL_CLEARANCE_M
    az = math.radians(OVERVIEW_AZIMUTH_DEG)
    best = None
    for el_deg in OVERVIEW_ELEVATIONS_DEG:
        el = math.radians(el_deg)
        back = np.array([math.cos(el) * math.cos(az), math.cos(el) * math.sin(az), math.sin(el)])
        target = np.array([*(pts[:, :2].min(0) + pts[:, :2].max(0)) / 2, 0.3])
        for _ in range(3):
            rot = look_at(target + back, target)
            lo, hi = 0.5, 100.0
            for _ in range(40):  # bisection on the distance
                mid = (lo + hi) / 2
                if _fits(CameraPose(target + mid * back, rot, OVERVIEW_FOVY_DEG, width, height), pts, OVERVIEW_MARGIN):
                    hi = mid
                else:
                    lo = mid
            pose = CameraPose(target + hi * back, rot, OVERVIEW_FOVY_DEG, width, height)
            # Move the target so that the points' projected box is centred.
            uv, depth = pose.project(pts)
            du = (uv[:, 0].min() + uv[:, 0].max()) / 2 - width / 2
            dv = (uv[:, 1].min() + uv[:, 1].max()) / 2 - height / 2
            scale = float(np.median(depth)) / pose.focal_px
            shift = rot[:, 0] * du * scale - rot[:, 1] * dv * scale
            shift[2] = 0.0  # slide along the floor only
            target = target + shift
        best = pose
        if np.all(np.abs(pose.pos[:2]) <= limit):
            break
    return best


def _location_pose(world, loc: str, size: tuple[int, int]) -> CameraPose:
    """A camera on the room-centre side of a place, framing its region and what it holds."""
    width, height = size
    place = world.places[loc]
    region = place.region
    kind = "floor" if region.center[2] < FLOOR_PATCH_Z_M else place.kind
    el = math.radians(LOCATION_ELEVATION_DEG.get(kind, DEFAULT_ELEVATION_DEG))
    yaw = region.yaw  # the front normal, pointing at the room centre
    normal = np.array([math.cos(yaw), math.sin(yaw), 0.0])
    z = region.center[2]
    # The height span to show: what the support holds, or the whole person behind a hand-over table.
    lo, hi = (z - 0.15, USER_TOP_M) if kind == "user" else (z, z + _content_height(world, loc))
    target = np.array([region.center[0], region.center[1], (lo + hi) / 2])
    half_w = region.half[1] + LOCATION_MARGIN_M
    half_h = region.half[0] * math.sin(el) + (hi - lo) / 2 * math.cos(el) + LOCATION_MARGIN_M
    tan_y = math.tan(math.radians(LOCATION_FOVY_DEG) / 2)
    tan_x = tan_y * width / height
    dist = max(LOCATION_MIN_DISTANCE_M, half_w / tan_x, half_h / tan_y) + region.half[0] * math.cos(el)
    # Stay on this side of the room: the robot in the middle is hidden, the far side is behind.
    dist = min(dist, 2 * world.ring_radius - 0.3)
    back = normal * math.cos(el) + np.array([0.0, 0.0, math.sin(el)])
    pos = target + dist * back
    return CameraPose(pos, look_at(pos, target), LOCATION_FOVY_DEG, width, height)


def add_cameras(world, views: Sequence[tuple[str, str | None]], size: tuple[int, int]) -> tuple[View, ...]:
    """Adds one camera per view to ``world.root`` (before compiling).

    Args:
        world: a built world (:func:`cando_sim.physics.world.build_world`).
        views: ``(kind, location)`` pairs from :func:`resolve_views`.
        size: (width, height) of the images, pixels; the overview is fitted to its aspect.
    """
    out: list[View] = []
    used: set[str] = set()
    for kind, loc in views:
        if kind == "overview":
            pose = fit_overview(world, size)
            world.root.worldbody.add("camera", name="render_overview", pos=tuple(pose.pos), xyaxes=_xyaxes(pose.rot),
                                     fovy=OVERVIEW_FOVY_DEG)  # fmt: skip
            out.append(View("overview", "overview", "render_overview"))
        elif kind == "robot":
            base = world.robot.mjcf_model.find("body", "base")
            pitch = math.radians(ROBOT_CAMERA_PITCH_DEG)
            forward = np.array([math.cos(pitch), 0.0, -math.sin(pitch)])  # base frame: x ahead
            rot = look_at(np.zeros(3), forward)
            base.add("camera", name="render_ego", pos=ROBOT_CAMERA_POS, xyaxes=_xyaxes(rot), fovy=ROBOT_FOVY_DEG)
            # Attached models prefix their element names with the model's name.
            out.append(View("robot", "robot", f"{world.robot.mjcf_model.model}/render_ego"))
        else:
            pose = _location_pose(world, loc, size)
            name = f"loc-{_slug(loc)}"
            while name in used:
                name += "-"
            used.add(name)
            cam = f"render_{name}"
            world.root.worldbody.add("camera", name=cam, pos=tuple(pose.pos), xyaxes=_xyaxes(pose.rot),
                                     fovy=LOCATION_FOVY_DEG)  # fmt: skip
            out.append(View(name, "location", cam, location=loc, show_robot=False))
    return tuple(out)
