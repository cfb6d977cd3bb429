#!/usr/bin/python3
"""disph-run with SWIFT/GADGET initial conditions as other tools write them (docs/initial-conditions.md).

A run from regions gives a lattice of Tillotson iron at rest and its state (density from the EOS, temperature,
internal energy from the EOS). Its particles are written again with h5py in SWIFT's IC layout without Density
and Temperature (and in GADGET's, in cgs, ...), disph-run starts from them, and its first snapshot is compared
with the lattice's state.

usage: initial_conditions.py DISPH_RUN WORK_DIR
"""
import copy
import json
import pathlib
import shutil
import subprocess
import sys

import h5py
import numpy as np

DISPH_RUN, WORK = sys.argv[1], pathlib.Path(sys.argv[2])
SPACING = 25.0
failures = []

BASE = {
    "name": "ic-lattice",
    "dimension": 2,
    "domain": {"min": [0, 0], "max": [500, 500]},
    "materials": [{"name": "iron", "eos": {"type": "tillotson", "material": "iron"}}],
    "regions": [{"material": "iron", "shape": {"type": "box", "min": [0, 0], "max": [500, 500]}, "spacing": SPACING,
                 "lattice": "cubic", "pressure": 5e9, "temperature": 2000}],
    "boundaries": {"x": "periodic", "y": {"lower": {"type": "wall"}, "upper": {"type": "wall"}}},
    "stop": {"steps": 3},
}


def check(condition, what):
    print(("ok   " if condition else "FAIL ") + what)
    if not condition:
        failures.append(what)


def run(spec, name):
    """Runs disph-run on spec in WORK/name; returns (exit status, stderr, output directory)."""
    d = WORK / name
    d.mkdir(parents=True, exist_ok=True)
    (d / "spec.json").write_text(json.dumps(spec))
    r = subprocess.run([DISPH_RUN, str(d / "spec.json"), "--out", str(d / "out")], capture_output=True, text=True,
                       timeout=300)
    return r.returncode, r.stderr, d / "out"


def fluid(out_dir, index=0):
    with h5py.File(out_dir / f"snapshot_{index:04d}.hdf5") as f:
        return {k: v[:] for k, v in f["PartType0"].items()}


# The kernel support over the stored SmoothingLength: SWIFT's kernel_gamma of Wendland C2 in 2-D, GADGET-2's 1,
# disph's 2 (the run's h is half the support).
SUPPORT_OVER_H = {"swift": 1.897367, "gadget": 1.0, "disph": 2.0}


def write_ic(path, state, *, datasets, material_ids=None, material_name="MaterialIDs", units=None, dtype="f8",
             gadget=False, convention="swift", mass_table=False):
    """Writes the named datasets of state as an IC file; units: (U_M, U_L, U_t) in cgs of the stored values;
    convention: what SmoothingLength means (SUPPORT_OVER_H); mass_table: the (equal) masses in /Header MassTable[0]."""
    u_m, u_l, u_t = units or (1000.0, 100.0, 1.0)
    to_file = {  # SI value -> file value
        "Coordinates": 100.0 / u_l, "SmoothingLength": 100.0 / u_l * 2.0 / SUPPORT_OVER_H[convention],
        "Velocities": 100.0 / u_l * u_t,
        "Masses": 1000.0 / u_m, "Density": 1000.0 / u_m * u_l**3 / 1e6,
        "InternalEnergy": 1e4 / (u_l / u_t) ** 2, "Temperature": 1.0, "ParticleIDs": 1,
    }
    n = len(state["Masses"])
    with h5py.File(path, "w") as f:
        h = f.create_group("Header")
        if gadget:  # GADGET: one BoxSize for a cube, no Dimension, a MassTable
            h.attrs["BoxSize"] = 500.0 * to_file["Coordinates"]
            h.attrs["NumPart_ThisFile"] = np.array([n, 0, 0, 0, 0, 0], dtype="u4")
            h.attrs["MassTable"] = np.array([state["Masses"][0] * to_file["Masses"] if mass_table else 0, 0, 0, 0, 0, 0])
        else:
            h.attrs["BoxSize"] = np.array([500.0, 500.0, 500.0]) * to_file["Coordinates"]
            h.attrs["NumPart_ThisFile"] = np.array([n, 0, 0, 0, 0, 0], dtype="i8")
            h.attrs["Dimension"] = np.array([2], dtype="i4")
            h.attrs["Code"] = "SWIFT"
        if not gadget:  # SWIFT writes /Units; GADGET leaves the units to its parameter file (SI here)
            g = f.create_group("Units")
            for name, value in (("Unit mass in cgs (U_M)", u_m), ("Unit length in cgs (U_L)", u_l),
                                ("Unit time in cgs (U_t)", u_t), ("Unit current in cgs (U_I)", 1.0),
                                ("Unit temperature in cgs (U_T)", 1.0)):
                g.attrs[name] = np.array([value])
        p = f.create_group("PartType0")
        for name in datasets:
            values = state[name] * to_file[name]
            p.create_dataset(name, data=values.astype("u8" if name == "ParticleIDs" else dtype))
        if material_ids is not None:
            p.create_dataset(material_name, data=np.full(n, material_ids, dtype="i4"))


SWIFT_FIELDS = ["Coordinates", "Velocities", "Masses", "InternalEnergy", "ParticleIDs", "SmoothingLength"]


def ic_spec(file, **ic):
    spec = copy.deepcopy(BASE)
    del spec["regions"]
    spec["initial_conditions"] = {"file": str(file), "wall_spacing": SPACING, **ic}
    return spec


shutil.rmtree(WORK, ignore_errors=True)
WORK.mkdir(parents=True)

status, err, out = run(BASE, "lattice")
check(status == 0, f"the lattice run succeeds ({err.strip()[-200:]})")
lattice = fluid(out)
rho_lattice = lattice["Density"]           # m / dV of the lattice: the builder sets m = rho(P, T) dV
T_lattice = lattice["Temperature"]

# 1. SWIFT layout, only u: density by kernel summation, T from u through the EOS.
write_ic(WORK / "swift.hdf5", lattice, datasets=SWIFT_FIELDS, material_ids=100)
status, err, out = run(ic_spec(WORK / "swift.hdf5"), "swift")
check(status == 0, f"a SWIFT file with only InternalEnergy runs ({err.strip()[-300:]})")
if status == 0:
    s = fluid(out)
    # The engine's sum must be m sum_j W(|x_ij|, h) of the infinite square lattice, evaluated here on its own
    # (Wendland C2 in 2-D: W = 7/(pi H^2) (1 - q)^4 (1 + 4q), q = r/H, H = 2h), at every row: the mirror images
    # behind the walls continue the lattice, so the rows at a wall sum like the bulk (without them the first
    # row would have ~60 % of it).
    m, h = lattice["Masses"][0], lattice["SmoothingLength"][0]
    H = 2 * h
    k = np.arange(-4, 5) * SPACING
    r = np.hypot(*np.meshgrid(k, k)).ravel() / H
    lattice_sum = m * np.sum(7 / (np.pi * H**2) * np.where(r < 1, (1 - r) ** 4 * (1 + 4 * r), 0.0))
    err_sum = np.max(np.abs(s["Density"] / lattice_sum - 1))
    print(f"     max |rho/(m sum W) - 1| = {err_sum:.2e}")
    check(err_sum < 1e-12, "the summed density is m sum W of the lattice, at the walls too")
    check(np.allclose(s["SmoothingLength"], lattice["SmoothingLength"], rtol=1e-14, atol=0),
          "SWIFT's SmoothingLength (support kernel_gamma h) becomes the run's h (support 2h)")
    # Against m/dV the sum is off by the kernel's sampling bias: +1.05 % for Wendland C2 at h = 1.3 dx on a
    # square lattice (the self term; Dehnen & Aly 2012). 1.5 % bounds it; a lattice whose rows at the walls
    # missed their images would be off by ~40 % there.
    err_rho = np.max(np.abs(s["Density"] / rho_lattice - 1))
    print(f"     max |rho/rho_lattice - 1| = {err_rho:.2e}")
    check(err_rho < 0.015, "the summed density is the lattice's m/dV within 1.5 %")
    # The EOS round trip at the summed density: the snapshot's InternalEnergy, u(rho, T) of the T found, is the
    # file's u. T itself differs from the lattice's by the cold energy between the two densities over c_V
    # (Tillotson: u = u_cold(rho) + c_V T; 21 K at 1 %), bounded here by 30 K.
    err_u = np.max(np.abs(s["InternalEnergy"] / lattice["InternalEnergy"] - 1))
    print(f"     max |u/u_file - 1| = {err_u:.2e}, max |T - T_lattice| = {np.max(np.abs(s['Temperature'] - T_lattice)):.3g} K")
    check(err_u < 1e-9, "u(rho, T(rho, u)) is the file's u to 1e-9")
    check(np.max(np.abs(s["Temperature"] - T_lattice)) < 30, "T is the lattice's within the 30 K the density moves it")
    last = fluid(out, 1)
    check(np.all(np.isfinite(last["Coordinates"])) and np.max(np.abs(last["Velocities"])) < 1.0,
          "the run from the file stays at rest (|v| < 1 m/s after its steps)")

# 2. With the lattice's Density the EOS round trip is exact: T(rho, u(rho, T)) = T.
write_ic(WORK / "swift-rho.hdf5", lattice, datasets=SWIFT_FIELDS + ["Density"], material_ids=100)
status, err, out = run(ic_spec(WORK / "swift-rho.hdf5"), "swift-rho")
check(status == 0, f"a SWIFT file with Density runs ({err.strip()[-300:]})")
if status == 0:
    s = fluid(out)
    check(np.array_equal(s["Density"], rho_lattice), "the file's Density is kept")
    check(np.max(np.abs(s["Temperature"] / T_lattice - 1)) < 1e-9, "T(rho, u(rho, T)) = T to 1e-9")

# /initial_conditions/wall_spacing sets the wall lattice: at 12.5 m, 40 columns and ceil(2h/12.5) = 6 layers per
# wall (the default, h/h_factor = 25 m, gives 20 columns and 3 layers).
status, err, out = run(ic_spec(WORK / "swift-rho.hdf5", wall_spacing=SPACING / 2), "wall-spacing")
check(status == 0, f"a finer wall spacing runs ({err.strip()[-300:]})")
if status == 0:
    with h5py.File(out / "snapshot_0000.hdf5") as f:
        walls = f["PartType2/Coordinates"][:]
    check(len(walls) == 2 * 40 * 6, f"the walls hold 2 x 40 x 6 particles ({len(walls)})")
    check(np.allclose(np.diff(np.unique(walls[:, 0])), SPACING / 2), "the wall columns are 12.5 m apart")

# 3. The same particles in cgs (g, cm, s) with float32 values come back in SI.
write_ic(WORK / "cgs.hdf5", lattice, datasets=SWIFT_FIELDS + ["Density"], material_ids=100, units=(1.0, 1.0, 1.0),
         convention="disph")
status, err, out = run(ic_spec(WORK / "cgs.hdf5", smoothing_length="disph"), "cgs")
check(status == 0, f"a file in cgs runs ({err.strip()[-300:]})")
if status == 0:
    s = fluid(out)
    check(np.max(np.abs(s["Coordinates"] - lattice["Coordinates"])) < 1e-9 * 500, "positions converted from cm to m")
    check(np.max(np.abs(s["Density"] / rho_lattice - 1)) < 1e-12, "density converted from g/cm^3 to kg/m^3")
    check(np.max(np.abs(s["Masses"] / lattice["Masses"] - 1)) < 1e-12, "masses converted from g to kg")
    check(np.max(np.abs(s["SmoothingLength"] / lattice["SmoothingLength"] - 1)) < 1e-12,
          "smoothing lengths converted from cm to m (disph's convention: kept)")
    check(np.max(np.abs(s["Temperature"] / T_lattice - 1)) < 1e-9, "u converted from erg/g to J/kg (T round trip)")

# 4. GADGET style: scalar BoxSize, no Dimension, no /Units (SI), float32, MaterialID, cubic 3-D would be usual;
#    here the 2-D lattice with z = 0.
write_ic(WORK / "gadget.hdf5", lattice, datasets=SWIFT_FIELDS + ["Density"], material_ids=100,
         material_name="MaterialID", dtype="f4", gadget=True, convention="gadget")
status, err, out = run(ic_spec(WORK / "gadget.hdf5", smoothing_length="gadget"), "gadget")
check(status == 0, f"a GADGET-style file (MaterialID, scalar BoxSize, float32) runs ({err.strip()[-300:]})")
if status == 0:
    s = fluid(out)
    check(np.max(np.abs(s["Density"] / rho_lattice - 1)) < 1e-6, "GADGET float32 density read (to float32 rounding)")
    check(np.max(np.abs(s["Temperature"] - T_lattice)) < 0.5, "GADGET temperature from u within 0.5 K")
    check(np.max(np.abs(s["SmoothingLength"] / lattice["SmoothingLength"] - 1)) < 1e-6,
          "GADGET's SmoothingLength (the support) becomes half of it")

# 4b. GADGET's usual case, 3-D: an 8^3 cubic lattice, float32, the masses in MassTable, no Density (summed).
BASE_3D = copy.deepcopy(BASE)
BASE_3D.update(name="ic-lattice-3d", dimension=3, domain={"min": [0, 0, 0], "max": [200, 200, 200]},
               boundaries={"x": "periodic", "y": "periodic", "z": "periodic"})
BASE_3D["regions"][0]["shape"] = {"type": "box", "min": [0, 0, 0], "max": [200, 200, 200]}
status, err, out = run(BASE_3D, "lattice-3d")
check(status == 0, f"the 3-D lattice run succeeds ({err.strip()[-200:]})")
lattice3 = fluid(out)
write_ic(WORK / "gadget-3d.hdf5", lattice3, datasets=[f for f in SWIFT_FIELDS if f != "Masses"], material_ids=100,
         material_name="MaterialID", dtype="f4", gadget=True, convention="gadget", mass_table=True)
spec3 = copy.deepcopy(BASE_3D)
del spec3["regions"]
spec3["initial_conditions"] = {"file": str(WORK / "gadget-3d.hdf5"), "smoothing_length": "gadget"}
status, err, out = run(spec3, "gadget-3d")
check(status == 0, f"a 3-D GADGET file (MassTable, float32, no Density) runs ({err.strip()[-300:]})")
if status == 0:
    s = fluid(out)
    # m sum W of the periodic cubic lattice with Wendland C2 in 3-D (W = 21/(2 pi H^3) (1 - q)^4 (1 + 4q)). The
    # float32 lengths are exact here (multiples of 12.5 m), the MassTable is f64; 1e-6 leaves room for float32 all the same.
    m, H = lattice3["Masses"][0], 2 * lattice3["SmoothingLength"][0]
    k = np.arange(-4, 5) * SPACING
    r = np.sqrt(sum(a**2 for a in np.meshgrid(k, k, k))).ravel() / H
    lattice_sum = m * np.sum(21 / (2 * np.pi * H**3) * np.where(r < 1, (1 - r) ** 4 * (1 + 4 * r), 0.0))
    err3 = np.max(np.abs(s["Density"] / lattice_sum - 1))
    print(f"     3-D: max |rho/(m sum W) - 1| = {err3:.2e}, against m/dV {np.max(np.abs(s['Density'] / lattice3['Density'] - 1)):.2e}")
    check(err3 < 1e-6, "the 3-D summed density is m sum W of the lattice (MassTable mass)")
    check(np.max(np.abs(s["InternalEnergy"] / lattice3["InternalEnergy"] - 1)) < 1e-6, "u(rho, T(rho, u)) is the file's u")

# 5. No MaterialIDs: an error when the spec has two materials, unless /initial_conditions/material names one.
write_ic(WORK / "no-ids.hdf5", lattice, datasets=SWIFT_FIELDS)
two = ic_spec(WORK / "no-ids.hdf5")
two["materials"].append({"name": "rock", "eos": {"type": "tillotson", "material": "granite"}})
status, err, _ = run(two, "no-ids")
check(status == 2 and "PartType0/MaterialIDs: missing" in err and "/initial_conditions/material" in err,
      f"missing MaterialIDs with two materials is a clear error ({err.strip()})")
status, err, _ = run(ic_spec(WORK / "no-ids.hdf5", material="iron") | {"materials": two["materials"]}, "no-ids-named")
check(status == 0, f"missing MaterialIDs with /initial_conditions/material runs ({err.strip()[-300:]})")
status, err, _ = run(ic_spec(WORK / "no-ids.hdf5"), "no-ids-one")
check(status == 0, f"missing MaterialIDs with one material runs ({err.strip()[-300:]})")

# 6. An id the SWIFT table has no model for (401, ANEOS iron) is an error naming it; material_ids maps it.
write_ic(WORK / "aneos.hdf5", lattice, datasets=SWIFT_FIELDS + ["Density"], material_ids=401)
status, err, _ = run(ic_spec(WORK / "aneos.hdf5"), "aneos")
check(status == 2 and "material id 401 (SWIFT ANEOS iron)" in err and "material_ids" in err,
      f"an unmapped material id is a clear error ({err.strip()})")
status, err, _ = run(ic_spec(WORK / "aneos.hdf5", material_ids={"401": "iron"}), "aneos-mapped")
check(status == 0, f"material_ids maps it ({err.strip()[-300:]})")
write_ic(WORK / "odd-id.hdf5", lattice, datasets=SWIFT_FIELDS + ["Density"], material_ids=7)
status, err, _ = run(ic_spec(WORK / "odd-id.hdf5"), "odd-id")
check(status == 2 and "material id 7 is not a SWIFT planetary id" in err, f"an unknown id is named ({err.strip()})")

# 7. Missing Coordinates, and neither InternalEnergy nor Temperature: the file and the dataset are named.
write_ic(WORK / "no-x.hdf5", lattice, datasets=[f for f in SWIFT_FIELDS if f != "Coordinates"], material_ids=100)
status, err, _ = run(ic_spec(WORK / "no-x.hdf5"), "no-x")
check(status == 2 and "no-x.hdf5:/PartType0/Coordinates: missing required dataset" in err,
      f"missing Coordinates is a clear error ({err.strip()})")
write_ic(WORK / "no-u.hdf5", lattice, datasets=[f for f in SWIFT_FIELDS if f != "InternalEnergy"], material_ids=100)
status, err, _ = run(ic_spec(WORK / "no-u.hdf5"), "no-u")
check(status == 2 and "no-u.hdf5:/PartType0/InternalEnergy: missing required dataset" in err,
      f"missing InternalEnergy (and Temperature) is a clear error ({err.strip()})")

# A zero mass is named with its particle.
massless = dict(lattice, Masses=np.where(np.arange(len(lattice["Masses"])) == 3, 0.0, lattice["Masses"]))
write_ic(WORK / "massless.hdf5", massless, datasets=SWIFT_FIELDS, material_ids=100)
status, err, _ = run(ic_spec(WORK / "massless.hdf5"), "massless")
check(status == 2 and "PartType0/Masses: particle 3 (ParticleID" in err and "expected a positive number" in err,
      f"a zero mass is a clear error ({err.strip()})")

# 8. An InternalEnergy no temperature gives (below the cold curve) names the particle.
cold = dict(lattice, InternalEnergy=lattice["InternalEnergy"] - 1e8)
write_ic(WORK / "cold.hdf5", cold, datasets=SWIFT_FIELDS + ["Density"], material_ids=100)
status, err, _ = run(ic_spec(WORK / "cold.hdf5"), "cold")
check(status == 2 and "particle 0 (ParticleID" in err and "no temperature gives u" in err,
      f"an InternalEnergy without a temperature names the particle ({err.strip()})")

if failures:
    print(f"{len(failures)} check(s) failed")
    sys.exit(1)
print("all checks passed")
