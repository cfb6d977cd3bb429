#!/usr/bin/python3
"""Checks a disph output directory against the snapshot contract (README.md, the snapshot table).

Usage: check_snapshot.py DIR

Every snapshot_NNNN.hdf5 in DIR is opened with h5py and checked against the GADGET/SWIFT layout of
docs/snapshots.md: names, types, shapes and unit attributes, and the groups and attributes that yt's SWIFT
frontend reads (this script does not import yt; yt_load.py loads real snapshots with yt itself); its
snapshot_NNNN.xmf and DIR/snapshots.xmf are parsed with xml.etree and every DataItem's "file:/path" must
exist in the HDF5 file with matching Dimensions, NumberType and Precision.
Prints every problem found and exits 1 if there was any, else prints a summary and exits 0.
"""

import json
import math
import os
import re
import sys
import xml.etree.ElementTree as ET

import h5py
import numpy as np

SNAPSHOT_RE = re.compile(r"^snapshot_(\d{4,})\.hdf5$")
CHUNK_ROWS = 1 << 13

UNIT_NAMES = [
    "Unit mass in cgs (U_M)",
    "Unit length in cgs (U_L)",
    "Unit time in cgs (U_t)",
    "Unit current in cgs (U_I)",
    "Unit temperature in cgs (U_T)",
]
UNIT_VALUES = [1000.0, 100.0, 1.0, 1.0, 1.0]
EXPONENT_NAMES = ["U_M exponent", "U_L exponent", "U_t exponent", "U_I exponent", "U_T exponent"]
CONVERSION = "Conversion factor to CGS (not including cosmology)"

# name -> (numpy kind, itemsize, vector?)
DATASETS = {
    "Coordinates": ("f", 8, True),
    "Velocities": ("f", 8, True),
    "Masses": ("f", 8, False),
    "SmoothingLength": ("f", 8, False),
    "Density": ("f", 8, False),
    "InternalEnergy": ("f", 8, False),
    "Pressure": ("f", 8, False),
    "Temperature": ("f", 8, False),
    "MaterialIDs": ("i", 4, False),
    "ParticleIDs": ("u", 8, False),
    "Y": ("f", 8, False),
    "SmoothedPressure": ("f", 8, False),
    "Accelerations": ("f", 8, True),
    "TemperatureRate": ("f", 8, False),
    "DensityRate": ("f", 8, False),
    "SoundSpeed": ("f", 8, False),
    "SignalVelocity": ("f", 8, False),
}

# name -> (numpy kind, itemsize, shape); shape None = any length
HEADER_NUMERIC = {
    "BoxSize": ("f", 8, (3,)),
    "Time": ("f", 8, (1,)),
    "Dimension": ("i", 4, (1,)),
    "NumPart_ThisFile": ("i", 8, (6,)),
    "NumPart_Total": ("u", 4, (6,)),
    "NumPart_Total_HighWord": ("u", 4, (6,)),
    "MassTable": ("f", 8, (6,)),
    "NumFilesPerSnapshot": ("i", 4, (1,)),
    "CanHaveTypes": ("i", 4, (6,)),
    "Redshift": ("f", 8, (1,)),
    "Scale-factor": ("f", 8, (1,)),
    "Periodic": ("i", 4, (3,)),
    "Step": ("u", 8, (1,)),
    "SnapshotIndex": ("i", 4, (1,)),
}
HEADER_STRINGS = ["Code", "RunName", "OutputType", "MaterialNames"]

# (group, integer attribute or None, expected value or None): the groups yt's SWIFT frontend reads.
SWIFT_RUN_ATTRIBUTES = [
    ("RuntimePars", "PeriodicBoundariesOn", None),
    ("Policy", "cosmological integration", 0),
    ("Cosmology", "Cosmological run", 0),
    ("HydroScheme", "Dimension", None),
    ("SubgridScheme", None, None),
]

XDMF_TYPES = {("f", 4): ("Float", 4), ("f", 8): ("Float", 8), ("i", 1): ("Char", 1), ("u", 1): ("UChar", 1)}


class Problems:
    def __init__(self):
        self.items = []

    def add(self, where, what):
        self.items.append(f"{where}: {what}")

    def require(self, condition, where, what):
        if not condition:
            self.add(where, what)
        return condition


def is_fixed_string_attr(obj, name):
    """True when the attribute is a fixed-length byte string (h5py returns bytes; yt calls .decode())."""
    dtype = obj.attrs.get_id(name).dtype
    return dtype.kind == "S"


def fixed_string(obj, name, where, problems):
    if not problems.require(name in obj.attrs, where, f'missing attribute "{name}"'):
        return None
    if not problems.require(is_fixed_string_attr(obj, name), where, f'"{name}" is not a fixed-length string'):
        return None
    value = obj.attrs[name]
    if isinstance(value, np.ndarray):
        problems.add(where, f'"{name}" should be a scalar string, has shape {value.shape}')
        return None
    return value.decode("utf-8")


def numeric_attr(obj, name, kind, itemsize, shape, where, problems):
    if not problems.require(name in obj.attrs, where, f'missing attribute "{name}"'):
        return None
    value = obj.attrs[name]
    if not problems.require(isinstance(value, np.ndarray), where, f'"{name}" is a scalar, must be a 1-D array'):
        return None
    ok = problems.require(value.dtype.kind == kind and value.dtype.itemsize == itemsize, where,
                          f'"{name}" has type {value.dtype}, expected {kind}{itemsize}')
    ok &= problems.require(shape is None or value.shape == shape, where,
                           f'"{name}" has shape {value.shape}, expected {shape}')
    return value if ok else None


def check_header(f, fname, index, problems):
    where = f"{fname}:/Header"
    if not problems.require("Header" in f, where, "missing group"):
        return None
    h = f["Header"]
    values = {name: numeric_attr(h, name, *spec, where, problems) for name, spec in HEADER_NUMERIC.items()}
    strings = {name: fixed_string(h, name, where, problems) for name in HEADER_STRINGS}
    # yt picks its SWIFT frontend by this value; /Code Code names disph.
    problems.require(strings["Code"] == "SWIFT", where, f'Code is {strings["Code"]!r}, expected "SWIFT"')
    problems.require(strings["OutputType"] == "FullVolume", where, "OutputType is not FullVolume")
    if values["Dimension"] is not None:
        problems.require(int(values["Dimension"][0]) in (2, 3), where, "Dimension is not 2 or 3")
    if values["BoxSize"] is not None:
        # yt's domain is [0, BoxSize]: an axis of zero width cannot be indexed (2-D gives z an extent too).
        problems.require((values["BoxSize"] > 0).all(), where, f"BoxSize {values['BoxSize']} has an axis <= 0")
    if values["SnapshotIndex"] is not None and index is not None:
        problems.require(int(values["SnapshotIndex"][0]) == index, where, "SnapshotIndex differs from the file name")
    for name, expected in [("Redshift", 0.0), ("Scale-factor", 1.0), ("NumFilesPerSnapshot", 1)]:
        if values[name] is not None:
            problems.require(values[name][0] == expected, where, f"{name} is {values[name][0]}, expected {expected}")
    if values["MassTable"] is not None:
        problems.require(not values["MassTable"].any(), where, "MassTable is not all zero")
    counts = values["NumPart_ThisFile"]
    if counts is not None and values["NumPart_Total"] is not None and values["NumPart_Total_HighWord"] is not None:
        total = values["NumPart_Total"].astype(np.int64) + (values["NumPart_Total_HighWord"].astype(np.int64) << 32)
        problems.require((total == counts).all(), where, "NumPart_Total(+HighWord) differs from NumPart_ThisFile")
    if values["CanHaveTypes"] is not None and counts is not None:
        problems.require(all(values["CanHaveTypes"][k] for k in range(6) if counts[k] > 0), where,
                         "CanHaveTypes is 0 for a type that has particles")
    return {"values": values, "strings": strings}


def check_unit_group(f, fname, group, problems):
    """A group of the SI unit attributes (Units, InternalCodeUnits): every one present with its cgs value."""
    where = f"{fname}:/{group}"
    if problems.require(group in f, where, "missing group"):
        for name, expected in zip(UNIT_NAMES, UNIT_VALUES):
            value = numeric_attr(f[group], name, "f", 8, (1,), where, problems)
            if value is not None:
                problems.require(value[0] == expected, where, f'"{name}" is {value[0]}, expected {expected}')


def check_metadata_groups(f, fname, problems):
    check_unit_group(f, fname, "Units", problems)
    where = f"{fname}:/Parameters"
    if problems.require("Parameters" in f, where, "missing group"):
        params = f["Parameters"]
        text = None
        if "spec_json" in params.attrs:
            text = fixed_string(params, "spec_json", where, problems)
        elif problems.require("spec_json" in params, where, 'missing "spec_json" (attribute or dataset)'):
            text = params["spec_json"][()].decode("utf-8")
        if text is not None:
            try:
                problems.require(isinstance(json.loads(text), dict), where, "spec_json is not a JSON object")
            except ValueError as e:
                problems.add(where, f"spec_json is not JSON: {e}")
    where = f"{fname}:/Code"
    if problems.require("Code" in f, where, "missing group"):
        version = fixed_string(f["Code"], "version", where, problems)
        problems.require(version is None or version != "", where, "empty version")
        code = fixed_string(f["Code"], "Code", where, problems)
        problems.require(code is None or code == "disph", where, f'Code is {code!r}, expected "disph"')
    # The run groups yt's SWIFT frontend opens (a missing one is a KeyError in yt.load).
    for group, name, expected in SWIFT_RUN_ATTRIBUTES:
        where = f"{fname}:/{group}"
        if not problems.require(group in f, where, "missing group"):
            continue
        if name is None:
            continue
        value = numeric_attr(f[group], name, "i", 4, (1,), where, problems)
        if value is not None and expected is not None:
            problems.require(int(value[0]) == expected, where, f'"{name}" is {value[0]}, expected {expected}')
    check_unit_group(f, fname, "InternalCodeUnits", problems)
    if "RuntimePars" in f and "Header" in f and "Periodic" in f["Header"].attrs and "Dimension" in f["Header"].attrs:
        dim = int(f["Header"].attrs["Dimension"][0])
        everywhere = int(all(f["Header"].attrs["Periodic"][:dim]))
        on = f["RuntimePars"].attrs.get("PeriodicBoundariesOn")
        problems.require(on is not None and int(on[0]) == everywhere, f"{fname}:/RuntimePars",
                         f"PeriodicBoundariesOn is {on}, expected {everywhere} (periodic on every axis)")


def check_dataset_attributes(d, where, problems):
    exponents = [numeric_attr(d, name, "f", 4, (1,), where, problems) for name in EXPONENT_NAMES]
    for name in ("a-scale exponent", "h-scale exponent"):
        value = numeric_attr(d, name, "f", 4, (1,), where, problems)
        if value is not None:
            problems.require(value[0] == 0, where, f'"{name}" is not 0')
    factor = numeric_attr(d, CONVERSION, "f", 8, (1,), where, problems)
    if factor is not None and all(e is not None for e in exponents):
        expected = 1000.0 ** float(exponents[0][0]) * 100.0 ** float(exponents[1][0])
        problems.require(math.isclose(factor[0], expected, rel_tol=1e-12), where,
                         f"conversion factor {factor[0]} does not match the exponents ({expected})")
    description = fixed_string(d, "Description", where, problems)
    problems.require(description is None or "[" in description, where, "Description does not state the SI unit")


def check_particle_group(f, fname, group, rows, dimension, compression_seen, problems):
    where = f"{fname}:/{group}"
    if not problems.require(group in f, where, "missing group"):
        return None
    g = f[group]
    for name, (kind, itemsize, vector) in DATASETS.items():
        problems.require(name in g, f"{where}/{name}", "missing dataset")
    for name, d in g.items():
        dwhere = f"{where}/{name}"
        if not isinstance(d, h5py.Dataset):
            continue
        kind, itemsize, vector = DATASETS.get(name, ("f", 8, len(d.shape) == 2))
        expected_shape = (rows, 3) if vector else (rows,)
        problems.require(d.shape == expected_shape, dwhere, f"shape {d.shape}, expected {expected_shape}")
        problems.require(d.dtype.kind == kind and d.dtype.itemsize == itemsize, dwhere,
                         f"type {d.dtype}, expected {kind}{itemsize}")
        check_dataset_attributes(d, dwhere, problems)
        if d.chunks is None:
            problems.require(d.compression is None and not d.shuffle, dwhere, "filters on a contiguous dataset")
        else:
            problems.require(d.chunks[0] == min(rows, CHUNK_ROWS), dwhere,
                             f"chunk rows {d.chunks[0]}, expected {min(rows, CHUNK_ROWS)}")
            problems.require(d.compression == "gzip" and d.shuffle, dwhere, "chunked without shuffle + gzip")
            compression_seen.add(d.compression_opts)
        if d.dtype.kind == "f" and rows > 0:
            problems.require(bool(np.isfinite(d[()]).all()), dwhere, "non-finite values")
    if dimension == 2 and "Coordinates" in g and rows > 0 and g["Coordinates"].shape == (rows, 3):
        problems.require(not g["Coordinates"][:, 2].any(), f"{where}/Coordinates", "z is not 0 in a 2-D snapshot")
    return g


def check_hdf5(path, problems):
    fname = os.path.basename(path)
    m = SNAPSHOT_RE.match(fname)
    index = int(m.group(1)) if m else None
    with h5py.File(path, "r") as f:
        header = check_header(f, fname, index, problems)
        check_metadata_groups(f, fname, problems)
        if header is None or header["values"]["NumPart_ThisFile"] is None:
            return
        counts = header["values"]["NumPart_ThisFile"]
        dim = header["values"]["Dimension"]
        dimension = int(dim[0]) if dim is not None else 3
        compression_seen = set()
        groups = [check_particle_group(f, fname, "PartType0", int(counts[0]), dimension, compression_seen, problems)]
        if counts[2] > 0:
            groups.append(check_particle_group(f, fname, "PartType2", int(counts[2]), dimension, compression_seen,
                                               problems))
        else:
            problems.require("PartType2" not in f or f["PartType2/Coordinates"].shape[0] == 0, f"{fname}:/PartType2",
                             "wall group has particles but NumPart_ThisFile[2] is 0")
        problems.require(len(compression_seen) <= 1, fname, f"mixed deflate levels {sorted(compression_seen)}")
        groups = [g for g in groups if g is not None and "ParticleIDs" in g]
        ids = np.concatenate([g["ParticleIDs"][()] for g in groups]) if groups else np.array([])
        problems.require(len(np.unique(ids)) == len(ids), fname, "ParticleIDs are not unique")
        names = header["strings"]["MaterialNames"]
        if names:
            n_materials = len(names.split(","))
            for g in groups:
                if "MaterialIDs" in g and g["MaterialIDs"].shape[0] > 0:
                    # Wall particles may carry -1: they belong to no material.
                    lowest = -1 if g.name == "/PartType2" else 0
                    mat = g["MaterialIDs"][()]
                    problems.require(mat.min() >= lowest and mat.max() < n_materials, f"{fname}:{g.name}/MaterialIDs",
                                     f"ids outside [{lowest}, {n_materials}) of MaterialNames")


def xdmf_type(dtype):
    key = (dtype.kind, dtype.itemsize)
    if key in XDMF_TYPES:
        return XDMF_TYPES[key]
    return ("Int" if dtype.kind == "i" else "UInt" if dtype.kind == "u" else "?", dtype.itemsize)


def resolve(xmf, file_part):
    """The absolute path of an HDF5 file named relative to the .xmf that names it."""
    return os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(xmf)), file_part))


def check_data_item(item, xmf, problems, files):
    """Checks one DataItem against the HDF5 file it names; returns the dataset shape or None."""
    where = os.path.basename(xmf)
    text = (item.text or "").strip()
    if not problems.require(item.get("Format") == "HDF", where, f"DataItem {text!r} is not Format=HDF"):
        return None
    if not problems.require(":/" in text, where, f"DataItem {text!r} is not file:/path"):
        return None
    file_part, dataset = text.split(":/", 1)
    problems.require(not os.path.isabs(file_part), where, f"absolute HDF5 path {file_part!r}")
    path = resolve(xmf, file_part)
    if not problems.require(os.path.isfile(path), where, f"{file_part} does not exist"):
        return None
    if path not in files:
        files[path] = h5py.File(path, "r")
    f = files[path]
    if not problems.require(dataset in f and isinstance(f[dataset], h5py.Dataset), where,
                            f"{file_part}:/{dataset} does not exist"):
        return None
    d = f[dataset]
    dims = tuple(int(x) for x in item.get("Dimensions", "").split())
    problems.require(dims == d.shape, where, f"{text}: Dimensions {dims} but the dataset is {d.shape}")
    number_type, precision = xdmf_type(d.dtype)
    problems.require(item.get("NumberType") == number_type and item.get("Precision") == str(precision), where,
                     f'{text}: NumberType="{item.get("NumberType")}" Precision="{item.get("Precision")}", '
                     f'expected {number_type}/{precision}')
    return d.shape


def check_uniform_grid(grid, xmf, problems, files):
    where = f"{os.path.basename(xmf)} grid {grid.get('Name')}"
    topology = grid.find("Topology")
    geometry = grid.find("Geometry")
    if not problems.require(topology is not None and geometry is not None, where, "no Topology or Geometry"):
        return set()
    problems.require(topology.get("TopologyType") == "Polyvertex", where, "topology is not Polyvertex")
    problems.require(geometry.get("GeometryType") == "XYZ", where, "geometry is not XYZ")
    n = int(topology.get("NumberOfElements", topology.get("Dimensions", "-1")))
    coords = geometry.find("DataItem")
    shape = check_data_item(coords, xmf, problems, files) if coords is not None else None
    problems.require(shape == (n, 3), where, f"geometry shape {shape}, expected ({n}, 3)")
    listed = set()
    for attribute in grid.findall("Attribute"):
        name = attribute.get("Name")
        listed.add(name)
        problems.require(attribute.get("Center") == "Node", where, f'Attribute {name} is not Center="Node"')
        item = attribute.find("DataItem")
        if not problems.require(item is not None, where, f"Attribute {name} has no DataItem"):
            continue
        shape = check_data_item(item, xmf, problems, files)
        if shape is None:
            continue
        expected = "Vector" if len(shape) == 2 and shape[1] == 3 else "Scalar"
        problems.require(attribute.get("AttributeType") == expected, where,
                         f"Attribute {name} is {attribute.get('AttributeType')}, expected {expected}")
        problems.require(shape[0] == n, where, f"Attribute {name} has {shape[0]} rows, the grid {n}")
    return listed


def snapshot_grids(root):
    """The per-snapshot Spatial collections (or Uniform grids) of a file, with their <Time> values."""
    domain = root.find("Domain")
    if domain is None:
        return []
    out = []

    def visit(grid):
        if grid.get("GridType") == "Collection" and grid.get("CollectionType") == "Temporal":
            for child in grid.findall("Grid"):
                visit(child)
        else:
            out.append(grid)

    for grid in domain.findall("Grid"):
        visit(grid)
    return out


def check_xmf(xmf, problems, single=False, expect_temporal=False):
    """Returns the list of (time, hdf5 files) of the snapshot grids in xmf."""
    where = os.path.basename(xmf)
    if not problems.require(os.path.isfile(xmf), where, "missing"):
        return []
    try:
        root = ET.parse(xmf).getroot()
    except ET.ParseError as e:
        problems.add(where, f"not well-formed XML: {e}")
        return []
    problems.require(root.tag == "Xdmf", where, "root element is not Xdmf")
    if expect_temporal:
        temporal = root.findall("./Domain/Grid[@CollectionType='Temporal']")
        problems.require(len(temporal) == 1, where, "no Temporal collection")
    files = {}
    found = []
    try:
        for grid in snapshot_grids(root):
            time_el = grid.find("Time")
            time = float(time_el.get("Value")) if time_el is not None else None
            problems.require(time is not None, where, f"grid {grid.get('Name')} has no <Time Value>")
            uniform = [grid] if grid.get("GridType", "Uniform") == "Uniform" else grid.findall("Grid")
            used = set()
            for g in uniform:
                listed = check_uniform_grid(g, xmf, problems, files)
                for item in g.iter("DataItem"):
                    used.add(resolve(xmf, (item.text or "").strip().split(":/", 1)[0]))
                # Every dataset of the group should be visible in ParaView.
                coords = g.find("Geometry/DataItem")
                if coords is not None and ":/" in (coords.text or ""):
                    file_part, dataset = coords.text.strip().split(":/", 1)
                    path = resolve(xmf, file_part)
                    group = dataset.rsplit("/", 1)[0]
                    if path in files and group in files[path]:
                        missing = [n for n, d in files[path][group].items()
                                   if isinstance(d, h5py.Dataset) and n != "Coordinates" and n not in listed
                                   and len(d.shape) in (1, 2) and (len(d.shape) == 1 or d.shape[1] == 3)]
                        problems.require(not missing, where, f"{group} datasets without an Attribute: {missing}")
            if time is not None:
                for path in used:
                    if path in files and "Header" in files[path] and "Time" in files[path]["Header"].attrs:
                        problems.require(files[path]["Header"].attrs["Time"][0] == time, where,
                                         f"Time {time!r} differs from {os.path.basename(path)} /Header/Time")
            found.append((time, used))
    finally:
        for f in files.values():
            f.close()
    if single:
        problems.require(len(found) == 1, where, f"{len(found)} snapshot grids, expected 1")
    return found


def check_directory(directory):
    problems = Problems()
    names = sorted(n for n in os.listdir(directory) if SNAPSHOT_RE.match(n))
    problems.require(bool(names), directory, "no snapshot_NNNN.hdf5 files")
    tmp = sorted(n for n in os.listdir(directory) if n.endswith(".tmp"))
    problems.require(not tmp, directory, f"temporary files left behind: {tmp}")
    for name in names:
        path = os.path.join(directory, name)
        try:
            check_hdf5(path, problems)
        except (OSError, KeyError, ValueError) as e:
            problems.add(name, f"cannot be read: {e}")
        check_xmf(os.path.join(directory, name[: -len(".hdf5")] + ".xmf"), problems, single=True)
    series = check_xmf(os.path.join(directory, "snapshots.xmf"), problems, expect_temporal=True)
    times = [t for t, _ in series if t is not None]
    problems.require(times == sorted(times), "snapshots.xmf", "times are not in increasing order")
    referenced = set().union(*[files for _, files in series]) if series else set()
    for name in names:
        problems.require(os.path.normpath(os.path.abspath(os.path.join(directory, name))) in referenced,
                         "snapshots.xmf", f"{name} is not in the series")
    return names, problems


def main(argv):
    if len(argv) != 2 or argv[1] in ("-h", "--help"):
        print(__doc__.strip())
        return 0 if len(argv) == 2 else 2
    directory = argv[1]
    if not os.path.isdir(directory):
        print(f"check_snapshot.py: {directory}: not a directory", file=sys.stderr)
        return 2
    names, problems = check_directory(directory)
    if problems.items:
        for item in problems.items:
            print(f"FAIL {item}")
        print(f"{len(problems.items)} problem(s) in {directory}")
        return 1
    print(f"OK {directory}: {len(names)} snapshot(s), their .xmf and snapshots.xmf match the contract")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
