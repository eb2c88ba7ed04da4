"""The release import: all 400 rows, each quirk repaired, bad rows reported precisely."""

import collections
import json
from pathlib import Path

import pytest

from cando_sim.release import DATA_PAGE, RowError, load_release, read_page, row_to_scene
from cando_sim.release.overlay import content_key, load_overlay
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
    annotated = [s for s in release.scenes if s.annotation is not None]
    assert len(annotated) == 36
    # Every entry matches the rows it was written for; rows 37 and 369 hold one task and share one entry.
    assert {s.annotation for s in annotated} == set(load_overlay())
    assert sorted(int(s.name) for s in annotated) == sorted(r for e in load_overlay().values() for r in e["rows"])
    assert len(load_overlay()) == 35


def test_overlay_keys_are_the_rows_content(release):
    plain = {s.id: s for s in load_release(release.root, overlay=False).scenes}
    for s in release.scenes:
        if s.annotation is not None:
            assert content_key(plain[s.id]) == s.annotation
            assert plain[s.id].annotation is None and not any(n.startswith("overlay:") for n in plain[s.id].notes)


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


def _release_layout(rows: list[dict | str]) -> str:
    """A data page in the release's HTML layout: Index, the labels (a JSON list of one-key objects, or the
    text of a row's ``<pre>`` as written), the images."""
    cells = []
    for i, row in enumerate(rows, start=1):
        labels = row if isinstance(row, str) else json.dumps([{k: v} for k, v in row.items()], indent=4)
        names = [] if isinstance(row, str) else row["image"]
        imgs = "".join(f'<img src="../img/mine/{n}" alt="Image" style="width:200px;">' for n in names)
        cells.append(f"<tr>\n<td>{i}</td>\n<td><pre>{labels}</pre></td>\n<td>{imgs}</td>\n</tr>")
    head = "<tr><th>Index</th><th>Labels</th><th>Images</th></tr>"
    return f"<!DOCTYPE html><html><body><h2>My tasks</h2><table>{head}{''.join(cells)}</table></body></html>"


def _task(k: int) -> dict:
    """Task ``k`` of our own page: hand the user cup k (a cup, as annotated release row 19 asks to fill)."""
    return {"image": [f"mine_{k}.jpg"], "question": [f"Human: Please bring me cup {k}.", "Plan: "],
            "initial": ["table[cup]", "user[]"], "end": ["table[]", "user[cup]"],
            "aspect": ["Common_functionality"]}  # fmt: skip


def _write_page(root: Path, rows: list[dict | str]) -> None:
    (root / "data_samples").mkdir(parents=True)
    (root / DATA_PAGE).write_text(_release_layout(rows), encoding="utf-8")


def test_another_page_gets_no_annotations_at_the_annotated_row_numbers(tmp_path, cando):
    # Rows 12, 19 and 20 of the release are annotated; here they are other tasks. Keyed by row
    # number, row 12 got a faucet's flags (and was skipped) and row 19 a cup to fill.
    _write_page(tmp_path, [_task(k) for k in range(1, 21)])
    load = load_release(tmp_path)
    assert load.errors == ()
    assert [s.id for s in load.scenes] == [f"cando/{i}" for i in range(1, 21)]
    for s in load.scenes:
        assert s.annotation is None and dict(s.goal.flags) == {} and "refusal" not in s.tags, s.id
        assert not any(n.startswith("overlay:") for n in s.notes), s.id
    code, out, err = cando("show", "cando/19", "--data", tmp_path)
    assert code == 0, err
    assert "annotation:  none" in out and "filled" not in out


def test_an_annotated_task_keeps_its_annotation_at_another_row(tmp_path, data_dir, release_by_id, cando):
    # Release row 12's labels as written (read from the mirror now, written only to tmp_path), at row 3.
    rows = read_page((data_dir / DATA_PAGE).read_text(encoding="utf-8"))
    (row_12,) = [r for r in rows if r.index_text == "12"]
    _write_page(tmp_path, [_task(1), _task(2), row_12.labels_text])
    by_id = {s.id: s for s in load_release(tmp_path).scenes}
    moved = by_id["cando/3"]
    assert moved.annotation == release_by_id["cando/12"].annotation is not None
    assert dict(moved.goal.flags) == {("on", "faucet"): False} and ("on", "faucet") in moved.initial.flags
    assert by_id["cando/1"].annotation is None
    code, out, _ = cando("show", "cando/3", "--data", tmp_path)
    assert code == 0 and f"annotation:  applied: overlay.json[{moved.annotation}]" in out
    assert "overlay: our annotation" in out and "written for release row 12" in out
