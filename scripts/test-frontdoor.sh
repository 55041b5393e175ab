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
# a run whose memory estimate exceeds what the machine has free is refused up front, with the estimate
PPCONV_MEMORY_LIMIT_BYTES=1000000 expect_bad "more memory than available" "$T/o-mem" builtin:demo memory MiB -- render builtin:demo --out "$T/o-mem"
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

# ------------------------------------------------------------------ mistakes that used to succeed
expect_bad "--waves-scope matching no signal" "$T/o-scope9" "top.core.pipe[9]" --waves-scope -- \
  render base.toml --level cycle --waves "$T/o-scope9/w.fst" --waves-scope 'top.core.pipe[9]' --out "$T/o-scope9"
expect_bad "--waves-scope: one prefix of a list matching nothing" "$T/o-scope2" "top.pipe" --waves-scope -- \
  render base.toml --level cycle --waves "$T/o-scope2/w.fst" --waves-scope 'top.core.pipe[1],top.pipe' --out "$T/o-scope2"
expect_bad "--waves-window after the frame" "$T/o-win" --waves-window "at most" -- \
  render base.toml --level cycle --waves "$T/o-win/w.fst" --waves-window 9000000:9000100 --out "$T/o-win"
expect_bad "--waves without a level that has waves" "$T/o-wlevel" --waves golden-float -- \
  render base.toml --waves "$T/o-wlevel/w.fst" --out "$T/o-wlevel"
expect_bad "table 1 --V 8 --Np 4 (options Table 1 does not use)" "" "table 1" --V -- table 1 --V 8 --Np 4
expect_bad "table 2 --memory-cycle-ns" "" "table 2" --memory-cycle-ns -- table 2 --memory-cycle-ns 4
expect_bad "table 2 --level rtl" "" "table 2" --level -- table 2 --level rtl
expect_bad "table 4 --level cycle" "" "table 4" --level -- table 4 --level cycle
expect_bad "table 4 --fault" "" "table 4" --fault -- table 4 --fault folding+1
expect_bad "table 4 --memory-cycle-ns 0" "" --memory-cycle-ns -- table 4 --memory-cycle-ns 0
check "... names the option once" test "$(grep -o -- '--memory-cycle-ns' "$T/err.txt" | wc -l)" -eq 1
expect_bad "table 4 --memory-cycle-ns below a picosecond" "" --memory-cycle-ns picosecond -- table 4 --memory-cycle-ns 0.0001

# ------------------------------------------------------------------ hostile inputs
expect_bad "--threads 100000 at the ray caster" "$T/o-thr" --threads -- \
  render base.toml --level raycast --threads 100000 --out "$T/o-thr"
run render base.toml --level raycast --threads 1024 --out "$T/o-thr2" --quiet
check "--threads 1024 at the ray caster renders (capped at the rows)" test "$rc" -eq 0
expect_bad "view.yaw = 1e308" "$T/o-yaw" base.toml view.yaw -- render base.toml --set view.yaw=1e308 --out "$T/o-yaw"
expect_bad "view.distance = 1e17" "$T/o-dist" base.toml view.distance -- \
  render base.toml --set view.projection=perspective --set view.distance=1e17 --out "$T/o-dist"
expect_bad "memory cycle below 1 ps at the cycle level" "$T/o-tm" base.toml hardware.memory_cycle_ns -- \
  render base.toml --level cycle --set hardware.memory_cycle_ns=0.0001 --out "$T/o-tm"
expect_bad "memory cycle below 1 ps at the tlm level" "$T/o-tm2" base.toml hardware.memory_cycle_ns -- \
  render base.toml --level tlm --set hardware.memory_cycle_ns=1e-9 --out "$T/o-tm2"
mkdir -p adir
expect_bad "a folder as the scene" "$T/o-dir" adir scene -- render adir --out "$T/o-dir"
mkdir -p fifo
mkfifo fifo/v.raw
printf '[volume]\nsource = "raw"\npath = "v.raw"\ndims = [4, 4, 4]\n' >fifo/s.toml
# (a blocked open would hang: the timeout makes that a failure, not a hung suite)
"$PPCONV" render fifo/s.toml --out "$T/o-fifo" </dev/null >"$T/out.txt" 2>"$T/err.txt" &
fpid=$!
( sleep 20; kill -9 $fpid 2>/dev/null ) &
wpid=$!
wait $fpid
rc=$?
kill $wpid 2>/dev/null
check "a FIFO as the volume: exit 2 without blocking" test "$rc" -eq 2
check "... naming volume.path" grep -qF "volume.path" "$T/err.txt"
mkdir -p "$T/o-taken/final.exr"
run render base.toml --out "$T/o-taken"
check "an output name taken by a folder: exit 2 before any work" test "$rc" -eq 2
check "... one line naming --out" bash -c "one_line() { [ \"\$(wc -l <\"\$1\")\" -eq 1 ]; }; one_line '$T/err.txt' && grep -qF -- --out '$T/err.txt'"
check "... and nothing else written" test "$(ls -A "$T/o-taken")" = "final.exr"
printf 'x' >"$T/notadir"
expect_bad "--out names a file" "" notadir --out -- render base.toml --out "$T/notadir"

# ------------------------------------------------------------------ verdicts
run table 1
check "table 1 exits 0" test "$rc" -eq 0
check "table 1 prints its verdict against vectors/" grep -qE '^verdict: match: all 80 compared against .*vectors/table1/expected.json' "$T/out.txt"
run table 2 --json
json_checks "$T/out.txt" "table 2 --json carries the verdict | j['verdict']['result'] == 'match' and j['verdict']['compared'] == 48 and j['verdict']['against'].endswith('vectors/table2/expected.json')"
run table 3 --V 16 --Np 4 --json
check "table 3 --V 16 --Np 4 exits 0" test "$rc" -eq 0
json_checks "$T/out.txt" "table 3's verdict is on the paper's formulas | j['verdict']['result'] == 'match' and j['verdict']['compared'] == 4"
run table 3 --V 16 --Np 4 --fault folding+1
check "table 3 of a faulted design exits 1" test "$rc" -eq 1
check "... printing the mismatch" grep -qF "folding_delay measured 2, the paper's formula 1" "$T/out.txt"
run render base.toml --level cycle --out "$T/o-sum"
check "the cycle summary prints the cross-check" grep -qE '^cross-check +bit-exact against golden-fixed' "$T/out.txt"
check "the cycle summary labels the simulated rate" grep -qE 'M cycles/s simulated \(cycles / sc_start time' "$T/out.txt"
check "the cycle summary labels the wall rate" grep -qE "M cycles/s wall \(cycles / the level's wall time" "$T/out.txt"
run render base.toml --level tlm --out "$T/o-sumt"
check "the tlm summary prints the cross-check" grep -qE '^cross-check +bit-exact against golden-fixed' "$T/out.txt"
check "the tlm summary says its cycles are estimated" grep -qE '^cycles +[0-9]+ \(estimated' "$T/out.txt"

# ------------------------------------------------------------------ signals, published sets
# run_bg SECONDS|PATTERN SIGNAL ARGS...: starts ppconv ARGS, sends SIGNAL after SECONDS (or 1 s
# after stderr shows PATTERN: the simulation started, on a loaded machine too); sets rc and
# `stop_s`, the time from the signal to the process's end
run_bg() {
  local wait_s=$1 sig=$2
  shift 2
  : >"$T/err.txt"  # (not the previous command's stderr)
  "$PPCONV" "$@" </dev/null >"$T/out.txt" 2>>"$T/err.txt" &
  local pid=$!
  if [[ $wait_s =~ ^[0-9.]+$ ]]; then
    sleep "$wait_s"
  else  # a pattern: wait (up to 120 s, a loaded machine) until stderr shows it, then 1 s more
    local n=0
    while ! grep -qE -- "$wait_s" "$T/err.txt" 2>/dev/null && [ $n -lt 1200 ] && kill -0 "$pid" 2>/dev/null; do
      sleep 0.1
      n=$((n + 1))
    done
    sleep 1
  fi
  local t0
  t0=$(date +%s%N)
  kill -s "$sig" "$pid"
  wait "$pid"
  rc=$?
  stop_s=$(( ($(date +%s%N) - t0) / 1000000 ))
}
W="$T/sigint"
mkdir -p "$W"
printf 'earlier\n' >"$W/final.exr"
printf 'earlier\n' >"$W/report.json"
printf 'mine\n' >"$W/notes.txt"
run_bg 'rendering\.\.\.' INT render builtin:sphere256 --level cycle --waves "$W/w.fst" --out "$W"
check "SIGINT at the cycle level: exit 130" test "$rc" -eq 130
check "... within a second of the signal (${stop_s} ms)" test "$stop_s" -lt 1000
check "... says where it stopped" grep -qE 'interrupted by SIGINT at cycle [0-9]+ of at most [0-9]+, slice [0-9]+ of 256' "$T/err.txt"
check "... leaves the earlier final.exr untouched" test "$(cat "$W/final.exr")" = earlier
check "... leaves the earlier report.json untouched" test "$(cat "$W/report.json")" = earlier
check "... leaves the user's file untouched" test "$(cat "$W/notes.txt")" = mine
check "... no temporaries, no new image" test "$(ls -A "$W" | sort | tr '\n' ' ')" = "final.exr notes.txt report.json w.fst w.gtkw "
if command -v fst2vcd >/dev/null; then
  check "... the waves of what was simulated open (fst2vcd)" bash -c "fst2vcd '$W/w.fst' | grep -q 'top.core' 2>/dev/null || fst2vcd '$W/w.fst' | grep -q 'scope module core'"
fi
G="$T/sigterm"
mkdir -p "$G"
printf 'earlier\n' >"$G/final.png"
run_bg 2 TERM render builtin:sphere256 --level raycast --set render.raycast_supersample=4 --threads 1 --out "$G"
check "SIGTERM at the ray caster: exit 143" test "$rc" -eq 143
check "... within a second of the signal (${stop_s} ms)" test "$stop_s" -lt 1000
check "... says so on stderr" grep -qF "interrupted by SIGTERM" "$T/err.txt"
check "... leaves only the earlier output" test "$(ls -A "$G" | tr '\n' ' ')" = "final.png "
check "... untouched" test "$(cat "$G/final.png")" = earlier

run_bg 1 INT table 3
check "SIGINT during table 3 (its simulations in child processes): exit 130" test "$rc" -eq 130
check "... within a second of the signal (${stop_s} ms)" test "$stop_s" -lt 1000
sleep 0.3
check "... no simulation left running" test -z "$(pgrep -f "$PPCONV table 3")"

# stale temporaries of an ended process are removed, a user's files kept
S="$T/stale"
mkdir -p "$S"
sh -c 'exit 0' &
deadpid=$!
wait $deadpid
: >"$S/.final.exr.tmp$deadpid"
: >"$S/w.fst.tmp-$deadpid-0"
: >"$S/w.fst.tmp-$deadpid-0.hier"
: >"$S/.keep.tmp"
run render base.toml --out "$S" --quiet
check "a render into a folder with stale temporaries exits 0" test "$rc" -eq 0
check "... removes them and keeps the rest" test "$(ls -A "$S" | sort | tr '\n' ' ')" = ".keep.tmp baseplane.exr final.exr final.png report.json "
json_checks "$S/report.json" "report.json is the manifest of the set | sorted(j['outputs']) == ['baseplane.exr', 'final.exr', 'final.png'] and all(len(v['crc32']) == 8 and v['bytes'] > 0 for v in j['outputs'].values())
the manifest's sizes are the files' | all(__import__('os').path.getsize('$S/' + k) == v['bytes'] for k, v in j['outputs'].items())
the manifest's CRC-32s are the files' | all('%08x' % __import__('zlib').crc32(open('$S/' + k, 'rb').read()) == v['crc32'] for k, v in j['outputs'].items())"

# a long run says so near its start, and shows its progress on stderr (plain lines off a terminal)
export PPCONV_WARN_AFTER_S=3  # the limit (60 s) lowered, so that a 20 s run shows the warning
run_bg ' left$' INT render builtin:sphere256 --level cycle --out "$T/long"
unset PPCONV_WARN_AFTER_S
check "a run over the limit warns near its start" grep -qE '^ppconv: cycle: this run will take up to [0-9.]+ (s|min)' "$T/err.txt"
check "... and shows its progress (done, rate, time left)" grep -qE '^ppconv: cycle: [0-9]+ of at most [0-9]+ cycles \([0-9]+%\), .* cycles/s, .* elapsed, at most .* left$' "$T/err.txt"
check "... and stops on SIGINT (exit 130)" test "$rc" -eq 130
PPCONV_WARN_AFTER_S=3 run_bg 3 INT render builtin:sphere256 --level cycle --out "$T/long" --quiet
check "--quiet silences the warning and the progress" test -z "$(grep -v 'interrupted by SIGINT' "$T/err.txt")"
check "... (the run was interrupted: exit 130)" test "$rc" -eq 130

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
