#!/usr/bin/python3
"""Stability at the extremes: a matrix of runs that must finish within bounds or stop with a named reason.

Each case is a base scene plus `--set` overrides. A case PASSES when disph-run either
  * finishes (exit 0) with every snapshot finite and the case's bounds met (e.g. max Mach for a fluid
    that should stay at rest, no particle through a wall, energy drift), or
  * stops for a named numerical reason (exit 3, run.json stop_reason) and its last snapshot is finite —
    a clear, reproducible stop is an acceptable answer at an extreme;
and FAILS on anything else: NaN/Inf in a snapshot, a crash (any other exit status), a run that does
not end within its time limit (a hang), or bounds violated by a run that claims success.

    /usr/bin/python3 bench/stability.py --disph-run build/disph-run [--cheap] [--only ID ...] [--out DIR]
                                        [--report docs/stability.md]

`--cheap` runs the subset CTest runs (each case a few seconds); the full matrix adds the long and
fine-resolution cases. Exit status 1 when any case fails.
"""

import argparse
import csv
import glob
import json
import math
import os
import platform
import subprocess
import sys
import time

import h5py
import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
EXAMPLES = os.path.join(ROOT, "schemas", "examples")

# The iron box of the uniform-pressure experiment at 10 x 10 particles (100 m spacing), 0.3 s.
IRON = ("uniform-pressure-2d.json", ["/regions/0/spacing=100", "/stop/time=0.3", "/output/interval=0.1"])
# The periodic ideal-gas box with a standing wave (bench/stability-scenes/gas-wave-2d.json).
GAS = ("../../bench/stability-scenes/gas-wave-2d.json", [])
# A periodic gas tube with a pressure jump (bench/stability-scenes/pressure-jump-2d.json).
JUMP = ("../../bench/stability-scenes/pressure-jump-2d.json", [])
# The pressure-equilibrium square (SM13) for 0.5 time units.
SQUARE = ("square-2d.json", ["/stop/time=0.5"])


class Case:
    def __init__(self, cid, axis, value, base, sets, checks, cheap=True, timeout=120, note="", finish=False):
        self.id, self.axis, self.value = cid, axis, value
        self.base, self.sets = base, list(base[1]) + list(sets)
        self.checks, self.cheap, self.timeout, self.note = checks, cheap, timeout, note
        self.finish = finish  # a named stop fails too: the case is stable by construction


# Bounds (asserted). A fluid at rest between walls must stay at rest; a fluid between walls must not
# cross them; a closed periodic box conserves momentum to round-off and energy to the integrator
# (KDK with the temperature predicted: the error converges at about third order in Δt, measured
# 1.9e-2, 2.4e-3, 3.3e-4 of E_kin over 10 time units at CFL 0.25, 0.125, 0.0625 on the gas wave).
AT_REST = {"max_mach": 1e-3, "penetration": 0.0}
IN_WALLS = {"penetration": 0.0}
CLOSED = {"momentum": 1e-12, "energy": 1e-3}
# Conduction between adiabatic walls conserves the energy up to the integrator: 1 % admits what the stable
# runs show (0.14 % for the temperature wave with Wendland C2, 0.23 % for the temperature step with C4 and C6),
# not an unstable diffusion step (> 100 %).
DIFFUSING = {"penetration": 0.0, "energy": 1e-2}


def cases():
    out = []
    # Pressure along the liquid-iron range (temperatures above the melting curve, below boiling at 1 bar).
    for P, T in ((1e5, 2000), (1e9, 2500), (4e10, 3500), (1.36e11, 4000), (3.6e11, 6000)):
        for scheme in ("disph-smoothed", "ssph"):
            out.append(Case("pressure-%g-%s" % (P, scheme), "pressure [Pa]", "%g (T = %g K), %s" % (P, T, scheme),
                            IRON, ["/regions/0/pressure=%g" % P, "/regions/0/temperature=%g" % T,
                                   "/numerics/scheme=" + scheme], AT_REST))
    # Temperature at 40 GPa (300 K is far below the melting curve: the liquid model is extrapolated).
    for T in (300, 1000, 6000):
        out.append(Case("temperature-%g" % T, "temperature [K]", "%g at 40 GPa" % T, IRON,
                        ["/regions/0/temperature=%g" % T], AT_REST))
    # Resolution: 4 x 4 particles (fewer than the kernel support) up to 100 x 100.
    for dx, cheap in ((250, True), (10, False)):
        out.append(Case("resolution-%g" % dx, "resolution", "Δx = %g m" % dx, IRON, ["/regions/0/spacing=%g" % dx],
                        IN_WALLS, cheap=cheap, timeout=900))
    # CFL factor, on a box whose fluid moves: a standing velocity wave between the walls.
    wave = ["/regions/0/velocity=[0, \"100*sin(_pi*y/1000)\"]", "/physics/isothermal=false"]
    for cfl in (0.05, 0.25, 0.5, 1.0):
        out.append(Case("cfl-%g" % cfl, "CFL factor", "%g" % cfl, IRON, wave + ["/numerics/cfl=%g" % cfl],
                        IN_WALLS))
    # Particles pushed against a wall at 5 % of the sound speed.
    out.append(Case("pushed-against-wall", "wall impact", "v = −290 m/s towards the bottom wall", IRON,
                    ["/regions/0/velocity=[0, -290]", "/physics/isothermal=false"], IN_WALLS))
    # Long run: energy drift of a periodic gas box with a standing wave (no walls: kinetic + thermal
    # energy is conserved up to the integrator). The wave steepens into shocks within a few periods, so
    # the long runs keep the artificial viscosity on (its heating is in the energy budget); without it
    # the continuity schemes reach a negative density and SSPH gains 13 % energy over 1e5 steps.
    for steps, cheap in ((2000, True), (100000, False)):
        for scheme in ("ssph", "disph-raw", "disph-smoothed"):
            out.append(Case("long-%d-%s" % (steps, scheme), "long run", "%d steps, %s" % (steps, scheme), GAS,
                            ["/stop/time=1e9", "/stop/steps=%d" % steps, "/numerics/scheme=" + scheme,
                             "/physics/artificial_viscosity/enabled=true"], CLOSED, cheap=cheap, timeout=1800))
    # Density ratio: the pressure-equilibrium square (equal-mass particles, the inner spacing shrinks
    # by sqrt(ratio) so that both lattices fill their regions exactly).
    for ratio, spacing, cheap in ((9, 0.03125 / 3, True), (16, 0.03125 / 4, False)):
        for scheme in ("disph-smoothed", "disph-raw", "ssph"):
            out.append(Case("density-ratio-%d-%s" % (ratio, scheme), "density ratio",
                            "%d (square, p = 2.5), %s" % (ratio, scheme), SQUARE,
                            ["/regions/1/temperature=%.17g" % (3.75 / ratio), "/regions/1/spacing=%.17g" % spacing,
                             "/numerics/scheme=" + scheme], CLOSED, cheap=cheap, timeout=600))
    # Viscosity from 0 to 1e21 Pa s on a decaying shear flow between no-slip walls, at a mantle-like
    # 1e-9 m/s (3 cm/yr: a faster shear of a 1e21 Pa s fluid heats it by thousands of K/s, which is
    # physics, not instability). Explicit: a budget of 2000 steps (the outcome says how far it got), and
    # once without a budget, where the projected step count stops the run; with the variable inertia
    # method (ξ = η / 1e9 Pa s) the full 0.3 s.
    shear = ["/regions/0/velocity=[\"1e-9*sin(_pi*y/1000)\", 0]", "/physics/isothermal=false",
             "/physics/viscosity=true"]
    for eta in (0, 1e11, 1e15, 1e19, 1e21):
        visc = shear + ["/materials/0/viscosity=%g" % eta]
        out.append(Case("viscosity-%g-explicit" % eta, "viscosity [Pa s]", "%g, explicit, ≤ 2000 steps" % eta, IRON,
                        visc + ["/stop/steps=2000"], IN_WALLS))
        if eta >= 1e11:
            out.append(Case("viscosity-%g-vim" % eta, "viscosity [Pa s]", "%g, variable inertia ξ = %g" % (eta, eta / 1e9),
                            IRON, visc + ["/numerics/inertia_factor=%g" % (eta / 1e9)], IN_WALLS))
    out.append(Case("viscosity-1e21-explicit-unbounded", "viscosity [Pa s]", "1e21, explicit, no step budget", IRON,
                    shear + ["/materials/0/viscosity=1e21"], IN_WALLS))
    # Conductivity from 0 to 1e13 W/(m K): a temperature wave between adiabatic walls.
    for k in (0, 1e3, 1e13):
        out.append(Case("conductivity-%g" % k, "conductivity [W/(m K)]", "%g" % k, IRON,
                        ["/regions/0/temperature=3500 + 500*cos(_pi*y/1000)", "/physics/isothermal=false",
                         "/physics/conduction=true", "/materials/0/conductivity=%g" % k], IN_WALLS))
    # Kernel-aware diffusion steps (docs/physics.md, "Time integration"): the stiffer Wendland C4 and C6 at
    # h_factor 1.6 with the default step factors, on the shear flow above and on a temperature step (it
    # excites the stiffest modes) in a 20 x 20 box (fewer particles see the adiabatic walls, whose zero
    # conductivity softens the operator). With the step of C2 their explicit diffusion is unstable
    # (λ_max Δt = 1.09 and 1.35 > 1): all four stop at eos-range or gain > 100 % energy, so they must finish.
    for kernel in ("wendland-c4", "wendland-c6"):
        k16 = ["/numerics/kernel=" + kernel, "/numerics/h_factor=1.6"]
        out.append(Case("kernel-%s-viscosity" % kernel, "kernel (diffusion step)", "%s, h = 1.6 Δx, η = 1e11" % kernel,
                        IRON, shear + ["/materials/0/viscosity=1e11"] + k16, AT_REST, finish=True))
        out.append(Case("kernel-%s-conduction" % kernel, "kernel (diffusion step)", "%s, h = 1.6 Δx, k = 1e13" % kernel,
                        IRON, ["/regions/0/spacing=50", "/regions/0/temperature=y < 500 ? 3000 : 4000",
                               "/physics/isothermal=false", "/physics/conduction=true",
                               "/materials/0/conductivity=1e13"] + k16, DIFFUSING, finish=True))
    # A pressure jump of up to six orders of magnitude at uniform density (blast waves).
    for ratio in (1e2, 1e4, 1e6):
        for scheme in ("disph-smoothed", "disph-raw", "disph-iterative", "ssph"):
            out.append(Case("pressure-jump-%g-%s" % (ratio, scheme), "pressure jump", "%g, %s" % (ratio, scheme), JUMP,
                            ["/regions/0/pressure=x > 0.25 && x < 0.75 ? 1 : %g" % (1 / ratio),
                             "/regions/0/temperature=x > 0.25 && x < 0.75 ? 1.5 : %g" % (1.5 / ratio),
                             "/numerics/scheme=" + scheme], CLOSED, cheap=ratio == 1e6, timeout=600))
    return out


def read_diagnostics(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    cols = rows[0].keys() if rows else []
    return {k: np.array([float(r[k]) if r[k] not in ("", None) else math.nan for r in rows]) for k in cols
            if k != "limiter"}


def snapshot_finite(path):
    with h5py.File(path, "r") as f:
        for name, ds in f["PartType0"].items():
            a = ds[()]
            if a.dtype.kind == "f" and not np.all(np.isfinite(a)):
                return False, name
    return True, ""


def inside_domain(path):
    """Smallest distance of a fluid particle from a face of the domain [m]."""
    with h5py.File(path, "r") as f:
        d = int(f["Header"].attrs["Dimension"][0])
        lo, hi = f["Header"].attrs["BoxLow"][:d], f["Header"].attrs["BoxHigh"][:d]
        x = f["PartType0/Coordinates"][:, :d]
    return float(np.min(np.minimum(x - lo, hi - x)))  # negative: a particle is outside the domain


def run_case(c, exe, outroot):
    out = os.path.join(outroot, c.id)
    if os.path.isdir(out):
        for f in glob.glob(os.path.join(out, "*")):
            os.remove(f)
    cmd = [exe, os.path.join(EXAMPLES, c.base[0]), "--out", out, "--quiet", "--threads", "1"]
    for s in c.sets:
        cmd += ["--set", s]
    t0 = time.time()
    try:
        proc = subprocess.run(cmd, capture_output=True, text=True, timeout=c.timeout)
        code, err = proc.returncode, proc.stderr.strip().splitlines()
    except subprocess.TimeoutExpired:
        return {"verdict": "FAIL", "outcome": "no end within %d s (hang)" % c.timeout, "wall": time.time() - t0}
    res = {"wall": time.time() - t0, "exit": code}
    runinfo = {}
    if os.path.exists(os.path.join(out, "run.json")):
        with open(os.path.join(out, "run.json")) as f:
            runinfo = json.load(f)
    reason = runinfo.get("stop_reason", "")
    res["steps"] = runinfo.get("steps", "")
    snaps = sorted(glob.glob(os.path.join(out, "snapshot_*.hdf5")))
    if code == 2:
        return dict(res, verdict="PASS", outcome="refused as bad input: " + (err[-1] if err else ""))
    if code not in (0, 3):
        return dict(res, verdict="FAIL", outcome="exit %d: %s" % (code, err[-1] if err else ""))
    if not snaps:
        return dict(res, verdict="FAIL" if code == 0 or c.finish else "PASS",
                    outcome=("stopped at the initial state: %s" % reason) if code == 3 else "no snapshot")
    for s in snaps:
        ok, field = snapshot_finite(s)
        if not ok:
            return dict(res, verdict="FAIL", outcome="non-finite %s in %s" % (field, os.path.basename(s)))
    if code == 3:
        msg = runinfo.get("message", "")
        return dict(res, verdict="FAIL" if c.finish else "PASS", outcome="stopped: %s (%s); last snapshot %s finite" % (
            reason, msg[:90], os.path.basename(snaps[-1])))
    diag = read_diagnostics(os.path.join(out, "diagnostics.csv"))
    m = measures(diag, snaps)
    failures = ["%s %.3g > %g" % (MEASURE_NAMES[k], m[k], bound) for k, bound in c.checks.items() if not m[k] <= bound]
    shown = ", ".join("%s %.2g" % (MEASURE_NAMES[k], m[k]) for k in MEASURE_NAMES if math.isfinite(m[k]))
    outcome = "finished (%s); %s" % (reason, shown)
    return dict(res, verdict="FAIL" if failures else "PASS",
                outcome=outcome + ("; bound exceeded: " + "; ".join(failures) if failures else ""))


MEASURE_NAMES = {"max_mach": "max Mach", "energy": "|ΔE|/E", "energy_per_ekin": "|ΔE|/max E_kin",
                 "momentum": "|Δp|/(M c_s)", "penetration": "deepest wall penetration [m]"}


def measures(diag, snaps):
    """What every finished run is measured by: Mach number, energy and momentum drift, wall penetration."""
    e = diag["total"]  # kinetic + thermal + potential
    ekin = float(np.nanmax(diag["kinetic"]))
    de = float(np.nanmax(np.abs(e - e[0])))
    with h5py.File(snaps[0], "r") as f:
        mass = float(f["PartType0/Masses"][()].sum())
        cs = float(np.median(f["PartType0/SoundSpeed"][()]))
    mom = np.stack([diag[k] for k in ("momentum_x", "momentum_y", "momentum_z")], axis=1)
    return {"max_mach": float(np.nanmax(diag["max_mach"])), "energy": de / abs(e[0]),
            "energy_per_ekin": de / ekin if ekin > 0 else math.nan,
            "momentum": float(np.nanmax(np.abs(mom - mom[0]))) / (mass * cs),
            "penetration": max(0.0, -min(inside_domain(s) for s in snaps))}


def write_report(rows, path, args):
    L = ["# Stability at the extremes", "",
         "Generated by `bench/stability.py`; do not edit by hand. Reproduce the full matrix with", "",
         "    /usr/bin/python3 bench/stability.py --disph-run build/disph-run --report docs/stability.md", "",
         "(`--cheap` runs the subset that CTest runs as `stability.cheap`.) Machine: %s, %d cores, %s." % (
             platform.machine(), os.cpu_count(), time.strftime("%Y-%m-%d")), "",
         "A case passes when the run finishes with finite snapshots and within its bounds, or stops with a "
         "named reason and a finite last snapshot; it fails on NaN/Inf output, a crash, a hang (no end within "
         "its time limit) or bounds violated by a run that claims success.", "",
         "| axis | value | verdict | outcome | steps | wall time [s] | spec overrides |", "|---|---|---|---|---|---|---|"]
    for c, r in rows:
        L.append("| %s | %s | %s | %s | %s | %.1f | `%s` on `%s` |" % (
            c.axis, c.value, r["verdict"], r["outcome"].replace("|", "\\|"), r.get("steps", ""), r["wall"],
            " ".join(c.sets[len(c.base[1]):]), c.base[0]))
    with open(path, "w") as f:
        f.write("\n".join(L) + "\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--disph-run", default=os.path.join(ROOT, "build", "disph-run"))
    ap.add_argument("--out", default=os.path.join(ROOT, "runs", "stability"))
    ap.add_argument("--cheap", action="store_true")
    ap.add_argument("--only", nargs="+")
    ap.add_argument("--report")
    args = ap.parse_args()
    selected = [c for c in cases() if (not args.cheap or c.cheap) and (not args.only or c.id in args.only)]
    rows = []
    for c in selected:
        r = run_case(c, args.disph_run, args.out)
        rows.append((c, r))
        print("%-28s %s  %-4s %s" % (c.id, "%6.1f s" % r["wall"], r["verdict"], r["outcome"]), flush=True)
    if args.report:
        write_report(rows, args.report, args)
    failed = [c.id for c, r in rows if r["verdict"] != "PASS"]
    print("%d cases, %d failed%s" % (len(rows), len(failed), (": " + " ".join(failed)) if failed else ""))
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
