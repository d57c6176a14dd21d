#!/usr/bin/env bash
# The installed package, used from outside the tree: `cmake --install` into a temporary
# prefix, then a consumer project built against that prefix alone, by find_package(snav)
# and by pkg-config, and run on the installed paper map.
# Usage: consumer_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build="$1"
src="$2"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
prefix="$tmp/prefix"
cmake="${CMAKE:-cmake}"

fail() { echo "FAIL: $*" >&2; exit 1; }

"$cmake" --install "$build" --prefix "$prefix" >"$tmp/install.log" || { cat "$tmp/install.log"; fail "cmake --install"; }
config="$(find "$prefix" -name snavConfig.cmake)"
[[ -n "$config" ]] || fail "no snavConfig.cmake under the prefix"
[[ -x "$prefix/bin/snav" ]] || fail "snav binary not installed"
[[ -f "$prefix/include/snav/build_info.h" ]] || fail "generated build_info.h not installed"
scene="$prefix/share/snav/scenes/snav_paper.yaml"
[[ -f "$scene" ]] || fail "scenes not installed"
# The package must not point back into the source or build tree, nor name build-only targets.
if grep -rlE "$src/(src|include)|$build|snav_warnings|snav_test_support" "$prefix/lib" \
     --include='*.cmake' --include='*.pc'; then
  fail "the installed package refers to the source/build tree or a build-only target"
fi

# find_package(snav) against the prefix only.
gen=()
command -v ninja >/dev/null && gen=(-G Ninja)
"$cmake" -S "$src/tests/package/consumer" -B "$tmp/consumer" "${gen[@]}" \
  -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$prefix" >"$tmp/configure.log" 2>&1 ||
  { cat "$tmp/configure.log"; fail "consumer configure"; }
"$cmake" --build "$tmp/consumer" >"$tmp/build.log" 2>&1 || { cat "$tmp/build.log"; fail "consumer build"; }
out="$("$tmp/consumer/snav_consumer" "$scene")" || fail "consumer run: $out"
echo "cmake consumer: $out"
[[ "$out" =~ Success,\ path\ [0-9]+\.[0-9]+\ m ]] || fail "unexpected consumer output: $out"

# pkg-config: the same program from the flags alone.
pc="$(find "$prefix" -name snav.pc)"
[[ -n "$pc" ]] || fail "no snav.pc under the prefix"
export PKG_CONFIG_PATH="$(dirname "$pc")"
flags="$(pkg-config --cflags --libs snav)" || fail "pkg-config --cflags --libs snav"
libdir="$(pkg-config --variable=libdir snav)"
for lib in $(pkg-config --libs-only-l snav | tr ' ' '\n' | sed -n 's/^-lsnav_/snav_/p'); do
  [[ -f "$libdir/lib$lib.a" ]] || fail "pkg-config names $lib, not in $libdir"
done
read -r -a argv <<<"$flags"
"${CXX:-c++}" -std=c++17 -O1 "$src/tests/package/consumer/main.cc" -o "$tmp/pc_consumer" "${argv[@]}" \
  >"$tmp/pc_build.log" 2>&1 || { cat "$tmp/pc_build.log"; fail "compile with pkg-config flags: $flags"; }
out="$("$tmp/pc_consumer" "$scene")" || fail "pkg-config consumer run: $out"
echo "pkg-config consumer: $out"
[[ "$out" =~ Success,\ path\ [0-9]+\.[0-9]+\ m ]] || fail "unexpected pkg-config consumer output: $out"
