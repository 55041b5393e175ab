#!/usr/bin/env bash
# End-to-end tests of `ppconv fixed-sweep` and format.preset (CTest `cli_fixed_sweep`): bad input
# exits 2 with one line naming the option or the field before any run; a reduced sweep writes its
# CSV, JSON and Markdown, every measurement within its bound (exit 0), the default's row where it
# belongs and the error growing as the bits shrink; a rerun writes the same CSV; the presets
# render, an explicit key overrides a preset, and a bad preset name is one line naming the file
# and format.preset. Checks values, never times.
# Usage: scripts/test-fixed-sweep.sh PATH-TO-PPCONV
set -u
. "$(dirname "$0")/test-lib.sh"
test_init fixed-sweep "$@"

expect_refused "an unknown scene is bad input" "nope" "--scene" -- fixed-sweep --out "$T/x" --scene nope
expect_refused "an unknown parameter is bad input" "bogus" "--param" -- fixed-sweep --out "$T/x" --param bogus
expect_refused "--threads 0 is bad input" "--threads" "1..256" -- fixed-sweep --out "$T/x" --threads 0
touch "$T/file"
expect_refused "--out a file is bad input" "$T/file" "--out" -- fixed-sweep --out "$T/file"
expect_refused "a bad preset names the file and the field" "builtin:fig11a" "format.preset" -- \
  render builtin:fig11a --level golden-fixed --out "$T/r" --set format.preset=min30db
expect_refused "a preset that is not a string" "builtin:fig11a" "format.preset" -- \
  render builtin:fig11a --level golden-fixed --out "$T/r" --set format.preset=3
[ ! -e "$T/r" ] && ok "a bad preset writes nothing" || fail "a bad preset writes nothing"

# a reduced sweep: two scenes, two parameters
run fixed-sweep --quick --out "$T/s1" --scene fig11a --scene fig11d --param weight_frac_bits --param alpha_bits --no-plot
if [ "$rc" -eq 0 ] && grep -q "0 bound violations" "$T/out.txt"; then ok "the sweep holds every bound (exit 0)"; else
  fail "the sweep" "rc $rc: $(tail -c 400 "$T/out.txt") $(tail -c 400 "$T/err.txt")"; fi
for f in sweep.csv sweep.json results.md; do
  [ -s "$T/s1/$f" ] && ok "writes $f" || fail "writes $f"
done
if python3 - "$T/s1/sweep.json" <<'PY'; then ok "rows, bounds and the trend"; else fail "rows, bounds and the trend"; fi
import json, sys
j = json.load(open(sys.argv[1]))
rows = j['rows']
assert j['bound_violations'] == 0
assert {r['scene'] for r in rows} == {'fig11a', 'fig11d'}
assert {r['param'] for r in rows} == {'weight_frac_bits', 'alpha_bits'}
for r in rows:
    assert r['sample_max_err'] <= r['sample_bound'] and r['bp_over_bound'] == 0, r
    assert r['cost']['total_bits'] > 0
w = {r['value']: r for r in rows if r['param'] == 'weight_frac_bits' and r['scene'] == 'fig11d'}
assert w[4]['sample_max_err'] > w[14]['sample_max_err'] and w[4]['sample_bound'] > w[14]['sample_bound']
assert w[4]['cost']['total_bits'] < w[10]['cost']['total_bits'] < w[14]['cost']['total_bits']
a = {r['value']: r for r in rows if r['param'] == 'alpha_bits' and r['scene'] == 'fig11a'}
assert a[6]['bp_max_err'] > a[20]['bp_max_err']
d = [r for r in rows if r['param'] == 'weight_frac_bits' and r['value'] == 10]
assert all(r['formats']['weight_frac_bits'] == 10 and r['formats']['alpha_bits'] == 16 for r in d)
PY
run fixed-sweep --quick --out "$T/s2" --scene fig11a --scene fig11d --param weight_frac_bits --param alpha_bits --no-plot
cmp -s "$T/s1/sweep.csv" "$T/s2/sweep.csv" && ok "a rerun writes the same CSV" || fail "a rerun writes the same CSV"

# the presets
for p in min50db min40db; do
  run render builtin:fig11a --level golden-fixed --out "$T/$p" --set format.preset=$p --set volume.size=32
  if [ "$rc" -eq 0 ]; then ok "preset $p renders"; else fail "preset $p renders" "$(cat "$T/err.txt")"; fi
done
run render builtin:fig11a --level golden-fixed --out "$T/ov" --set format.preset=min40db --set format.weight_frac_bits=13 --set volume.size=32
if [ "$rc" -eq 0 ] && python3 -c "
import json,sys; j=json.load(open('$T/ov/report.json')); f=j['resolved_scene']['format']
sys.exit(0 if f['weight_frac_bits']==13 and f['alpha_bits']==10 and f['guard_bits']==0 else 1)"; then ok "an explicit key overrides the preset"; else fail "an explicit key overrides the preset"; fi

test_summary
