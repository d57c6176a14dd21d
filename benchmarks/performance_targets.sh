#!/usr/bin/env bash
# Every figure of the performance targets (BENCHMARKS.md, "Targets" and "Growth
# with the building"), one command after another on a quiet machine, each target's baseline
# in the same run:
#   benchmarks/performance_targets.sh OUT [STRESS_RUNS]
# OUT/<name>.txt holds each command's output; OUT/<name>/ its files.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="${1:?usage: benchmarks/performance_targets.sh OUT [STRESS_RUNS]}"; runs="${2:-1000}"
snav="${SNAV_BIN:-$root/build/src/cli/snav}"
bench="$(dirname "$snav")/../../benchmarks"
mkdir -p "$out"
step() {  # step NAME COMMAND...: runs it, keeps its output, says how long it took
  local name="$1"; shift
  echo "== $name: $*" | tee "$out/$name.txt"
  local t0=$SECONDS
  "$@" >>"$out/$name.txt" 2>&1 || echo "(exit $?)" >>"$out/$name.txt"
  echo "   $((SECONDS - t0)) s" | tee -a "$out/$name.txt"
}
uname -a >"$out/machine.txt"; nproc >>"$out/machine.txt"; date -u >>"$out/machine.txt"
for t in 0.1 0.01; do
  step "paper_$t" "$snav" bench "$root/scenes/snav_paper.yaml" --queries 1000 --time "$t" \
    --out "$out/paper_$t"
  step "large_$t" "$snav" bench "$root/scenes/large_building.yaml" --queries 1000 --time "$t" \
    --out "$out/large_$t"
done
# A 256-room grid building (16 x 16, seed 1): quality where walls line up and routes are long.
"$snav" grid --rows 16 --cols 16 --seed 1 -o "$out/grid16.yaml" 2>/dev/null
step grid16_0.1 "$snav" bench "$out/grid16.yaml" --queries 1000 --time 0.1 --out "$out/grid16_0.1"
step growth "$root/benchmarks/growth.sh" "$out/growth"
# The paper's fixed-time protocol (samples per query when every budget is spent).
step paper_protocol "$snav" bench "$root/scenes/snav_paper.yaml" --queries 300 --time 0.1 \
  --full-budget --equal-split --out "$out/paper_protocol"
# plain IRRT* with the paper's SDF checker, against the default contour checker above.
step paper_irrt_sdf "$snav" bench "$root/scenes/snav_paper.yaml" --queries 1000 --time 0.1 \
  --modes irrt --irrt-validity sdf --out "$out/paper_irrt_sdf"
step sim "$bench/snav_bench_sim" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
step render "$bench/snav_bench_render" --benchmark_repetitions=3 --benchmark_min_time=6 \
  --benchmark_report_aggregates_only=true
step suite "$root/benchmarks/suite_throughput.sh" "$root/scenes/suites/paper.yaml" 3
step stress "$snav" stress "$root/scenes/snav_paper.yaml" --runs "$runs" --jobs 2 \
  --render-worst 0 --out "$out/stress"
