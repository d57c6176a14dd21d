#!/usr/bin/env bash
# End-to-end checks of `snav stress`: a small campaign passes, is reproducible from
# its seed, resumes, and refuses bad arguments.
source "$(dirname "${BASH_SOURCE[0]}")/e2e_lib.sh" "$1" "$2"
paper="$root/scenes/snav_paper.yaml"
check stress 0 "$snav" stress "$paper" --runs 4 --seed 5 --closures 1 --jobs 2 --render-worst 0 --out "$tmp/a"
grep -q "^success where a route existed" "$tmp/out" || fail "stress prints its summary"
grep -q "^contacts  *0$" "$tmp/out" || fail "stress: contacts must be zero"
grep -q "^crashes  *0$" "$tmp/out" || fail "stress: crashes must be zero"
python3 -c "
import json; s = json.load(open('$tmp/a/summary.json'))['summary']
assert s['runs'] == 4 and s['replans'] >= 1, s" || fail "summary.json: $(cat "$tmp/a/summary.json")"
[[ -s "$tmp/a/junit.xml" && -s "$tmp/a/report/index.html" ]] || fail "stress writes junit and report"
# The same seed, the same campaign (here with one job: results do not depend on it).
check stress-again 0 "$snav" stress "$paper" --runs 4 --seed 5 --closures 1 --jobs 1 --render-worst 0 --out "$tmp/b"
diff <(strip_wall "$tmp/a/results.jsonl") <(strip_wall "$tmp/b/results.jsonl") >/dev/null \
  || fail "a stressed campaign is not reproducible from its seed"
# Another seed, other runs.
check stress-other-seed 0 "$snav" stress "$paper" --runs 4 --seed 6 --closures 1 --render-worst 0 --out "$tmp/c"
! diff -q <(strip_wall "$tmp/a/results.jsonl") <(strip_wall "$tmp/c/results.jsonl") >/dev/null \
  || fail "another seed gave the same runs"
# Resume of a finished campaign runs nothing and keeps every result.
check stress-resume 0 "$snav" stress "$paper" --runs 4 --seed 5 --closures 1 --render-worst 0 --out "$tmp/a" --resume
grep -q "resume: 4 case(s) done, 0 to run" "$tmp/err" || fail "resume reran stressed runs"
# --json: the summary as numbers, the same as summary.json's (it once gave the printed text).
check stress-json 0 "$snav" stress "$paper" --runs 4 --seed 5 --closures 1 --render-worst 0 --out "$tmp/a" --resume --json
python3 -c "
import json, sys
d = json.load(open('$tmp/out'))['summary']
f = json.load(open('$tmp/a/summary.json'))['summary']
assert d == f, (d, f)
assert type(d['runs']) is int and d['runs'] == 4, d
assert isinstance(d['success_when_route_existed'], (int, float)), d
assert all(type(v) in (int, float) for k, v in d['replan_s'].items()), d" \
  || fail "stress --json: its summary is not summary.json's numbers: $(head -c 600 "$tmp/out")"
check stress-bad-runs 2 "$snav" stress "$paper" --runs 0 --out "$tmp/bad"
check stress-bad-near 2 "$snav" stress "$paper" --near 3 --near-max 1 --out "$tmp/bad"
check stress-bad-scene 2 "$snav" stress "$tmp/none.yaml" --out "$tmp/bad"
[[ ! -e "$tmp/bad" ]] || fail "refused stress arguments wrote output"
exit $((fails > 0))
