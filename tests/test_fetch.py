"""Tests for cando_sim.release.fetch against a local HTTP server (127.0.0.1 only)."""

from __future__ import annotations

import collections
import contextlib
import dataclasses
import functools
import hashlib
import http.server
import json
import random
import re
import socket
import struct
import threading
import zlib
from pathlib import Path

import pytest

from cando_sim.release.fetch import MANIFEST, FetchError, fetch_release
from cando_sim.release.page import DATA_PAGE, image_links, read_page

MIRROR = Path(__file__).resolve().parents[1].parent / "shared" / "cando-data"

# Fast retries: the server fails on purpose, there is nothing to wait for.
FAST = {"progress": False, "retries": 3, "backoff": 0.001, "timeout": 5.0, "workers": 4}


# --- A counting, failure-injecting, Range-aware file server -------------------------------------------


@dataclasses.dataclass
class ServerState:
    """What the handler saw, and what it is told to do (keys are URL paths like ``/img/a.png``)."""

    counts: collections.Counter = dataclasses.field(default_factory=collections.Counter)
    ranges: list[tuple[str, str]] = dataclasses.field(default_factory=list)
    if_ranges: list[tuple[str, str]] = dataclasses.field(default_factory=list)
    fail_first: dict[str, int] = dataclasses.field(default_factory=dict)
    cut_first: dict[str, int] = dataclasses.field(default_factory=dict)
    honour_range: bool = True
    lock: threading.Lock = dataclasses.field(default_factory=threading.Lock)

    def image_gets(self) -> int:
        return sum(n for path, n in self.counts.items() if path.startswith("/img/"))


class Handler(http.server.SimpleHTTPRequestHandler):
    server: _Server

    def log_message(self, *args):
        pass

    def do_GET(self):
        state = self.server.state
        path = self.path.split("?", 1)[0]
        rng = self.headers.get("Range")
        with state.lock:
            state.counts[path] += 1
            n = state.counts[path]
            if rng:
                state.ranges.append((path, rng))
            if self.headers.get("If-Range"):
                state.if_ranges.append((path, self.headers["If-Range"]))
            fail = n <= state.fail_first.get(path, 0)
            cut = n <= state.cut_first.get(path, 0)
        if fail:
            self.send_error(500, "injected failure")
            return
        file = Path(self.translate_path(self.path))
        if not file.is_file():
            self.send_error(404)
            return
        data = file.read_bytes()
        etag = f'"{hashlib.sha256(data).hexdigest()[:16]}"'
        start = 0
        # If-Range: a Range only applies to the version the client already holds part of.
        if rng and state.honour_range and self.headers.get("If-Range", etag) == etag:
            start = int(re.fullmatch(r"bytes=(\d+)-", rng)[1])
            if start >= len(data):
                self.send_response(416)
                self.send_header("Content-Range", f"bytes */{len(data)}")
                self.send_header("Content-Length", "0")
                self.end_headers()
                return
        body = data[start:]
        self.send_response(206 if start else 200)
        if start:
            self.send_header("Content-Range", f"bytes {start}-{len(data) - 1}/{len(data)}")
        self.send_header("Content-Type", self.guess_type(str(file)))
        self.send_header("Content-Length", str(len(body)))
        self.send_header("ETag", etag)
        self.end_headers()
        # A cut response promises the whole body and then closes the connection half way.
        self.wfile.write(body[: len(body) // 2] if cut else body)


class _Server(http.server.ThreadingHTTPServer):
    daemon_threads = True
    state: ServerState


@contextlib.contextmanager
def serve(root: Path):
    """Serves ``root`` on 127.0.0.1; yields ``(base URL, ServerState)``."""
    server = _Server(("127.0.0.1", 0), functools.partial(Handler, directory=str(root)))
    server.state = ServerState()
    thread = threading.Thread(target=server.serve_forever, kwargs={"poll_interval": 0.05}, daemon=True)
    thread.start()
    try:
        yield f"http://127.0.0.1:{server.server_address[1]}", server.state
    finally:
        server.shutdown()
        server.server_close()
        thread.join()


# --- A tiny synthetic site in the release's layout ----------------------------------------------------


def _png(seed: int, size: int = 48) -> bytes:
    """A valid RGB PNG of noise (incompressible, so the file is a few kB)."""
    rng = random.Random(seed)
    raw = b"".join(b"\x00" + rng.randbytes(size * 3) for _ in range(size))

    def chunk(kind: bytes, data: bytes) -> bytes:
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))

    ihdr = struct.pack(">IIBBBBB", size, size, 8, 2, 0, 0, 0)
    return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b"")


def _jpeg(seed: int) -> bytes:
    """JPEG signature and markers around noise: enough for a signature check."""
    return b"\xff\xd8\xff\xe0\x00\x10JFIF\x00" + random.Random(seed).randbytes(6000) + b"\xff\xd9"


def _webp(seed: int) -> bytes:
    body = b"WEBPVP8 " + random.Random(seed).randbytes(6000)
    return b"RIFF" + struct.pack("<I", len(body)) + body


SYNTH_IMAGES = {
    "img/synth/a.png": lambda: _png(1),
    "img/synth/b.jpg": lambda: _jpeg(2),
    "img/synth/c.webp": lambda: _webp(3),
    "img/synth/d.png": lambda: _png(4),
}


def _row(index: int, srcs: list[str]) -> str:
    labels = json.dumps(
        [
            {"image": [", ".join(s.rsplit("/", 1)[-1] for s in srcs)]},
            {"question": ["Human: Can you hand me the cup?", "Plan: "]},
            {"initial": ["table[cup]", "user[]"]},
            {"end": ["table[]", "user[cup]"]},
            {"aspect": ["Phy_color"]},
        ],
        indent=4,
    )
    imgs = "".join(f'<img src="{s}" alt="Image" style="width:200px;">' for s in srcs)
    return f"<tr>\n<td>{index}</td>\n<td><pre>{labels}</pre></td>\n<td>{imgs}</td>\n</tr>\n"


def make_site(root: Path, srcs: list[str] | None = None, images: dict | None = None) -> Path:
    """Writes a data page with one row per ``src`` plus the images; returns ``root``."""
    images = SYNTH_IMAGES if images is None else images
    srcs = [f"../{rel}" for rel in images] if srcs is None else srcs
    rows = "".join(_row(i + 1, [src]) for i, src in enumerate(srcs))
    page = root / DATA_PAGE
    page.parent.mkdir(parents=True)
    page.write_text(
        f"<html><body><table>\n<tr><th>Index</th><th>Labels</th><th>Images</th></tr>\n{rows}</table></body></html>",
        encoding="utf-8",
    )
    for rel, make in images.items():
        (root / rel).parent.mkdir(parents=True, exist_ok=True)
        (root / rel).write_bytes(make())
    return root


def sha(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


@pytest.fixture
def site(tmp_path):
    """A synthetic site served over HTTP: ``(root, base URL, state)``."""
    root = make_site(tmp_path / "site")
    with serve(root) as (url, state):
        yield root, url, state


# --- The real mirror: full fetch, then resume ---------------------------------------------------------


needs_mirror = pytest.mark.skipif(not MIRROR.is_dir(), reason=f"no Can-Do mirror at {MIRROR}")


@pytest.fixture(scope="module")
def mirror_fetch(tmp_path_factory):
    """One full fetch of the mirror over HTTP: ``(report, dest, url, state)``."""
    dest = tmp_path_factory.mktemp("release")
    with serve(MIRROR) as (url, state):
        report = fetch_release(url, dest, **FAST)
        yield report, dest, url, state


@pytest.fixture(scope="module")
def mirror_links():
    return image_links(read_page((MIRROR / DATA_PAGE).read_text(encoding="utf-8")))


@needs_mirror
def test_full_fetch_mirrors_the_release(mirror_fetch, mirror_links):
    report, dest, _, state = mirror_fetch
    assert report.ok, report.failed
    assert report.rows == 400
    assert report.dest == dest.resolve()
    assert set(report.downloaded) == {*mirror_links, DATA_PAGE, "metadata.json"}
    assert report.skipped == ()
    for rel in [*mirror_links, DATA_PAGE, "metadata.json"]:
        assert sha(dest / rel) == sha(MIRROR / rel), rel
    assert report.bytes_downloaded == sum((MIRROR / rel).stat().st_size for rel in report.downloaded)
    assert state.image_gets() == len(mirror_links)  # One GET each: no needless retries.
    assert not list(dest.rglob("*.part"))
    manifest = json.loads((dest / MANIFEST).read_text())
    assert manifest["files"]["img/complex/complex_14.webp"] == {
        "size": (MIRROR / "img/complex/complex_14.webp").stat().st_size,
        "sha256": sha(MIRROR / "img/complex/complex_14.webp"),
    }
    assert manifest["partial"] == {}


@needs_mirror
def test_rerun_downloads_nothing(mirror_fetch, mirror_links):
    _, dest, url, state = mirror_fetch
    before = state.image_gets()
    report = fetch_release(url, dest, **FAST)
    assert report.ok
    assert report.downloaded == ()
    assert report.bytes_downloaded == 0
    assert set(report.skipped) == {*mirror_links, DATA_PAGE, "metadata.json"}
    assert state.image_gets() == before


@needs_mirror
def test_local_directory_source(tmp_path, mirror_links):
    report = fetch_release(str(MIRROR), tmp_path / "release", **FAST)
    assert report.ok and report.rows == 400
    assert len(report.downloaded) == len(mirror_links) + 2
    for rel in mirror_links[::10]:
        assert sha(tmp_path / "release" / rel) == sha(MIRROR / rel)
    assert (tmp_path / "release" / DATA_PAGE).read_bytes() == (MIRROR / DATA_PAGE).read_bytes()


# --- Resume and failure edges on the synthetic site ---------------------------------------------------


def test_rerun_refetches_exactly_the_damaged_files(site, tmp_path):
    root, url, state = site
    dest = tmp_path / "dest"
    assert fetch_release(url, dest, **FAST).ok
    (dest / "img/synth/a.png").unlink()
    truncated = dest / "img/synth/b.jpg"
    truncated.write_bytes(truncated.read_bytes()[:100])
    # Same size, other bytes: only the sha256 can tell.
    overwritten = dest / "img/synth/c.webp"
    overwritten.write_bytes(overwritten.read_bytes()[:-4] + b"XXXX")
    state.counts.clear()

    report = fetch_release(url, dest, **FAST)
    damaged = {"img/synth/a.png", "img/synth/b.jpg", "img/synth/c.webp"}
    assert report.ok
    assert set(report.downloaded) == damaged
    assert set(report.skipped) == {"img/synth/d.png", DATA_PAGE}
    assert {p for p in state.counts if p.startswith("/img/")} == {f"/{rel}" for rel in damaged}
    for rel in SYNTH_IMAGES:
        assert sha(dest / rel) == sha(root / rel)


def test_transient_500_is_retried(site, tmp_path):
    root, url, state = site
    state.fail_first["/img/synth/b.jpg"] = 2
    report = fetch_release(url, tmp_path / "dest", **FAST)
    assert report.ok, report.failed
    assert state.counts["/img/synth/b.jpg"] == 3
    assert sha(tmp_path / "dest/img/synth/b.jpg") == sha(root / "img/synth/b.jpg")


def test_persistent_500_fails_after_the_retries(site, tmp_path):
    _, url, state = site
    state.fail_first["/img/synth/b.jpg"] = 100
    report = fetch_release(url, tmp_path / "dest", **{**FAST, "retries": 2})
    assert [rel for rel, _ in report.failed] == ["img/synth/b.jpg"]
    assert "500" in report.failed[0][1] and "3 attempts" in report.failed[0][1]
    assert state.counts["/img/synth/b.jpg"] == 3
    assert not (tmp_path / "dest/img/synth/b.jpg").exists()


def test_missing_image_is_reported_and_the_rest_succeed(site, tmp_path):
    root, url, state = site
    (root / "img/synth/c.webp").unlink()
    dest = tmp_path / "dest"
    report = fetch_release(url, dest, **FAST)
    assert not report.ok
    assert len(report.failed) == 1
    rel, reason = report.failed[0]
    assert rel == "img/synth/c.webp" and "404" in reason
    assert state.counts["/img/synth/c.webp"] == 1  # A 404 is final: not retried.
    assert set(report.downloaded) == {"img/synth/a.png", "img/synth/b.jpg", "img/synth/d.png", DATA_PAGE}
    assert not (dest / "img/synth/c.webp").exists() and not (dest / "img/synth/c.webp.part").exists()
    assert (dest / DATA_PAGE).is_file()


def test_leftover_part_is_resumed_with_range(site, tmp_path):
    root, url, state = site
    rel = "img/synth/a.png"
    whole = (root / rel).read_bytes()
    part = tmp_path / "dest" / (rel + ".part")
    part.parent.mkdir(parents=True)
    part.write_bytes(whole[:1000])
    report = fetch_release(url, tmp_path / "dest", **FAST)
    assert report.ok
    assert state.ranges == [(f"/{rel}", "bytes=1000-")]
    assert (tmp_path / "dest" / rel).read_bytes() == whole
    assert not part.exists()
    others = sum(len(make()) for name, make in SYNTH_IMAGES.items() if name != rel)
    page = (root / DATA_PAGE).stat().st_size
    assert report.bytes_downloaded == len(whole) - 1000 + others + page


def test_server_without_range_support_gets_a_full_download(site, tmp_path):
    root, url, state = site
    state.honour_range = False
    rel = "img/synth/b.jpg"
    part = tmp_path / "dest" / (rel + ".part")
    part.parent.mkdir(parents=True)
    part.write_bytes(b"stale bytes that must not survive")
    assert fetch_release(url, tmp_path / "dest", **FAST).ok
    assert state.ranges  # It asked, the server answered 200.
    assert (tmp_path / "dest" / rel).read_bytes() == (root / rel).read_bytes()


def test_cut_connection_is_resumed_with_range(site, tmp_path):
    root, url, state = site
    rel = "img/synth/c.webp"
    state.cut_first[f"/{rel}"] = 1
    report = fetch_release(url, tmp_path / "dest", **FAST)
    assert report.ok, report.failed
    size = (root / rel).stat().st_size
    assert state.ranges == [(f"/{rel}", f"bytes={size // 2}-")]
    assert state.if_ranges == [(f"/{rel}", f'"{sha(root / rel)[:16]}"')]
    assert (tmp_path / "dest" / rel).read_bytes() == (root / rel).read_bytes()
    assert json.loads((tmp_path / "dest" / MANIFEST).read_text())["partial"] == {}


def test_part_of_a_changed_file_is_not_spliced(site, tmp_path):
    root, url, state = site
    rel = "img/synth/c.webp"
    state.cut_first[f"/{rel}"] = 1
    first = fetch_release(url, tmp_path / "dest", **{**FAST, "retries": 0})
    assert [r for r, _ in first.failed] == [rel]
    assert (tmp_path / "dest" / (rel + ".part")).is_file()  # Kept for the next run to resume.
    old_etag = f'"{sha(root / rel)[:16]}"'
    (root / rel).write_bytes(_webp(33))  # The release changed in between.
    assert fetch_release(url, tmp_path / "dest", **FAST).ok
    assert state.if_ranges == [(f"/{rel}", old_etag)]  # It asked for the tail of the old version ...
    assert (tmp_path / "dest" / rel).read_bytes() == (root / rel).read_bytes()  # ... and got it whole.


def test_oversized_part_falls_back_to_a_full_download(site, tmp_path):
    root, url, state = site
    rel = "img/synth/d.png"
    part = tmp_path / "dest" / (rel + ".part")
    part.parent.mkdir(parents=True)
    part.write_bytes(b"\0" * 100_000)  # Longer than the file: the server answers 416.
    assert fetch_release(url, tmp_path / "dest", **FAST).ok
    assert state.counts[f"/{rel}"] == 2
    assert (tmp_path / "dest" / rel).read_bytes() == (root / rel).read_bytes()


def test_content_that_is_not_the_named_image_fails(site, tmp_path):
    root, url, _ = site
    (root / "img/synth/b.jpg").write_bytes(_png(9))  # A PNG behind a .jpg name.
    report = fetch_release(url, tmp_path / "dest", **FAST)
    assert [rel for rel, _ in report.failed] == ["img/synth/b.jpg"]
    assert "not a jpg" in report.failed[0][1]
    assert not (tmp_path / "dest/img/synth/b.jpg").exists()
    assert not (tmp_path / "dest/img/synth/b.jpg.part").exists()


def test_path_escaping_the_root_is_refused(tmp_path):
    secret = tmp_path / "secret.png"
    secret.write_bytes(_png(7))
    root = make_site(tmp_path / "site", srcs=["../img/synth/a.png", "../../secret.png"])
    dest = tmp_path / "dest"
    report = fetch_release(str(root), dest, **FAST)
    assert [rel for rel, _ in report.failed] == ["../secret.png"]
    assert "escapes" in report.failed[0][1]
    assert report.downloaded == ("img/synth/a.png", DATA_PAGE)
    assert not (tmp_path / "secret.png.part").exists()
    assert sorted(p.name for p in dest.rglob("*.png")) == ["a.png"]


def test_missing_metadata_is_not_an_error(site, tmp_path):
    _, url, state = site
    report = fetch_release(url, tmp_path / "dest", **FAST)
    assert report.ok
    assert state.counts["/metadata.json"] == 1
    assert not (tmp_path / "dest/metadata.json").exists()


def test_unreachable_source_raises_with_the_url(tmp_path):
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        port = sock.getsockname()[1]
    url = f"http://127.0.0.1:{port}"
    with pytest.raises(FetchError, match=re.escape(f"{url}/{DATA_PAGE}")):
        fetch_release(url, tmp_path / "dest", **{**FAST, "retries": 1})
    assert not (tmp_path / "dest").exists()


def test_page_without_rows_raises(tmp_path):
    root = make_site(tmp_path / "site", srcs=[], images={})
    with pytest.raises(FetchError, match="no data rows"):
        fetch_release(str(root), tmp_path / "dest", **FAST)


def test_missing_local_page_raises_with_the_path(tmp_path):
    with pytest.raises(FetchError, match=re.escape(str(tmp_path / "nowhere" / DATA_PAGE))):
        fetch_release(str(tmp_path / "nowhere"), tmp_path / "dest", **FAST)


def test_default_dest_is_the_cache(site, tmp_path, monkeypatch):
    _, url, _ = site
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "cache"))
    report = fetch_release(url, **FAST)
    assert report.ok
    assert report.dest == (tmp_path / "cache" / "cando-sim" / "release").resolve()
    assert (report.dest / DATA_PAGE).is_file()


def test_progress_bar_counts_images(site, tmp_path, capsys):
    _, url, _ = site
    fetch_release(url, tmp_path / "dest", **{**FAST, "progress": True})
    assert "4/4" in capsys.readouterr().err
