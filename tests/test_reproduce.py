"""``cando reproduce paper``: the grid's cost before it runs, the grid on a handful of release scenes with one
fake model (a local server on 127.0.0.1), a resume, and the report with the paper's numbers beside ours."""

from __future__ import annotations

import json

from fake_models import FakeModelServer

from cando_sim.evaluation.reproduce import GRID, paper_numbers
from cando_sim.evaluation.store import ResultStore

#: Three real-photo samples (safety, commonsense, physical) and a synthetic commonsense one.
SCENES = "cando/1,cando/19,cando/17,cando/4"
#: A RAP search of one iteration, one step deep, one candidate: a handful of calls per scene.
SMALL_RAP = ("--option", "iterations=1", "--option", "depth=1", "--option", "width=1")


def test_the_paper_numbers_name_their_figure_or_table_and_cells():
    numbers = paper_numbers()
    cells = {c.name for c in GRID}
    assert [t["id"] for t in numbers["tables"]] == ["Figure 3", "Figure 4", "Table 2", "Table 3"]
    for table in numbers["tables"]:
        assert table["label"].startswith(("fig:", "tab:"))
        for row in table["rows"]:
            assert row["cell"] in cells and all(isinstance(row[m], int | float) for m in numbers["models"])
    fig4 = {(r["cell"], r["category"]): r for r in numbers["tables"][1]["rows"]}
    assert fig4[("neuroground", "safety")]["gpt4v"] == 55.0 and fig4[("rap", "commonsense")]["claude"] == 28.3


def test_a_dry_run_prints_the_calls_per_cell_and_runs_nothing(cando, tmp_path, data_dir):
    code, out, _ = cando("reproduce", "paper", "--model", "openai:gpt-4o", "--scenes", SCENES, "--dry-run",
                         "--json", "--out", tmp_path / "paper", "--data", data_dir)  # fmt: skip
    assert code == 0
    data = json.loads(out)
    cells = {c["cell"]: c for c in data["cells"]}
    assert list(cells) == [c.name for c in GRID]
    assert all(c["calls"] == 4 for name, c in cells.items() if name != "rap")  # one call per scene
    assert cells["rap"]["calls"] == 4 * (1 + 10 * 16 * (2 + 3))  # the search's upper bound with the defaults
    assert cells["text only"]["tokens_in"] < cells["baseline"]["tokens_in"] < cells["initial+goal"]["tokens_in"]
    assert data["totals"]["calls"] == sum(c["calls"] for c in cells.values())
    assert not (tmp_path / "paper").exists()


def test_the_grid_runs_resumes_and_lays_out_the_paper_tables(cando, tmp_path, data_dir, monkeypatch):
    monkeypatch.setenv("CANDO_RESPONSE_CACHE", str(tmp_path / "responses.sqlite"))
    with FakeModelServer({"fake": lambda task: "Plan: done()"}) as server:
        args = ("reproduce", "paper", "--model", "vllm:fake", "--base-url", server.url, "--scenes", SCENES,
                "--workers", 1, "--no-render", "--json", *SMALL_RAP, "--out", tmp_path / "paper", "--data",
                data_dir)  # fmt: skip
        code, out, err = cando(*args)
        assert code == 0, err
        data = json.loads(out)
        assert sum(c["ran"] for c in data["cells"]) == 4 * len(GRID) and all(c["errors"] == 0 for c in data["cells"])
        code, out, _ = cando(*args)  # a rerun resumes: nothing runs again
        assert code == 0 and sum(c["ran"] for c in json.loads(out)["cells"]) == 0
    with ResultStore(tmp_path / "paper" / "results.sqlite", create=False) as store:
        rows = store.rows()
    assert {r.goals for r in rows} == {"release"} and {r.model for r in rows} == {"vllm:fake"}
    assert {(r.planner, r.guidance, r.images) for r in rows} == {(c.planner, c.guidance, c.images) for c in GRID}
    report = json.loads((tmp_path / "paper" / "report" / "report.json").read_text())
    titles = [s["title"] for s in report["sections"]]
    assert [t.split(":")[0] for t in titles] == ["Paper Figure 3", "Paper Figure 4", "Paper Table 2", "Paper Table 3"]
    fig3 = report["sections"][0]["rows"][0]
    assert (fig3["setting"], fig3["category"], fig3["paper Claude Opus"]) == ("Baseline", "commonsense", 31)
    # Of the two commonsense scenes, cando/19 keeps its initial state under the release's goals ("done()" is
    # valid) and cando/4 does not: 50 %, and an interval as wide as the two scenes allow.
    assert fig3["ours vllm:fake"] == "50.0 ±50.0"
    real = next(r for r in report["sections"][2]["rows"] if "real" in r["setting"])
    assert real["paper GPT-4V"] == 35.8 and real["category"] == "mean of categories"
    md = (tmp_path / "paper" / "report" / "report.md").read_text()
    assert md.index("## Paper Figure 3") < md.index("## Configurations")
