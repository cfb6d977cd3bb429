#!/usr/bin/env bash
# Real snapshots of a shipped example scene, opened with yt (yt_load.py) and, where pvpython is installed,
# with ParaView's XDMF reader.
# Usage: yt_snapshots.sh DISPH_RUN SOURCE_DIR WORK_DIR SPEC [disph-run --set options...]
set -uo pipefail
run="$1"; src="$2"; work="$3"; spec="$4"; shift 4
py=/usr/bin/python3  # Debian's interpreter, which has python3-yt; never a python3 found first on PATH
rm -rf "$work"; mkdir -p "$work"

if ! "$py" -c "import yt" 2>/dev/null; then
  echo "FAIL: $py cannot import yt: install Debian's python3-yt (scripts/install-deps does)"
  exit 1
fi

"$run" "$src/schemas/examples/$spec" --out "$work/out" --quiet "$@" || { echo "FAIL: disph-run exited $?"; exit 1; }
snapshot=$(ls "$work"/out/snapshot_*.hdf5 | tail -n 1)
status=0
"$py" "$src/tests/compat/check_snapshot.py" "$work/out" || status=1
"$py" "$src/tests/compat/yt_load.py" "$snapshot" "$work/png" || status=1

if command -v pvpython >/dev/null; then
  pvpython - "$work/out/snapshots.xmf" "$(ls "$work"/out/snapshot_*.hdf5 | wc -l)" <<'PY' || status=1
import sys
from paraview.simple import XDMFReader
reader = XDMFReader(FileNames=[sys.argv[1]])
reader.UpdatePipeline()
steps = list(reader.TimestepValues) if reader.TimestepValues else [0.0]
points = reader.GetDataInformation().GetNumberOfPoints()
print(f"ParaView XDMF reader: {len(steps)} time steps, {points} points")
if len(steps) != int(sys.argv[2]) or points == 0:
    print("FAIL: ParaView's XDMF reader does not see every snapshot")
    sys.exit(1)
PY
else
  echo "SKIP ParaView XDMF reader: pvpython is not installed"
fi
exit $status
