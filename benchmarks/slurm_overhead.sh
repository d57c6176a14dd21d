#!/usr/bin/env bash
# The Slurm scale-out figures of BENCHMARKS.md: a suite run locally with --jobs 2 against the same suite as 4 Slurm
# shards on a one-node test cluster of this machine (submit to merged results), alternating,
# and each array task's scheduling latency (its start minus the array's submission).
#   benchmarks/slurm_overhead.sh BUILD_DIR [REPEATS] [SUITE...]   (root; Slurm and munge installed)
set -uo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
snav="$(cd "$1" && pwd)/src/cli/snav"; repeats=${2:-2}; shift 2 2>/dev/null || shift
suites=("$@"); ((${#suites[@]})) || suites=("$root/scenes/suites/smoke.yaml" "$root/scenes/suites/paper.yaml")
tmp=$(mktemp -d); chmod 0755 "$tmp"
source "$root/tests/slurm/one_node_cluster.sh"
trap 'cluster_stop; rm -rf "$tmp"' EXIT
cluster_start "$tmp/cluster" || { echo "cluster: $cluster_why" >&2; exit 1; }
now() { date +%s.%N; }
printf '%-8s %6s %10s %10s %7s %18s\n' suite repeat local_s slurm_s ratio "latency med/max s"
for s in "${suites[@]}"; do
  name=$(basename "$s" .yaml)
  for r in $(seq "$repeats"); do
    t0=$(now); "$snav" regress "$s" --out "$tmp/l-$name-$r" --jobs 2 --render none >/dev/null 2>&1; t1=$(now)
    "$snav" regress "$s" --out "$tmp/s-$name-$r" --slurm --shards 4 --render none >/dev/null 2>&1
    cluster_wait_idle 1800; t2=$(now)
    lat=$(python3 - "$tmp/s-$name-$r" <<'PY'
import glob, json, statistics, sys
d = sys.argv[1]
at = json.load(open(d + "/slurm/campaign.json"))["attempts"][0]["submitted_at"]
starts = [float(l.split()[1]) for f in glob.glob(d + "/slurm/task-*.out")
          for l in open(f) if l.startswith("snav-task-start")]
print("%.2f/%.2f" % (statistics.median(starts) - at, max(starts) - at))
PY
)
    awk -v n="$name" -v r="$r" -v a="$t0" -v b="$t1" -v c="$t2" -v l="$lat" \
      'BEGIN { printf "%-8s %6d %10.1f %10.1f %7.2f %18s\n", n, r, b - a, c - b, (c - b) / (b - a), l }'
  done
done
