"""Checks every model planner of a sweep before its first run, so a misconfigured sweep fails at once.

A planner that talks to a model exposes ``preflight(network=...)`` (the planners in
``policies`` do; :mod:`cando_sim` never imports them). The check:

* always: the model is given and its spec is well formed (``provider:name``);
* with ``network`` (the default; ``cando eval --no-preflight`` turns it off): the key is set,
  and the server answers one cheap request, the provider's model list.

A failure names what is wrong: the environment variable of a missing or refused key, the
URL that cannot be reached, or the malformed spec.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Iterable

__all__ = ["PreflightError", "PreflightResult", "run_preflight"]


class PreflightError(RuntimeError):
    """One or more planners failed their check; the message has one line per failure."""


@dataclasses.dataclass(frozen=True)
class PreflightResult:
    """What the checks found.

    Attributes:
        checked: the ``(planner, model)`` pairs that have a check.
        notes: things worth saying that do not stop the sweep.
    """

    checked: tuple[tuple[str, str], ...]
    notes: tuple[str, ...]


def run_preflight(planners: Iterable[tuple[str, str, object]], *, network: bool = True) -> PreflightResult:
    """Runs each planner's check.

    Args:
        planners: ``(planner name, model spec, planner instance)`` triples.
        network: also check the key and ask the server (else the spec only).

    Raises:
        PreflightError: naming each planner whose check failed, and why.
    """
    checked, notes, failures = [], [], []
    for name, model, planner in planners:
        check = getattr(planner, "preflight", None)
        if check is None:
            continue
        checked.append((name, model))
        try:
            notes += check(network=network)
        except (ValueError, RuntimeError) as err:  # ModelError is a RuntimeError
            failures.append(f"planner {name}" + (f" with --model {model}" if model else "") + f": {err}")
    if failures:
        raise PreflightError("\n".join(failures))
    return PreflightResult(tuple(checked), tuple(dict.fromkeys(notes)))
