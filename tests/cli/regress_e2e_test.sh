#!/usr/bin/env bash
# End-to-end checks of `snav regress` and `snav merge`: a passing suite against its
# committed baseline, a made-up regression (a bound, a baseline value) failing with the right
# JUnit message and media in the report, kill and --resume, shards merged, bad input, and the
# HTML report rendered by headless Chromium.
source "$(dirname "${BASH_SOURCE[0]}")/e2e_lib.sh" "$1" "$2"
# The case lines of A and B are equal, in order, wall-clock times aside.
same_results() { diff <(strip_wall "$1") <(strip_wall "$2") >/dev/null; }
suite="$root/scenes/suites/smoke.yaml"
base="$root/scenes/suites/smoke.baseline"
# A copy of the smoke suite that can be edited, with absolute paths.
sed "s#\.\./snav_paper.yaml#$root/scenes/snav_paper.yaml#; s#\.\./\.\./models/diffbot.urdf#$root/models/diffbot.urdf#" \
  "$suite" >"$tmp/smoke.yaml"

check regress 0 "$snav" regress "$suite" --out "$tmp/reg" --jobs 2 --baseline "$base"
grep -q "^4 passed, 0 failed" "$tmp/out" || fail "regress summary: $(cat "$tmp/out")"
grep -q 'tests="4" failures="0" errors="0"' "$tmp/reg/junit.xml" || fail "junit of a passing suite"
grep -q ' 4/4 ' "$tmp/err" || fail "progress shows counts"
[[ -s "$tmp/reg/report/index.html" ]] || fail "no report"
[[ ! -e "$tmp/reg/report/media" ]] || fail "passing cases are not rendered under --render failures"

# The baseline rewritten from a second run equals the committed one: the suite repeats exactly.
cp "$base" "$tmp/smoke.baseline"
check update-baseline 0 "$snav" regress "$suite" --out "$tmp/reg_up" --jobs 1 --render none \
  --baseline "$tmp/smoke.baseline" --update-baseline
diff -u "$base" "$tmp/smoke.baseline" || fail "a rerun changed the baseline"
same_results "$tmp/reg/results.jsonl" "$tmp/reg_up/results.jsonl" || fail "--jobs 1 and --jobs 2 differ"

# A baseline value moved: the case fails, naming the metric, the value, the baseline, the tolerance.
sed 's/^kitchen-to-lounge planned_length_m .*/kitchen-to-lounge planned_length_m 15.0/' "$base" >"$tmp/moved.baseline"
check baseline-regression 1 "$snav" regress "$suite" --out "$tmp/reg_moved" --render none --baseline "$tmp/moved.baseline"
grep -q 'failure message="metric planned_length_m = [0-9.]*, baseline 15.0 (tolerance abs 0 + rel 0.02)"' \
  "$tmp/reg_moved/junit.xml" || { fail "junit names the baseline metric"; cat "$tmp/reg_moved/junit.xml"; }

# A tightened bound: exit 1, the JUnit message, and the failed case's media in the report.
sed 's/cross_track_error_m.max: {max: 0.15}/cross_track_error_m.max: {max: 0.001}/' "$tmp/smoke.yaml" >"$tmp/tight.yaml"
check bound-regression 1 "$snav" regress "$tmp/tight.yaml" --out "$tmp/reg_tight" --jobs 2
grep -q 'failure message="metric cross_track_error_m.max = .* above max 0.001"' "$tmp/reg_tight/junit.xml" \
  || { fail "junit names the metric and the bound"; cat "$tmp/reg_tight/junit.xml"; }
media="$tmp/reg_tight/report/media/kitchen-to-lounge"
[[ -s "$media/plan.svg" ]] || fail "failed case has no plan drawing"
if "$snav" gl-info >/dev/null 2>&1; then
  [[ -s "$media/summary.png" && -s "$media/run.mp4" ]] || fail "failed case has no summary image and video"
  grep -q 'src="media/kitchen-to-lounge/run.mp4"' "$tmp/reg_tight/report/index.html" || fail "report links the video"
fi

# Killed mid-run (SIGKILL after its first finished case), then resumed: the same results as
# one whole run, and the finished case is not run again.
( "$snav" regress "$suite" --out "$tmp/reg_kill" --jobs 1 --render none --baseline "$base" >/dev/null 2>&1 & echo $! >"$tmp/pid"; wait ) 2>/dev/null &
for _ in $(seq 1 600); do
  [[ -s "$tmp/reg_kill/results.jsonl" ]] && break; sleep 0.02
done
kill -9 "$(cat "$tmp/pid")" 2>/dev/null; wait 2>/dev/null
done_before=$(wc -l <"$tmp/reg_kill/results.jsonl")
echo "     killed after $done_before of 4 cases"
[[ $done_before -lt 4 ]] || fail "the kill came after the run had finished"
check resume-after-kill 0 "$snav" regress "$suite" --out "$tmp/reg_kill" --resume --jobs 1 --render none --baseline "$base"
grep -q "resume: $done_before case(s) done, $((4 - done_before)) to run" "$tmp/err" \
  || { fail "resume reran finished cases"; cat "$tmp/err"; }
same_results "$tmp/reg/results.jsonl" "$tmp/reg_kill/results.jsonl" || fail "kill + resume differs from a whole run"
# A line cut off by a kill is dropped and its case run again.
mkdir -p "$tmp/reg_cut"; head -n 1 "$tmp/reg/results.jsonl" >"$tmp/reg_cut/results.jsonl"
printf '{"case": "lab-to-off' >>"$tmp/reg_cut/results.jsonl"
check resume-cut-line 0 "$snav" regress "$suite" --out "$tmp/reg_cut" --resume --jobs 1 --render none --baseline "$base"
grep -q "dropped 1 cut-off line" "$tmp/err" || fail "resume says it dropped the cut line"
same_results "$tmp/reg/results.jsonl" "$tmp/reg_cut/results.jsonl" || fail "resume after a cut line differs"

# Two shards merged equal one unsharded run; a missing shard is reported, not hidden.
check shard0 0 "$snav" regress "$suite" --out "$tmp/s0" --shard 0/2 --render none --baseline "$base"
check shard1 0 "$snav" regress "$suite" --out "$tmp/s1" --shard 1/2 --render none --baseline "$base"
check merge 0 "$snav" merge "$suite" "$tmp/s0" "$tmp/s1" --out "$tmp/merged"
same_results "$tmp/reg/results.jsonl" "$tmp/merged/results.jsonl" || fail "merged shards differ from a whole run"
grep -q 'tests="4" failures="0" errors="0"' "$tmp/merged/junit.xml" || fail "merged junit"
check merge-missing-shard 1 "$snav" merge "$suite" "$tmp/s0" --out "$tmp/merged_part"
grep -q 'errors="2"' "$tmp/merged_part/junit.xml" || fail "a missing case is an error in junit"
grep -q "2 missing" "$tmp/out" || fail "merge says what is missing"
check merge-overlapping 2 "$snav" merge "$suite" "$tmp/s0" "$tmp/reg" --out "$tmp/merged_bad"
grep -q "the shards overlap" "$tmp/err" || fail "overlapping shards named"
check merge-wrong-suite 2 "$snav" merge "$root/scenes/suites/paper.yaml" "$tmp/s0" --out "$tmp/merged_bad2"
[[ ! -e "$tmp/merged_bad2" ]] || fail "a refused merge wrote its folder"

# Bad input: exit 2, the file and line named, nothing written.
printf 'cases:\n  - {id: a, scene: x.yaml, from: kitchen, to: lounge}\n  - {id: a, scene: x.yaml, from: lab, to: office}\n' >"$tmp/bad_suite.yaml"
check bad-suite 2 "$snav" regress "$tmp/bad_suite.yaml" --out "$tmp/reg_bad"
grep -q "bad_suite.yaml:3: case 'a': duplicate case id" "$tmp/err" || { fail "bad suite names the line"; cat "$tmp/err"; }
sed 's/block: \[109\]/block: [977]/' "$tmp/smoke.yaml" >"$tmp/bad_door.yaml"
check bad-doorway 2 "$snav" regress "$tmp/bad_door.yaml" --out "$tmp/reg_bad_door"
grep -q "bad_door.yaml:[0-9]*: case 'lounge-cut-off': \`block\` names doorway 977" "$tmp/err" || { fail "bad doorway named"; cat "$tmp/err"; }
[[ ! -e "$tmp/reg_bad_door" ]] || fail "a refused suite wrote its folder"
check bad-render 2 "$snav" regress "$suite" --out "$tmp/reg_bad_r" --render sometimes
check bad-shard 2 "$snav" regress "$suite" --out "$tmp/reg_bad_s" --shard 2/2
check update-without-baseline 2 "$snav" regress "$suite" --out "$tmp/reg_bad_u" --update-baseline

# The report renders in headless Chromium: its script ran and every image loaded.
chrome=$(command -v chromium || command -v chromium-browser || command -v google-chrome || true)
if [[ -z "$chrome" ]]; then
  echo "skip chromium: not installed (./snav test installs it)"
else
  timeout 120 "$chrome" --headless --no-sandbox --disable-gpu --disable-dev-shm-usage \
    --disable-background-networking --no-first-run --user-data-dir="$tmp/chrome" \
    --virtual-time-budget=5000 --dump-dom "file://$tmp/reg_tight/report/index.html" \
    >"$tmp/dom.html" 2>"$tmp/chrome.err"
  grep -q 'data-rendered="yes"' "$tmp/dom.html" || { fail "chromium did not render the report"; tail -5 "$tmp/chrome.err"; }
  images=$(grep -o 'data-images="[0-9]*/[0-9]*"' "$tmp/dom.html" | grep -o '[0-9]*/[0-9]*')
  [[ -n "$images" && "${images%/*}" == "${images#*/}" && "${images%/*}" -ge 1 ]] || fail "report images loaded: $images"
  grep -q 'kitchen-to-lounge' "$tmp/dom.html" || fail "the rendered report lists the failed case"
  echo "ok   chromium rendered the report (images $images)"
fi
exit $((fails > 0))
