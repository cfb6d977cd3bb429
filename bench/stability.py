#!/usr/bin/python3
"""Stability at the extremes: a matrix of runs that must finish within bounds or stop with a named reason.

Each case is a base scene plus `--set` overrides. A case PASSES when disph-run either
  * finishes (exit 0) with every snapshot finite and the case's bounds met (e.g. max Mach for a fluid
    that should stay at rest, no particle through a wall, energy drift), or
  * stops for a named numerical reason (exit 3, run.json stop_reason) and its last snapshot is finite —
    a clear, reproducible stop is an acceptable answer at an extreme;
and FAILS on anything else: NaN/Inf in a snapshot, a crash (any other exit status), a run that does
not end within its time limit (a hang), bounds violated by a run that claims success, or a `wall-penetration`
stop (the wall guard makes a particle beyond a wall face impossible by construction, so that stop is never an
acceptable answer). A case shown for comparison only (`informative`, e.g. the old numerics next to the
defaults) reports its measures with verdict INFO: it fails only on NaN/Inf, a crash or a hang. The report
lists every set of bounds with its numbers and where they come from (the `Bounds` below, the same
objects the checker uses).

    /usr/bin/python3 bench/stability.py --disph-run build/disph-run [--cheap] [--only ID ...] [--out DIR]
                                        [--report docs/stability.md [--section TITLE]]

`--cheap` runs the subset CTest runs (each case a few seconds); the full matrix adds the long and
fine-resolution cases. `--section TITLE` with `--report` rewrites only the section `## TITLE` of an existing
report (appended if absent) with the cases of this run, e.g. `--only` a group of cases. Exit status 1 when any
case fails.
"""

import argparse
import csv
import fnmatch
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
# An ideal-gas slab with free surfaces on both sides, released into vacuum (bench/stability-scenes/gas-release-2d.json):
# its γ and h_factor (square lattice, h = h_factor Δx), which the front bounds use.
RELEASE = ("../../bench/stability-scenes/gas-release-2d.json", [])
with open(os.path.join(EXAMPLES, RELEASE[0])) as _f:
    _release = json.load(_f)
RELEASE_GAMMA, RELEASE_H_FACTOR = _release["materials"][0]["eos"]["gamma"], _release["numerics"]["h_factor"]
# The iron box with its lid removed: the upper wall becomes a free surface, with the 1-bar floor (docs/physics.md).
TAIT = "/materials/0/eos={\"type\": \"tait\", \"rho0\": 7000, \"c0\": 4000, \"c_V\": 800}"
# Closed boxes of slow viscous flow, walls on both axes (four corners), bench/stability-scenes/: a Rayleigh-Taylor
# diapir (variable inertia, no-slip top and bottom, free-slip sides), a lid-driven cavity at Re 10 (no-slip), two
# liquids sloshing (an internal seiche, free-slip) and a liquid sloshing under a free surface (free-slip).
DIAPIR = ("../../bench/stability-scenes/viscous-diapir-box-2d.json", [])
CAVITY = ("../../bench/stability-scenes/lid-cavity-2d.json", [])
SEICHE = ("../../bench/stability-scenes/seiche-box-2d.json", [])
SLOSH = ("../../bench/stability-scenes/slosh-free-surface-2d.json", [])


def old_numerics(base):
    """The numerics before the wall guard's clearance, particle shifting, the gradient correction, the density
    diffusion and the hexagonal default: the overrides that restore them on a base scene (every region on the
    cubic lattice)."""
    with open(os.path.join(EXAMPLES, base[0])) as f:
        n = len(json.load(f)["regions"])
    return ["/numerics/shifting=false", "/numerics/gradient_correction=false", "/numerics/wall_clearance=0",
            "/numerics/density_diffusion=0"] + \
        ["/regions/%d/lattice=\"cubic\"" % i for i in range(n)]


LID_OFF = ["/boundaries/y/upper={\"type\": \"free-surface\"}", "/numerics/pressure_floor=1e5", "/physics/isothermal=false"]


class Bounds:
    """What a finished run of a case is checked against: measure -> upper limit, or (lower, upper) with None
    for no limit; `why` says where the numbers come from. The report prints both."""

    def __init__(self, name, limits, why):
        self.name, self.limits, self.why = name, limits, why

    def range(self, k):
        v = self.limits[k]
        return v if isinstance(v, tuple) else (None, v)

    def violations(self, m):
        out = []
        for k in self.limits:
            lo, hi = self.range(k)
            if hi is not None and not m[k] <= hi:
                out.append("%s %.3g > %g" % (MEASURE_NAMES[k], m[k], hi))
            if lo is not None and not m[k] >= lo:
                out.append("%s %.3g < %g" % (MEASURE_NAMES[k], m[k], lo))
        return out

    def text(self):
        if not self.limits:
            return "not bounded"

        def one(k):
            lo, hi = self.range(k)
            parts = ([] if lo is None else ["%.3g" % lo]) + [MEASURE_NAMES[k]] + ([] if hi is None else ["%g" % hi])
            return " ≤ ".join(parts)
        return "; ".join(one(k) for k in self.limits)


class Case:
    def __init__(self, cid, axis, value, base, sets, bounds, cheap=True, timeout=120, finish=False, open_faces=(),
                 reference=None, walls=False, informative=False):
        self.id, self.axis, self.value = cid, axis, value
        self.base, self.sets = base, list(base[1]) + list(sets)
        self.bounds, self.cheap, self.timeout = bounds, cheap, timeout
        self.finish = finish  # a named stop fails too: the case is stable by construction
        self.open_faces = open_faces  # (axis, side) of each free surface: particles may leave the domain there
        self.reference = reference  # extra measures from the snapshots, against an exact solution
        self.walls = walls  # measure the particles against every wall face (wall_measures), also for a stop
        self.informative = informative  # shown, not bounded: verdict INFO unless NaN/Inf, a crash or a hang


# Bounds (asserted), each with where its numbers come from.
AT_REST = Bounds("at rest", {"max_mach": 1e-3, "penetration": 0.0},
                 "a fluid at rest between walls must stay at rest (round-off gives Mach ≤ 1e-12; 1e-3 flags any "
                 "spurious flow) and no particle may cross a wall")
IN_WALLS = Bounds("in walls", {"penetration": 0.0}, "a fluid between walls must not cross them")
CLOSED_WHY = ("a closed periodic box conserves momentum to round-off and energy up to the integrator (KDK with the "
              "temperature predicted: the error converges at about third order in Δt, measured 1.9e-2, 2.4e-3, "
              "3.3e-4 of E_kin over 10 time units at CFL 0.25, 0.125, 0.0625 on the gas wave)")
CLOSED = Bounds("closed", {"momentum": 1e-12, "energy": 1e-3}, CLOSED_WHY)
# The uniform square (density ratio 1) has nothing to drive a flow either.
CLOSED_AT_REST = Bounds("closed, at rest", {"momentum": 1e-12, "energy": 1e-3, "max_mach": 1e-3},
                        CLOSED_WHY + "; a uniform periodic gas must also stay at rest (Mach as for 'at rest')")
DIFFUSING = Bounds("diffusing", {"penetration": 0.0, "energy": 1e-2},
                   "conduction between adiabatic walls conserves the energy up to the integrator: 1 % admits what "
                   "the stable runs show (0.14 % for the temperature wave with Wendland C2, 0.23 % for the "
                   "temperature step with C4 and C6), not an unstable diffusion step (> 100 %)")
# Rows of the square lattice no longer see each other once their spacing exceeds the kernel support 2h, i.e. below
# ρ0/(2 h_factor) in a planar expansion; the exact rarefaction has reached u = u_front (1 − (ρ/ρ0)^((γ−1)/2)) there.
DECOUPLED_SPEED = 1.0 - (2.0 * RELEASE_H_FACTOR) ** (-(RELEASE_GAMMA - 1.0) / 2.0)
INTO_VACUUM = Bounds(
    "into vacuum", {"momentum": 1e-12, "energy": 1e-2, "front_speed": (DECOUPLED_SPEED, 1.0), "front_position": 1.0},
    "no walls: the pair forces conserve momentum to round-off. Energy: measured 2e-3 to 7e-3 at 64 rows, first "
    "order in Δt (disph-smoothed 5.3e-3, 2.2e-3, 8.4e-4 at CFL 0.25, 0.125, 0.0625 with adaptive h, 2.0e-3, 8.6e-4, "
    "3.3e-4 with fixed h), not the third order of the closed box: something in the step is not smooth at the "
    "expanding surface; 1e-2 admits that, not a runaway. Front: no gas outruns the exact vacuum front "
    "u_front = 2 c_s0/(γ − 1) (front speed and front position ≤ 1); the front is carried by vanishing mass "
    "(ρ ∝ (u_front t − x)^(2/(γ−1)) near it), so SPH cannot reach it: with fixed h its outer rows coast once their "
    "spacing exceeds the kernel support 2h, below ρ0/(2 h_factor) (adaptive h follows them further), where the exact "
    "gas moves at %.3f u_front, the lower bound on the fastest particle (docs/physics.md, 'Expansion into vacuum')"
    % DECOUPLED_SPEED)
LID_REMOVED = Bounds(
    "lid removed", {"penetration": 0.0},
    "the liquid must not cross the bottom wall; it expands through the free surface at the top. Energy is shown, not "
    "bounded, because it is not conserved here: with the Tait liquid disph-smoothed's |ΔE| grows from 0.9 % of E_kin "
    "at 0.05 s to 36 % at 0.3 s while particles sit at the floor (no tension: the force sees the floor, the internal "
    "energy the EOS), disph-raw gains 70 E_kin (its surface denominator max(P_i, p̄_i/2) is not its energy-consistent "
    "1/P_i, docs/physics.md), and with Kuwayama iron disph-smoothed loses more than E_kin before any particle reaches "
    "the floor (1 GPa: |ΔE| = 7 E_kin at 0.04 s); not resolved here")

WALLS_HOLD = Bounds(
    "walls hold", {"beyond_walls": 0, "penetration": 0.0},
    "no fluid particle may lie beyond a wall face, at the end or in any snapshot, counted from the snapshot "
    "coordinates against the domain faces (independently of the engine's own check, which stops the run with "
    "`wall-penetration`, itself a failure): every step's displacement is limited to keep a particle "
    "/numerics/wall_clearance wall spacings inside each face (docs/physics.md, 'Walls that do not leak'), so a "
    "single particle beyond a face is a defect, not a tolerance; a named stop of another kind passes, with these "
    "counts checked on the snapshots written before it. The largest number of particles stopped at a wall in one "
    "step, the number of steps with any, and the closest approach to a wall face over the snapshots are shown")
OLD_NUMERICS = Bounds(
    "old numerics, shown", {},
    "the same scene with the numerics before the defaults (cubic lattice, no shifting, no gradient correction, "
    "wall_clearance 0): shown for comparison with the row above it, not bounded; clearance 0 still stops a "
    "particle at the face, so the number of limited steps says how often the guard was needed")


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
    # by sqrt(ratio) so that both lattices fill their regions exactly: ratios that are squares, 1 to 16). At
    # ratio 1 the two lattices coincide: one uniform gas.
    for ratio, cheap in ((1, True), (4, True), (9, True), (16, False)):
        for scheme in ("disph-smoothed", "disph-raw", "ssph"):
            out.append(Case("density-ratio-%d-%s" % (ratio, scheme), "density ratio",
                            "%d (square, p = 2.5), %s" % (ratio, scheme), SQUARE,
                            ["/regions/1/temperature=%.17g" % (3.75 / ratio),
                             "/regions/1/spacing=%.17g" % (0.03125 / math.sqrt(ratio)), "/numerics/scheme=" + scheme],
                            CLOSED_AT_REST if ratio == 1 else CLOSED, cheap=cheap, timeout=600))
    # A free surface expanding into vacuum: the gas slab (adaptive h follows the expansion; the fixed h of the
    # scene defaults once, for disph-smoothed), and the pressurised iron box with its lid removed. The gas has no EOS
    # range to leave, so it must finish; SSPH and disph-iterative run it too (the liquid stops them at step 0).
    for scheme, h in (("disph-smoothed", "adaptive"), ("disph-raw", "adaptive"), ("ssph", "adaptive"),
                      ("disph-iterative", "adaptive"), ("disph-smoothed", "fixed")):
        out.append(Case("vacuum-gas-%s-%s-h" % (scheme, h), "free surface into vacuum", "ideal gas, %s, %s h" % (scheme, h),
                        RELEASE, ["/numerics/scheme=" + scheme, "/numerics/smoothing_length=" + h], INTO_VACUUM,
                        finish=True, open_faces=((0, "lower"), (0, "upper")), reference=rarefaction_front))
    for P, T in ((1e9, 2500), (4e10, 3500)):
        for scheme in ("disph-smoothed", "disph-raw", "ssph", "disph-iterative"):
            out.append(Case("vacuum-iron-%g-%s" % (P, scheme), "free surface into vacuum",
                            "iron at %g Pa, %g K, lid removed, %s" % (P, T, scheme), IRON,
                            LID_OFF + ["/regions/0/pressure=%g" % P, "/regions/0/temperature=%g" % T,
                                       "/numerics/scheme=" + scheme], LID_REMOVED, open_faces=((1, "upper"),)))
    # The same box of a Tait liquid (ρ0 = 7000 kg/m³, c0 = 4000 m/s, valid for any ρ > 0: no EOS range to leave).
    for scheme in ("disph-smoothed", "disph-raw"):
        out.append(Case("vacuum-tait-1e9-%s" % scheme, "free surface into vacuum",
                        "Tait liquid at 1e9 Pa, lid removed, %s" % scheme, IRON,
                        LID_OFF + [TAIT, "/regions/0/pressure=1e9", "/numerics/scheme=" + scheme], LID_REMOVED,
                        open_faces=((1, "upper"),)))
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
    # Long runs of slow viscous flow in closed boxes, each with the default numerics (bounded) and with the old
    # numerics (shown); 2000 steps of the defaults in the cheap set, except for the free surface (the column goes
    # unstable at its surface with either numerics, at rest too: a stop there says nothing about the walls).
    for name, base, desc, cheap_too in (
            ("diapir", DIAPIR, "viscous RT diapir, no-slip top/bottom, free-slip sides, ξ = 25", True),
            ("cavity", CAVITY, "lid-driven cavity, Re 10, no-slip", True),
            ("seiche", SEICHE, "two liquids sloshing (internal seiche), free-slip", True),
            ("slosh", SLOSH, "sloshing under a free surface, free-slip", False)):
        for steps, cheap in ((2000, True), (20000, False)) if cheap_too else ((20000, False),):
            for numerics, extra, bounds in (("defaults", [], WALLS_HOLD), ("old", old_numerics(base), OLD_NUMERICS)):
                if cheap and numerics == "old":
                    continue
                out.append(Case("walls-%s-%d-%s" % (name, steps, numerics), "walls, long run",
                                "%s, %d steps, %s numerics" % (desc, steps, {"defaults": "default"}.get(numerics, numerics)), base,
                                ["/stop/steps=%d" % steps] + extra, bounds, cheap=cheap,
                                timeout=120 if cheap else 900, walls=True, informative=numerics == "old"))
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


def inside_domain(path, open_faces):
    """Smallest distance of a fluid particle from a face of the domain [m], free surfaces (open_faces) left out."""
    with h5py.File(path, "r") as f:
        d = int(f["Header"].attrs["Dimension"][0])
        lo, hi = f["Header"].attrs["BoxLow"][:d], f["Header"].attrs["BoxHigh"][:d]
        x = f["PartType0/Coordinates"][:, :d]
    gaps = [x[:, k] - lo[k] for k in range(d) if (k, "lower") not in open_faces] + \
           [hi[k] - x[:, k] for k in range(d) if (k, "upper") not in open_faces]
    return float(np.min(gaps))  # negative: a particle is outside the domain


def wall_measures(snaps, runinfo, diag):
    """The fluid against every wall face of the run's spec (run.json, normal form), from the snapshot coordinates
    and the domain box in their headers: the most particles beyond a face in one snapshot, the closest approach to
    a face over the snapshots in wall spacings (the smallest region spacing); from diagnostics.csv the most
    particles stopped at a wall in one step, over the run and over its second half, and the number of steps (rows)
    with any."""
    spec = runinfo["spec"]
    d = int(spec["dimension"])
    faces = []
    for k in range(d):
        b = spec["boundaries"]["xyz"[k]]
        for side in ("lower", "upper"):
            t = b if isinstance(b, str) else b[side] if isinstance(b[side], str) else b[side]["type"]
            if t == "wall":
                faces.append((k, side))
    dx = min(r["spacing"] for r in spec["regions"]) * spec["numerics"].get("resolution_factor", 1.0)
    beyond, closest = 0, math.inf
    for s in snaps:
        with h5py.File(s, "r") as f:
            lo, hi = f["Header"].attrs["BoxLow"][:d], f["Header"].attrs["BoxHigh"][:d]
            x = f["PartType0/Coordinates"][:, :d]
        gap = np.full(len(x), math.inf)
        for k, side in faces:
            gap = np.minimum(gap, x[:, k] - lo[k] if side == "lower" else hi[k] - x[:, k])
        beyond = max(beyond, int(np.sum(gap < 0.0)))  # on the face is not beyond it
        closest = min(closest, float(np.min(gap)) / dx)
    limited = diag.get("wall_limited", np.zeros(0)) if diag else np.zeros(0)
    return {"beyond_walls": beyond, "closest_wall": closest,
            "max_wall_limited": float(np.nanmax(limited)) if len(limited) else math.nan,
            "late_wall_limited": float(np.nanmax(limited[len(limited) // 2:])) if len(limited) else math.nan,
            "limited_steps": float(np.sum(limited > 0))}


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
    diag_path = os.path.join(out, "diagnostics.csv")
    diag = read_diagnostics(diag_path) if os.path.exists(diag_path) else {}
    walls = wall_measures(snaps, runinfo, diag) if c.walls else {}
    if code == 3:
        msg = runinfo.get("message", "")
        shown = "".join("; %s %s" % (MEASURE_NAMES[k], fmt(walls[k])) for k in WALL_MEASURES if k in walls)
        msg = msg if len(msg) <= 160 else msg[:159] + "…"
        outcome = "stopped: %s (%s); last snapshot %s finite%s" % (reason, msg, os.path.basename(snaps[-1]), shown)
        failures = [] if c.informative else \
            Bounds("", {k: v for k, v in c.bounds.limits.items() if k in walls}, "").violations(walls)
        if reason == "wall-penetration" and not c.informative:
            failures.append("a particle beyond a wall face")
        verdict = "INFO" if c.informative else "FAIL" if (c.finish or failures) else "PASS"
        return dict(res, verdict=verdict, outcome=outcome + ("; bound exceeded: " + "; ".join(failures)
                                                             if failures else ""))
    m = dict(measures(c, diag, snaps), **walls)
    failures = c.bounds.violations(m)
    shown = ", ".join("%s %s" % (MEASURE_NAMES[k], fmt(m[k])) for k in MEASURE_NAMES if k in m and math.isfinite(m[k]))
    outcome = "finished (%s); %s" % (reason, shown)
    verdict = "INFO" if c.informative else "FAIL" if failures else "PASS"
    return dict(res, verdict=verdict,
                outcome=outcome + ("; bound exceeded: " + "; ".join(failures) if failures else ""))


def fmt(v):
    return "%d" % v if float(v).is_integer() and abs(v) < 1e15 else "%.2g" % v


WALL_MEASURES = ("beyond_walls", "closest_wall", "max_wall_limited", "late_wall_limited", "limited_steps")
MEASURE_NAMES = {"max_mach": "max Mach", "energy": "|ΔE|/E", "energy_per_ekin": "|ΔE|/max E_kin",
                 "momentum": "|Δp|/(M c_s)", "penetration": "deepest wall penetration [m]",
                 "front_speed": "max |v_x|/u_front", "front_position": "(x_out − x_s)/(u_front t)",
                 "front_lag": "lag behind the vacuum front [h0]",
                 "beyond_walls": "particles beyond a wall", "closest_wall": "closest approach to a wall [Δx]",
                 "max_wall_limited": "max wall_limited", "late_wall_limited": "max wall_limited in the 2nd half",
                 "limited_steps": "steps limited"}


def measures(c, diag, snaps):
    """What every finished run is measured by: Mach number, energy and momentum drift, wall penetration, and the
    case's reference measures."""
    e = diag["total"]  # kinetic + thermal + potential
    ekin = float(np.nanmax(diag["kinetic"]))
    de = float(np.nanmax(np.abs(e - e[0])))
    with h5py.File(snaps[0], "r") as f:
        mass = float(f["PartType0/Masses"][()].sum())
        cs = float(np.median(f["PartType0/SoundSpeed"][()]))
    mom = np.stack([diag[k] for k in ("momentum_x", "momentum_y", "momentum_z")], axis=1)
    m = {"max_mach": float(np.nanmax(diag["max_mach"])), "energy": de / abs(e[0]),
         "energy_per_ekin": de / ekin if ekin > 0 else math.nan,
         "momentum": float(np.nanmax(np.abs(mom - mom[0]))) / (mass * cs),
         "penetration": max(0.0, -min(inside_domain(s, c.open_faces) for s in snaps))}
    return dict(m, **(c.reference(snaps) if c.reference else {}))


def rarefaction_front(snaps):
    """The expansion front against the exact 1-D rarefaction into vacuum: the vacuum front moves out at
    u_front = 2 c_s0/(γ − 1) from the initial surface x_s (until the two rarefaction heads meet at the centre,
    t = x_s/c_s0, which the scene's stop time stays below). Measured over every snapshot after the first: the
    fastest particle speed over u_front, the outermost particle's distance from x_s over u_front t, and how far
    it lags the vacuum front in units of the initial h."""
    with h5py.File(snaps[0], "r") as f:
        x0 = np.abs(f["PartType0/Coordinates"][:, 0])
        dx = float(np.sqrt(f["PartType0/Masses"][0] / f["PartType0/Density"][0]))  # 2-D lattice spacing
        c0 = float(np.median(f["PartType0/SoundSpeed"][()]))
        h0 = float(np.median(f["PartType0/SmoothingLength"][()]))
    xs, u_front = float(x0.max()) + 0.5 * dx, 2.0 * c0 / (RELEASE_GAMMA - 1.0)
    speed, position, lag = 0.0, 0.0, 0.0
    for s in snaps[1:]:
        with h5py.File(s, "r") as f:
            t = float(f["Header"].attrs["Time"][0])
            x_out = float(np.max(np.abs(f["PartType0/Coordinates"][:, 0])))
            speed = max(speed, float(np.max(np.abs(f["PartType0/Velocities"][:, 0]))) / u_front)
        position = max(position, (x_out - xs) / (u_front * t))
        lag = max(lag, (xs + u_front * t - x_out) / h0)
    return {"front_speed": speed, "front_position": position, "front_lag": lag}


INTRO = ("A case passes when the run finishes with finite snapshots and within its bounds, or stops with a named "
         "reason and a finite last snapshot; it fails on NaN/Inf output, a crash, a hang (no end within its time "
         "limit), bounds violated by a run that claims success, or a `wall-penetration` stop. A case marked *must "
         "finish* fails on a named stop too; a case shown for comparison (verdict INFO) fails only on NaN/Inf, a "
         "crash or a hang.")
MEASURES_TEXT = (
    "Measures: max Mach over the run; |ΔE|/E the largest change of kinetic + internal + potential energy over its "
    "start value; |Δp|/(M c_s) the largest change of the momentum over the total mass times the median start sound "
    "speed; the deepest wall penetration over all snapshots (free surfaces left out); for the gas released into "
    "vacuum, over the snapshots after the first, the fastest particle's speed and the outermost particle's distance "
    "from the initial surface over u_front and u_front t, and the outermost particle's lag behind the exact vacuum "
    "front in initial smoothing lengths h0.")
WALL_MEASURES_TEXT = (
    "Wall measures (cases with `walls`, finished or stopped): the most fluid particles beyond a wall face in one "
    "snapshot, from the coordinates against the domain box; the closest approach of a fluid particle to a wall face "
    "over the snapshots, in wall spacings Δx (the smallest region spacing); from diagnostics.csv the most particles "
    "whose step was stopped at a wall in one step (`wall_limited`), the same over the second half of the run (the "
    "hexagonal lattice starts one particle of every row 0.25 Δx from a wall across the rows, at the default "
    "clearance, so the first step stops most of those), and the number of steps with any.")


# What a section's runs showed, printed under its heading: measured numbers, so revise them with the table.
SECTION_NOTES = {
    "Walls: long runs of slow viscous flow": [
        "Measured 2026-12-20 on the runs of the table below, with the walls on the fluid's lattice and the relative "
        "pressure force of a closed container (docs/physics.md). No run put a fluid particle beyond a wall face, with "
        "either numerics, and none stopped with `wall-penetration`. Every long run reaches 20 000 steps:",
        "",
        "* The closed boxes keep their mean pressure (docs/physics.md, \"Closed containers keep their volume\"): over "
        "20 000 steps the diapir's goes from 19.6 to 19.7 Pa, the cavity's from 10.0 to 10.0 Pa and the seiche's from "
        "43.1 to 43.2 Pa. Before that rule the diapir's fell to 13.7 Pa and it stopped with `non-positive-pressure` at "
        "step 14 832, the seiche's fell to 34.7 Pa, and the cavity stopped at step 4628. The rule acts only with "
        "shifting: the old numerics' cavity loses pressure (10 to 3.7 Pa).",
        "* The cavity scene has a pressure floor of 1 Pa since its walls continue the fluid's lattice: the lid pulls "
        "the liquid away from the upstream side wall faster than its 10 Pa can follow (P = 0 at 0.84 ρ0), and without "
        "the floor both numerics stop with `non-positive-pressure` within about 100 steps; the cubic walls under the "
        "triangular fluid used to push that particle back (bench/stability-scenes/lid-cavity-2d.json says why).",
        "* The liquid under an empty space in the closed box (the slosh) was unstable at its surface with either "
        "numerics, and the defaults stopped with `eos-range` (ρ < 0) at step 6685: the surface particles were "
        "stretched below the pressure floor. With the density held at the floor's (docs/physics.md, \"Free surface "
        "and p ≤ 0\") both numerics finish. Before the density diffusion became a default, the defaults' last mean "
        "pressure (2473 Pa at the start, 1527 Pa at step 20 000) was one sample of a growing oscillation: the "
        "column's quarter-wave sound mode (10 Hz = c0/4H) swung the mean pressure by ±190 Pa in the first half "
        "second and by ±1100 Pa after 3 s, while its 0.5 s averages stayed at 2520–2660 Pa. The same column with no "
        "start velocity gained kinetic energy from nothing (0.0014 J/m at step 100, 0.42 at step 2000, 0.91 at 3.6 s; "
        "0.07 without shifting): shifting feeds the column's sound modes (most of it near the free surface: with the "
        "full shift only where λ > 0.99 the energy at 3.6 s is a third), and the continuity equation does not damp "
        "them. With the δ-SPH density diffusion of today's defaults (docs/physics.md, \"Density diffusion\") the "
        "mean pressure goes from 2473 to 2476 Pa, swinging by ±27 Pa over the last eighth of the run, max Mach 0.011 "
        "(0.02 before), and the column at rest keeps 8.5e-4 J/m at step 2000 "
        "(tests/verification/free_surface_at_rest.cpp); the old numerics go from 2463 to 2746 Pa (±392 Pa).",
        "* The guard: with the defaults it stops at most one particle in a step (the cavity in 345 of 20 000 steps, "
        "107 before the density diffusion; no other scene); with the old numerics (clearance 0) it stops up to 42 at "
        "once in the cavity, in 19 097 of its 20 000 steps.",
        "* With the old numerics the diapir hardly moves (largest speed 1e-2 m/s, against 3e-2 m/s with the "
        "defaults): the square lattice's shear stiffness holds the Rayleigh–Taylor growth back (docs/rti.md).",
        "* The seiche's start transient with the cubic walls (one particle at 0.78 m/s at step 12, max Mach 0.037) is "
        "gone with walls on the fluid's lattice: max Mach 0.0055 over 2000 steps."],
}


def report_lines(rows):
    """The bounds of the rows' cases with the measures, and the table: the body of a report or of a section."""
    L = ["Each finished run is checked against the bounds of its case (the checker's own numbers):", ""]
    used = []
    for c, _ in rows:
        if c.bounds not in used:
            used.append(c.bounds)
    for b in used:
        L.append("* **%s**: %s. %s." % (b.name, b.text(), b.why[0].upper() + b.why[1:]))
    L += ["", MEASURES_TEXT]
    if any(c.walls for c, _ in rows):
        L += ["", WALL_MEASURES_TEXT]
    T = ["| axis | value | bounds | verdict | outcome | steps | wall time [s] | spec overrides |",
          "|---|---|---|---|---|---|---|---|"]
    for c, r in rows:
        T.append("| %s | %s | %s%s | %s | %s | %s | %.1f | `%s` on `%s` |" % (
            c.axis, c.value, c.bounds.name, ", *must finish*" if c.finish else "", r["verdict"],
            r["outcome"].replace("|", "\\|"), r.get("steps", ""), r["wall"], " ".join(c.sets[len(c.base[1]):]),
            c.base[0]))
    return L, T


def machine():
    return "Machine: %s, %d cores, %s." % (platform.machine(), os.cpu_count(), time.strftime("%Y-%m-%d"))


def write_report(rows, path, args):
    L = ["# Stability at the extremes", "",
         "Generated by `bench/stability.py`; do not edit by hand. Reproduce the full matrix with", "",
         "    /usr/bin/python3 bench/stability.py --disph-run build/disph-run --report docs/stability.md", "",
         "(`--cheap` runs the subset that CTest runs as `stability.cheap`.) " + machine(), "", INTRO, "",
         "## Bounds", ""]
    bounds, table = report_lines(rows)
    L += bounds + ["", "## Matrix", ""] + table
    with open(path, "w") as f:
        f.write("\n".join(L) + "\n")


def write_section(rows, path, title, only):
    """Replaces the section `## title` of the report at path (up to the next `## ` heading) with this run's
    rows, or appends it; the rest of the report is left as it is."""
    with open(path) as f:
        lines = f.read().rstrip("\n").split("\n")
    head = "## " + title
    body = [head, "", "Generated by `bench/stability.py` for these cases only; reproduce this section with", "",
            "    /usr/bin/python3 bench/stability.py --disph-run build/disph-run --only %s --report %s --section %s"
            % (" ".join("'%s'" % o for o in only), os.path.relpath(path, ROOT), json.dumps(title)), "",
            machine() + " " + INTRO, ""] + SECTION_NOTES.get(title, []) + ([""] if title in SECTION_NOTES else [])
    bounds, table = report_lines(rows)
    body += bounds + [""] + table
    if head in lines:
        i = lines.index(head)
        j = next((k for k in range(i + 1, len(lines)) if lines[k].startswith("## ")), len(lines))
        lines = lines[:i] + body + ([""] + lines[j:] if j < len(lines) else [])
    else:
        lines += [""] + body
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--disph-run", default=os.path.join(ROOT, "build", "disph-run"))
    ap.add_argument("--out", default=os.path.join(ROOT, "runs", "stability"))
    ap.add_argument("--cheap", action="store_true")
    ap.add_argument("--only", nargs="+", help="case ids or shell patterns (walls-*)")
    ap.add_argument("--report")
    ap.add_argument("--section", help="with --report: rewrite only this section of an existing report")
    args = ap.parse_args()
    if args.section and not (args.report and args.only):
        ap.error("--section needs --report and --only")
    selected = [c for c in cases() if (not args.cheap or c.cheap) and
                (not args.only or any(fnmatch.fnmatchcase(c.id, o) for o in args.only))]
    rows = []
    for c in selected:
        r = run_case(c, args.disph_run, args.out)
        rows.append((c, r))
        print("%-34s %s  %-4s %s" % (c.id, "%6.1f s" % r["wall"], r["verdict"], r["outcome"]), flush=True)
    if args.report and args.section:
        write_section(rows, args.report, args.section, args.only)
    elif args.report:
        write_report(rows, args.report, args)
    failed = [c.id for c, r in rows if r["verdict"] not in ("PASS", "INFO")]
    print("%d cases, %d failed%s" % (len(rows), len(failed), (": " + " ".join(failed)) if failed else ""))
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
