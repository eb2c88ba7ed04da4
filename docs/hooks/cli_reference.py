"""MkDocs hook: writes the command-line reference from the ``cando`` argparse parser at build time.

A page holding the marker ``<!-- cando-cli-reference -->`` gets, in its place, one section per
subcommand (``cando``, ``cando scenes``, ..., ``cando data fetch``): the command's one-line
description and its ``--help`` output, examples included. Nothing is written by hand, so the
page cannot drift from the parser (``cando_sim.cli.build_parser``).
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

MARKER = "<!-- cando-cli-reference -->"
#: The help is formatted at this width, whatever the terminal that builds the docs.
HELP_COLUMNS = "100"


def _reference() -> str:
    root = str(Path(__file__).resolve().parents[2])
    if root not in sys.path:
        sys.path.insert(0, root)  # the checkout, when cando-sim is not installed
    os.environ["COLUMNS"] = HELP_COLUMNS
    from cando_sim.cli import build_parser
    from cando_sim.cli_help import subcommands

    parts = []
    for path, parser in subcommands(build_parser()):
        name = " ".join(("cando", *path))
        anchor = "-".join(("cando", *path))
        level = "#" * min(2 + max(len(path) - 1, 0), 4)
        parts += [f"{level} `{name}` {{#{anchor}}}", "", parser.description or "", "", "```text",
                  parser.format_help().rstrip(), "```", ""]  # fmt: skip
    return "\n".join(parts)


def on_page_markdown(markdown: str, page, config, files) -> str:  # noqa: ARG001 - MkDocs' hook signature
    """Replaces the marker with the generated reference."""
    return markdown.replace(MARKER, _reference()) if MARKER in markdown else markdown
