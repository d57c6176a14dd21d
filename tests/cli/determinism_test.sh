#!/usr/bin/env bash
# Determinism: the smoke suite run twice with --jobs 1, and once with --jobs 2,
# writes identical result files. The one part of a result that depends on the machine's
# speed is its `wall` object (planning and simulation seconds), and JUnit's time attributes;
# both are removed before the byte-for-byte comparison, nothing else is.
source "$(dirname "${BASH_SOURCE[0]}")/e2e_lib.sh" "$1" "$2"
suite="$root/scenes/suites/smoke.yaml"
for run in a:1 b:1 c:2; do
  name=${run%%:*}; jobs=${run##*:}
  cp "$root/scenes/suites/smoke.baseline" "$tmp/$name.baseline"
  check "smoke-$name-jobs$jobs" 0 "$snav" regress "$suite" --out "$tmp/$name" --jobs "$jobs" \
    --render none --baseline "$tmp/$name.baseline" --update-baseline
  python3 - "$tmp/$name/results.jsonl" >"$tmp/$name.results" <<'PY' || fail "results of $name unreadable"
import json, sys
for line in open(sys.argv[1]):
    j = json.loads(line)
    assert isinstance(j.pop("wall"), dict)
    print(json.dumps(j, sort_keys=True))
PY
  sed -E 's/ time="[^"]*"//g; s/ timestamp="[^"]*"//g' "$tmp/$name/junit.xml" >"$tmp/$name.junit"
done
[[ $(wc -l <"$tmp/a.results") -eq 4 ]] || fail "want 4 result lines"
for f in results junit baseline; do
  cmp -s "$tmp/a.$f" "$tmp/b.$f" || { fail "two --jobs 1 runs wrote different $f"; diff "$tmp/a.$f" "$tmp/b.$f" | head -5; }
  cmp -s "$tmp/a.$f" "$tmp/c.$f" || { fail "--jobs 1 and --jobs 2 wrote different $f"; diff "$tmp/a.$f" "$tmp/c.$f" | head -5; }
done
# The rewritten baseline is the committed one: this build (GCC Release or clang with the
# sanitizers) reproduces the recorded figures exactly.
cmp -s "$tmp/a.baseline" "$root/scenes/suites/smoke.baseline" ||
  { fail "this build's baseline differs from the committed one"; diff "$root/scenes/suites/smoke.baseline" "$tmp/a.baseline" | head -10; }
exit $((fails > 0))
