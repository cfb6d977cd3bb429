#!/usr/bin/env bash
# Speed/accuracy trade-off (issue 5): the sweep of bench/accuracy/sweep.py (every case, series and
# level, plus the presets of presets.json), then docs/accuracy.md and the Pareto plots from the CSV.
# About 40 CPU minutes, two one-thread runs at a time; finished runs are kept (runs/accuracy/).
#
#   bench/accuracy/run.sh                 sweep, then the report (docs/accuracy.{csv,md}, docs/accuracy-*.png)
#   bench/accuracy/run.sh --report-only   the report from docs/accuracy.csv
#   bench/accuracy/run.sh --quick DIR     one tiny case into DIR (the harness test, tests/bench)
# BUILD_DIR selects the build directory (default build/), which needs disph-run and disph-accuracy-case.
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
build="${BUILD_DIR:-$root/build}"
py=/usr/bin/python3
case "${1:-}" in
  --report-only)
    "$py" "$root/bench/accuracy/report.py" ;;
  --quick)
    out="${2:?--quick needs an output directory}"
    "$py" "$root/bench/accuracy/sweep.py" --quick --build "$build" --csv "$out/accuracy.csv" --out "$out/runs"
    "$py" "$root/bench/accuracy/report.py" --csv "$out/accuracy.csv" --docs "$out" --command "bench/accuracy/run.sh --quick $out" ;;
  "")
    "$py" "$root/bench/accuracy/sweep.py" --presets --build "$build"
    "$py" "$root/bench/accuracy/report.py" ;;
  *)
    echo "usage: bench/accuracy/run.sh [--report-only | --quick DIR]" >&2; exit 2 ;;
esac
