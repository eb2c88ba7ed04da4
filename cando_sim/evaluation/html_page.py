"""The report's static HTML page: ``index.html``, one file, with relative links to ``charts/`` and ``media/``.

The page holds the charts, the tables of the Markdown report (every one keyed by
configuration), an index of scenes with each configuration's verdicts, and one section per
scene: the instruction, the release's original images and our rendered overview, the
reference plan, and for each run the plan, both verdicts, the failure with the divergence
step and the failure kind, and the run's video in a ``<video controls>`` element when there is one. It needs no server
and no script: open it in a browser.
"""

from __future__ import annotations

import html
import json
from collections.abc import Sequence
from pathlib import Path

from cando_sim.evaluation.media import Media, safe_name
from cando_sim.evaluation.report import Report, natural_key
from cando_sim.evaluation.store import RunRow
from cando_sim.evaluation.tables import (
    AVERAGES_NOTE,
    comparison_table,
    config_table,
    diagnostics_tables,
    failure_table,
    length_table,
    taxonomy_details_table,
    taxonomy_table,
    validity_table,
)

__all__ = ["write_page", "EAGER_SCENES"]

#: Scene sections whose images load at once; later ones load as they scroll into view.
EAGER_SCENES = 8
#: Width of a run's video in the runs table, CSS pixels (the 480x360 recording at half size).
VIDEO_WIDTH = 240

_CSS = """
body { font: 14px/1.45 system-ui, -apple-system, "Segoe UI", Roboto, "DejaVu Sans", sans-serif; color: #1f2328;
       margin: 0 auto; max-width: 1280px; padding: 0 24px 48px; }
h1 { font-size: 26px; margin: 24px 0 4px; } h2 { font-size: 20px; margin-top: 32px; border-bottom: 1px solid #d0d7de; }
h3 { font-size: 16px; margin: 0 0 6px; } .muted { color: #656d76; } nav a { margin-right: 14px; }
table { border-collapse: collapse; margin: 8px 0 16px; font-size: 13px; }
th, td { border: 1px solid #d0d7de; padding: 3px 8px; vertical-align: top; text-align: left; }
th { background: #f6f8fa; } tr:nth-child(even) td { background: #fbfcfd; }
td.num { text-align: right; font-variant-numeric: tabular-nums; }
.charts img { max-width: 100%; height: auto; border: 1px solid #d0d7de; margin: 4px 8px 8px 0; }
.ok { color: #1a7f37; font-weight: 600; } .bad { color: #cf222e; font-weight: 600; }
.warn { color: #9a6700; font-weight: 600; }
.scene { border: 1px solid #d0d7de; border-radius: 6px; padding: 12px 14px; margin: 14px 0; }
.tag { display: inline-block; background: #ddf4ff; color: #0550ae; border-radius: 10px; padding: 0 8px;
       font-size: 12px; margin-left: 6px; }
.images { display: flex; flex-wrap: wrap; gap: 8px; margin: 8px 0; }
.images figure { margin: 0; } .images img { height: 150px; width: auto; border: 1px solid #d0d7de; }
.images figcaption { font-size: 11px; color: #656d76; }
code, .plan { font-family: ui-monospace, "DejaVu Sans Mono", monospace; font-size: 12px; }
.plan { white-space: pre-wrap; word-break: break-word; max-width: 520px; }
video.run { display: block; background: #000; border: 1px solid #d0d7de; }
details pre { white-space: pre-wrap; max-height: 240px; overflow: auto; background: #f6f8fa; padding: 6px; }
"""


def _e(x) -> str:
    return html.escape("-" if x is None else str(x))


def _table(header: Sequence[str], rows: Sequence[Sequence], *, raw: bool = False) -> str:
    def cell(x) -> str:
        if isinstance(x, int | float) and not isinstance(x, bool):
            return f'<td class="num">{x:.1f}</td>' if isinstance(x, float) else f'<td class="num">{x}</td>'
        return f"<td>{x if raw else _e(x)}</td>"

    head = "".join(f"<th>{_e(h)}</th>" for h in header)
    body = "".join("<tr>" + "".join(cell(x) for x in r) + "</tr>" for r in rows)
    return f"<table><thead><tr>{head}</tr></thead><tbody>{body}</tbody></table>"


def _verdict(ok: bool | None, yes: str, no: str) -> str:
    if ok is None:
        return '<span class="muted">-</span>'
    return f'<span class="ok">{yes}</span>' if ok else f'<span class="bad">{no}</span>'


def _tables(report: Report) -> str:
    parts = ["<h2 id='tables'>Plan validity</h2>",
             "<p class='muted'>Validity is the symbolic verdict (the paper's metric); success is the physical "
             "verdict, judged from the final poses. A run that raised or timed out fails each verdict it did "
             "not reach.</p>",
             "<h3>By category (%)</h3>",
             f"<p class='muted'>{_e(AVERAGES_NOTE).replace('`', '')}</p>",
             _table(*validity_table(report.by_category, report.configs, report.physics, "category")),
             "<h3>By aspect (%)</h3>",
             _table(*validity_table(report.by_aspect, report.configs, report.physics, "aspect")),
             "<h3>By plan length (%), in the paper's bins</h3>", _table(*length_table(report))]  # fmt: skip
    if report.comparisons:
        parts += ["<h2 id='comparisons'>Paired comparisons</h2>",
                  "<p class='muted'>Configurations that differ in one field, on the (scene, seed) pairs both ran: "
                  "the exact McNemar test on the discordant pairs.</p>", _table(*comparison_table(report))]  # fmt: skip
    parts.append("<h2 id='diagnostics'>Error taxonomy of invalid plans</h2>")
    if report.taxonomy:
        parts += [_table(*taxonomy_table(report)), "<h3>Most frequent details</h3>",
                  _table(*taxonomy_details_table(report))]  # fmt: skip
    else:
        parts.append("<p>No invalid plans.</p>")
    for title, table in diagnostics_tables(report).items():
        parts += [f"<h2>{_e(title)}</h2>", _table(*table)]
    if report.physics:
        parts.append("<h2 id='agreement'>Symbolic &times; physical agreement</h2><div class='images'>")
        for a in report.agreement:
            parts.append(
                f"<div><h3>{_e(a.config)}</h3>"
                + _table(
                    ["", "physical success", "physical failure"],
                    [
                        ["symbolic valid", a.valid_success, a.valid_failure],
                        ["symbolic invalid", a.invalid_success, a.invalid_failure],
                    ],
                )  # fmt: skip
                + f"<p class='muted'>agree on {_e(a.agreement_pct)} % of {a.judged} judged runs"
                + (f"; {a.not_judged} not judged" if a.not_judged else "")
                + "</p></div>"
            )
        parts.append("</div>")
    parts.append("<h2 id='failures'>Failures by type</h2>")
    if report.failures:
        if report.physics:
            parts.append("<p class='muted'>Physical failures read <code>count (of them, symbolically valid "
                         "plans)</code>.</p>")  # fmt: skip
        parts.append(_table(*failure_table(report)))
    else:
        parts.append("<p>No failures.</p>")
    if report.physics:
        parts.append("<h2 id='disagreements'>Where physics disagrees with symbols</h2>")
        if report.disagreements:
            parts.append(_table(
                ["scene", "configuration", "seed", "symbolic", "physical", "failure", "divergence", "detail"],
                [[f"<a href='#{_anchor(r.scene)}'>{_e(r.scene)}</a>", _e(report.label_of(r)), r.seed,
                  _verdict(r.symbolic_valid, "valid", "invalid"), _verdict(r.physical_success, "success", "failure"),
                  _e(r.physical_failure), _divergence(r), _e(r.physical_detail)] for r in report.disagreements],
                raw=True,
            ))  # fmt: skip
        else:
            parts.append("<p>None: every judged run has the same verdict in physics as in symbols.</p>")
    if report.errors:
        parts.append("<h2 id='errors'>Run errors</h2>")
        parts.append(_table(["scene", "configuration", "seed", "status", "error"],
                            [[f"<a href='#{_anchor(r.scene)}'>{_e(r.scene)}</a>", _e(report.label_of(r)), r.seed,
                              _e(r.status), _e(r.error)] for r in report.errors], raw=True))  # fmt: skip
    return "\n".join(parts)


def _anchor(scene_id: str) -> str:
    return "scene-" + safe_name(scene_id)


def _divergence(r: RunRow) -> str:
    if r.divergence_step is None:
        return '<span class="muted">-</span>'
    return f"step {r.divergence_step}: <code>{_e(r.divergence_action)}</code>"


def _tally(rows: Sequence[RunRow], physics: bool) -> str:
    def frac(k: int, n: int, label: str) -> str:
        cls = "ok" if k == n else "bad" if k == 0 else "warn"
        return f'<span class="{cls}">{label} {k}/{n}</span>'

    if not rows:
        return '<span class="muted">-</span>'
    n = len(rows)
    out = frac(sum(bool(r.symbolic_valid) for r in rows), n, "sym")
    if physics:
        out += " " + frac(sum(bool(r.physical_success) for r in rows), n, "phys")
    return out


def _scene_index(report: Report, by_scene: dict[str, list[RunRow]]) -> str:
    rows = []
    for sid in sorted(by_scene, key=natural_key):
        info = report.scenes.get(sid, {})
        rs = by_scene[sid]
        label = f"{info.get('category', rs[0].category)}/{info.get('aspect', rs[0].aspect)}"
        tallies = [_tally([r for r in rs if report.label_of(r) == c], report.physics) for c in report.configs]
        rows.append([f"<a href='#{_anchor(sid)}'>{_e(sid)}</a>", _e(label), *tallies])
    return _table(["scene", "category/aspect", *report.configs], rows, raw=True)


def _images(sid: str, media: Media, eager: bool) -> str:
    sm = media.scenes.get(sid)
    if sm is None or (not sm.originals and sm.rendered is None):
        return '<p class="muted">no images</p>'
    lazy = "" if eager else ' loading="lazy"'
    figs = [
        f'<figure><a href="{_e(p)}"><img src="{_e(p)}" alt="original image {k + 1} of {_e(sid)}"{lazy}></a>'
        f"<figcaption>original {k + 1}</figcaption></figure>"
        for k, p in enumerate(sm.originals)
    ]
    if sm.rendered is not None:
        src = _e(sm.rendered)
        figs.append(f'<figure><a href="{src}"><img src="{src}" alt="rendered overview of {_e(sid)}"{lazy}></a>'
                    "<figcaption>rendered overview</figcaption></figure>")  # fmt: skip
    return '<div class="images">' + "".join(figs) + "</div>"


def _video(path: str, poster: str | None) -> str:
    """A run's H.264 video, played in the page. Its first frame is the poster, so the page shows it
    at once without loading every video of a long report (``preload="metadata"``)."""
    shown = f' poster="{_e(poster)}"' if poster else ""
    return (f'<video class="run" controls muted playsinline preload="metadata" width="{VIDEO_WIDTH}"{shown}>'
            f'<source src="{_e(path)}" type="video/mp4">your browser cannot play MP4 (H.264)</video>'
            f'<div class="muted">open: <a href="{_e(path)}">{_e(Path(path).name)}</a></div>')  # fmt: skip


def _run_cells(r: RunRow, report: Report, media: Media) -> list[str]:
    plan = f'<div class="plan">{_e(r.plan)}</div>' if r.plan is not None else '<span class="muted">no plan</span>'
    if r.raw_output:
        plan += f"<details><summary>raw model output</summary><pre>{_e(r.raw_output)}</pre></details>"
    if r.engine_used is not None:
        plan += f'<div class="muted">engine plan used: {"yes" if r.engine_used else "no (model plan)"}</div>'
    sym = _verdict(r.symbolic_valid, "VALID", "INVALID") + f"<br><span class='muted'>{_e(r.symbolic_reason)}</span>"
    if not report.physics:
        phys = '<span class="muted">not run</span>'
    elif r.physical_success is None:
        phys = '<span class="muted">-</span>'
    else:
        phys = _verdict(r.physical_success, "SUCCESS", f"FAILURE: {_e(r.physical_failure)}")
        if r.physical_detail:
            phys += f"<br><span class='muted'>{_e(r.physical_detail)}</span>"
    if r.status != "ok":
        phys += f"<br><span class='bad'>{_e(r.status)}: {_e(r.error)}</span>"
        if r.traceback:
            phys += f"<details><summary>traceback</summary><pre>{_e(r.traceback)}</pre></details>"
    video = media.videos.get(r.key)
    link = _video(video, media.posters.get(r.key)) if video else '<span class="muted">-</span>'
    wall = f"{r.wall_s:.1f}" if r.wall_s is not None else "-"
    if r.failure_kind:
        sym += f"<br><span class='warn'>{_e(r.failure_kind)}</span>"
    return [_e(report.label_of(r)), str(r.seed), plan, sym, phys, _divergence(r), link, wall]


def _scene_sections(report: Report, by_scene: dict[str, list[RunRow]], media: Media) -> str:
    out = []
    for k, sid in enumerate(sorted(by_scene, key=natural_key)):
        info = report.scenes.get(sid, {})
        rs = by_scene[sid]
        ref = info.get("reference_plan")
        runs = _table(["configuration", "seed", "plan", "symbolic", "physical", "divergence", "video", "wall s"],
                      [_run_cells(r, report, media) for r in rs], raw=True)  # fmt: skip
        out.append(
            f'<section class="scene" id="{_anchor(sid)}"><h3>{_e(sid)}'
            f'<span class="tag">{_e(info.get("category", rs[0].category))} / {_e(info.get("aspect", rs[0].aspect))}'
            f"</span></h3><p><b>Instruction:</b> {_e(info.get('instruction'))}</p>"
            + _images(sid, media, k < EAGER_SCENES)
            + (f"<p><b>Reference plan:</b> <code>{_e(ref)}</code></p>" if ref is not None else "")
            + runs
            + "</section>"
        )
    return "\n".join(out)


def write_page(report: Report, out: Path, *, charts: Sequence[str], media: Media, sections: Sequence = ()) -> str:
    """Writes ``index.html`` into the report folder ``out``; returns its path. ``sections`` come first."""
    by_scene: dict[str, list[RunRow]] = {}
    order = {c: k for k, c in enumerate(report.configs)}
    for r in sorted(report.rows, key=lambda r: (order[report.label_of(r)], r.seed)):
        by_scene.setdefault(r.scene, []).append(r)
    ok = sum(r.status == "ok" for r in report.rows)
    versions = next((json.loads(r.versions) for r in report.rows if r.versions), {})
    chart_html = "".join(
        f'<img src="{_e(Path(c).relative_to(out).as_posix())}" alt="{_e(Path(c).stem.replace("_", " "))}">'
        for c in charts
    )
    notes = "".join(f"<li>{_e(n)}</li>" for n in (*report.notes, *media.notes))
    page = f"""<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><meta name="viewport" content="width=device-width, initial-scale=1">
<title>cando-sim evaluation report</title><style>{_CSS}</style></head><body>
<h1>cando-sim evaluation report</h1>
<p class="muted">Stores <code>{_e(report.store)}</code>: {len(report.rows)} runs ({ok} judged,
{len(report.errors)} errors or timeouts) of {len(by_scene)} scenes; {len(report.configs)} configurations;
seeds {_e(", ".join(map(str, report.seeds)))}; physics {"on" if report.physics else "off"}.
Generated {_e(report.generated_at)}; cando-sim {_e(versions.get("cando-sim"))}, MuJoCo {_e(versions.get("mujoco"))},
commit {_e(versions.get("commit"))}.</p>
<nav><a href="#charts">charts</a><a href="#configurations">configurations</a><a href="#tables">tables</a>
<a href="#diagnostics">diagnostics</a><a href="#failures">failures</a>
<a href="#scenes">scenes</a><a href="report.md">report.md</a><a href="report.json">report.json</a></nav>
{f"<ul class='muted'>{notes}</ul>" if notes else ""}
{
        "".join(
            f"<h2>{_e(sec.title)}</h2><p class='muted'>{_e(sec.note)}</p>" + _table(sec.header, sec.rows)
            for sec in sections
        )
    }
<h2 id="charts">Charts</h2><div class="charts">{chart_html}</div>
<h2 id="configurations">Configurations</h2>
<p class="muted">Each configuration, and the versions that judged its runs.</p>
{_table(*config_table(report))}
{_tables(report)}
<h2 id="scenes">Scenes</h2>
{_scene_index(report, by_scene)}
{_scene_sections(report, by_scene, media)}
</body></html>
"""
    path = out / "index.html"
    path.write_text(page, encoding="utf-8")
    return str(path)
