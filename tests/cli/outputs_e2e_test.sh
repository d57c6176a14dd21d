#!/usr/bin/env bash
# No output may replace an input: every command given an output that is one of its inputs
# (the same name, a hard link, a symbolic link, a file an input names such as a map's
# image, a shard folder it merges) refuses with exit 2 and leaves every file as it was;
# a command whose second output cannot be written leaves no first one; nothing is written
# through a link planted beside an output, and no temporary file is left behind.
source "$(dirname "${BASH_SOURCE[0]}")/e2e_lib.sh" "$1" "$2"
cd "$tmp"
cp "$root/scenes/snav_paper.yaml" s.yaml
cp "$root/models/diffbot.urdf" r.urdf
printf '1,3\n4,3\n' >p.csv
cp "$root/tests/building/data/flat_bim.json" plan.json
# A small occupancy map of two rooms, its image beside it.
"$snav" export "$root/tests/cli/bad_input/two_rooms.yaml" --format occupancy -o map.yaml \
  >/dev/null 2>&1 || fail "export of the occupancy map fixture"
ln s.yaml hard.yaml
ln -s s.yaml soft.yaml
digests() { sha256sum s.yaml r.urdf p.csv plan.json map.yaml map.pgm; }
before=$(digests)

# refused NAME CMD...: exit 2, an error naming the clash, every input unchanged.
refused() {
  local name=$1; shift
  check "$name" 2 "$@"
  grep -qE "is an input of this command too|two outputs would be written" "$tmp/err" ||
    { fail "$name: no word of the clash"; cat "$tmp/err"; }
  [[ "$(digests)" == "$before" ]] || fail "$name: an input changed"
}
run=(run s.yaml --from kitchen --to lobby --max-time 30)
refused run-trajectory-is-scene "$snav" "${run[@]}" --trajectory s.yaml
refused run-trajectory-is-hard-link "$snav" "${run[@]}" --trajectory hard.yaml
refused run-trajectory-is-symlink "$snav" "${run[@]}" --trajectory soft.yaml
refused run-trajectory-is-urdf "$snav" "${run[@]}" --robot r.urdf --trajectory r.urdf
refused run-trajectory-is-profile "$snav" "${run[@]}" --robot r.urdf --trajectory r.profile.yaml
refused run-trajectory-is-path "$snav" run s.yaml --path p.csv --max-time 30 --trajectory p.csv
refused import-out-is-image "$snav" import map.yaml -o map.pgm
refused import-svg-is-image "$snav" import map.yaml -o imported.yaml --svg map.pgm
refused import-out-is-source "$snav" import plan.json -o plan.json
refused map-svg-is-scene "$snav" map s.yaml --svg s.yaml
refused plan-svg-is-scene "$snav" plan s.yaml --from kitchen --to lobby --svg soft.yaml
refused scene-out-is-scene "$snav" scene s.yaml -o s.yaml
refused scene-out-is-robot "$snav" scene s.yaml --robot r.urdf -o r.urdf
refused export-out-is-scene "$snav" export s.yaml --format sgraphs-echo -o s.yaml
refused export-two-outputs-one-file "$snav" export s.yaml --format sgraphs-echo -o e.yaml --doorways-out e.yaml
[[ ! -e imported.yaml && ! -e imported.svg && ! -e e.yaml ]] || fail "a refused command wrote an output"

# The map names its image s.svg: an import to s.yaml would draw over it (the default drawing).
mkdir -p named && cp map.pgm named/s.svg && sed 's/^image: .*/image: s.svg/' map.yaml >named/m.yaml
img=$(sha256sum <named/s.svg)
check import-drawing-is-the-maps-image 2 "$snav" import named/m.yaml -o named/s.yaml
said "is an input of this command too" "the drawing over the map's image is not refused"
[[ "$(sha256sum <named/s.svg)" == "$img" && ! -e named/s.yaml ]] ||
  fail "import wrote its scene, or drew over the map's image"

# A campaign merged into one of its own shards.
suite="$tmp/suite.yaml"
cat >"$suite" <<EOF
name: outputs
defaults: {scene: $tmp/s.yaml, robot: $root/models/diffbot.urdf, iterations: 1000, max_time: 40}
cases:
  - {id: a, from: kitchen, to: lobby}
EOF
check regress-shard 0 "$snav" regress "$suite" --out sh_0 --shard 0/1 --render none
shard=$(sha256sum <sh_0/results.jsonl)
check merge-into-a-shard 2 "$snav" merge "$suite" sh_0 --out sh_0
said "is an input of this command too" "merging into a shard is not refused"
[[ "$(sha256sum <sh_0/results.jsonl)" == "$shard" ]] || fail "merge rewrote the shard it read"
check regress-baseline-is-scene 2 "$snav" regress "$suite" --out out_b --baseline s.yaml --update-baseline --render none
[[ "$(digests)" == "$before" ]] || fail "--update-baseline over the scene changed it"

# All or nothing: the second output cannot be written (its folder is a file), so the first
# is not written either.
check export-second-output-blocked 2 "$snav" export s.yaml --format sgraphs-echo -o first.yaml \
  --doorways-out p.csv/doorways.yaml
[[ ! -e first.yaml ]] || fail "the first output was written though the second was refused"

# A link planted at the name a temporary file once had is never written through; nothing
# temporary is left beside the outputs.
echo keep >victim
ln -s victim drawing.svg.tmp
check map-with-planted-link 0 "$snav" map s.yaml --svg drawing.svg
[[ "$(cat victim)" == keep ]] || fail "an output was written through a planted link"
mkfifo fifo.svg.tmp
check map-with-planted-fifo 0 timeout 60 "$snav" map s.yaml --svg fifo.svg
leftover=$(find . -name '.*.tmp' | head -3)
[[ -z "$leftover" ]] || fail "temporary files left behind: $leftover"

# Empty output names are refused, not ignored.
check run-empty-trajectory 2 "$snav" "${run[@]}" --trajectory ''
said "output path is empty" "an empty --trajectory is not refused"
exit $((fails > 0))
