#!/usr/bin/env bash
# cmake --install of a build into a scratch prefix (CTest `cli_install`, label cli): ppconv, the
# vectors, the save files and the scenes land under the prefix, and the installed ppconv judges its
# tables against the vectors beside its prefix, not the source tree's.
# Usage: scripts/test-install.sh CMAKE BUILD_DIR
set -u
CMAKE=$1
BUILD=$2
T=$(mktemp -d "${TMPDIR:-/tmp}/ppconv-install.XXXXXX") || exit 2
trap 'rm -rf "$T"' EXIT
passed=0
failed=0
check() {
  local name=$1
  shift
  if "$@"; then echo "ok   $name"; passed=$((passed + 1)); else echo "FAIL $name"; failed=$((failed + 1)); fi
}
"$CMAKE" --install "$BUILD" --prefix "$T/prefix" >"$T/install.log" 2>&1
check "cmake --install exits 0" test $? -eq 0
P="$T/prefix/bin/ppconv"
check "installs bin/ppconv" test -x "$P"
check "installs the vectors" test -s "$T/prefix/share/ppconv/vectors/table1/expected.json"
check "installs the save files" test -s "$T/prefix/share/ppconv/waves/fig11a.gtkw"
check "installs the scenes" test -s "$T/prefix/share/ppconv/scenes/demo.toml"
cd "$T" || exit 2
"$P" --version >"$T/out.txt" 2>&1
check "the installed ppconv runs (--version)" grep -q '^ppconv ' "$T/out.txt"
"$P" table 1 >"$T/out.txt" 2>&1
check "the installed ppconv's table 1 matches" test $? -eq 0
check "... against the vectors beside its prefix" grep -qF "against $T/prefix/share/ppconv/vectors/table1/expected.json" "$T/out.txt"
# the installed copy is what it reads: a changed cell there is a mismatch
python3 - "$T/prefix/share/ppconv/vectors/table1/expected.json" <<'PY'
import json, sys
p = sys.argv[1]
j = json.load(open(p))
j[0]["value"] = ["v999"]
json.dump(j, open(p, "w"))
PY
"$P" table 1 >"$T/out.txt" 2>&1
check "... so that a changed installed vector is a mismatch (exit 1)" test $? -eq 1
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
