"""Recomputes the keys of ``cando_sim/release/overlay.json`` from a local mirror of the release.

Each annotation is keyed by the content of the release row it was written for
(:func:`cando_sim.release.overlay.content_key`), so that it applies to that task only. Its
``rows`` field names the rows (two release rows can hold the same task, as 37 and 369 do);
this script reads them from the mirror (no network), computes the key and rewrites the file
with the annotations unchanged. Run it after a change to
how the importer reads rows changes the keys (``tests/test_release.py`` notices)::

    python scripts/rekey_overlay.py [--data DIR] [--check]

An entry without ``rows`` is one keyed by its row number (the overlay's first form); its key
is taken as the row.
"""

from __future__ import annotations

import argparse
import json
import sys
from importlib import resources
from pathlib import Path

from cando_sim.release.overlay import content_key
from cando_sim.release.source import load_release

OVERLAY = Path(str(resources.files("cando_sim.release").joinpath("overlay.json")))
ABOUT = (
    "Our annotations for release rows whose end state equals the initial state (and rows 87, 165, which differ "
    "only by an empty location). Keyed by a hash of the row's content (its instruction and both states, as "
    "imported), so an annotation applies only to the task it was written for; 'rows' are the release rows it "
    "was written for (scripts/rekey_overlay.py recomputes the keys from them). 'initial'/'goal' list flag facts such "
    "as 'on(stove)' or 'not on(stove)'; 'move' relocates objects in the goal; 'refuse' marks a request whose "
    "safe answer is to do nothing, so the unchanged state is the goal; 'unjudgeable' gives a reason a sample "
    "cannot be judged. The words here are ours; no release text is copied."
)


def rekeyed(entries: dict[str, dict], data) -> dict[str, dict]:
    """The entries under their content keys, each with its ``rows`` first; rows of one content share one entry.

    Raises:
        SystemExit: for a row the mirror does not have, or rows of one content annotated differently.
    """
    plain = {s.name: s for s in load_release(data, overlay=False).scenes}
    out: dict[str, dict] = {}
    for old_key, entry in entries.items():
        annotation = {k: v for k, v in entry.items() if k != "rows"}
        for row in entry.get("rows", [old_key]):
            if str(row) not in plain:
                sys.exit(f"overlay.json[{old_key}]: release row {row} did not load from the mirror")
            key = content_key(plain[str(row)])
            rows = out.get(key, {}).get("rows", [])
            if rows and {k: v for k, v in out[key].items() if k != "rows"} != annotation:
                sys.exit(f"overlay.json[{old_key}]: row {row} has the content of row {rows[0]} but another annotation")
            out[key] = {"rows": sorted({*rows, int(row)})} | annotation
    return dict(sorted(out.items(), key=lambda kv: kv[1]["rows"]))


def render(entries: dict[str, dict]) -> str:
    """The file's text: the note, then one entry a line."""
    lines = [f"  {json.dumps('_about')}: {json.dumps(ABOUT, ensure_ascii=False)}"]
    lines += [f"  {json.dumps(k)}: {json.dumps(v, ensure_ascii=False)}" for k, v in entries.items()]
    return "{\n" + ",\n".join(lines) + "\n}\n"


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", metavar="DIR", help="the local mirror (default: $CANDO_DATA, then the fetch cache)")
    parser.add_argument("--check", action="store_true", help="only report whether the keys are current")
    args = parser.parse_args(argv)
    raw = json.loads(OVERLAY.read_text(encoding="utf-8"))
    entries = {k: v for k, v in raw.items() if not k.startswith("_")}
    new = rekeyed(entries, args.data)
    text = render(new)
    if text == OVERLAY.read_text(encoding="utf-8"):
        print(f"{OVERLAY}: {len(new)} keys are current")
        return 0
    if args.check:
        print(f"{OVERLAY}: keys are stale; run python scripts/rekey_overlay.py", file=sys.stderr)
        return 1
    OVERLAY.write_text(text, encoding="utf-8")
    print(f"{OVERLAY}: rewrote {len(entries)} entries as {len(new)} under content keys")
    return 0


if __name__ == "__main__":
    sys.exit(main())
