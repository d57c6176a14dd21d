#!/usr/bin/env bash
# End-to-end checks of `snav import` and `snav export`: a BIM walls JSON, an iS-Graphs CSV
# and an occupancy map (rasterised here from a bundled scene, with its truth labels) become
# scenes that load, plan and drive in MuJoCo without a contact; the import's drawing and its
# segmentation score; the S-Graphs echo export loads back; bad input is refused, writing
# nothing.
source "$(dirname "${BASH_SOURCE[0]}")/e2e_lib.sh" "$1" "$2"
data="$root/tests/building/data"
# drive SCENE FROM TO NAME: a run that succeeds without touching a wall or a door.
drive() {
  check "$4-run" 0 "$snav" run "$1" --from "$2" --to "$3" --json
  python3 - "$tmp/out" "$4" <<'PY' || fail "$4: the run did not succeed cleanly"
import json, sys
r = json.load(open(sys.argv[1]))
ok = r["status"] == "Success" and r["contacts"] == 0
print(("ok   " if ok else "FAIL ") + sys.argv[2] + ": " + r["status"] + ", " + str(r["contacts"]) + " contacts")
sys.exit(0 if ok else 1)
PY
}
# rooms_doorways NAME ROOMS DOORWAYS: the last import's JSON ($tmp/out) found that many.
rooms_doorways() {
  python3 - "$tmp/out" "$2" "$3" <<'PY' || fail "$1: rooms and doorways"
import json, sys
j = json.load(open(sys.argv[1]))
got = (len(j["rooms"]), len(j["doorways"]))
want = (int(sys.argv[2]), int(sys.argv[3]))
print("     found %d rooms, %d doorways (want %d, %d)" % (got + want))
sys.exit(0 if got == want else 1)
PY
}

# BIM walls: the L-shaped living room with its column, three rooms beside it, four doors.
check bim 0 "$snav" import "$data/flat_bim.json" -o "$tmp/bim.yaml" --json
rooms_doorways bim 4 4
[[ -s "$tmp/bim.svg" ]] || fail "bim: no drawing beside the scene"
grep -q "<svg" "$tmp/bim.svg" || fail "bim: the drawing is not SVG"
check bim-map 0 "$snav" map "$tmp/bim.yaml"
drive "$tmp/bim.yaml" 1 4 bim   # living to hall: ids from the doors' r1/r2

# iS-Graphs CSV: the same walls as faces, split at the doorways (the CSV has no doors).
check csv 0 "$snav" import "$data/flat_is_graphs.csv" -o "$tmp/csv.yaml" --svg "$tmp/csv_check.svg" --json
rooms_doorways csv 4 4
[[ -s "$tmp/csv_check.svg" ]] || fail "csv: --svg not written"
drive "$tmp/csv.yaml" 2,6 11,7 csv

# An occupancy map rasterised from a scene, with the scene's own rooms as the truth labels.
check export-occupancy 0 "$snav" export "$root/scenes/outline_flat.yaml" --format occupancy \
  -o "$tmp/occ/map.yaml" --labels "$tmp/occ/truth.png"
[[ -s "$tmp/occ/map.pgm" && -s "$tmp/occ/truth.png" ]] || fail "export-occupancy: image or labels missing"
check occupancy 0 "$snav" import "$tmp/occ/map.yaml" -o "$tmp/occ.yaml" --truth "$tmp/occ/truth.png" --json
rooms_doorways occupancy 4 4
python3 - "$tmp/out" <<'PY' || fail "occupancy: segmentation score below 0.9"
import json, sys
s = json.load(open(sys.argv[1]))["score"]
print("     precision %.3f, recall %.3f, MCC %.3f" % (s["precision"], s["recall"], s["mcc"]))
sys.exit(0 if min(s["precision"], s["recall"], s["mcc"]) >= 0.9 else 1)
PY
drive "$tmp/occ.yaml" 2,7 11,2 occupancy

# S-Graphs' own RoomsData: the paper map (rectangles) loads back as the same building.
check echo-export 0 "$snav" export "$root/scenes/snav_paper.yaml" --format sgraphs-echo \
  -o "$tmp/echo/rooms.yaml" --doorways-out "$tmp/echo/doorways.yaml"
check echo-load 0 "$snav" map "$tmp/echo/rooms.yaml" --doorways "$tmp/echo/doorways.yaml" --json
python3 - "$tmp/out" <<'PY' || fail "echo: the exported map differs"
import json, sys
j = json.load(open(sys.argv[1]))
print("     %d rooms, %d doorways" % (len(j["rooms"]), len(j["doorways"])))
sys.exit(0 if (len(j["rooms"]), len(j["doorways"])) == (8, 10) else 1)
PY
# An L-shaped room has no four planes: the export says so.
check echo-outline 0 "$snav" export "$root/scenes/outline_flat.yaml" --format sgraphs-echo \
  -o "$tmp/echo2/rooms.yaml" --doorways-out "$tmp/echo2/doorways.yaml"
grep -q "room 1" "$tmp/err" || fail "echo-outline: no note on the L-shaped room"

# Refused, writing nothing.
check wrong-kind 2 "$snav" import "$root/scenes/snav_paper.yaml" -o "$tmp/no/scene.yaml"
said "occupancy map" "wrong-kind names what it expected"
[[ ! -e "$tmp/no" ]] || fail "a refused import wrote something"
check unknown-kind 2 "$snav" import "$data/flat_bim.json" -o "$tmp/no/scene.yaml" --kind paper
said "unknown source kind 'paper'" "unknown-kind names the kind"
check unknown-extension 2 "$snav" import "$root/README.md" -o "$tmp/no/scene.yaml"
said "cannot tell the kind" "unknown-extension says why"
check scene-over-svg 2 "$snav" import "$data/flat_bim.json" -o "$tmp/no/scene.svg"
said "two outputs" "an output that the drawing would overwrite"
check over-its-input 2 "$snav" export "$root/scenes/outline_flat.yaml" --format sgraphs-echo \
  -o "$root/scenes/outline_flat.yaml"
said "is an input of this command too" "an export over its own scene"
check svg-in-a-file 2 "$snav" import "$data/flat_bim.json" -o "$tmp/no/scene.yaml" \
  --svg "$data/flat_bim.json/x.svg"
[[ ! -e "$tmp/no" ]] || fail "a refused import wrote something"

# The settings both kinds share reach the wall plans too.
check min-room-area 2 "$snav" import "$data/flat_bim.json" -o "$tmp/no/big.yaml" --min-room-area 20
said "no room was found" "min-room-area: the living room alone is reached by no door"
check keep-unreached 0 "$snav" import "$data/flat_bim.json" -o "$tmp/big.yaml" --min-room-area 20 \
  --keep-unreached --json
rooms_doorways keep-unreached 1 0   # only the living room is that large
check door-min 0 "$snav" import "$data/flat_is_graphs.csv" -o "$tmp/wide.yaml" --door-min 1.5 --json
rooms_doorways door-min 1 0        # no gap is a door: the flat is one region
check no-image 2 "$snav" import "$root/tests/cli/bad_input/map_no_image.yaml" -o "$tmp/no/scene.yaml"
said "image" "no-image names the image"
[[ ! -e "$tmp/no" ]] || fail "a refused import wrote something"

[[ $fails -eq 0 ]] && echo "import e2e: all passed" || { echo "import e2e: $fails failed"; exit 1; }
