#!/usr/bin/python3
"""docs/verification-hydrostatic.md from docs/verification-hydrostatic.csv (bench/hydrostatic.sh)."""
import csv, math, os

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
rows = list(csv.DictReader(open(os.path.join(ROOT, "docs", "verification-hydrostatic.csv"))))

HEAD = """# Hydrostatic column: verification (docs/numerics-notes.md §4.1)

Reproduce: `bench/hydrostatic.sh` (runs the hidden Catch2 case `[hydrostatic-sweep]` of
`verification_tests`, writes `docs/verification-hydrostatic.csv`, then this file with
`bench/hydrostatic_report.py`). The default suite runs ③ and ④ with the free surface at 16 and 32
rows (`ctest -L verification -R hydrostatic`, ≈ 12 s of CPU each).

**Scene** (`schemas/examples/hydrostatic-column-2d.json`): liquid iron (Kuwayama et al. 2020),
100 km deep, 50 km wide, periodic sides, no-slip adiabatic wall at the bottom, g = 10 m/s²,
temperature on the adiabat from 2000 K at the top, pressure integrated from 1 bar at the top
(7.8 GPa at the bottom). *free-surface*: the top is a free surface, pressure floor 1 bar.
*closed*: a no-slip wall on top and 1 GPa there instead (so that `ssph` and `disph-iterative`, which
cannot run a free surface — docs/physics.md, "Free surface and p ≤ 0" — can be compared). Wendland
C2, h = 1.3Δx, cubic lattice, artificial viscosity α = 1, β = 2 with the Balsara switch. Each run
lasts ten sound-crossing times of the column (240 s); rows = particles over the depth.

**Measures** (sampled every 10 steps):
- `p error`: time average over the second half of the run of Σ|P_i − p_ref(y_i)| / Σ p_ref(y_i),
  p_ref the RK4 column (the initial state) at the particle's *current* height; `bias` the same
  without the absolute value; `max` the largest sample;
- `E_kin peak`, `E_kin late`: kinetic energy over M g H (M the fluid mass, H = 100 km), the peak
  and the mean over the last tenth;
- `min y/Δx`: the lowest particle over the run (the first row starts at 0.5; the wall is at 0);
- `max disp/Δx`: the largest displacement from the initial lattice over the run;
- `order`: log2 of the ratio of `p error` between successive resolutions.
"""


def f(x, fmt="{:.3g}"):
    try:
        return fmt.format(float(x))
    except ValueError:
        return x


out = [HEAD, "| variant | scheme | rows | Δx [m] | p error | order | bias | max | E_kin peak | E_kin late | min y/Δx | max disp/Δx | steps | stopped |",
       "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
prev = {}
for r in rows:
    key = (r["variant"], r["scheme"])
    order = ""
    ok = not r["failure"]
    if ok and key in prev:
        order = f"{math.log2(prev[key] / float(r['p_error'])):.2f}"
    prev[key] = float(r["p_error"]) if ok else None
    if not ok:
        prev.pop(key, None)
    cells = [r["variant"], r["scheme"], r["rows"], f(r["dx_m"], "{:.0f}")]
    cells += [f(r[k]) if ok else "–" for k in ("p_error",)] + [order]
    cells += [f(r[k]) if ok else "–" for k in ("p_bias", "p_error_max", "ke_peak", "ke_late", "min_y_over_dx", "max_disp_over_dx")]
    cells += [r["steps"], r["failure"][:90]]
    out.append("| " + " | ".join(cells) + " |")

TAIL = """
## Findings

Today's defaults for ③ (`disph-smoothed`) include the kernel-gradient correction (fixed h) and particle shifting,
and in the closed tank the relative pressure force (docs/physics.md, "Default numerics"); the scene keeps its
cubic lattice, so its walls are the same as before.

1. **At rest, no penetration.** With the free surface, ③ and ④ run ten crossing times at 16, 32 and 64
   rows (④ at 64 rows used to stop with `eos-range` at step 4115, a particle at the 1-bar floor stretched
   below the Kuwayama model's 5624 kg/m³; since densities are held at the floor's, docs/physics.md "Free
   surface and p ≤ 0", it finishes). No particle comes closer to the wall than 0.494 Δx (it starts at
   0.5 Δx), and the spurious kinetic energy peaks at 6.8e-6 M g H or less (Mach ~1e-3): the column's
   first acoustic mode (period ≈ 4H/c_s), slowly damped by the artificial viscosity.
2. **With the free surface, a resolution-independent pressure offset: order ≈ 0.** ③ settles 2.4 % above
   the continuum column at 16, 32 and 64 rows, ④ 3.0–3.3 %; the error is almost all bias (the column
   compresses slightly and its pressure rises everywhere). It is the zeroth-order error of the kernel
   gradient on the lattice at fixed h/Δx, not a discretisation error that shrinks with Δx: without the
   correction ③ sat at 5.3–5.5 %, and changing the kernel at 32 rows moved it (+5.3 % Wendland C2
   h = 1.3Δx, +3.7 % Wendland C4, +1.5 % Wendland C2 h = 1.6Δx, −1.1 % cubic spline) where changing Δx
   did not. With the correction what is left is the settling at the surface, where M_i is far from I.
   The docs/numerics-notes.md §4.1 target (≲ 1 %) is not met; the test that asks for it is tagged
   `[!mayfail]` and is not counted as a check.
3. **The growth of `max disp/Δx` with resolution** (free surface, ③: 0.017 → 0.036 → 0.075 Δx at 16 → 32
   → 64 rows) is the lattice rearranging: the cubic lattice under GPa pressures is linearly unstable at
   h = 1.3Δx (docs/uniform-pressure.md §4); its e-folding time scales with Δx/c_s, so finer runs of the
   same duration see more of it.
4. **Closed tank (lid at 1 GPa).** The lid fixes the column's height, so the settling offset is gone. ③
   with the relative pressure force (the default in a closed container) converges: 4.6 / 3.1 / 1.4 % at
   16 / 32 / 64 rows (orders 0.6 and 1.2; 4.5 / 3.0 / 1.4 % before the density diffusion became a default). With the absolute pressure (the previous version of this page,
   before the relative force existed) it stalled at 2.3 / 2.0 / 2.0 %: better at 16 and 32 rows, worse at 64. ④ keeps
   the absolute pressure (`auto` leaves it alone: with the relative force it stopped at 16 rows) and
   measures 1.3 / 1.1 / 1.1 %, order ≈ 0 from 32 rows on (pressure noise of the rearranging lattice).
   `ssph` has a 22 % error at every resolution: summation density on the lattice is off by the lattice
   sum S − 1 (the same as `P_iter = P + K_T (S − 1)` of docs/uniform-pressure.md §3), and a stiff liquid
   turns that into ~1 GPa. `disph-iterative` stops at step 0 (no convergence in 200 iterations; the
   fixed-point map contracts by only 1 − P/K_T ≈ 0.99 per iteration at 1 GPa), so ① is not compared.
5. **Free surface with ① or SSPH** stops at step 0, for the reasons in docs/physics.md ("Free
   surface and p ≤ 0"): SSPH's summation density at the surface is below the liquid's 1-bar
   density (5480 kg/m³, outside the Kuwayama range), ①'s fixed point does not converge.

## What the CTests check (tests/verification/hydrostatic_column.cpp)

The default suite runs ③ and ④ with the free surface at 16 and 32 rows and holds each run to:

- **it finishes** (no NaN, no p ≤ 0, no EOS-range stop);
- **no particle reaches the wall**: y_i > Δx/4 at all times. The first row starts at Δx/2, so this
  allows half of the gap to close; measured: 0.497 Δx, the lowest particle comes 0.003 Δx closer;
- **spurious kinetic energy** below 1e-4 M g H, and its mean over the last tenth below 0.75 of its
  peak (it decays; a growing mode puts it near 1). An oscillation of the whole column with ~1 % of Δx
  amplitude gives ~1e-5; measured peaks 3.5–3.8e-6 (③) and 6.2–6.5e-6 (④);
- **pressure error** below 7 %: ③ sits at 2.4 % and ④ at 3.0–3.3 % at every resolution (the lattice offset
  of Finding 2), so 7 % catches a drift or an instability on top of the offset but not the offset itself.

The docs/numerics-notes.md §4.1 target, p error < 1 % for ③ at 32 rows, is a separate case tagged `[!mayfail]`:
it fails (2.4 %) until the offset of Finding 2 is removed. The 64-row runs are not in the default suite (each
costs about eight 32-row runs: four times the particles, twice the steps).
"""
out.append(TAIL)
open(os.path.join(ROOT, "docs", "verification-hydrostatic.md"), "w").write("\n".join(out) + "\n")
