"""Downloading the Can-Do release into a local folder in the site's layout.

The data page is fetched first and defines what else to fetch: every image it links, saved
under the same relative path. Each file is written to ``<name>.part`` and moved into place
with :func:`os.replace`, so a file under its real name is always complete. A manifest,
``.cando-fetch.json``, records the size and sha256 of every file written; a re-run skips the
files that still match it and re-fetches the rest, resuming a leftover ``.part`` with an HTTP
``Range`` request. The data page is written last: the loader only accepts a folder that has
one, so an interrupted first fetch never looks like a release.
"""

from __future__ import annotations

import concurrent.futures
import dataclasses
import hashlib
import http.client
import json
import os
import re
import shutil
import ssl
import threading
import time
import typing
import urllib.error
import urllib.parse
import urllib.request
from collections.abc import Callable
from pathlib import Path, PurePosixPath

import tqdm

from cando_sim.release.page import DATA_PAGE, image_links, read_page
from cando_sim.release.source import DEFAULT_SOURCE, default_cache_dir

__all__ = ["MANIFEST", "METADATA", "FetchError", "FetchReport", "fetch_release"]

#: The manifest's name inside the destination folder.
MANIFEST = ".cando-fetch.json"
#: The site's Croissant file; optional, a source without it is still a release.
METADATA = "metadata.json"

_MANIFEST_FORMAT = 1
_PART = ".part"
# Big enough to keep syscalls off the profile, small enough that a dropped connection loses little.
_CHUNK = 1 << 16
_USER_AGENT = "cando-sim-fetch/1"
# Leading bytes of each image format the release uses (WebP is checked separately: RIFF....WEBP).
_MAGIC = {
    ".jpg": (b"\xff\xd8\xff",),
    ".jpeg": (b"\xff\xd8\xff",),
    ".png": (b"\x89PNG\r\n\x1a\n",),
    ".gif": (b"GIF87a", b"GIF89a"),
}
_CONTENT_RANGE = re.compile(r"bytes (\d+)-(\d+)/(\d+|\*)")
_T = typing.TypeVar("_T")


@dataclasses.dataclass(frozen=True)
class FetchReport:
    """What one :func:`fetch_release` run did.

    Attributes:
        dest: the release folder, absolute.
        downloaded: relative paths written this run (the data page and ``metadata.json``
            count only when their content changed).
        skipped: relative paths already present and matching the manifest.
        failed: ``(relative path, reason)`` for each file that could not be fetched.
        bytes_downloaded: bytes received for the files in ``downloaded`` (only the missing
            tail for a resumed ``.part``).
        rows: data rows found on the data page.
    """

    dest: Path
    downloaded: tuple[str, ...]
    skipped: tuple[str, ...]
    failed: tuple[tuple[str, str], ...]
    bytes_downloaded: int
    rows: int

    @property
    def ok(self) -> bool:
        """True when every file the page links is present and verified."""
        return not self.failed


class FetchError(RuntimeError):
    """The release cannot be fetched at all: its data page is unreachable or unusable."""


class _Failure(Exception):
    """One file failed; ``keep_part`` says whether its ``.part`` is worth resuming later."""

    def __init__(self, reason: str, *, keep_part: bool = False):
        super().__init__(reason)
        self.reason = reason
        self.keep_part = keep_part


class _Transient(Exception):
    """A body that ended early or disagrees with its headers: worth another try."""


class _Missing(Exception):
    """The source has no such file (HTTP 404 or no file in the directory)."""


def fetch_release(
    source: str = DEFAULT_SOURCE,
    dest: str | os.PathLike | None = None,
    *,
    progress: bool = True,
    timeout: float = 30.0,
    retries: int = 3,
    backoff: float = 0.5,
    workers: int = 4,
) -> FetchReport:
    """Fetches the data page, ``metadata.json`` and every linked image into ``dest``.

    Args:
        source: the site root as an ``http(s)://`` URL, or a local folder in the same layout.
        dest: the folder to fill; defaults to :func:`~cando_sim.release.source.default_cache_dir`.
        progress: show a tqdm bar over the images on stderr.
        timeout: seconds to wait on any one network operation.
        retries: extra attempts after a connection error, timeout or 5xx answer.
        backoff: seconds before the first retry; doubles with each further one.
        workers: images fetched in parallel.

    Returns:
        The report; images that failed are listed in it, not raised.

    Raises:
        FetchError: when the data page cannot be fetched, is not UTF-8 or has no data rows.
    """
    origin = _origin(source, timeout=timeout)
    root = Path(dest) if dest is not None else default_cache_dir()
    page_where = origin.where(DATA_PAGE)
    try:
        page = _retrying(lambda: origin.read(DATA_PAGE), retries=retries, backoff=backoff)
    except _Failure as err:
        raise FetchError(f"cannot fetch the data page {page_where}: {err.reason}") from err
    try:
        rows = read_page(page.decode("utf-8"))
    except (UnicodeDecodeError, ValueError) as err:
        raise FetchError(f"cannot read the data page {page_where}: {err}") from err
    if not rows:
        raise FetchError(f"the data page {page_where} has no data rows; is {source} the Can-Do site?")

    root.mkdir(parents=True, exist_ok=True)
    root = root.resolve()
    manifest = _Manifest(root / MANIFEST)
    links = image_links(rows)
    outcomes: list[_Outcome] = []
    with (
        tqdm.tqdm(total=len(links), unit="img", desc="Can-Do images", disable=not progress) as bar,
        concurrent.futures.ThreadPoolExecutor(max_workers=max(1, workers)) as pool,
    ):
        jobs = [
            pool.submit(_fetch_image, origin, root, rel, manifest, retries=retries, backoff=backoff) for rel in links
        ]
        try:
            for job in concurrent.futures.as_completed(jobs):
                outcomes.append(job.result())
                bar.update(1)
        except BaseException:
            pool.shutdown(wait=False, cancel_futures=True)  # Ctrl-C: stop queued images.
            raise

    try:
        metadata = _retrying(lambda: origin.read(METADATA), retries=retries, backoff=backoff)
    except _Failure as err:
        metadata = None
        if not isinstance(err.__cause__, _Missing):
            outcomes.append(_Outcome(METADATA, failed=err.reason))
    if metadata is not None:
        outcomes.append(_write_whole(root, METADATA, metadata, manifest))
    outcomes.append(_write_whole(root, DATA_PAGE, page, manifest))  # Last: it marks the folder a release.

    order = {rel: i for i, rel in enumerate([*links, METADATA, DATA_PAGE])}
    outcomes.sort(key=lambda o: order.get(o.rel, len(order)))
    return FetchReport(
        dest=root,
        downloaded=tuple(o.rel for o in outcomes if o.received is not None),
        skipped=tuple(o.rel for o in outcomes if o.received is None and o.failed is None),
        failed=tuple((o.rel, o.failed) for o in outcomes if o.failed is not None),
        bytes_downloaded=sum(o.received or 0 for o in outcomes),
        rows=len(rows),
    )


@dataclasses.dataclass(frozen=True)
class _Outcome:
    """One file's result: ``received`` is set when written, ``failed`` when it failed."""

    rel: str
    received: int | None = None
    failed: str | None = None


def _fetch_image(
    origin: _HttpOrigin | _DirOrigin,
    root: Path,
    rel: str,
    manifest: _Manifest,
    *,
    retries: int,
    backoff: float,
) -> _Outcome:
    """Makes ``root/rel`` a verified copy of the source's file, resuming or skipping where it can."""
    if not _is_safe(rel):
        return _Outcome(rel, failed="refused: the path escapes the release root or names a reserved file")
    final = root / rel
    if manifest.verifies(rel, final):
        return _Outcome(rel)
    part = final.with_name(final.name + _PART)
    try:
        final.parent.mkdir(parents=True, exist_ok=True)
        # A second, fresh try when content from a resumed .part fails its check: the prefix may be stale.
        for fresh in (False, True):
            if fresh:
                part.unlink(missing_ok=True)
                manifest.set_validator(rel, None)
            resumed = part.stat().st_size if part.is_file() else 0
            received = _retrying(
                lambda: origin.download(rel, part, manifest.validator(rel), manifest.set_validator),
                retries=retries,
                backoff=backoff,
            )
            size, sha = _digest(part)
            problem = _content_problem(rel, part, size)
            if problem is None:
                break
            if not resumed or fresh:
                raise _Failure(problem)
        os.replace(part, final)
        manifest.record(rel, size, sha)
        return _Outcome(rel, received=received)
    except (_Failure, OSError) as err:  # One bad image must not stop the other downloads.
        failure = err if isinstance(err, _Failure) else _Failure(_describe(err))
        if not failure.keep_part:
            part.unlink(missing_ok=True)
            manifest.set_validator(rel, None)
        return _Outcome(rel, failed=failure.reason)


def _write_whole(root: Path, rel: str, data: bytes, manifest: _Manifest) -> _Outcome:
    """Writes an in-memory file atomically; unchanged content counts as skipped."""
    final = root / rel
    if final.is_file() and final.read_bytes() == data:
        manifest.record(rel, len(data), hashlib.sha256(data).hexdigest())
        return _Outcome(rel)
    final.parent.mkdir(parents=True, exist_ok=True)
    part = final.with_name(final.name + _PART)
    part.write_bytes(data)
    os.replace(part, final)
    manifest.record(rel, len(data), hashlib.sha256(data).hexdigest())
    return _Outcome(rel, received=len(data))


def _is_safe(rel: str) -> bool:
    """True for a plain relative path inside the root that is not one of ours."""
    if not rel or "\\" in rel or rel.startswith("/") or rel.endswith(_PART):
        return False
    parts = PurePosixPath(rel).parts
    if any(p in ("", ".", "..") for p in parts) or ":" in parts[0]:
        return False
    return rel not in (MANIFEST, DATA_PAGE, METADATA)


def _content_problem(rel: str, path: Path, size: int) -> str | None:
    """Why the downloaded file cannot be the image its name promises, or None."""
    if size == 0:
        return "empty file"
    with path.open("rb") as f:
        head = f.read(12)
    ext = PurePosixPath(rel).suffix.lower()
    if ext == ".webp":
        good = head[:4] == b"RIFF" and head[8:12] == b"WEBP"
    elif ext in _MAGIC:
        good = head.startswith(_MAGIC[ext])
    else:
        return None  # No signature to check for this kind of file.
    return None if good else f"content is not a {ext[1:]} image (starts with {head[:12].hex()})"


def _digest(path: Path) -> tuple[int, str]:
    """Size in bytes and sha256 hex digest of a file."""
    sha, size = hashlib.sha256(), 0
    with path.open("rb") as f:
        while chunk := f.read(_CHUNK):
            sha.update(chunk)
            size += len(chunk)
    return size, sha.hexdigest()


def _retrying(call: Callable[[], _T], *, retries: int, backoff: float) -> _T:
    """Calls ``call`` until it succeeds, retrying transient errors; raises :class:`_Failure`."""
    attempt = 0
    while True:
        attempt += 1
        try:
            return call()
        except _Failure:
            raise
        except Exception as err:
            if isinstance(err, urllib.error.HTTPError):
                err.close()  # It holds the connection open until closed.
            transient = _is_transient(err)
            if not transient or attempt > retries:
                tries = f" (after {attempt} attempts)" if attempt > 1 else ""
                # A dropped connection leaves a good prefix in the .part; keep it for next time.
                raise _Failure(_describe(err) + tries, keep_part=transient) from err
            time.sleep(backoff * 2 ** (attempt - 1))


def _is_transient(err: Exception) -> bool:
    if isinstance(err, urllib.error.HTTPError):
        return err.code >= 500 or err.code in (408, 429)
    if isinstance(err, urllib.error.URLError):
        return not isinstance(err.reason, ssl.SSLCertVerificationError)  # No retry fixes a bad certificate.
    return isinstance(err, (_Transient, TimeoutError, ConnectionError, http.client.HTTPException))


def _describe(err: Exception) -> str:
    if isinstance(err, urllib.error.HTTPError):
        return f"HTTP {err.code} {err.reason}"
    if isinstance(err, urllib.error.URLError):
        return f"cannot connect: {err.reason}"
    if isinstance(err, TimeoutError):
        return "timed out"
    if isinstance(err, (_Transient, _Missing)):
        return str(err)
    return f"{type(err).__name__}: {err}"


def _origin(source: str, *, timeout: float) -> _HttpOrigin | _DirOrigin:
    scheme = urllib.parse.urlsplit(source).scheme.lower()
    if scheme in ("http", "https"):
        return _HttpOrigin(source, timeout=timeout)
    if "://" in source:
        raise FetchError(f"unsupported source {source!r}: give an http(s) URL or a local folder")
    return _DirOrigin(Path(source))


class _HttpOrigin:
    """A release served over HTTP(S) at ``base``."""

    def __init__(self, base: str, *, timeout: float):
        self._base = base.rstrip("/") + "/"
        self._timeout = timeout

    def where(self, rel: str) -> str:
        # Keep existing %-escapes: the page's src values are already URL paths.
        return self._base + urllib.parse.quote(rel, safe="/%:@!$&'()*+,;=~")

    def _open(self, rel: str, headers: dict[str, str]):
        request = urllib.request.Request(
            self.where(rel), headers={"User-Agent": _USER_AGENT, "Accept-Encoding": "identity", **headers}
        )
        try:
            return urllib.request.urlopen(request, timeout=self._timeout)
        except urllib.error.HTTPError as err:
            if err.code in (404, 410):
                err.close()
                raise _Missing(f"not found (HTTP {err.code})") from err
            raise

    def read(self, rel: str) -> bytes:
        with self._open(rel, {}) as response:
            data = response.read()
            expected = response.headers.get("Content-Length")
        if expected is not None and int(expected) != len(data):
            raise _Transient(f"body ended after {len(data)} of {expected} bytes")
        return data

    def download(
        self, rel: str, part: Path, validator: str | None, set_validator: Callable[[str, str | None], None]
    ) -> int:
        """Streams ``rel`` into ``part``, appending if the server honours a Range; returns bytes received."""
        have = part.stat().st_size if part.is_file() else 0
        headers = {}
        if have:
            headers["Range"] = f"bytes={have}-"
            if validator:
                headers["If-Range"] = validator  # A changed file comes back whole (200), not spliced.
        try:
            response = self._open(rel, headers)
        except urllib.error.HTTPError as err:
            if err.code != 416 or not have:
                raise
            err.close()
            part.unlink()  # The .part is as long as the file or longer: it cannot be a prefix.
            return self.download(rel, part, None, set_validator)
        with response:
            start, total = 0, None
            length = response.headers.get("Content-Length")
            if response.status == 206:
                match = _CONTENT_RANGE.fullmatch(response.headers.get("Content-Range", "").strip())
                if match is None or int(match[1]) != have:
                    part.unlink()  # Not the range asked for: start over rather than splice.
                    return self.download(rel, part, None, set_validator)
                start, total = have, None if match[3] == "*" else int(match[3])
            else:
                total = int(length) if length is not None else None
                # Recorded before the body arrives so that a crash mid-file still resumes safely.
                set_validator(rel, _validator_of(response.headers))
            received = 0
            with part.open("r+b" if start else "wb") as out:
                out.seek(start)
                out.truncate()
                while chunk := response.read(_CHUNK):
                    out.write(chunk)
                    received += len(chunk)
        if length is not None and received != int(length):
            raise _Transient(f"body ended after {received} of {length} bytes")
        if total is not None and start + received != total:
            raise _Transient(f"file has {start + received} bytes, the server said {total}")
        return received


def _validator_of(headers) -> str | None:
    """A strong ETag or the Last-Modified date, usable in If-Range."""
    etag = headers.get("ETag")
    if etag and not etag.startswith("W/"):
        return etag
    return headers.get("Last-Modified")


class _DirOrigin:
    """A release already on disk, in the site's layout."""

    def __init__(self, root: Path):
        self._root = root

    def where(self, rel: str) -> str:
        return str(self._root / rel)

    def _file(self, rel: str) -> Path:
        path = self._root / rel
        if not path.is_file():
            raise _Missing("not found")
        return path

    def read(self, rel: str) -> bytes:
        return self._file(rel).read_bytes()

    def download(self, rel: str, part: Path, validator: str | None, set_validator) -> int:
        del validator, set_validator  # A local copy is cheap: always copy whole.
        src = self._file(rel)
        shutil.copyfile(src, part)
        return part.stat().st_size


class _Manifest:
    """Sizes and sha256 digests of the files written, plus If-Range validators of ``.part`` files.

    Saved atomically after every change so that an interrupted run loses nothing it finished.
    """

    def __init__(self, path: Path):
        self._path = path
        self._lock = threading.Lock()
        self._files: dict[str, dict] = {}
        self._validators: dict[str, str] = {}
        try:
            data = json.loads(path.read_text(encoding="utf-8"))
            if data.get("format") == _MANIFEST_FORMAT:
                self._files = dict(data.get("files", {}))
                self._validators = dict(data.get("partial", {}))
        except (OSError, ValueError, AttributeError):
            pass  # Missing or unreadable: every file gets re-verified by downloading it.

    def verifies(self, rel: str, path: Path) -> bool:
        """True when ``path`` exists with the size and sha256 the manifest holds for ``rel``."""
        with self._lock:
            entry = self._files.get(rel)
        if not isinstance(entry, dict) or not path.is_file() or path.stat().st_size != entry.get("size"):
            return False
        return _digest(path)[1] == entry.get("sha256")

    def validator(self, rel: str) -> str | None:
        with self._lock:
            return self._validators.get(rel)

    def set_validator(self, rel: str, validator: str | None) -> None:
        with self._lock:
            if self._validators.get(rel) == validator:
                return
            if validator is None:
                del self._validators[rel]
            else:
                self._validators[rel] = validator
            self._save()

    def record(self, rel: str, size: int, sha256: str) -> None:
        with self._lock:
            self._files[rel] = {"size": size, "sha256": sha256}
            self._validators.pop(rel, None)
            self._save()

    def _save(self) -> None:
        data = {"format": _MANIFEST_FORMAT, "files": self._files, "partial": self._validators}
        tmp = self._path.with_name(self._path.name + _PART)
        tmp.write_text(json.dumps(data, indent=1, sort_keys=True), encoding="utf-8")
        os.replace(tmp, self._path)
