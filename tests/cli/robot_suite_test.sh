#!/usr/bin/env bash
# One shard (1 in 40) of the robot suite: the diffbot, the TurtleBot3 Burger, a caster rover
# and a skid steer on random queries of both bundled buildings. Every case must pass its
# bounds (Success, no contact, a measured speed within 10% of the command on straights);
# BENCHMARKS.md has the full suite.
source "$(dirname "${BASH_SOURCE[0]}")/e2e_lib.sh" "$1" "$2"
check robot_shard 0 "$snav" regress "$root/scenes/suites/robots.yaml" --out "$tmp/robots" \
  --shard 0/40 --jobs 2 --render none
python3 - "$tmp/robots/results.jsonl" <<'PY' || fail "the shard's results do not cover the suite"
import json, sys
rows = [json.loads(l) for l in open(sys.argv[1])]
robots = {r["robot"]["name"] for r in rows}
assert len(rows) == 40, len(rows)
assert robots == {"diffbot", "turtlebot3_burger", "caster_rover", "jackal_like"}, robots
# The Burger keeps to its published 0.22 m/s; the others to the tracker's 0.5 m/s.
for r in rows:
    v = r["motion"]["commanded_speed_mps"]
    top = 0.22 if r["robot"]["name"] == "turtlebot3_burger" else 0.5
    assert v <= top + 1e-6, (r["case"], v)
    assert r["tracking"]["course_status"] == "Success", r["case"]
print("ok   shard covers", sorted(robots))
PY
exit $((fails > 0))
