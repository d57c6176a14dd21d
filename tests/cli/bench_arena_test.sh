#!/usr/bin/env bash
# Planner Arena's reader: Debian's ompl_benchmark_statistics (package ompl-demos) turns the
# log of a small real `snav bench` into its database, and the database holds this machine,
# today's date, one run per mode and query with their properties, and best cost over time.
# Skipped (77) only when the script is not installed.
source "$(dirname "${BASH_SOURCE[0]}")/e2e_lib.sh" "$1" "$2"
stats=$(command -v ompl_benchmark_statistics) ||
  { echo "skip: ompl_benchmark_statistics not installed (apt-get install ompl-demos)"; exit 77; }
day_before=$(date +%F)
check bench 0 "$snav" bench "$root/scenes/snav_paper.yaml" --queries 4 --iterations 300 \
  --out "$tmp/bench"
day_after=$(date +%F)
check statistics 0 "$stats" "$tmp/bench/ompl_benchmark.log" -d "$tmp/bench.db"
python3 - "$tmp/bench.db" "$tmp/bench/runs.jsonl" "$day_before" "$day_after" <<'PY' || fail "database"
import json, math, os, re, socket, sqlite3, sys
db, runs_file, days = sys.argv[1], sys.argv[2], sys.argv[3:]
c = sqlite3.connect(db)
bad = []
def want(ok, what):
    if not ok: bad.append(what)

exps = c.execute("SELECT name, version, hostname, date, cpuinfo, memorylimit, runcount, seed, "
                 "totaltime FROM experiments").fetchall()
want(len(exps) == 1, f"{len(exps)} experiments, want 1")
name, version, host, date, cpuinfo, memory, runcount, seed, total = exps[0]
want(name == "snav_paper", f"experiment {name}")
want(re.fullmatch(r"OMPL 1\.\d+\.\d+", version or ""), f"version {version}")
want(host == socket.gethostname(), f"host {host}, want {socket.gethostname()}")
want(re.fullmatch(r"\d{4}-\d\d-\d\d \d\d:\d\d:\d\d", date or "") and date[:10] in days,
     f"date {date}, want one of {days}")
want(f"CPU(s): {os.cpu_count()}\n" in (cpuinfo or ""), f"cpuinfo {cpuinfo!r}")
mb = os.sysconf("SC_PHYS_PAGES") * os.sysconf("SC_PAGE_SIZE") // 2**20
want(memory == mb, f"memory {memory} MB, want {mb}")
want(runcount == 4 and seed == "1" and total > 0, f"runcount {runcount} seed {seed} total {total}")

planners = dict(c.execute("SELECT id, name FROM plannerConfigs").fetchall())
want(sorted(planners.values()) == ["geometric_irrt", "geometric_sgraphs", "geometric_sps"],
     f"planners {sorted(planners.values())}")
rows = c.execute("SELECT id, plannerid, solved, status, samples, time, raw_length, "
                 "solution_length, optimum, ratio_to_optimum FROM runs").fetchall()
want(len(rows) == 12, f"{len(rows)} runs, want 12 (3 modes x 4 queries)")
jsonl = [json.loads(l) for l in open(runs_file)]
for mode in ("irrt", "sgraphs", "sps"):
    mine = [r for r in rows if planners[r[1]] == "geometric_" + mode]
    solved = sum(1 for j in jsonl if j["mode"] == mode and j["status"] == "Success")
    want(len(mine) == 4, f"{mode}: {len(mine)} runs")
    want(sum(r[2] for r in mine) == solved, f"{mode}: solved runs differ from runs.jsonl")
solved_runs = 0
for rid, _, ok, status, samples, seconds, raw, length, optimum, ratio in rows:
    want(seconds > 0 and samples >= 0 and optimum > 0, f"run {rid}: time/samples/optimum")
    prog = c.execute("SELECT time, best_cost, iterations FROM progress WHERE runid = ? "
                     "ORDER BY time", (rid,)).fetchall()
    want(prog, f"run {rid}: no progress rows")
    if not prog:
        continue
    want(all(a[2] <= b[2] for a, b in zip(prog, prog[1:])), f"run {rid}: iterations go down")
    if ok:
        solved_runs += 1
        want(status == 6 and length <= raw + 1e-9 and ratio >= 1 - 1e-3, f"run {rid}: {status}")
        # The last sample is the joined raw path: best cost falls to the raw length.
        want(prog[-1][1] is not None and math.isclose(prog[-1][1], raw, rel_tol=1e-6),
             f"run {rid}: last best cost {prog[-1][1]}, raw length {raw}")
    else:
        want(length is None and prog[-1][1] is None, f"run {rid}: unsolved with a length")
want(solved_runs > 0, "no run solved")
for b in bad:
    print("FAIL", b)
sys.exit(1 if bad else 0)
PY
exit $((fails > 0))
