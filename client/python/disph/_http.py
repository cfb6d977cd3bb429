"""HTTP for the client: one request at a time with urllib, retried like disphctl.

429 and 503 are retried after their Retry-After (else 0.5 s, doubled each time), each wait capped at
``max_retry_wait``; a lost connection is retried the same way for ordinary calls (a submit carries an
Idempotency-Key, so a retried submit never starts a second run). Downloads retry only 429/503 here: the
fetcher resumes an interrupted body itself (disph/fetch.py).
"""

import email.utils
import http.client
import json
import time
import urllib.error
import urllib.parse
import urllib.request

from .errors import api_error

RETRYABLE_STATUS = (429, 503)
# A connection refused, reset or closed before an answer: worth another try.
TRANSPORT_ERRORS = (urllib.error.URLError, http.client.HTTPException, ConnectionError, TimeoutError)


def retry_after_seconds(value):
    """Seconds to wait from a Retry-After header (delta-seconds or an HTTP date), None if unreadable."""
    if value is None:
        return None
    value = value.strip()
    if value.isdigit():
        return float(value)
    try:
        when = email.utils.parsedate_to_datetime(value)
    except (TypeError, ValueError):
        return None
    return max(0.0, when.timestamp() - time.time())


class Response:
    """An answer: ``status``, ``headers`` (case-insensitive ``get``) and, unless streamed, ``body`` (bytes)."""

    def __init__(self, status, headers, body=None, stream=None):
        self.status = status
        self.headers = headers
        self.body = body
        self.stream = stream

    def json(self):
        return json.loads(self.body)

    def close(self):
        if self.stream is not None:
            self.stream.close()


class Transport:
    def __init__(self, url, token=None, timeout=60.0, retries=6, max_retry_wait=30.0):
        parts = urllib.parse.urlsplit(url)
        if parts.scheme not in ("http", "https") or not parts.netloc:
            raise ValueError(f"server URL {url!r}: must be http://HOST[:PORT][/PATH] (or https://)")
        if parts.query or parts.fragment or "@" in parts.netloc:
            raise ValueError(f"server URL {url!r}: no query, fragment or user information (give token=)")
        self.base = url.rstrip("/")
        self.token = token
        self.timeout = timeout
        self.retries = max(1, retries)
        self.max_retry_wait = max_retry_wait
        # No redirects: every answer of the API is meant for the client as it is (and a 3xx keeps no token).
        self._opener = urllib.request.build_opener(_NoRedirect)

    def _open(self, method, path, body, headers, stream):
        h = dict(headers or {})
        if self.token:
            h["Authorization"] = "Bearer " + self.token
        data = None
        if body is not None:
            data = json.dumps(body).encode()
            h["Content-Type"] = "application/json"
        request = urllib.request.Request(self.base + path, data=data, headers=h, method=method)
        try:
            answer = self._opener.open(request, timeout=self.timeout)
        except urllib.error.HTTPError as err:  # 4xx/5xx (and 304, 416): an answer, not a failure to get one
            answer = err
        if stream and 200 <= answer.status < 300:
            return Response(answer.status, answer.headers, stream=answer)
        with answer:
            return Response(answer.status, answer.headers, body=answer.read())

    def request(self, method, path, body=None, headers=None, stream=False):
        """The answer after retries; a streamed 2xx answer has ``stream`` (close it) instead of ``body``."""
        delay, attempt = 0.5, 0
        while True:
            attempt += 1
            last = attempt >= self.retries
            try:
                response = self._open(method, path, body, headers, stream)
            except TRANSPORT_ERRORS:
                if last or stream:
                    raise
                wait = delay
            else:
                if response.status not in RETRYABLE_STATUS or last:
                    return response
                after = retry_after_seconds(response.headers.get("Retry-After"))
                wait = delay if after is None else after
            time.sleep(min(wait, self.max_retry_wait))
            delay *= 2

    def call(self, method, path, body=None, headers=None, ok=(200,)):
        """The answer's JSON; an answer with another status raises the ApiError of its problem document."""
        response = self.request(method, path, body, headers)
        if response.status not in ok:
            raise error_of(response)
        return response.json()


def error_of(response):
    """The ApiError of an error answer; a body that is not a problem document becomes its detail."""
    try:
        problem = json.loads(response.body)
    except (TypeError, ValueError):
        problem = None
    if not isinstance(problem, dict):
        text = (response.body or b"").decode("utf-8", "replace").strip().splitlines()
        problem = {"status": response.status, "title": http.client.responses.get(response.status, ""),
                   "detail": text[0][:200] if text else ""}
    return api_error(response.status, problem, dict(response.headers.items()))


class _NoRedirect(urllib.request.HTTPRedirectHandler):
    def redirect_request(self, req, fp, code, msg, headers, newurl):
        return None
