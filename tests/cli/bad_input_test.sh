#!/usr/bin/env bash
# Every row of the "Bad input" table in docs/errors.md, run as written: the exit status and
# the message fragment must be what the table says, and a refused input writes nothing (no
# `out/` appears). The table is the test's data, so docs/errors.md cannot drift from the code.
source "$(dirname "${BASH_SOURCE[0]}")/e2e_lib.sh" "$1" "$2"
work="$tmp/work"; mkdir -p "$work"
for d in tests scenes models; do ln -s "$root/$d" "$work/$d"; done
rows=0
while IFS= read -r line; do
  # | N | input | `snav ...` | exit | `message` |
  IFS='|' read -r _ num what cmd want msg _ <<<"$line"
  num=$(echo "$num" | xargs); want=$(echo "$want" | xargs)
  cmd=$(sed -E 's/^ *`(.*)` *$/\1/' <<<"$cmd"); msg=$(sed -E 's/^ *`(.*)` *$/\1/' <<<"$msg")
  [[ "$cmd" == snav\ * ]] || { fail "row $num: the command must start with snav: $cmd"; continue; }
  rows=$((rows+1))
  (cd "$work" && eval "\"$snav\" ${cmd#snav }") >"$tmp/out" 2>"$tmp/err"; rc=$?
  if [[ $rc -ne $want ]]; then fail "row $num ($what): exit $rc, want $want"; cat "$tmp/err"; continue; fi
  if ! grep -qF -- "$msg" "$tmp/err" "$tmp/out"; then
    fail "row $num ($what): no '$msg' in the output:"; cat "$tmp/err"; continue
  fi
  if [[ $want -eq 2 && -e "$work/out" ]]; then fail "row $num ($what): a refused input wrote out/"; fi
  rm -rf "$work/out"
  echo "ok   row $num: $what"
done < <(sed -n '/<!-- bad-input-table:begin -->/,/<!-- bad-input-table:end -->/p' "$root/docs/errors.md" \
         | grep -E '^\| *[0-9]+ *\|')
((rows >= 25)) || fail "the bad-input table of docs/errors.md has $rows rows, want at least 25"
exit $((fails > 0))
