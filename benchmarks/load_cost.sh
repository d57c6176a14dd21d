#!/usr/bin/env bash
# Time and peak memory of reading inputs of 1x to 8x size (benchmarks/load_inputs.py): a
# room of many corners loaded (snav_bench_input_cost scene), mapped (`snav map`) and planned
# in (`snav plan --from 1 --to 2 --time 0.1`), and a path file read in each format
# (snav_bench_input_cost path). Each figure is the median of --runs runs under
# /usr/bin/time -v: wall seconds and maximum resident set size. Prints a Markdown table.
#   benchmarks/load_cost.sh BUILD_DIR WORK_DIR [--runs N] [--scales 1,2,4,8] [--timeout S]
#                           [--corners N] [--only REGEX]
# 1x is a room of --corners (1,000) sawtooth corners and paths of 8,000 waypoints.
# SNAV=... and BENCH=... run other binaries (an older build, for a before/after table).
set -uo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
build="${1:?usage: load_cost.sh BUILD_DIR WORK_DIR [--runs N] [--scales 1,2,4,8]}"
work="${2:?usage: load_cost.sh BUILD_DIR WORK_DIR}"; shift 2
runs=5; scales=1,2,4,8; limit=600; only=""; corners=1000
while (($#)); do
  case "$1" in
    --runs) runs=$2; shift 2 ;;
    --scales) scales=$2; shift 2 ;;
    --timeout) limit=$2; shift 2 ;;
    --only) only=$2; shift 2 ;;  # a regex of the rows to run (scene|map|plan|path)
    --corners) corners=$2; shift 2 ;;
    *) echo "load_cost.sh: unknown argument $1" >&2; exit 2 ;;
  esac
done
snav="${SNAV:-$build/src/cli/snav}"
bench="${BENCH:-$build/benchmarks/snav_bench_input_cost}"
export SNAV_MAX_INPUT_MB=64  # the 8x Nav2 echo is 15 MB, near the default 16 MiB limit
python3 "$here/load_inputs.py" "$work" --scales "$scales" --corners "$corners" || exit 2

# measure LABEL CMD...: the medians of wall seconds and max RSS (MB) over the runs.
measure() {
  local label=$1; shift
  [[ -n "$only" && ! "$label" =~ $only ]] && return
  local t=() m=() k out
  for ((k = 0; k < runs; k++)); do
    /usr/bin/time -v -o "$work/time.txt" timeout "$limit" "$@" >/dev/null 2>&1
    out=$(cat "$work/time.txt")
    if grep -q 'Exit status: [^0]' <<<"$out"; then
      printf '| %s | %s | failed or over %s s |\n' "$label" "$size" "$limit"; return
    fi
    t+=("$(awk -F': ' '/Elapsed \(wall clock\)/ {n = split($2, p, ":"); s = 0;
            for (i = 1; i <= n; i++) s = s * 60 + p[i]; print s}' <<<"$out")")
    m+=("$(awk -F': ' '/Maximum resident set size/ {printf "%.1f", $2 / 1024}' <<<"$out")")
  done
  local tm mm
  tm=$(printf '%s\n' "${t[@]}" | sort -g | awk '{a[NR] = $1} END {print a[int((NR + 1) / 2)]}')
  mm=$(printf '%s\n' "${m[@]}" | sort -g | awk '{a[NR] = $1} END {print a[int((NR + 1) / 2)]}')
  printf '| %s | %s | %s s | %s MB |\n' "$label" "$size" "$tm" "$mm"
}

echo "| what | input | time | peak RSS |"
echo "|---|---|---:|---:|"
for s in ${scales//,/ }; do
  room="$work/room_${s}x.yaml"
  size="$((s * corners + 3)) corners"
  measure "scene load" "$bench" scene "$room"
  measure "snav map" "$snav" map "$room"
  measure "snav plan --time 0.1" "$snav" plan "$room" --from 1 --to 2 --time 0.1
done
for s in ${scales//,/ }; do
  for ext in yaml json csv; do
    f="$work/path_${s}x.$ext"
    size="${s}x: $(du -k "$f" | awk '{printf "%.1f MB", $1 / 1024}')"
    measure "path file, $ext" "$bench" path "$f"
  done
done
