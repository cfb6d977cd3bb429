"""The Python client (client/python, package disph) against a real disphd on a loopback port.

usage: python_client.py DISPHD SOURCE_DIR WORK_DIR GROUP
GROUP: offline (sets, problems, progress bars; no server) | jobs | fetch | errors | queue | auth | install |
       notebook (examples/rti-growth.ipynb executed by jupyter nbconvert against the server)
"""
import contextlib
import email.utils
import hashlib
import io
import json
import os
import shutil
import subprocess
import sys
import threading
import time

sys.path.insert(0, os.path.join(sys.argv[2], "tests", "server"))
sys.path.insert(0, os.path.join(sys.argv[2], "client", "python"))
from harness import DISPHD, SOURCE, WORK, Server, check, fresh, run, tiny_spec, write_config  # noqa: E402

import disph  # noqa: E402
from disph._http import retry_after_seconds  # noqa: E402
from disph.progress import TextBar  # noqa: E402


def raises(exc_type, fn, *args, **kwargs):
    """The exception fn raised, which must be an exc_type."""
    try:
        fn(*args, **kwargs)
    except exc_type as err:
        return err
    raise AssertionError(f"{fn.__name__} raised no {exc_type.__name__}")


@contextlib.contextmanager
def without(module):
    """`import module` fails inside the block, as where it is not installed."""
    saved = {name: m for name, m in sys.modules.items() if name == module or name.startswith(module + ".")}
    for name in saved:
        del sys.modules[name]
    sys.modules[module] = None
    try:
        yield
    finally:
        del sys.modules[module]
        sys.modules.update(saved)


def sha256(path):
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


# ---------------------------------------------------------------------------------------------------
def offline():
    spec = tiny_spec()
    del spec["numerics"]
    edited = disph.apply_sets(spec, {"/stop/steps": 7, "/numerics/preset": "draft", "/regions/0/spacing": 50,
                                     "/output/list": [0.1], "/output/list/-": 0.2})
    check(edited["stop"]["steps"] == 7 and edited["regions"][0]["spacing"] == 50, "sets replace values by pointer")
    check(edited["numerics"]["preset"] == "draft" and "numerics" not in spec, "a missing section is created, "
          "the spec given is left as it was")
    check(edited["output"]["list"] == [0.1, 0.2], "'-' appends to an array")
    for bad in ("stop/steps", "/regions/5/spacing", "/name/x"):  # no '/', an index past the end, through a string
        e = raises(ValueError, disph.apply_sets, spec, {bad: 1})
        check(bad in str(e), f"ValueError: {e}")
    path = os.path.join(fresh("offline"), "spec.json")
    os.makedirs(os.path.dirname(path))
    with open(path, "w") as f:
        json.dump(spec, f)
    check(disph.load_spec(path) == spec, "a spec is read from a JSON file")

    problem = {"type": "/problems/invalid-scenario", "title": "Scenario failed validation", "status": 422,
               "detail": "/numerics/cfl: too big (and 1 more: /stop/wait)", "instance": "/v1/jobs",
               "errors": [{"pointer": "/numerics/cfl", "detail": "too big"},
                          {"pointer": "/stop/wait", "detail": "unknown key 'wait'"}]}
    err = disph.errors.api_error(422, problem)
    check(isinstance(err, disph.InvalidScenarioError) and err.errors == problem["errors"] and err.problem is problem,
          "a 422 is an InvalidScenarioError carrying the problem")
    check(str(err) == "422 Scenario failed validation — /numerics/cfl: too big; /stop/wait: unknown key 'wait'",
          f"its message lists each pointer once, as disphctl prints it: {err}")
    check(type(disph.errors.api_error(403, {"title": "Forbidden"})) is disph.AuthenticationError
          and type(disph.errors.api_error(418, {})) is disph.ApiError, "403 -> AuthenticationError, others ApiError")

    soon = email.utils.formatdate(time.time() + 10, usegmt=True)
    waits = [retry_after_seconds(v) for v in ("3", soon, "soon", None)]
    check(waits[0] == 3 and 8 < waits[1] <= 10 and waits[2:] == [None, None],
          f"Retry-After in seconds or as an HTTP date: {waits}")

    job = {"id": "0123456789abcdef", "state": "running",
           "progress": {"time": 0.5, "t_end": 2.0, "fraction": 0.25, "step": 120, "dt": 0.004, "limiter": "cfl",
                        "eta_seconds": 12.3}}
    out = io.StringIO()
    bar = TextBar("0123456789abcdef", out)
    bar.update(job)
    bar.update(job)
    bar.update({**job, "state": "failed", "reason": "wall-penetration", "message": "a particle left"})
    bar.close()
    lines = out.getvalue().splitlines()
    check(len(lines) == 2 and lines[0] == "0123456789abcdef [########......................]  25.0%  running "
          "t=0.5/2 s step 120 dt=4.00e-03 s (cfl) ETA 12 s", f"text bar off a terminal: a line per change: {lines[0]}")
    check(lines[1].endswith("failed t=0.5/2 s step 120 dt=4.00e-03 s (cfl): wall-penetration — a particle left"),
          "the end of a failed job names reason and message")


# ---------------------------------------------------------------------------------------------------
def jobs():
    srv = Server(fresh("jobs"))
    client = disph.Client(f"http://127.0.0.1:{srv.port}")
    job = client.submit(tiny_spec(), sets={"/stop": {"time": 0.03}, "/output/interval": 0.01}, name="py-tiny")
    check(job.info["name"] == "py-tiny" and job.info["state"] in ("accepted", "running"), f"submitted {job}")
    err = io.StringIO()
    with contextlib.redirect_stderr(err):
        final = job.wait(interval=0.1)
    check(final["state"] == "successful" and final["progress"]["time"] == 0.03, "wait returns the successful job")
    check("100.0%|" in err.getvalue() and "successful" in err.getvalue(), "tqdm's progress bar ends at 100 %")
    check(job.status() == srv.json("GET", f"/v1/jobs/{job.id}")[2], "status() is GET /v1/jobs/ID")
    check("successful (time)" in job.logs() and job.logs() == srv.request("GET", f"/v1/jobs/{job.id}/log")[2].decode(),
          "logs() is the job's log")
    snaps = job.snapshots()
    check(len(snaps) >= 3 and snaps == srv.json("GET", f"/v1/jobs/{job.id}/snapshots")[2]["snapshots"],
          f"snapshots() lists the {len(snaps)} snapshots")
    diag = job.diagnostics()
    check(diag["columns"][:2] == ["time", "step"] and diag["rows"][-1][:2] == [0.03, final["progress"]["step"]],
          "diagnostics() as columns and rows")

    with without("tqdm"):
        other = client.submit(tiny_spec(steps=3))
        err = io.StringIO()
        with contextlib.redirect_stderr(err):
            other.wait(interval=0.1)
    check(f"{other.id} [{'#' * 30}] 100.0%  successful" in err.getvalue(), "without tqdm: a text bar on stderr")

    key_job = client.submit(tiny_spec(steps=2), idempotency_key="py-key-1")
    again = client.submit(tiny_spec(steps=2), idempotency_key="py-key-1")
    check(again.id == key_job.id, "the same Idempotency-Key and body: the same job")
    e = raises(disph.ConflictError, client.submit, tiny_spec(steps=3), idempotency_key="py-key-1")
    check(e.status == 409 and e.type == "/problems/idempotency-key-reused", "another body: 409 ConflictError")

    listed = [j.id for j in client.jobs(page_size=2)]
    ids = [j["id"] for j in srv.json("GET", "/v1/jobs?limit=500")[2]["jobs"]]
    check(len(ids) == 3 and listed == ids, f"jobs() follows the cursor over pages of 2: {len(listed)} jobs, newest first")
    check([j.id for j in client.jobs(limit=2, page_size=1)] == ids[:2], "limit stops after that many")
    client.job(key_job.id).wait(progress=False, interval=0.1)
    check({j.id for j in client.jobs(state="successful")} == set(ids), "state= keeps one state")

    long = client.submit(tiny_spec(steps=2_000_000))
    raises(TimeoutError, long.wait, progress=False, timeout=0.5, interval=0.1)
    check(long.cancel()["state"] in ("dismissed", "running"), "cancel() answers 202 with the job")
    e = raises(disph.JobFailedError, long.wait, progress=False, interval=0.1)
    check(e.job["state"] == "dismissed" and e.job["reason"] == "cancelled", f"wait on a cancelled job: {e}")
    e = raises(disph.ConflictError, long.cancel)
    check(e.type == "/problems/job-finished" and e.status == 409, "cancelling it again: 409 job-finished")
    check(srv.stop() == 0, "SIGTERM -> exit 0")


# ---------------------------------------------------------------------------------------------------
def fetch():
    data = fresh("fetch")
    srv = Server(data)
    client = disph.Client(f"http://127.0.0.1:{srv.port}")
    job = client.submit(tiny_spec(steps=12, interval=0.01))
    job.wait(progress=False, interval=0.1)
    out = os.path.join(WORK, "fetch-out")
    shutil.rmtree(out, ignore_errors=True)
    listing = srv.json("GET", f"/v1/jobs/{job.id}/snapshots")[2]
    expected = sorted([s["name"] for s in listing["snapshots"]] + [s["name"][:-5] + ".xmf" for s in listing["snapshots"]]
                      + ["snapshots.xmf", "run.json", "diagnostics.csv"])

    files = job.fetch(out)
    check(sorted(f.name for f in files) == expected and sorted(os.listdir(out)) == expected,
          f"fetch brings the {len(expected)} files the API lists, nothing else")
    check(all(f.result == "downloaded, sha256 ok" and sha256(f.path) == f.sha256 for f in files),
          "each downloaded and verified")
    check(all(sha256(os.path.join(out, s["name"])) == s["sha256"] for s in listing["snapshots"]),
          "every snapshot has the listed sha256")
    server_dir = os.path.join(data, "jobs", job.id)
    for name in ("run.json", "diagnostics.csv", "snapshots.xmf"):
        check(sha256(os.path.join(out, name)) == sha256(os.path.join(server_dir, name)), f"{name} as in the job directory")
    run_json = json.load(open(os.path.join(out, "run.json")))
    check(run_json["stop_reason"] == "steps" and run_json["steps"] == 12 and run_json["spec"]["stop"]["steps"] == 12
          and run_json["snapshots"] == [s["name"] for s in listing["snapshots"]],
          "run.json: the normalised spec, stop reason, steps, snapshots")

    check(all(f.result == "up to date" for f in job.fetch(out)), "fetch again: every file up to date, nothing sent")

    first, second = (os.path.join(out, s["name"]) for s in listing["snapshots"][:2])
    with open(first, "r+b") as f:  # the same size, one byte different
        f.seek(100)
        byte = f.read(1)
        f.seek(100)
        f.write(bytes([byte[0] ^ 0xFF]))
    size = os.path.getsize(second)
    os.truncate(second, size // 2)
    results = {f.name: f.result for f in job.fetch(out)}
    check(results[os.path.basename(first)] == "downloaded, sha256 ok", "a corrupted copy is detected and fetched again")
    check(results[os.path.basename(second)] == f"resumed at {size // 2} bytes, sha256 ok",
          "a shortened copy resumes with Range")
    check(sum(r == "up to date" for r in results.values()) == len(expected) - 2, "the others are skipped")
    check(sha256(first) == listing["snapshots"][0]["sha256"] and sha256(second) == listing["snapshots"][1]["sha256"],
          "both match their sha256 again")

    name = listing["snapshots"][0]["name"]
    with open(first, "rb") as f:
        head = f.read(1000)
    for etag, result in (('"' + listing["snapshots"][0]["sha256"] + '"', "resumed at 1000 bytes, sha256 ok"),
                         ('"0000stale"', "downloaded, sha256 ok")):
        os.remove(first)  # an interrupted download: 1000 bytes in the .part, the ETag they came with
        with open(first + ".part", "wb") as f:
            f.write(head)
        with open(first + ".part.etag", "w") as f:
            f.write(etag + "\n")
        got = job.fetch(out, file=name)
        check(len(got) == 1 and got[0].result == result and sha256(first) == listing["snapshots"][0]["sha256"]
              and not os.path.exists(first + ".part") and not os.path.exists(first + ".part.etag"),
              f"a .part with ETag {etag[:11]}: {result}")
    raises(FileNotFoundError, job.fetch, out, file="snapshot_9999.hdf5")

    # The server's copy changed under its recorded sha256: the download is refused, the partial removed.
    os.remove(first)
    served = os.path.join(server_dir, name)
    with open(served, "r+b") as f:
        f.seek(200)
        byte = f.read(1)
        f.seek(200)
        f.write(bytes([byte[0] ^ 0xFF]))
    e = raises(disph.ChecksumError, job.fetch, out, file=name)
    check(listing["snapshots"][0]["sha256"] in str(e) and not os.path.exists(first + ".part")
          and not os.path.exists(first), f"a download that does not hash to the listed sha256: {type(e).__name__}")

    snap = disph.open_snapshot(second)
    meta = listing["snapshots"][1]
    check(snap.time == meta["time"] and snap.step == meta["step"] and snap.dimension == 2,
          f"open_snapshot: t = {snap.time} s, step {snap.step}, as listed")
    check(snap.fluid["Coordinates"].shape == (100, 3) and snap.fluid["Density"].shape == (100,)
          and len(snap.walls["Coordinates"]) == 60 and snap.spec["stop"]["steps"] == 12,
          "100 fluid and 60 wall particles as numpy arrays, the spec")
    check(list(snap.box_high) == tiny_spec()["domain"]["max"], "the box")
    with without("h5py"):
        e = raises(ImportError, disph.open_snapshot, second)
    check("needs numpy and h5py" in str(e) and "h5py" in str(e), f"without h5py: {e}")
    check(srv.stop() == 0, "SIGTERM -> exit 0")


# ---------------------------------------------------------------------------------------------------
def errors():
    srv = Server(fresh("errors"))
    client = disph.Client(f"http://127.0.0.1:{srv.port}/")
    sets = {"/numerics/cfl": 1.5, "/stop/wait": 1}
    e = raises(disph.InvalidScenarioError, client.submit, tiny_spec(), sets=sets)
    raw = srv.json("POST", "/v1/jobs", disph.apply_sets(tiny_spec(), sets))
    check(e.status == 422 and raw[0] == 422 and e.problem == raw[2], "an invalid spec: 422 with the server's problem")
    check(e.type == "/problems/invalid-scenario" and e.title == "Scenario failed validation"
          and e.detail == raw[2]["detail"] and e.instance == "/v1/jobs", f"type, title, detail, instance: {e}")
    check([x["pointer"] for x in e.errors] == ["/numerics/cfl", "/stop/wait"], "every error with its pointer")
    e = raises(disph.InvalidScenarioError, client.validate, tiny_spec(), sets={"/regions/0/spacing": 0.01})
    check(e.type == "/problems/limit-exceeded" and e.problem["limit"]["name"] == "max_particles",
          f"validate over a limit: limit-exceeded naming it: {e.detail}")
    ok = client.validate(tiny_spec())
    check(ok["particles"] == {"fluid": 100, "wall": 60} and "estimate" in ok, "validate: particles and estimate")
    check(not list(client.jobs()), "neither validate nor the rejected submit queued anything")
    e = raises(disph.NotFoundError, client.job("0123456789abcdef").status)
    check(e.status == 404 and e.type == "/problems/not-found", "an unknown job: NotFoundError")
    raises(ValueError, client.job, "not-a-job")
    raises(ValueError, disph.Client, "ftp://127.0.0.1:1")
    dead = disph.Client(f"http://127.0.0.1:{srv.port}", retries=2, max_retry_wait=0.01)
    check(srv.stop() == 0, "SIGTERM -> exit 0")
    t0 = time.monotonic()
    raises(OSError, dead.validate, tiny_spec())
    check(time.monotonic() - t0 < 5, "a server that is gone: the connection error after the retries")


# ---------------------------------------------------------------------------------------------------
def queue():
    config = write_config("py-queue", {"workers": 1, "limits": {"max_queued": 1}})
    srv = Server(fresh("queue"), "--config", config)
    url = f"http://127.0.0.1:{srv.port}"
    client = disph.Client(url)
    busy = client.submit(tiny_spec(steps=2_000_000))
    while busy.status()["state"] != "running":
        time.sleep(0.05)
    waiting = client.submit(tiny_spec(steps=2_000_000))
    impatient = disph.Client(url, retries=3, max_retry_wait=0.2)
    t0 = time.monotonic()
    e = raises(disph.ServiceBusyError, impatient.submit, tiny_spec())
    waited = time.monotonic() - t0
    check(e.status == 429 and e.type == "/problems/queue-full" and e.headers.get("Retry-After") == "30",
          "a full queue: ServiceBusyError 429 queue-full with Retry-After")
    check(0.4 <= waited < 5, f"retried twice, each wait capped at 0.2 s ({waited:.2f} s)")
    threading.Timer(1.0, waiting.cancel).start()
    patient = disph.Client(url, retries=10, max_retry_wait=0.5)
    made = patient.submit(tiny_spec())
    ids = [j["id"] for j in srv.json("GET", "/v1/jobs?limit=50")[2]["jobs"]]
    check(len(ids) == 3 and made.id in ids, "a submit retried until there is room makes exactly one job")
    busy.cancel()
    check(srv.stop() == 0, "SIGTERM -> exit 0")


# ---------------------------------------------------------------------------------------------------
def auth():
    data = fresh("auth")
    os.makedirs(data)

    def token(scopes, name):
        return subprocess.run([DISPHD, "token", "add", "--scopes", scopes, "--data", data, "--name", name],
                              capture_output=True, text=True, check=True).stdout.strip()

    reader, alice, bob = token("read", "reader"), token("read,submit", "alice"), token("read,submit", "bob")
    srv = Server(data)
    url = f"http://127.0.0.1:{srv.port}"
    os.environ.pop("DISPH_TOKEN", None)
    e = raises(disph.AuthenticationError, lambda: list(disph.Client(url).jobs()))
    check(e.status == 401 and e.type == "/problems/unauthorized", "no token: 401 AuthenticationError")
    e = raises(disph.AuthenticationError, disph.Client(url, token=reader).submit, tiny_spec())
    check(e.status == 403 and e.type == "/problems/forbidden", "a read token cannot submit: 403")
    job = disph.Client(url, token=alice).submit(tiny_spec(steps=2))
    check(job.wait(progress=False, interval=0.1)["state"] == "successful", "a submit token submits and reads its job")
    e = raises(disph.NotFoundError, disph.Client(url, token=bob).job(job.id).status)
    check(e.status == 404, "another token's job is not found")
    os.environ["DISPH_TOKEN"] = alice
    check([j.id for j in disph.Client(url).jobs()] == [job.id], "the token from DISPH_TOKEN")
    check(srv.stop() == 0, "SIGTERM -> exit 0")


# ---------------------------------------------------------------------------------------------------
def install():
    """pip installs the package offline with Debian's pip and setuptools, into a directory, never the system."""
    work = fresh("install")
    shutil.copytree(os.path.join(SOURCE, "client", "python"), os.path.join(work, "src"),
                    ignore=shutil.ignore_patterns("build", "*.egg-info", "__pycache__"))
    target = os.path.join(work, "target")
    done = subprocess.run([sys.executable, "-m", "pip", "install", "--no-build-isolation", "--no-index",
                           "--target", target, os.path.join(work, "src")], capture_output=True, text=True)
    check(done.returncode == 0, f"pip install --no-build-isolation --no-index: exit {done.returncode} {done.stderr[-400:]}")
    probe = subprocess.run([sys.executable, "-c", "import disph, importlib.metadata as m; "
                            "print(disph.__file__, disph.__version__, m.version('disph'))"],
                           capture_output=True, text=True, env={**os.environ, "PYTHONPATH": target}, cwd=work)
    where, version, dist_version = probe.stdout.split()
    check(where.startswith(target) and version == dist_version == disph.__version__,
          f"the installed package imports from the target, version {version}")


# ---------------------------------------------------------------------------------------------------
def notebook():
    work = fresh("notebook")
    os.makedirs(work)
    srv = Server(os.path.join(work, "data"))
    jupyter = shutil.which("jupyter")
    check(jupyter is not None, "jupyter is installed (Debian: jupyter-nbconvert, python3-ipykernel)")
    env = {**os.environ, "DISPH_URL": f"http://127.0.0.1:{srv.port}", "DISPH_SOURCE_DIR": SOURCE,
           "DISPH_RUN_DIR": os.path.join(work, "runs")}
    t0 = time.monotonic()
    done = subprocess.run([jupyter, "nbconvert", "--to", "notebook", "--execute", "--ExecutePreprocessor.timeout=600",
                           "--output-dir", work, os.path.join(SOURCE, "examples", "rti-growth.ipynb")],
                          env=env, capture_output=True, text=True)
    check(done.returncode == 0, f"the notebook runs to its end in {time.monotonic() - t0:.0f} s "
          f"(exit {done.returncode}){done.stderr[-3000:] if done.returncode else ''}")
    with open(os.path.join(work, "rti-growth.ipynb")) as f:
        cells = [c for c in json.load(f)["cells"] if c["cell_type"] == "code"]
    outputs = [o for c in cells for o in c["outputs"]]
    check(sum("image/png" in o.get("data", {}) for o in outputs) == 2, "two figures: the growth and the last snapshot")
    text = "".join("".join(o.get("text", "")) for o in outputs)
    check("× exact" in text and "up to date" not in text and "downloaded, sha256 ok" in text,
          "the fitted rate against the exact one; the files downloaded and verified")
    jobs = srv.json("GET", "/v1/jobs")[2]["jobs"]
    check(len(jobs) == 1 and jobs[0]["state"] == "successful" and jobs[0]["name"] == "rti-growth",
          "the notebook's one job ran on the server")
    check(srv.stop() == 0, "SIGTERM -> exit 0")


run({"offline": offline, "jobs": jobs, "fetch": fetch, "errors": errors, "queue": queue, "auth": auth,
     "install": install, "notebook": notebook})
