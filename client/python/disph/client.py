"""The client of disphd's HTTP API v1 (docs/api.md): submit, validate, list; follow, cancel and fetch jobs."""

import os
import re
import secrets
import time
import urllib.parse

from ._http import Transport, error_of
from .errors import JobFailedError
from .fetch import Fetcher, remote_files
from .progress import progress_bar
from .spec import apply_sets, load_spec

DEFAULT_URL = "http://127.0.0.1:8080"
TERMINAL_STATES = ("successful", "failed", "dismissed")
_JOB_ID = re.compile(r"[0-9a-f]{16}")


class Client:
    """A disphd server.

    ``url`` defaults to ``$DISPH_URL``, else http://127.0.0.1:8080; ``token`` to ``$DISPH_TOKEN`` (sent as
    ``Authorization: Bearer``; a server on a loopback address without tokens needs none). 429 and 503 answers
    and lost connections are retried ``retries`` times in all, waiting Retry-After (else 0.5 s, doubled),
    each wait at most ``max_retry_wait`` seconds. Error answers raise :class:`disph.ApiError` (or a subclass).
    """

    def __init__(self, url=None, token=None, *, timeout=60.0, retries=6, max_retry_wait=30.0):
        self.url = url or os.environ.get("DISPH_URL") or DEFAULT_URL
        token = token if token is not None else os.environ.get("DISPH_TOKEN")
        self._http = Transport(self.url, token, timeout=timeout, retries=retries, max_retry_wait=max_retry_wait)

    def __repr__(self):
        return f"disph.Client({self.url!r})"

    def submit(self, spec, sets=None, *, name=None, idempotency_key=None):
        """Queues a run and returns its :class:`Job`.

        ``spec``: a dict or the path of a JSON file; ``sets``: ``{"/json/pointer": value}`` edits applied first
        (disphctl's ``--set``, see :func:`disph.apply_sets`); ``name``: the job's name (default: the spec's).
        Every submit carries an Idempotency-Key (``idempotency_key``, else a random one) kept for its retries,
        so a retry after a lost answer never starts a second run; the same key with the same body returns the
        existing job, with another body raises :class:`disph.ConflictError`. A spec that fails validation
        raises :class:`disph.InvalidScenarioError` with every error and its pointer in ``errors``.
        """
        body = apply_sets(load_spec(spec), sets)
        if name is not None:
            body = {"scenario": body, "name": name}
        key = idempotency_key or secrets.token_hex(16)
        job = self._http.call("POST", "/v1/jobs", body, {"Idempotency-Key": key}, ok=(200, 201))
        return Job(self, job["id"], job)

    def validate(self, spec, sets=None):
        """Checks a spec without queueing it: the answer of ``POST /v1/validate`` (the normalised ``scenario``,
        ``particles``, ``memory_bytes`` and the cost model's ``estimate``), or InvalidScenarioError."""
        return self._http.call("POST", "/v1/validate", apply_sets(load_spec(spec), sets))

    def job(self, job_id):
        """The :class:`Job` of an id (no request is made)."""
        return Job(self, job_id)

    def jobs(self, state=None, limit=None, page_size=500):
        """The jobs the token may see, newest first, as :class:`Job` objects with ``info`` filled in.

        Follows the API's ``next_cursor``, ``page_size`` jobs (1 to 500) per request; ``state`` keeps one state
        (``accepted``, ``running``, ``successful``, ``failed``, ``dismissed``), ``limit`` stops after that many.
        """
        cursor, seen = None, 0
        while limit is None or seen < limit:
            page = page_size if limit is None else min(page_size, limit - seen)
            query = {"limit": page, **({"state": state} if state else {}), **({"cursor": cursor} if cursor else {})}
            answer = self._http.call("GET", "/v1/jobs?" + urllib.parse.urlencode(query))
            for info in answer["jobs"]:
                seen += 1
                yield Job(self, info["id"], info)
            cursor = answer.get("next_cursor")
            if not cursor or not answer["jobs"]:
                return


class Job:
    """One job of a server: ``id``, and ``info``, the job as the server last described it (``None`` until a
    request was made)."""

    def __init__(self, client, job_id, info=None):
        if not isinstance(job_id, str) or not _JOB_ID.fullmatch(job_id):
            raise ValueError(f"{job_id!r} is not a job id (16 lower-case hex characters)")
        self.client = client
        self.id = job_id
        self.info = info

    def __repr__(self):
        state = f" {self.info['state']}" if self.info else ""
        return f"<disph.Job {self.id}{state}>"

    @property
    def _path(self):
        return "/v1/jobs/" + self.id

    def status(self):
        """The job now: ``state`` (accepted, running, successful, failed, dismissed), ``progress`` in simulation
        terms, ``reason``, ``message``, ... (docs/api.md, Jobs)."""
        self.info = self.client._http.call("GET", self._path)
        return self.info

    def wait(self, progress=True, timeout=None, interval=1.0):
        """Polls every ``interval`` seconds until the job ends and returns its last state.

        ``progress``: a bar of the run's fraction with the state line (tqdm if it is installed, else text on
        stderr). Raises :class:`disph.JobFailedError` if the job failed or was dismissed, TimeoutError if it has
        not ended after ``timeout`` seconds (the job goes on running).
        """
        bar = progress_bar(self.id) if progress else None
        deadline = None if timeout is None else time.monotonic() + timeout
        try:
            while True:
                job = self.status()
                if bar:
                    bar.update(job)
                if job["state"] in TERMINAL_STATES:
                    break
                if deadline is not None and time.monotonic() + interval > deadline:
                    raise TimeoutError(f"job {self.id} is still {job['state']} after {timeout} s")
                time.sleep(interval)
        finally:
            if bar:
                bar.close()
        if job["state"] != "successful":
            raise JobFailedError(job)
        return job

    def logs(self):
        """The job's log (text): its starts, progress lines, snapshots written and how it ended."""
        response = self.client._http.request("GET", self._path + "/log")
        if response.status != 200:
            raise error_of(response)
        return response.body.decode("utf-8", "replace")

    def cancel(self):
        """Cancels the job: an accepted job is dismissed at once, a running one within a step. Returns the job;
        :class:`disph.ConflictError` if it has already ended."""
        self.info = self.client._http.call("DELETE", self._path, ok=(200, 202))
        return self.info

    def snapshots(self):
        """The snapshots written so far: dicts with ``name``, ``size``, ``sha256``, ``time`` (s), ``step``,
        ``href``, ``xmf`` and ``preview`` (the URL of its PNG quick-look)."""
        return self.client._http.call("GET", self._path + "/snapshots")["snapshots"]

    def diagnostics(self):
        """diagnostics.csv as ``{"columns": [...], "rows": [[...], ...]}`` (numbers as numbers)."""
        return self.client._http.call("GET", self._path + "/diagnostics")

    def fetch(self, directory=None, file=None):
        """Downloads every file the API lists for the job — each snapshot, its .xmf, snapshots.xmf, run.json and
        diagnostics.csv — into ``directory`` (default ``./ID``), or only the one named ``file``.

        Resumable and verified like ``disphctl fetch``: an interrupted download continues with Range and
        If-Range, files already complete and matching their sha256 are skipped, a local copy that does not
        match is fetched again; a download whose sha256 differs from the server's raises
        :class:`disph.ChecksumError`. Returns a list of :class:`disph.FetchedFile`.
        """
        listing = self.client._http.call("GET", self._path + "/snapshots")
        files = remote_files(listing)
        if file is not None:
            files = [f for f in files if f.name == file]
            if not files:
                raise FileNotFoundError(f"job {self.id} has no file named {file!r}")
        directory = os.fspath(directory) if directory is not None else self.id
        os.makedirs(directory, exist_ok=True)
        fetcher = Fetcher(self.client._http, directory)
        return [fetcher.fetch(f) for f in files]
