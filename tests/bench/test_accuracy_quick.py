#!/usr/bin/python3
"""Smoke test of the accuracy harness (bench/accuracy): `run.sh --quick DIR` sweeps the tiny
uniform-pressure box over every series at two levels and writes the CSV, the page and the plot.
Checks the CSV's columns, that every run finished with a finite error and a measured cost
(CPU > 0, particle_steps = particles x steps, peak memory between 1 MB and 1 GB: a run of 100-400
particles), that each series has its configurations, and that the page has the plot, the front and the
orders. Usage: test_accuracy_quick.py BUILD_DIR"""

import csv
import math
import os
import shutil
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
COLUMNS = ["case", "series", "scheme", "kernel", "h_factor", "cfl", "factor", "resolution", "dx", "particles", "steps",
           "particle_steps", "cpu_s", "wall_s", "peak_rss_bytes", "error", "error_name", "status"]


def main():
    build = sys.argv[1]
    out = tempfile.mkdtemp(prefix="accuracy-quick-")
    env = dict(os.environ, BUILD_DIR=build)
    subprocess.run([os.path.join(ROOT, "bench", "accuracy", "run.sh"), "--quick", out], check=True, env=env)
    with open(os.path.join(out, "accuracy.csv")) as f:
        reader = csv.DictReader(f)
        assert reader.fieldnames == COLUMNS, reader.fieldnames
        rows = list(reader)
    # 4 schemes + 2 more kernels + 3 second h_factors + 2 more CFLs = 11 configurations, 2 levels each
    assert len(rows) == 22, len(rows)
    for r in rows:
        assert r["status"] == "ok", r
        assert math.isfinite(float(r["error"])) and float(r["error"]) >= 0, r
        assert float(r["cpu_s"]) > 0 and float(r["wall_s"]) > 0, r
        assert int(r["particle_steps"]) == int(r["particles"]) * int(r["steps"]) > 0, r
        assert 1e6 < int(r["peak_rss_bytes"]) < 1e9, r
        assert int(r["particles"]) == int(r["resolution"]) ** 2, r
    series = {s for r in rows for s in r["series"].split()}
    assert series == {"scheme", "kernel", "h_factor", "cfl"}, series
    assert {r["scheme"] for r in rows} == {"ssph", "disph-iterative", "disph-smoothed", "disph-raw"}
    assert {r["kernel"] for r in rows} == {"cubic-spline", "wendland-c2", "wendland-c4"}
    assert {r["cfl"] for r in rows} == {"0.1", "0.25", "0.5"}
    md = open(os.path.join(out, "accuracy.md")).read()
    for needle in ("![uniform-pressure](accuracy-uniform-pressure.png)", "Pareto front", "order p", "Machine:"):
        assert needle in md, needle
    assert os.path.getsize(os.path.join(out, "accuracy-uniform-pressure.png")) > 10000
    print("accuracy harness: %d runs, CSV, page and plot checked" % len(rows))
    shutil.rmtree(out)


if __name__ == "__main__":
    main()
