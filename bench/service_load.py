#!/usr/bin/python3
"""Bounded load benchmark of disphd (not a test): status requests per second and latency percentiles
while a job runs.

usage: bench/service_load.py [--disphd build/disphd] [--clients 4] [--seconds 10] [--path status|list|health]

Starts disphd on 127.0.0.1:0 with a fresh data directory, submits a 2-D job (40 x 40 particles, one
OpenMP thread) that runs for the whole measurement, then lets CLIENTS threads send GET requests over
keep-alive connections for SECONDS seconds. Prints requests/s, p50/p90/p99/max latency and how far the
job advanced meanwhile, then cancels the job and stops the server with SIGTERM. The client is Python
(standard library), so on a small machine it shares the cores with the server and the job: the figures
are a lower bound of what disphd serves.
"""
import argparse
import http.client
import json
import os
import shutil
import signal
import subprocess
import tempfile
import threading
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--disphd", default=os.path.join(ROOT, "build", "disphd"))
    ap.add_argument("--clients", type=int, default=4)
    ap.add_argument("--seconds", type=float, default=10.0)
    ap.add_argument("--path", choices=["status", "list", "health"], default="status")
    args = ap.parse_args()

    data = tempfile.mkdtemp(prefix="disphd-load-")
    config = os.path.join(data, "unlimited.json")   # the per-client request rate would cap what is measured
    with open(config, "w") as f:
        json.dump({"limits": {"max_requests_per_second_per_client": 0}}, f)
    proc = subprocess.Popen([args.disphd, "--listen", "127.0.0.1:0", "--data", data, "--threads-per-job", "1", "--config", config],
                            stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
    try:
        port = int(proc.stdout.readline().strip().rsplit(":", 1)[1])
        with open(os.path.join(ROOT, "schemas/examples/uniform-pressure-2d.json")) as f:
            spec = json.load(f)
        spec["stop"] = {"steps": 10_000_000}
        spec["output"] = {}
        spec["name"] = "load-background"

        def call(conn, method, path, body=None):
            conn.request(method, path, body=body, headers={"Content-Type": "application/json"} if body else {})
            r = conn.getresponse()
            return r.status, r.read()

        c = http.client.HTTPConnection("127.0.0.1", port, timeout=30)
        status, body = call(c, "POST", "/v1/jobs", json.dumps(spec))
        assert status == 201, (status, body)
        job = json.loads(body)["id"]
        while json.loads(call(c, "GET", f"/v1/jobs/{job}")[1])["state"] != "running":
            time.sleep(0.1)
        time.sleep(1.5)
        step0 = json.loads(call(c, "GET", f"/v1/jobs/{job}")[1])["progress"]["step"]
        path = {"status": f"/v1/jobs/{job}", "list": "/v1/jobs?limit=50", "health": "/healthz"}[args.path]

        latencies = [[] for _ in range(args.clients)]
        errors = []
        stop_at = time.perf_counter() + args.seconds

        def client(k):
            conn = http.client.HTTPConnection("127.0.0.1", port, timeout=30)
            lat = latencies[k]
            while True:
                t0 = time.perf_counter()
                if t0 >= stop_at:
                    break
                try:
                    conn.request("GET", path)
                    r = conn.getresponse()
                    r.read()
                    if r.status != 200:
                        errors.append(r.status)
                except OSError as e:
                    errors.append(repr(e))
                    conn = http.client.HTTPConnection("127.0.0.1", port, timeout=30)
                lat.append(time.perf_counter() - t0)
            conn.close()

        t_start = time.perf_counter()
        threads = [threading.Thread(target=client, args=(k,)) for k in range(args.clients)]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        elapsed = time.perf_counter() - t_start
        step1 = json.loads(call(c, "GET", f"/v1/jobs/{job}")[1])["progress"]["step"]
        all_lat = sorted(x for lat in latencies for x in lat)
        n = len(all_lat)

        def pct(p):
            return all_lat[min(n - 1, int(p / 100.0 * n))] * 1000.0

        result = {"path": args.path, "clients": args.clients, "seconds": round(elapsed, 2), "requests": n,
                  "errors": len(errors), "requests_per_second": round(n / elapsed, 1),
                  "p50_ms": round(pct(50), 3), "p90_ms": round(pct(90), 3), "p99_ms": round(pct(99), 3),
                  "max_ms": round(all_lat[-1] * 1000.0, 3), "job_steps_during_load": step1 - step0,
                  "cores": os.cpu_count()}
        print(f"GET {path}: {result['requests_per_second']} requests/s with {args.clients} clients over "
              f"{result['seconds']} s ({n} requests, {len(errors)} errors); latency p50 {result['p50_ms']} ms, "
              f"p90 {result['p90_ms']} ms, p99 {result['p99_ms']} ms, max {result['max_ms']} ms; the job advanced "
              f"{result['job_steps_during_load']} steps meanwhile")
        print(json.dumps(result))
        call(c, "DELETE", f"/v1/jobs/{job}")
        c.close()
    finally:
        proc.send_signal(signal.SIGTERM)
        proc.wait(60)
        shutil.rmtree(data, ignore_errors=True)


if __name__ == "__main__":
    main()
