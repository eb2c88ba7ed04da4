"""The planner options of the command line, and building planners from them (``plan``, ``eval``, ``reproduce``).

Every subcommand finds and builds planners through :mod:`cando_sim.planners`; this module
only turns the command line into options, and their errors into one-line usage errors.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Mapping, Sequence

from cando_sim.cli_support import CliError

__all__ = ["add_planner_options", "given_options", "option_value", "build_planners", "preflight"]


def add_planner_options(s: argparse.ArgumentParser, *, models: bool = False) -> None:
    """The options of model planners, shared by ``cando plan --planner`` and ``cando eval`` (which
    takes several ``--model``, each a configuration of its own)."""
    if models:
        s.add_argument("--model", action="append", metavar="M",
                       help="provider:model, e.g. openai:gpt-4o (repeat for several models)")  # fmt: skip
    else:
        s.add_argument("--model", help="provider:model, e.g. openai:gpt-4o, anthropic:claude-3-opus-20240229")
    s.add_argument("--base-url", help="API base URL (OpenAI-compatible servers: vLLM, Ollama, llama.cpp)")
    s.add_argument("--guidance", choices=("none", "initial", "initial+goal"), default="none",
                   help="ground-truth states given to the planner (the paper's bottleneck study)")  # fmt: skip
    s.add_argument("--images", choices=("original", "rendered", "both", "none"), default="original",
                   help="images sent to the model; none = text only")  # fmt: skip
    s.add_argument("--temperature", type=float, metavar="T",
                   help="sampling temperature sent to the model (default: the planner's, 0 for most)")  # fmt: skip
    s.add_argument("--option", action="append", metavar="KEY=VALUE",
                   help="planner constructor option, e.g. iterations=20 (repeat)")  # fmt: skip


def given_options(args, **extra) -> dict:
    """The planner options given on the command line (--model ... and every --option KEY=VALUE)."""
    given = {"model": getattr(args, "model", None), "base_url": args.base_url, "temperature": args.temperature,
             **extra}  # fmt: skip
    for item in args.option or []:
        key, sep, value = item.partition("=")
        if not sep or not key:
            raise CliError(f"--option {item!r}: expected KEY=VALUE")
        given[key.replace("-", "_")] = option_value(value)
    return {k: v for k, v in given.items() if v is not None}


def option_value(text: str):
    """``--option`` values: int, float, true/false, else the text."""
    for cast in (int, float):
        try:
            return cast(text)
        except ValueError:
            pass
    return {"true": True, "false": False}.get(text.lower(), text)


def _note_ignored(spec: str, factory, options: Mapping) -> None:
    from cando_sim.planners import ignored_options

    ignored = ignored_options(factory, options)
    if ignored:
        flags = ", ".join("--" + k.replace("_", "-") if k in ("model", "base_url", "temperature", "seed")
                          else f"--option {k}" for k in ignored)  # fmt: skip
        print(f"note: planner {spec} ignores {flags}", file=sys.stderr)


def build_planners(specs: Sequence[str], models: Sequence[str], options: Mapping) -> list[tuple[str, str, object]]:
    """Builds each planner once, in the parent, so an unknown planner or a bad option fails at once.

    A planner built with a model is built once per ``--model``; the others once, with no model.

    Returns:
        ``(spec, model, instance)`` triples, in the order asked.

    Raises:
        CliError: naming the planner and what was wrong.
    """
    from cando_sim.planners import PlannerLookupError, build_planner, planner_factory, takes_model

    built = []
    for spec in specs:
        try:
            factory = planner_factory(spec)
        except PlannerLookupError as err:
            raise CliError(f"--planner: {err}") from None
        for model in (models or [""]) if takes_model(factory) else [""]:
            try:
                planner = build_planner(spec, options, model=model, sweep_seed=0)
            except (TypeError, ValueError, OSError) as err:
                raise CliError(f"planner {spec}: {err}") from None
            if not model and takes_model(factory):
                _require_model(spec, planner)
            built.append((spec, model, planner))
        _note_ignored(spec, factory, dict(options) | ({"model": models[0]} if models else {}))
    return built


def _require_model(spec: str, planner) -> None:
    """A model planner built without ``--model`` fails its offline check: say which option is missing."""
    check = getattr(planner, "preflight", None)
    try:
        if check is not None:
            check(network=False)
    except (ValueError, RuntimeError) as err:
        raise CliError(f"--planner {spec} needs --model PROVIDER:NAME, e.g. --model openai:gpt-4o ({err})") from None


def preflight(built, *, network: bool) -> None:
    """Checks every model planner before any run; a failure is a usage error (exit 2)."""
    from cando_sim.evaluation.preflight import PreflightError, run_preflight

    try:
        result = run_preflight(built, network=network)
    except PreflightError as err:
        hint = "\n(--no-preflight skips the key and server checks, e.g. to replay cached answers)" if network else ""
        sep = "\n" if "\n" in str(err) else " "  # one failure: one line
        raise CliError(f"preflight failed:{sep}{err}{hint}") from None
    for note in result.notes:
        print(f"note: {note}", file=sys.stderr)
