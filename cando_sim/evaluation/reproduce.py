"""``cando reproduce paper``: the seed paper's grid of runs, and its tables with our numbers beside the paper's.

The grid, one cell per setting (each runs once per model, over the release by default,
scored against the release's own goals as the paper scored them):

  * Figure 3 (the bottleneck study): ``baseline`` (direct planning), ``initial`` (with the
    ground-truth initial state), ``initial+goal``;
  * Figure 4 (the main results): ``baseline``, ``cot``, ``rap``, ``neuroground``;
  * Table 2 (alternative data settings): ``baseline``, ``text only`` (no images), and the
    baseline on the real-photo samples only (``cando:real``; no runs of its own);
  * Table 3 (the ablation): Figure 4's cells and ``neuroground w/o engine``.

Before it runs, the command prints what each cell costs: model calls, and an estimate of
the tokens (:func:`estimate`); ``--dry-run`` stops there. The runs go into one store,
``OUT/results.sqlite``, so a rerun resumes. The report (``OUT/report/``) starts with each
of the paper's tables: the paper's published numbers (:data:`PAPER_NUMBERS`, from
``paper_numbers.json``, which names the figure or table of each) beside ours, with 95 %
intervals.
"""

from __future__ import annotations

import argparse
import dataclasses
import functools
import json
import sys
from collections.abc import Sequence
from importlib import resources
from pathlib import Path

from cando_sim.evaluation.config import Configuration

__all__ = ["Cell", "GRID", "CHARS_PER_TOKEN", "TOKENS_PER_IMAGE", "paper_numbers", "estimate", "paper_sections",
           "add_reproduce_parser", "cmd_reproduce"]  # fmt: skip

#: Characters per token of English prompt text, for the estimate (OpenAI's rule of thumb).
CHARS_PER_TOKEN = 4.0
#: Tokens one image costs, for the estimate: OpenAI's high-detail price of a 512 x 512 tile
#: plus the base (170 + 85); larger images cost more tiles, Claude and Gemini price differently.
TOKENS_PER_IMAGE = 255
#: The goal source the paper scored (the release's own end states).
PAPER_GOALS = "release"


@dataclasses.dataclass(frozen=True)
class Cell:
    """One setting of the paper's grid.

    Attributes:
        name: the cell's name (``paper_numbers.json`` refers to it).
        planner: the planner.
        guidance: ground-truth states given.
        images: images shown.
        used_by: the paper's figures and tables that show it.
    """

    name: str
    planner: str
    guidance: str = "none"
    images: str = "original"
    used_by: tuple[str, ...] = ()

    def configuration(self, model: str, goals: str = PAPER_GOALS) -> Configuration:
        return Configuration(model=model, planner=self.planner, guidance=self.guidance, images=self.images,
                             goals=goals)  # fmt: skip


GRID = (
    Cell("baseline", "direct", used_by=("Figure 3", "Figure 4", "Table 2", "Table 3")),
    Cell("initial", "direct", guidance="initial", used_by=("Figure 3",)),
    Cell("initial+goal", "direct", guidance="initial+goal", used_by=("Figure 3",)),
    Cell("cot", "cot", used_by=("Figure 4", "Table 3")),
    Cell("rap", "rap", used_by=("Figure 4", "Table 3")),
    Cell("neuroground", "neuroground", used_by=("Figure 4", "Table 3")),
    Cell("text only", "direct", images="none", used_by=("Table 2",)),
    Cell("neuroground w/o engine", "neuroground-noengine", used_by=("Table 3",)),
)


@functools.cache
def paper_numbers() -> dict:
    """The paper's published numbers (``paper_numbers.json``)."""
    text = resources.files("cando_sim.evaluation").joinpath("paper_numbers.json").read_text(encoding="utf-8")
    return json.loads(text)


# -- the estimate ---------------------------------------------------------------------------
def _tasks(scenes, cell: Cell, goals: str, data=None) -> list:
    """The tasks a cell's planner sees (the demonstration picked from the reference plans: no engine search)."""
    from cando_sim.evaluation.goals import with_goals
    from cando_sim.planning import choose_demonstration, images_for, make_task

    scenes = [with_goals(s, goals, data=data) for s in scenes]
    by_source: dict[str, list] = {}
    for s in scenes:
        by_source.setdefault(s.source, []).append(s)
    tasks = []
    for s in scenes:
        demo = choose_demonstration(s, by_source[s.source], lambda d: d.reference_plan)
        images = images_for(s, "none" if cell.images == "none" else "original")
        tasks.append(make_task(s, guidance=cell.guidance, images=images, demonstration=demo))
    return tasks


def estimate(planner, tasks: Sequence) -> dict:
    """What a cell costs per model: ``calls`` and the tokens, estimated without asking.

    Tokens in are the prompts' characters over :data:`CHARS_PER_TOKEN` plus
    :data:`TOKENS_PER_IMAGE` per image; tokens out are the most the calls may write.
    """
    check = getattr(planner, "cost_estimate", None)
    if check is None:
        return {"calls": 0, "tokens_in": 0, "max_tokens_out": 0}
    parts = [check(t) for t in tasks]
    return {
        "calls": sum(p["calls"] for p in parts),
        "tokens_in": round(sum(p["input_chars"] / CHARS_PER_TOKEN + p["images"] * TOKENS_PER_IMAGE for p in parts)),
        "max_tokens_out": sum(p["max_output_tokens"] for p in parts),
    }


# -- the paper's tables ---------------------------------------------------------------------
def paper_sections(report, models: Sequence[str], scenes_by_kind: dict[str, set[str]]) -> list:
    """Each of the paper's tables: its rows, the paper's numbers per model, ours per model (with ``±``).

    Args:
        report: the report of the grid's store.
        models: our models, in order.
        scenes_by_kind: scene ids by a row's ``scenes`` (``real``).
    """
    from cando_sim.evaluation.report import MEAN, Section, _mean_validity, _validity
    from cando_sim.evaluation.tables import pct_ci

    numbers = paper_numbers()
    paper_models = numbers["models"]
    cells = {c.name: c for c in GRID}
    goals = {c.goals for c in report.configurations.values()} or {PAPER_GOALS}
    goal = PAPER_GOALS if PAPER_GOALS in goals else sorted(goals)[0]
    rows_by_config: dict[Configuration, list] = {}
    for r in report.rows:
        rows_by_config.setdefault(r.configuration, []).append(r)
    sections = []
    for table in numbers["tables"]:
        header = ["setting", "category", *(f"paper {m['name']}" for m in paper_models.values())]
        header += [f"ours {m}" for m in models] + ([f"ours {m} physical" for m in models] if report.physics else [])
        rows = []
        for row in table["rows"]:
            cell = cells[row["cell"]]
            ours, ours_phys = [], []
            for m in models:
                rs = rows_by_config.get(cell.configuration(m, goal), [])
                if row.get("scenes"):
                    rs = [r for r in rs if r.scene in scenes_by_kind.get(row["scenes"], set())]
                if row["category"] == MEAN:
                    v = _mean_validity(m, {c: [r for r in rs if r.category == c] for c in
                                           ("commonsense", "physical", "safety")}, report.physics)  # fmt: skip
                else:
                    v = _validity(row["category"], m, [r for r in rs if r.category == row["category"]],
                                  report.physics)  # fmt: skip
                ours.append(pct_ci(v.symbolic_pct, v.symbolic_ci))
                ours_phys.append(pct_ci(v.physical_pct, v.physical_ci))
            label = row["row"] + (f" ({row['scenes']} images)" if row.get("scenes") else "")
            rows.append((label, "mean of categories" if row["category"] == MEAN else row["category"],
                         *(row[k] for k in paper_models), *ours, *(ours_phys if report.physics else [])))  # fmt: skip
        note = (f"{table['id']} of the paper ({table['label']}): {table['title']}. The paper's numbers (its three "
                f"models) beside ours (symbolic plan validity, %, ±: half the 95 % interval), scored against the "
                f"{goal} goals.")  # fmt: skip
        sections.append(Section(f"Paper {table['id']}: {table['title']}", note, tuple(header), tuple(rows)))
    return sections


# -- the command ----------------------------------------------------------------------------
def add_reproduce_parser(sub, parents) -> None:
    """Registers ``cando reproduce``."""
    s = sub.add_parser("reproduce", parents=parents, help="run the paper's grid and lay out its tables beside ours",
                       description="Run the seed paper's grid (Figures 3 and 4, Tables 2 and 3) for each model into "
                       "OUT/results.sqlite (resumable), and write OUT/report with the paper's numbers beside "
                       "ours.")  # fmt: skip
    s.add_argument("what", choices=("paper",), help="what to reproduce: the seed paper")
    s.add_argument("--model", action="append", required=True, metavar="M", help="provider:model (repeat)")
    s.add_argument("--base-url", help="API base URL (OpenAI-compatible servers)")
    s.add_argument("--temperature", type=float, metavar="T", help="sampling temperature sent to the model")
    s.add_argument("--option", action="append", metavar="KEY=VALUE", help="planner option, e.g. iterations=20")
    s.add_argument("--scenes", default="cando", metavar="SELECTOR", help="the scenes (default: cando, all 400)")
    s.add_argument("--workers", type=int, metavar="N", help="worker processes (default: all CPUs)")
    s.add_argument("--physics", action="store_true", help="run each plan in physics too (default: symbolic only)")
    s.add_argument("--timeout", type=float, default=300.0, metavar="S", help="limit of one run, seconds (0: none)")
    s.add_argument("--retry-errors", action="store_true", help="run again the rows recorded as errors or timeouts")
    s.add_argument("--goals", choices=("release", "annotated"), default=PAPER_GOALS,
                   help="the goals scored (default: release, as the paper)")  # fmt: skip
    s.add_argument("--preflight", action=argparse.BooleanOptionalAction, default=True,
                   help="check each model's key and server before any run (default)")  # fmt: skip
    s.add_argument("--allow-mixed", action="store_true", help="resume a store written by other versions")
    s.add_argument("--price", action="append", metavar="MODEL=IN,OUT", help="dollars per million tokens in, out")
    s.add_argument("--no-render", action="store_true", help="skip rendering each scene's overview")
    s.add_argument("--dry-run", action="store_true", help="print the calls and tokens per cell, and stop")
    s.add_argument("--out", required=True, metavar="DIR", help="the folder for results.sqlite and report/")
    s.set_defaults(func=cmd_reproduce)


def cmd_reproduce(args) -> int:
    import os

    from cando_sim.cli_planners import build_planners, given_options, preflight
    from cando_sim.cli_support import CliError, emit, format_table, parse_prices
    from cando_sim.evaluation.config import run_versions
    from cando_sim.evaluation.jobs import SweepConfig
    from cando_sim.evaluation.report import write_report
    from cando_sim.evaluation.selector import IMAGE_KINDS, SelectorError, select_scenes
    from cando_sim.evaluation.store import ResultStore, StoreError
    from cando_sim.evaluation.sweep import git_commit, make_jobs, run_sweep
    from cando_sim.release.source import DataNotFoundError, find_data_dir

    models = list(dict.fromkeys(args.model))
    options = given_options(argparse.Namespace(model=None, base_url=args.base_url, temperature=args.temperature,
                                                option=args.option))  # fmt: skip
    prices = parse_prices(args.price)
    try:
        scenes = select_scenes(args.scenes, data=args.data).scenes
    except SelectorError as err:
        raise CliError(f"--scenes: {err}") from None
    except DataNotFoundError as err:
        raise CliError(str(err)) from None
    built = {cell.name: build_planners([cell.planner], models, options) for cell in GRID}
    plan = []
    for cell in GRID:
        tasks = _tasks(scenes, cell, args.goals, args.data)
        for _, model, planner in built[cell.name]:
            plan.append({"cell": cell.name, "planner": cell.planner, "guidance": cell.guidance, "images": cell.images,
                         "model": model, "used_by": list(cell.used_by), "scenes": len(scenes),
                         **estimate(planner, tasks)})  # fmt: skip
    totals = {k: sum(p[k] for p in plan) for k in ("calls", "tokens_in", "max_tokens_out")}
    table = format_table([(p["cell"], p["model"], ", ".join(p["used_by"]), p["scenes"], f"{p['calls']:,}",
                           f"{p['tokens_in']:,}", f"{p['max_tokens_out']:,}") for p in plan],
                         ("cell", "model", "paper", "scenes", "model calls", "tokens in (est.)",
                          "tokens out (at most)"))  # fmt: skip
    text = (f"cando reproduce paper: {len(GRID)} cells x {len(models)} models over {len(scenes)} scenes "
            f"(goals: {args.goals}; physics {'on' if args.physics else 'off'})\n\n{table}\n\n"
            f"total: {totals['calls']:,} model calls, about {totals['tokens_in']:,} tokens in and at most "
            f"{totals['max_tokens_out']:,} out. Tokens in: prompt characters / {CHARS_PER_TOKEN:g} + "
            f"{TOKENS_PER_IMAGE} per image; RAP's calls are its search's upper bound.")  # fmt: skip
    if args.dry_run:
        emit(args, {"cells": plan, "totals": totals, "dry_run": True}, text)
        return 0
    if not args.json:
        print(text + "\n", file=sys.stderr)
    preflight([b for bs in built.values() for b in bs], network=args.preflight)
    out = Path(args.out)
    store_path = out / "results.sqlite"
    needs_release = any(s.source == "cando" for s in scenes)
    data = str(find_data_dir(args.data)) if needs_release else None
    commit = git_commit()
    try:
        with ResultStore(store_path) as store:
            common = {"physics": args.physics, "timeout_s": args.timeout if args.timeout > 0 else None,
                      "data": data, "goals": args.goals, "planner_options": tuple(sorted(options.items())),
                      "commit": commit}  # fmt: skip
            store.claim_settings(SweepConfig(**common).settings())
            store.claim_versions(run_versions(commit), allow_mixed=args.allow_mixed)
            summaries = []
            for cell in GRID:
                config = SweepConfig(guidance=cell.guidance, images=cell.images, **common)
                jobs = make_jobs(scenes, [(cell.planner, m) for _, m, _ in built[cell.name]], range(1))
                s = run_sweep(store, jobs, config, workers=args.workers or os.cpu_count() or 1,
                              progress=not args.json, retry_failed=args.retry_errors, scenes=scenes)  # fmt: skip
                summaries.append({"cell": cell.name} | s.to_dict())
    except StoreError as err:
        raise CliError(f"--out: {err}") from None
    except KeyboardInterrupt:
        print(f"cando reproduce: interrupted; the finished rows are in {store_path}: run the same command to resume",
              file=sys.stderr)  # fmt: skip
        return 130
    from cando_sim.evaluation.report import read_stores

    report, _ = read_stores([store_path], prices=prices)
    kinds = {k: {s.id for s in scenes if test(s)} for k, test in IMAGE_KINDS.items()}
    sections = paper_sections(report, models, kinds)
    files = write_report([store_path], out / "report", render=not args.no_render, data=args.data, prices=prices,
                         sections=sections)  # fmt: skip
    ran = sum(s["ran"] for s in summaries)
    errors = sum(s["errors"] + s["timeouts"] for s in summaries)
    emit(args, {"cells": summaries, "store": str(store_path), "report": files.to_dict()},
         f"{ran} runs now ({errors} errors or timeouts) -> {store_path}\nreport: {files.html}\n"
         f"  markdown: {files.markdown} (the paper's tables first)")  # fmt: skip
    return 0
