#!/usr/bin/python3
"""Loopback tests of a real disphd on an ephemeral port (standard library only).

usage: disphd_loopback.py DISPHD SOURCE_DIR WORK_DIR GROUP
GROUP: lifecycle | bad-input | crash | concurrency | downloads | auth | shutdown
Each group starts its own server in WORK_DIR/GROUP and prints what it checked.
"""
import hashlib
import http.client
import json
import os
import signal
import socket
import subprocess
import threading
import time

from harness import (DISPHD, WORK, Server, check, fetch_snapshots, fresh, run, tiny_spec, write_config)


# ---------------------------------------------------------------------------------------------------
def lifecycle():
    srv = Server(fresh("lifecycle"))
    try:
        status, h, job = srv.json("POST", "/v1/jobs", {"scenario": tiny_spec(steps=30, interval=0.03), "name": "life"})
        check(status == 201 and h["location"] == f"/v1/jobs/{job['id']}" and job["state"] == "accepted",
              "POST /v1/jobs -> 201, Location, state accepted")
        check(job["name"] == "life" and job["particles"] == {"fluid": 100, "wall": 60}, "name and particle counts")
        seen = set()
        t0 = time.time()
        while time.time() - t0 < 120:
            _, _, j = srv.json("GET", f"/v1/jobs/{job['id']}")
            seen.add(j["state"])
            if j["state"] in ("successful", "failed", "dismissed"):
                break
            time.sleep(0.05)
        check(j["state"] == "successful" and j["reason"] == "steps", f"job ends successful (states seen: {sorted(seen)})")
        check(j["progress"]["step"] == 30 and j["progress"]["fraction"] == 1.0 and j["attempts"] == 1,
              "progress: step 30, fraction 1, one attempt")
        snaps = fetch_snapshots(srv, job["id"])
        check([s["step"] for s in snaps] == sorted(s["step"] for s in snaps) and snaps[-1]["step"] == 30,
              "snapshots ordered, the last at step 30")
        status, h, series = srv.request("GET", f"/v1/jobs/{job['id']}/snapshots/snapshots.xmf")
        check(status == 200 and all(s["name"].encode() in series for s in snaps), "snapshots.xmf lists every snapshot")
        status, _, listing = srv.json("GET", "/v1/jobs?state=successful&limit=5")
        check(status == 200 and [x["id"] for x in listing["jobs"]] == [job["id"]], "list filtered by state")
        status, h, log = srv.request("GET", f"/v1/jobs/{job['id']}/log")
        check(status == 200 and h["content-type"].startswith("text/plain") and b"successful" in log, "job log")
        status, _, diag = srv.json("GET", f"/v1/jobs/{job['id']}/diagnostics")
        check(status == 200 and diag["columns"][:2] == ["time", "step"] and diag["rows"][-1][1] == 30,
              f"diagnostics JSON: {len(diag['rows'])} rows, last at step 30")
        status, h, csv = srv.request("GET", f"/v1/jobs/{job['id']}/diagnostics?format=csv")
        check(status == 200 and h["content-type"].startswith("text/csv") and csv.startswith(b"time,step,"), "diagnostics CSV")
        status, _, v = srv.json("POST", "/v1/validate", tiny_spec())
        check(status == 200 and v["particles"] == {"fluid": 100, "wall": 60} and v["memory_bytes"] == v["estimate"]["memory_bytes"] > 0
              and v["scenario"]["numerics"]["cfl"] == 0.25, "POST /v1/validate: defaults, counts, memory estimate")
        big = tiny_spec()
        big["description"] = "x" * 2_000_000
        status, _, v = srv.json("POST", "/v1/validate", big, {"Expect": "100-continue"})
        check(status == 200 and len(v["scenario"]["description"]) == 2_000_000,
              "a 2 MB spec (over Beast's 1 MiB default) with Expect: 100-continue -> 200")
        status, _, schema = srv.json("GET", "/v1/schemas/scenario")
        check(status == 200 and schema["$schema"].startswith("http://json-schema.org/draft-07"), "scenario schema")
        status, _, health = srv.json("GET", "/healthz")
        check(status == 200 and health["status"] == "ok" and health["queue"]["accepted"] == 0
              and health["queue"]["running"] == 0 and health["queue"]["stuck"] is False, "healthz")
        status, h, metrics = srv.request("GET", "/metrics")
        text = metrics.decode()
        check(status == 200 and 'disph_jobs{state="successful"} 1' in text and 'disph_http_requests_total{code="201"} 1' in text
              and "disph_http_request_duration_seconds_bucket" in text, "metrics: jobs by state, requests, latency")
        # cancel: a long job is dismissed within a step; a finished one answers 409
        status, _, long_job = srv.json("POST", "/v1/jobs", tiny_spec(steps=100000, name="long"))
        srv.wait_state(long_job["id"], ("running",))
        status, _, c = srv.json("DELETE", f"/v1/jobs/{long_job['id']}")
        check(status == 202, "DELETE of a running job -> 202")
        j = srv.wait_state(long_job["id"], ("dismissed",), timeout=30)
        check(j["reason"] == "cancelled" and j["progress"]["step"] < 100000, f"dismissed at step {j['progress']['step']}")
        status, _, p = srv.json("DELETE", f"/v1/jobs/{long_job['id']}")
        check(status == 409 and p["status"] == 409, "DELETE of a dismissed job -> 409")
    finally:
        check(srv.stop() == 0, "SIGTERM -> exit 0")


# ---------------------------------------------------------------------------------------------------
def bad_input():
    srv = Server(fresh("bad-input"), "--config", write_config("bad-input", {"limits": {"max_body_bytes": 65536,
                                                                                      "max_particles": 5000, "max_steps": 1000}}))
    results = []

    def expect(method, path, body, headers, want, what, pointer=None):
        status, h, data = srv.request(method, path, body, headers)
        ok = status == want
        prob = {}
        if status >= 400:
            ok = ok and h.get("content-type") == "application/problem+json"
            prob = json.loads(data)
            ok = ok and prob["status"] == status and prob["type"].startswith("/problems/") and "title" in prob
        if pointer is not None:
            ok = ok and any(e["pointer"] == pointer for e in prob.get("errors", []))
        results.append((what, status, prob.get("detail", "")))
        check(ok, f"{what} -> {status} {prob.get('type', '')} {prob.get('detail', '')[:90]}")
        return status, h, prob

    good = json.dumps(tiny_spec()).encode()
    js = {"Content-Type": "application/json"}
    expect("POST", "/v1/jobs", b'{"name": ', js, 400, "malformed JSON")
    _, _, prob = expect("POST", "/v1/validate", b'{"name": "x",\n  "dimension": 2,\n  oops }', js, 400, "malformed JSON, line 3")
    check("line 3, column 3" in prob.get("detail", "") and "oops" not in prob.get("detail", ""),
          f"the malformed-JSON problem says where (line 3, column 3) without echoing the body: {prob.get('detail', '')}")
    expect("POST", "/v1/jobs", good, {"Content-Type": "text/plain"}, 415, "Content-Type text/plain")
    expect("POST", "/v1/jobs", good, {}, 415, "no Content-Type")
    bad = tiny_spec()
    bad["materials"][0]["eos"]["type"] = "unobtainium"
    expect("POST", "/v1/jobs", json.dumps(bad).encode(), js, 422, "unknown EOS type", "/materials/0/eos")
    bad = tiny_spec()
    bad["numerics"]["cfl"] = -1
    expect("POST", "/v1/jobs", json.dumps({"scenario": bad}).encode(), js, 422, "negative CFL inside a wrapper",
           "/scenario/numerics/cfl")
    bad = tiny_spec()
    bad["colour"] = "blue"
    expect("POST", "/v1/jobs", json.dumps(bad).encode(), js, 422, "unknown key", "/colour")
    bad = tiny_spec()
    bad["initial_conditions"] = "/etc/passwd"
    expect("POST", "/v1/jobs", json.dumps(bad).encode(), js, 422, "server-side initial_conditions file", "/initial_conditions")
    expect("POST", "/v1/jobs", b"[1, 2]", js, 422, "JSON array instead of a spec", "")
    big = tiny_spec()
    big["regions"][0]["spacing"] = 5   # 200 x 200 = 40000 particles > 5000
    _, _, p = expect("POST", "/v1/jobs", json.dumps(big).encode(), js, 422, "too many particles", "/regions")
    check(p["limit"]["name"] == "max_particles" and p["limit"]["allowed"] == 5000, "the 422 names the limit and its value")
    long = tiny_spec(steps=5000)
    _, _, p = expect("POST", "/v1/jobs", json.dumps(long).encode(), js, 422, "too many steps", "/stop/steps")
    check(p["limit"] == {"name": "max_steps", "value": 5000, "allowed": 1000}, "the 422 names max_steps")
    expect("POST", "/v1/jobs", b"x" * 70000, js, 413, "body of 70000 bytes over a 65536 limit")
    status, h, _ = expect("POST", "/v1/jobs", b"x" * 70000, {**js, "Expect": "100-continue"}, 413, "413 instead of 100 Continue")
    sock = socket.create_connection(("127.0.0.1", srv.port), timeout=10)
    chunk = b"x" * 70000
    sock.sendall(b"POST /v1/jobs HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\nTransfer-Encoding: chunked\r\n\r\n"
                 + f"{len(chunk):x}\r\n".encode() + chunk + b"\r\n0\r\n\r\n")
    answer = sock.recv(4096)
    sock.close()
    results.append(("chunked body of 70000 bytes over a 65536 limit", int(answer.split()[1]), ""))
    check(answer.startswith(b"HTTP/1.1 413") and b"application/problem+json" in answer, "chunked body over the limit -> 413")
    expect("GET", "/v1/jobs/0123456789abcdef", None, {}, 404, "unknown job id")
    expect("GET", "/v1/jobs/not-an-id", None, {}, 404, "malformed job id")
    expect("GET", "/v1/nothing", None, {}, 404, "unknown path")
    _, h, _ = expect("PUT", "/v1/jobs", good, js, 405, "PUT /v1/jobs")
    check(h.get("allow") == "GET, HEAD, POST", f"Allow: {h.get('allow')}")
    _, h, _ = expect("POST", "/v1/jobs/0123456789abcdef", b"{}", js, 405, "POST on a job")
    check(h.get("allow") == "GET, HEAD, DELETE", f"Allow: {h.get('allow')}")
    expect("DELETE", "/v1/jobs/0123456789abcdef", None, {}, 404, "DELETE of an unknown job")
    expect("GET", "/v1/jobs?state=sleeping", None, {}, 400, "unknown state filter")
    expect("GET", "/v1/jobs?limit=0", None, {}, 400, "limit=0")
    expect("GET", "/v1/jobs?limit=501", None, {}, 400, "limit=501")
    expect("GET", "/v1/jobs?cursor=abc", None, {}, 400, "forged cursor")
    expect("POST", "/v1/jobs", good, {**js, "Idempotency-Key": "k" * 129}, 400, "Idempotency-Key of 129 characters")
    status, _, job = srv.json("POST", "/v1/jobs", good, {**js, "Idempotency-Key": "key-1"})
    check(status == 201, "first submit with Idempotency-Key -> 201")
    status, h, again = srv.json("POST", "/v1/jobs", good, {**js, "Idempotency-Key": "key-1"})
    check(status == 200 and again["id"] == job["id"] and h["location"] == f"/v1/jobs/{job['id']}", "same key, same body -> 200 same job")
    expect("POST", "/v1/jobs", json.dumps(tiny_spec(steps=21)).encode(), {**js, "Idempotency-Key": "key-1"}, 409,
           "same key, other body")
    srv.wait_state(job["id"], ("successful",))
    jid = job["id"]
    for path, what in [(f"/v1/jobs/{jid}/snapshots/..%2f..%2fdisphd.db", "..%2f traversal"),
                       (f"/v1/jobs/{jid}/snapshots/snapshot_0000.hdf5/../x", "snapshot_0000.hdf5/../x"),
                       (f"/v1/jobs/{jid}/snapshots/%2e%2e", "%2e%2e segment"),
                       (f"/v1/jobs/{jid}/snapshots/job.log", "a file of the job directory that is no snapshot"),
                       (f"/v1/jobs/{jid}/snapshots/snapshot_0000.hdf5%00", "NUL byte after the name"),
                       (f"/v1/jobs/{jid}/snapshots/snapshot_9999.hdf5", "snapshot that does not exist"),
                       (f"/v1/jobs/..%2f..%2fetc/snapshots", "traversal in the job id")]:
        expect("GET", path, None, {}, 404, what)
    expect("GET", f"/v1/jobs/{jid}/snapshots/%zz", None, {}, 400, "malformed percent escape")
    expect("GET", f"/v1/jobs/{jid}/snapshots/snapshot_0000.hdf5", None, {"Range": "bytes=999999999-"}, 416,
           "Range past the end")
    expect("DELETE", f"/v1/jobs/{jid}", None, {}, 409, "cancel a successful job")
    status, _, health = srv.json("GET", "/healthz")
    status, _, listing = srv.json("GET", "/v1/jobs")
    check(len(listing["jobs"]) == 1, "bad requests created no job")
    check(srv.stop() == 0, "SIGTERM -> exit 0")
    with open(os.path.join(WORK, "bad-input-matrix.json"), "w") as f:
        json.dump(results, f, indent=1)


# ---------------------------------------------------------------------------------------------------
def crash():
    data = fresh("crash")
    srv = Server(data)
    status, _, job = srv.json("POST", "/v1/jobs", tiny_spec(t_end=0.4, interval=0.02, name="crash"))
    check(status == 201, "submitted")
    jid = job["id"]
    t0 = time.time()
    while time.time() - t0 < 120:
        _, _, lst = srv.json("GET", f"/v1/jobs/{jid}/snapshots")
        _, _, j = srv.json("GET", f"/v1/jobs/{jid}")
        if len(lst["snapshots"]) >= 3 and j["state"] == "running":
            break
        time.sleep(0.05)
    check(j["state"] == "running", f"running with {len(lst['snapshots'])} snapshots recorded")
    srv.proc.kill()
    srv.proc.wait()
    srv.log.close()
    before = sorted(os.listdir(os.path.join(data, "jobs", jid)))
    print("     killed with SIGKILL; job directory:", " ".join(before))
    srv.start()
    j = srv.wait_state(jid, ("successful", "failed"), timeout=180)
    check(j["state"] == "successful" and j["attempts"] == 2, f"after restart: {j['state']}, attempts {j['attempts']}")
    snaps = fetch_snapshots(srv, jid)
    names = [s["name"] for s in snaps]
    check(names == sorted(set(names)) and len(snaps) == 21 and abs(snaps[-1]["time"] - 0.4) < 1e-12,
          f"{len(snaps)} snapshots (t = 0, 0.02, ..., 0.4), the last at t = {snaps[-1]['time']}")
    _, _, log = srv.request("GET", f"/v1/jobs/{jid}/log")
    check(b"resuming from snapshot_" in log, "the log shows the resume from a snapshot")
    _, _, diag = srv.json("GET", f"/v1/jobs/{jid}/diagnostics")
    steps = [r[1] for r in diag["rows"]]
    check(steps == sorted(set(steps)), "diagnostics rows once per step (no duplicates after the resume)")
    check(srv.stop() == 0, "SIGTERM -> exit 0")


# ---------------------------------------------------------------------------------------------------
def concurrency():
    srv = Server(fresh("concurrency"), "--workers", "1")
    n = 50
    results = [None] * n
    errors = []

    def client(i):
        try:
            spec = tiny_spec(steps=2, name=f"c{i}")
            # clients 0..24 use an idempotency key and send twice (a retry); 25..49 send once without one
            headers = {"Idempotency-Key": f"client-{i}"} if i < 25 else {}
            a = srv.json("POST", "/v1/jobs", spec, headers)
            b = srv.json("POST", "/v1/jobs", spec, headers) if i < 25 else None
            results[i] = (a, b)
        except Exception as e:  # noqa: BLE001 - reported below
            errors.append(repr(e))

    threads = [threading.Thread(target=client, args=(i,)) for i in range(n)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    check(not errors, f"50 concurrent clients, no transport errors {errors[:3]}")
    ids = set()
    for i, (a, b) in enumerate(results):
        assert a[0] == 201, (i, a)
        ids.add(a[2]["id"])
        if b:
            assert b[0] == 200 and b[2]["id"] == a[2]["id"], (i, b)
    check(len(ids) == n, "50 distinct jobs, each 201; the 25 retries with a key returned 200 and the same job")
    listed = set()
    cursor = None
    while True:
        _, _, page = srv.json("GET", "/v1/jobs?limit=7" + (f"&cursor={cursor}" if cursor else ""))
        listed.update(j["id"] for j in page["jobs"])
        cursor = page["next_cursor"]
        if not cursor:
            break
    check(listed == ids, "paginated list (limit 7) holds exactly the 50 jobs")
    t0 = time.time()
    while time.time() - t0 < 300:
        _, _, h = srv.json("GET", "/healthz")
        if h["queue"]["accepted"] == h["queue"]["running"] == 0:
            break
        time.sleep(0.2)
    _, _, page = srv.json("GET", "/v1/jobs?state=successful&limit=500")
    check(len(page["jobs"]) == n, "all 50 jobs ran to successful")
    check(srv.stop() == 0, "SIGTERM -> exit 0")


# ---------------------------------------------------------------------------------------------------
def downloads():
    srv = Server(fresh("downloads"))
    _, _, job = srv.json("POST", "/v1/jobs", tiny_spec(steps=5))
    srv.wait_state(job["id"], ("successful",))
    snap = srv.json("GET", f"/v1/jobs/{job['id']}/snapshots")[2]["snapshots"][-1]
    href, size, etag = snap["href"], snap["size"], '"' + snap["sha256"] + '"'
    status, h, full = srv.request("GET", href)
    check(status == 200 and h["accept-ranges"] == "bytes" and len(full) == size, f"full download {size} bytes")
    status, h, body = srv.request("HEAD", href)
    check(status == 200 and body == b"" and int(h["content-length"]) == size and h["etag"] == etag, "HEAD: length and ETag, no body")
    for rng, first, last in [("bytes=0-99", 0, 99), ("bytes=100-", 100, size - 1), ("bytes=-50", size - 50, size - 1),
                             ("bytes=10-10", 10, 10), ("bytes=5-999999999", 5, size - 1)]:
        status, h, part = srv.request("GET", href, headers={"Range": rng})
        check(status == 206 and h["content-range"] == f"bytes {first}-{last}/{size}" and part == full[first:last + 1],
              f"Range {rng} -> 206 {h.get('content-range')}")
    status, h, _ = srv.request("GET", href, headers={"Range": f"bytes={size}-"})
    check(status == 416 and h["content-range"] == f"bytes */{size}", "Range from the size -> 416 bytes */size")
    status, _, part = srv.request("GET", href, headers={"Range": "bytes=0-9", "If-Range": etag})
    check(status == 206 and len(part) == 10, "If-Range with the ETag -> 206")
    status, _, part = srv.request("GET", href, headers={"Range": "bytes=0-9", "If-Range": '"stale"'})
    check(status == 200 and part == full, "If-Range with another ETag -> 200 whole file")
    status, _, part = srv.request("GET", href, headers={"Range": "bytes=0-1,5-6"})
    check(status == 200 and part == full, "multi-range -> 200 whole file")
    # resume: a download cut after 1000 bytes continues with Range + If-Range and hashes to the sha256
    conn = http.client.HTTPConnection("127.0.0.1", srv.port, timeout=10)
    conn.request("GET", href)
    r = conn.getresponse()
    head = r.read(1000)
    conn.close()
    status, _, rest = srv.request("GET", href, headers={"Range": f"bytes={len(head)}-", "If-Range": etag})
    check(status == 206 and hashlib.sha256(head + rest).hexdigest() == snap["sha256"], "interrupted download resumed, sha256 ok")
    status, h, xmf = srv.request("GET", snap["xmf"], headers={"Range": "bytes=0-4"})
    check(status == 206 and xmf == b"<?xml", "Range on an .xmf")
    check(srv.stop() == 0, "SIGTERM -> exit 0")


# ---------------------------------------------------------------------------------------------------
def auth():
    data = fresh("auth")
    os.makedirs(data)
    def token(scopes):
        out = subprocess.run([DISPHD, "token", "add", "--scopes", scopes, "--data", data, "--name", scopes.replace(",", "-")],
                             capture_output=True, text=True, check=True)
        return out.stdout.strip()
    reader, submitter = token("read"), token("read,submit")
    srv = Server(data)
    spec = tiny_spec(steps=2)
    status, h, p = srv.json("GET", "/v1/jobs")
    check(status == 401 and h["www-authenticate"] == 'Bearer realm="disph"' and p["status"] == 401, "no token -> 401 + WWW-Authenticate")
    status, h, _ = srv.json("GET", "/v1/jobs", headers={"Authorization": "Bearer wrong"})
    check(status == 401 and "invalid_token" in h["www-authenticate"], "wrong token -> 401 invalid_token")
    status, _, _ = srv.json("GET", "/v1/jobs", headers={"Authorization": f"Bearer {reader}"})
    check(status == 200, "read token reads")
    status, _, p = srv.json("POST", "/v1/jobs", spec, {"Authorization": f"Bearer {reader}"})
    check(status == 403 and "submit" in p["detail"], "read token cannot submit -> 403")
    status, _, _ = srv.json("POST", "/v1/jobs", spec, {"Authorization": f"Bearer {submitter}"})
    check(status == 201, "submit token submits")
    status, _, _ = srv.json("GET", "/healthz")
    check(status == 200, "healthz needs no token")
    check(srv.stop() == 0, "SIGTERM -> exit 0")
    rc = subprocess.run([DISPHD, "--listen", "0.0.0.0:0", "--data", fresh("auth-open")], capture_output=True, text=True)
    check(rc.returncode == 2 and "tokens" in rc.stderr, f"non-loopback without tokens refused (exit {rc.returncode})")
    rc = subprocess.run([DISPHD, "--config", write_config("auth-bad", {"workers": 0})], capture_output=True, text=True)
    check(rc.returncode == 2 and "/workers" in rc.stderr, f"config below its schema minimum refused: {rc.stderr.strip()}")


# ---------------------------------------------------------------------------------------------------
def shutdown():
    data = fresh("shutdown")
    srv = Server(data)
    _, _, job = srv.json("POST", "/v1/jobs", tiny_spec(steps=100000, name="sigterm"))
    j = srv.wait_state(job["id"], ("running",))
    time.sleep(1.0)
    check(srv.stop(signal.SIGTERM) == 0, "SIGTERM with a running job -> exit 0")
    srv.start()
    _, _, j = srv.json("GET", f"/v1/jobs/{job['id']}")
    check(j["state"] in ("accepted", "running") and "shutdown" in j["message"] or j["state"] == "running",
          f"after restart the job is {j['state']}: {j['message']}")
    _, _, log = srv.request("GET", f"/v1/jobs/{job['id']}/log")
    srv.wait_state(job["id"], ("running",))
    t0 = time.time()
    while b"resuming" not in log and time.time() - t0 < 30:
        time.sleep(0.2)
        _, _, log = srv.request("GET", f"/v1/jobs/{job['id']}/log")
    check(b"requeued by a server shutdown" in log and b"resuming from snapshot_" in log,
          "the shutdown wrote a checkpoint, requeued the job, and it resumed from the checkpoint")
    srv.json("DELETE", f"/v1/jobs/{job['id']}")
    srv.wait_state(job["id"], ("dismissed",))
    check(srv.stop() == 0, "SIGTERM -> exit 0")


# ---------------------------------------------------------------------------------------------------
def limits():
    cfg = write_config("limits", {"limits": {"max_connections": 3}, "timeouts": {"header_seconds": 1, "body_seconds": 1}})
    srv = Server(fresh("limits"), "--config", cfg)
    slow = socket.create_connection(("127.0.0.1", srv.port))
    slow.sendall(b"GET /v1/jobs HTTP/1.1\r\nHost: x\r\n")   # header never finished
    t0 = time.time()
    slow.settimeout(10)
    data = slow.recv(100)
    check(data == b"" and time.time() - t0 < 5, f"a slow header is cut after the 1 s header timeout ({time.time() - t0:.1f} s)")
    slow.close()
    body = socket.create_connection(("127.0.0.1", srv.port))
    body.sendall(b"POST /v1/jobs HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\nContent-Length: 100\r\n\r\n{")
    body.settimeout(10)
    t0 = time.time()
    data = body.recv(100)
    check(data == b"" and time.time() - t0 < 5, "a body that stops arriving is cut after the 1 s body timeout")
    body.close()
    time.sleep(1.5)  # the closed sessions linger at most 1 s
    idle = [socket.create_connection(("127.0.0.1", srv.port)) for _ in range(3)]
    time.sleep(0.3)
    status, h, p = srv.json("GET", "/healthz")
    check(status == 503 and h.get("retry-after") == "5" and p["type"] == "/problems/service-unavailable",
          "the 4th connection over a limit of 3 -> 503 + Retry-After")
    for s in idle:
        s.close()
    time.sleep(1.5)
    status, _, _ = srv.json("GET", "/healthz")
    check(status == 200, "after the idle connections close (header timeout), requests are served again")
    check(srv.stop() == 0, "SIGTERM -> exit 0")


run({"lifecycle": lifecycle, "bad-input": bad_input, "crash": crash, "concurrency": concurrency, "downloads": downloads,
     "auth": auth, "shutdown": shutdown, "limits": limits})
