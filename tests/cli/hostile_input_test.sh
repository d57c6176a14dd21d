#!/usr/bin/env bash
# Hostile and mistaken use beyond the bad-input table: names that a shell would run, an
# encoder that is missing or dies, results files that are corrupt or from another suite,
# a time budget beside an iteration bound, outputs that are devices or folders. Each check
# reproduces a way the tool once failed.
source "$(dirname "${BASH_SOURCE[0]}")/e2e_lib.sh" "$1" "$2"
suite="$root/scenes/suites/smoke.yaml"
scene="$root/tests/cli/bad_input/two_rooms.yaml"
cd "$tmp"
# A copy of the smoke suite with absolute paths, to edit.
sed "s#\.\./snav_paper.yaml#$root/scenes/snav_paper.yaml#; s#\.\./\.\./models/diffbot.urdf#$root/models/diffbot.urdf#" \
  "$suite" >"$tmp/smoke.yaml"
have_gl=0; "$snav" gl-info >/dev/null 2>&1 && have_gl=1

# No data reaches a shell: a path with an apostrophe and a command in it is just a name.
if ((have_gl)); then
  check quoted-video-path 0 "$snav" run "$scene" --from west --to east --max-time 20 \
    --render "it's" --video "a'b;touch PWNED.mp4"
  [[ -s "$tmp/a'b;touch PWNED.mp4" ]] || fail "the video with an apostrophe in its name was not written"
  [[ ! -e "$tmp/PWNED.mp4" && ! -e "$tmp/PWNED" ]] || fail "a file name was run as a command"
fi

# ffmpeg missing, or dying mid-video: every case keeps its verdict, the media error is
# recorded, and the campaign finishes (results, junit.xml, report), never killed by SIGPIPE.
mkdir -p "$tmp/bin"
printf '#!/bin/sh\nhead -c 1000 >/dev/null\necho "encoder died" >&2\nexit 1\n' >"$tmp/bin/ffmpeg"
chmod +x "$tmp/bin/ffmpeg"
if ((have_gl)); then
  for how in missing dying; do
    path="$tmp/nothing"; [[ $how == dying ]] && path="$tmp/bin:$PATH"
    PATH="$path" "$snav" regress "$suite" --out "$tmp/media_$how" --render all --jobs 2 \
      >"$tmp/out" 2>"$tmp/err"; rc=$?
    [[ $rc -eq 0 ]] || { fail "ffmpeg $how: exit $rc, want 0"; tail -3 "$tmp/err"; }
    [[ $(wc -l <"$tmp/media_$how/results.jsonl") -eq 4 && -s "$tmp/media_$how/junit.xml" && \
       -s "$tmp/media_$how/report/index.html" ]] || fail "ffmpeg $how: the campaign did not finish"
    want="cannot be started"; [[ $how == dying ]] && want="encoder died"
    python3 - "$tmp/media_$how/results.jsonl" "$want" <<'PY' || fail "ffmpeg $how: a drivable case lacks its media error"
import json, sys
for line in open(sys.argv[1]):
    j = json.loads(line)
    if j["status"] != "NoRoute":  # a case without a drivable plan has no video to make
        assert sys.argv[2] in j.get("media_error", ""), (j["case"], j.get("media_error"))
PY
    echo "ok   ffmpeg $how: the campaign finished with its verdicts"
  done
fi

# A results file: 200,000 brackets on one line, or a line of the wrong shape, is refused
# with the file and line, by --resume and by merge, and the folder is left as it was.
check base 0 "$snav" regress "$suite" --out "$tmp/base" --render none --jobs 2
mkdir -p "$tmp/deep"; head -n 1 "$tmp/base/results.jsonl" >"$tmp/deep/results.jsonl"
python3 -c "print('[' * 200000 + ']' * 200000)" >>"$tmp/deep/results.jsonl"
cp "$tmp/deep/results.jsonl" "$tmp/deep.before"
check deep-resume 2 "$snav" regress "$suite" --out "$tmp/deep" --resume --render none
said "deep/results.jsonl:2: result: nests deeper than 32 levels" "deep line named"
cmp -s "$tmp/deep/results.jsonl" "$tmp/deep.before" || fail "a refused resume changed the results"
check deep-merge 2 "$snav" merge "$suite" "$tmp/deep" --out "$tmp/deep_merged"
said "results.jsonl:2: result: nests deeper" "merge names the deep line"
mkdir -p "$tmp/shape"
sed '1s/"pass":true/"pass":"yes"/; 1s/"pass":false/"pass":"yes"/' "$tmp/base/results.jsonl" >"$tmp/shape/results.jsonl"
check shape-resume 2 "$snav" regress "$suite" --out "$tmp/shape" --resume --render none
said "shape/results.jsonl:1: result: \`pass\` is not true or false" "wrong shape named"

# Resuming or merging results of other inputs: another suite's folder is refused; a case
# whose inputs changed (here its seed) is run again, and the message says which.
cp -r "$tmp/base" "$tmp/other"
printf 'name: other\ncases:\n  - {id: only, scene: %s, robot: %s, from: west, to: east, max_time: 20}\n' \
  "$scene" "$root/models/diffbot.urdf" >"$tmp/other.yaml"
check other-suite-resume 2 "$snav" regress "$tmp/other.yaml" --out "$tmp/other" --resume --render none
said "holds a result of case 'door-closes-ahead', which this campaign does not have" \
  "another suite's folder named"
cmp -s "$tmp/other/results.jsonl" "$tmp/base/results.jsonl" || fail "a refused resume changed the results"
sed '0,/^  - id: kitchen-to-lounge/s//  - id: kitchen-to-lounge\n    seed: 7/' "$tmp/smoke.yaml" >"$tmp/reseeded.yaml"
cp -r "$tmp/base" "$tmp/reseed"
check changed-seed-resume 0 "$snav" regress "$tmp/reseeded.yaml" --out "$tmp/reseed" --resume --render none
said "1 result(s) were made from other inputs .*: running them again: kitchen-to-lounge" \
  "resume says which case it reruns"
said "resume: 3 case(s) done, 1 to run" "resume kept the other three"
sed 's/max_time: 150/max_time: 151/' "$tmp/smoke.yaml" >"$tmp/all_changed.yaml"
cp -r "$tmp/base" "$tmp/allc"
check all-changed-resume 2 "$snav" regress "$tmp/all_changed.yaml" --out "$tmp/allc" --resume --render none
said "none of its 4 result(s) was made from this campaign's inputs" "all stale named"
check stale-merge 2 "$snav" merge "$tmp/reseeded.yaml" "$tmp/base" --out "$tmp/stale_merged"
said "case 'kitchen-to-lounge': was run from other inputs than this suite's" \
  "merge refuses a stale result"
[[ ! -e "$tmp/stale_merged" ]] || fail "a refused merge wrote its folder"

# --time with --iterations bounds the query's wall time: 10 million iterations a
# subproblem, 0.5 s in all.
start=$(date +%s.%N)
"$snav" plan "$root/scenes/snav_paper.yaml" --from kitchen --to lounge --iterations 10000000 \
  --time 0.5 --full-budget --json >"$tmp/plan.json" 2>"$tmp/err"
took=$(python3 -c "import sys; print(float(sys.argv[2]) - float(sys.argv[1]))" "$start" "$(date +%s.%N)")
python3 - "$tmp/plan.json" "$took" <<'PY' || fail "--time with --iterations is not a wall-clock bound"
import json, sys
j = json.load(open(sys.argv[1])); took = float(sys.argv[2])
planning = j["seconds"]["total"] if isinstance(j.get("seconds"), dict) else j.get("total_seconds", 0)
assert took < 30, f"plan took {took:.1f} s"
assert any(s.get("wall_limited") for s in j["subproblems"]), "no subproblem says it was cut short"
print(f"ok   --iterations 1e7 --time 0.5 ended in {took:.1f} s (process), wall-limited")
PY

# merge judges every result again: a shard's verdict edited to pass is not carried over.
mkdir -p "$tmp/tampered"
python3 - "$tmp/base/results.jsonl" "$tmp/tampered/results.jsonl" <<'PY'
import json, sys
with open(sys.argv[2], "w") as out:
    for line in open(sys.argv[1]):
        j = json.loads(line)
        if j["case"] == "kitchen-to-lounge":
            j["contacts"], j["pass"], j["failure"] = 5, True, ""
        out.write(json.dumps(j) + "\n")
PY
check tampered-merge 1 "$snav" merge "$suite" "$tmp/tampered" --out "$tmp/tampered_merged"
grep -q 'metric contacts = 5 above max 0' "$tmp/tampered_merged/junit.xml" || fail "merge kept a tampered verdict"

# BIT* with doorway-opening goals once never left its set-up, whatever --time said.
start=$(date +%s)
check bitstar-ends 0 "$snav" plan "$root/scenes/snav_paper.yaml" --from kitchen --to lounge --planner bitstar --time 0.5
(( $(date +%s) - start < 30 )) || fail "bitstar ignored --time"

# Outputs that are devices or folders are refused, never replaced, and leave no .tmp.
check svg-to-folder 2 "$snav" map "$scene" --svg "$tmp/base"
said "is a folder, not a file" "--svg at a folder named"
[[ ! -e "$tmp/base.tmp" ]] || fail "--svg at a folder left a .tmp"
# Never /dev/full itself: a broken build run as root would rename its file over the device
# (one did). A FIFO of our own is the same kind of target, and harmless to lose.
mkfifo "$tmp/a_fifo"
check svg-to-fifo 2 "$snav" map "$scene" --svg "$tmp/a_fifo"
said "a_fifo: is a device or FIFO, not a file" "--svg at a FIFO named"
[[ -p "$tmp/a_fifo" ]] || fail "the FIFO was replaced by a file"
grep -q "^wrote" "$tmp/err" && fail "a refused write said it wrote"
: >"$tmp/a_file"
check out-is-a-file 2 "$snav" regress "$suite" --out "$tmp/a_file" --render none
said "a_file: is a file, not a folder" "--out at a file named"
# A result printed into a full disk is lost: the exit status says so.
"$snav" map "$scene" --json >/dev/full 2>"$tmp/err"; rc=$?
[[ $rc -eq 2 ]] && grep -q "the standard output could not be written" "$tmp/err" \
  || fail "stdout to a full disk: exit $rc"
exit $((fails > 0))
