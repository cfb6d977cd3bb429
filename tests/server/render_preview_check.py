"""server/preview/render_preview.py on the sample snapshots of tests/compat (2-D and 3-D) with Debian's Python:
a PNG of three maps, the 3-D one a slice; exit 3 naming the module when one cannot be imported, 2 for bad
usage, 1 for a file that is not a snapshot.

usage: render_preview_check.py SOURCE_DIR SAMPLES_DIR WORK_DIR
"""
import os
import shutil
import subprocess
import sys

import matplotlib.image

SOURCE, SAMPLES, WORK = sys.argv[1:4]
SCRIPT = os.path.join(SOURCE, "server/preview/render_preview.py")
failures = []


def check(cond, what):
    print("ok   " if cond else "FAIL ", what)
    if not cond:
        failures.append(what)


def render(*args, flags=("-I",)):
    return subprocess.run(["/usr/bin/python3", *flags, SCRIPT, *args], capture_output=True, text=True, timeout=120)


shutil.rmtree(WORK, ignore_errors=True)
os.makedirs(WORK)
for dim, where in (("2d", "2-D"), ("3d", "3-D, slice y = ")):
    out = os.path.join(WORK, f"{dim}.png")
    r = render(os.path.join(SAMPLES, dim, "snapshot_0001.hdf5"), out)
    check(r.returncode == 0, f"{dim}: exit status {r.returncode} {r.stderr.strip()[-300:]}")
    check(where in r.stdout, f"{dim}: drawn as {where!r}: {r.stdout.strip()}")
    with open(out, "rb") as f:
        head = f.read(8)
    check(head == b"\x89PNG\r\n\x1a\n" and os.path.getsize(out) > 20000, f"{dim}: a PNG of {os.path.getsize(out)} bytes")
    image = matplotlib.image.imread(out)
    check(image.shape[1] > 1000 and image[..., :3].std() > 0.1, f"{dim}: {image.shape[1]} x {image.shape[0]} pixels, not blank")

# -S leaves Debian's dist-packages off sys.path: h5py cannot be imported.
r = render(os.path.join(SAMPLES, "2d", "snapshot_0001.hdf5"), os.path.join(WORK, "x.png"), flags=("-I", "-S"))
check(r.returncode == 3 and "h5py is missing (Debian: python3-matplotlib" in r.stderr,
      f"a missing module: exit {r.returncode}, {r.stderr.strip()}")
r = render()
check(r.returncode == 2 and r.stderr.startswith("usage: render_preview.py"), f"no arguments: exit {r.returncode}")
r = render(SCRIPT, os.path.join(WORK, "y.png"))
check(r.returncode == 1 and r.stderr.startswith("render_preview: "), f"not a snapshot: exit {r.returncode}, {r.stderr.strip()}")
check(not os.path.exists(os.path.join(WORK, "x.png")) and not os.path.exists(os.path.join(WORK, "y.png")),
      "no PNG written after a failure")
print(f"{len(failures)} failed" if failures else "passed")
sys.exit(1 if failures else 0)
