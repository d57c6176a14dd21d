#!/usr/bin/env bash
# Slurm campaigns on a real one-node cluster (label slurm): the smoke suite through
# `snav regress --slurm` as 4 shards equals a local run; then one array task is cancelled
# mid-run (scancel of its index, after its first case) and the finish job's resubmission
# completes the campaign with no case lost or run twice; a stress campaign likewise. Skips (exit 77) without root or
# without the Slurm and munge packages; stops every daemon it started, also on failure.
source "$(dirname "${BASH_SOURCE[0]}")/../cli/e2e_lib.sh" "$1" "$2"
source "$(dirname "${BASH_SOURCE[0]}")/one_node_cluster.sh"
for b in munged slurmctld slurmd sbatch squeue scancel sinfo; do
  command -v "$b" >/dev/null || [[ -x /usr/sbin/$b ]] ||
    { echo "skip: $b is not installed (Debian: slurmctld slurmd slurm-client munge)"; exit 77; }
done
[[ $(id -u) -eq 0 ]] || { echo "skip: a test cluster needs root (munged runs as munge)"; exit 77; }
trap 'cluster_stop; rm -rf "$tmp"' EXIT
chmod 0755 "$tmp"  # munged (user munge) walks through it to its folder
cluster_start "$tmp/cluster" || { fail "the test cluster did not come up: $cluster_why"; exit 1; }
echo "ok   one-node cluster up: $(sinfo -h -o '%N %c CPUs %T')"
suite="$root/scenes/suites/smoke.yaml"

check local 0 "$snav" regress "$suite" --out "$tmp/local" --jobs 2 --render none
check submit 0 "$snav" regress "$suite" --out "$tmp/slurm" --slurm --shards 4 --render none
grep -q "array job [0-9]* (shards 0,1,2,3), finish job [0-9]*" "$tmp/out" || fail "submit prints the job ids: $(cat "$tmp/out")"
cluster_wait_idle 300 || fail "the campaign did not end within 300 s"
same() { diff <(strip_wall "$1") <(strip_wall "$2") >/dev/null; }
same "$tmp/local/results.jsonl" "$tmp/slurm/results.jsonl" || fail "4 Slurm shards differ from the local run"
grep -q 'tests="4" failures="0" errors="0"' "$tmp/slurm/junit.xml" || fail "merged junit"
[[ -s "$tmp/slurm/report/index.html" ]] || fail "no merged report"
check status 0 "$snav" regress --status "$tmp/slurm"
grep -q "4 results, 4/4 shards complete; merged" "$tmp/out" || fail "status: $(cat "$tmp/out")"

# Cancel one task mid-run: 2 shards of 2 cases; shard 1 (lab-to-office, then the long
# door-closes-ahead run) is cancelled once its first case is written.
check submit-2 0 "$snav" regress "$suite" --out "$tmp/cancel" --slurm --shards 2 --render none
array=$(grep -o 'array job [0-9]*' "$tmp/out" | head -1 | awk '{print $3}')
for _ in $(seq 1500); do
  [[ -s "$tmp/cancel/shards/1/results.jsonl" ]] && break; sleep 0.05
done
scancel "${array}_1"
first=$(wc -l <"$tmp/cancel/shards/1/results.jsonl")
echo "     cancelled task ${array}_1 after $first of 2 cases"
[[ $first -eq 1 ]] || fail "the cancel did not come mid-run ($first cases done)"
cluster_wait_idle 300 || fail "the resubmitted campaign did not end within 300 s"
same "$tmp/local/results.jsonl" "$tmp/cancel/results.jsonl" || fail "cancel + resubmit differs from the local run"
python3 -c "
import json, collections
n = collections.Counter(json.loads(l)['case'] for f in ['0', '1']
                        for l in open('$tmp/cancel/shards/' + f + '/results.jsonl'))
assert sorted(n.values()) == [1, 1, 1, 1], n
c = json.load(open('$tmp/cancel/slurm/campaign.json'))
assert len(c['attempts']) == 2 and c['attempts'][1]['shards'] == [1], c['attempts']" \
  || fail "a case was lost or run twice, or shard 1 was not resubmitted alone"
grep -q "resume: 1 case(s) done, 1 to run" "$tmp"/cancel/slurm/task-*_1.out || fail "the resubmitted task did not resume"

# A stress campaign through Slurm: 2 shards merged equal a local run of the same arguments.
stress=("$root/scenes/snav_paper.yaml" --runs 4 --seed 3 --iterations 800 --render-worst 0)
check stress-local 0 "$snav" stress "${stress[@]}" --out "$tmp/stress-local" --jobs 2
check stress-submit 0 "$snav" stress "${stress[@]}" --out "$tmp/stress-slurm" --slurm --shards 2
cluster_wait_idle 300 || fail "the stress campaign did not end within 300 s"
same "$tmp/stress-local/results.jsonl" "$tmp/stress-slurm/results.jsonl" || fail "stress: Slurm shards differ from the local run"
[[ -s "$tmp/stress-slurm/summary.json" && -s "$tmp/stress-slurm/junit.xml" ]] || fail "stress merge wrote no summary or junit"
exit $((fails > 0))
