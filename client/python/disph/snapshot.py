"""Reading a snapshot (docs/snapshots.md) into numpy arrays with h5py."""

import dataclasses
import json


@dataclasses.dataclass
class Snapshot:
    """A snapshot read into memory. ``fluid`` and ``walls`` map each dataset of ``/PartType0`` and ``/PartType2``
    to its array as stored (SI units; ``Coordinates``, ``Velocities`` and ``Accelerations`` are [N, 3] with
    z = 0 in 2-D); ``header`` holds the ``/Header`` attributes (one-element arrays as scalars, strings decoded);
    ``spec`` is the normalised scenario spec the run used."""
    path: str
    time: float
    step: int
    dimension: int
    box_low: object   # numpy arrays of `dimension` entries: the domain's corners [m]
    box_high: object
    material_names: list
    spec: dict
    header: dict
    fluid: dict
    walls: dict


def _value(v):
    """An HDF5 attribute as Python: bytes decoded, a one-element array as its element."""
    if isinstance(v, bytes):
        return v.decode()
    if getattr(v, "shape", None) == (1,):
        v = v[0]
        return v.decode() if isinstance(v, bytes) else v.item() if hasattr(v, "item") else v
    return v


def _group(f, name):
    return {key: dataset[()] for key, dataset in f[name].items()} if name in f else {}


def open_snapshot(path):
    """Reads ``snapshot_NNNN.hdf5`` into a :class:`Snapshot` of numpy arrays.

    Needs numpy and h5py (Debian: python3-h5py); without them raises ImportError saying so.
    """
    try:
        import h5py  # and numpy, which h5py imports
    except ImportError as err:
        raise ImportError(f"disph.open_snapshot needs numpy and h5py ({err.name} is missing): "
                          "pip install h5py, or apt-get install python3-h5py") from err
    with h5py.File(path, "r") as f:
        header = {key: _value(v) for key, v in f["Header"].attrs.items()}
        dim = int(header["Dimension"])
        params = f["Parameters"]
        spec_json = params.attrs["spec_json"] if "spec_json" in params.attrs else params["spec_json"][()]
        names = header.get("MaterialNames", "")
        return Snapshot(path=str(path), time=float(header["Time"]), step=int(header["Step"]), dimension=dim,
                        box_low=f["Header"].attrs["BoxLow"][:dim], box_high=f["Header"].attrs["BoxHigh"][:dim],
                        material_names=names.split(",") if names else [], spec=json.loads(_value(spec_json)),
                        header=header, fluid=_group(f, "PartType0"), walls=_group(f, "PartType2"))
