# Shared by the end-to-end scripts: source it with the snav binary and the source root as
# $1 and $2. Sets snav, root, tmp (removed on exit) and fails; defines fail, check, said and
# strip_wall.
set -u
snav="$(cd "$(dirname "$1")" && pwd)/$(basename "$1")"; root="$(cd "$2" && pwd)"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fails=0
fail() { echo "FAIL $*"; fails=$((fails+1)); }
check() {  # check NAME EXPECTED_RC CMD...: stdout in $tmp/out, stderr in $tmp/err
  local name=$1 want=$2; shift 2
  "$@" >"$tmp/out" 2>"$tmp/err"; local rc=$?
  if [[ $rc -ne $want ]]; then fail "$name: exit $rc, want $want"; cat "$tmp/err"; else echo "ok   $name"; fi
}
said() {  # said PATTERN WHAT: the last check's stderr ($tmp/err) holds PATTERN, else WHAT fails
  grep -q -- "$1" "$tmp/err" || { fail "$2"; cat "$tmp/err"; }
}
strip_wall() {  # strip_wall RESULTS.jsonl: its lines without wall-clock times, keys sorted
  python3 -c "
import json, sys
for l in open(sys.argv[1]):
    j = json.loads(l); j.pop('wall', None); print(json.dumps(j, sort_keys=True))" "$1"
}
