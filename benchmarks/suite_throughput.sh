#!/usr/bin/env bash
# Suite throughput at --jobs 1 and --jobs 2, measured side by side, alternating, R times each:
# cases per minute (median), the speed-up ratio, and peak memory (max RSS) per run.
#   benchmarks/suite_throughput.sh [SUITE] [REPEATS]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
suite="${1:-$root/scenes/suites/paper.yaml}"; reps="${2:-3}"
snav="${SNAV_BIN:-$root/build/src/cli/snav}"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
for r in $(seq 1 "$reps"); do
  for j in 1 2; do
    /usr/bin/time -f "%e %M" -o "$tmp/t" "$snav" regress "$suite" --out "$tmp/o$j" --jobs "$j" \
      --render none >/dev/null 2>&1 || true
    n=$(wc -l <"$tmp/o$j/results.jsonl")
    read -r secs kib <"$tmp/t"
    echo "$j $n $secs $kib" >>"$tmp/rows"
  done
done
python3 - "$tmp/rows" <<'PY'
import statistics, sys
rows = [l.split() for l in open(sys.argv[1])]
by = {}
for j, n, s, k in rows:
    by.setdefault(int(j), []).append((int(n), float(s), int(k)))
med = {}
for j, rs in sorted(by.items()):
    cpm = [n / s * 60 for n, s, _ in rs]
    med[j] = statistics.median(cpm)
    rss = statistics.median(k for _, _, k in rs) / 1024
    print(f"--jobs {j}: {rs[0][0]} cases, wall {statistics.median(s for _, s, _ in rs):.1f} s, "
          f"{med[j]:.1f} cases/min (runs: {', '.join(f'{c:.1f}' for c in cpm)}), max RSS {rss:.0f} MiB")
print(f"speed-up --jobs 2 / --jobs 1: {med[2] / med[1]:.2f}x")
PY
