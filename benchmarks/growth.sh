#!/usr/bin/env bash
# Growth with the building (BENCHMARKS.md, "Growth with the building"):
#   benchmarks/growth.sh OUT [SIDE ...]      (default sides 4 8 16 32: 16 to 1,024 rooms)
# Stage by stage in one process (build/benchmarks/snav_bench_growth: OUT/growth.{md,csv,svg}),
# then whole commands on the same scenes, median of 5 runs each, with peak memory:
# `snav map` and `snav plan --time 0.1` corner to corner (OUT/commands.md).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="${1:?usage: benchmarks/growth.sh OUT [SIDE ...]}"; shift
sides=("$@"); ((${#sides[@]})) || sides=(4 8 16 32)
build="${SNAV_BUILD_DIR:-$root/build}"
snav="$build/src/cli/snav"
mkdir -p "$out"
"$build/benchmarks/snav_bench_growth" "$out" "${sides[@]}"
# median of the first column over 5 runs, and the largest peak memory (KiB): "SECONDS KIB"
timed() {
  local runs=() mem=0 s m
  for _ in 1 2 3 4 5; do
    /usr/bin/time -o "$out/.time" -f "%e %M" "$@" >/dev/null 2>&1
    read -r s m <"$out/.time"
    runs+=("$s"); ((m > mem)) && mem=$m
  done
  rm -f "$out/.time"
  printf '%s\n' "${runs[@]}" | sort -n | sed -n 3p | tr '\n' ' '; echo "$mem"
}
{
  echo "| rooms | \`snav map\` (peak memory) | \`snav plan --time 0.1\`, corner to corner (peak memory) |"
  echo "|---:|---:|---:|"
  for n in "${sides[@]}"; do
    scene="$out/grid_$n.yaml"
    read -r ms mm < <(timed "$snav" map "$scene")
    read -r ps pm < <(timed "$snav" plan "$scene" --from r0c0 --to "r$((n - 1))c$((n - 1))" --time 0.1)
    echo "| $((n * n)) | $ms s ($((mm / 1024)) MiB) | $ps s ($((pm / 1024)) MiB) |"
  done
} | tee "$out/commands.md"
