"""From a planner spec to a plan: the one path ``cando plan``, ``cando eval`` and :func:`cando_sim.evaluate` share.

A *spec* names a planner in one of two ways:

* an installed name, an entry point of the group ``cando_sim.planners`` (``astar``,
  ``neuroground``, ...), or one of :data:`BUILTIN_PLANNERS` (planners cando-sim itself
  holds, such as ``plans``, the plans of a JSONL file);
* ``MODULE:NAME``, a plug-in: ``NAME`` in the importable ``MODULE`` is a planner class, or a
  function that returns a planner. Either is called with the options its signature takes.

A planner is anything with ``plan(task, scene) -> PlannerOutput`` (:class:`cando_sim.planning.Planner`).
"""

from __future__ import annotations

import importlib
import inspect
from collections.abc import Callable, Mapping, Sequence

from cando_sim.planning import PlanningTask, available_planners
from cando_sim.scene import Scene

__all__ = [
    "BUILTIN_PLANNERS",
    "PlannerLookupError",
    "planner_factory",
    "accepted_options",
    "ignored_options",
    "takes_model",
    "takes_sweep_seed",
    "build_planner",
    "spec_of",
    "task_for",
]

#: Planners that live in cando_sim, by name: they need nothing from ``policies``, so no entry point.
BUILTIN_PLANNERS = {"plans": "cando_sim.evaluation.plan_file:PlanFilePlanner"}


class PlannerLookupError(LookupError):
    """A spec that names no planner; the message names the spec and what was wrong."""

    def __str__(self) -> str:
        return str(self.args[0])


def planner_factory(spec: str) -> Callable:
    """The class or function that ``spec`` names (see the module docstring).

    Raises:
        PlannerLookupError: for an unknown name (listing the installed ones), a module that
            does not import, a missing attribute, or something that is not callable.
    """
    if ":" not in spec:
        eps = available_planners()
        if spec in eps:
            return eps[spec].load()
        if spec not in BUILTIN_PLANNERS:
            names = sorted(eps) + sorted(BUILTIN_PLANNERS)
            raise PlannerLookupError(
                f"unknown planner {spec!r}; installed: {', '.join(names)} (or MODULE:NAME for a plug-in)"
            )
        spec = BUILTIN_PLANNERS[spec]
    module_name, _, attr = spec.partition(":")
    if not module_name or not attr:
        raise PlannerLookupError(f"planner {spec!r}: expected MODULE:NAME, e.g. my_planner:MyPlanner")
    try:
        module = importlib.import_module(module_name)
    except Exception as err:  # a missing module, or the plug-in's own code failing: one line, no traceback
        missing = isinstance(err, ModuleNotFoundError) and err.name and module_name.startswith(err.name)
        why = f"no module named {err.name!r} (is its folder on PYTHONPATH?)" if missing else (
            f"importing {module_name} failed: {type(err).__name__}: {err}")  # fmt: skip
        raise PlannerLookupError(f"planner {spec!r}: {why}") from None
    factory = module
    for part in attr.split("."):
        if not hasattr(factory, part):
            raise PlannerLookupError(f"planner {spec!r}: module {module_name} has no attribute {attr!r}")
        factory = getattr(factory, part)
    if not callable(factory):
        raise PlannerLookupError(f"planner {spec!r}: {attr} is a {type(factory).__name__}, not a class or function")
    return factory


def spec_of(factory: Callable) -> str:
    """The ``MODULE:NAME`` spec of a module-level class or function (how workers find it again)."""
    module, name = getattr(factory, "__module__", None), getattr(factory, "__qualname__", "")
    if not module or not name or "<" in name:
        raise TypeError(f"{factory!r} is not a module-level class or function; workers could not import it")
    return f"{module}:{name}"


def _parameters(factory: Callable) -> Mapping[str, inspect.Parameter] | None:
    """The factory's parameters; None when it takes ``**kwargs`` (every option is accepted)."""
    try:
        params = inspect.signature(factory).parameters
    except (TypeError, ValueError):  # a builtin without a signature: hand it every option
        return None
    return None if any(p.kind is p.VAR_KEYWORD for p in params.values()) else params


def accepted_options(factory: Callable, given: Mapping) -> dict:
    """The options in ``given`` that the factory's signature accepts."""
    params = _parameters(factory)
    return dict(given) if params is None else {k: v for k, v in given.items() if k in params}


def ignored_options(factory: Callable, given: Mapping) -> list[str]:
    """The options in ``given`` that the factory does not take, sorted."""
    return sorted(set(given) - set(accepted_options(factory, given)))


def takes_sweep_seed(factory: Callable) -> bool:
    """Whether a planner draws from the sweep's seed: its ``seed`` parameter has an int default.

    Random baselines (``random``, ``perturbed``: ``seed=0``) do. A ``seed`` that defaults to
    None means something else and is left alone: a model's sampling seed (sent to the API)
    or the replay planner's record filter; give those with ``--option seed=K``.
    """
    params = _parameters(factory) or {}
    param = params.get("seed")
    return param is not None and isinstance(param.default, int) and not isinstance(param.default, bool)


def takes_model(factory: Callable) -> bool:
    """Whether a planner is built with a model: its signature takes a ``model`` option."""
    return "model" in accepted_options(factory, {"model": None})


def build_planner(spec: str, options: Mapping | None = None, *, model: str = "", sweep_seed: int | None = None):
    """Builds the planner ``spec`` names, with the options its factory takes.

    Args:
        spec: an installed name or ``MODULE:NAME``.
        options: constructor options; the ones the factory does not take are dropped
            (see :func:`ignored_options` to tell the user).
        model: ``provider:name`` for a planner built with a model; empty for none.
        sweep_seed: the sweep's seed, given to planners that draw from it
            (:func:`takes_sweep_seed`) unless ``options`` has a ``seed``.

    Raises:
        PlannerLookupError: when ``spec`` names no planner.
        TypeError: when the factory returns something without ``plan(task, scene)``;
            the factory's own ``TypeError``/``ValueError`` for bad options pass through.
    """
    factory = planner_factory(spec)
    given = dict(options or {}) | ({"model": model} if model else {})
    if sweep_seed is not None and takes_sweep_seed(factory) and "seed" not in given:
        given["seed"] = sweep_seed
    planner = factory(**accepted_options(factory, given))
    if not callable(getattr(planner, "plan", None)):
        raise TypeError(f"planner {spec!r} built a {type(planner).__name__}, which has no plan(task, scene) method")
    return planner


def task_for(scene: Scene, pool: Sequence[Scene], *, guidance: str = "none", images: str = "original") -> PlanningTask:
    """The task a planner sees for ``scene``: the guidance, the images and one demonstration from ``pool``.

    Raises:
        ValueError: for an unknown guidance or image source.
    """
    from cando_sim.planning import choose_demonstration, demonstration_plan, images_for, make_task

    renderer = None
    if images in ("rendered", "both"):
        from cando_sim.render import renderer
    return make_task(
        scene,
        guidance=guidance,
        images=images_for(scene, images, renderer=renderer),
        demonstration=choose_demonstration(scene, pool, demonstration_plan),
    )
