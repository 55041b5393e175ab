#!/usr/bin/env bash
# End-to-end tests of the real ppconv binary (CTest `cli_bad_input`).
#   README "Bad input": every bad input exits 2 with exactly one line on stderr that names the
#   file and the field, and leaves no output file (not even a hidden temporary) behind.
#   README "The command line": render writes its four outputs and a complete report.json; compare,
#   scenes and --help behave as documented.
# Usage: scripts/test-cli.sh PATH-TO-PPCONV
# Prints one line per check (ok / FAIL) and ends with "N passed, M failed".
set -u

. "$(dirname "$0")/test-lib.sh"
test_init cli "$@"

# expect_bad NAME OUTDIR NEEDLE... -- ARGS...
# Runs `ppconv ARGS`; checks exit 2, one line on stderr containing every NEEDLE (fixed
# strings: the file and the field), nothing on stdout, and OUTDIR absent or empty.
expect_bad() {
  local name=$1 outdir=$2
  shift 2
  local needles=()
  while [ $# -gt 0 ] && [ "$1" != -- ]; do
    needles+=("$1")
    shift
  done
  shift
  run "$@"
  local err
  err=$(head -c 400 "$T/err.txt" | tr '\n' '|')
  if [ "$rc" -eq 2 ]; then ok "$name: exit status 2"; else fail "$name: exit status 2" "got $rc; stderr: $err"; fi
  if one_line "$T/err.txt"; then ok "$name: one line on stderr"; else fail "$name: one line on stderr" "got: $err"; fi
  local missing=""
  for n in "${needles[@]}"; do
    grep -qF -- "$n" "$T/err.txt" || missing="$missing '$n'"
  done
  if [ -z "$missing" ]; then
    ok "$name: error names ${needles[*]}"
  else
    fail "$name: error names ${needles[*]}" "missing$missing in: $err"
  fi
  if [ ! -s "$T/out.txt" ]; then ok "$name: nothing on stdout"; else fail "$name: nothing on stdout" "$(head -c 200 "$T/out.txt")"; fi
  [ -z "$outdir" ] && return 0  # compare writes no files
  if absent_or_empty "$outdir"; then
    ok "$name: no output left in $(basename "$outdir")"
  else
    fail "$name: no output left in $(basename "$outdir")" "found: $(ls -A "$outdir" | tr '\n' ' ')"
  fi
}

# ------------------------------------------------------------------------------ scene files
# A small, fast base scene: 16^3 builtin sphere, 32x32 image.
cat >base.toml <<'EOF'
[volume]
source = "builtin"
name = "sphere"
size = [16, 16, 16]
[view]
image = [32, 32]
EOF

cat >syntax.toml <<'EOF'
[volume
source = "builtin"
EOF

cat >scene.toml <<'EOF'
[volume]
size = [16, 16, 16]
[view]
image = [32, 32]
[kernel]
name = "gaussian"
EOF

cat >np.toml <<'EOF'
[volume]
source = "builtin"
name = "cube"
size = [8, 8, 8]
[hardware]
pipelines = 4
V = 10
border_slots = false
EOF

cat >vsmall.toml <<'EOF'
[volume]
size = [16, 16, 16]
[view]
image = [32, 32]
[hardware]
V = 8
EOF

cat >inside.toml <<'EOF'
[volume]
size = [16, 16, 16]
[view]
projection = "perspective"
distance = 0.2
image = [32, 32]
EOF

cat >close.toml <<'EOF'
[volume]
size = [16, 16, 16]
[view]
projection = "perspective"
distance = 0.4
yaw = 30
image = [32, 32]
EOF

printf '[volume]\nsize = [16, 16, 16]\n[view]\nyaw = nan\nimage = [32, 32]\n' >nan.toml
printf '[volume]\nsize = [16, 16, 16]\n[view]\nyaw = inf\nimage = [32, 32]\n' >inf.toml
printf '[volume]\nsize = [16, 16, 16]\n[view]\nyawn = 30\n' >typo.toml
printf '[volume]\nsize = [16, 16, 16]\n[viewx]\nyaw = 30\n' >section.toml
printf '[volume]\nsource = "raw"\ndims = [4, 3, 2]\n' >nopath.toml

# Raw volumes in their own folder, referenced relative to the scene file (ppconv runs from $T).
mkdir -p rawscene/data
python3 -c 'import sys; open(sys.argv[1], "wb").write(bytes(range(1, 24)))' rawscene/data/short.raw  # 23 bytes
python3 -c 'import sys; open(sys.argv[1], "wb").write(bytes(range(1, 25)))' rawscene/data/good.raw   # 24 bytes
printf '[volume]\nsource = "raw"\npath = "data/short.raw"\ndims = [4, 3, 2]\n[view]\nimage = [16, 16]\n' \
  >rawscene/short.toml
printf '[volume]\nsource = "raw"\npath = "data/good.raw"\ndims = [4, 3, 2]\n[view]\nimage = [16, 16]\n' \
  >rawscene/good.toml
printf '[volume]\nsource = "raw"\npath = "data/absent.raw"\ndims = [4, 3, 2]\n' >rawscene/absent.toml

# VolPack .den files: 62-byte header (int16 version 1, 27 int16 fields with map_len at 24..26,
# int16 map_warps, int32 map_length), then uint8 voxels.
mkdir -p den
python3 - den <<'EOF'
import struct, sys, os
d = sys.argv[1]
def den(X, Y, Z, data=None, version=1):
    f = [0] * 27
    f[24], f[25], f[26] = X, Y, Z
    h = struct.pack("<h27hhi", version, *f, 0, X * Y * Z)
    assert len(h) == 62
    n = X * Y * Z
    return h + bytes((i * 7 + 1) & 255 for i in range(n if data is None else data))
open(os.path.join(d, "good.den"), "wb").write(den(8, 8, 8))
open(os.path.join(d, "truncated.den"), "wb").write(den(8, 8, 8, data=500))
open(os.path.join(d, "badheader.den"), "wb").write(den(8, 8, 8, version=7))
open(os.path.join(d, "short.den"), "wb").write(den(8, 8, 8)[:30])
EOF
for v in good truncated badheader short; do
  printf '[volume]\nsource = "den"\npath = "%s.den"\n[view]\nimage = [16, 16]\n' "$v" >"den/$v.toml"
done

# ---------------------------------------------------------------- bad input (README "Bad input")
expect_bad "malformed TOML" "$T/o-syntax" syntax.toml "line 1" -- render syntax.toml --out "$T/o-syntax"
expect_bad "raw size does not match dims" "$T/o-rawshort" rawscene/short.toml volume.dims short.raw -- \
  render rawscene/short.toml --out "$T/o-rawshort"
expect_bad "raw file missing" "$T/o-rawabsent" rawscene/absent.toml volume.path -- \
  render rawscene/absent.toml --out "$T/o-rawabsent"
expect_bad "raw without volume.path" "$T/o-nopath" nopath.toml volume.path -- render nopath.toml --out "$T/o-nopath"
expect_bad "unknown kernel in the scene" "$T/o-kernel" scene.toml kernel.name -- render scene.toml --out "$T/o-kernel"
mkdir -p "$T/o-existing"
expect_bad "unknown kernel by --set, existing --out folder" "$T/o-existing" base.toml kernel.name -- \
  render base.toml --set kernel.name=gaussian --out "$T/o-existing"
check "existing --out folder is kept" test -d "$T/o-existing"
expect_bad "N_p does not divide the padded V" "$T/o-np" np.toml hardware.pipelines -- render np.toml --out "$T/o-np"
expect_bad "N_p does not divide V (by --set)" "$T/o-np2" base.toml hardware. -- \
  render base.toml --set hardware.pipelines=3 --set hardware.V=16 --out "$T/o-np2"
expect_bad "V smaller than the volume" "$T/o-vsmall" vsmall.toml hardware.V -- render vsmall.toml --out "$T/o-vsmall"
expect_bad "eye inside the volume" "$T/o-inside" inside.toml view.distance -- render inside.toml --out "$T/o-inside"
expect_bad "eye inside the volume's box, off an axis" "$T/o-close" close.toml view.distance -- render close.toml --out "$T/o-close"
# an aa- kernel whose M (12 here) exceeds the hardware levels' 9 taps: refused before any work (the
# estimate programs the frame first; the weight table has room for the core's taps only)
expect_bad "M past the hardware's taps at tlm" "$T/o-taps" builtin:sphere256 kernel.name "exceed" -- render builtin:sphere256 --set volume.name=blobs --set "volume.size=[8,8,64]" --set "view.image=[48,40]" --set view.projection=perspective --set view.yaw=0 --set view.pitch=0 --set kernel.name=aa-box --set view.distance=0.6 --level tlm --out "$T/o-taps"
expect_bad "NaN in view.yaw" "$T/o-nan" nan.toml view.yaw -- render nan.toml --out "$T/o-nan"
expect_bad "inf in view.yaw" "$T/o-inf" inf.toml view.yaw -- render inf.toml --out "$T/o-inf"
expect_bad "--set view.distance=inf" "$T/o-setinf" base.toml view.distance -- \
  render base.toml --set view.distance=inf --out "$T/o-setinf"
expect_bad "--set view.pitch=nan" "$T/o-setnan" base.toml view.pitch -- \
  render base.toml --set view.pitch=nan --out "$T/o-setnan"
expect_bad "unknown key (typo)" "$T/o-typo" typo.toml view.yawn -- render typo.toml --out "$T/o-typo"
expect_bad "unknown section" "$T/o-section" section.toml viewx -- render section.toml --out "$T/o-section"
expect_bad "unknown key by --set" "$T/o-settypo" base.toml kernel.nmae -- \
  render base.toml --set kernel.nmae=box --out "$T/o-settypo"
expect_bad "truncated .den" "$T/o-dentrunc" den/truncated.toml volume.path -- \
  render den/truncated.toml --out "$T/o-dentrunc"
expect_bad ".den with a bad header" "$T/o-denbad" den/badheader.toml volume.path -- \
  render den/badheader.toml --out "$T/o-denbad"
expect_bad ".den shorter than its header" "$T/o-denshort" den/short.toml volume.path -- \
  render den/short.toml --out "$T/o-denshort"
expect_bad "unknown built-in scene" "$T/o-builtin" builtin:no-such-scene scene -- \
  render builtin:no-such-scene --out "$T/o-builtin"
expect_bad "missing scene file" "$T/o-noscene" absent.toml scene -- render absent.toml --out "$T/o-noscene"
expect_bad "unknown --level" "$T/o-level" base.toml --level bogus -- render base.toml --level bogus --out "$T/o-level"
expect_bad "--set without =" "$T/o-set1" base.toml viewyaw section.key=value -- \
  render base.toml --set viewyaw --out "$T/o-set1"
expect_bad "--set without a section" "$T/o-set2" base.toml yaw section.key=value -- \
  render base.toml --set yaw=30 --out "$T/o-set2"
expect_bad "compare: missing file" "" missing.exr image -- compare missing.exr missing.exr
expect_bad "compare: not an EXR file" "" base.toml image -- compare base.toml base.toml

# ------------------------------------------------------------------------------ good input
# The scenes the bad cases were derived from are themselves fine.
run render base.toml --out "$T/o-base" --quiet
check "base scene renders (exit 0)" test "$rc" -eq 0
run render rawscene/good.toml --out "$T/o-rawgood" --quiet
check "raw volume by a path relative to the scene renders" test "$rc" -eq 0
run render den/good.toml --out "$T/o-dengood" --quiet
check "a valid .den volume renders" test "$rc" -eq 0

# render builtin:fig11a: the four outputs and a complete report (README "The command line").
F="$T/fig11a"
run render builtin:fig11a --out "$F"
check "render builtin:fig11a exits 0" test "$rc" -eq 0
for f in final.exr baseplane.exr final.png report.json; do
  check "fig11a writes $f" test -s "$F/$f"
done
check "fig11a leaves only the four outputs (no temporaries)" \
  test "$(ls -A "$F" | sort | tr '\n' ' ')" = "baseplane.exr final.exr final.png report.json "
check "final.png is a PNG" test "$(head -c 8 "$F/final.png" | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a"
check "final.exr is an OpenEXR file" test "$(head -c 4 "$F/final.exr" | od -An -tx1 | tr -d ' \n')" = "762f3101"
keys=""
for k in level scene config resources cycles wall_s wall_cycles_per_s samples samples_per_s peak_rss_bytes \
  error_vs_golden_float; do
  keys+="report.json has $k | '$k' in j"$'\n'
done
for k in V Np M formats; do
  keys+="report.json config has $k | '$k' in j.get('config', {})"$'\n'
done
for k in max_abs rmse psnr_db; do
  keys+="report.json error_vs_golden_float has $k | '$k' in (j.get('error_vs_golden_float') or {})"$'\n'
done
json_checks "$F/report.json" "report.json parses as an object | isinstance(j, dict)
$keys
report.json level is golden-float | j['level'] == 'golden-float'
report.json scene is builtin:fig11a | j['scene'] == 'builtin:fig11a'
report.json config: V 68 (64 + M - 1 with the border slots, padded to N_p), Np 4, M 2 (lagrange2) | (j['config']['V'], j['config']['Np'], j['config']['M'], j['config']['border_slots']) == (68, 4, 2, True)
report.json stream_delays: Table 3 in the streamed length (EXT_I = 68) | (j['config']['stream_delays']['j_delay'], j['config']['stream_delays']['k_delay']) == (17, 68 * 68 // 4)
report.json config.formats holds the format keys | all(k in j['config']['formats'] for k in ['weight_frac_bits', 'phase_bits', 'guard_bits', 'dda_frac_bits', 'lut_bits', 'color_bits', 'alpha_bits', 'rounding', 'saturation'])
report.json resources is an object | isinstance(j['resources'], dict) and len(j['resources']) > 0
report.json cycles is null at a golden level | j['cycles'] is None
report.json samples is positive | isinstance(j['samples'], int) and j['samples'] > 0
report.json wall_s is a non-negative number | isinstance(j['wall_s'], (int, float)) and j['wall_s'] >= 0
report.json peak_rss_bytes is positive | j['peak_rss_bytes'] > 0
report.json golden-float is 0 from golden-float | j['error_vs_golden_float']['rmse'] == 0 and j['error_vs_golden_float']['max_abs'] == 0"

N="$T/fig11a-nearest"
run render builtin:fig11a --set kernel.name=nearest --out "$N" --quiet
check "render --set kernel.name=nearest exits 0" test "$rc" -eq 0
json_checks "$N/report.json" "--set kernel.name=nearest gives config.M 1 | j['config']['M'] == 1
--set kernel.name=nearest is reported | j['config'].get('kernel') == 'nearest'"

X="$T/fig11a-fixed"
run render builtin:fig11a --level golden-fixed --out "$X" --quiet
check "render --level golden-fixed exits 0" test "$rc" -eq 0
json_checks "$X/report.json" "golden-fixed report says its level | j['level'] == 'golden-fixed'
golden-fixed report has an error against golden-float | isinstance(j['error_vs_golden_float']['rmse'], (int, float)) and j['error_vs_golden_float']['rmse'] >= 0"

# compare (README "The command line")
run compare "$F/final.exr" "$F/final.exr"
check "compare A A exits 0" test "$rc" -eq 0
check "compare A A prints rmse 0" grep -qE '^rmse +0$' "$T/out.txt"
check "compare A A prints max_abs 0" grep -qE '^max_abs +0$' "$T/out.txt"
run compare "$F/final.exr" "$F/final.exr" --max-rmse 0
check "compare A A --max-rmse 0 exits 0" test "$rc" -eq 0
run compare "$F/final.exr" "$N/final.exr"
check "compare of two different renders exits 0 without --max-rmse" test "$rc" -eq 0
run compare "$F/final.exr" "$N/final.exr" --max-rmse 0
check "compare of two different renders with --max-rmse 0 exits 1" test "$rc" -eq 1
run compare "$F/final.exr" "$N/final.exr" --max-rmse 1
check "compare of two different renders with --max-rmse 1 exits 0" test "$rc" -eq 0
run compare "$F/final.exr" "$N/final.exr" --json
check "compare --json exits 0" test "$rc" -eq 0
json_checks "$T/out.txt" "compare --json prints one JSON object with max_abs, rmse, psnr_db | isinstance(j, dict) and all(k in j for k in ['max_abs', 'rmse', 'psnr_db'])
compare --json of different renders has rmse > 0 | j['rmse'] > 0 and j['max_abs'] > 0"
run compare "$F/final.exr" "$F/final.exr" --json
json_checks "$T/out.txt" "compare --json A A has rmse 0 | j['rmse'] == 0 and j['max_abs'] == 0"
run compare "$F/final.exr" "$T/o-base/final.exr"
check "compare of different image sizes exits 2" test "$rc" -eq 2
check "compare of different image sizes: one line" one_line "$T/err.txt"

# scenes
run scenes
check "scenes exits 0" test "$rc" -eq 0
cp "$T/out.txt" "$T/scenes.txt"
for s in demo fig11a fig11b fig11c fig11d fig11e fig11f brainsmall; do
  check "scenes lists builtin:$s on one line" test "$(grep -cE "^builtin:$s( |\$)" "$T/out.txt")" -eq 1
done
check "scenes prints one builtin:NAME per line" test -z "$(grep -vE '^builtin:[A-Za-z0-9_-]+( |$)' "$T/out.txt")"
# Every listed scene name is accepted by render (checked cheaply: an unknown key fails after loading).
while read -r name _; do
  run render "$name" --set view.nokey=1 --out "$T/o-listed"
  check "$name loads (fails only on the injected unknown key)" grep -qF "view.nokey" "$T/err.txt"
done <"$T/scenes.txt"

# --help for the program and every subcommand it lists
run --help
check "--help exits 0" test "$rc" -eq 0
subs=$(awk '/^Subcommands:/ { on = 1; next } on && /^  [a-z]/ { print $1 } on && /^$/ { on = 0 }' "$T/out.txt")
for s in render compare scenes table; do
  check "--help lists the $s subcommand" grep -qx "$s" <<<"$subs"
done
for s in $subs; do
  run "$s" --help
  check "$s --help exits 0" test "$rc" -eq 0
  check "$s --help prints a usage" grep -q "Usage:" "$T/out.txt"
done

# ------------------------------------------------------------------- the cycle level, waves, tables
run render base.toml --level cycle --out "$T/o-cycle"
check "render --level cycle exits 0 (cross-checked bit-exact)" test "$rc" -eq 0
json_checks "$T/o-cycle/report.json" "cycle report: level cycle | j['level'] == 'cycle'
cycle report: cycles = register writes + voxels/N_p + L | j['cycles'] == j['frame']['register_write_cycles'] + j['frame']['read_cycles'] + j['frame']['latency_L'] and j['frame']['read_cycles'] == j['frame']['voxels'] // j['config']['Np']
cycle report: cross-check bit-exact | j['cross_check']['result'] == 'bit-exact'
cycle report: resources counted from the elaborated modules | j['resources']['source'] == 'elaborated modules' and j['resources']['multipliers'] == 3 * j['config']['M'] * j['config']['Np']
cycle report: no SystemC errors or warnings | j['sc_reports'] == {'errors': 0, 'warnings': 0}
cycle report: wall_cycles_per_s and sim_cycles_per_s | j['wall_cycles_per_s'] > 0 and j['sim_cycles_per_s'] >= j['wall_cycles_per_s']"
run render base.toml --level cycle --out "$T/o-waves" --waves "$T/o-waves/w.fst" --waves-window 10:40 --waves-scope 'top.core.pipe[1]'
check "--waves exits 0" test "$rc" -eq 0
check "--waves writes the dump" test -s "$T/o-waves/w.fst"
check "--waves writes the GTKWave save file beside it" test -s "$T/o-waves/w.gtkw"
check "the save file names the dump relative to its folder" grep -qx '\[dumpfile\] "w.fst"' "$T/o-waves/w.gtkw"
check "the save file groups pipe[1]'s stages" grep -qx -- '-pipe\[1\] i_group' "$T/o-waves/w.gtkw"
check "the scope leaves out the other pipelines" test -z "$(grep -F 'top.core.pipe[0]' "$T/o-waves/w.gtkw")"
check "the run prints the gtkwave command" grep -qF "gtkwave $T/o-waves/w.fst $T/o-waves/w.gtkw" "$T/out.txt"
expect_bad "--waves to a .txt file" "$T/o-wbad" w.txt --waves -- render base.toml --level cycle --waves w.txt --out "$T/o-wbad"
expect_bad "--waves-window without a colon" "$T/o-wwin" --waves-window -- \
  render base.toml --level cycle --waves "$T/o-wwin/w.fst" --waves-window 40 --out "$T/o-wwin"
expect_bad "--waves-window LAST < FIRST" "$T/o-wwin2" --waves-window -- \
  render base.toml --level cycle --waves "$T/o-wwin2/w.fst" --waves-window 40:10 --out "$T/o-wwin2"
expect_bad "--waves-scope without --waves" "$T/o-wscope" --waves -- render base.toml --waves-scope top --out "$T/o-wscope"
expect_bad "--waves at a golden level" "$T/o-wgold" --waves -- \
  render base.toml --level golden-float --waves "$T/o-wgold/w.fst" --out "$T/o-wgold"

# --window-slices: the cycle level simulates slices 4..6 only; the image and the frame's cycles are a full run's
run render base.toml --level cycle --window-slices 4:6 --out "$T/o-window"
check "render --window-slices exits 0 (cross-checked bit-exact)" test "$rc" -eq 0
check "the summary says which slices ran at cycle" grep -qF "window        slices 4:6 at cycle" "$T/out.txt"
json_checks "$T/o-window/report.json" "window report: the slices, the slices streamed and the cycles simulated | j['window']['slices'] == [4, 6] and j['window']['streamed_slices'][0] <= 4 and j['window']['simulated_cycles'] < j['cycles']
window report: the frame's cycles are the full run's | j['cycles'] == $(python3 -c "import json;print(json.load(open('$T/o-cycle/report.json'))['cycles'])")
window report: the samples are the full run's | j['samples'] == $(python3 -c "import json;print(json.load(open('$T/o-cycle/report.json'))['samples'])")
window report: the time saved (the whole frame at the run's rate, longer than the run) | j['window']['full_frame_simulation_s_estimated'] > j['window']['simulation_s'] > 0 and 'saved_s_estimated' in j['window']
window report: the run records the window (for --from-report) | j['run']['window_slices'] == [4, 6]"
run compare "$T/o-window/final.exr" "$T/o-cycle/final.exr" --json
check "the window's image is the full run's, bit for bit" python3 -c "import json,sys; sys.exit(json.load(open('$T/out.txt'))['max_abs'] != 0)"
run render --from-report "$T/o-window/report.json" --out "$T/o-window-rerun"
check "--from-report redoes the window of slices" python3 -c "import json,sys; sys.exit(json.load(open('$T/o-window-rerun/report.json'))['window']['slices'] != [4, 6])"
expect_bad "--window-slices LAST < FIRST" "$T/o-win1" --window-slices -- render base.toml --level cycle --window-slices 6:4 --out "$T/o-win1"
expect_bad "--window-slices without a colon" "$T/o-win2" --window-slices -- render base.toml --level cycle --window-slices 4 --out "$T/o-win2"
expect_bad "--window-slices with a sign behind a space" "$T/o-win7" --window-slices -- render base.toml --level cycle --window-slices ' -1:4' --out "$T/o-win7"
expect_bad "--window-slices past the frame's slices" "$T/o-win3" --window-slices 0:15 -- \
  render base.toml --level cycle --window-slices 4:99 --out "$T/o-win3"
expect_bad "--window-slices at a golden level" "$T/o-win4" --window-slices golden-fixed -- \
  render base.toml --level golden-fixed --window-slices 4:6 --out "$T/o-win4"
expect_bad "--window-slices with --estimate" "$T/o-win5" --window-slices --estimate -- \
  render base.toml --level cycle --window-slices 4:6 --estimate --out "$T/o-win5"
expect_bad "--window-slices of a view in parts" "$T/o-win6" --window-slices parts -- \
  render builtin:demo --set volume.size=32 --level cycle --window-slices 4:6 --out "$T/o-win6"

run table 1 --json
check "table 1 --json exits 0" test "$rc" -eq 0
json_checks "$T/out.txt" "table 1 --json: 80 cells {time, location, pipe, value} | len(j['rows']) == 80 and all(set(c) == {'time', 'location', 'pipe', 'value'} for c in j['rows'])
table 1 --json: W0-D values are one string, W_s-c three | all(len(c['value']) == (1 if c['location'] == 'W0-D' else 3) for c in j['rows'])"
run table 2 --json
json_checks "$T/out.txt" "table 2 --json: values are [resampling, sheared] | len(j['rows']) == 48 and all(len(c['value']) == 2 for c in j['rows']) and j['rows'][0]['value'] == ['100', '0\u20200\u20200\u2020']"
run table 3 --V 8 --Np 4 --json
json_checks "$T/out.txt" "table 3 --V 8 --Np 4 --json: one row with the four delays | len(j['rows']) == 1 and {'V', 'Np', 'j_delay', 'k_delay', 'left_folding_delay', 'folding_delay'} <= set(j['rows'][0]) and (j['rows'][0]['j_delay'], j['rows'][0]['k_delay'], j['rows'][0]['left_folding_delay'], j['rows'][0]['folding_delay']) == (2, 16, 2, 1)"
run table 4 --json --memory-cycle-ns 8
json_checks "$T/out.txt" "table 4 --json: 18 entries {frames_per_s, Np, Vmax} | len(j['rows']) == 18 and all({'frames_per_s', 'Np', 'Vmax'} <= set(c) for c in j['rows'])"
run table 5
check "table 5 exits 2" test "$rc" -eq 2
check "table 5: one line" one_line "$T/err.txt"
run table 3 --V 10 --Np 4
check "table 3 with N_p not dividing V exits 2" test "$rc" -eq 2
check "table 3 with N_p not dividing V: one line" one_line "$T/err.txt"

test_summary
