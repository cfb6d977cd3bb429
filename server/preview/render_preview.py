"""Quick-look PNG of a disph snapshot: material, temperature and density maps with colour bars and units.

usage: render_preview.py SNAPSHOT.hdf5 OUT.png

disphd runs it with Debian's /usr/bin/python3 (matplotlib, numpy, scipy, h5py) to answer
GET /v1/jobs/{id}/previews/{n}.png (docs/server.md, Previews). Each pixel shows the fluid particle nearest
to it, left blank where that particle is farther than its smoothing length. A 2-D run is drawn whole; a 3-D
run as the slice through the middle of y (the x-z plane: gravity points along the last axis in 3-D).
Exit status: 0 written, 1 failed (the message on stderr), 2 usage, 3 a module is missing.
"""
import re
import sys

PIXELS = 360  # along the longer side of a panel

try:
    import h5py
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.colors
    import matplotlib.pyplot as plt
    import numpy as np
    from scipy.spatial import cKDTree
except ImportError as err:
    print(f"render_preview: {err.name} is missing (Debian: python3-matplotlib, python3-scipy, python3-h5py)",
          file=sys.stderr)
    sys.exit(3)


def text(value):
    return value.decode() if isinstance(value, bytes) else str(value)


def scalar(header, name):
    return np.asarray(header.attrs[name]).ravel()[0]


def unit_of(dataset):
    """The SI unit the dataset's Description names in brackets, e.g. "kg/m³"."""
    found = re.search(r"\[([^\]]+)\]\s*$", text(dataset.attrs.get("Description", b"")))
    unit = found.group(1) if found else "-"
    return unit.replace("^3", "³").replace("^2", "²")


def length_scale(extent):
    return (1e3, "km") if extent >= 1e4 else (1.0, "m")


def pixel_grid(lo, hi, axes):
    """Pixel centres over the rectangle [lo, hi] of the two plotted axes."""
    width, height = hi[axes[0]] - lo[axes[0]], hi[axes[1]] - lo[axes[1]]
    step = max(width, height) / PIXELS
    nx, ny = max(1, round(width / step)), max(1, round(height / step))
    xs = lo[axes[0]] + (np.arange(nx) + 0.5) * width / nx
    ys = lo[axes[1]] + (np.arange(ny) + 0.5) * height / ny
    return np.meshgrid(xs, ys)


def main(snapshot, out):
    with h5py.File(snapshot, "r") as f:
        header = f["Header"]
        dim = int(scalar(header, "Dimension"))
        lo, hi = np.asarray(header.attrs["BoxLow"], float), np.asarray(header.attrs["BoxHigh"], float)
        time, step = float(scalar(header, "Time")), int(scalar(header, "Step"))
        run = text(header.attrs.get("RunName", b"snapshot"))
        materials = [m for m in text(header.attrs.get("MaterialNames", b"")).split(",") if m]
        fluid = f["PartType0"]
        pos = fluid["Coordinates"][:]
        h = fluid["SmoothingLength"][:]
        fields = {name: (fluid[name][:], unit_of(fluid[name])) for name in ("Temperature", "Density")}
        material = fluid["MaterialIDs"][:]

    scale, unit = length_scale(max(hi[:dim] - lo[:dim]))
    if dim == 2:
        axes, where = (0, 1), "2-D"
        plane = lambda gx, gy: np.column_stack([gx.ravel(), gy.ravel(), np.zeros(gx.size)])
    else:
        axes, y_mid = (0, 2), 0.5 * (lo[1] + hi[1])
        where = f"3-D, slice y = {y_mid / scale:.4g} {unit} (x-z plane)"
        plane = lambda gx, gy: np.column_stack([gx.ravel(), np.full(gx.size, y_mid), gy.ravel()])
    gx, gy = pixel_grid(lo, hi, axes)
    if len(pos):
        distance, nearest = cKDTree(pos).query(plane(gx, gy))
        empty = (distance > h[nearest]).reshape(gx.shape)
        nearest = nearest.reshape(gx.shape)
    else:
        empty, nearest = np.ones(gx.shape, bool), np.zeros(gx.shape, int)

    def grid(values):
        return np.ma.masked_array(values[nearest] if len(values) else np.zeros(gx.shape), mask=empty)

    extent = [lo[axes[0]] / scale, hi[axes[0]] / scale, lo[axes[1]] / scale, hi[axes[1]] / scale]
    aspect = (extent[3] - extent[2]) / max(extent[1] - extent[0], 1e-300)
    panel_w = 3.6
    fig, panels = plt.subplots(1, 3, figsize=(3 * panel_w, min(max(0.8 * panel_w * aspect, 1.5), 8.0) + 1.6),
                               constrained_layout=True)
    fig.suptitle(f"{run}: t = {time:.6g} s, step {step} ({where})")

    names = materials or ["0"]
    cmap = matplotlib.colors.ListedColormap(plt.get_cmap("tab10").colors[: max(len(names), 1)])
    norm = matplotlib.colors.BoundaryNorm(np.arange(len(names) + 1) - 0.5, cmap.N)
    image = panels[0].imshow(grid(material), origin="lower", extent=extent, cmap=cmap, norm=norm,
                             interpolation="nearest")
    bar = fig.colorbar(image, ax=panels[0], ticks=range(len(names)), orientation="horizontal")
    bar.ax.set_xticklabels(names)
    bar.set_label("material")
    panels[0].set_title("Material")

    for ax, (name, cmap_name) in zip(panels[1:], (("Temperature", "inferno"), ("Density", "viridis"))):
        values, field_unit = fields[name]
        image = ax.imshow(grid(values), origin="lower", extent=extent, cmap=cmap_name, interpolation="nearest")
        fig.colorbar(image, ax=ax, orientation="horizontal").set_label(f"{name} [{field_unit}]")
        ax.set_title(name)
    for ax in panels:
        ax.set_xlabel(f"x [{unit}]")
        ax.set_ylabel(f"{'y' if dim == 2 else 'z'} [{unit}]")
        ax.set_facecolor("#dddddd")  # no particle near: a free surface, a void
    fig.savefig(out, format="png", dpi=100)
    print(f"{out}: {run}, t = {time:.6g} s, step {step}, {len(pos)} fluid particles, {where}")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        print(__doc__.strip().splitlines()[2], file=sys.stderr)
        sys.exit(2)
    try:
        main(sys.argv[1], sys.argv[2])
    except (OSError, KeyError, ValueError) as err:
        print(f"render_preview: {sys.argv[1]}: {err}", file=sys.stderr)
        sys.exit(1)
