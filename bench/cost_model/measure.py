"""Shared by fit.py and check.py: one disph-run measured by the kernel (CPU time and peak RSS from
os.wait4's rusage of the child, so a busy shared machine inflates the wall time but hardly the CPU time),
and the engine's own estimate of the same run (disph-run --estimate)."""

import json
import os
import subprocess
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
EXAMPLES = os.path.join(ROOT, "schemas", "examples")
DEFAULT_EXE = os.path.join(ROOT, "build", "disph-run")


def command(exe, spec, sets, threads):
    cmd = [exe, os.path.join(EXAMPLES, spec), "--threads", str(threads)]
    for s in sets:
        cmd += ["--set", s]
    return cmd


def shell_line(spec, sets, threads, extra):
    """The command as a user would type it from the repository root."""
    args = ["build/disph-run", "schemas/examples/" + spec] + extra + ["--threads", str(threads)]
    for s in sets:
        args += ["--set", "'%s'" % s if any(c in s for c in " []{}\"") else s]
    return " ".join(args)


def estimate(exe, spec, sets, threads=1):
    out = subprocess.run(command(exe, spec, sets, threads) + ["--estimate"], check=True, capture_output=True, text=True)
    return json.loads(out.stdout)


def measure(exe, spec, sets, threads=1):
    """Runs to the stop condition; returns CPU seconds (user + system), wall seconds, peak RSS [bytes], run.json."""
    env = dict(os.environ, OMP_WAIT_POLICY="passive")
    with tempfile.TemporaryDirectory() as out:
        t0 = time.monotonic()
        proc = subprocess.Popen(command(exe, spec, sets, threads) + ["--out", out, "--quiet"], env=env)
        _, status, usage = os.wait4(proc.pid, 0)
        wall = time.monotonic() - t0
        proc.returncode = os.waitstatus_to_exitcode(status)
        with open(os.path.join(out, "run.json")) as f:
            run = json.load(f)
    if proc.returncode != 0:
        raise RuntimeError("%s %s: exit %d (%s)" % (spec, " ".join(sets), proc.returncode, run.get("stop_reason")))
    return {"cpu": usage.ru_utime + usage.ru_stime, "wall": wall, "rss": usage.ru_maxrss * 1024, "run": run}


def best_of(repeat, fn):
    """The run with the least CPU time of `repeat` (other processes only ever add to it)."""
    runs = [fn() for _ in range(repeat)]
    return min(runs, key=lambda r: r["cpu"])


def least_squares(rows, targets, weights=None):
    """Solves min Σ w (row·x - t)² by the normal equations (a handful of unknowns); coefficients that come out
    negative are fixed at zero and the rest refitted (a term cannot make a run cheaper)."""
    n = len(rows[0])
    weights = weights or [1.0] * len(rows)
    free = list(range(n))
    while True:
        A = [[sum(w * r[i] * r[j] for r, w in zip(rows, weights)) for j in free] for i in free]
        b = [sum(w * r[i] * t for r, t, w in zip(rows, targets, weights)) for i in free]
        x = solve(A, b)
        negative = [free[k] for k, v in enumerate(x) if v < 0]
        if not negative:
            out = [0.0] * n
            for k, i in enumerate(free):
                out[i] = x[k]
            return out
        free = [i for i in free if i not in negative]


def solve(A, b):
    """Gaussian elimination with partial pivoting."""
    n = len(b)
    M = [row[:] + [b[i]] for i, row in enumerate(A)]
    for c in range(n):
        p = max(range(c, n), key=lambda r: abs(M[r][c]))
        if abs(M[p][c]) < 1e-300:
            raise ValueError("singular system: a feature does not vary over the calibration set")
        M[c], M[p] = M[p], M[c]
        for r in range(c + 1, n):
            f = M[r][c] / M[c][c]
            for k in range(c, n + 1):
                M[r][k] -= f * M[c][k]
    x = [0.0] * n
    for r in range(n - 1, -1, -1):
        x[r] = (M[r][n] - sum(M[r][k] * x[k] for k in range(r + 1, n))) / M[r][r]
    return x


def median(values):
    v = sorted(values)
    m = len(v) // 2
    return v[m] if len(v) % 2 else 0.5 * (v[m - 1] + v[m])
