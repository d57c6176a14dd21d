#!/usr/bin/env bash
# run_fuzzers.sh on a failing target (a stand-in that "crashes" on its corpus): the run must
# fail, and the log and the failing input its message names must still be there after it
# exits (they were once in a temporary folder, deleted before anyone could read them).
set -uo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fails=0
fail() { echo "FAIL $*"; fails=$((fails + 1)); }
mkdir -p "$tmp/build/tests/fuzz"
fake="$tmp/build/tests/fuzz/suite_parser_fuzzer"
cat >"$fake" <<'FAKE'
#!/usr/bin/env bash
# Replaying files (the committed reproducers): clean. Fuzzing: one crash, as libFuzzer
# reports and keeps it.
prefix=""; for a in "$@"; do [[ "$a" == -artifact_prefix=* ]] && prefix=${a#-artifact_prefix=}; done
[[ -z "$prefix" ]] && exit 0
echo "==42==ERROR: libFuzzer: deadly signal" >&2
echo "stat::number_of_executed_units: 7" >&2
printf 'cases: [' >"${prefix}crash-0123"
exit 1
FAKE
chmod +x "$fake"
"$here/run_fuzzers.sh" "$tmp/build" --target suite_parser_fuzzer --seconds 1 --runs 10 --seed 1 \
  >"$tmp/out" 2>&1
rc=$?
cat "$tmp/out"
[[ $rc -eq 1 ]] || fail "a crashing target: exit $rc, want 1"
log=$(sed -nE 's/^FAIL suite_parser_fuzzer: see ([^ ]+) and the inputs in ([^ ]+)$/\1/p' "$tmp/out")
art=$(sed -nE 's/^FAIL suite_parser_fuzzer: see ([^ ]+) and the inputs in ([^ ]+)$/\2/p' "$tmp/out")
[[ -n "$log" && -n "$art" ]] || fail "the failure names no log and inputs"
[[ -s "$log" ]] || fail "the log it names ($log) is gone"
grep -q "deadly signal" "$log" 2>/dev/null || fail "the log it names does not hold the report"
[[ -s "$art/crash-0123" ]] || fail "the failing input ($art/crash-0123) is gone"
[[ "$log" == "$tmp/build/"* ]] || fail "the log is not under the build folder: $log"
grep -q "reproduce: $fake $art/crash-0123" "$tmp/out" || fail "no command to reproduce the crash"
# A second run starts afresh: the fixed-seed run sees the seeds alone, not the last corpus.
touch "$tmp/build/fuzz-run/suite_parser_fuzzer/stale-input"
"$here/run_fuzzers.sh" "$tmp/build" --target suite_parser_fuzzer --seconds 1 >/dev/null 2>&1
[[ ! -e "$tmp/build/fuzz-run/suite_parser_fuzzer/stale-input" ]] || fail "a new run kept the last run's corpus"
((fails == 0)) && echo "ok   a failing fuzz run keeps its log and inputs"
exit $((fails > 0))
