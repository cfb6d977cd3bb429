#!/usr/bin/env bash
# Memory per particle of the 3-D throughput box (bench/README.md) at 32³ and 64³, one thread, after a few steps:
# heap bytes by component from the containers' capacities (disph-throughput --memory) and the peak resident
# set minus that of a 4³ box (the program itself), both divided by N. Prints a Markdown table.
#
#   bench/memory.sh [extra disph-throughput options, e.g. --kernel cubic-spline --h-factor 1.14]
#
# EXE names the disph-throughput binary (default build/bench/disph-throughput).
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
exe=${EXE:-$root/build/bench/disph-throughput}
sides=(32 64)

# "N rss_B/p" of the run's result line, then its "memory <B/particle> <component>" lines.
run() { "$exe" --n-side "$1" --threads 1 --steps 2 --repeats 1 --memory "${@:2}"; }
rss_total() { awk 'NR == 1 { printf "%.0f", $4 * $12 }' <<<"$1"; }

base_out=$(run 4 "$@")
base=$(rss_total "$base_out")
declare -A out
for n in "${sides[@]}"; do out[$n]=$(run "$n" "$@"); done

components=$(sed -n 's/^memory *[0-9.]* //p' <<<"${out[${sides[0]}]}")
printf '| component [B/particle] |'; for n in "${sides[@]}"; do printf ' %s³ |' "$n"; done; echo
printf '|---|'; for _ in "${sides[@]}"; do printf -- '---|'; done; echo
while IFS= read -r c; do
  printf '| %s |' "$c"
  for n in "${sides[@]}"; do
    printf ' %s |' "$(awk -v c="$c" '$1 == "memory" { name = $3; for (k = 4; k <= NF; ++k) name = name " " $k; if (name == c) print $2 }' <<<"${out[$n]}")"
  done
  echo
done <<<"$components"
printf '| peak RSS − RSS of 4³ |'
for n in "${sides[@]}"; do
  printf ' %s |' "$(awk -v base="$base" 'NR == 1 { printf "%.1f", ($4 * $12 - base) / $4 }' <<<"${out[$n]}")"
done
echo
