#!/usr/bin/env bash
# End-to-end checks of what a run hands on and takes in: its trajectory as CSV (a plot
# script's) and TUM (evo's), the field's metrics in its result, a path from `snav plan`
# driven exactly as S-Nav's own, paths written by hand as CSV, JSON and a Nav2 echo driven
# alike, suites with `path:` and `trajectory:`, `--json` of every campaign subcommand, and
# bad path files refused with exit 2, writing nothing.
source "$(dirname "${BASH_SOURCE[0]}")/e2e_lib.sh" "$1" "$2"
scene="$root/scenes/snav_paper.yaml"

# A trajectory and the metrics.
check run-csv 0 "$snav" run "$scene" --from kitchen --to lounge --iterations 1500 --json \
  --trajectory "$tmp/t.csv"
cp "$tmp/out" "$tmp/snav.json"
check run-tum 0 "$snav" run "$scene" --from kitchen --to lounge --iterations 1500 \
  --trajectory "$tmp/t.tum" --trajectory-format tum
python3 - "$tmp/snav.json" "$tmp/t.csv" "$tmp/t.tum" <<'PY' || fail "trajectory files and metrics"
import csv, json, math, sys
r = json.load(open(sys.argv[1]))
rows = list(csv.DictReader(open(sys.argv[2])))
assert list(rows[0].keys()) == ["t", "x", "y", "yaw", "v", "omega", "clearance"], rows[0].keys()
t = [float(x["t"]) for x in rows]
assert all(b > a for a, b in zip(t, t[1:])), "CSV times must increase"
assert abs(t[-1] - r["sim_time_s"]) < 0.03, (t[-1], r["sim_time_s"])
driven = sum(math.hypot(float(b["x"]) - float(a["x"]), float(b["y"]) - float(a["y"]))
             for a, b in zip(rows, rows[1:]))
assert abs(driven - r["driven_length_m"]) < 0.05, (driven, r["driven_length_m"])
# evo's TUM reader: '#' comments, 8 numbers a line, the time first, a unit quaternion last.
tum = [l.split() for l in open(sys.argv[3]) if not l.startswith("#")]
assert len(tum) == len(rows) and all(len(l) == 8 for l in tum)
for l, c in zip(tum, rows):
    v = [float(x) for x in l]
    assert abs(v[1] - float(c["x"])) < 1e-6 and abs(v[2] - float(c["y"])) < 1e-6
    assert abs(math.hypot(*v[4:8]) - 1) < 1e-6
    assert abs(2 * math.atan2(v[6], v[7]) - float(c["yaw"])) < 1e-6
m = r["metrics"]
ot = r["optimum_m"] / 0.5
assert abs(m["optimal_time_s"] - ot) < 1e-9, m
at = r["time_to_goal_s"]
assert abs(m["barn_score"] - ot / min(max(at, 2 * ot), 8 * ot)) < 1e-9, m
assert abs(m["barn_score_4ot"] - ot / min(max(at, 4 * ot), 8 * ot)) < 1e-9, m
closest = min(float(x["clearance"]) for x in rows)
assert abs(m["closest_approach_m"] - closest) < 1e-5, (m["closest_approach_m"], closest)
assert 0 < m["linear_jerk_rms"] < 50 and m["curvature_max"] >= m["curvature_mean"] > 0, m
print("ok   %d poses; BARN %.3f, jerk %.2f m/s^3, closest %.3f m" %
      (len(rows), m["barn_score"], m["linear_jerk_rms"], m["closest_approach_m"]))
PY

# A path from `snav plan`, for the run's own radius, drives exactly as the run's plan did.
radius=$(python3 -c "import json,sys; print(repr(json.load(open(sys.argv[1]))['settings']['robot_radius_m']))" "$tmp/snav.json")
check plan-json 0 "$snav" plan "$scene" --from kitchen --to lounge --iterations 1500 --radius "$radius" --json
cp "$tmp/out" "$tmp/plan.json"
check run-planned-path 0 "$snav" run "$scene" --path "$tmp/plan.json" --json
python3 - "$tmp/snav.json" "$tmp/out" <<'PY' || fail "a planned path driven through --path differs"
import json, sys
a, b = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
assert b["mode"] == "path", b["mode"]
for k in ["status", "driven_length_m", "time_to_goal_s", "planned_length_m", "optimum_m",
          "ratio_to_optimum", "contacts", "metrics", "cross_track_error_m"]:
    assert a[k] == b[k], (k, a[k], b[k])
print("ok   --path of snav plan's path: the same run, the same score")
PY

# A path written by hand, three ways: the same waypoints, the same run.
printf 'x,y\n1.0,3.0\n2.5,3.2\n4.0,3.0\n' > "$tmp/hand.csv"
printf '[[1.0, 3.0], [2.5, 3.2], [4.0, 3.0]]\n' > "$tmp/hand.json"
{
  printf 'header:\n  stamp:\n    sec: 0\n    nanosec: 0\n  frame_id: map\nposes:\n'
  for p in "1.0 3.0" "2.5 3.2" "4.0 3.0" "4.0 3.0"; do
    set -- $p
    printf -- '- header:\n    frame_id: map\n  pose:\n    position:\n      x: %s\n      y: %s\n      z: 0.0\n    orientation:\n      x: 0.0\n      y: 0.0\n      z: 0.0\n      w: 1.0\n' "$1" "$2"
  done
  printf -- '---\n'
} > "$tmp/hand.nav2.yaml"
for f in hand.csv hand.json hand.nav2.yaml; do
  check "run-$f" 0 "$snav" run "$scene" --path "$tmp/$f" --json
  python3 -c "import json,sys; r=json.load(open(sys.argv[1])); print(r['status'], r['driven_length_m'], r['metrics']['barn_score'])" "$tmp/out" > "$tmp/$f.figures"
done
said "1 repeated waypoint" "the Nav2 echo's repeated last pose is reported"
cmp -s "$tmp/hand.csv.figures" "$tmp/hand.json.figures" && cmp -s "$tmp/hand.csv.figures" "$tmp/hand.nav2.yaml.figures" \
  && echo "ok   CSV, JSON and Nav2 echo drive alike: $(cat "$tmp/hand.csv.figures")" \
  || fail "the hand-written path's formats drove differently: $(cat "$tmp"/hand.*.figures)"
check run-hand-ends 0 "$snav" run "$scene" --path "$tmp/hand.csv" --from 1.05,3 --to 4,3.05

# Bad paths: exit 2, the file and the line named, nothing written.
printf 'x,y\n1.0,3.0\n2.5,abc\n' > "$tmp/bad.csv"
check bad-csv 2 "$snav" run "$scene" --path "$tmp/bad.csv" --trajectory "$tmp/never.csv"
said "bad.csv: line 3" "a bad waypoint names its file and line"
: > "$tmp/empty.csv"
check empty-path 2 "$snav" run "$scene" --path "$tmp/empty.csv"
check far-ends 2 "$snav" run "$scene" --path "$tmp/hand.csv" --to lounge --trajectory "$tmp/never.csv"
said "last waypoint" "a path that does not end at --to is refused"
check no-ends 2 "$snav" run "$scene"
check bad-format 2 "$snav" run "$scene" --path "$tmp/hand.csv" --trajectory "$tmp/never.csv" --trajectory-format kml
[[ -e "$tmp/never.csv" ]] && fail "a refused run wrote its trajectory"
# Through the walls, kitchen to lounge in a straight line: driven, and judged a collision.
printf '[[2.95, 3.0], [15.55, 11.5]]\n' > "$tmp/walls.json"
check path-through-walls 1 "$snav" run "$scene" --path "$tmp/walls.json" --json
python3 -c "import json,sys; r=json.load(open(sys.argv[1])); assert r['status']=='Collision' and r['metrics']['barn_score']==0, r['status']" "$tmp/out" \
  || fail "a path through walls is not judged a collision"

# Suites: `path:` and `trajectory:`; --json of regress, merge and stress.
cat > "$tmp/suite.yaml" <<YAML
name: results-e2e
defaults: {scene: $scene, robot: $root/models/diffbot.urdf, iterations: 800}
cases:
  - {id: planned, from: '1,3', to: '4,3', trajectory: true}
  - {id: by-hand, path: hand.csv, trajectory: tum}
YAML
check regress-json 0 "$snav" regress "$tmp/suite.yaml" --out "$tmp/rg" --render failures --json
python3 - "$tmp/out" "$tmp/rg" <<'PY' || fail "regress --json and the suite's trajectories"
import json, os, sys
d, out = json.load(open(sys.argv[1])), sys.argv[2]
assert d["passed"] == 2 and d["clean"] and len(d["cases"]) == 2, d
by = {c["case"]: c for c in d["cases"]}
assert by["by-hand"]["mode"] == "path" and by["planned"]["mode"] == "sps"
assert by["planned"]["media"]["trajectory"].endswith("trajectory.csv")
assert by["by-hand"]["media"]["trajectory"].endswith("trajectory.tum")
for c in by.values():
    assert os.path.getsize(os.path.join(out, "report", c["media"]["trajectory"])) > 1000
    assert c["metrics"]["barn_score"] > 0
assert d["modes"]["sps"]["median_barn_score"] > 0
print("ok   regress --json: 2 cases, trajectories beside their media")
PY
grep -q "BARN" "$tmp/rg/report/index.html" || fail "the report shows no BARN score"
for i in 0 1; do
  check "shard-$i" 0 "$snav" regress "$tmp/suite.yaml" --out "$tmp/s$i" --shard "$i/2" --render none
done
check merge-json 0 "$snav" merge "$tmp/suite.yaml" "$tmp/s0" "$tmp/s1" --out "$tmp/merged" --json
python3 -c "import json,sys; d=json.load(open(sys.argv[1])); assert d['passed']==2 and len(d['cases'])==2, d" "$tmp/out" \
  || fail "merge --json"
check stress-json 0 "$snav" stress "$scene" --runs 2 --closures 1 --iterations 300 --out "$tmp/st" --json
python3 -c "import json,sys; d=json.load(open(sys.argv[1])); assert len(d['cases'])==2 and d['summary'], d" "$tmp/out" \
  || fail "stress --json"
check scene-json 0 "$snav" scene "$scene" -o "$tmp/s.xml" --json
python3 -c "import json,sys; d=json.load(open(sys.argv[1])); assert d['geoms']>0, d" "$tmp/out" || fail "scene --json"
check grid-json 0 "$snav" grid --rows 2 --cols 3 -o "$tmp/g.yaml" --json
python3 -c "import json,sys; d=json.load(open(sys.argv[1])); assert d['rooms']==6, d" "$tmp/out" || fail "grid --json"
check demo-json 0 "$snav" demo --out "$tmp/demo" --iterations 300 --json
python3 -c "
import json, os, sys
d = json.load(open(sys.argv[1]))
assert d['result']['case'] == 'demo' and d['result']['status'] == 'Success', d['result']['status']
assert all(os.path.isfile(f) for f in d['files'].values()), d['files']" "$tmp/out" || fail "demo --json"
((fails == 0)) || { echo "$fails failure(s)"; exit 1; }
echo "all results checks passed"
