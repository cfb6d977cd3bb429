"""Resumable, sha256-verified downloads of a job's files, as ``disphctl fetch`` does them (docs/api.md,
"Downloads with Range").

Bytes arrive in ``NAME.part``, the ETag they belong to in ``NAME.part.etag``. A second run sends
``Range: bytes=<size of the part>-`` with ``If-Range: <etag>``: 206 appends, 200 (the file changed) starts over,
416 with the full size just verifies. A shortened final file is continued the same way. Every finished file is
checked against the sha256 of the listing (or the ETag of a HEAD, for the other files) before it is renamed into
place; files already complete and matching are skipped, a local copy that does not match is fetched again.
"""

import dataclasses
import hashlib
import os
import re

from ._http import TRANSPORT_ERRORS, error_of
from .errors import ChecksumError, DisphError

ATTEMPTS = 4  # requests per file before an interrupted download is given up
CHUNK = 1 << 20


@dataclasses.dataclass
class RemoteFile:
    name: str
    href: str
    size: int | None = None
    sha256: str = ""  # empty: taken from the ETag


@dataclasses.dataclass
class FetchedFile:
    """One file of :meth:`disph.Job.fetch`: where it is, its size and sha256, and what was done
    (``"up to date"``, ``"downloaded, sha256 ok"``, ``"resumed at N bytes, sha256 ok"``, ...)."""
    name: str
    path: str
    size: int
    sha256: str
    result: str


def remote_files(listing):
    """The files a snapshot listing names: each snapshot and its .xmf, the series, and the job's other files
    (run.json, diagnostics.csv)."""
    files = []
    for snap in listing.get("snapshots", []):
        size = snap.get("size")
        files.append(RemoteFile(snap.get("name", ""), snap.get("href", ""), size if isinstance(size, int) else None,
                                snap.get("sha256", "")))
        if isinstance(snap.get("xmf"), str):
            files.append(RemoteFile(_last_segment(snap["xmf"]), snap["xmf"]))
    if isinstance(listing.get("series"), str):
        files.append(RemoteFile(_last_segment(listing["series"]), listing["series"]))
    for other in listing.get("files", []):
        files.append(RemoteFile(other.get("name", ""), other.get("href", "")))
    return files


def _last_segment(href):
    return href.rsplit("/", 1)[-1]


def unquote_etag(etag):
    """The sha256 of a strong ETag (a weak one's too)."""
    if etag.startswith("W/"):
        etag = etag[2:]
    return etag[1:-1] if len(etag) >= 2 and etag[0] == etag[-1] == '"' else etag


def sha256_file(path):
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(CHUNK), b""):
            h.update(block)
    return h.hexdigest()


def _read_text(path):
    try:
        with open(path, encoding="utf-8") as f:
            return f.read().strip()
    except FileNotFoundError:
        return None


def _write_text(path, text):
    with open(path, "w", encoding="utf-8") as f:
        f.write(text + "\n")


def _size(path):
    try:
        return os.path.getsize(path)
    except FileNotFoundError:
        return 0


_CONTENT_RANGE = re.compile(r"bytes (?:(\d+)-(\d+)|\*)/(\d+|\*)$")


def parse_content_range(value):
    """(first, last, total) of "bytes a-b/SIZE", "bytes a-b/*" or "bytes */SIZE" (None where absent), or None."""
    m = _CONTENT_RANGE.match(value or "")
    if not m:
        return None
    first, last, total = (None if g in (None, "*") else int(g) for g in m.groups())
    if first is None and total is None:
        return None
    if first is not None and (last < first or (total is not None and last >= total)):
        return None
    return first, last, total


class Fetcher:
    """Downloads files of one job into ``directory`` with a transport (disph/_http.py)."""

    def __init__(self, transport, directory):
        self.transport = transport
        self.dir = directory

    def fetch(self, file):
        if not file.name or "/" in file.name or file.name.startswith("."):
            raise DisphError(f"the server listed an unusable file name {file.name!r}")
        if not file.sha256:
            self._describe_by_head(file)
        final = os.path.join(self.dir, file.name)
        part, etag_file = final + ".part", final + ".part.etag"

        if os.path.exists(final):
            have = os.path.getsize(final)
            if (file.size is None or have == file.size) and file.sha256 and sha256_file(final) == file.sha256:
                return FetchedFile(file.name, final, have, file.sha256, "up to date")
            if file.size is not None and have < file.size and file.sha256 and not os.path.exists(part):
                # A shortened copy continues like an interrupted download; the sha256 check catches a different file.
                os.replace(final, part)
                _write_text(etag_file, '"' + file.sha256 + '"')
            else:
                os.remove(final)

        for attempt in range(1, ATTEMPTS + 1):
            try:
                done = self._try_once(file, part, etag_file)
            except TRANSPORT_ERRORS:
                if attempt == ATTEMPTS:
                    raise
                continue  # resume from what reached the disk
            if done:
                os.replace(part, final)
                if os.path.exists(etag_file):
                    os.remove(etag_file)
                done.path = final
                return done
        raise DisphError(f"{file.name}: download did not complete")

    def _describe_by_head(self, file):
        """Files without a listed checksum are described by HEAD: ETag = quoted sha256, Content-Length."""
        head = self.transport.request("HEAD", file.href)
        if head.status != 200:
            raise error_of(head)
        if head.headers.get("ETag"):
            file.sha256 = unquote_etag(head.headers["ETag"])
        if head.headers.get("Content-Length"):
            file.size = int(head.headers["Content-Length"])

    def _try_once(self, file, part, etag_file):
        """One request; the FetchedFile when the part is complete and verified, None to go again."""
        have = _size(part)
        etag = _read_text(etag_file)
        headers = {}
        ranged = False
        if have and etag:
            if file.size is not None and have == file.size:
                return self._verified(file, part, have, "resumed, already complete")
            if file.size is None or have < file.size:
                headers = {"Range": f"bytes={have}-", "If-Range": etag}
                ranged = True

        response = self.transport.request("GET", file.href, headers=headers, stream=True)
        content_range = parse_content_range(response.headers.get("Content-Range"))
        if response.status == 200:
            action = "replace"
        elif response.status == 206:
            action = "append" if ranged and content_range and content_range[0] == have else "restart"
        elif response.status == 416:
            action = "verify" if content_range and content_range[2] == have and have > 0 else "restart"
        else:
            raise error_of(response)

        if action in ("append", "replace"):
            if action == "replace":
                _write_text(etag_file, response.headers.get("ETag") or '"' + file.sha256 + '"')
            self._receive(response, part, "ab" if action == "append" else "wb")
            if not file.sha256 and response.headers.get("ETag"):
                file.sha256 = unquote_etag(response.headers["ETag"])
            how = f"resumed at {have} bytes" if action == "append" else "downloaded"
            return self._verified(file, part, _size(part), how)
        response.close()
        if action == "verify":
            return self._verified(file, part, have, "resumed, already complete")
        for stale in (part, etag_file):
            if os.path.exists(stale):
                os.remove(stale)
        return None

    @staticmethod
    def _receive(response, part, mode):
        try:
            with open(part, mode) as out:
                for block in iter(lambda: response.stream.read(CHUNK), b""):
                    out.write(block)
        finally:
            response.close()

    def _verified(self, file, part, size, how):
        """The part is complete if its size and sha256 match; a mismatch drops it so the next fetch starts over."""
        if file.size is not None and size < file.size:
            return None  # the connection closed early: resume
        sha = sha256_file(part)
        if file.sha256 and sha != file.sha256:
            os.remove(part)
            raise ChecksumError(f"{file.name}: sha256 {sha} does not match the server's {file.sha256} "
                                "(partial download removed; fetch again)")
        return FetchedFile(file.name, part, size, sha, how + (", sha256 ok" if file.sha256 else ", not verified"))
