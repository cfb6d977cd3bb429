#!/usr/bin/python3
"""Opens a disph snapshot with yt, as a user would, and checks what yt makes of it (docs/snapshots.md, "yt").

Usage: yt_load.py SNAPSHOT.hdf5 PNG_DIR

- yt.load(SNAPSHOT) with no arguments must choose yt's SWIFT frontend. A 2-D snapshot then needs
  ds.force_periodicity() before its data are read: yt indexes a periodicity with one entry per dimension and
  needs three (the check takes the plain call where a yt without that flaw makes it work).
- Every fluid particle must be inside yt's domain: yt drops the ones outside it without a word.
- The fields yt's SWIFT frontend knows by name come with units; each must equal the h5py value times the unit
  that the dataset's own "U_M exponent" ... "U_T exponent" attributes give (Density in kg/m^3, Temperature
  in K, InternalEnergy in J/kg, Velocities in m/s, Coordinates and SmoothingLength in m, Masses in kg).
- Any other field (Pressure, ...) yt leaves without units; with the units the file states handed to yt's
  per-field configuration (docs/snapshots.md), every field must carry them and match h5py: Pressure in Pa.
- A ParticlePlot and a SlicePlot (2-D, through z = 0) or a ProjectionPlot (3-D) of the fluid's density are
  saved as PNG files, which must exist and show data (pixels in colour, a filled image buffer).
Prints what yt loaded; exits 1 with FAIL lines on any failed check (or when yt is not installed).
"""

import os
import sys

try:
    import h5py
    import numpy as np
    import yt
    from yt.config import ytcfg
except ImportError as e:
    print(f"FAIL: {e}: yt_load.py needs Debian's python3-yt, python3-h5py and python3-numpy for /usr/bin/python3 "
          "(scripts/install-deps installs them)")
    sys.exit(1)

EXPONENTS = ["U_M exponent", "U_L exponent", "U_t exponent", "U_I exponent", "U_T exponent"]
SI_BASE = ["kg", "m", "s", "A", "K"]

failures = []


def check(condition, what):
    if not condition:
        failures.append(what)
        print(f"FAIL {what}")
    return condition


def si_unit(dataset):
    """The SI unit the dataset's exponent attributes state, as a yt unit string ("dimensionless" for none)."""
    parts = []
    for name, base in zip(EXPONENTS, SI_BASE):
        power = float(dataset.attrs[name][0])
        if power:
            parts.append(base if power == 1 else f"{base}**{power:g}")
    return "*".join(parts) if parts else "dimensionless"


def state_units_to_yt(path):
    """Hands the units each dataset states to yt's per-field configuration ([fields.PartTypeN.NAME] units),
    which yt uses for the on-disk fields its frontend does not know by name."""
    with h5py.File(path, "r") as f:
        for group in (g for g in f if g.startswith("PartType")):
            for name, d in f[group].items():
                if isinstance(d, h5py.Dataset) and EXPONENTS[0] in d.attrs:
                    ytcfg.set("fields", group, name, "units", si_unit(d))


def same_unit(quantity, unit):
    return quantity.units.dimensions == yt.units.Unit(unit).dimensions


def by_id(values, ids):
    return values[np.argsort(ids, kind="stable")]


# yt's name of a dataset where it differs from the file's.
YT_NAME = {"Masses": "Mass"}


def compare_fields(ds, f, names, label):
    """Checks (PartType0, name) in ds against f's dataset and its stated unit; returns {name: unit shown}."""
    ad = ds.all_data()
    ids_yt = np.asarray(ad["PartType0", "ParticleIDs"]).astype(np.uint64)
    ids_h5 = f["PartType0/ParticleIDs"][()]
    shown = {}
    for name in names:
        d = f[f"PartType0/{name}"]
        unit = si_unit(d)
        yt_name = YT_NAME.get(name, name)
        values = ad["PartType0", yt_name]
        shown[name] = str(values.units)
        if not check(same_unit(values, unit), f"{label}: ('PartType0', '{yt_name}') is in {values.units}, "
                                              f"the file states {unit}"):
            continue
        expected = by_id(d[()], ids_h5)
        got = by_id(np.asarray(values.to(unit)), ids_yt)
        if expected.ndim == 2:
            expected = expected[:, : got.shape[1]] if got.ndim == 2 else expected
        check(got.shape == expected.shape and np.allclose(got, expected, rtol=1e-12, atol=0.0),
              f"{label}: ('PartType0', '{yt_name}') in {unit} differs from h5py "
              f"(first values {got.ravel()[:3]} against {expected.ravel()[:3]})")
    return shown


def coloured_fraction(png):
    """The fraction of the image's pixels in colour (the colour-mapped data), not white, grey or black."""
    import matplotlib.image

    rgb = matplotlib.image.imread(png)[..., :3].astype(float)
    if rgb.max() > 1.0:
        rgb /= 255.0
    spread = rgb.max(axis=-1) - rgb.min(axis=-1)
    return float((spread > 0.15).mean())


def check_plot(plot, field, png, label):
    """Saves plot as png without its colour bar (whose colours are there with or without data) and checks that
    the file exists and shows data: colour-mapped pixels and an image buffer that holds the field."""
    plot.hide_colorbar()
    png = plot.save(png)[0]
    if not check(os.path.isfile(png) and os.path.getsize(png) > 0, f"{label}: {png} was not written"):
        return
    image = np.asarray(plot.frb[field])
    filled = float((np.isfinite(image) & (image > 0)).mean())
    fraction = coloured_fraction(png)
    print(f"  {label}: {os.path.basename(png)}, {os.path.getsize(png)} bytes, {100 * fraction:.0f} % of its "
          f"pixels in colour, {100 * filled:.0f} % of the {image.shape[0]}x{image.shape[1]} buffer holding {field}")
    # A blank frame has no pixel in colour and an empty buffer.
    check(fraction > 0.05, f"{label}: {png} shows no data ({100 * fraction:.1f} % of its pixels in colour)")
    check(filled > 0.1, f"{label}: the image buffer holds {field} in {100 * filled:.1f} % of its pixels")


def load(path):
    """yt.load(path) as a user calls it. yt (4.1 and since) builds its periodicity tuple with one entry per
    /Header Dimension, and its particle index needs three: a 2-D snapshot needs force_periodicity() before
    its data are touched (docs/snapshots.md). Returns the dataset and whether it needed that."""
    ds = yt.load(path)
    if ds.dimensionality == 3:
        return ds, False
    try:
        ds.index
        return ds, False
    except IndexError:
        ds = yt.load(path)
        ds.force_periodicity()
        ds.index
        return ds, True


def main(argv):
    if len(argv) != 3:
        print(__doc__.strip())
        return 2
    path, png_dir = argv[1], argv[2]
    os.makedirs(png_dir, exist_ok=True)
    yt.set_log_level("error")
    print(f"yt {yt.__version__}, {path}")

    ds, forced = load(path)
    frontend = type(ds).__module__ + "." + type(ds).__name__
    print(f"  frontend {frontend}, dimensionality {ds.dimensionality}, domain {ds.domain_left_edge} .. "
          f"{ds.domain_right_edge}, periodicity {ds.periodicity}"
          + (" (forced: the 2-D index needs it)" if forced else ""))
    from yt.frontends.swift.api import SwiftDataset

    if not check(isinstance(ds, SwiftDataset), f"yt.load chose {frontend}, not the SWIFT frontend"):
        return 1
    print(f"  length unit {ds.length_unit.to('m')}, mass unit {ds.mass_unit.to('kg')}, "
          f"time unit {ds.time_unit.to('s')}, time {ds.current_time.to('s')}")

    with h5py.File(path, "r") as f:
        dim = int(f["Header"].attrs["Dimension"][0])
        check(ds.dimensionality == dim, f"yt's dimensionality {ds.dimensionality}, the file's {dim}")
        n_fluid = int(f["Header"].attrs["NumPart_ThisFile"][0])
        ad = ds.all_data()
        n_yt = ad["PartType0", "ParticleIDs"].size
        check(n_yt == n_fluid, f"yt sees {n_yt} of the {n_fluid} fluid particles (the others are outside its domain)")

        known = ["Coordinates", "Velocities", "Masses", "SmoothingLength", "Density", "InternalEnergy", "Temperature"]
        shown = compare_fields(ds, f, known, "yt.load")
        for name in known:
            value = ad["PartType0", YT_NAME.get(name, name)].ravel()[0]
            print(f"  ('PartType0', '{YT_NAME.get(name, name)}') [{shown.get(name)}] first {value:.6g}")
        density = ad["PartType0", "density"]
        check(same_unit(density, "kg/m**3"), f"('PartType0', 'density') is in {density.units}")
        print(f"  ('PartType0', 'density') {density.min().to('kg/m**3'):.6g} .. {density.max().to('kg/m**3'):.6g}")
        bound = ds.field_info["gas", "density"].alias_name
        print(f"  ('gas', 'density') is yt's alias of {bound}"
              + (" (the walls': yt binds the gas fields to the first type with a Density it meets)"
                 if bound[0] != "PartType0" else ""))
        plain = ad["PartType0", "Pressure"]
        print(f"  ('PartType0', 'Pressure') as yt.load gives it: [{plain.units}] "
              "(yt's SWIFT frontend has no unit for a field it does not know by name)")
        # Without units (yt does not read the unit attributes), or with the right ones; never with others.
        check(plain.units.is_dimensionless or same_unit(plain, "Pa"), f"yt.load gives Pressure in {plain.units}")

        # The units the file states, handed to yt's per-field configuration: every field must carry them.
        state_units_to_yt(path)
        ds2, _ = load(path)
        others = sorted(n for n, d in f["PartType0"].items() if n not in known and len(d.shape) in (1, 2)
                        and n != "ParticleIDs")
        shown = compare_fields(ds2, f, others, "with the stated units")
        pressure = ds2.all_data()["PartType0", "Pressure"]
        check(same_unit(pressure, "Pa"), f"Pressure is in {pressure.units} with the stated units, not Pa")
        print(f"  with the stated units: ('PartType0', 'Pressure') [{pressure.units}] "
              f"{pressure.min().to('Pa'):.6g} .. {pressure.max().to('Pa'):.6g}; "
              f"{len(others)} more fields checked: {', '.join(f'{n} [{u}]' for n, u in shown.items())}")

    # Images of the fluid: ("PartType0", ...) rather than ("gas", ...), which yt binds to whichever particle
    # type with a Density it meets first (docs/snapshots.md).
    stem = os.path.join(png_dir, os.path.splitext(os.path.basename(path))[0] + f"_{dim}d")
    axes = ("x", "y") if dim == 2 else ("x", "z")
    p = yt.ParticlePlot(ds, ("PartType0", f"particle_position_{axes[0]}"),
                        ("PartType0", f"particle_position_{axes[1]}"), ("PartType0", "Density"))
    p.set_buff_size(16)  # particles are deposited one pixel each: a coarse buffer makes a filled picture
    check_plot(p, ("PartType0", "Density"), stem + "_particles.png", "ParticlePlot")
    if dim == 2:
        centre = ds.arr([*(0.5 * (ds.domain_left_edge + ds.domain_right_edge)).v[:2], 0.0], "code_length")
        s = yt.SlicePlot(ds, "z", ("PartType0", "density"), center=centre)
        check_plot(s, ("PartType0", "density"), stem + "_slice.png", "SlicePlot through z = 0")
    else:
        s = yt.ProjectionPlot(ds, "y", ("PartType0", "density"))
        check_plot(s, ("PartType0", "density"), stem + "_projection.png", "ProjectionPlot along y")

    if failures:
        print(f"{len(failures)} problem(s) with {path}")
        return 1
    print(f"OK {path}: yt's SWIFT frontend reads it with the stated units")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
