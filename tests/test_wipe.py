"""The wipe judged by the tool's contact footprint: adversarial placements of the tool.

Each probe sets up ``builtin/spill_cleanup`` (a sponge from the sink, the juice on the
counter) under the ``ideal`` robot and wipes in a way that must not pass: held above the
surface, or swept over too little of the patch. The wipe that does pass is in
``test_primitives`` and ``test_runner``.
"""

from __future__ import annotations

import pytest

from cando_sim.builtin import load_builtin
from cando_sim.physics import spills
from cando_sim.physics.primitives import Controller, PrimitiveError
from cando_sim.physics.verbs import wiping
from cando_sim.physics.world import build_world


def _sponge_at_the_counter() -> Controller:
    scene = next(s for s in load_builtin().scenes if s.id == "builtin/spill_cleanup")
    world = build_world(scene, seed=0, robot="ideal")
    ctrl = Controller(world, world.physics())
    ctrl.wait(1.0)
    ctrl.go("sink")
    ctrl.pick("sponge")
    ctrl.go("counter")
    return ctrl


def _drawn(ctrl: Controller) -> int:
    return int((ctrl.physics.model.geom_rgba[spills.geom_ids(ctrl.world, ctrl.physics, "juice"), 3] > 0).sum())


def test_a_tool_held_above_the_surface_wipes_nothing():
    ctrl = _sponge_at_the_counter()
    count = ctrl.world.spills["juice"].count
    # 8 mm up: the sponge passes over every piece, a sampled-distance rule would call it wiped.
    with pytest.raises(PrimitiveError) as err:
        wiping.wipe(ctrl, "juice", extra_height=0.008)
    assert err.value.reason == "unreachable" and "never touched the surface" in err.value.detail
    assert spills.spill_fractions(ctrl.world, ctrl.physics, ctrl.facts)["juice"] == {"counter": 1.0}
    assert _drawn(ctrl) == count and ctrl.facts.liquids["juice"] == "counter"


def test_a_dab_on_the_spill_misses_and_says_how_much_it_took(monkeypatch):
    ctrl = _sponge_at_the_counter()
    # A dab at the patch's side: the sponge pressed once, no stroke, its middle 6 cm beside the
    # spill's. Its face covers part of the patch; "the tool came down over the spill" passes it.
    monkeypatch.setattr(wiping, "WIPE_LANES", 1)
    monkeypatch.setattr(wiping, "WIPE_SWEEP", 0.0)
    with pytest.raises(PrimitiveError) as err:
        wiping.wipe(ctrl, "juice", aim_offset=0.06)
    assert err.value.reason == "missed"
    got = spills.spill_fractions(ctrl.world, ctrl.physics, ctrl.facts)["juice"]
    assert 0.0 < got["sponge"] < wiping.WIPE_MIN_FRACTION
    assert f"took up {got['sponge']:.0%} of the juice" in err.value.detail
    assert ctrl.facts.liquids["juice"] == "counter"  # still a spill there, for the judge


def test_a_reset_lays_the_spill_again():
    ctrl = _sponge_at_the_counter()
    ctrl.wipe("juice")
    assert spills.spill_fractions(ctrl.world, ctrl.physics, ctrl.facts)["juice"]["sponge"] >= wiping.WIPE_MIN_FRACTION
    ctrl.world.reset(ctrl.physics)
    fresh = Controller(ctrl.world, ctrl.physics)
    assert spills.spill_fractions(ctrl.world, ctrl.physics, fresh.facts)["juice"] == {"counter": 1.0}
    assert _drawn(ctrl) == ctrl.world.spills["juice"].count
