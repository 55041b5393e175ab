#!/usr/bin/env bash
# End-to-end tests of the front door (CTest `cli_frontdoor`, label cli): --version, reports that
# rerun their run bit for bit, `scenes --show`, mistakes that used to succeed, hostile inputs,
# the tables' verdicts, signals, published output sets.
# Usage: scripts/test-frontdoor.sh PATH-TO-PPCONV
# Prints one line per check (ok / FAIL) and ends with "N passed, M failed".
set -u

if [ $# -lt 1 ] || [ ! -x "$1" ]; then
  echo "usage: $0 PATH-TO-PPCONV (an executable)" >&2
  exit 2
fi
PPCONV=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
SRC=$(cd "$(dirname "$0")/.." && pwd)
command -v python3 >/dev/null || { echo "test-frontdoor.sh: python3 is required" >&2; exit 2; }

T=$(mktemp -d "${TMPDIR:-/tmp}/ppconv-frontdoor.XXXXXX") || exit 2
trap 'rm -rf "$T"' EXIT
cd "$T" || exit 2

passed=0
failed=0
ok() { echo "ok   $1"; passed=$((passed + 1)); }
fail() { echo "FAIL $1${2:+ -- $2}"; failed=$((failed + 1)); }
check() {  # check NAME COMMAND...: ok if the command succeeds
  local name=$1
  shift
  if "$@"; then ok "$name"; else fail "$name"; fi
}
rc=0
run() {  # ppconv ARGS, stdout and stderr in $T/out.txt, $T/err.txt; sets rc
  "$PPCONV" "$@" </dev/null >"$T/out.txt" 2>"$T/err.txt"
  rc=$?
}
one_line() { [ "$(wc -l <"$1")" -eq 1 ] && [ -n "$(tr -d '\n' <"$1")" ]; }
absent_or_empty() { [ ! -e "$1" ] || { [ -d "$1" ] && [ -z "$(ls -A "$1")" ]; }; }

# expect_bad NAME OUTDIR NEEDLE... -- ARGS...: exit 2, one line on stderr holding every NEEDLE,
# nothing on stdout, OUTDIR absent or empty ("" for none).
expect_bad() {
  local name=$1 outdir=$2
  shift 2
  local needles=()
  while [ $# -gt 0 ] && [ "$1" != -- ]; do needles+=("$1"); shift; done
  shift
  run "$@"
  local err
  err=$(head -c 400 "$T/err.txt" | tr '\n' '|')
  if [ "$rc" -eq 2 ]; then ok "$name: exit 2"; else fail "$name: exit 2" "got $rc; stderr: $err"; fi
  if one_line "$T/err.txt"; then ok "$name: one line"; else fail "$name: one line" "got: $err"; fi
  local missing=""
  for n in "${needles[@]}"; do grep -qF -- "$n" "$T/err.txt" || missing="$missing '$n'"; done
  if [ -z "$missing" ]; then ok "$name: names ${needles[*]}"; else fail "$name: names ${needles[*]}" "missing$missing in: $err"; fi
  if [ ! -s "$T/out.txt" ]; then ok "$name: nothing on stdout"; else fail "$name: nothing on stdout" "$(head -c 200 "$T/out.txt")"; fi
  [ -z "$outdir" ] && return 0
  if absent_or_empty "$outdir"; then ok "$name: no output"; else fail "$name: no output" "found: $(ls -A "$outdir" | tr '\n' ' ')"; fi
}

PYCHECK='
import json, sys
path, checks = sys.argv[1], [l.split(" | ", 1) for l in sys.argv[2].splitlines() if l.strip()]
try:
    with open(path) as f:
        j = json.load(f)
except Exception as e:
    for name, _ in checks:
        print("FAIL\t%s\t%s does not parse as JSON: %s" % (name, path, e))
    sys.exit(0)
for name, expr in checks:
    try:
        good = bool(eval(expr, {"j": j, "json": json}))
        why = "false: " + expr
    except Exception as e:
        good, why = False, "%s: %s" % (type(e).__name__, e)
    print("ok\t%s" % name if good else "FAIL\t%s\t%s" % (name, why))
'
json_checks() {
  local status name why
  while IFS=$'\t' read -r status name why; do
    if [ "$status" = ok ]; then ok "$name"; else fail "$name" "$why"; fi
  done < <(python3 -c "$PYCHECK" "$1" "$2")
}
same_files() {  # same_files DIR1 DIR2 FILE...: byte-identical
  local a=$1 b=$2
  shift 2
  for f in "$@"; do cmp -s "$a/$f" "$b/$f" || return 1; done
}

cat >base.toml <<'EOT'
[volume]
source = "builtin"
name = "sphere"
size = [16, 16, 16]
[view]
image = [32, 32]
EOT

# ------------------------------------------------------------------------------ --version
run --version
check "--version exits 0" test "$rc" -eq 0
check "--version prints the version and the commit" grep -qE '^ppconv [0-9]+\.[0-9]+.* \(commit ([0-9a-f]{40}(-dirty)?|unknown)\)$' "$T/out.txt"
VERSION_LINE=$(cat "$T/out.txt")

# ------------------------------------------------------------------------------ reports rerun
A="$T/a"
run render builtin:fig11a --set view.yaw=-60 --set kernel.name=lagrange3 --out "$A" --quiet --threads 2
check "render with --set exits 0" test "$rc" -eq 0
json_checks "$A/report.json" "report: schema_version 2 | j['schema_version'] == 2
report: the resolved scene has the --set yaw | j['resolved_scene']['view']['yaw'] == -60
report: the resolved scene has the --set kernel | j['resolved_scene']['kernel']['name'] == 'lagrange3'
report: the resolved scene has every section | set(j['resolved_scene']) == {'description', 'volume', 'transfer', 'view', 'kernel', 'hardware', 'format', 'render'}
report: the resolved scene has the defaults | j['resolved_scene']['hardware']['memory_cycle_ns'] == 8 and j['resolved_scene']['format']['guard_bits'] == 4
report: the resolved scene records the level run | j['resolved_scene']['render']['level'] == 'golden-float'
report: the --set list | j['overrides'] == ['view.yaw=-60', 'kernel.name=lagrange3']
report: the command line | j['run']['argv'][1:4] == ['render', 'builtin:fig11a', '--set'] and 'view.yaw=-60' in j['run']['command_line']
report: version and commit as --version prints them | 'ppconv %s (commit %s)' % (j['run']['version'], j['run']['commit']) == '''$VERSION_LINE'''
report: date, host, cores, threads | j['run']['date'].endswith('Z') and len(j['run']['host']) > 0 and j['run']['cores'] >= 1 and j['run']['threads'] == 2"

B="$T/b"
(cd / && "$PPCONV" render "$A/report.json" --out "$B" --quiet) >"$T/out.txt" 2>"$T/err.txt"
check "render REPORT.json exits 0 (from another folder)" test $? -eq 0
check "render REPORT.json gives the same image bits" same_files "$A" "$B" final.exr baseplane.exr final.png
json_checks "$B/report.json" "rerun report: the same resolved scene | j['resolved_scene'] == json.load(open('$A/report.json'))['resolved_scene']
rerun report: says what it reran | j['rerun_of'] == '$A/report.json'
rerun report: the threads of the run it reran | j['run']['threads'] == 2"
C="$T/c"
run render --from-report "$A/report.json" --out "$C" --quiet
check "render --from-report exits 0" test "$rc" -eq 0
check "render --from-report gives the same image bits" same_files "$A" "$C" final.exr baseplane.exr final.png
D="$T/d"
run render "$A/report.json" --set kernel.name=nearest --out "$D" --quiet
check "render REPORT.json --set overrides the report" test "$rc" -eq 0
check "... and changes the image" test -n "$(cmp "$A/final.exr" "$D/final.exr" 2>&1)"

# a cycle-level run and a raw volume by a relative path rerun from another folder
mkdir -p raw/data
python3 -c 'import sys; open(sys.argv[1], "wb").write(bytes((i * 37) & 255 for i in range(8 * 8 * 8)))' raw/data/v.raw
printf '[volume]\nsource = "raw"\npath = "data/v.raw"\ndims = [8, 8, 8]\n[view]\nimage = [16, 16]\nyaw = 10.25\n[render]\nlevel = "cycle"\n' >raw/s.toml
run render raw/s.toml --out "$T/rc1" --quiet
check "a cycle-level raw scene renders" test "$rc" -eq 0
(cd / && "$PPCONV" render "$T/rc1/report.json" --out "$T/rc2" --quiet) >"$T/out.txt" 2>"$T/err.txt"
check "its report reruns from another folder" test $? -eq 0
check "... at the cycle level with the same bits" same_files "$T/rc1" "$T/rc2" final.exr baseplane.exr final.png
json_checks "$T/rc2/report.json" "the rerun is at the cycle level | j['level'] == 'cycle'"
run render base.toml --level cycle --fault folding+1 --out "$T/f1" --quiet
check "a faulted run fails its cross-check (exit 1)" test "$rc" -eq 1
run render "$T/f1/report.json" --out "$T/f2" --quiet
check "its rerun injects the same fault and fails again (exit 1)" test "$rc" -eq 1

printf '{"level": "golden-float"}\n' >old.json
expect_bad "a report without a schema" "$T/o-old" old.json schema_version -- render old.json --out "$T/o-old"
printf '{oops\n' >broken.json
expect_bad "a report that is not JSON" "$T/o-broken" broken.json report -- render broken.json --out "$T/o-broken"
expect_bad "SCENE and --from-report" "$T/o-both" --from-report -- render base.toml --from-report "$A/report.json" --out "$T/o-both"

# ------------------------------------------------------------------------------ scenes --show
run scenes --show demo
check "scenes --show demo exits 0" test "$rc" -eq 0
check "scenes --show demo prints its TOML file" cmp -s "$T/out.txt" "$SRC/testbench/frontend/scenes/demo.toml"
run scenes --show builtin:fig11a --resolved
check "scenes --show --resolved exits 0" test "$rc" -eq 0
cp "$T/out.txt" shown.toml
run render shown.toml --out "$T/shown" --quiet
check "the shown scene renders" test "$rc" -eq 0
run render builtin:fig11a --out "$T/fig11a" --quiet
check "... with the built-in scene's bits" same_files "$T/shown" "$T/fig11a" final.exr baseplane.exr
expect_bad "scenes --show of an unknown scene" "" nosuch --show -- scenes --show nosuch

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
