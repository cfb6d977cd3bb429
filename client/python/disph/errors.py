"""Exceptions of the disph client.

Every error answer of disphd is ``application/problem+json`` (RFC 9457, docs/api.md "Errors"); it is raised as
:class:`ApiError`, or as the subclass for its status, carrying the whole problem document.
"""


class DisphError(Exception):
    """Base class of the errors this package raises."""


class ApiError(DisphError):
    """An error answer of the API.

    Attributes: ``status`` (the HTTP status), ``type`` (e.g. ``"/problems/invalid-scenario"``), ``title``,
    ``detail``, ``instance``, ``errors`` (the list of ``{"pointer", "detail"}`` of a 422, else ``[]``),
    ``problem`` (the whole problem document as a dict; the other members of it, such as ``limit`` or
    ``correlation_id``, are there) and ``headers`` (the answer's headers).
    """

    def __init__(self, status, problem, headers=None):
        self.status = status
        self.problem = problem
        self.type = problem.get("type")
        self.title = problem.get("title")
        self.detail = problem.get("detail")
        self.instance = problem.get("instance")
        errors = problem.get("errors")
        self.errors = errors if isinstance(errors, list) else []
        self.headers = headers or {}
        super().__init__(self._line())

    def _line(self):
        """One line, as disphctl prints it: "422 Title: detail — /pointer: what; ...".

        The detail is left out when it repeats the first listed error.
        """
        line = str(self.status)
        detail = self.detail if isinstance(self.detail, str) else ""
        first = self.errors[0].get("detail") if self.errors and isinstance(self.errors[0], dict) else None
        if isinstance(first, str) and first and first in detail:
            detail = ""
        if self.title:
            line += " " + self.title
        if detail and detail != self.title:
            line += ": " + detail
        if self.errors:
            listed = "; ".join(
                f"{e.get('pointer') or '/'}: {e.get('detail')}" if isinstance(e, dict) else str(e) for e in self.errors)
            line += (" — " if self.title or detail else ": ") + listed
        return line


class AuthenticationError(ApiError):
    """401 (no or unknown token) or 403 (the token lacks the scope)."""


class NotFoundError(ApiError):
    """404: an unknown job, file or path (another token's job is not found either)."""


class ConflictError(ApiError):
    """409: e.g. cancelling a job that has ended, an Idempotency-Key reused with another body."""


class InvalidScenarioError(ApiError):
    """422: the spec failed validation (``invalid-scenario``, each error in ``errors`` with its JSON pointer) or
    is over a server limit (``limit-exceeded``, the limit in ``problem["limit"]``)."""


class ServiceBusyError(ApiError):
    """429 or 503 still answered after the client's retries (``queue-full``, ``rate-limited``,
    ``service-unavailable``)."""


_BY_STATUS = {401: AuthenticationError, 403: AuthenticationError, 404: NotFoundError, 409: ConflictError,
              422: InvalidScenarioError, 429: ServiceBusyError, 503: ServiceBusyError}


def api_error(status, problem, headers=None):
    """The ApiError (subclass) for an error answer."""
    return _BY_STATUS.get(status, ApiError)(status, problem, headers)


class ChecksumError(DisphError):
    """A downloaded file whose sha256 is not the server's (the partial download has been removed)."""


class JobFailedError(DisphError):
    """The job ended ``failed`` or ``dismissed`` (:meth:`disph.Job.wait`); ``job`` is its last state."""

    def __init__(self, job):
        self.job = job
        what = f"job {job.get('id')} {job.get('state')}"
        if job.get("reason"):
            what += f": {job['reason']}"
        if job.get("message"):
            what += f" — {job['message']}"
        super().__init__(what)
