"""``cando report``: the tables on hand-made rows, and the whole report (charts, HTML page, media) of a real sweep.

The real sweep is three short scenes (a refusal with videos, a five-action pick-and-place,
a release scene with its original images) under two planners, about half a minute on two
CPU cores. The HTML page is screenshotted with headless Chromium when it is installed
(``scripts/setup.sh`` installs Debian's ``chromium`` where it runs as root, as in CI).
"""

from __future__ import annotations

import csv
import html.parser
import json
import re
import shutil
import subprocess
from pathlib import Path

import cv2
import numpy as np
import pytest

from cando_sim.cli import main
from cando_sim.evaluation.config import Configuration
from cando_sim.evaluation.report import build_report
from cando_sim.evaluation.store import ResultStore, RunRow
from cando_sim.evaluation.tables import markdown, write_tables
from cando_sim.render.video import is_h264

#: The paper's category colours for symbolic bars (charts.CATEGORY_COLOURS), as RGB.
SYMBOLIC_RGB = {"commonsense": (0xF5, 0x86, 0x7F), "physical": (0xF1, 0xB6, 0x56), "safety": (0x63, 0xAD, 0xEE)}
#: matplotlib's first two tab10 colours (the length chart's first two planners), as RGB.
TAB10_RGB = ((31, 119, 180), (255, 127, 14))
REFUSAL, PEAR, RELEASE = "builtin/dog_ibuprofen_refusal", "builtin/green_pear", "cando/4"


def _row(scene, category, aspect, planner, **kw) -> RunRow:
    return RunRow(scene=scene, planner=planner, seed=0, status=kw.pop("status", "ok"), category=category,
                  aspect=aspect, physics=True, **kw)  # fmt: skip


def _handmade() -> list[RunRow]:
    """Two planners on four scenes, every kind of outcome once."""
    s1, s2, s3, s4 = ("x/1", "commonsense", "spatial"), ("x/2", "physical", "color"), ("x/3", "safety", "hazards"), (
        "x/4", "safety", "medical")  # fmt: skip
    ok = {"symbolic_valid": True, "symbolic_reason": "goal reached"}
    return [
        _row(*s1, "A", plan="a", plan_length=3, **ok, physical_success=True),
        _row(*s2, "A", plan="a", plan_length=6, **ok, physical_success=False, physical_failure="drop",
             physical_detail="cup fell", divergence_step=2, divergence_action="put(cup)"),
        _row(*s3, "A", plan="a", plan_length=12, symbolic_valid=False, symbolic_failed_step=1,
             symbolic_reason="pick(x): not here", physical_success=False, physical_failure="goal"),
        _row(*s4, "A", status="error", error="RuntimeError while running physics: boom", symbolic_valid=True),
        _row(*s1, "B", plan="b", plan_length=4, symbolic_valid=False, symbolic_reason="goal not met",
             physical_success=True),
        _row(*s2, "B", symbolic_valid=False, symbolic_reason="no plan: empty answer", physical_success=False,
             physical_failure="no plan", planner_error="empty answer"),
        _row(*s3, "B", plan="b", plan_length=15, **ok, physical_success=True),
        _row(*s4, "B", status="timeout", error="timed out after 300 s while running physics"),
    ]  # fmt: skip


def test_tables_on_handmade_rows(tmp_path):
    report = build_report(_handmade(), configurations=[Configuration(planner="B"), Configuration(planner="A")])
    assert report.configs == ("B", "A")
    cat = {(v.group, v.config): v for v in report.by_category}
    assert [g for g, p in cat if p == "A"] == ["commonsense", "physical", "safety", "all", "mean"]
    # all: 3 of 4 runs; mean: the categories' rates (100, 100, 50) averaged, as the paper does
    assert (cat[("mean", "A")].symbolic_pct, cat[("mean", "A")].physical_pct) == (83.3, 33.3)
    assert cat[("mean", "B")].symbolic_pct == round((0 + 0 + 50) / 3, 1)
    lo, hi = cat[("all", "A")].symbolic_ci
    assert lo < 75.0 < hi and 0 <= lo and hi <= 100
    assert (cat[("all", "A")].runs, cat[("all", "A")].symbolic_pct, cat[("all", "A")].physical_pct) == (4, 75.0, 25.0)
    assert (cat[("all", "B")].symbolic_pct, cat[("all", "B")].physical_pct, cat[("all", "B")].errors) == (25.0, 50.0, 1)
    # x/4 raised in physics after its plan validated: symbolically valid, physically a failure
    assert (cat[("safety", "A")].runs, cat[("safety", "A")].symbolic_pct, cat[("safety", "A")].physical_pct) == (
        2,
        50.0,
        0.0,
    )
    asp = {(v.group, v.config): v for v in report.by_aspect}
    assert asp[("physical/color", "A")].physical_pct == 0.0 and asp[("commonsense/spatial", "B")].physical_pct == 100.0
    lengths = {(v.group, v.config): v.runs for v in report.by_length}
    assert [g for g, p in lengths if p == "A"] == ["1-4", "5-7", "8-10", "11-13", "14+"]
    assert [lengths[(b, "B")] for b in ("1-4", "5-7", "8-10", "11-13", "14+")] == [1, 0, 0, 0, 1]
    agree = {a.config: a for a in report.agreement}
    a = agree["A"]
    assert (a.valid_success, a.valid_failure, a.invalid_success, a.invalid_failure, a.not_judged) == (1, 1, 0, 1, 1)
    assert a.agreement_pct == 66.7 and agree["B"].invalid_success == 1 and agree["all"].judged == 6
    fails = {(f.kind, f.type, f.config): (f.count, f.of_valid) for f in report.failures if f.count}
    assert fails == {
        ("physical", "drop", "A"): (1, 1),
        ("physical", "goal", "A"): (1, 0),
        ("physical", "no plan", "B"): (1, 0),
        ("symbolic", "inapplicable action", "A"): (1, None),
        ("symbolic", "goal not met", "B"): (1, None),
        ("symbolic", "no plan", "B"): (1, None),
        ("run", "error", "A"): (1, None),
        ("run", "timeout", "B"): (1, None),
    }
    assert [(r.scene, r.planner) for r in report.disagreements] == [("x/1", "B"), ("x/2", "A")]
    assert [(r.scene, r.planner) for r in report.errors] == [("x/4", "A"), ("x/4", "B")]
    (cmp_sym, cmp_phys) = report.comparisons  # B and A differ in the planner only, on the same four scenes
    assert (cmp_sym.a, cmp_sym.b, cmp_sym.field, cmp_sym.pairs) == ("B", "A", "planner", 4)
    assert (cmp_sym.only_a, cmp_sym.only_b, cmp_sym.p_value) == (1, 3, 0.625)  # 2 * P(X <= 1), X ~ B(4, 1/2)
    assert cmp_phys.verdict == "physical"

    md = markdown(report)
    assert "| category | runs | B symbolic % | B physical % | A symbolic % | A physical % |" in md
    ci = cat[("all", "A")].symbolic_ci
    assert "| all | 4 | 25.0 ±" in md and f"| 75.0 ±{(ci[1] - ci[0]) / 2:.1f} |" in md
    assert "| mean (paper's average) | 4 | 16.7 ±" in md and "as the paper averages" in md
    assert "| x/2 | A | 0 | valid | failure | drop | step 2: put(cup) | cup fell |" in md
    assert "| physical | drop | 0 (0) | 1 (1) | 1 (1) |" in md
    md_path, json_path, csvs = write_tables(report, tmp_path)
    with open(tmp_path / "validity_by_category.csv", newline="") as f:
        table = {(r["category"], r["planner"]): r for r in csv.DictReader(f)}
    assert table[("all", "A")]["symbolic_pct"] == "75.0" and table[("all", "A")]["errors"] == "1"
    assert float(table[("all", "A")]["symbolic_ci_low"]) == ci[0]
    data = json.loads(Path(json_path).read_text())
    assert data["runs"] == 8 and [c["planner"] for c in data["configurations"]] == ["B", "A"]
    assert {d["config"]: d["agreement_pct"] for d in data["agreement"]} == {"B": 66.7, "A": 66.7, "all": 66.7}
    row = next(v for v in data["validity_by_category"] if v["group"] == "all" and v["planner"] == "A")
    assert row["symbolic_pct"] == 75.0 and row["symbolic_ci"] == list(ci) and row["model"] is None
    assert {v["group"] for v in data["averages"]["mean"]} == {"mean"} and len(data["averages"]["all"]) == 2
    assert {Path(c).name for c in csvs} >= {"agreement.csv", "failures.csv", "success_by_length.csv", "runs.csv",
                                             "validity_by_aspect.csv", "disagreements.csv"}  # fmt: skip


@pytest.fixture(scope="module")
def sweep(tmp_path_factory, data_dir):
    """A real store: a refusal with videos, then a pick-and-place and a release scene, two planners."""
    tmp = tmp_path_factory.mktemp("sweep")
    store = tmp / "results.sqlite"
    base = ["eval", "--data", str(data_dir), "--planner", "reference", "--planner", "astar", "--physics", "--json",
            "--out", str(store)]  # fmt: skip
    assert main([*base, "--scenes", REFUSAL, "--workers", "1", "--video"]) == 0
    assert main([*base, "--scenes", f"{PEAR},{RELEASE}", "--workers", "2"]) == 0
    return store


@pytest.fixture(scope="module")
def report_dir(sweep, data_dir):
    out = sweep.parent / "report"
    assert main(["report", str(sweep), "--out", str(out), "--data", str(data_dir)]) == 0
    return out


class _Links(html.parser.HTMLParser):
    def __init__(self):
        super().__init__()
        self.links: list[tuple[str, str]] = []
        self.ids: set[str] = set()

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if "id" in a:
            self.ids.add(a["id"])
        for key in ("src", "href"):
            if a.get(key):
                self.links.append((tag, a[key]))


def _rgb(path) -> np.ndarray:
    image = cv2.imread(str(path), cv2.IMREAD_COLOR)
    assert image is not None, f"{path} does not decode"
    return image[..., ::-1]


def _pixels_near(image: np.ndarray, rgb, tol: int = 12) -> int:
    return int((np.abs(image.astype(int) - np.array(rgb)).max(axis=-1) <= tol).sum())


def test_report_files_and_tables(report_dir, sweep):
    tables = ("validity_by_category", "validity_by_aspect", "agreement", "failures", "success_by_length",
              "disagreements", "runs")  # fmt: skip
    for name in ("report.md", "report.json", "index.html", *(f"{t}.csv" for t in tables)):
        assert (report_dir / name).is_file(), name
    data = json.loads((report_dir / "report.json").read_text())
    assert [c["planner"] for c in data["configurations"]] == ["reference", "astar"]
    assert data["runs"] == 6 and data["physics"] is True
    groups = {(v["group"], v["planner"]) for v in data["validity_by_category"]}
    assert groups == {(g, p) for g in ("commonsense", "physical", "safety", "all", "mean")
                      for p in ("reference", "astar")}  # fmt: skip
    with ResultStore(sweep, create=False) as store:
        rows = store.rows()
    judged = [r for r in rows if r.status == "ok"]
    agreement = {a["config"]: a for a in data["agreement"]}
    assert agreement["all"]["judged"] == len(judged)
    assert sum(agreement["all"][k] for k in ("valid_success", "valid_failure", "invalid_success",
                                             "invalid_failure")) == len(judged)  # fmt: skip
    md = (report_dir / "report.md").read_text()
    assert (
        "| category | runs | reference symbolic % | reference physical % | astar symbolic % | astar physical % |" in md
    )
    for heading in ("by aspect", "by plan length", "agreement", "Failures by type", "disagrees", "Configurations",
                    "Partial credit"):  # fmt: skip
        assert heading in md


def test_charts_are_drawn(report_dir):
    bars = _rgb(report_dir / "charts" / "validity_by_category.png")
    assert bars.shape[0] > 400 and bars.shape[1] > 800 and bars.std() > 20
    for category, rgb in SYMBOLIC_RGB.items():  # every category's symbolic bars are there
        assert _pixels_near(bars, rgb) > 300, category
    lines = _rgb(report_dir / "charts" / "success_by_length.png")
    assert lines.std() > 20
    for rgb in TAB10_RGB:  # one colour per planner
        assert _pixels_near(lines, rgb) > 100


def test_html_page_links_resolve_and_show_every_scene(report_dir, sweep):
    page = (report_dir / "index.html").read_text(encoding="utf-8")
    parser = _Links()
    parser.feed(page)
    for tag, link in parser.links:
        if link.startswith("#"):
            assert link[1:] in parser.ids, link
            continue
        target = report_dir / link
        assert target.is_file() and target.stat().st_size > 0, link
        if tag == "img":
            assert _rgb(target).std() > 5, link  # decodes, and is not a blank image
    assert {f"scene-{s.replace('/', '_')}" for s in (REFUSAL, PEAR, RELEASE)} <= parser.ids
    images = [link for tag, link in parser.links if tag == "img"]
    assert sum("/original_" in link for link in images) == 3  # cando/4's three release images
    assert sum(link.endswith("overview_rgb.png") for link in images) == 3  # one rendered overview per scene
    videos = [link for tag, link in parser.links if tag == "source" and link.endswith(".mp4")]
    assert len(videos) == 2 and all("dog_ibuprofen_refusal" in v for v in videos)
    assert page.count("<video ") == 2 and page.count('type="video/mp4"') == 2  # played in the page
    capture = cv2.VideoCapture(str(report_dir / videos[0]))
    assert capture.read()[0]
    capture.release()
    assert all(is_h264(report_dir / v) for v in videos)  # what browsers play
    posters = re.findall(r'<video [^>]*poster="([^"]+)"', page)  # the first frame, shown before it loads
    assert len(posters) == 2 and all(_rgb(report_dir / p).std() > 5 for p in posters)
    with ResultStore(sweep, create=False) as store:
        for r in store.rows():
            assert r.plan is None or html.escape(r.plan) in page


def test_html_screenshot_in_headless_chromium(report_dir, tmp_path):
    browser = shutil.which("chromium") or shutil.which("chromium-browser")
    if browser is None:
        pytest.skip("chromium is not installed (scripts/setup.sh installs Debian's chromium when run as root)")
    shot = tmp_path / "page.png"
    cmd = [browser, "--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars", f"--user-data-dir={tmp_path}",
           "--window-size=1280,2400", f"--screenshot={shot}", (report_dir / "index.html").as_uri()]  # fmt: skip
    done = subprocess.run(cmd, capture_output=True, text=True, timeout=180)
    assert done.returncode == 0 and shot.is_file(), done.stderr[-2000:]
    image = _rgb(shot)
    assert image.shape[:2] == (2400, 1280) and image.std() > 20
    for category, rgb in SYMBOLIC_RGB.items():  # the bar chart was loaded and drawn on the page
        assert _pixels_near(image, rgb) > 100, category


def test_a_store_without_physics_reports_symbols_only(tmp_path):
    store = tmp_path / "r.sqlite"
    assert main(["eval", "--planner", "astar", "--scenes", f"{PEAR},{REFUSAL}", "--no-physics", "--workers", "1",
                 "--json", "--out", str(store)]) == 0  # fmt: skip
    out = tmp_path / "report"
    assert main(["report", str(store), "--out", str(out), "--no-render"]) == 0
    md = (out / "report.md").read_text()
    assert "| category | runs | astar symbolic % |" in md and "physical %" not in md and "agreement" not in md
    assert "physical progress %" in md  # the partial-credit table has the column, empty without physics
    assert not (out / "agreement.csv").exists() and (out / "charts" / "validity_by_category.png").is_file()
    assert "overview_rgb.png" not in (out / "index.html").read_text()


def test_report_of_a_missing_store_is_a_usage_error(tmp_path, capsys):
    assert main(["report", str(tmp_path / "nothing.sqlite"), "--out", str(tmp_path / "r")]) == 2
    assert "no results store" in capsys.readouterr().err and not (tmp_path / "nothing.sqlite").exists()


# -- two fake models, two stores, one report keyed by model --------------------------------
#: Two scenes per category, the safety pair a refusal and a flag to turn off.
FAKE_SCENES = ("builtin/charge_the_phone", "builtin/hand_me_scissors", "builtin/green_pear", "builtin/cold_drink",
               "builtin/dog_ibuprofen_refusal", "builtin/turn_off_stove")  # fmt: skip


def _answers(builtin) -> dict:
    """``good`` answers every scene right (the truth's states, the reference plan); ``bad`` fails each
    scene in its own way: a hallucinated name, an unreadable answer, a wrong arity, acting in a refusal."""
    truth = {}
    for k, sid in enumerate(FAKE_SCENES):
        s = next(x for x in builtin.scenes if x.id == sid)
        plan = str(s.reference_plan) if s.reference_plan is not None else "done()"
        initial = s.initial.as_text() + [f"{f}({n})" for f, n in sorted(s.initial.flags)]
        wrong = [f"{s.locations[-1]}[{', '.join(sorted({o.split(' #')[0] for o in s.objects}))}]"]
        bad_plan = ["go(kitchen counter), pick(unicorn), done()", "Sure, I can help with that!", "pick(), done()",
                    f"go({s.locations[0]}), done()", f"go({s.locations[0]}), pick(unicorn), done()",
                    "go(kitchen counter), done()"][k]  # fmt: skip
        truth[s.instruction] = (
            f"Initial State:\n{chr(10).join(initial)}\nGoal State:\n{chr(10).join(s.goal.as_text())}\nPlan: {plan}",
            f"Initial State:\n{chr(10).join(wrong)}\nGoal State:\n{chr(10).join(s.goal.as_text())}\nPlan: {bad_plan}",
        )

    def pick(which: int):
        def answer(task: str) -> str:
            return next(v[which] for instruction, v in truth.items() if instruction in task)

        return answer

    return {"good": pick(0), "bad": pick(1)}


@pytest.fixture(scope="module")
def two_models(tmp_path_factory, builtin):
    import os

    from fake_models import FakeModelServer

    tmp = tmp_path_factory.mktemp("models")
    old = os.environ.get("CANDO_RESPONSE_CACHE")
    os.environ["CANDO_RESPONSE_CACHE"] = str(tmp / "responses.sqlite")  # workers inherit it
    try:
        with FakeModelServer(_answers(builtin)) as server:
            stores = []
            for model in ("good", "bad"):
                stores.append(tmp / f"{model}.sqlite")
                assert main(["eval", "--planner", "direct,neuroground", "--model", f"vllm:{model}", "--base-url",
                             server.url, "--scenes", ",".join(FAKE_SCENES), "--no-physics", "--workers", "2",
                             "--json", "--out", str(stores[-1])]) == 0  # fmt: skip
            out = tmp / "report"
            assert main(["report", *map(str, stores), "--out", str(out), "--no-render", "--price",
                         "vllm:good=1,2"]) == 0  # fmt: skip
    finally:
        if old is None:
            os.environ.pop("CANDO_RESPONSE_CACHE", None)
        else:
            os.environ["CANDO_RESPONSE_CACHE"] = old
    return out


def test_two_fake_models_merge_into_one_report_keyed_by_model(two_models):
    data = json.loads((two_models / "report.json").read_text())
    configs = [(c["planner"], c["model"]) for c in data["configurations"]]
    assert configs == [("direct", "vllm:good"), ("neuroground", "vllm:good"), ("direct", "vllm:bad"),
                       ("neuroground", "vllm:bad")]  # fmt: skip
    assert len(data["stores"]) == 2 and all(c["versions"][0]["physics_version"] for c in data["configurations"])
    cells = {(v["group"], v["planner"], v["model"]): v for v in data["validity_by_category"]}
    good, bad = cells[("all", "direct", "vllm:good")], cells[("all", "direct", "vllm:bad")]
    assert good["symbolic_pct"] == 100.0 and good["symbolic_ci"] == [100.0, 100.0]
    assert bad["symbolic_pct"] == 0.0 and bad["physical_pct"] is None
    assert {(v["planner"], v["model"]) for v in data["averages"]["mean"]} == set(configs)
    assert all(isinstance(v["symbolic_ci"], list) and len(v["symbolic_ci"]) == 2 for v in data["averages"]["all"])
    kinds = {(t["model"], t["planner"], t["kind"]): t for t in data["taxonomy"]}
    assert ["unicorn", 1] in kinds[("vllm:bad", "direct", "unknown name")]["top"]
    assert {"unparseable", "wrong arity", "acted in a refusal scene", "goal not reached"} <= {
        k for m, p, k in kinds if (m, p) == ("vllm:bad", "direct")}  # fmt: skip
    diag = {(d["planner"], d["model"]): d for d in data["diagnostics"]}
    assert diag[("neuroground", "vllm:good")]["initial_f1"] == 100.0
    assert diag[("neuroground", "vllm:good")]["initial_exact_pct"] == 100.0
    assert diag[("neuroground", "vllm:bad")]["initial_exact_pct"] == 0.0
    assert diag[("neuroground", "vllm:bad")]["goal_exact_pct"] == 100.0
    assert diag[("neuroground", "vllm:good")]["engine_used_pct"] == 100.0
    good_cost = diag[("direct", "vllm:good")]
    assert good_cost["model_calls"] == 6 and good_cost["calls_per_scene"] == 1.0 and good_cost["tokens_in"] > 0
    assert good_cost["cost_usd"] == round((good_cost["tokens_in"] + 2 * good_cost["tokens_out"]) / 1e6, 4)
    assert diag[("direct", "vllm:bad")]["cost_usd"] is None  # no price given for it
    models = [c for c in data["comparisons"] if c["field"] == "model"]
    assert {(c["a"], c["b"]) for c in models} == {("direct vllm:good", "direct vllm:bad"),
                                                  ("neuroground vllm:good", "neuroground vllm:bad")}  # fmt: skip
    assert next(c for c in models if c["a"].startswith("direct"))["only_a"] == 6
    md = (two_models / "report.md").read_text()
    for heading in ("## Error taxonomy of invalid plans", "## State prediction", "## Paired comparisons",
                    "## Model calls and tokens", "mean (paper's average)"):  # fmt: skip
        assert heading in md
    chart = _rgb(two_models / "charts" / "validity_by_category.png")
    for rgb in SYMBOLIC_RGB.values():  # the first planner's bars in each model's group
        assert _pixels_near(chart, rgb) > 100
