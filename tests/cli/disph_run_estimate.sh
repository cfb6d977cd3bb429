#!/usr/bin/env bash
# disph-run --estimate: JSON on stdout and exit 0 without running; the exact particle count and, for a scene at
# rest (constant dt), the run's step count within one step; bad input exits 2 with the pointer.
# Usage: disph_run_estimate.sh DISPH_RUN SOURCE_DIR WORK_DIR
set -uo pipefail
run="$1"; src="$2"; work="$3"
py=/usr/bin/python3
spec="$src/schemas/examples/uniform-pressure-2d.json"
small=(--set /regions/0/spacing=100 --set /stop/time=0.2 --set /output/interval=0.05 --threads 1)
rm -rf "$work"; mkdir -p "$work"
failures=0; passed=0
check() {  # check NAME CONDITION...
  local name="$1"; shift
  if "$@"; then passed=$((passed + 1)); else echo "FAIL: $name"; failures=$((failures + 1)); fi
}

"$run" "$spec" "${small[@]}" --estimate >"$work/estimate.json" 2>"$work/err.txt"; code=$?
check "--estimate exits 0" test $code -eq 0
check "--estimate writes nothing on stderr" test ! -s "$work/err.txt"
check "--estimate runs nothing" test -z "$(ls "$work" | grep -v -e estimate.json -e err.txt)"
"$run" "$spec" "${small[@]}" --out "$work/run" --quiet; code=$?
check "the run exits 0" test $code -eq 0
check "estimate: every field, exact particles, steps within one of the run at rest" "$py" - "$work/estimate.json" "$work/run/run.json" <<'PY'
import json, sys
e, r = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
for k in ("particles", "steps", "particle_steps", "memory_bytes", "wall_seconds", "cpu_seconds",
          "cost_per_particle_step", "limiter", "dt", "threads", "model_version"):
    assert k in e, k
assert e["particles"] == r["particles"], (e["particles"], r["particles"])
assert abs(e["steps"] - r["steps"]) <= 1 and r["steps"] > 20, (e["steps"], r["steps"])
assert e["particle_steps"] == e["particles"]["fluid"] * e["steps"]
assert e["limiter"] == "cfl" and e["threads"] == 1
u = e["if_rebuilt_every_step"]
assert u["cpu_seconds"] > e["cpu_seconds"] and u["cost_per_particle_step"] > e["cost_per_particle_step"], u
PY

"$run" "$spec" --estimate --set /numerics/preset=coarse >"$work/out.txt" 2>"$work/err.txt"; code=$?
check "bad preset: exit 2 (got $code)" test $code -eq 2
check "bad preset: one line naming /numerics/preset" test "$(grep -c /numerics/preset "$work/err.txt")" -eq 1 -a "$(wc -l <"$work/err.txt")" -eq 1
"$run" "$spec" --estimate --out "$work/x" >"$work/out.txt" 2>"$work/err.txt"; code=$?
check "--estimate with --out: exit 2 (got $code)" test $code -eq 2
"$run" "$spec" >"$work/out.txt" 2>"$work/err.txt"; code=$?
check "no --out and no --estimate: exit 2 (got $code)" test $code -eq 2

echo "disph-run --estimate: $passed passed, $failures failed"
test "$failures" -eq 0
