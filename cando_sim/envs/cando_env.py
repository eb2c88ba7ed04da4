"""``CanDo-v13`` (``cando_sim.envs.ENV_ID``): the benchmark as a Gymnasium env, one primitive in physics a step.

Make it with ``gymnasium.make(ENV_ID, ...)`` after ``import cando_sim``, or with
``gymnasium.make("cando_sim:CanDo-v13", ...)`` without the import. The options are the
keyword arguments of :class:`CanDoEnv`.

Spaces:
  * action: ``Discrete(MAX_ACTIONS)`` for every scene (see :mod:`cando_sim.envs.actions`):
    index ``i`` is the scene's ``i``-th grounded action (``info["actions"][i]``), the rest is
    padding. ``info["action_mask"]`` (int8, ``MAX_ACTIONS`` long) marks what applies now;
    the :class:`TextActions` wrapper takes text such as ``pick(apple)`` instead.
  * observation: a ``Dict`` of ``image`` (the overview, ``(H, W, 3)`` uint8),
    ``instruction`` (``Text``), ``images`` (only when ``views`` are chosen:
    ``(slots, H, W, 3)`` uint8, one slot per view, zero padded; ``info["views"]`` names the
    slots) and ``state`` (only with guidance: the symbolic state now, and the goal).

Each step checks the action symbolically and runs it as a scripted primitive in MuJoCo
(:class:`cando_sim.physics.runner.Episode`). The episode terminates on ``done()``, when the
goal holds symbolically, on an inapplicable or padding action, or when physics diverged
from the symbols; then the world settles and the dual verdict is read. The reward is 1.0
on that last step when the verdict is valid symbolically and a success physically, and 0
otherwise. ``gymnasium.make`` truncates at the registered ``max_episode_steps``.

One action a step, a pick does not know where the thing goes next: it grasps from above
unless it takes the thing out of a place too low inside for that (a microwave), so a thing
picked from a table cannot then be put into a microwave (``unreachable``); ``run_plan`` and
the closed loop, which know the plan ahead, grasp it level (docs/concepts/robot.md).
"""

from __future__ import annotations

import collections
import operator
import warnings
from collections.abc import Sequence
from typing import Any

from cando_sim.render import backend

# MuJoCo reads MUJOCO_GL when it is first imported (see cando_sim.render.backend).
backend.configure()

import gymnasium  # noqa: E402
import mujoco  # noqa: E402
import numpy as np  # noqa: E402
from gymnasium import spaces  # noqa: E402

from cando_sim.envs import ENV_ID  # noqa: E402
from cando_sim.envs.actions import MAX_ACTIONS, ActionSet  # noqa: E402
from cando_sim.envs.scene_pool import SceneRef, env_scenes  # noqa: E402
from cando_sim.physics.catalog import CatalogWarning  # noqa: E402
from cando_sim.physics.primitives import PrimitiveError  # noqa: E402
from cando_sim.physics.profiles import ProfileError, load_profile  # noqa: E402
from cando_sim.physics.runner import Episode  # noqa: E402
from cando_sim.physics.world import World, build_world  # noqa: E402
from cando_sim.plan import Action, Plan  # noqa: E402
from cando_sim.planning import Guidance, make_task  # noqa: E402
from cando_sim.render.cameras import resolve_views  # noqa: E402
from cando_sim.render.render import RenderSettings, SceneRenderer  # noqa: E402
from cando_sim.render.settings import MAX_SIZE, MIN_SIZE, parse_size  # noqa: E402
from cando_sim.scene import Scene  # noqa: E402
from cando_sim.symbolic.executor import NativeExecutor, Verdict  # noqa: E402

__all__ = [
    "CHARSET",
    "CanDoEnv",
    "DEFAULT_SIZE",
    "INSTRUCTION_MAX_LENGTH",
    "MAX_ACTIONS",
    "STATE_MAX_LENGTH",
    "TextActions",
    "make_env",
]

#: (width, height) of the observation images, pixels.
DEFAULT_SIZE = (128, 96)
#: Longest instruction the ``instruction`` space holds, characters (the release's longest has 266).
INSTRUCTION_MAX_LENGTH = 512
#: Longest ``state`` text, characters (the release's longest initial plus goal state has 739).
STATE_MAX_LENGTH = 4096
#: Longest text action :class:`TextActions` declares, characters.
ACTION_MAX_LENGTH = 256
#: The characters of the ``instruction`` and ``state`` spaces: printable ASCII, the newline,
#: Latin-1 letters and signs, general punctuation (curly quotes, dashes, ellipsis) and the
#: full-width forms (the release writes one question mark as ``？``). A test holds every
#: scene's instruction and state inside it.
CHARSET = frozenset(
    "".join(chr(c) for c in range(0x20, 0x7F))
    + "\n"
    + "".join(chr(c) for c in range(0xA0, 0x100))
    + "".join(chr(c) for c in range(0x2010, 0x2028))
    + "".join(chr(c) for c in range(0x2030, 0x205F))
    + "".join(chr(c) for c in range(0xFF01, 0xFF5F))
)
#: Start-pose seeds drawn by ``pose_seed="reset"`` lie in ``[0, POSE_SEED_RANGE)``.
POSE_SEED_RANGE = 2**31
#: Built worlds (with their renderers) kept per env, keyed by scene and start-pose seed: a
#: reset that meets one again skips the world build and the renderer's GL setup.
WORLD_CACHE = 4
#: ``pose_seed`` value that draws a new start-pose seed from the env's RNG at every reset.
POSE_FROM_RESET = "reset"


class CanDoEnv(gymnasium.Env):
    """Can-Do scenes as an env: discrete grounded actions, each run as a primitive in physics.

    Args:
        scenes: ``"builtin"`` (the scenes in ``scenes/``), ``"cando"`` (the release's 400),
            ``"user"`` (``$CANDO_SCENES``), ``"all"``, or one or a list of scene ids (``cando/12``,
            ``builtin/turn_off_stove``), scene files or folders of them (user scenes, beside the
            built-ins) and :class:`~cando_sim.scene.Scene` objects.
        data: the release folder for ``cando`` scenes (default: ``$CANDO_DATA``, then the
            fetch cache).
        render_mode: None or ``"rgb_array"`` (:meth:`render` returns the overview). The env is
            headless: ``"human"`` is refused.
        size: (width, height) of every image, pixels, or ``"WxH"`` (default 128x96).
        width, height: the image size as Gymnasium's MuJoCo envs take it; instead of ``size``.
        views: extra views for the ``images`` observation: ``overview``, ``robot``,
            ``locations`` (one per location) or ``location:NAME``. Empty: no ``images``.
        guidance: ``"none"``, ``"initial"`` (the ``state`` observation: the symbolic state)
            or ``"initial+goal"`` (the state and the goal), as in the paper's progressive study.
        pose_seed: the start-pose noise (±1 cm, ±10°): ``"reset"`` draws a seed from the
            env's RNG at each reset (so ``reset(seed=...)`` fixes it), an int uses that
            seed for every episode (as ``cando run --seed``), None means no noise.
        fast_render: no shadows or anti-aliasing (about 10x faster on a software GL).
        robot: the robot profile: ``"stretch3"`` (the default), ``"ideal"``, or the path of a
            profile file (:mod:`cando_sim.physics.profiles`).

    Raises:
        ValueError: naming the bad option, or the scene that does not fit the spaces.
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 1}

    def __init__(
        self,
        *,
        scenes: str | SceneRef | Sequence[SceneRef] = "builtin",
        data=None,
        render_mode: str | None = None,
        size: tuple[int, int] | str | None = None,
        width: int | None = None,
        height: int | None = None,
        views: Sequence[str] = (),
        guidance: Guidance | str = Guidance.NONE,
        pose_seed: int | str | None = POSE_FROM_RESET,
        fast_render: bool = True,
        robot: str | None = None,
    ):
        if render_mode == "human":
            raise ValueError(f"render_mode 'human': {ENV_ID} is headless (no window); use render_mode='rgb_array' "
                             "and show the frames env.render() returns, or save them")  # fmt: skip
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode {render_mode!r}: expected None or one of {self.metadata['render_modes']}")
        self.render_mode = render_mode
        self.size = _size_of(size, width, height)
        self.views = (views,) if isinstance(views, str) else tuple(views)
        try:
            self.guidance = Guidance(guidance)
        except ValueError:
            raise ValueError(f"guidance {guidance!r}: expected one of {[g.value for g in Guidance]}") from None
        if not (pose_seed is None or pose_seed == POSE_FROM_RESET or isinstance(pose_seed, int | np.integer)):
            raise ValueError(f"pose_seed {pose_seed!r}: expected {POSE_FROM_RESET!r}, an int or None")
        self.pose_seed = int(pose_seed) if isinstance(pose_seed, int | np.integer) else pose_seed
        self.fast_render = bool(fast_render)
        try:
            self.robot = load_profile(robot)
        except ProfileError as err:
            raise ValueError(f"robot: {err}") from None

        self.scene_set = env_scenes(scenes, data)
        self._grounded = {s.id: ActionSet.of(s) for s in self.scene_set.scenes}  # raises for a scene too large
        for s in self.scene_set.scenes:
            _check_text(s.instruction, INSTRUCTION_MAX_LENGTH, f"scene {s.id}: its instruction")
        self._slots = max(_view_count(self.views, s) for s in self.scene_set.scenes) if self.views else 0

        width, height = self.size
        image = spaces.Box(0, 255, (height, width, 3), np.uint8)
        obs = {"image": image, "instruction": spaces.Text(INSTRUCTION_MAX_LENGTH, min_length=0, charset=CHARSET)}
        if self._slots:
            obs["images"] = spaces.Box(0, 255, (self._slots, height, width, 3), np.uint8)
        if self.guidance is not Guidance.NONE:
            obs["state"] = spaces.Text(STATE_MAX_LENGTH, min_length=0, charset=CHARSET)
        self.observation_space = spaces.Dict(obs)
        self.action_space = spaces.Discrete(MAX_ACTIONS)

        self._cache: collections.OrderedDict[tuple[str, int | None], tuple[World, SceneRenderer]] = (
            collections.OrderedDict()
        )
        self._scene: Scene | None = None
        self._pose: int | None = None
        self._grounding: ActionSet | None = None
        self._executor: NativeExecutor | None = None
        self._episode: Episode | None = None
        self._renderer: SceneRenderer | None = None
        self._fallbacks: tuple[str, ...] = ()
        self._slot_views: tuple[str, ...] = ()
        # What ended physics outside the episode's own verdict: a world that did not settle at
        # reset, or an error raised by a primitive; (reason, detail, step or -1).
        self._fault: tuple[str, str, int] | None = None
        self._taken: list[Action] = []
        self._steps = 0
        self._over = False
        self._image: np.ndarray | None = None

    # -- the scene now ---------------------------------------------------------------------
    @property
    def scene(self) -> Scene:
        """The scene of the current episode."""
        if self._scene is None:
            raise RuntimeError("no episode yet: call reset() first")
        return self._scene

    @property
    def action_texts(self) -> tuple[str, ...]:
        """The current scene's grounded actions as text; index ``i`` is discrete action ``i``."""
        self._require_episode()
        return self._grounding.texts

    def action_index(self, text: str) -> int:
        """The discrete index of a text action such as ``pick(apple)`` in the current scene.

        Raises:
            cando_sim.envs.actions.TextActionError: (a ValueError) naming the token that is not
                a verb or name of this scene, or the text that is not one action.
        """
        self._require_episode()
        return self._grounding.index(text)

    def action_masks(self) -> np.ndarray:
        """The actions applicable now as a bool array of ``MAX_ACTIONS`` (the form sb3-contrib's
        ``MaskablePPO`` reads); ``info["action_mask"]`` holds the same as int8."""
        return self._mask().astype(bool)

    # -- the Gymnasium API -----------------------------------------------------------------
    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        """Starts an episode.

        Args:
            seed: seeds the env's RNG, which draws the scene (unless ``options`` names one)
                and, with ``pose_seed="reset"``, the start-pose seed.
            options: ``{"scene": id}`` picks the scene (an id of this env's scene set).

        Raises:
            ValueError: for an unknown option; KeyError (``UnknownSceneError``) for a scene
                that is not in the set, suggesting close ids.
        """
        super().reset(seed=seed)
        options = dict(options or {})
        ref = options.pop("scene", None)
        if options:
            raise ValueError(f"unknown reset options {sorted(options)}; the only option is 'scene'")
        scenes = self.scene_set.scenes
        scene = self.scene_set.get(str(ref)) if ref is not None else scenes[int(self.np_random.integers(len(scenes)))]
        pose = int(self.np_random.integers(POSE_SEED_RANGE)) if self.pose_seed == POSE_FROM_RESET else self.pose_seed

        world, renderer = self._world(scene, pose)
        self._scene, self._pose, self._renderer = scene, pose, renderer
        self._fallbacks = tuple(world.fallbacks)
        self._grounding = self._grounded[scene.id]
        self._executor = NativeExecutor(scene)
        self._slot_views = self._views_of(scene, renderer)
        self._taken, self._steps, self._over, self._fault = [], 0, False, None
        try:
            self._episode = Episode(scene, seed=pose, world=world)
        except PrimitiveError as err:  # the world did not settle: the first step ends the episode
            self._episode, self._fault = None, (err.reason, err.detail, -1)
            world.reset(renderer.physics)  # observe the start state, not what the renderer showed last
        obs = self._observe()
        symbolic = self._executor.run(Plan())
        return obs, self._info(symbolic, self._physical_now(), action="")

    def step(self, action):
        """Runs one grounded action (an index into ``info["actions"]``) in physics.

        An inapplicable or padding index does not raise: the episode terminates with reward
        0, and ``info["symbolic_reason"]`` names the action and why it failed. Neither does
        physics: a primitive's failure (slip, drop, instability, ...) terminates the episode
        with ``info["failure"]`` and ``info["divergence_step"]``; an error raised inside a
        primitive (a bug) does the same with failure ``"error"`` and a RuntimeWarning.

        Raises:
            ValueError: for an action outside ``Discrete(MAX_ACTIONS)``, naming it.
            RuntimeError: before :meth:`reset`, or after the episode terminated.
        """
        self._require_episode()
        if self._over:
            raise RuntimeError("the episode is over (it terminated); call reset() first")
        index = _index(action)
        step = self._steps
        self._steps += 1
        grounding = self._grounding
        text = grounding.describe(index)
        if index >= len(grounding):
            why = f"action index {index} is padding; scene {self.scene.id} grounds {len(grounding)} actions"
            symbolic = Verdict(False, step, text, f"step {step} {text}: {why} (0 to {len(grounding) - 1})")
        else:
            act = grounding.actions[index]
            self._taken.append(act)
            if self._episode is not None and self._fault is None:
                try:
                    self._episode.step(act)  # a primitive's physical failure is recorded in the episode
                except Exception as err:  # a bug in a primitive, not a physics fault: end the episode, say so
                    detail = f"{type(err).__name__}: {err} (while running {act}; a bug in the primitive)"
                    self._fault = ("error", detail, step)
                    warnings.warn(f"{self.scene.id}: {detail}", RuntimeWarning, stacklevel=2)
            # A padding index ends the episode, so the actions taken are the steps: indices agree.
            symbolic = self._executor.run(Plan(tuple(self._taken)))
        done = index < len(grounding) and grounding.actions[index].verb == "done"
        diverged = self._fault is not None or self._episode is None or self._episode.failure is not None
        terminated = done or symbolic.valid or symbolic.failed_step is not None or diverged
        if terminated:
            self._over = True
            physical = self._physical_final()
        else:
            physical = self._physical_now()
        reward = 1.0 if terminated and symbolic.valid and physical["physical_success"] else 0.0
        obs = self._observe()
        return obs, reward, terminated, False, self._info(symbolic, physical, action=text)

    def step_text(self, text: str):
        """:meth:`step` with a text action such as ``pick(apple)`` (see :meth:`action_index`)."""
        return self.step(self.action_index(text))

    def render(self):
        """The overview of the current state, ``(H, W, 3)`` uint8, in ``rgb_array`` mode; else None."""
        if self.render_mode != "rgb_array":
            return None
        self._require_episode()
        return self._image.copy()

    def close(self) -> None:
        """Frees the renderers' GL contexts; safe to call twice."""
        for _, renderer in self._cache.values():
            renderer.close()
        self._cache.clear()
        self._renderer = None
        super().close()

    # -- internals ---------------------------------------------------------------------------
    def _require_episode(self) -> None:
        if self._scene is None:
            raise RuntimeError("no episode yet: call reset() first")

    def _world(self, scene: Scene, pose: int | None) -> tuple[World, SceneRenderer]:
        """The built world and renderer of ``(scene, pose)``, from the cache or new."""
        key = (scene.id, pose)
        if key in self._cache:
            self._cache.move_to_end(key)
            return self._cache[key]
        with warnings.catch_warnings():
            # Names drawn as generic shapes are reported in info["fallbacks"], not warned at every reset.
            warnings.simplefilter("ignore", CatalogWarning)
            world = build_world(scene, seed=pose, robot=self.robot)
        views = ("overview", *self.views)
        renderer = SceneRenderer(world, RenderSettings(views=views, size=self.size, fast=self.fast_render))
        self._cache[key] = (world, renderer)
        while len(self._cache) > WORLD_CACHE:
            _, (_, old) = self._cache.popitem(last=False)  # the least recently used, never the one in use
            old.close()
        return world, renderer

    def _views_of(self, scene: Scene, renderer: SceneRenderer) -> tuple[str, ...]:
        """The renderer's view names for the ``images`` slots, in order."""
        if not self._slots:
            return ()
        by_kind = {(v.kind, v.location): v.name for v in renderer.views}
        return tuple(by_kind[item] for item in resolve_views(self.views, scene.locations))

    def _mask(self) -> np.ndarray:
        self._require_episode()
        if self._over or self._episode is None:
            return np.zeros(MAX_ACTIONS, dtype=np.int8)
        return self._grounding.mask(self._executor, self._taken)

    def _physical_now(self) -> dict[str, Any]:
        """The physical verdict on the unsettled state now (no physics is stepped)."""
        ep = self._episode
        if self._fault is not None or ep is None:
            return self._physical_fault()
        unmet = ep.unmet()
        success = ep.failure is None and not unmet
        return _physical(success, ep.failure, ep.divergence, ep.ctrl.sim_time)

    def _physical_final(self) -> dict[str, Any]:
        """The settled physical verdict at the episode's end (steps physics for a moment)."""
        ep = self._episode
        if self._fault is not None or ep is None:
            return self._physical_fault()
        p = ep.verdict().physical
        failure = (p.failure, p.detail) if p.failure is not None else None
        return _physical(p.success, failure, p.divergence_step, p.sim_time_s)

    def _physical_fault(self) -> dict[str, Any]:
        reason, detail, step = self._fault
        return _physical(False, (reason, detail), step, 0.0 if self._episode is None else self._episode.ctrl.sim_time)

    def _observe(self) -> dict[str, Any]:
        renderer = self._renderer
        if self._episode is not None:
            _sync(self._episode.physics, renderer)
        self._image = renderer.rgb("overview")
        obs: dict[str, Any] = {"image": self._image.copy(), "instruction": self.scene.instruction}
        if self._slots:
            width, height = self.size
            images = np.zeros((self._slots, height, width, 3), dtype=np.uint8)
            for k, name in enumerate(self._slot_views):
                images[k] = renderer.rgb(name)
            obs["images"] = images
        if self.guidance is not Guidance.NONE:
            obs["state"] = _check_text(self._state_text(), STATE_MAX_LENGTH, f"scene {self.scene.id}: its state")
        return obs

    def _state_text(self) -> str:
        """The symbolic state now in the prompts' form (at reset: the guided prompt's initial state)."""
        state = self._executor.final_state(Plan(tuple(self._taken)))
        lines = state.as_text() + sorted(f"{f}({n})" for f, n in state.flags)
        text = "State:\n" + ("\n".join(lines) or "(empty)")
        if self.guidance is Guidance.INITIAL_GOAL:
            goal = make_task(self.scene, guidance=Guidance.INITIAL_GOAL).goal_state
            text += "\nGoal State:\n" + ("\n".join(goal) or "(empty)")
        return text

    def _info(self, symbolic: Verdict, physical: dict[str, Any], *, action: str) -> dict[str, Any]:
        success = bool(symbolic.valid and physical["physical_success"])
        info = {
            "scene": self.scene.id,
            "pose_seed": -1 if self._pose is None else self._pose,
            "robot": self.robot.name,
            "step": self._steps,
            "action": action,
            "actions": self._grounding.texts,
            "action_mask": self._mask(),
            "symbolic_valid": bool(symbolic.valid),
            "symbolic_reason": symbolic.reason,
            "failed_step": -1 if symbolic.failed_step is None else int(symbolic.failed_step),
            **physical,
            "success": success,
            "is_success": success,  # the name SB3's callbacks and Gymnasium-Robotics read
            "fallbacks": self._fallbacks,
        }
        if self._slots:
            info["views"] = self._slot_views + ("",) * (self._slots - len(self._slot_views))
        return info


def make_env(**options) -> gymnasium.Env:
    """The env's entry point: :class:`CanDoEnv` (``"rgb_array_list"`` collects frames, as Gymnasium does).

    A function rather than the class, because ``gymnasium.make`` reads a class's
    ``metadata`` and, for ``render_mode="human"``, silently swaps in a pygame window wrapper
    that fails only at the first reset; the env refuses ``"human"`` when it is made instead.
    """
    if options.get("render_mode") == "rgb_array_list":
        from gymnasium.wrappers import RenderCollection

        return RenderCollection(CanDoEnv(**(options | {"render_mode": "rgb_array"})))
    return CanDoEnv(**options)


class TextActions(gymnasium.ActionWrapper):
    """Takes text actions such as ``pick(apple)`` instead of indices.

    ``step("pick(apple)")`` runs the current scene's grounded action of that text. Text that
    is not one of them raises :class:`cando_sim.envs.actions.TextActionError` (a
    ValueError) naming the unknown verb, name or unreadable token and listing what is valid.
    """

    def __init__(self, env: gymnasium.Env):
        super().__init__(env)
        self.action_space = spaces.Text(ACTION_MAX_LENGTH, charset=CHARSET)

    def action(self, action: str) -> int:
        return self.env.unwrapped.action_index(action)


# -- helpers -----------------------------------------------------------------------------------
def _physical(success: bool, failure: tuple[str, str] | None, divergence: int | None, sim_time: float) -> dict:
    return {
        "physical_success": bool(success),
        "failure": failure[0] if failure else "",
        "failure_detail": failure[1] if failure else "",
        "divergence_step": -1 if divergence is None else int(divergence),
        "sim_time_s": float(sim_time),
    }


def _index(action) -> int:
    """The action as an index into ``Discrete(MAX_ACTIONS)``; ValueError naming it otherwise."""
    try:
        if isinstance(action, bool | np.bool_):
            raise TypeError
        index = operator.index(action)
    except TypeError:
        index = None
    if index is None or not 0 <= index < MAX_ACTIONS:
        raise ValueError(
            f"action {action!r} is not in the action space Discrete({MAX_ACTIONS}): expected an integer "
            f"0 to {MAX_ACTIONS - 1} (see info['actions']); for text actions wrap the env in cando_sim.envs.TextActions"
        )
    return index


def _size_of(size, width: int | None, height: int | None) -> tuple[int, int]:
    """The image size from ``size`` or from ``width`` and ``height`` (one of them may default)."""
    if width is None and height is None:
        return _size(DEFAULT_SIZE if size is None else size)
    if size is not None:
        raise ValueError(f"size {size!r} and width/height: give one or the other")
    return _size((DEFAULT_SIZE[0] if width is None else width, DEFAULT_SIZE[1] if height is None else height))


def _size(size) -> tuple[int, int]:
    if isinstance(size, str):
        return parse_size(size)
    try:
        width, height = (int(v) for v in size)
    except (TypeError, ValueError):
        raise ValueError(f"size {size!r}: expected (width, height) or 'WxH'") from None
    if not (MIN_SIZE <= width <= MAX_SIZE and MIN_SIZE <= height <= MAX_SIZE):
        raise ValueError(f"size {size!r}: each side must be {MIN_SIZE} to {MAX_SIZE} pixels")
    return width, height


def _check_text(text: str, max_length: int, what: str) -> str:
    if len(text) > max_length:
        raise ValueError(f"{what} has {len(text)} characters, more than the space's {max_length}")
    bad = sorted(set(text) - CHARSET)
    if bad:
        raise ValueError(f"{what} has characters outside CHARSET: {bad}; add them to cando_sim.envs.cando_env.CHARSET")
    return text


def _view_count(views: tuple[str, ...], scene: Scene) -> int:
    try:
        return len(resolve_views(views, scene.locations))
    except ValueError as err:
        raise ValueError(f"views {list(views)} for scene {scene.id}: {err}") from None


def _sync(physics, renderer: SceneRenderer) -> None:
    """Copies what rendering reads from the episode's physics into the renderer's, as the video recorder does."""
    src_m, src_d = physics.model.ptr, physics.data.ptr
    dst_m, dst_d = renderer.model, renderer.data
    np.copyto(dst_d.qpos, src_d.qpos)
    np.copyto(dst_d.qvel, src_d.qvel)
    if src_m.nmocap:
        np.copyto(dst_d.mocap_pos, src_d.mocap_pos)
        np.copyto(dst_d.mocap_quat, src_d.mocap_quat)
    np.copyto(dst_m.geom_rgba, src_m.geom_rgba)  # a wiped spill's pieces are hidden
    dst_d.time = src_d.time
    mujoco.mj_forward(dst_m, dst_d)
