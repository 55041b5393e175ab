#!/usr/bin/env bash
# End-to-end tests of the front door (CTest `cli_frontdoor`, label cli): --version, reports that
# rerun their run bit for bit, `scenes --show`, mistakes that used to succeed, hostile inputs,
# the tables' verdicts, signals, published output sets.
# Usage: scripts/test-frontdoor.sh PATH-TO-PPCONV
# Prints one line per check (ok / FAIL) and ends with "N passed, M failed".
set -u

. "$(dirname "$0")/test-lib.sh"
test_init frontdoor "$@"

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
# (the signal once the simulation runs: its progress line shown from the start, so that a loaded
# machine still rendering golden-fixed's reference is not interrupted before the waves open)
PPCONV_PROGRESS_AFTER_S=0 run_bg 'of at most [0-9]+ cycles' INT render builtin:sphere256 --level cycle --waves "$W/w.fst" --out "$W"
check "SIGINT at the cycle level: exit 130" test "$rc" -eq 130
check "... within a second of the signal (${stop_s} ms)" test "$stop_s" -lt 1000
check "... says where it stopped" grep -qE 'interrupted by SIGINT at cycle [0-9]+ of at most [0-9]+, slice [0-9]+ of 256' "$T/err.txt" ||
  { echo "    (its stderr:)"; sed 's/^/    /' "$T/err.txt"; ls -A "$W" | sed 's/^/    (in the folder) /'; }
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
check "... no simulation left running" test -z "$(pgrep -fx "$PPCONV table 3")"  # (-x: this run's command line whole, not a concurrent test's table 3 --V ...)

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

# ------------------------------------------------------------------ vector folders, checked before the replay
# (each field of each file: a bad one is one line naming the file and the field, never an internal error)
mkvf() {  # mkvf DIR: a well-formed folder (2 banks of 4 words, 2 edges) for the cases below to break
  mkdir -p "$1"
  printf -- '-GN_P=2 -GM=2\n' >"$1/params.txt"
  printf 'scene s\nconfiguration c\ncycles 2\nbanks 2\nbank_words 4\nbase_w 2\nbase_h 2\nbase_words 4\n' >"$1/meta.txt"
  printf '0000000000000000000000000\n8000000000000000000000000\n' >"$1/stimulus.hex"
  printf '00\n00\n' >"$1/expected.hex"
  printf '00\n01\n02\n03\n' >"$1/bank0.hex"
  printf '00\n01\n02\n03\n' >"$1/bank1.hex"
}
mkvf vf-meta && sed -i 's/^bank_words 4/bank_words x4/' vf-meta/meta.txt
expect_bad "a vector folder: a count that is not a number" "" vf-meta/meta.txt bank_words -- vectors --check vf-meta
mkvf vf-stim && printf '00000000zz000000000000000\n8000000000000000000000000\n' >vf-stim/stimulus.hex
expect_bad "a vector folder: a stimulus line that is not hex" "" vf-stim/stimulus.hex "line 1" -- vectors --check vf-stim
mkvf vf-short && printf '0000\n8000000000000000000000000\n' >vf-short/stimulus.hex
expect_bad "a vector folder: a short stimulus line" "" vf-short/stimulus.hex "line 1" -- vectors --check vf-short
mkvf vf-len && printf '00\n' >vf-len/expected.hex
expect_bad "a vector folder: expected.hex shorter than cycles" "" vf-len/expected.hex cycles -- vectors --check vf-len
mkvf vf-bank && printf '00\n01\n' >vf-bank/bank1.hex
expect_bad "a vector folder: a bank of the wrong length" "" vf-bank/bank1.hex bank_words -- vectors --check vf-bank
mkvf vf-word && printf '00\n10000\n02\n03\n' >vf-word/bank0.hex
expect_bad "a vector folder: a voxel word of 5 hex digits" "" vf-word/bank0.hex "line 2" -- vectors --check vf-word
mkvf vf-base && sed -i 's/^base_words 4/base_words 5/' vf-base/meta.txt
expect_bad "a vector folder: base_words not base_w x base_h" "" vf-base/meta.txt base_words -- vectors --check vf-base
mkvf vf-miss && rm vf-miss/bank1.hex
expect_bad "a vector folder: a bank file missing" "" vf-miss/bank1.hex missing -- vectors --check vf-miss
mkvf vf-fifo && rm vf-fifo/bank0.hex && mkfifo vf-fifo/bank0.hex
expect_bad "a vector folder: a FIFO as a bank (no blocking read)" "" vf-fifo/bank0.hex "regular file" -- vectors --check vf-fifo
mkvf vf-params
expect_bad "a vector folder of no built configuration" "" vf-params/params.txt params -- vectors --check vf-params

# ------------------------------------------------------------------ progress at every level
# The golden levels show their slices (rows at the ray caster), tlm its cycles, on stderr past two
# seconds (PPCONV_PROGRESS_AFTER_S lowers that limit, so that a short run shows its line): what is
# done of what, the rate, the time left, a plain line off a terminal; stdout holds the summary only.
stdout_clean() { ! grep -q '^ppconv:' "$T/out.txt" && ! grep -q $'\r' "$T/out.txt" && head -1 "$T/out.txt" | grep -q '^level '; }
for lv in golden-float:slices golden-fixed:slices raycast:rows tlm:cycles; do
  l=${lv%%:*} unit=${lv#*:}
  left='about'
  [ "$l" = tlm ] && left='at most'
  of='of'
  [ "$l" = tlm ] && of='of at most'
  PPCONV_PROGRESS_AFTER_S=0 run render builtin:sphere256 --level "$l" --threads 1 --out "$T/p-$l"
  check "progress at $l: the run exits 0" test "$rc" -eq 0
  check "... shows its $unit (done, rate, time left) on stderr" \
    grep -qE "^ppconv: $l: [0-9]+ $of [0-9]+ $unit \([0-9]+%\), .* $unit/s, .* elapsed, $left .* left\$" "$T/err.txt"
  check "... and stdout holds the summary only" stdout_clean
  run render base.toml --level "$l" --out "$T/q-$l"
  check "a fast run at $l shows no progress" test -z "$(grep -E "^ppconv: $l: [0-9]+ of" "$T/err.txt")"
done
# at the default limit (two seconds), a run that takes longer shows its progress (stopped by a
# SIGINT once it has), --quiet none
run_bg ' rows \(' INT render builtin:sphere256 --level raycast --set render.raycast_supersample=8 --threads 1 --out "$T/p-long"
check "a ray caster run past two seconds shows its rows" grep -qE '^ppconv: raycast: [0-9]+ of 256 rows \([0-9]+%\), .* rows/s, [0-9.]+ s elapsed, about .* left$' "$T/err.txt"
check "... not before two seconds" grep -qE '^ppconv: raycast: .* rows/s, [2-9]\.[0-9] s elapsed' "$T/err.txt"
check "... and nothing on stdout" test ! -s "$T/out.txt"
PPCONV_PROGRESS_AFTER_S=0 run render builtin:sphere256 --level golden-fixed --out "$T/p-quiet" --quiet
check "--quiet silences the golden levels' progress" test ! -s "$T/err.txt"

# ------------------------------------------------------------------ waves: widths, reruns
if command -v fst2vcd >/dev/null; then
  # the cycle level dumps each register at its width, signed ones as integers, shown signed decimal
  run render base.toml --level cycle --waves "$T/wc/w.fst" --waves-window 100:140 --out "$T/wc" --quiet
  check "cycle waves: exit 0" test "$rc" -eq 0
  fst2vcd "$T/wc/w.fst" >"$T/wc.vcd" 2>/dev/null
  check "... j_group.W0_D_q dumped as a 14-bit signed integer (stage_bits)" \
    bash -c "awk '/scope module j_group/ { j = 1 } j && /W0_D_q/ { print; exit }' '$T/wc.vcd' | grep -qE 'integer 14 .* W0_D_q'"
  check "... and the .gtkw shows it in signed decimal" \
    bash -c "grep -B1 -x 'top.core.pipe\[0\].j_group.W0_D_q' '$T/wc/w.gtkw' | head -1 | grep -qx '@420'"
  # the rtl level: Verilator dumps the element words at 64 bits; the .gtkw shows each register's
  # own bits (W0-D of the i-group: 9 bits, voxel bits + 1) in signed decimal
  run render base.toml --level rtl --set hardware.pipelines=2 --set kernel.name=lagrange2 --waves "$T/wr/w.fst" --out "$T/wr" --quiet
  if [ "$rc" -eq 0 ]; then
    R=top.core.rtl.ppconv_core.pipe[0].i_group.W0_D
    fst2vcd "$T/wr/w.fst" 2>/dev/null | awk '/scope module i_group/ { i = 1 } i && / W0_D / { print; exit }' >"$T/wr.var"
    check "rtl waves: W0_D is a 64-bit vector in the dump" grep -qE 'wire 64 .* W0_D \[63:0\]' "$T/wr.var"
    bits=""
    for i in 55 56 57 58 59 60 61 62 63; do bits="$bits ($i)$R[63:0]"; done
    check "... the .gtkw shows its 9 bits [8:0] in signed decimal" \
      bash -c "grep -B1 -xF '#{$R[8:0]}$bits' '$T/wr/w.gtkw' | head -1 | grep -qx '@420'"
  else
    echo "skip the rtl waves (no verilated configuration with N_p 2 in this build)"
  fi
fi
# a rerun from a report redoes its waves: the scope and the window, the dump into its --out
run render base.toml --level cycle --waves "$T/wv1/w.fst" --waves-window 20:60 --waves-scope top.core.address_generator \
  --out "$T/wv1" --quiet
check "a run with waves exits 0" test "$rc" -eq 0
json_checks "$T/wv1/report.json" "its report records the waves options | j['run']['waves']['file'] == 'w.fst' and j['run']['waves']['scope'] == ['top.core.address_generator'] and j['run']['waves']['window'] == [20, 60] and j['run']['waves']['path'] == '$T/wv1/w.fst'"
(cd / && "$PPCONV" render "$T/wv1/report.json" --out "$T/wv2" --quiet) >"$T/out.txt" 2>"$T/err.txt"
check "its rerun exits 0" test $? -eq 0
check "... and writes the waves into its --out folder" test -s "$T/wv2/w.fst" -a -s "$T/wv2/w.gtkw"
if command -v fst2vcd >/dev/null; then
  vcd_body() { fst2vcd "$1" 2>/dev/null | sed '/^\$date/,/\$end/d; /^\$version/,/\$end/d'; }
  check "... the same signals and values (fst2vcd)" cmp -s <(vcd_body "$T/wv1/w.fst") <(vcd_body "$T/wv2/w.fst")
  check "... of the recorded scope only" test -z "$(vcd_body "$T/wv2/w.fst" | grep -F 'scope module pipe')"
fi
check "... and the same save file (but its own name)" cmp -s <(grep -v '^\[savefile\]' "$T/wv1/w.gtkw") <(grep -v '^\[savefile\]' "$T/wv2/w.gtkw")
json_checks "$T/wv2/report.json" "the rerun's report records the same waves options | j['run']['waves']['window'] == [20, 60] and j['run']['waves']['scope'] == ['top.core.address_generator'] and j['run']['waves']['path'] == '$T/wv2/w.fst'"
run render "$T/wv1/report.json" --level golden-float --out "$T/wv3"
check "a rerun at a level without waves exits 0" test "$rc" -eq 0
check "... says the waves are not redone" grep -qF "the report's waves (w.fst) are not redone" "$T/err.txt"
check "... and dumps nothing" test ! -e "$T/wv3/w.fst"
run render "$T/wv1/report.json" --waves "$T/wv4/x.vcd" --out "$T/wv4" --quiet
check "--waves on a rerun takes the recorded dump's place" test "$rc" -eq 0 -a -s "$T/wv4/x.vcd" -a ! -e "$T/wv4/w.fst"
printf '{"schema_version": 2, "resolved_scene": %s, "run": {"waves": {"file": "../w.fst"}}}\n' \
  "$(python3 -c 'import json,sys; print(json.dumps(json.load(open(sys.argv[1]))["resolved_scene"]))' "$T/wv1/report.json")" >badwaves.json
expect_bad "a report whose waves name a path" "$T/o-bw" badwaves.json run.waves -- render badwaves.json --out "$T/o-bw"

test_summary
