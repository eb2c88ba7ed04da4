"""Parsing the release's data page, ``data_samples/index.html``.

The page is one HTML table. Each row has three cells: the 1-based index, a ``<pre>``
holding a JSON list of one-key objects (``image``, ``question``, ``initial``, ``end``,
``aspect`` and sometimes ``plan_human``), and the ``<img src="../img/...">`` tags.
"""

from __future__ import annotations

import dataclasses
import html.parser
import posixpath

__all__ = ["DATA_PAGE", "RawRow", "read_page", "image_links"]

#: Path of the data page relative to the release root.
DATA_PAGE = "data_samples/index.html"


@dataclasses.dataclass(frozen=True)
class RawRow:
    """One table row as written: nothing is interpreted yet.

    Attributes:
        position: 0-based position of the row among the data rows.
        index_text: the text of the first cell (the release's 1-based Index).
        labels_text: the JSON text inside ``<pre>``.
        image_srcs: the ``src`` of every ``<img>`` in the row, as written.
    """

    position: int
    index_text: str
    labels_text: str
    image_srcs: tuple[str, ...]


class _TableParser(html.parser.HTMLParser):
    def __init__(self):
        super().__init__(convert_charrefs=True)
        self.rows: list[tuple[list[str], list[str]]] = []
        self._cells: list[str] | None = None
        self._imgs: list[str] = []
        self._text: list[str] | None = None

    def handle_starttag(self, tag, attrs):
        if tag == "tr":
            self._cells, self._imgs = [], []
        elif tag in ("td", "th") and self._cells is not None:
            self._text = []
        elif tag == "img" and self._cells is not None:
            src = dict(attrs).get("src")
            if src:
                self._imgs.append(src)

    def handle_endtag(self, tag):
        if tag in ("td", "th") and self._text is not None and self._cells is not None:
            self._cells.append("".join(self._text))
            self._text = None
        elif tag == "tr" and self._cells is not None:
            self.rows.append((self._cells, self._imgs))
            self._cells = None

    def handle_data(self, data):
        if self._text is not None:
            self._text.append(data)


def read_page(text: str) -> list[RawRow]:
    """Returns the data rows of the page, skipping the header row.

    Args:
        text: the HTML of ``data_samples/index.html``.
    """
    parser = _TableParser()
    parser.feed(text)
    parser.close()
    rows = []
    for cells, imgs in parser.rows:
        if not cells or not any(c.strip() for c in cells):
            continue
        if len(cells) >= 2 and cells[0].strip().lower() == "index":
            continue  # header
        rows.append(
            RawRow(
                position=len(rows),
                index_text=cells[0].strip(),
                labels_text=cells[1] if len(cells) > 1 else "",
                image_srcs=tuple(imgs),
            )
        )
    return rows


def image_links(rows: list[RawRow]) -> list[str]:
    """Every image the page links, as paths relative to the release root (``img/...``)."""
    seen: dict[str, None] = {}
    for row in rows:
        for src in row.image_srcs:
            seen[resolve_src(src)] = None
    return list(seen)


def resolve_src(src: str) -> str:
    """Maps an ``<img src>`` on the data page to a path relative to the release root."""
    path = posixpath.normpath(posixpath.join(posixpath.dirname(DATA_PAGE), src))
    return path.lstrip("/")
