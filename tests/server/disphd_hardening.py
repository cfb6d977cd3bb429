#!/usr/bin/python3
"""Loopback tests of disphd against hostile requests and operator mishaps (standard library only).

usage: disphd_hardening.py DISPHD SOURCE_DIR WORK_DIR GROUP
GROUP: hostile-json | costly-specs | validate-cost | handler-timeout | stuck-queue | job-data | rate-limit | worker-faults | data-lock | restarts | disk-full | output-quota | permissions | ownership |
       http-protocol | slowloris | kill-cycles
Each group starts its own server in WORK_DIR/GROUP and prints what it checked.
"""
import http.client
import json
import os
import random
import resource
import signal
import socket
import sqlite3
import stat
import subprocess
import threading
import time

from harness import DISPHD, SOURCE, Server, check, fetch_snapshots, fresh, run, tiny_spec, write_config

JS = {"Content-Type": "application/json"}


def nested(depth, leaf="1"):
    return "[" * depth + leaf + "]" * depth


def splice(spec, pointer, raw):
    """The spec as JSON text with the value at `pointer` (a top-level or second-level key) replaced by raw text."""
    marker = "\"@@SPLICE@@\""
    keys = pointer.strip("/").split("/")
    node = spec
    for k in keys[:-1]:
        node = node[int(k)] if isinstance(node, list) else node[k]
    if isinstance(node, list):
        node[int(keys[-1])] = "@@SPLICE@@"
    else:
        node[keys[-1]] = "@@SPLICE@@"
    return json.dumps(spec).replace(marker, raw).encode()


def alive(srv, what):
    status, _, health = srv.json("GET", "/healthz")
    check(status == 200 and srv.proc.poll() is None, f"the server still answers after {what}")


# ---------------------------------------------------------------------------------------------------
def hostile_json():
    srv = Server(fresh("hostile-json"))
    for pointer in ["/numerics/cfl", "/description", "/stop", "/regions/0/pressure"]:
        body = splice(tiny_spec(), pointer, nested(100_000))
        status, _, p = srv.json("POST", "/v1/validate", body, JS)
        check(status == 422 and p["type"] == "/problems/limit-exceeded" and p["limit"]["name"] == "max_json_depth",
              f"an array nested 100 000 deep at {pointer} -> 422 max_json_depth")
        alive(srv, "a deep array at " + pointer)
    body = ('{"zz": ' + nested(1_000_000) + "}").encode()
    status, _, p = srv.json("POST", "/v1/jobs", body, JS)
    check(status == 422 and p["limit"]["name"] == "max_json_depth", f"{len(body)} bytes nested 10^6 deep -> 422")
    alive(srv, "10^6 levels")
    for pointer, leaf in [("/numerics/cfl", nested(40)), ("/numerics/cfl", json.dumps("x" * 1_000_000)),
                          ("/numerics/cfl", json.dumps(list(range(100_000))))]:
        status, _, data = srv.request("POST", "/v1/validate", splice(tiny_spec(), pointer, leaf), JS)
        p = json.loads(data)
        check(status == 422 and len(data) < 4096 and any(e["pointer"] == pointer for e in p["errors"]),
              f"a {len(leaf)}-character wrong value at {pointer} -> 422 of {len(data)} bytes: {p['detail'][:80]}")
    status, _, p = srv.json("POST", "/v1/validate", splice(tiny_spec(), "/numerics/cfl", "4e1000"), JS)
    check(status == 400 and p["type"] == "/problems/malformed-json", f"a number beyond double (4e1000) -> {status}")
    status, _, job = srv.json("POST", "/v1/jobs", tiny_spec(steps=5))
    check(status == 201, "a good spec is still accepted")
    check(srv.wait_state(job["id"], ("successful",))["state"] == "successful", "and runs")
    check(srv.stop() == 0, "SIGTERM -> exit 0")


# ---------------------------------------------------------------------------------------------------
def costly_specs():
    srv = Server(fresh("costly-specs"), "--config", write_config("costly-specs", {"limits": {"max_memory_bytes": 150_000_000}}))
    tall = tiny_spec()
    tall["domain"]["max"] = [1000, 5e10]     # the fluid fills the bottom 1000 m; walls close the top at 5e10 m
    # and run up both sides: wall particles exist only in the layers behind the faces, so it is the side walls
    # (5e8 rows of 3 layers each) that make this scene too large, and the check must say so without placing them.
    side = {"type": "wall", "velocity": "no-slip", "thermal": "adiabatic"}
    tall["boundaries"]["x"] = {"lower": side, "upper": side}
    tall["regions"][0]["shape"] = {"type": "box", "min": [0, 0], "max": [1000, 1000]}
    answers = []

    def post(path):
        t0 = time.time()
        answers.append(srv.json("POST", path, tall) + (time.time() - t0,))

    threads = [threading.Thread(target=post, args=(p,)) for p in ("/v1/jobs", "/v1/validate")]
    for t in threads:
        t.start()
    for t in threads:
        t.join(60)
    for status, _, p, seconds in answers:
        check(status == 422 and p["type"] == "/problems/limit-exceeded" and seconds < 5,
              f"walls around a 5e10 m tall domain -> {status} in {seconds:.2f} s: {p.get('detail', '')[:100]}")
    status, _, _ = srv.json("POST", "/v1/validate", tiny_spec())
    check(status == 200 and len(answers) == 2, "other validations are answered meanwhile")
    huge = tiny_spec()
    huge["domain"]["max"][1] = 1e308
    status, _, p = srv.json("POST", "/v1/validate", huge)
    check(status == 422 and p["errors"][0]["pointer"] == "/domain/max/1", f"/domain/max/1 = 1e308 -> 422: {p['detail'][:100]}")
    named = tiny_spec()
    named["name"] = "a\u0000b"
    status, _, p = srv.json("POST", "/v1/validate", named)
    check(status == 422 and p["errors"][0]["pointer"] == "/name", "a NUL byte in /name -> 422 at /name")
    status, _, p = srv.json("POST", "/v1/jobs", {"scenario": tiny_spec(), "name": "x\ny"})
    check(status == 422 and p["errors"][0]["pointer"] == "/name", "a newline in the wrapper's name -> 422 at /name")
    viscous = tiny_spec(t_end=1.0)
    viscous["materials"][0]["viscosity"] = 1e300
    viscous["physics"]["viscosity"] = True
    status, _, p = srv.json("POST", "/v1/validate", viscous)
    check(status == 422 and p["type"] == "/problems/limit-exceeded" and p["limit"]["name"] == "max_steps",
          f"viscosity 1e300 -> 422 max_steps: {p.get('detail', '')[:120]}")
    wide = json.loads(open(os.path.join(SOURCE, "schemas/examples/uniform-pressure-3d.json")).read())
    wide["regions"][0]["spacing"] = 40       # 23 125 particles; at h = 3 dx they take 251 MB (bench/cost_model/memory.py)
    wide["numerics"]["h_factor"] = 3.0
    t0 = time.time()
    status, _, p = srv.json("POST", "/v1/validate", wide)
    check(status == 422 and p["limit"]["name"] == "max_memory_bytes" and p["limit"]["value"] > 200e6 and time.time() - t0 < 2,
          f"3-D at h = 3 dx over a 150 MB limit -> {status} in {time.time() - t0:.2f} s: {p.get('detail', '')[:90]}")
    wide["numerics"]["h_factor"] = 1.3
    status, _, v = srv.json("POST", "/v1/validate", wide)
    check(status == 200 and 35e6 < v["memory_bytes"] < 50e6, f"the same at h = 1.3 dx: {v.get('memory_bytes', 0) / 1e6:.1f} MB "
                                                              "(measured 43.1 MB) -> 200")
    t0 = time.time()
    check(srv.stop(signal.SIGTERM) == 0 and time.time() - t0 < 15, f"SIGTERM -> exit 0 in {time.time() - t0:.1f} s")


# ---------------------------------------------------------------------------------------------------
def peak_rss(proc):
    with open(f"/proc/{proc.pid}/status") as f:
        return next(int(line.split()[1]) * 1024 for line in f if line.startswith("VmHWM:"))


def validate_cost():
    """/v1/validate answers from the spec alone: a scene whose initial state takes over a gigabyte to build."""
    srv = Server(fresh("validate-cost"), "--config", write_config("validate-cost", {"limits": {"max_memory_bytes": 64 << 30}}))
    _, _, blocker = srv.json("POST", "/v1/jobs", tiny_spec(steps=10**6))   # holds the one worker: nothing else runs
    srv.wait_state(blocker["id"], ("running",))
    idle = peak_rss(srv.proc)
    spec = json.loads(open(os.path.join(SOURCE, "schemas/examples/uniform-pressure-3d.json")).read())
    spec["regions"][0]["spacing"] = 20       # 125 000 fluid particles; at h = 3 dx about 10 kB each once built
    spec["numerics"]["h_factor"] = 3.0
    t0 = time.time()
    status, _, v = srv.json("POST", "/v1/validate", spec)
    seconds = time.time() - t0
    check(status == 200 and v["estimate"]["basis"] == "spec" and v["particles"]["fluid"] == 125_000,
          f"validate -> {status} from the spec: {v['particles']} particles")
    check(v["memory_bytes"] > 1e9 and seconds < 2, f"the estimate says {v['memory_bytes'] / 1e9:.2f} GB, answered in {seconds:.2f} s")
    status, _, job = srv.json("POST", "/v1/jobs", spec)
    check(status == 201 and job["state"] == "accepted", "the same spec is accepted as a job")
    grown = peak_rss(srv.proc) - idle
    check(grown < 50e6, f"the server's peak resident memory grew by {grown / 1e6:.1f} MB over both (a build takes the gigabyte)")
    srv.json("DELETE", f"/v1/jobs/{job['id']}")
    check(srv.stop() == 0, "SIGTERM -> exit 0")


# ---------------------------------------------------------------------------------------------------
def handler_timeout():
    """A handler past timeouts.handler_seconds: 503 and the connection closed; other clients are answered."""
    srv = Server(fresh("handler-timeout"), "--config", write_config("handler-timeout", {"timeouts": {"handler_seconds": 0.5}}))
    slow = tiny_spec()
    region = slow["regions"][0]
    slow["regions"] = [dict(region, shape={"type": "box", "min": [0, 0], "max": [100, 100]}) for _ in range(20_000)]
    body = json.dumps(slow).encode()        # 20 000 regions: seconds of schema checks and parsing
    answer = {}

    def post():
        t0 = time.time()
        conn = http.client.HTTPConnection("127.0.0.1", srv.port, timeout=60)
        conn.request("POST", "/v1/validate", body=body, headers=JS)
        r = conn.getresponse()
        answer.update(status=r.status, headers={k.lower(): v for k, v in r.getheaders()}, body=json.loads(r.read()),
                      seconds=time.time() - t0, closed=r.will_close)
        conn.close()

    t = threading.Thread(target=post)
    t.start()
    time.sleep(0.2)
    answers = []
    while t.is_alive():
        t0 = time.time()
        answers.append((srv.request("GET", "/healthz")[0], time.time() - t0))
        time.sleep(0.05)
    t.join()
    check(answer["status"] == 503 and answer["body"]["type"] == "/problems/handler-timeout" and answer["closed"]
          and answer["headers"].get("retry-after") == "5" and 0.4 < answer["seconds"] < 2,
          f"the slow validate -> {answer['status']} {answer['body'].get('type')} after {answer['seconds']:.2f} s, connection closed")
    slowest = max(seconds for _, seconds in answers)
    check(answers and all(status == 200 for status, _ in answers) and slowest < 0.3,
          f"{len(answers)} /healthz requests answered meanwhile (slowest {slowest * 1000:.0f} ms)")
    time.sleep(3)                            # the late answer of the slow handler is dropped
    status, _, job = srv.json("POST", "/v1/jobs", tiny_spec(steps=5))
    check(status == 201 and srv.wait_state(job["id"], ("successful",))["state"] == "successful", "a job still runs after it")
    check(srv.stop() == 0, "SIGTERM -> exit 0")


# ---------------------------------------------------------------------------------------------------
def stuck_queue():
    """/healthz and /metrics report a running job without progress and an accepted job no idle worker takes.
    Both are made by holding the store's write lock from outside (as a stuck disk or a hung writer would)."""
    data = fresh("stuck-queue")
    srv = Server(data, "--config", write_config("stuck-queue", {"health": {"queue_wait_seconds": 2, "progress_seconds": 2}}))
    db = sqlite3.connect(os.path.join(data, "disphd.db"), isolation_level=None, timeout=30)

    def health():
        status, _, h = srv.json("GET", "/healthz")
        _, _, metrics = srv.request("GET", "/metrics")
        return status, h, metrics.decode()

    _, _, job = srv.json("POST", "/v1/jobs", tiny_spec(steps=10**6))
    srv.wait_state(job["id"], ("running",))
    status, h, _ = health()
    check(status == 200 and h["queue"]["stalled"] is False and h["workers"]["busy"] == 1, "a job running: healthy, 1 worker busy")
    db.execute("BEGIN IMMEDIATE")           # the worker's next progress write waits (busy timeout 10 s)
    time.sleep(3.5)
    status, h, metrics = health()
    check(status == 503 and h["queue"]["stalled"] and h["queue"]["progress_age_seconds"] >= 2
          and any("no progress" in p for p in h["problems"]), f"no progress for 3.5 s -> 503: {h['problems']}")
    check("disph_job_stalled 1" in metrics and "disph_healthy 0" in metrics, "/metrics: disph_job_stalled 1, disph_healthy 0")
    db.execute("COMMIT")
    t0 = time.time()
    while health()[0] != 200 and time.time() - t0 < 10:
        time.sleep(0.2)
    status, h, metrics = health()
    check(status == 200 and "disph_job_stalled 0" in metrics, f"progress again -> 200 after {time.time() - t0:.1f} s")
    srv.json("DELETE", f"/v1/jobs/{job['id']}")
    srv.wait_state(job["id"], ("dismissed",))

    _, _, v = srv.json("POST", "/v1/validate", tiny_spec(steps=5))
    db.execute("BEGIN IMMEDIATE")
    db.execute("INSERT INTO jobs(id, name, body_hash, spec, state, p_stop_steps, created) VALUES "
               "('00000000000000aa', 'queued-by-hand', '', ?, 'accepted', 5, strftime('%Y-%m-%dT%H:%M:%SZ', 'now', '-10 seconds'))",
               (json.dumps(v["scenario"]),))
    db.execute("COMMIT")
    db.execute("BEGIN IMMEDIATE")           # the idle worker's next claim waits
    status, h, metrics = health()
    check(status == 503 and h["queue"]["stuck"] and h["queue"]["wait_seconds"] >= 2 and h["workers"]["busy"] == 0
          and any("stuck" in p for p in h["problems"]), f"a job waiting 10 s, the worker idle -> 503: {h['problems']}")
    check("disph_queue_stuck 1" in metrics, "/metrics: disph_queue_stuck 1")
    db.execute("COMMIT")
    check(srv.wait_state("00000000000000aa", ("successful",))["state"] == "successful", "released: the worker runs it")
    status, h, metrics = health()
    check(status == 200 and "disph_queue_stuck 0" in metrics and 'disph_jobs_failed' in metrics, "healthy again")
    db.close()
    check(srv.stop() == 0, "SIGTERM -> exit 0")


# ---------------------------------------------------------------------------------------------------
def job_data():
    """DELETE /v1/jobs/ID/data by the owner, and the retention: the directory goes, the metadata stays."""
    data = fresh("job-data")
    os.makedirs(data)

    def token(name):
        out = subprocess.run([DISPHD, "token", "add", "--scopes", "submit", "--data", data, "--name", name],
                             capture_output=True, text=True, check=True)
        return {"Authorization": "Bearer " + out.stdout.strip()}

    alice, bob = token("alice"), token("bob")
    config = write_config("job-data", {"retention": {"finished_days": 4 / 86400, "check_seconds": 0.5}})
    srv = Server(data, "--config", config)
    _, _, long = srv.json("POST", "/v1/jobs", tiny_spec(steps=10**6, name="long"), alice)
    srv.wait_state(long["id"], ("running",), headers=alice)
    status, _, p = srv.json("DELETE", f"/v1/jobs/{long['id']}/data", None, alice)
    check(status == 409 and p["type"] == "/problems/job-not-finished", "a running job's data -> 409 job-not-finished")
    srv.json("DELETE", f"/v1/jobs/{long['id']}", None, alice)
    srv.wait_state(long["id"], ("dismissed",), headers=alice)
    _, _, done = srv.json("POST", "/v1/jobs", tiny_spec(steps=5, interval=0.0, name="done"), alice)
    srv.wait_state(done["id"], ("successful",), headers=alice)
    jobdir = os.path.join(data, "jobs", done["id"])
    check(os.path.isdir(jobdir), "a finished job has its directory")
    status, _, _ = srv.json("DELETE", f"/v1/jobs/{done['id']}/data", None, bob)
    check(status == 404 and os.path.isdir(jobdir), "another token's DELETE …/data -> 404, nothing deleted")
    status, _, j = srv.json("DELETE", f"/v1/jobs/{done['id']}/data", None, alice)
    check(status == 200 and j["data_deleted"] and j["state"] == "successful" and not os.path.exists(jobdir),
          f"the owner's DELETE …/data -> 200, directory gone, state kept, data_deleted {j['data_deleted']}")
    _, _, lst = srv.json("GET", f"/v1/jobs/{done['id']}/snapshots", None, alice)
    status, _, _ = srv.request("GET", f"/v1/jobs/{done['id']}/snapshots/snapshot_0000.hdf5", None, alice)
    check(lst["snapshots"] == [] and status == 404, "no snapshots listed or served after it")
    status, _, again = srv.json("DELETE", f"/v1/jobs/{done['id']}/data", None, alice)
    check(status == 200 and again["data_deleted"] == j["data_deleted"], "a second DELETE …/data -> 200, same time")
    longdir = os.path.join(data, "jobs", long["id"])
    t0 = time.time()
    while os.path.exists(longdir) and time.time() - t0 < 20:
        time.sleep(0.2)
    _, _, j = srv.json("GET", f"/v1/jobs/{long['id']}", None, alice)
    check(not os.path.exists(longdir) and j["state"] == "dismissed" and j["data_deleted"],
          f"the retention (4 s) deleted the dismissed job's data {time.time() - t0:.1f} s later")
    _, _, fresh_job = srv.json("POST", "/v1/jobs", tiny_spec(steps=5, name="fresh"), alice)
    srv.wait_state(fresh_job["id"], ("successful",), headers=alice)
    check(os.path.isdir(os.path.join(data, "jobs", fresh_job["id"])), "a job finished just now keeps its data")
    check(srv.stop() == 0, "SIGTERM -> exit 0")


# ---------------------------------------------------------------------------------------------------
def rate_limit():
    """A client past its request rate gets 429 with Retry-After; another client address is not slowed."""
    srv = Server(fresh("rate-limit"), "--config", write_config("rate-limit", {"limits": {
        "max_requests_per_second_per_client": 5, "max_request_burst_per_client": 10}}))

    def get(source):
        conn = http.client.HTTPConnection("127.0.0.1", srv.port, timeout=10, source_address=(source, 0))
        conn.request("GET", "/v1/jobs")
        r = conn.getresponse()
        answer = (r.status, r.getheader("Retry-After"), json.loads(r.read()))
        conn.close()
        return answer

    answers = [get("127.0.0.1") for _ in range(30)]
    ok = sum(1 for a in answers if a[0] == 200)
    limited = [a for a in answers if a[0] == 429]
    check(10 <= ok <= 13 and len(limited) == 30 - ok, f"30 requests at once: {ok} answered, {len(limited)} refused (burst 10, 5/s)")
    check(all(a[2]["type"] == "/problems/rate-limited" and int(a[1]) >= 1 for a in limited), "each refusal: 429 rate-limited, Retry-After >= 1")
    check(all(get("127.0.0.2")[0] == 200 for _ in range(5)), "another client address is answered meanwhile")
    time.sleep(1.2)
    check(get("127.0.0.1")[0] == 200, "after Retry-After the client is answered again")
    check(srv.stop() == 0, "SIGTERM -> exit 0")


# ---------------------------------------------------------------------------------------------------
def worker_faults():
    data = fresh("worker-faults")
    srv = Server(data)
    jobs = os.path.join(data, "jobs")
    os.rename(jobs, jobs + ".away")
    open(jobs, "w").close()                     # DATA/jobs is a file: no job directory can be made
    _, _, a = srv.json("POST", "/v1/jobs", tiny_spec(steps=5, name="a"))
    j = srv.wait_state(a["id"], ("failed", "successful"), timeout=30)
    check(j["state"] == "failed" and j["reason"] == "io-error" and "jobs" in j["message"],
          f"a filesystem error fails the job with reason io-error: {j['message'][:100]}")
    os.remove(jobs)
    os.rename(jobs + ".away", jobs)
    _, _, b = srv.json("POST", "/v1/jobs", tiny_spec(steps=5, name="b"))
    check(srv.wait_state(b["id"], ("failed", "successful"), timeout=30)["state"] == "successful",
          "the worker survived: the next job runs once the directory is back")
    status, _, health = srv.json("GET", "/healthz")
    check(status == 200 and health["workers"]["configured"] == health["workers"]["alive"] == 1, f"/healthz: workers {health.get('workers')}")
    metrics = srv.request("GET", "/metrics")[2].decode()
    check('disph_jobs_failed{reason="io-error"} 1' in metrics and "disph_workers_alive 1" in metrics,
          "/metrics: failures by reason, workers alive")
    _, _, c = srv.json("POST", "/v1/jobs", tiny_spec(steps=10**6, name="c"))
    srv.wait_state(c["id"], ("running",))
    status, _, _ = srv.json("DELETE", f"/v1/jobs/{c['id']}")
    check(status == 202 and srv.wait_state(c["id"], ("dismissed",), timeout=30)["state"] == "dismissed",
          "DELETE of a running job still dismisses it")
    check(srv.stop() == 0, "SIGTERM -> exit 0")


# ---------------------------------------------------------------------------------------------------
def data_lock():
    data = fresh("data-lock")
    srv = Server(data)
    _, _, job = srv.json("POST", "/v1/jobs", tiny_spec(steps=10**6, name="held"))
    srv.wait_state(job["id"], ("running",))
    t0 = time.time()
    second = subprocess.run([DISPHD, "--listen", "127.0.0.1:0", "--data", data], capture_output=True, text=True, timeout=30)
    check(second.returncode == 1 and "in use by another disphd" in second.stderr and time.time() - t0 < 10,
          f"a second disphd on the same data directory exits 1: {second.stderr.strip()[:100]}")
    _, _, j = srv.json("GET", f"/v1/jobs/{job['id']}")
    check(j["state"] == "running" and j["attempts"] == 1, "the first server's job runs on, started once")
    srv.json("DELETE", f"/v1/jobs/{job['id']}")
    srv.wait_state(job["id"], ("dismissed",))
    check(srv.stop() == 0, "SIGTERM -> exit 0")
    again = Server(data)
    check(again.stop() == 0, "after a clean exit the directory can be taken again")


# ---------------------------------------------------------------------------------------------------
def restarts():
    data = fresh("restarts")
    srv = Server(data)
    _, _, job = srv.json("POST", "/v1/jobs", tiny_spec(steps=10**7, name="restarted"))
    jid = job["id"]

    def running_a_while():
        srv.wait_state(jid, ("running",))
        time.sleep(0.5)

    def kill():
        srv.proc.kill()
        srv.proc.wait()
        srv.log.close()
        srv.start()

    for _ in range(2):
        running_a_while()
        check(srv.stop() == 0, "SIGTERM with the job running -> exit 0")
        srv.start()
    running_a_while()
    kill()
    j = srv.wait_state(jid, ("running", "failed"))
    check(j["state"] == "running" and j["attempts"] == 4, f"two SIGTERM restarts and one kill -9 leave it {j['state']}, "
                                                           f"attempts {j['attempts']}: {j['message']}")
    for _ in range(2):
        running_a_while()
        kill()
    j = srv.wait_state(jid, ("running", "failed"))
    check(j["state"] == "failed" and j["reason"] == "attempts-exhausted" and "retry" in j["message"],
          f"the third crash fails it: {j['message']}")
    resumes = srv.request("GET", f"/v1/jobs/{jid}/log")[2].count(b"resuming from snapshot_")
    status, _, p = srv.json("POST", f"/v1/jobs/{jid}/retry", b"", {"Content-Type": "application/json"})
    check(status == 202 and p["state"] == "accepted", "POST /v1/jobs/ID/retry of a failed job -> 202 accepted")
    srv.wait_state(jid, ("running",))
    t0 = time.time()
    while srv.request("GET", f"/v1/jobs/{jid}/log")[2].count(b"resuming from snapshot_") == resumes and time.time() - t0 < 30:
        time.sleep(0.1)
    check(srv.request("GET", f"/v1/jobs/{jid}/log")[2].count(b"resuming from snapshot_") == resumes + 1,
          "the retry resumes from the last checkpoint")
    status, _, p = srv.json("POST", f"/v1/jobs/{jid}/retry", b"", {"Content-Type": "application/json"})
    check(status == 409 and p["type"] == "/problems/job-not-failed", "retry of a running job -> 409")
    srv.json("DELETE", f"/v1/jobs/{jid}")
    srv.wait_state(jid, ("dismissed",))
    check(srv.stop() == 0, "SIGTERM -> exit 0")


# ---------------------------------------------------------------------------------------------------
def disk_full():
    limit = 3 << 20

    def small_files():
        resource.setrlimit(resource.RLIMIT_FSIZE, (limit, limit))
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)   # writes past the limit fail with EFBIG, like a full disk

    srv = Server(fresh("disk-full"), preexec_fn=small_files)
    spec = tiny_spec(steps=5, name="big")
    spec["regions"][0]["spacing"] = 4           # 62 500 particles: the first, uncompressed snapshot passes 3 MiB
    spec["output"]["compression"] = 0
    _, _, job = srv.json("POST", "/v1/jobs", spec)
    j = srv.wait_state(job["id"], ("failed", "successful"), timeout=120)
    check(j["state"] == "failed", f"the job fails when its snapshot cannot be written: {j['reason']}: {j['message'][:90]}")
    _, _, small = srv.json("POST", "/v1/jobs", tiny_spec(steps=5))
    check(srv.wait_state(small["id"], ("failed", "successful"))["state"] == "successful", "a small job runs after it")
    rc = srv.stop()
    check(rc == 0, f"SIGTERM after the failed write -> exit {rc} (no crash in the HDF5 library's exit)")


# ---------------------------------------------------------------------------------------------------
def dir_bytes(path):
    return sum(os.path.getsize(os.path.join(root, f)) for root, _, files in os.walk(path) for f in files)


def output_quota():
    """limits.max_output_bytes_per_job: a spec that would write more is refused from its estimate; a running job
    whose directory grows past it (the limit was lowered while it waited) fails as output-quota, the next one runs."""
    quota = 2_000_000
    data = fresh("output-quota")
    small_quota = write_config("output-quota-2mb", {"limits": {"max_output_bytes_per_job": quota}})
    srv = Server(data, "--config", small_quota)
    many = tiny_spec(t_end=1.0, interval=0.01)      # 101 snapshots of 160 particles, 136 kB each uncompressed
    for path in ("/v1/validate", "/v1/jobs"):
        t0 = time.time()
        status, _, p = srv.json("POST", path, many)
        check(status == 422 and p["type"] == "/problems/limit-exceeded" and p["limit"]["name"] == "max_output_bytes_per_job"
              and p["errors"][0]["pointer"] == "/output" and p["limit"]["value"] > quota and time.time() - t0 < 1,
              f"POST {path} of 101 snapshots over a 2 MB quota -> {status}: {p.get('detail', '')[:110]}")
    status, _, v = srv.json("POST", "/v1/validate", tiny_spec(t_end=0.05, interval=0.01))
    e = v["estimate"]
    check(status == 200 and e["snapshots"] == 6 and 100 * 220 < e["snapshot_bytes"] and e["output_bytes"] <= quota,
          f"6 snapshots fit -> 200: {e['snapshots']} x {e['snapshot_bytes']} B, {e['output_bytes']} B in all")
    check(srv.stop() == 0, "SIGTERM -> exit 0")

    srv = Server(data, "--config", write_config("output-quota-256mb", {"limits": {"max_output_bytes_per_job": 128 * quota}}))
    blocker = tiny_spec(steps=10**7, name="blocker")
    blocker["output"]["diagnostics_every"] = 10**6
    _, _, b = srv.json("POST", "/v1/jobs", blocker)
    srv.wait_state(b["id"], ("running",))
    long = tiny_spec(t_end=3.0, interval=0.005, name="long")   # 601 snapshots, 92 MB
    status, _, big = srv.json("POST", "/v1/jobs", long)
    snapshot = srv.json("POST", "/v1/validate", long)[2]["estimate"]["snapshot_bytes"]
    check(status == 201, "601 snapshots are accepted under a 256 MB quota")
    check(srv.stop() == 0, "SIGTERM with it waiting -> exit 0")
    srv = Server(data, "--config", small_quota)
    srv.json("DELETE", f"/v1/jobs/{b['id']}")
    j = srv.wait_state(big["id"], ("failed", "successful"), timeout=120)
    check(j["state"] == "failed" and j["reason"] == "output-quota" and "max_output_bytes_per_job" in j["message"],
          f"restarted with a 2 MB quota, the job fails: {j['reason']}: {j['message'][:100]}")
    held = dir_bytes(os.path.join(data, "jobs", big["id"]))
    _, _, lst = srv.json("GET", f"/v1/jobs/{big['id']}/snapshots")
    check(quota < held < quota + 2 * snapshot and len(lst["snapshots"]) < 30,
          f"it stopped within a snapshot of the quota: {held} bytes, {len(lst['snapshots'])} of 601 snapshots")
    _, _, small = srv.json("POST", "/v1/jobs", tiny_spec(steps=5, name="after"))
    check(srv.wait_state(small["id"], ("failed", "successful"))["state"] == "successful", "the next job runs")
    status, _, health = srv.json("GET", "/healthz")
    check(status == 200 and health["workers"]["alive"] == 1, f"/healthz: workers {health.get('workers')}")
    metrics = srv.request("GET", "/metrics")[2].decode()
    check('disph_jobs_failed{reason="output-quota"} 1' in metrics, "/metrics counts the failure by its reason")
    check(srv.stop() == 0, "SIGTERM -> exit 0")


# ---------------------------------------------------------------------------------------------------
def permissions():
    data = fresh("permissions")
    srv = Server(data, preexec_fn=lambda: os.umask(0o022))
    _, _, job = srv.json("POST", "/v1/jobs", tiny_spec(steps=5))
    srv.wait_state(job["id"], ("successful",))
    status, _, _ = srv.json("POST", "/v1/files", b"\x89HDF\r\n\x1a\n" + bytes(64), {"Content-Type": "application/x-hdf5"})
    check(status == 201, "an upload is stored (DATA/uploads)")
    check(srv.stop() == 0, "SIGTERM -> exit 0")
    subprocess.run([DISPHD, "token", "add", "--data", data], capture_output=True, check=True, preexec_fn=lambda: os.umask(0))
    loose = []
    for root, dirs, files in os.walk(data):
        for name in dirs + files:
            mode = os.stat(os.path.join(root, name)).st_mode
            if mode & (stat.S_IRWXG | stat.S_IRWXO):
                loose.append(f"{os.path.relpath(os.path.join(root, name), data)} {stat.filemode(mode)}")
    check(not loose, f"under umask 022 every file and directory is the owner's only {loose[:4]}")


# ---------------------------------------------------------------------------------------------------
def ownership():
    data = fresh("ownership")
    os.makedirs(data)

    def token(name, scopes):
        out = subprocess.run([DISPHD, "token", "add", "--scopes", scopes, "--data", data, "--name", name],
                             capture_output=True, text=True, check=True)
        return {"Authorization": "Bearer " + out.stdout.strip()}

    alice, bob, admin = token("alice", "submit"), token("bob", "submit"), token("root", "admin")
    srv = Server(data)
    _, _, job = srv.json("POST", "/v1/jobs", tiny_spec(steps=10**6, name="alice's"), {**alice, "Idempotency-Key": "k1"})
    jid = job["id"]
    status, _, p = srv.json("POST", "/v1/jobs", tiny_spec(steps=10**6, name="alice's"), {**bob, "Idempotency-Key": "k1"})
    check(status == 409 and jid not in json.dumps(p), "another token's Idempotency-Key -> 409 without the job")
    status, _, j = srv.json("GET", f"/v1/jobs/{jid}", None, alice)
    check(status == 200 and j["id"] == jid, "a submit-only token reads its own job")
    status, _, _ = srv.json("GET", f"/v1/jobs/{jid}", None, bob)
    check(status == 404, "another token's job is not found")
    status, _, _ = srv.json("DELETE", f"/v1/jobs/{jid}", None, bob)
    time.sleep(0.5)
    _, _, j = srv.json("GET", f"/v1/jobs/{jid}", None, alice)
    check(status == 404 and j["state"] in ("accepted", "running"), "another token cannot cancel it (404)")
    _, _, mine = srv.json("GET", "/v1/jobs", None, bob)
    _, _, all_jobs = srv.json("GET", "/v1/jobs", None, admin)
    check(mine["jobs"] == [] and [x["id"] for x in all_jobs["jobs"]] == [jid], "lists: bob sees none, admin sees alice's")
    carol = token("carol", "read")
    status, _, _ = srv.json("GET", "/v1/jobs", None, carol)
    check(status == 200, "a token added while the server runs is accepted at once")
    listing = subprocess.run([DISPHD, "token", "list", "--data", data], capture_output=True, text=True, check=True).stdout
    check(sorted(line.split("\t")[0] for line in listing.splitlines()) == ["alice", "bob", "carol", "root"]
          and "disph_" not in listing, "token list: names and scopes, no secrets")
    rc = subprocess.run([DISPHD, "token", "revoke", "bob", "--data", data], capture_output=True, text=True).returncode
    status, _, _ = srv.json("GET", "/v1/jobs", None, bob)
    check(rc == 0 and status == 401, "a revoked token is refused at once (401)")
    rc = subprocess.run([DISPHD, "token", "revoke", "nobody", "--data", data], capture_output=True, text=True).returncode
    check(rc == 2, "revoking an unknown token -> exit 2")
    status, _, _ = srv.json("DELETE", f"/v1/jobs/{jid}", None, alice)
    check(status == 202 and srv.wait_state(jid, ("dismissed",), headers=alice)["state"] == "dismissed", "the owner cancels its job")
    check(srv.stop() == 0, "SIGTERM -> exit 0")
    with open(data + ".stderr") as f:
        access = [json.loads(line.split("disphd: access ", 1)[1]) for line in f if "disphd: access " in line]
    check(any(a["token"] == "alice" and a["method"] == "DELETE" and a["status"] == 202 and a["path"] == f"/v1/jobs/{jid}"
              for a in access) and all(a["peer"] == "127.0.0.1" for a in access),
          f"the access log has a JSON line per request ({len(access)}), with the token's name")


# ---------------------------------------------------------------------------------------------------
def raw(srv, data, timeout=10):
    """Sends bytes on a fresh connection; returns the status line's code (0: closed without an answer) and the answer."""
    sock = socket.create_connection(("127.0.0.1", srv.port), timeout=timeout)
    sock.sendall(data)
    answer = b""
    try:
        while b"\r\n\r\n" not in answer:
            part = sock.recv(4096)
            if not part:
                break
            answer += part
    except (ConnectionResetError, socket.timeout):
        pass
    sock.close()
    return (int(answer.split()[1]) if answer.startswith(b"HTTP/1.1 ") else 0), answer


def http_protocol():
    srv = Server(fresh("http-protocol"))
    code, _ = raw(srv, b"GET /healthz HTTP/1.1\r\n\r\n")
    check(code == 400, f"HTTP/1.1 without Host -> {code}")
    post = b"POST /v1/validate HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
    code, _ = raw(srv, post + b"Transfer-Encoding: chunked\r\n\r\n" + b"f" * 40 + b"\r\n{}\r\n0\r\n\r\n")
    check(code == 400, f"a chunk size that overflows 64 bits -> {code}")
    code, _ = raw(srv, post + b"Transfer-Encoding: gzip, chunked\r\n\r\n2\r\n{}\r\n0\r\n\r\n")
    check(code == 501, f"Transfer-Encoding: gzip, chunked -> {code}")
    _, _, job = srv.json("POST", "/v1/jobs", tiny_spec(steps=5))
    srv.wait_state(job["id"], ("successful",))
    snap = srv.json("GET", f"/v1/jobs/{job['id']}/snapshots")[2]["snapshots"][-1]
    status, h, body = srv.request("GET", snap["href"], headers={"Range": "bytes=0-" + "9" * 20})
    check(status == 206 and h["content-range"] == f"bytes 0-{snap['size'] - 1}/{snap['size']}" and len(body) == snap["size"],
          f"Range bytes=0-<20 digits> -> {status} {h.get('content-range')}")
    etag = '"' + snap["sha256"] + '"'
    status, h, body = srv.request("GET", snap["href"], headers={"If-None-Match": etag})
    check(status == 304 and body == b"" and h["etag"] == etag, f"If-None-Match with the ETag -> {status}")
    status, _, body = srv.request("GET", snap["href"], headers={"If-None-Match": '"other", W/' + etag})
    check(status == 304, f"If-None-Match listing the weak form among others -> {status}")
    status, _, body = srv.request("GET", snap["href"], headers={"If-None-Match": '"other"'})
    check(status == 200 and len(body) == snap["size"], "If-None-Match with another tag -> 200")
    check(srv.stop() == 0, "SIGTERM -> exit 0")


# ---------------------------------------------------------------------------------------------------
def slowloris():
    srv = Server(fresh("slowloris"))
    slow = []
    for _ in range(300):            # from 127.0.0.2: another client than the legitimate one on 127.0.0.1
        s = socket.create_connection(("127.0.0.1", srv.port), timeout=10, source_address=("127.0.0.2", 0))
        s.sendall(b"GET /healthz HTTP/1.1\r\nHost: x\r\n")
        slow.append(s)
    time.sleep(0.5)
    answered, worst = 0, 0.0
    t_end = time.time() + 4
    while time.time() < t_end:
        for s in slow:
            try:
                s.send(b"X")       # one byte of a header that never ends
            except OSError:
                pass
        t0 = time.time()
        status, _, _ = srv.request("GET", "/healthz", timeout=5)
        status_jobs, _, _ = srv.request("GET", "/v1/jobs", timeout=5)
        worst = max(worst, time.time() - t0)
        answered += status == 200 and status_jobs == 200
        time.sleep(0.2)
    held = sum(_open(s) for s in slow)
    check(answered >= 10 and worst < 1.0, f"with 300 slow connections open a legitimate client got {answered} pairs of 200, "
                                          f"the slowest pair in {worst * 1000:.0f} ms")
    _, _, metrics = srv.request("GET", "/metrics")
    open_line = [line for line in metrics.decode().splitlines() if line.startswith("disph_http_connections_open ")]
    check(int(open_line[0].split()[1]) <= 66 and held <= 64, f"the slow client holds {held} connections, at most its share "
                                                              f"of 64 ({open_line[0]})")
    for s in slow:
        s.close()
    t0 = time.time()
    check(srv.stop() == 0 and time.time() - t0 < 15, f"SIGTERM -> exit 0 in {time.time() - t0:.1f} s")


def _open(sock):
    """Whether the server still holds the connection: nothing (no 503, no close) has arrived on it."""
    sock.setblocking(False)
    try:
        sock.recv(1, socket.MSG_PEEK)
        return False
    except BlockingIOError:
        return True
    except OSError:
        return False


# ---------------------------------------------------------------------------------------------------
def kill_cycles():
    cycles = 50
    data = fresh("kill-cycles")
    srv = Server(data, "--config", write_config("kill-cycles", {"max_attempts": 100}))
    t_end, interval = 3.0, 0.05
    _, _, job = srv.json("POST", "/v1/jobs", tiny_spec(t_end=t_end, interval=interval, name="cycled"))
    acknowledged = [job["id"]]
    rng = random.Random(7)
    for i in range(cycles):
        time.sleep(rng.uniform(0.05, 0.5))
        status, _, j = srv.json("POST", "/v1/jobs", tiny_spec(steps=3, name=f"k{i}"))
        if status == 201:
            acknowledged.append(j["id"])
        srv.proc.kill()
        srv.proc.wait()
        srv.log.close()
        srv.start()
    _, _, j = srv.json("GET", f"/v1/jobs/{job['id']}")
    print(f"     after {cycles} kills: {j['state']}, attempts {j['attempts']}, step {j['progress']['step']}")
    ends = [srv.wait_state(a, ("successful", "failed", "dismissed"), timeout=240)["state"] for a in acknowledged]
    check(ends == ["successful"] * len(acknowledged), f"all {len(acknowledged)} acknowledged jobs end successful")
    snaps = fetch_snapshots(srv, job["id"])
    steps = [s["step"] for s in snaps]
    check(len(snaps) == round(t_end / interval) + 1 and steps == sorted(set(steps)),
          f"{len(snaps)} snapshots, each once, at distinct steps")
    _, _, diag = srv.json("GET", f"/v1/jobs/{job['id']}/diagnostics")
    rows = [int(r[1]) for r in diag["rows"]]
    check(rows == list(range(rows[-1] + 1)) and rows[-1] == steps[-1],
          f"diagnostics: one row for each of the {len(rows)} steps 0..{rows[-1]}, none lost, none twice")
    check(srv.stop() == 0, "SIGTERM -> exit 0")


run({"hostile-json": hostile_json, "costly-specs": costly_specs, "validate-cost": validate_cost, "handler-timeout": handler_timeout, "stuck-queue": stuck_queue, "job-data": job_data, "rate-limit": rate_limit,
     "worker-faults": worker_faults, "data-lock": data_lock, "restarts": restarts, "disk-full": disk_full, "output-quota": output_quota, "permissions": permissions, "ownership": ownership,
     "http-protocol": http_protocol, "slowloris": slowloris, "kill-cycles": kill_cycles})
