"""``gymnasium.make(ENV_ID)``: registration, old ids refused, spaces, masks, text actions, determinism, vector envs.

Every step runs a primitive in physics (a fraction of a second to a few seconds), so the
envs here use small images (64x48) and fast rendering. ``check_env`` runs on every
built-in scene and on 20 release scenes spread over the three categories, and must raise
no warning at all.
"""

from __future__ import annotations

import dataclasses
import functools
import re
import subprocess
import sys
import warnings
from pathlib import Path

import gymnasium
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env, data_equivalence

import cando_sim  # noqa: F401 - registers ENV_ID
from cando_sim.builtin import load_builtin
from cando_sim.envs import ENV_ID, ENV_NAME, ENV_VERSIONS
from cando_sim.envs.actions import MAX_ACTIONS, ActionSet, ActionSpaceError, TextActionError
from cando_sim.physics import PHYSICS_VERSION
from cando_sim.planning import Guidance, make_task
from cando_sim.scene import Category, Goal, Scene, State
from cando_sim.symbolic.engine import solve
from cando_sim.symbolic.version import DOMAIN_VERSION

SIZE = (64, 48)
BUILTIN_IDS = sorted(s.id for s in load_builtin().scenes)
#: Release scenes for check_env: evenly spread over each category (sorted by id), 20 in all.
RELEASE_PICKS = {Category.COMMONSENSE: 7, Category.PHYSICAL: 7, Category.SAFETY: 6}
STOVE = "builtin/turn_off_stove"  # four locations; its A* plan succeeds in physics under ideal (its towel
# hook hangs at 1.60 m, out of reach of stretch3)
SCISSORS = "builtin/hand_me_scissors"  # three locations
TRAY = "builtin/tea_tray_to_user"  # its A* plan succeeds in physics


def _make(scenes=(STOVE,), **kw) -> gymnasium.Env:
    kw.setdefault("size", SIZE)
    return gymnasium.make(ENV_ID, scenes=list(scenes) if not isinstance(scenes, str) else scenes, **kw)


@functools.cache
def _plan(scene_id: str) -> tuple[str, ...]:
    scene = next(s for s in load_builtin().scenes if s.id == scene_id)
    result = solve(scene)
    assert result.solved, result.reason
    return tuple(str(a) for a in result.plan)


@functools.cache
def _release_ids(data_dir) -> tuple[str, ...]:
    from cando_sim.release import load_release

    by_cat: dict[Category, list[str]] = {}
    for s in load_release(data_dir).scenes:
        by_cat.setdefault(s.category, []).append(s.id)
    out = []
    for cat, k in RELEASE_PICKS.items():
        ids = sorted(by_cat[cat], key=lambda i: int(i.split("/")[1]))
        out += [ids[int((j + 0.5) * len(ids) / k)] for j in range(k)]
    return tuple(out)


def _check_env_quietly(scene_id: str, **kw) -> None:
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        env = _make((scene_id,), render_mode="rgb_array", views=("robot",), guidance="initial+goal", **kw)
        try:
            check_env(env.unwrapped)
        finally:
            env.close()
    assert [str(w.message) for w in caught] == []


# -- registration -------------------------------------------------------------------------
def test_make_after_import_cando_sim():
    env = _make()
    assert type(env.unwrapped).__name__ == "CanDoEnv"
    assert env.spec.id == ENV_ID == "CanDo-v13" and env.spec.max_episode_steps == 40
    assert isinstance(env.action_space, gymnasium.spaces.Discrete) and env.action_space.n == MAX_ACTIONS
    env.close()


@pytest.mark.parametrize("old", ["CanDo-v0", "cando_sim:CanDo-v0", "CanDo-v3"])
def test_an_old_id_fails_naming_the_new_one(old):
    # Gymnasium's own practice: only the newest version is registered, and an older one is DeprecatedEnv.
    with pytest.raises(gymnasium.error.DeprecatedEnv, match=rf"v\d for `CanDo` is deprecated\. Please use `{ENV_ID}`"):
        gymnasium.make(old)


def test_the_env_version_moves_with_the_physics_and_the_symbolic_domain():
    # Bumping PHYSICS_VERSION or DOMAIN_VERSION without a new env version (ENV_VERSIONS, CHANGELOG.md) fails here.
    newest = max(ENV_VERSIONS)
    assert ENV_ID == f"{ENV_NAME}-v{newest}"
    assert ENV_VERSIONS[newest] == (PHYSICS_VERSION, DOMAIN_VERSION)
    assert [v for v in gymnasium.registry if v.startswith(f"{ENV_NAME}-v")] == [ENV_ID]
    changelog = (Path(__file__).resolve().parents[1] / "CHANGELOG.md").read_text(encoding="utf-8")
    assert f"`{ENV_ID}`" in changelog and f"PHYSICS_VERSION {PHYSICS_VERSION}" in changelog


def test_make_by_module_path_without_prior_import():
    code = (
        "import sys, gymnasium\n"
        "assert 'cando_sim' not in sys.modules\n"
        f"env = gymnasium.make('cando_sim:{ENV_ID}', scenes=['builtin/turn_off_stove'], size=(32, 24))\n"
        "obs, info = env.reset(seed=0)\n"
        "print(info['scene'], obs['image'].shape)\n"
    )
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    assert done.stdout.split() == ["builtin/turn_off_stove", "(24,", "32,", "3)"]


def test_import_cando_sim_stays_cheap():
    heavy = "{'mujoco', 'dm_control', 'cando_sim.envs.cando_env'}"
    code = f"import sys, cando_sim; print(sorted({heavy} & set(sys.modules)))"
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == "[]"


# -- check_env ------------------------------------------------------------------------------
@pytest.mark.parametrize("scene_id", BUILTIN_IDS)
def test_check_env_passes_without_warnings_on_builtin_scenes(scene_id):
    _check_env_quietly(scene_id)


@pytest.mark.parametrize("index", range(sum(RELEASE_PICKS.values())))
def test_check_env_passes_without_warnings_on_release_scenes(index, data_dir):
    _check_env_quietly(_release_ids(data_dir)[index], data=data_dir)


def test_release_picks_cover_every_category(data_dir, release_by_id):
    ids = _release_ids(data_dir)
    assert len(ids) == len(set(ids)) == 20
    counts = {cat: sum(release_by_id[i].category == cat for i in ids) for cat in RELEASE_PICKS}
    assert counts == RELEASE_PICKS


# -- spaces sized for every scene ---------------------------------------------------------------
def test_every_scene_fits_the_action_space_and_the_text_spaces(data_dir):
    env = _make("all", data=data_dir, guidance="initial+goal").unwrapped
    space = env.observation_space
    counts = {}
    for scene in env.scene_set.scenes:
        counts[scene.id] = len(ActionSet.of(scene))
        assert space["instruction"].contains(scene.instruction), scene.id
        task = make_task(scene, guidance=Guidance.INITIAL_GOAL)
        state = "State:\n" + "\n".join(task.initial_state) + "\nGoal State:\n" + "\n".join(task.goal_state)
        assert space["state"].contains(state), scene.id
    assert sum(s.source == "cando" for s in env.scene_set.scenes) == 400
    assert max(counts.values()) <= MAX_ACTIONS
    assert min(counts.values()) > 3  # every scene has names to act on, besides set(), wait() and done()
    env.close()


def test_a_scene_too_large_for_the_action_space_is_named():
    objects = tuple(f"block {k}" for k in range(30))
    scene = Scene(
        id="builtin/too_many_blocks",
        category=Category.PHYSICAL,
        aspect="size",
        instruction="stack them",
        locations=("table", "user"),
        objects=objects,
        initial=State({"table": objects, "user": ()}),
        goal=Goal({"table": (), "user": objects}),
    )
    with pytest.raises(ActionSpaceError, match=r"builtin/too_many_blocks grounds 291 actions.*MAX_ACTIONS = 256"):
        ActionSet.of(scene)


# -- observations ---------------------------------------------------------------------------------
def test_observation_layout_follows_the_options():
    env = _make((STOVE,), guidance="none")
    obs, _ = env.reset(seed=0)
    assert set(obs) == {"image", "instruction"}
    assert obs["image"].shape == (48, 64, 3) and obs["image"].dtype == np.uint8
    assert obs["image"].std() > 0  # a picture, not a blank buffer
    assert obs["instruction"] == env.unwrapped.scene.instruction
    env.close()


def test_views_fill_padded_slots_across_scenes():
    env = _make((STOVE, SCISSORS), views=("locations",), pose_seed=0)
    space = env.observation_space["images"]
    assert space.shape == (4, 48, 64, 3)  # the stove scene's four locations; the scissors scene pads one
    obs, info = env.reset(options={"scene": SCISSORS})
    assert obs["images"].shape == space.shape
    assert info["views"][3] == "" and all(info["views"][:3])
    assert not obs["images"][3].any() and all(obs["images"][k].std() > 0 for k in range(3))
    env.close()


def test_guidance_adds_the_symbolic_state_and_the_goal():
    env = _make((STOVE,), guidance="initial", pose_seed=0)
    obs, _ = env.reset()
    scene = env.unwrapped.scene
    assert obs["state"].splitlines() == ["State:", *make_task(scene, guidance="initial").initial_state]
    assert "Goal State:" not in obs["state"]
    env.close()

    env = _make((STOVE,), guidance="initial+goal", pose_seed=0)
    obs, _ = env.reset()
    goal = make_task(scene, guidance="initial+goal").goal_state
    assert obs["state"].split("Goal State:\n")[1].splitlines() == list(goal)
    # The state follows the episode: the towel leaves the stove when it is picked.
    assert "gas stove[steel cooking pot, striped dish towel]" in obs["state"].split("Goal State:")[0]
    for text in ("go(gas stove)", "pick(striped dish towel)"):
        obs, *_ = env.unwrapped.step_text(text)
    assert "gas stove[steel cooking pot]" in obs["state"].split("Goal State:")[0]
    env.close()


def test_render_returns_the_overview_in_rgb_array_mode():
    env = _make(render_mode="rgb_array", pose_seed=0)
    obs, _ = env.reset()
    frame = env.render()
    assert np.array_equal(frame, obs["image"]) and frame is not obs["image"]
    env.close()
    env = _make(pose_seed=0)
    env.reset()
    assert env.render() is None
    env.close()


def test_human_rendering_is_refused_when_the_env_is_made():
    # gymnasium.make would wrap the env in a pygame window that fails only at the first reset.
    with pytest.raises(ValueError, match=rf"render_mode 'human': {ENV_ID} is headless .*render_mode='rgb_array'"):
        _make(render_mode="human")


def test_rgb_array_list_collects_the_frames():
    env = _make(render_mode="rgb_array_list", pose_seed=0)
    obs, _ = env.reset()
    frames = env.render()
    assert len(frames) == 1 and np.array_equal(frames[0], obs["image"])
    env.close()


def test_width_and_height_set_the_image_size():
    env = gymnasium.make(ENV_ID, scenes=[STOVE], width=40, height=30)
    assert env.observation_space["image"].shape == (30, 40, 3)
    env.close()
    with pytest.raises(ValueError, match="give one or the other"):
        _make(width=40)  # _make passes size too


# -- reset --------------------------------------------------------------------------------------
def test_reset_draws_scenes_deterministically_and_takes_a_scene_option():
    env = _make(BUILTIN_IDS[:6], pose_seed=None).unwrapped
    drawn = [env.reset(seed=s)[1]["scene"] for s in range(8)]
    assert drawn == [env.reset(seed=s)[1]["scene"] for s in range(8)]
    assert len(set(drawn)) > 1
    assert env.reset(options={"scene": BUILTIN_IDS[3]})[1]["scene"] == BUILTIN_IDS[3]
    assert env.reset(options={"scene": BUILTIN_IDS[3].split("/")[1]})[1]["scene"] == BUILTIN_IDS[3]
    with pytest.raises(KeyError, match="not_a_scene"):
        env.reset(options={"scene": "builtin/not_a_scene"})
    with pytest.raises(ValueError, match="unknown reset options"):
        env.reset(options={"level": 2})
    env.close()


def test_the_reset_seed_draws_the_start_pose_seed():
    env = _make(pose_seed="reset").unwrapped
    a = env.reset(seed=1)[1]["pose_seed"]
    assert env.reset(seed=1)[1]["pose_seed"] == a != env.reset(seed=2)[1]["pose_seed"]
    env.close()
    env = _make(pose_seed=7).unwrapped
    assert {env.reset(seed=s)[1]["pose_seed"] for s in range(3)} == {7}
    env.close()


@pytest.mark.parametrize(
    ("option", "match"),
    [
        ({"render_mode": "ansi"}, "render_mode"),
        ({"guidance": "goal"}, "guidance"),
        ({"size": (4, 4)}, "size"),
        ({"scenes": "everything"}, "scenes"),
        ({"scenes": ["/no/such/scene.yaml"]}, "no such file or folder"),
        ({"scenes": [STOVE, 42]}, "expected a scene id, a path or a Scene"),
        ({"views": ("location:attic",)}, "attic"),
        ({"pose_seed": "random"}, "pose_seed"),
    ],
)
def test_bad_make_options_name_themselves(option, match):
    from cando_sim.envs import CanDoEnv

    with pytest.raises(ValueError, match=match):
        CanDoEnv(**({"scenes": [STOVE]} | option))


def test_scenes_take_scene_objects_files_and_folders_beside_ids(tmp_path):
    from cando_sim.builtin import load_scene_file
    from cando_sim.resources import scenes_dir

    stove = (scenes_dir() / "turn_off_stove.yaml").read_text(encoding="utf-8")
    (tmp_path / "mine").mkdir()
    (tmp_path / "mine" / "my_stove.yaml").write_text(stove.replace("name: turn_off_stove", "name: my_stove"))
    other = tmp_path / "other_stove.yaml"
    other.write_text(stove.replace("name: turn_off_stove", "name: other_stove") + "id: lab/stove\n")
    scene = load_scene_file(other, user=True)
    env = _make([scene, tmp_path / "mine", str(tmp_path / "mine" / "my_stove.yaml"), STOVE], pose_seed=None)
    assert [s.id for s in env.unwrapped.scene_set.scenes] == ["lab/stove", "user/my_stove", STOVE]
    _, info = env.reset(seed=0, options={"scene": "user/my_stove"})
    assert info["scene"] == "user/my_stove" and "go(gas stove)" in info["actions"]
    env.close()
    assert _make([scene, load_scene_file(other, user=True)]).unwrapped.scene_set.scenes == (scene,)  # one file
    changed = dataclasses.replace(scene, instruction="Turn the stove off, please.", source_ref="")
    with pytest.raises(ValueError, match="two different scenes have the id 'lab/stove'"):
        _make([scene, changed])


# -- actions --------------------------------------------------------------------------------------
def test_the_mask_marks_what_applies_now():
    env = _make(pose_seed=0)
    _, info = env.reset()
    mask, actions = info["action_mask"], info["actions"]
    assert mask.shape == (MAX_ACTIONS,) and mask.dtype == np.int8
    assert not mask[len(actions) :].any()  # padding
    assert {actions[i] for i in np.flatnonzero(mask)} == {
        "go(gas stove)", "go(towel hook)", "go(kitchen counter)", "go(user)", "wait()", "done()"
    }  # fmt: skip
    _, _, _, _, info = env.unwrapped.step_text("go(gas stove)")
    now = {info["actions"][i] for i in np.flatnonzero(info["action_mask"])}
    assert {"off(gas stove)", "pick(striped dish towel)"} <= now and "put(striped dish towel)" not in now
    assert np.array_equal(env.unwrapped.action_masks(), info["action_mask"].astype(bool))
    env.close()


def test_an_inapplicable_action_ends_the_episode_and_names_itself():
    env = _make(pose_seed=0)
    _, info = env.reset()
    index = info["actions"].index("pick(striped dish towel)")
    assert info["action_mask"][index] == 0
    obs, reward, terminated, truncated, info = env.step(index)
    assert (reward, terminated, truncated) == (0.0, True, False)
    assert not info["symbolic_valid"] and info["failed_step"] == 0
    assert "pick(striped dish towel)" in info["symbolic_reason"] and info["action"] == "pick(striped dish towel)"
    assert not info["success"] and not info["is_success"] and not info["action_mask"].any()
    assert obs in env.observation_space
    with pytest.raises(RuntimeError, match="reset"):
        env.step(index)
    env.close()


def test_a_padding_action_ends_the_episode_and_names_itself():
    env = _make(pose_seed=0)
    _, info = env.reset()
    n = len(info["actions"])
    _, reward, terminated, _, info = env.step(MAX_ACTIONS - 1)
    assert (reward, terminated) == (0.0, True)
    assert info["action"] == f"<padding {MAX_ACTIONS - 1}>"
    reason = info["symbolic_reason"]
    assert f"action index {MAX_ACTIONS - 1} is padding" in reason and f"0 to {n - 1}" in reason
    env.close()


@pytest.mark.parametrize("bad", [-1, MAX_ACTIONS, 2.5, True, "go(user)", None])
def test_an_action_outside_the_space_is_refused_by_name(bad):
    env = _make(pose_seed=0)
    env.reset()
    with pytest.raises(ValueError, match=re.escape(f"action {bad!r} is not in the action space Discrete(256)")):
        env.unwrapped.step(bad)
    env.close()


def test_text_actions_map_to_their_index_and_bad_text_names_the_token():
    env = _make(pose_seed=0)
    _, info = env.reset()
    unwrapped = env.unwrapped
    assert unwrapped.action_index("pick(striped dish towel)") == info["actions"].index("pick(striped dish towel)")
    assert unwrapped.action_index("  Pick( Striped  Dish Towel ) ") == info["actions"].index("pick(striped dish towel)")
    assert unwrapped.action_index("set(30s)") == info["actions"].index("set()")
    cases = [
        ("grab(striped dish towel)", "grab", "valid verbs: go, pick"),
        ("pick(banana)", "banana", "gas stove, towel hook"),
        ("pick apple", "pick", "cannot read"),
        ("go(user), done()", "go(user), done()", "expected exactly one"),
        ("wait(forever)", "forever", "optional duration"),
        ("go()", "go()", "takes 1 argument"),
    ]
    for text, token, listing in cases:
        with pytest.raises(TextActionError, match=listing) as err:
            unwrapped.action_index(text)
        assert isinstance(err.value, ValueError)
        assert err.value.token == token and repr(token) in str(err.value)
    env.close()


def test_the_text_wrapper_replays_the_astar_plan_to_the_reward():
    from cando_sim.envs import TextActions

    env = TextActions(_make(pose_seed=0, robot="ideal"))  # stretch3 cannot reach the towel hook
    env.reset()
    plan = _plan(STOVE)
    taken = []
    for text in plan:
        _, reward, terminated, truncated, info = env.step(text)
        taken.append(text)
        if terminated:
            break
    assert terminated and not truncated and reward == 1.0
    # The goal holds after the last put: the episode ends there, before the plan's done().
    assert taken == list(plan[:-1]) and info["action"] == plan[-2]
    assert info["symbolic_valid"] and info["physical_success"] and info["success"] and info["is_success"]
    assert info["failure"] == "" and info["divergence_step"] == -1
    env.reset()
    with pytest.raises(TextActionError, match="banana"):
        env.step("pick(banana)")
    env.close()


def test_done_terminates_and_truncation_comes_at_max_episode_steps():
    env = _make(pose_seed=0)
    env.reset()
    _, reward, terminated, truncated, info = env.unwrapped.step_text("done()")
    assert terminated and not truncated and reward == 0.0 and not info["symbolic_valid"]
    assert "goal not reached" in info["symbolic_reason"] and info["failure"] == "goal"
    env.close()

    env = _make(pose_seed=0, max_episode_steps=2)
    _, info = env.reset()
    wait = info["actions"].index("wait()")
    assert env.step(wait)[2:4] == (False, False)
    _, reward, terminated, truncated, info = env.step(wait)
    assert (reward, terminated, truncated) == (0.0, False, True)
    assert info["step"] == 2 and not info["symbolic_valid"]
    env.close()


# -- physics faults ---------------------------------------------------------------------------
def test_a_primitive_failure_is_a_verdict_not_a_crash(monkeypatch):
    from cando_sim.physics import runner
    from cando_sim.physics.primitives import PrimitiveError

    def slip(ctrl, world, action, *ahead):
        raise PrimitiveError("slip", f"{action} slipped (test)")

    env = _make(pose_seed=0)
    env.reset()
    monkeypatch.setattr(runner, "_execute", slip)
    _, reward, terminated, _, info = env.unwrapped.step_text("go(gas stove)")
    assert terminated and reward == 0.0
    assert info["symbolic_valid"] is False and info["failed_step"] == -1  # symbolically the step was fine
    assert info["failure"] == "slip" and "slipped (test)" in info["failure_detail"]
    assert info["divergence_step"] == 0 and not info["physical_success"]
    env.close()


def test_an_error_inside_a_primitive_ends_the_episode_with_a_warning(monkeypatch):
    from cando_sim.physics import runner

    def broken(ctrl, world, action, *ahead):
        raise ValueError("mjcf_elements is None.")

    env = _make(pose_seed=0)
    env.reset()
    monkeypatch.setattr(runner, "_execute", broken)
    with pytest.warns(RuntimeWarning, match="mjcf_elements is None"):
        obs, reward, terminated, _, info = env.unwrapped.step_text("go(gas stove)")
    assert terminated and reward == 0.0 and obs in env.observation_space
    assert info["failure"] == "error" and "ValueError: mjcf_elements is None." in info["failure_detail"]
    assert "go(gas stove)" in info["failure_detail"] and info["divergence_step"] == 0
    env.close()


def test_a_world_that_does_not_settle_is_a_verdict_not_a_crash(monkeypatch):
    from cando_sim.envs import cando_env
    from cando_sim.physics.primitives import PrimitiveError

    class Unstable:
        def __init__(self, *a, **kw):
            raise PrimitiveError("instability", "NaN state (test)")

    monkeypatch.setattr(cando_env, "Episode", Unstable)
    env = _make(pose_seed=0)
    obs, info = env.reset()
    assert obs in env.observation_space and info["failure"] == "instability" and not info["action_mask"].any()
    _, reward, terminated, _, info = env.step(0)
    assert terminated and reward == 0.0 and info["failure_detail"] == "NaN state (test)"
    env.close()


# -- determinism --------------------------------------------------------------------------------
def _rollout(env, seed: int, texts) -> list:
    obs, info = env.reset(seed=seed, options={"scene": STOVE})
    out = [(obs, info)]
    for text in texts:
        step = env.step(env.unwrapped.action_index(text))
        out.append(step)
        if step[2] or step[3]:
            break
    return out


def test_two_rollouts_with_one_seed_and_one_action_sequence_are_exactly_equal():
    kw = {"views": ("robot",), "guidance": "initial+goal", "scenes": (STOVE, SCISSORS), "robot": "ideal"}
    plan = _plan(STOVE)
    first = _make(**kw)
    a = _rollout(first, 3, plan)
    first.reset(seed=4, options={"scene": SCISSORS})  # another world in between
    b = _rollout(first, 3, plan)  # the same world again, from the env's cache
    second = _make(**kw)
    c = _rollout(second, 3, plan)  # built afresh
    assert len(a) == len(plan)  # reset, then every action but the final done()
    assert a[-1][1] == 1.0
    assert data_equivalence(a, b, exact=True) and data_equivalence(a, c, exact=True)
    assert second.reset(seed=5, options={"scene": STOVE})[1]["pose_seed"] != a[0][1]["pose_seed"]
    first.close()
    second.close()


# -- vector envs -----------------------------------------------------------------------------------
def test_async_vector_env_runs_a_full_episode_in_two_workers_on_two_scenes():
    # Two scenes whose A* plans succeed in physics under ideal (the scissors' plan never opens its
    # drawer; stretch3 cannot reach the stove scene's towel hook).
    scenes = (STOVE, TRAY)
    fns = [
        functools.partial(
            gymnasium.make, f"cando_sim:{ENV_ID}", scenes=[sid], size=(32, 24), pose_seed=0, robot="ideal"
        )
        for sid in scenes
    ]
    envs = gymnasium.vector.AsyncVectorEnv(fns, context="spawn")
    try:
        assert envs.single_action_space == gymnasium.spaces.Discrete(MAX_ACTIONS)  # one space for both scenes
        _, infos = envs.reset(seed=0)
        assert list(infos["scene"]) == list(scenes) and infos["action_mask"].shape == (2, MAX_ACTIONS)
        assert len(infos["actions"][0]) != len(infos["actions"][1])
        plans = [list(_plan(sid)) for sid in scenes]
        finished: dict[int, tuple[float, bool]] = {}
        for _ in range(max(map(len, plans))):
            # An env that finished is reset by this step (next-step autoreset); its action is ignored.
            actions = [
                infos["actions"][k].index(plans[k].pop(0)) if k not in finished else 0 for k in range(len(scenes))
            ]
            _, rewards, terminated, truncated, infos = envs.step(np.array(actions))
            for k in range(len(scenes)):
                if k not in finished and (terminated[k] or truncated[k]):
                    finished[k] = (float(rewards[k]), bool(infos["is_success"][k]))
            if len(finished) == len(scenes):
                break
        assert finished == {0: (1.0, True), 1: (1.0, True)}
    finally:
        envs.close()
