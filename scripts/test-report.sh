#!/usr/bin/env bash
# End-to-end tests of `ppconv report` (CTest `cli_report`, `cli_report_rerun`): bad input exits 2 with one line naming
# the option before any work and writes nothing; `ppconv report --quick` writes report.md with
# Tables 1-4 and their verdicts, Fig. 11 (a)-(f) as images and the plots, every verdict holds, and
# a second run into another folder reproduces report.json's deterministic values and every image
# byte for byte. Checks values, never times.
# Usage: scripts/test-report.sh PATH-TO-PPCONV [--rerun]
#   without --rerun: the bad input and one quick report (CTest `cli_report`, the default suite);
#   --rerun: also the second run and the comparison (CTest `cli_report_rerun`, label slow).
set -u
if [ $# -ge 2 ] && [ "$2" != --rerun ]; then
  echo "usage: $0 PATH-TO-PPCONV [--rerun]" >&2
  exit 2
fi
rerun=0
[ "${2:-}" = --rerun ] && rerun=1
. "$(dirname "$0")/test-lib.sh"
test_init report "$@"

touch "$T/afile"
expect_refused "--out is required" "--out" "required" -- report --quick
expect_refused "--out onto a file is bad input" "afile" "--out" -- report --quick --out "$T/afile"
mkdir -p "$T/hasmd/report.md"
expect_refused "--out whose report.md is a folder is bad input" "report.md" "--out" -- report --quick --out "$T/hasmd"
expect_refused "an unknown option is bad input" "--bogus" "" -- report --quick --out "$T/x" --bogus
if [ ! -e "$T/x" ] && [ -z "$(ls -A "$T/hasmd/report.md")" ]; then ok "bad input writes nothing"; else fail "bad input writes nothing"; fi

run report --quick --out "$T/r1" --quiet
rc1=$rc
if [ "$rc1" -eq 0 ]; then ok "report --quick: every verdict holds (exit 0)"; else fail "report --quick exits $rc1" "$(tail -c 600 "$T/err.txt") $(cat "$T/out.txt")"; fi

if python3 - "$T/r1" <<'EOF'; then ok "report.md holds Tables 1-4 with verdicts, Fig. 11 (a)-(f), the plots"; else fail "report.md's content"; fi
import json, os, re, sys
d = sys.argv[1]
md = open(os.path.join(d, 'report.md')).read()
j = json.load(open(os.path.join(d, 'report.json')))
v = j['values']
ok = True
def need(c, what):
    global ok
    if not c:
        print('missing:', what)
        ok = False
for n in ['Table 1', 'Table 2', 'Table 3', 'Table 4, T_m = 8 ns', 'Table 4, T_m = 0.625 ns']:
    need('### ' + n + '\n' in md, n)
need(md.count('Verdict against the paper: **PASS** (match)') == 4, 'four PASS verdicts (Tables 1-4 at 8 ns)')
need(md.count('Verdict against the paper: not compared') == 3, "today's T_m: not compared")
for f in 'abcdef':
    need(f'](fig11/{f}/final.png)' in md, f'image ({f})')
    need(os.path.getsize(os.path.join(d, 'fig11', f, 'final.png')) > 1000, f'png ({f})')
for p in ['plots/table4.png', 'plots/fig11-aliasing.png', 'fig11/bc-reference/final.png']:
    need(p in md and os.path.getsize(os.path.join(d, p)) > 1000, p)
t = {x['title']: x for x in v['tables']}
need(all(t[k]['verdict']['result'] == 'match' for k in ['Table 1', 'Table 2', 'Table 3', 'Table 4, T_m = 8 ns']), 'table verdicts')
# the verdict names the paper's cells relative to the data folder (the same from any checkout)
need(t['Table 1']['verdict']['against'] == 'vectors/table1/expected.json', 'relative verdict path')
# Table 4 at a shorter T_m allows a larger V (equation 15: V ~ T_m^(-1/3))
v8 = {(r['frames_per_s'], r['Np']): r['Vmax_exact'] for r in t['Table 4, T_m = 8 ns']['rows']}
v1 = {(r['frames_per_s'], r['Np']): r['Vmax_exact'] for r in t['Table 4, T_m = 1 ns']['rows']}
need(all(abs(v1[k] / v8[k] - 2.0) < 1e-9 for k in v8), 'Table 4 at 1 ns: V twice that at 8 ns')
f = v['fig11']
need(f['cross_check_failed'] == [], 'cross-checks')
for n in 'abcde':
    need(f['renders'][n]['cross_check'] == 'bit-exact' and f['renders'][n]['cycles'] > 0, f'({n}) at the cycle level')
need(f['renders']['f']['level'] == 'raycast', '(f) by the ray caster')
al = {r['kernel']: r for r in f['aliasing']}
need(al['box (3x3x3)']['cycle']['psnr_db'] > al['nearest']['cycle']['psnr_db'] + 3, 'box beats nearest by 3 dB')
need(f['box_beats_nearest_by_3db'] is True, 'the flag')
need(10 < f['d_vs_f']['golden_float']['psnr_db'] < 80, '(d) vs (f) a finite PSNR')
sys.exit(0 if ok else 1)
EOF

if [ "$rerun" -eq 0 ]; then
  echo "$passed passed, $failed failed (the rerun's comparison: --rerun, CTest cli_report_rerun)"
  [ "$failed" -eq 0 ]
  exit
fi
run report --quick --out "$T/r2" --quiet
if [ "$rc" -eq "$rc1" ]; then ok "the rerun exits the same"; else fail "the rerun exits $rc, the first $rc1"; fi
if python3 - "$T/r1/report.json" "$T/r2/report.json" <<'EOF'; then ok "a rerun reproduces every deterministic value"; else fail "the rerun's values differ"; fi
import json, sys
a = json.load(open(sys.argv[1]))['values']
b = json.load(open(sys.argv[2]))['values']
if a != b:
    for k in a:
        if a.get(k) != b.get(k):
            print('differs:', k)
    sys.exit(1)
EOF
same=1
n=0
for f in $(cd "$T/r1" && find . -name '*.png' -o -name '*.exr' | sort); do
  n=$((n + 1))
  cmp -s "$T/r1/$f" "$T/r2/$f" || { same=0; echo "differs: $f"; }
done
if [ "$same" -eq 1 ] && [ "$n" -ge 30 ]; then ok "a rerun reproduces every image byte for byte ($n files)"; else fail "images of the rerun ($n files)"; fi

test_summary
