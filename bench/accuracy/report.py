#!/usr/bin/python3
"""Writes docs/accuracy.md and docs/accuracy-<case>.png from docs/accuracy.csv (bench/accuracy/sweep.py).

Per case: error against CPU seconds (log-log), every run coloured by its series, the Pareto front
drawn; a table of the front; the convergence order of every configuration (least-squares slope of
log error against log dx over the levels it finished); the stop reasons of the runs that did not
finish; and the notes of bench/accuracy/notes.md for that case. Then the presets of
bench/accuracy/presets.json evaluated on every case (the runs with the preset's numerics), and the
headline: draft against fine on the viscous RTI growth rate.

    /usr/bin/python3 bench/accuracy/report.py [--csv docs/accuracy.csv] [--docs docs]
"""

import argparse
import csv
import json
import math
import os
import subprocess
import sys
import time

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
import uniform_pressure  # noqa: E402  (machine_info)

ROOT = os.path.dirname(os.path.dirname(HERE))
SERIES_COLOUR = {"scheme": "tab:blue", "kernel": "tab:green", "h_factor": "tab:orange", "cfl": "tab:purple"}
SCHEME_LABEL = {"ssph": "SSPH", "disph-iterative": "①", "disph-smoothed": "③", "disph-raw": "④"}
MARKERS = "osD^v<>p*h"
CASE_ORDER = ["uniform-pressure", "pressure-square", "hydrostatic", "poiseuille", "slab", "viscous-rti", "sod"]
NOTES_TITLE = "## "


def read_rows(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    for r in rows:
        for k in ("h_factor", "cfl", "factor", "dx", "cpu_s", "wall_s"):
            r[k] = float(r[k])
        for k in ("resolution", "particles", "steps", "particle_steps", "peak_rss_bytes"):
            r[k] = int(float(r[k]))
        r["error"] = float(r["error"]) if r["error"] not in ("", None) else math.nan
        r["ok"] = r["status"] == "ok" and math.isfinite(r["error"])
        r["series"] = r["series"].split()
    return rows


def config(r):
    return (r["scheme"], r["kernel"], r["h_factor"], r["cfl"])


def config_label(c):
    return "%s %s h=%g CFL=%g" % (SCHEME_LABEL.get(c[0], c[0]), c[1], c[2], c[3])


def g3(x):
    return "—" if x is None or not math.isfinite(x) else "%.3g" % x


def lines_of(rows):
    """{config: rows by level, coarse first} and the series each config is plotted under (its first
    series in the order scheme, kernel, h_factor, cfl, so that a baseline point is drawn once)."""
    by = {}
    for r in rows:
        by.setdefault(config(r), []).append(r)
    out = {}
    for c, rs in by.items():
        series = [s for s in SERIES_COLOUR if any(s in r["series"] for r in rs)]
        if series:
            out[c] = (series[0], sorted(rs, key=lambda r: -r["factor"]))
    return out


def pareto(rows):
    """Runs not beaten by a cheaper (less CPU) run with a smaller error, cheapest first."""
    front, best = [], math.inf
    for r in sorted((r for r in rows if r["ok"] and r["error"] > 0), key=lambda r: (r["cpu_s"], r["error"])):
        if r["error"] < best:
            front.append(r)
            best = r["error"]
    return front


def order(rs):
    """Slope p of log error = p log dx + c over the finished levels (error ~ dx^p), nan below two."""
    ok = [r for r in rs if r["ok"] and r["error"] > 0]
    if len(ok) < 2:
        return math.nan
    return float(np.polyfit(np.log([r["dx"] for r in ok]), np.log([r["error"] for r in ok]), 1)[0])


def plot_case(name, rows, presets, path):
    fig, ax = plt.subplots(figsize=(8, 7.2))
    count = {}
    for c, (series, rs) in sorted(lines_of(rows).items(), key=lambda kv: list(SERIES_COLOUR).index(kv[1][0])):
        ok = [r for r in rs if r["ok"] and r["error"] > 0]
        if not ok:
            continue
        k = count.get(series, 0)
        count[series] = k + 1
        ax.loglog([r["cpu_s"] for r in ok], [r["error"] for r in ok], "-", marker=MARKERS[k % len(MARKERS)], ms=5, lw=0.8,
                  color=SERIES_COLOUR[series], alpha=0.85, label="%s: %s" % (series, config_label(c)))
    front = pareto(rows)
    if front:
        xs = [r["cpu_s"] for r in front]
        ys = [r["error"] for r in front]
        ax.step(xs + [xs[-1] * 1.5], ys + [ys[-1]], where="post", color="k", lw=1.6, alpha=0.6, label="Pareto front")
    for pname, p in presets.items():
        r = preset_run(rows, p)
        if r is not None and r["ok"] and r["error"] > 0:
            ax.plot(r["cpu_s"], r["error"], "*", ms=15, mfc="none", mec="red", mew=1.5)
            ax.annotate(pname, (r["cpu_s"], r["error"]), textcoords="offset points", xytext=(7, 5), fontsize=8, color="red")
    err_name = next((r["error_name"] for r in rows if r["error_name"]), "error")
    ax.set_xlabel("CPU seconds of the run (one thread)")
    ax.set_ylabel(err_name)
    ax.set_title("%s: error against cost (levels coarse → fine along each line; red stars: presets)" % name, fontsize=9)
    ax.grid(True, which="both", alpha=0.25)
    ax.legend(fontsize=6.5, ncol=2, loc="upper center", bbox_to_anchor=(0.5, -0.1))
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def preset_run(rows, p):
    for r in rows:
        if (r["scheme"], r["kernel"], r["h_factor"], r["cfl"], r["factor"]) == (
                p.get("scheme", "disph-smoothed"), p["kernel"], p["h_factor"], p["cfl"], p["resolution_factor"]):
            return r
    return None


def read_notes(path):
    """{case: markdown} from the '## case' sections of notes.md."""
    notes, key = {}, None
    if not os.path.exists(path):
        return notes
    for line in open(path):
        if line.startswith(NOTES_TITLE):
            key = line[len(NOTES_TITLE):].strip()
            notes[key] = []
        elif key:
            notes[key].append(line.rstrip("\n"))
    return {k: "\n".join(v).strip() for k, v in notes.items()}


def lscpu():
    try:
        out = subprocess.run(["lscpu"], stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True).stdout
    except OSError:
        return {}
    return {k.strip(): v.strip() for k, v in (line.split(":", 1) for line in out.splitlines() if ":" in line)}


def case_section(name, rows, presets, notes, docs, A):
    png = "accuracy-%s.png" % name
    plot_case(name, rows, presets, os.path.join(docs, png))
    ok = [r for r in rows if r["ok"]]
    A("## %s" % name)
    A("")
    A("Error: %s. %d runs, %d finished with an error value; %.0f s CPU in all." % (
        next((r["error_name"] for r in rows if r["error_name"]), "—"), len(rows), len(ok), sum(r["cpu_s"] for r in rows)))
    A("")
    A("![%s](%s)" % (name, png))
    A("")
    A("Pareto front (no cheaper run has a smaller error):")
    A("")
    A("| CPU s | wall s | error | configuration | resolution | particles | steps | peak RSS [MB] |")
    A("|---|---|---|---|---|---|---|---|")
    for r in pareto(rows):
        A("| %s | %s | %s | %s | %d | %d | %d | %.0f |" % (g3(r["cpu_s"]), g3(r["wall_s"]), g3(r["error"]),
                                                        config_label(config(r)), r["resolution"], r["particles"],
                                                        r["steps"], r["peak_rss_bytes"] / 1e6))
    A("")
    levels = sorted({(r["factor"], r["resolution"]) for r in rows}, key=lambda x: -x[0])
    A("Errors by level (resolution = particles across %s) and the convergence order p (error ∝ Δx^p, "
      "least squares over the finished levels):" % ("the reference length"))
    A("")
    A("| series | configuration | " + " | ".join("%d" % n for _, n in levels) + " | order p | CPU s (finest) |")
    A("|---|---|" + "---|" * len(levels) + "---|---|")
    for c, (series, rs) in sorted(lines_of(rows).items(), key=lambda kv: (list(SERIES_COLOUR).index(kv[1][0]), kv[0])):
        cells = []
        for f, _ in levels:
            r = next((x for x in rs if x["factor"] == f), None)
            cells.append("—" if r is None else (g3(r["error"]) if r["ok"] else "stop"))
        finest = rs[-1]
        A("| %s | %s | %s | %s | %s |" % (series, config_label(c), " | ".join(cells), g3(order(rs)), g3(finest["cpu_s"])))
    A("")
    stopped = [r for r in rows if not r["ok"]]
    if stopped:
        A("Runs without an error value (stop reason as the run named it):")
        A("")
        for r in stopped:
            A("- %s, resolution %d: `%s`" % (config_label(config(r)), r["resolution"], r["status"][:200]))
        A("")
    if name in notes:
        A(notes[name])
        A("")


def preset_section(rows_by_case, presets, A):
    A("## Presets")
    A("")
    A("Proposed in bench/accuracy/presets.json (the values `/numerics/preset` should set); each is scheme ③ with "
      "the spacing of every region multiplied by the resolution factor (relative to the base level of each case: "
      "the middle column above):")
    A("")
    A("| preset | resolution factor | kernel | h_factor | CFL |")
    A("|---|---|---|---|---|")
    for name, p in presets.items():
        A("| %s | %g | %s | %g | %g |" % (name, p["resolution_factor"], p["kernel"], p["h_factor"], p["cfl"]))
    A("")
    A("Evaluated with the underlying keys set by `--set` (error / CPU s of one thread):")
    A("")
    A("| case | " + " | ".join(presets) + " |")
    A("|---|" + "---|" * len(presets))
    for case, rows in rows_by_case.items():
        cells = []
        for p in presets.values():
            r = preset_run(rows, p)
            cells.append("not run" if r is None else ("%s / %s s" % (g3(r["error"]), g3(r["cpu_s"])) if r["ok"]
                                                      else "stop: %s" % r["status"].split(":")[0]))
        A("| %s | %s |" % (case, " | ".join(cells)))
    A("")
    rti = rows_by_case.get("viscous-rti", [])
    d, f = (preset_run(rti, presets[k]) if k in presets else None for k in ("draft", "fine"))
    if d is not None and f is not None and d["ok"] and f["ok"]:
        A("**Headline (viscous RTI growth rate):** draft %s error for %s CPU s, fine %s error for %s CPU s — "
          "%.0f× the cost for %s the error." % (g3(d["error"]), g3(d["cpu_s"]), g3(f["error"]), g3(f["cpu_s"]),
                                                f["cpu_s"] / d["cpu_s"], "%.2f×" % (f["error"] / d["error"])))
        A("")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--csv", default=os.path.join(ROOT, "docs", "accuracy.csv"))
    ap.add_argument("--docs", default=os.path.join(ROOT, "docs"), help="where accuracy.md and the PNGs go")
    ap.add_argument("--presets", default=os.path.join(HERE, "presets.json"))
    ap.add_argument("--notes", default=os.path.join(HERE, "notes.md"))
    ap.add_argument("--command", default="bench/accuracy/run.sh", help="the command that produced the CSV")
    a = ap.parse_args(argv)
    rows = read_rows(a.csv)
    presets = json.load(open(a.presets))["presets"] if os.path.exists(a.presets) else {}
    notes = read_notes(a.notes)
    os.makedirs(a.docs, exist_ok=True)
    rows_by_case = {}
    for r in sorted(rows, key=lambda r: CASE_ORDER.index(r["case"]) if r["case"] in CASE_ORDER else len(CASE_ORDER)):
        rows_by_case.setdefault(r["case"], []).append(r)
    m, cpu = uniform_pressure.machine_info(), lscpu()
    L = []
    A = L.append
    A("# Speed against accuracy: the measured trade-off")
    A("")
    A("Generated by `bench/accuracy/report.py` from `%s`; do not edit by hand (the notes per case come from "
      "bench/accuracy/notes.md). Regenerate everything (sweep, then this page) with `%s`; the page alone with "
      "`bench/accuracy/run.sh --report-only`." % (os.path.relpath(a.csv, ROOT), a.command))
    A("")
    A("Machine: %s, %s CPUs (%s thread(s) per core), %s; report written %s, load average %s, git %s. The machine "
      "is shared with other builds and runs, so **CPU seconds of the child process** (user + system, from "
      "`os.wait4`) are the cost axis; wall seconds are recorded in the CSV and the front tables as well. Every run "
      "uses one OpenMP thread (`OMP_NUM_THREADS=1`, `--threads 1`), two runs at a time. Peak memory is the run's "
      "largest resident set, taken by GNU `time` (see bench/README.md)." % (
          cpu.get("Model name", m["cpu"]), cpu.get("CPU(s)", m["nproc"]), cpu.get("Thread(s) per core", "?"), m["os"],
          time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()), m["load"], m["git"]))
    A("")
    A("Commands (from the repository root; the second line is what `run.sh` does):")
    A("")
    A("    cmake --build build --target disph-run disph-accuracy-case")
    A("    /usr/bin/python3 bench/accuracy/sweep.py --presets --build build   # docs/accuracy.csv, runs in runs/accuracy/")
    A("    /usr/bin/python3 bench/accuracy/report.py                          # this page and docs/accuracy-<case>.png")
    A("")
    total = sum(r["cpu_s"] for r in rows)
    A("Sweep: %d runs, %.0f CPU s in all (%.1f CPU min), %.0f particle-steps. Series per case, each at three "
      "levels (resolution factor 2, 1, 0.5 of the case's base spacing): scheme (SSPH, ①, ③, ④ at the case's own "
      "kernel and h_factor, CFL 0.25); kernel (cubic spline, Wendland C2, C4 with ③); h_factor (a second, larger "
      "value per kernel); CFL (0.1, 0.25, 0.5 with ③). Particle-steps count fluid particles only." % (
          len(rows), total, total / 60, sum(r["particle_steps"] for r in rows)))
    A("")
    if "overview" in notes:
        A(notes["overview"])
        A("")
    for name, rs in rows_by_case.items():
        case_section(name, rs, presets, notes, a.docs, A)
    if presets:
        preset_section(rows_by_case, presets, A)
    if "presets" in notes:
        A(notes["presets"])
        A("")
    out = os.path.join(a.docs, "accuracy.md")
    with open(out, "w") as f:
        f.write("\n".join(L) + "\n")
    print("wrote %s and %d plots" % (out, len(rows_by_case)))


if __name__ == "__main__":
    main()
