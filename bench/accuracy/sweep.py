#!/usr/bin/python3
"""Speed/accuracy sweep of the verification cases (issue 5, "The trade-off, measured").

For every case of bench/accuracy/cases.py, at three resolution levels (factor 2, 1, 0.5 of the case's
base spacing), four series that each give a convergence order:

  scheme    SSPH, disph-iterative (1), disph-smoothed (3), disph-raw (4) at the baseline kernel
  kernel    cubic spline, Wendland C2, C4 (each at its first h_factor of KERNEL_H) with (3)
  h_factor  the second h_factor of KERNEL_H for each kernel, with (3)
  cfl       0.1, 0.25, 0.5 at the baseline kernel with (3)

plus the presets of bench/accuracy/presets.json (series preset-<name>) when --presets is given.
Each run is a child process with one OpenMP thread; its CPU time (user + system) and peak memory come
from os.wait4 on its pid, so they are the child's own. Two runs at a time by default (--jobs).
A run whose result.json holds the same command is not repeated (--rerun repeats it).

Writes the CSV (default docs/accuracy.csv); runs go to runs/accuracy/<case>/<key>/.

    /usr/bin/python3 bench/accuracy/sweep.py --build build [--cases sod slab] [--quick] [--presets]
"""

import argparse
import csv
import json
import os
import shutil
import subprocess
import sys
import threading
import time
from concurrent.futures import ThreadPoolExecutor

import cases

SCHEMES = ["ssph", "disph-iterative", "disph-smoothed", "disph-raw"]
KERNEL_H = {"cubic-spline": (1.3, 1.6), "wendland-c2": (1.3, 1.6), "wendland-c4": (1.6, 1.9)}
CFLS = [0.1, 0.25, 0.5]
BASE_SCHEME, BASE_CFL = "disph-smoothed", 0.25
PRESETS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "presets.json")
COLUMNS = ["case", "series", "scheme", "kernel", "h_factor", "cfl", "factor", "resolution", "dx", "particles", "steps",
           "particle_steps", "cpu_s", "wall_s", "peak_rss_bytes", "error", "error_name", "status"]


def configs(case, presets=None):
    """{(scheme, kernel, h_factor, cfl, factor): set of series names} for one case."""
    out = {}

    def add(series, scheme, kernel, hf, cfl, factors=case.factors):
        for f in factors:
            out.setdefault((scheme, kernel, hf, cfl, f), set()).add(series)

    k0, hf0 = case.baseline["kernel"], case.baseline["h_factor"]
    for s in SCHEMES:
        add("scheme", s, k0, hf0, BASE_CFL)
    for k, (h1, h2) in KERNEL_H.items():
        add("kernel", BASE_SCHEME, k, h1, BASE_CFL)
        add("h_factor", BASE_SCHEME, k, h1, BASE_CFL)
        add("h_factor", BASE_SCHEME, k, h2, BASE_CFL)
    for c in CFLS:
        add("cfl", BASE_SCHEME, k0, hf0, c)
    for name, p in (presets or {}).items():
        add("preset-" + name, BASE_SCHEME, p["kernel"], p["h_factor"], p["cfl"], factors=(p["resolution_factor"],))
    return out


def run_key(scheme, kernel, hf, cfl, f):
    return "%s-%s-h%g-cfl%g-f%g" % (scheme, kernel, hf, cfl, f)


def launcher(peak_file):
    """nice, then GNU time for the peak memory: ru_maxrss of a process forked from this (large) Python
    process would count the pages it shared with it before exec, so the peak RSS is taken by
    /usr/bin/time, whose own child is forked from a small process."""
    return ["nice", "/usr/bin/time", "-o", peak_file, "-f", "%M"]


def run_child(argv, out):
    """Runs argv with one thread; returns exit status, the child's CPU s (user + system, os.wait4: the
    launcher and the run), wall s, peak RSS of the run and its output."""
    env = dict(os.environ, OMP_NUM_THREADS="1", OMP_WAIT_POLICY="passive")
    with open(os.path.join(out, "stdout.txt"), "w") as so, open(os.path.join(out, "stderr.txt"), "w") as se:
        t0 = time.monotonic()
        proc = subprocess.Popen(argv, cwd=cases.ROOT, env=env, stdout=so, stderr=se)
        _, status, ru = os.wait4(proc.pid, 0)
        wall = time.monotonic() - t0
    proc.returncode = os.waitstatus_to_exitcode(status)  # reaped here, not by Popen
    text = lambda name: open(os.path.join(out, name)).read()
    peak = text("peak_rss_kB.txt").strip().splitlines()  # "Command exited with non-zero status N" first on failure
    return {"exit_status": proc.returncode, "cpu_s": ru.ru_utime + ru.ru_stime, "wall_s": wall,
            "peak_rss_bytes": int(peak[-1]) * 1024 if peak else 0, "stdout": text("stdout.txt")[-4000:],
            "stderr": text("stderr.txt")[-4000:]}


def measure(case, cfg, f, out, run):
    """particles, steps, error and status of a finished run."""
    if case.program == "disph-run":
        rj = os.path.join(out, "run.json")
        run["run_json"] = json.load(open(rj)) if os.path.exists(rj) else None
        info = run["run_json"] or {}
        status = cases.failure_of(run)
        particles = info.get("particles", {}).get("fluid", 0)
        steps = info.get("steps", 0)
        error = None
        if status == "ok":
            try:
                error = float(case.error(out, cfg, f))
            except Exception as e:  # an analysis that cannot measure this run says why
                status = "analysis failed: %s" % e
        return particles, steps, error, case.error_name, status
    if run["exit_status"] != 0:
        lines = run["stderr"].strip().splitlines()
        return 0, 0, None, "", lines[-1] if lines else "exit status %d" % run["exit_status"]
    j = json.loads(run["stdout"].strip().splitlines()[-1])
    return j["particles"], j["steps"], j["error"] if j["status"] == "ok" else None, j["error_name"], j["status"]


_print_lock = threading.Lock()


def one(case, key, cfg, f, series, exe, outroot, rerun):
    out = os.path.join(outroot, case.name, run_key(*key))
    argv = launcher(os.path.join(out, "peak_rss_kB.txt")) + case.command(exe, cfg, f, out)
    rfile = os.path.join(out, "result.json")
    if not rerun and os.path.exists(rfile):
        old = json.load(open(rfile))
        if old.get("command") == argv:
            old["row"]["series"] = " ".join(sorted(series))
            return old["row"]
    if os.path.isdir(out):
        shutil.rmtree(out)
    os.makedirs(out)
    run = run_child(argv, out)  # argv includes the launcher, so a cached result was measured the same way
    particles, steps, error, error_name, status = measure(case, cfg, f, out, run)
    row = {"case": case.name, "series": " ".join(sorted(series)), "scheme": cfg["scheme"], "kernel": cfg["kernel"],
           "h_factor": cfg["h_factor"], "cfl": cfg["cfl"], "factor": f, "resolution": case.resolution(f),
           "dx": case.spacing(f), "particles": particles, "steps": steps, "particle_steps": particles * steps,
           "cpu_s": round(run["cpu_s"], 3), "wall_s": round(run["wall_s"], 3), "peak_rss_bytes": run["peak_rss_bytes"],
           "error": "" if error is None else "%.6g" % error, "error_name": error_name,
           "status": status.replace("\n", " ")[:300]}
    json.dump({"command": argv, "row": row, "stderr": run["stderr"]}, open(rfile, "w"), indent=1)
    for snap in [s for s in os.listdir(out) if s.endswith(".hdf5")]:  # measured; the snapshots are not kept
        os.remove(os.path.join(out, snap))
    with _print_lock:
        print("  %-16s %-44s %7.1f s CPU  %s" % (case.name, run_key(*key), run["cpu_s"],
                                                 row["error"] if status == "ok" else status[:60]), flush=True)
    return row


def quick_case(case):
    """--quick: a tiny uniform-pressure box (10 and 20 particles across, 0.2 s) to test the harness."""
    case.base, case.factors, case.t_end = 50.0, (2.0, 1.0), 0.2
    return case


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default=os.path.join(cases.ROOT, "build"), help="build directory")
    ap.add_argument("--cases", nargs="+", default=[c.name for c in cases.ALL], choices=[c.name for c in cases.ALL])
    ap.add_argument("--csv", default=os.path.join(cases.ROOT, "docs", "accuracy.csv"))
    ap.add_argument("--out", default=os.path.join(cases.ROOT, "runs", "accuracy"), help="run directories")
    ap.add_argument("--jobs", type=int, default=2, help="runs at a time (each one thread)")
    ap.add_argument("--presets", action="store_true", help="also evaluate bench/accuracy/presets.json")
    ap.add_argument("--quick", action="store_true", help="one tiny case (uniform pressure) for the harness test")
    ap.add_argument("--rerun", action="store_true")
    a = ap.parse_args(argv)
    exe = {"disph-run": os.path.join(a.build, "disph-run"),
           "disph-accuracy-case": os.path.join(a.build, "bench", "disph-accuracy-case")}
    for e in exe.values():
        if not os.access(e, os.X_OK):
            sys.exit("sweep.py: %s not built (cmake --build %s --target disph-run disph-accuracy-case)" % (e, a.build))
    chosen = [quick_case(cases.UniformPressure())] if a.quick else [cases.BY_NAME[n] for n in a.cases]
    presets = json.load(open(PRESETS))["presets"] if a.presets and not a.quick else None
    jobs = []
    for case in chosen:
        for key, series in configs(case, presets).items():
            scheme, kernel, hf, cfl, f = key
            jobs.append((case, key, {"scheme": scheme, "kernel": kernel, "h_factor": hf, "cfl": cfl}, f, series))
    jobs.sort(key=lambda j: -j[3])  # coarse levels first, so that a partial sweep already covers every case
    print("%d runs" % len(jobs), flush=True)
    t0 = time.monotonic()
    with ThreadPoolExecutor(max_workers=a.jobs) as pool:
        rows = list(pool.map(lambda j: one(*j, exe, a.out, a.rerun), jobs))
    rows.sort(key=lambda r: (r["case"], r["scheme"], r["kernel"], r["h_factor"], r["cfl"], -r["factor"]))
    os.makedirs(os.path.dirname(os.path.abspath(a.csv)), exist_ok=True)
    with open(a.csv, "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=COLUMNS)
        w.writeheader()
        w.writerows(rows)
    print("wrote %s: %d runs, %.0f s CPU in the children, %.0f s wall" % (
        a.csv, len(rows), sum(r["cpu_s"] for r in rows), time.monotonic() - t0))


if __name__ == "__main__":
    main()
