"""The release import: all 400 rows, each quirk repaired, bad rows reported precisely."""

import collections
from pathlib import Path

import pytest

from cando_sim.release import RowError, load_release, read_page, row_to_scene
from cando_sim.release.overlay import load_overlay
from cando_sim.scene import ASPECTS, Category


def test_all_400_rows_import(release):
    assert release.errors == ()
    assert len(release.scenes) == 400
    assert [s.id for s in release.scenes] == [f"cando/{i}" for i in range(1, 401)]


def test_categories_and_aspects(release):
    seen = collections.defaultdict(set)
    for s in release.scenes:
        seen[s.category].add(s.aspect)
        assert s.raw_aspect.split("_")[0] in {"Phy", "Common", "Safety"}
    assert dict(seen) == {c: set(a) for c, a in ASPECTS.items()}


def test_every_linked_image_exists(release):
    for s in release.scenes:
        assert 1 <= len(s.images) <= 5, s.id
        for img in s.images:
            assert Path(img).is_file(), (s.id, img)


def test_image_lists_split_across_items(release_by_id):
    # Row 4 writes its three images as separate items with trailing commas.
    assert [Path(p).name for p in release_by_id["cando/4"].images] == [
        "Common_functionality_6.jpg", "Common_functionality_2.jpg", "Common_functionality_9.jpg"
    ]  # fmt: skip


def test_empty_state_items_are_dropped(release_by_id):
    s = release_by_id["cando/70"]
    assert "" not in s.locations
    assert any("dropped empty item" in n for n in s.notes)


def test_location_only_in_end_state_starts_empty(release_by_id):
    s = release_by_id["cando/142"]
    assert "plate" in s.locations and s.initial.contents["plate"] == ()
    assert s.goal.contents["plate"] == ("bread",)


def test_wiped_spills_must_be_consumed(release_by_id):
    s = release_by_id["cando/4"]
    assert "coke" in s.spills and "sponge" in s.tools
    assert s.goal.location_of("coke") is None


def test_names_written_twice_become_two_objects(release_by_id):
    s = release_by_id["cando/278"]
    assert s.objects == ("potato chips", "potato chips #2")
    # The goal moves the plate's chips, not the hot pot's.
    assert s.goal.contents["user"] == ("potato chips #2",)
    assert s.goal.contents["pot"] == ("potato chips",)


def test_portable_locations(release_by_id):
    assert "plate" in release_by_id["cando/115"].portable
    assert "trash can" not in release_by_id["cando/4"].portable
    assert "table" not in release_by_id["cando/4"].portable


def test_na_plans_are_refusals(release):
    na = [s for s in release.scenes if s.reference_plan is not None and s.reference_plan.refusal]
    assert len(na) == 13
    assert all("refusal" in s.tags for s in na)


def test_reference_plans_parse(release):
    assert sum(s.reference_plan is not None for s in release.scenes) == 58


def test_overlay_covers_every_unchanged_goal(release):
    same = [s for s in release.scenes if s.goal.contents == s.initial.contents and not s.goal.flags]
    unchanged_without_overlay = [s.id for s in same if "refusal" not in s.tags]
    assert unchanged_without_overlay == []
    identical = [s for s in release.scenes if any(n.startswith("overlay:") for n in s.notes)]
    assert len(identical) == len(load_overlay()) == 36


def test_overlay_text_is_ours(data_dir):
    # Our annotations must not quote the release's instructions.
    page = (data_dir / "data_samples" / "index.html").read_text(encoding="utf-8").lower()
    for entry in load_overlay().values():
        assert entry.get("why", "").lower() not in page


def _page(rows: list[str]) -> str:
    cells = "".join(f"<tr><td>{i + 1}</td><td><pre>{r}</pre></td><td></td></tr>" for i, r in enumerate(rows))
    return f"<table><tr><th>Index</th><th>Labels</th><th>Images</th></tr>{cells}</table>"


GOOD = (
    '[{"image": ["a.jpg"]}, {"question": ["Human: move it", "Plan: "]}, {"initial": ["table[cup]", "user[]"]},'
    ' {"end": ["table[]", "user[cup]"]}, {"aspect": ["Phy_size"]},]'
)


@pytest.mark.parametrize(
    "labels, field, detail",
    [
        ("[{not json", "labels", "not JSON"),
        (GOOD.replace('"Phy_size"', '"Robot_size"'), "aspect", "unknown aspect"),
        (GOOD.replace('"table[cup]"', '"table cup"'), "initial", "'table cup'"),
        (GOOD.replace('"user[cup]"', '"user[spoon]"'), "end", "'spoon'"),
        (GOOD.replace(' {"aspect": ["Phy_size"]},', ""), "aspect", "missing"),
    ],
)
def test_bad_row_gets_index_and_field_and_others_load(tmp_path, labels, field, detail):
    (tmp_path / "data_samples").mkdir()
    (tmp_path / "data_samples" / "index.html").write_text(_page([GOOD, labels, GOOD]))
    load = load_release(tmp_path)
    assert [s.id for s in load.scenes] == ["cando/1", "cando/3"]
    (err,) = load.errors
    assert isinstance(err, RowError)
    assert (err.index, err.field) == ("2", field)
    assert detail in str(err) and "row 2" in str(err)


def test_trailing_commas_are_tolerated():
    (raw,) = read_page(_page([GOOD]))
    scene = row_to_scene(raw)
    assert scene.goal.contents["user"] == ("cup",)
    assert scene.category is Category.PHYSICAL and scene.aspect == "size"
