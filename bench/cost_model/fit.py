#!/usr/bin/python3
"""Fits the cost model of `disph-run --estimate` to a calibration set of short one-thread runs and writes
engine/data/cost-model.json (compiled into the engine) and docs/cost-model-calibration.csv.

Cost per fluid particle-step (CPU seconds, one thread), with n = neighbour-list pairs per fluid particle,
one set of coefficients per dimension D:
    c = c_s / N_fluid + c_p + n (c_n + c_T [viscosity or conduction] + c_eta [viscosity] + c_k [conduction]
                 + c_AV [AV] + c_h [adaptive h] + c_1 [disph-iterative] + c_C [gradient correction] + c_D [density diffusion]
                 + c_sigma [full viscous stress] + c_w N_wall / N_fluid + c_r f_rebuild)
measured per scene as (CPU(S steps) - CPU(1 step)) / (N_fluid (S - 1)), so set-up and snapshots cancel.
f_rebuild, the neighbour-list builds per step, is 0 in the scenes at rest and 1 in uniformly translating
periodic boxes; the estimate's central value is at rest, its upper bound rebuilds every step.
Set-up and snapshots: CPU = s_0 + N (s_1 + s_snap n_snapshots) over the 1-step runs and runs with ten
extra snapshots. N = fluid + wall particles. Peak memory is memory.py's (kept as it is). The features
of each scene are those `disph-run --estimate` reports, so the fit and the prediction see the same thing.

    /usr/bin/python3 bench/cost_model/fit.py [--disph-run build/disph-run] [--repeat 3]

Then rebuild disph-run (the JSON is embedded at configure time) and run bench/cost_model/check.py.
"""

import argparse
import csv
import json
import os
import platform
import sys
import time

from measure import DEFAULT_EXE, ROOT, best_of, estimate, least_squares, measure, median

UP2, UP3 = "uniform-pressure-2d.json", "uniform-pressure-3d.json"
# The passes the spec-dependent defaults add (gradient correction, shifting, density diffusion) are off unless a
# scene adds them.
BASE = ["/physics/isothermal=false", "/output/interval=0", "/stop/time=1e9", "/numerics/gradient_correction=false",
        "/numerics/shifting=false", "/numerics/density_diffusion=0"]
VISC = ["/physics/viscosity=true", "/materials/0/viscosity=1e3"]
COND = ["/physics/conduction=true", "/materials/0/conductivity=1e3"]
DRAFT = ["/numerics/resolution_factor=2"]
ADAPTIVE = ["/numerics/smoothing_length=adaptive"]
CORRECTED = ["/numerics/gradient_correction=true"]
SHIFTED = ["/numerics/shifting=true"]
DIFFUSED = ["/numerics/density_diffusion=0.1"]
FULL_STRESS = VISC + ["/physics/viscous_stress=full"]
FINE = ["/numerics/resolution_factor=0.5"]
CALIBRATION = [
    ("2-D", UP2, []),
    ("2-D SSPH", UP2, ["/numerics/scheme=ssph"]),
    ("2-D disph-raw", UP2, ["/numerics/scheme=disph-raw"]),
    ("2-D disph-iterative", UP2, ["/numerics/scheme=disph-iterative"]),
    ("2-D AV off", UP2, ["/physics/artificial_viscosity/enabled=false"]),
    ("2-D viscosity", UP2, VISC),
    ("2-D conduction", UP2, COND),
    ("2-D viscosity + conduction", UP2, VISC + COND),
    ("2-D h = 1.0 dx", UP2, ["/numerics/h_factor=1.0"]),
    ("2-D h = 1.7 dx", UP2, ["/numerics/h_factor=1.7"]),
    ("2-D cubic spline", UP2, ["/numerics/kernel=cubic-spline"]),
    ("2-D Wendland C4", UP2, ["/numerics/kernel=wendland-c4"]),
    ("2-D periodic, no walls", UP2, ['/boundaries/y="periodic"']),
    ("2-D adaptive h", UP2, ADAPTIVE),
    ("2-D fine, adaptive h, no walls", UP2, ADAPTIVE + FINE + ['/boundaries/y="periodic"']),
    ("2-D coarse", UP2, DRAFT),
    ("2-D fine", UP2, FINE),
    ("2-D fine, viscosity", UP2, FINE + VISC),
    ("3-D coarse", UP3, DRAFT),
    ("3-D", UP3, []),
    ("3-D coarse, viscosity", UP3, DRAFT + VISC),
    ("3-D coarse, conduction", UP3, DRAFT + COND),
    ("3-D coarse, disph-iterative", UP3, DRAFT + ["/numerics/scheme=disph-iterative"]),
    ("3-D coarse, h = 1.0 dx", UP3, DRAFT + ["/numerics/h_factor=1.0"]),
    ("3-D coarse, AV off", UP3, DRAFT + ["/physics/artificial_viscosity/enabled=false"]),
    ("3-D coarse, SSPH", UP3, DRAFT + ["/numerics/scheme=ssph"]),
    ("3-D coarse, adaptive h", UP3, DRAFT + ADAPTIVE),
    ("3-D, adaptive h", UP3, ADAPTIVE),
    ("3-D coarse, viscosity + conduction", UP3, DRAFT + VISC + COND),
    ("3-D coarse, h = 1.6 dx", UP3, DRAFT + ["/numerics/h_factor=1.6"]),
    ("3-D coarse, periodic, no walls", UP3, DRAFT + ['/boundaries/z="periodic"']),
    ("2-D gradient correction", UP2, CORRECTED),
    ("2-D shifting", UP2, SHIFTED),
    ("2-D gradient correction + shifting", UP2, CORRECTED + SHIFTED),
    ("3-D coarse, shifting", UP3, DRAFT + SHIFTED),
    ("2-D density diffusion", UP2, DIFFUSED),
    ("2-D shifting + density diffusion", UP2, SHIFTED + DIFFUSED),
    ("3-D coarse, density diffusion", UP3, DRAFT + DIFFUSED),
    ("2-D fine, gradient correction", UP2, FINE + CORRECTED),
    ("2-D viscosity, full stress", UP2, FULL_STRESS),
    ("2-D fine, viscosity, full stress", UP2, FINE + FULL_STRESS),
    ("3-D coarse, gradient correction", UP3, DRAFT + CORRECTED),
    ("3-D, gradient correction", UP3, CORRECTED),
    ("3-D coarse, viscosity, full stress", UP3, DRAFT + FULL_STRESS),
    ("3-D, viscosity, full stress", UP3, FULL_STRESS),
]
# Uniform translation of a fully periodic box: nothing changes but the positions, and at 20 km/s every particle
# moves several skins (0.1 h) per step, so the neighbour list is rebuilt every step (rebuild_fraction 1).
MOVING_2D = ['/boundaries/y="periodic"', "/regions/0/velocity=[2e4, 0]"]
MOVING_3D = ['/boundaries/z="periodic"', "/regions/0/velocity=[2e4, 0, 0]"]
REBUILT_EVERY_STEP = [
    ("2-D moving, periodic", UP2, MOVING_2D),
    ("2-D fine, moving, periodic", UP2, FINE + MOVING_2D),
    ("3-D coarse, moving, periodic", UP3, DRAFT + MOVING_3D),
    ("3-D, moving, periodic", UP3, MOVING_3D),
]
SNAPSHOT_SCENES = ["2-D", "2-D fine", "3-D"]
EXTRA_SNAPSHOTS = 10
TARGET_PARTICLE_STEPS = {2: 1.6e6, 3: 3e5}  # about a CPU second per scene

COST_TERMS = [
    ("per_step", lambda f: 1.0 / f["fluid"]),
    ("per_particle", lambda f: 1.0),
    ("per_neighbor", lambda f: f["neighbors"]),
    ("per_neighbor_transport", lambda f: f["neighbors"] * (f["viscosity"] or f["conduction"])),
    ("per_neighbor_viscosity", lambda f: f["neighbors"] * f["viscosity"]),
    ("per_neighbor_conduction", lambda f: f["neighbors"] * f["conduction"]),
    ("per_neighbor_artificial_viscosity", lambda f: f["neighbors"] * f["artificial_viscosity"]),
    ("per_neighbor_adaptive_h", lambda f: f["neighbors"] * f["adaptive_h"]),
    ("per_neighbor_iterative", lambda f: f["neighbors"] * f["iterative"]),
    ("per_neighbor_gradient_correction", lambda f: f["neighbors"] * f["gradient_correction"]),
    ("per_neighbor_shifting", lambda f: f["neighbors"] * f["shifting"]),
    ("per_neighbor_density_diffusion", lambda f: f["neighbors"] * f["density_diffusion"]),
    ("per_neighbor_full_stress", lambda f: f["neighbors"] * f["full_stress"]),
    ("per_neighbor_wall", lambda f: f["neighbors"] * f["wall_ratio"]),
    ("per_neighbor_rebuild", lambda f: f["neighbors"] * f["rebuild_fraction"]),
]


def cpu_model():
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--disph-run", default=DEFAULT_EXE)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--model", default=os.path.join(ROOT, "engine", "data", "cost-model.json"))
    ap.add_argument("--csv", default=os.path.join(ROOT, "docs", "cost-model-calibration.csv"))
    args = ap.parse_args()
    exe = args.disph_run

    scenes = []
    runs = [(c, 0.0) for c in CALIBRATION] + [(c, 1.0) for c in REBUILT_EVERY_STEP]
    for (name, spec, sets), rebuild_fraction in runs:
        sets = BASE + sets
        est = estimate(exe, spec, sets)
        est["features"]["rebuild_fraction"] = rebuild_fraction
        n_fluid, n_all = est["particles"]["fluid"], est["particles"]["fluid"] + est["particles"]["wall"]
        steps = max(20, int(TARGET_PARTICLE_STEPS[est["features"]["dimension"]] / n_fluid))
        one = best_of(args.repeat, lambda: measure(exe, spec, sets + ["/stop/steps=1"]))
        many = best_of(args.repeat, lambda: measure(exe, spec, sets + ["/stop/steps=%d" % steps]))
        cost = (many["cpu"] - one["cpu"]) / (n_fluid * (steps - 1))
        scene = {"name": name, "spec": spec, "sets": sets, "features": est["features"], "n_fluid": n_fluid,
                 "n_all": n_all, "steps": steps, "cost": cost, "cpu_one_step": one["cpu"], "rss": many["rss"],
                 "dt": est["dt"]}
        scenes.append(scene)
        print("%-30s N = %6d  n = %5.1f  S = %4d  %.3f us/particle-step  RSS %.1f MB" % (
            name, n_fluid, est["features"]["neighbors"], steps, 1e6 * cost, many["rss"] / 1e6), flush=True)

    # Cost per particle-step, per dimension: least squares on the relative error.
    cost_seconds = {}
    for dim in (2, 3):
        sub = [s for s in scenes if s["features"]["dimension"] == dim]
        rows = [[term(s["features"]) for _, term in COST_TERMS] for s in sub]
        coeffs = least_squares(rows, [s["cost"] for s in sub], [1.0 / s["cost"] ** 2 for s in sub])
        for s, row in zip(sub, rows):
            s["cost_fit"] = sum(c * x for c, x in zip(coeffs, row))
        cost_seconds[str(dim)] = {name: float("%.4g" % c) for (name, _), c in zip(COST_TERMS, coeffs)}
    rel = [abs(s["cost_fit"] / s["cost"] - 1.0) for s in scenes]

    # Set-up and snapshots: the 1-step runs (2 snapshots) and runs with EXTRA_SNAPSHOTS more.
    setup_rows, setup_targets = [], []
    for s in scenes:
        setup_rows.append([1.0, s["n_all"], 2.0 * s["n_all"]])
        setup_targets.append(s["cpu_one_step"] - s["cost_fit"] * s["n_fluid"])
    for s in (s for s in scenes if s["name"] in SNAPSHOT_SCENES):
        t_end = s["steps"] * s["dt"]
        sets = [x for x in s["sets"] if not x.startswith("/stop/time")] + [
            "/stop/time=%r" % t_end, "/output/interval=%r" % (t_end / EXTRA_SNAPSHOTS)]
        est = estimate(exe, s["spec"], sets)
        run = best_of(args.repeat, lambda: measure(exe, s["spec"], sets))
        snapshots = len(run["run"]["snapshots"])
        setup_rows.append([1.0, s["n_all"], snapshots * s["n_all"]])
        setup_targets.append(run["cpu"] - s["cost_fit"] * s["n_fluid"] * run["run"]["steps"])
        print("%-30s %d snapshots, %d steps (estimate %d)" % (s["name"], snapshots, run["run"]["steps"], est["steps"]))
    s0, s1, s_snap = least_squares(setup_rows, setup_targets)

    with open(args.model) as f:   # memory.py fits the memory part over a wider range of h/dx
        previous = json.load(f)

    stamp = time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime())
    model = {
        "version": "fit " + stamp,
        "provenance": {
            "command": "/usr/bin/python3 bench/cost_model/fit.py --repeat %d" % args.repeat,
            "machine": "%s, %s, %d cores (one thread used; load average %.1f at the end)" % (
                cpu_model(), platform.machine(), os.cpu_count(), os.getloadavg()[0]),
            "calibration_scenes": len(scenes),
            "cost_relative_error": {"median": round(median(rel), 4), "max": round(max(rel), 4)},
            "thread_scaling": "assumed ideal (parallel_efficiency 1): not measured on this shared machine",
            "memory": previous["provenance"]["memory"],
        },
        "cost_seconds": cost_seconds,
        "setup_seconds": {"base": float("%.4g" % s0), "per_particle": float("%.4g" % s1),
                          "per_particle_snapshot": float("%.4g" % s_snap)},
        "memory_bytes": previous["memory_bytes"],
        "parallel_efficiency": 1.0,
    }
    with open(args.model, "w") as f:
        json.dump(model, f, indent=2)
        f.write("\n")
    with open(args.csv, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["scene", "spec", "overrides", "fluid", "all", "neighbors", "rebuilds_per_step", "steps",
                    "cost_measured_us", "cost_fitted_us", "rss_bytes"])
        for s in scenes:
            w.writerow([s["name"], s["spec"], " ".join(s["sets"]), s["n_fluid"], s["n_all"],
                        "%.2f" % s["features"]["neighbors"], s["features"]["rebuild_fraction"], s["steps"],
                        "%.4f" % (1e6 * s["cost"]), "%.4f" % (1e6 * s["cost_fit"]), s["rss"]])
    print(json.dumps(model, indent=2))
    print("cost per particle-step: relative error median %.1f %%, max %.1f %% over %d scenes" % (
        100 * median(rel), 100 * max(rel), len(scenes)), file=sys.stderr)


if __name__ == "__main__":
    main()
