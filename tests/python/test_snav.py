"""The Python module against the CLI: the same jobs, the same documents.

Run by ctest (label python) with PYTHONPATH at build/python, SNAV_BIN the built snav and
SNAV_SOURCE_DIR the source root.
"""
import json
import os
import re
import subprocess
from pathlib import Path

import pytest

import snav

ROOT = Path(os.environ.get("SNAV_SOURCE_DIR", Path(__file__).resolve().parents[2]))
SNAV_BIN = os.environ.get("SNAV_BIN", str(ROOT / "build" / "src" / "cli" / "snav"))
SCENE = str(ROOT / "scenes" / "snav_paper.yaml")
SUITE = str(Path(__file__).resolve().parent / "tiny_suite.yaml")

# Wall-clock measurements and the host differ from run to run; everything else must not.
_VOLATILE = re.compile(r"(seconds|_s|provenance|wall)$")


def stable(doc):
    if isinstance(doc, dict):
        return {k: stable(v) for k, v in doc.items() if not _VOLATILE.search(k)}
    if isinstance(doc, list):
        return [stable(v) for v in doc]
    return doc


def test_load_scene_matches_snav_map():
    summary = snav.load_scene(SCENE)
    names = {room["name"] for room in summary["rooms"]}
    assert {"kitchen", "lounge", "corridor"} <= names
    assert len(summary["doorways"]) > 0
    cli = json.loads(subprocess.run([SNAV_BIN, "map", SCENE, "--json"], check=True,
                                    capture_output=True, text=True).stdout)
    assert stable(summary) == stable(cli)


@pytest.mark.parametrize("mode,iterations", [("irrt", 4000), ("sgraphs", 4000), ("sps", 1000)])
def test_plan_each_mode(mode, iterations):
    doc = snav.plan(SCENE, "kitchen", "lounge", mode=mode, iterations=iterations, seed=3)
    assert doc["status"] == "Success"
    assert doc["settings"]["mode"] == mode
    assert doc["valid_exact"] is True
    # Never shorter than the exact optimum, and close to it.
    assert doc["optimum_m"] - 1e-6 <= doc["length_m"] < 1.1 * doc["optimum_m"]


def test_plan_equals_the_cli_document():
    doc = snav.plan(SCENE, "kitchen", "lounge", mode="sps", iterations=1000, seed=3, radius=0.29)
    cli = subprocess.run([SNAV_BIN, "plan", SCENE, "--from", "kitchen", "--to", "lounge",
                          "--mode", "sps", "--iterations", "1000", "--seed", "3",
                          "--radius", "0.29", "--json"],
                         check=True, capture_output=True, text=True)
    assert stable(doc) == stable(json.loads(cli.stdout))
    assert doc["scene"] == SCENE


def test_plan_blocked_route_is_no_route():
    doc = snav.plan(SCENE, "kitchen", "lounge", iterations=1000, block=[109], optimum=False)
    assert doc["status"] == "NoRoute"


def test_run_drives_without_contacts():
    doc = snav.run(SCENE, "kitchen", "lounge", iterations=1000, seed=1)
    assert doc["case"] == "run"
    assert doc["status"] == "Success", doc.get("message")
    assert doc["contacts"] == 0
    assert doc["pass"] is True
    assert 0 < doc["metrics"]["barn_score"] <= 0.5
    cli = subprocess.run([SNAV_BIN, "run", SCENE, "--from", "kitchen", "--to", "lounge",
                          "--iterations", "1000", "--radius", "0.2", "--json"],
                         check=True, capture_output=True, text=True)
    assert stable(json.loads(cli.stdout)) == stable(doc)


def test_run_a_path_written_by_hand(tmp_path):
    path = tmp_path / "hand.csv"
    path.write_text("x,y\n1.0,3.0\n2.5,3.2\n4.0,3.0\n")
    doc = snav.run(SCENE, path=str(path))
    assert (doc["mode"], doc["status"], doc["contacts"]) == ("path", "Success", 0)
    assert doc["optimum_m"] <= doc["planned_length_m"]
    with pytest.raises(ValueError, match="start and goal"):
        snav.run(SCENE)


def test_missing_scene_is_a_value_error(tmp_path):
    missing = str(tmp_path / "no_such_scene.yaml")
    with pytest.raises(ValueError, match="no_such_scene.yaml"):
        snav.load_scene(missing)
    with pytest.raises(ValueError):
        snav.plan(missing, "kitchen", "lounge")


def test_bad_settings_are_value_errors():
    with pytest.raises(ValueError, match="mode"):
        snav.plan(SCENE, "kitchen", "lounge", mode="fastest")
    with pytest.raises(ValueError):
        snav.plan(SCENE, "kitchen", "nowhere", iterations=100)


def test_bench_two_queries(tmp_path):
    out = tmp_path / "bench"
    doc = snav.bench(SCENE, queries=2, iterations=500, seed=7, modes=["sgraphs", "sps"],
                     out=str(out))
    assert doc["queries"] == 2
    assert set(doc["modes"]) == {"sgraphs", "sps"}
    assert doc["modes"]["sps"]["success_rate"] == 1.0
    assert json.loads((out / "summary.json").read_text()) == doc
    assert len((out / "runs.jsonl").read_text().splitlines()) == 4
    # Without a folder nothing is written, and the queries are the same.
    assert stable(snav.bench(SCENE, queries=2, iterations=500, seed=7,
                             modes=["sgraphs", "sps"])) == stable(doc)
    cli = subprocess.run([SNAV_BIN, "bench", SCENE, "--queries", "2", "--iterations", "500",
                          "--query-seed", "7", "--modes", "sgraphs,sps",
                          "--out", str(tmp_path / "cli"), "--json"],
                         check=True, capture_output=True, text=True)
    assert stable(json.loads(cli.stdout)) == stable(doc)


def test_regress_tiny_suite(tmp_path):
    out = tmp_path / "reg"
    doc = snav.regress(SUITE, str(out), jobs=2, render="none")
    assert (doc["passed"], doc["failed"], doc["missing"]) == (2, 0, 0)
    assert doc["clean"] is True
    assert [c["case"] for c in doc["cases"]] == ["kitchen-to-lounge", "lounge-cut-off"]
    assert [c["status"] for c in doc["cases"]] == ["Success", "NoRoute"]
    lines = [json.loads(line) for line in (out / "results.jsonl").read_text().splitlines()]
    assert [stable(c) for c in lines] == [stable(c) for c in doc["cases"]]
    assert (out / "junit.xml").is_file()


def test_a_nul_in_a_name_is_refused(tmp_path):
    # A C file API stops at the NUL: "snav_paper.yaml\0junk" loaded snav_paper.yaml.
    with pytest.raises(ValueError, match="scene holds a NUL character"):
        snav.load_scene(SCENE + "\x00junk")
    with pytest.raises(ValueError, match="NUL"):
        snav.plan(SCENE + "\x00", "kitchen", "lounge")
    with pytest.raises(ValueError, match="goal holds a NUL"):
        snav.plan(SCENE, "kitchen", "lounge\x00")
    path = tmp_path / "p.csv"
    path.write_text("1,3\n4,3\n")
    with pytest.raises(ValueError, match="path holds a NUL"):
        snav.run(SCENE, path=str(path) + "\x00junk")
    with pytest.raises(ValueError, match="suite holds a NUL"):
        snav.regress(SUITE + "\x00", str(tmp_path / "out"))
    assert not (tmp_path / "out").exists()


class IntLike:
    """An integer of another type (as numpy's are): it has __index__."""

    def __init__(self, value):
        self.value = value

    def __index__(self):
        return self.value


def test_integer_arguments_are_integers_exactly():
    run = dict(iterations=100)
    # A door id of 100.7 was door 100, True was door 1, 2**80 was -9223372036854775808.
    for bad, kind in ((100.7, "float"), (True, "bool"), ("106", "str")):
        with pytest.raises(TypeError, match=r"doors\[0\]\['id'\] must be an integer, not " + kind):
            snav.run(SCENE, "kitchen", "lounge", doors=[{"id": bad, "close_at": 1.0}], **run)
    with pytest.raises(ValueError, match=r"doors\[0\]\['id'\] = 1208925819614629174706176 is out"):
        snav.run(SCENE, "kitchen", "lounge", doors=[{"id": 2**80, "close_at": 1.0}], **run)
    with pytest.raises(TypeError, match=r"doors\[0\]\['close_at'\] must be a number, not bool"):
        snav.run(SCENE, "kitchen", "lounge", doors=[{"id": 106, "close_at": True}], **run)
    with pytest.raises(TypeError, match="seed must be an integer, not bool"):
        snav.plan(SCENE, "kitchen", "lounge", seed=True)
    with pytest.raises(ValueError, match=r"seed = 4294967296 is out of range \[0, 4294967295\]"):
        snav.plan(SCENE, "kitchen", "lounge", seed=2**32)
    with pytest.raises(ValueError, match="seed = -1 is out of range"):
        snav.plan(SCENE, "kitchen", "lounge", seed=-1)
    with pytest.raises(TypeError, match="iterations must be an integer, not float"):
        snav.plan(SCENE, "kitchen", "lounge", iterations=1000.5)
    with pytest.raises(TypeError, match=r"block\[1\] must be an integer, not float"):
        snav.plan(SCENE, "kitchen", "lounge", block=[109, 106.0], **run)
    with pytest.raises(ValueError, match=r"avoid\[0\] = 1208925819614629174706176 is out of range"):
        snav.plan(SCENE, "kitchen", "lounge", avoid=[2**80], **run)
    with pytest.raises(TypeError, match="block must be a list of integers"):
        snav.plan(SCENE, "kitchen", "lounge", block=109, **run)
    with pytest.raises(TypeError, match="queries must be an integer, not bool"):
        snav.bench(SCENE, queries=True)
    with pytest.raises(TypeError, match="planner_seed must be an integer"):
        snav.bench(SCENE, queries=1, planner_seed=1.5)
    with pytest.raises(TypeError, match="jobs must be an integer, not float"):
        snav.regress(SUITE, "unused", jobs=2.0)
    # Integers of other types are integers; the plan is the same as with ints.
    doc = snav.plan(SCENE, "kitchen", "lounge", iterations=IntLike(300), seed=IntLike(4),
                    block=(IntLike(109),), optimum=False)
    assert (doc["settings"]["iterations"], doc["settings"]["seed"]) == (300, 4)
    assert stable(doc) == stable(snav.plan(SCENE, "kitchen", "lounge", iterations=300, seed=4,
                                           block=[109], optimum=False))
