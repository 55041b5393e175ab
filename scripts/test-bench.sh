#!/usr/bin/env bash
# End-to-end tests of `ppconv bench` (CTest `cli_bench`): bad input exits 2 with one line naming
# the option before any run; a one-scene run writes the issue's columns in JSON and Markdown and
# a PNG plot, golden-float is exact against itself, golden-fixed, tlm and cycle give the same
# error (bit-exact with each other), tlm's cycle estimate equals the cycle level's count, a scene
# no Verilog configuration serves has no rtl row and the table says so, and one that is served
# has an rtl row with the cycle level's cycle count, cross-checked. Checks values, never times.
# Usage: scripts/test-bench.sh PATH-TO-PPCONV
set -u
. "$(dirname "$0")/test-lib.sh"
test_init bench "$@"

# py NAME EXPR: evaluates a Python expression over j (the JSON) and md (the Markdown)
py() {
  if python3 - "$T/b.json" "$T/b.md" "$2" <<'EOF'; then ok "$1"; else fail "$1"; fi
import json, sys
j = json.load(open(sys.argv[1]))
md = open(sys.argv[2]).read()
rows = {r['level']: r for r in j['rows']}
sys.exit(0 if eval(sys.argv[3]) else 1)
EOF
}

expect_refused "an unknown scene is bad input" "nope" "--scene" -- bench --scene nope
expect_refused "an unknown level is bad input" "bogus" "--only-level" -- bench --only-level bogus
expect_refused "the plot must be a .png" "plot.txt" "--plot" -- bench --plot plot.txt
expect_refused "an unwritable --json folder is bad input" "/nonexistent/b.json" "--json" -- bench --json /nonexistent/b.json
expect_refused "an unwritable --markdown folder is bad input" "/nonexistent/b.md" "--markdown" -- bench --markdown /nonexistent/b.md
expect_refused "--threads 0 is bad input" "--threads" "1..256" -- bench --threads 0

run bench --list
if [ "$rc" -eq 0 ] && [ "$(grep -c ' quick ' "$T/out.txt")" -ge 4 ] && grep -q ' full ' "$T/out.txt" &&
  grep -q '^level rtl ' "$T/out.txt"; then ok "--list names the quick and full scenes and the levels"; else fail "--list"; fi

# sphere64 (lagrange2: M = 2): no configuration of the Verilog core serves it
run bench --scene sphere64-par-lagrange2-np4 --json b.json --markdown b.md --plot b.png
if [ "$rc" -eq 0 ]; then ok "a one-scene bench exits 0"; else fail "a one-scene bench exits 0" "rc $rc: $(tail -3 "$T/err.txt")"; fi
py "one row per level, no rtl row" "sorted(rows) == ['cycle', 'golden-fixed', 'golden-float', 'golden-float-et95', 'golden-float-noskip', 'tlm'] and len(j['rows']) == 6"
py "golden-float without empty-space skipping: the same image (exact)" "rows['golden-float-noskip']['rmse'] == 0 and rows['golden-float-noskip']['psnr_db'] is None"
py "golden-float with early termination at 0.95: error against the exact image at most 0.05 (0 here: no ray reaches 0.95)" "0 <= rows['golden-float-et95']['max_abs'] <= 0.05 + 1e-6"
py "every row has exactly the issue's columns (and gives_up)" "all(set(['scene','level','wall_s','simulation_s','cycles','sim_cycles_per_s','wall_cycles_per_s','samples_per_s','peak_rss_bytes','max_abs','rmse','psnr_db','cycle_error','gives_up']) <= set(r) for r in j['rows'])"
py "golden-float is exact against itself (rmse 0, psnr null)" "rows['golden-float']['rmse'] == 0 and rows['golden-float']['psnr_db'] is None and rows['golden-float']['cycles'] is None"
py "golden-fixed, tlm and cycle have the same error (bit-exact), above 0" "rows['golden-fixed']['rmse'] > 0 and rows['golden-fixed']['rmse'] == rows['tlm']['rmse'] == rows['cycle']['rmse'] and rows['golden-fixed']['max_abs'] == rows['cycle']['max_abs']"
py "tlm's cycle_error is its estimate minus the cycle level's count: 0" "rows['tlm']['cycle_error'] == 0 and rows['tlm']['cycles'] == rows['cycle']['cycles'] > 0"
py "cycle_error only for tlm" "all(r['cycle_error'] is None for r in j['rows'] if r['level'] != 'tlm')"
py "the simulated levels report simulation and wall rates, sim >= wall" "all(r['sim_cycles_per_s'] >= r['wall_cycles_per_s'] > 0 and r['simulation_s'] <= r['wall_s'] for r in j['rows'] if r['level'] in ('tlm', 'cycle'))"
py "each run's peak RSS is its own (above 1 MB)" "all(r['peak_rss_bytes'] > 1e6 for r in j['rows'])"
py "the scene records why no rtl row" "isinstance(j['scenes'][0]['rtl'], str) and 'M' in j['scenes'][0]['rtl'] or 'kernel' in j['scenes'][0]['rtl']"
py "the Markdown table has the columns and says there is no rtl row" "'| scene | level | wall_s | simulation_s | cycles | sim_cycles_per_s | wall_cycles_per_s | samples_per_s | peak_rss_bytes | max_abs | rmse | psnr_db | cycle_error |' in md and 'No rtl row' in md and 'sphere64-par-lagrange2-np4' in md"
if [ "$(head -c 8 "$T/b.png" 2>/dev/null | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ]; then ok "--plot writes a PNG"; else fail "--plot writes a PNG"; fi

# engine128 (lagrange3, N_p 4, 128^3): served by np4_m3_v256 when this build has it
if "$PPCONV" rtl-configs 2>/dev/null | grep -q '^np4_m3_v256'; then
  run bench --scene engine128-persp-lagrange3-np4 --only-level cycle --only-level rtl --json b.json --markdown b.md
  if [ "$rc" -eq 0 ]; then ok "an rtl bench exits 0"; else fail "an rtl bench exits 0" "rc $rc: $(tail -3 "$T/err.txt")"; fi
  # (its error is the configuration's: V_max 256 sets the DDA's fraction bits, so it differs
  # from the cycle level's at V 128; the run's own cross-check makes it bit-exact with golden-fixed)
  py "the rtl row: the cycle level's cycle count, cross-checked, an error above 0" "rows['rtl']['cycles'] == rows['cycle']['cycles'] > 0 and rows['rtl']['rmse'] > 0 and 'failure' not in rows['rtl'] and j['scenes'][0]['rtl']['configuration'] == 'np4_m3_v256'"
else
  echo "skip the rtl row (this build has no np4_m3_v256 configuration)"
fi

test_summary
