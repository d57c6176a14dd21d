#!/usr/bin/env bash
# Runs the libFuzzer targets of a SNAV_FUZZ build, each from its seed corpus (the bundled
# scenes, suites, robots and the bad-input fixtures), plus the committed crash reproducers.
#   tests/fuzz/run_fuzzers.sh BUILD_DIR [--seconds S] [--target NAME] [--corpus DIR] [--jobs N]
#                             [--runs N --seed S]
# --seconds: per target (default 10); --corpus: where the grown corpus, the logs and any
# crash artifacts are kept (default BUILD_DIR/fuzz-run, emptied first so that a fixed-seed
# run starts from the seeds alone, and kept afterwards: a failure's log and inputs stay
# where its message names them); exit 1 when a target crashed, leaked, timed out (30 s on
# one input) or ran out of memory. Prints each target's executions, coverage and corpus size.
set -uo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
build="${1:?usage: run_fuzzers.sh BUILD_DIR [--seconds S] [--target NAME] [--corpus DIR]}"; shift
build="$(cd "$build" && pwd)" || exit 2
seconds=10; only=""; corpus=""; jobs=1; runs=""; seed=""
while (($#)); do
  case "$1" in
    --seconds) seconds=$2; shift 2 ;;
    --target) only=$2; shift 2 ;;
    --corpus) corpus=$2; shift 2 ;;
    --jobs) jobs=$2; shift 2 ;;
    --runs) runs=$2; shift 2 ;;   # a fixed number of inputs (with --seed: the same ones each time)
    --seed) seed=$2; shift 2 ;;
    *) echo "run_fuzzers.sh: unknown argument $1" >&2; exit 2 ;;
  esac
done
if [[ -z "$corpus" ]]; then
  corpus="$build/fuzz-run"
  [[ -n "$only" ]] && corpus="$corpus/$only"
  rm -rf "$corpus"
fi
mkdir -p "$corpus" && corpus="$(cd "$corpus" && pwd)"
echo "run_fuzzers: corpus, logs and any failing inputs in $corpus"

seeds() {  # seeds TARGET: the seed files of a target, one per line
  case "$1" in
    scene_loader_fuzzer)
      ls "$root"/scenes/*.yaml "$root"/scenes/graph/*.yaml "$root"/scenes/sgraphs_realistic/*.yaml \
         "$root"/tests/cli/bad_input/*.yaml | grep -v 'suite_' ;;
    graph_dump_fuzzer) ls "$root"/scenes/graph/*.yaml "$root"/tests/cli/bad_input/graph_*.yaml ;;
    urdf_importer_fuzzer)
      ls "$root"/models/*.urdf "$root"/models/*/*.urdf "$root"/tests/cli/bad_input/*.urdf ;;
    suite_parser_fuzzer) ls "$root"/scenes/suites/*.yaml "$root"/tests/cli/bad_input/*suite_*.yaml ;;
    results_reader_fuzzer) ls "$root"/tests/cli/bad_input/*_results/results.jsonl "$here"/results/*.jsonl ;;
  esac
}
# The largest input a target is given: bounds each input's cost (the suite target's
# largest seed is 3.8 kB; scenes and URDFs need more room).
max_len_of() {
  case "$1" in
    suite_parser_fuzzer) echo 4096 ;;
    *) echo 16384 ;;
  esac
}
dict_of() {
  case "$1" in
    urdf_importer_fuzzer) echo "$here/urdf.dict" ;;
    suite_parser_fuzzer) echo "$here/suite.dict" ;;
    results_reader_fuzzer) echo "$here/results.dict" ;;
    *) echo "$here/scene.dict" ;;
  esac
}

export LSAN_OPTIONS="suppressions=$here/lsan.supp${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
status=0
for t in scene_loader_fuzzer graph_dump_fuzzer urdf_importer_fuzzer suite_parser_fuzzer \
         results_reader_fuzzer; do
  [[ -n "$only" && "$only" != "$t" ]] && continue
  bin="$build/tests/fuzz/$t"
  [[ -x "$bin" ]] || { echo "run_fuzzers: $bin is not built (configure with -DSNAV_FUZZ=ON, clang)" >&2; exit 2; }
  work="$corpus/$t"; art="$corpus/artifacts/$t"; mkdir -p "$work" "$art"
  seeds "$t" | while read -r f; do cp "$f" "$work/seed_$(basename "$(dirname "$f")")_$(basename "$f")"; done
  # The reproducers of crashes found and fixed: each must now run clean.
  reg="$here/regressions/$t"
  if [[ -d "$reg" ]] && compgen -G "$reg/*" >/dev/null; then
    if ! "$bin" -timeout=30 -rss_limit_mb=3072 "$reg"/* >"$corpus/$t.regressions.log" 2>&1; then
      echo "FAIL $t: a committed reproducer fails again (log: $corpus/$t.regressions.log):"
      tail -30 "$corpus/$t.regressions.log"; status=1
    fi
  fi
  log="$corpus/$t.log"
  fixed=()  # CI: the same inputs every run, so it passes or fails the same way each time
  [[ -n "$runs" ]] && fixed+=(-runs="$runs")
  [[ -n "$seed" ]] && fixed+=(-seed="$seed")
  parallel=()  # libFuzzer's -jobs writes fuzz-<k>.log into the current folder: the corpus's
  ((jobs > 1)) && parallel=(-jobs="$jobs" -workers="$jobs")
  (cd "$corpus" && "$bin" -max_total_time="$seconds" -timeout=30 -rss_limit_mb=3072 \
    -max_len="$(max_len_of "$t")" -dict="$(dict_of "$t")" -artifact_prefix="$art/" -print_final_stats=1 \
    "${fixed[@]}" "${parallel[@]}" "$work") >"$log" 2>&1
  rc=$?
  ((jobs > 1)) && cat "$corpus"/fuzz-*.log >>"$log" 2>/dev/null
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | awk '{s+=$2} END {print s+0}')
  cov=$(grep -oE 'cov: [0-9]+' "$log" | tail -1 | awk '{print $2}')
  ft=$(grep -oE 'ft: [0-9]+' "$log" | tail -1 | awk '{print $2}')
  printf '%-22s %4ss  %9s execs  cov %5s  ft %6s  corpus %5s files  rc %s\n' "$t" "$seconds" \
    "$execs" "${cov:-?}" "${ft:-?}" "$(ls "$work" | wc -l)" "$rc"
  if [[ $rc -ne 0 ]] || compgen -G "$art/*" >/dev/null; then
    echo "FAIL $t: see $log and the inputs in $art"; grep -E 'ERROR|SUMMARY|==[0-9]+==' "$log" | head -20
    for f in "$art"/*; do [[ -e "$f" ]] && echo "  reproduce: $bin $f"; done
    status=1
  fi
done
exit $status
