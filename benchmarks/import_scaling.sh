#!/usr/bin/env bash
# Import time and peak memory against input size (BENCHMARKS.md, "Import time against input
# size"): occupancy maps (all free, and a grid of 4 m rooms), BIM walls JSON and iS-Graphs
# CSV of a grid of rooms, each at 1x, 2x, 4x and 8x the input, imported RUNS times; prints
# one row a size with the median wall time, CPU time (user + sys) and peak RSS.
#   benchmarks/import_scaling.sh SNAV WORK [RUNS] [KINDS...]
# KINDS: free-map rooms-map bim csv (default all). Inputs are generated into WORK.
set -euo pipefail
snav=$(realpath "$1"); work=$2; runs=${3:-3}; shift $(( $# < 3 ? $# : 3 ))
kinds=("$@"); ((${#kinds[@]})) || kinds=(free-map rooms-map bim csv)
gen="$(dirname "$(realpath "${BASH_SOURCE[0]}")")/import_inputs.py"
mkdir -p "$work"

median() { sort -g | awk '{v[NR]=$1} END {print v[int((NR+1)/2)]}'; }

measure() {  # label input
  local label=$1 input=$2 wall=() cpu=() rss=()
  for ((r = 0; r < runs; ++r)); do
    /usr/bin/time -f "%e %U %S %M" -o "$work/time" "$snav" import "$input" -o "$work/out.yaml" \
      --svg "$work/out.svg" >/dev/null 2>"$work/err" || { echo "$label: failed: $(tail -1 "$work/err")"; return; }
    read -r e u s m <"$work/time"
    wall+=("$e"); cpu+=("$(awk -v u="$u" -v s="$s" 'BEGIN {printf "%.2f", u + s}')"); rss+=("$m")
  done
  printf '| %s | %s s | %s s | %s MB |\n' "$label" \
    "$(printf '%s\n' "${wall[@]}" | median)" "$(printf '%s\n' "${cpu[@]}" | median)" \
    "$(($(printf '%s\n' "${rss[@]}" | median) / 1024))"
}

for kind in "${kinds[@]}"; do
  case $kind in
    free-map | rooms-map)
      for n in 1414 2000 2828 4000; do  # 2, 4, 8 and 16 million cells
        [[ -f "$work/$kind$n/map.yaml" ]] || python3 "$gen" "$kind" "$n" "$work/$kind$n"
        measure "$kind $n x $n" "$work/$kind$n/map.yaml"
      done ;;
    bim | csv)
      for n in 18 25 35 50; do  # about 1,250, 2,500, 5,000 and 10,000 elements
        f="$work/$kind$n.${kind/bim/json}"
        [[ -f "$f" ]] || python3 "$gen" "$kind" "$n" "$n" "$f"
        if [[ $kind == bim ]]; then count=$(grep -c '"type"' "$f"); else count=$(($(wc -l <"$f") - 1)); fi
        measure "$kind $n x $n rooms, $count elements" "$f"
      done ;;
  esac
done
