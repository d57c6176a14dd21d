#!/usr/bin/env bash
# End-to-end: the snav binary's outputs and exit codes (0 done, 2 bad input).
source "$(dirname "${BASH_SOURCE[0]}")/e2e_lib.sh" "$1" "$2"
check map-text 0 "$snav" map "$root/scenes/snav_paper.yaml"
grep -q "8 rooms, 10 doorways" "$tmp/out" || { echo "FAIL map-text summary"; fails=$((fails+1)); }
check map-json 0 "$snav" map "$root/scenes/snav_paper.yaml" --json --svg "$tmp/m.svg" --sdf
python3 -c "import json,sys; j=json.load(open('$tmp/out')); assert len(j['rooms'])==8 and len(j['doorways'])==10" \
  || { echo "FAIL map-json is not the summary"; fails=$((fails+1)); }
grep -q "wrote" "$tmp/err" || { echo "FAIL logs belong on stderr"; fails=$((fails+1)); }
[[ -s "$tmp/m.svg" ]] || { echo "FAIL no svg"; fails=$((fails+1)); }
check map-echo-with-doorways 0 "$snav" map "$root/scenes/sgraphs_realistic/rooms_echo.yaml" \
  --doorways "$root/scenes/sgraphs_realistic/doorways.yaml"
check help 0 "$snav" map --help
check no-subcommand 2 "$snav"
check unknown-option 2 "$snav" map "$root/scenes/snav_paper.yaml" --bogus
check missing-file 2 "$snav" map "$tmp/none.yaml"
printf 'rooms:\n  - id: 1\n    room_center: {position: {x: 1, y: 2\n' >"$tmp/bad.yaml"
check bad-scene 2 "$snav" map "$tmp/bad.yaml" --svg "$tmp/bad.svg"
grep -q "bad.yaml:" "$tmp/err" || { echo "FAIL error names the file"; fails=$((fails+1)); }
[[ ! -e "$tmp/bad.svg" ]] || { echo "FAIL a refused scene wrote output"; fails=$((fails+1)); }
check bad-setting 2 "$snav" map "$root/scenes/snav_paper.yaml" --sdf-resolution 0
check demo 0 "$snav" demo --out "$tmp/demo" --iterations 1500
[[ -s "$tmp/demo/map.svg" && -s "$tmp/demo/plan.svg" ]] || { echo "FAIL demo wrote no map or plan"; fails=$((fails+1)); }
paper="$root/scenes/snav_paper.yaml"
check plan-json 0 "$snav" plan "$paper" --from kitchen --to 15,12 --iterations 800 --json --svg "$tmp/plan.svg"
python3 -c "
import json; j=json.load(open('$tmp/out'))
assert j['status']=='Success' and j['valid_exact'] and j['ratio_to_optimum']>=0.999, j['status']
assert j['route']['rooms'][0]==1 and j['route']['rooms'][-1]==8
assert j['settings']['seed']==1 and 'snav_version' in j['provenance']
o=j['optimum_path']; L=lambda p: sum(((p[k][0]-p[k-1][0])**2+(p[k][1]-p[k-1][1])**2)**0.5 for k in range(1,len(p)))
assert o[0]==j['start']['point'] and o[-1]==j['goal']['point'] and abs(L(o)-j['optimum_m'])<1e-6, o
assert abs(L(j['path'])-j['length_m'])<1e-6 and L(j['path'])>=j['optimum_m']-2e-3
n=len(j['subproblems']); assert j['solved_subproblems']==n and j['planned_subproblems']+j['reused_subproblems']==n" \
  || { echo "FAIL plan-json content"; fails=$((fails+1)); }
check grid 0 "$snav" grid --rows 6 --cols 5 --seed 3 -o "$tmp/grid.yaml"
grep -q "30 rooms" "$tmp/err" || { echo "FAIL grid summary: $(cat "$tmp/err")"; fails=$((fails+1)); }
check grid-plan 0 "$snav" plan "$tmp/grid.yaml" --from r0c0 --to r5c4 --iterations 800 --json
python3 -c "
import json; j=json.load(open('$tmp/out'))
assert j['status']=='Success' and j['valid_exact'] and len(j['optimum_path'])>=3 and j['ratio_to_optimum']>=0.999" \
  || { echo "FAIL grid-plan content"; fails=$((fails+1)); }
for m in irrt sgraphs sps; do check plan-$m 0 "$snav" plan "$paper" --from lab --to office --mode $m --iterations 1500; done
check plan-no-route 1 "$snav" plan "$paper" --from kitchen --to lounge --block-door 109 --json
grep -q '"status": "NoRoute"' "$tmp/out" || { echo "FAIL no-route status"; fails=$((fails+1)); }
check plan-point-in-wall 2 "$snav" plan "$paper" --from 6.0,1.0 --to lounge
grep -q "outside every room" "$tmp/err" || { echo "FAIL point-in-wall message"; fails=$((fails+1)); }
check plan-unknown-room 2 "$snav" plan "$paper" --from garage --to lounge
check plan-bad-mode 2 "$snav" plan "$paper" --from kitchen --to lounge --mode fast
check plan-zero-budget 2 "$snav" plan "$paper" --from kitchen --to lounge --time 0
check plan-bad-planner 2 "$snav" plan "$paper" --from kitchen --to lounge --planner astar
check bench 0 "$snav" bench "$paper" --queries 3 --time 0.01 --out "$tmp/bench"
for f in runs.jsonl ompl_benchmark.log results.svg summary.json; do
  [[ -s "$tmp/bench/$f" ]] || { echo "FAIL bench wrote no $f"; fails=$((fails+1)); }
done
[[ $(wc -l <"$tmp/bench/runs.jsonl") -eq 9 ]] || { echo "FAIL bench rows"; fails=$((fails+1)); }
python3 -c "
import json
for r in map(json.loads, open('$tmp/bench/runs.jsonl')):
  assert r['optimum_path'][0]==r['start'] and r['optimum_path'][-1]==r['goal'], r
  assert r['status']!='Success' or (r['path'][0]==r['start'] and r['path'][-1]==r['goal'])" \
  || { echo "FAIL bench rows carry no optimum_path or path"; fails=$((fails+1)); }
grep -q "^3 planners$" "$tmp/bench/ompl_benchmark.log" || { echo "FAIL ompl log"; fails=$((fails+1)); }
check scene 0 "$snav" scene "$paper" --robot "$root/models/diffbot.urdf" -o "$tmp/scene.xml"
grep -q 'name="door_100"' "$tmp/scene.xml" && grep -q 'name="room_1_kitchen"' "$tmp/scene.xml" \
  || { echo "FAIL scene content"; fails=$((fails+1)); }
grep -qi "warning" "$tmp/err" && { echo "FAIL scene warned"; cat "$tmp/err"; fails=$((fails+1)); }
check scene-bad-robot 2 "$snav" scene "$paper" --robot "$tmp/none.urdf" -o "$tmp/x.xml"
[[ ! -e "$tmp/x.xml" ]] || { echo "FAIL refused robot wrote a scene"; fails=$((fails+1)); }
check run-json 0 "$snav" run "$paper" --from lab --to office --iterations 800 --json
cp "$tmp/out" "$tmp/run1.json"
check run-json-again 0 "$snav" run "$paper" --from lab --to office --iterations 800 --json
python3 -c "
import json
a=json.load(open('$tmp/run1.json')); b=json.load(open('$tmp/out'))
assert a['status']=='Success' and a['contacts']==0, a['status']
for j in (a,b): j.pop('wall')
assert json.dumps(a, sort_keys=True)==json.dumps(b, sort_keys=True), 'runs differ'" \
  || { echo "FAIL run not reproducible from its seed"; fails=$((fails+1)); }
check run-no-route 1 "$snav" run "$paper" --from kitchen --to lounge --block-door 109 --json
grep -q '"status": "NoRoute"' "$tmp/out" || { echo "FAIL run NoRoute"; fails=$((fails+1)); }
check run-bad-max-time 2 "$snav" run "$paper" --from kitchen --to lounge --max-time 0
exit $((fails > 0))
