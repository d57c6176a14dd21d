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
