#!/usr/bin/env bash
# ppconv regress on one machine (CTest `regress_cli`, label regress): runs that crash, hang past
# their time limit, fail a check or miss a fault are failures with their reason and do not take the
# others down; the summary table, JUnit XML and JSON agree; a rerun into the same folder reruns only
# the failed runs; a shard killed with SIGKILL and a local run stopped with SIGTERM leave their
# runs missing with that reason while --collect summarises the rest; every bad matrix exits 2 with
# one line naming the file and the field, before any run, writing nothing.
# Usage: scripts/test-regress.sh PATH-TO-PPCONV
set -u
. "$(dirname "$0")/test-lib.sh"
test_init regress "$@"
here=$SRC
tests=$here/testbench/regress/tests

# line_has FILE RUN PATTERN: the summary line of RUN matches PATTERN (grep -E)
line_has() { grep -E "^[A-Za-z]+ +[0-9.-]+ +[0-9.]+  $2 " "$1" | grep -qE "$3"; }

# ---- failures of every kind, beside a run that passes
export PPCONV_REAL=$PPCONV
"$PPCONV" regress "$tests/failures.toml" --out f --jobs 2 --ppconv "$tests/wrapper.sh" --junit f.xml --json f.json \
  >f.txt 2>f.err
rc=$?
[ $rc -eq 1 ] && ok "a matrix with failing runs exits 1" || fail "a matrix with failing runs exits $rc" "$(cat f.err)"
line_has f.txt 'fig11a,cycle,case=clean' '^pass ' && ok "the clean run passes beside them" || fail "the clean run" "$(cat f.txt)"
line_has f.txt 'fig11a,cycle,case=crash' '^FAIL .*crashed or killed: SIGSEGV' && ok "a crash: FAIL, crashed or killed: SIGSEGV" ||
  fail "a crash" "$(grep crash f.txt)"
line_has f.txt 'fig11a,cycle,case=hang' '^FAIL .*hung: killed after its time limit of 1.0 s' && ok "a hang: FAIL, killed at its time limit" ||
  fail "a hang" "$(grep hang f.txt)"
line_has f.txt 'fig11a,cycle,case=psnr' '^FAIL .*PSNR vs golden-float: [0-9.]+ dB < 200.00 dB' && ok "a PSNR bound: FAIL with the measured PSNR" ||
  fail "a PSNR bound" "$(grep psnr f.txt)"
line_has f.txt 'fault-unexpected' '^FAIL .*check failed: exit 1: FAIL: cross-check: rendering pipeline' &&
  ok "a cross-check mismatch: FAIL with the first mismatch" || fail "a cross-check mismatch" "$(grep unexpected f.txt)"
line_has f.txt 'fault-missed' '^FAIL .*fault caught: not caught: the run passed its cross-check' && ok "a missed fault: FAIL, not caught" ||
  fail "a missed fault" "$(grep missed f.txt)"
line_has f.txt 'table-mismatch' '^FAIL .*table: holds no entry .*folding_delay.:7' && ok "a table entry: FAIL, naming the entry" ||
  fail "a table entry" "$(grep table f.txt)"
grep -q "7 runs: 1 passed, 6 failed, 0 missing, 0 skipped" f.txt && ok "the totals" || fail "the totals" "$(tail -1 f.txt)"
python3 - f.xml f.json f/junit.xml <<'EOF' && ok "JUnit XML and JSON: 7 tests, 6 failures, the same in OUT and in --junit/--json" || fail "JUnit XML / JSON"
import json, sys, xml.etree.ElementTree as E
r = E.parse(sys.argv[1]).getroot()
assert r.tag == "testsuites" and r.get("tests") == "7" and r.get("failures") == "6", r.attrib
cases = r.findall("./testsuite/testcase")
assert len(cases) == 7 and sum(1 for c in cases if c.find("failure") is not None) == 6
crash = [c for c in cases if c.get("name") == "fig11a,cycle,case=crash"][0].find("failure")
assert "SIGSEGV" in crash.get("message") and "command: ppconv render builtin:fig11a" in crash.text, crash.text
j = json.load(open(sys.argv[2]))
assert j["totals"] == {"runs": 7, "passed": 1, "failed": 6, "missing": 0, "skipped": 0} and j["status"] == "fail", j["totals"]
assert open(sys.argv[1]).read() == open(sys.argv[3]).read()
EOF
for f in report.json final.exr stdout.txt stderr.txt result.json run.json; do
  [ -e "f/runs/fig11a,cycle,case=clean/$f" ] || { fail "the clean run's folder holds $f"; break; }
done && ok "each run in its own folder: report.json, the images, stdout.txt, stderr.txt, result.json"
# a rerun into the same folder reruns only the failed runs (the wrapper's crash now runs the real ppconv)
"$PPCONV" regress "$tests/failures.toml" --out f --jobs 2 >f2.txt 2>f2.err
grep -q "1 passed runs kept, 6 failed or missing runs run again" f2.err && ok "a rerun into the folder reruns only the 6 failed runs" ||
  fail "the rerun" "$(cat f2.err | head -3)"
line_has f2.txt 'fig11a,cycle,case=crash' '^pass ' && ok "the rerun's crash case (the real ppconv) now passes" || fail "the rerun's crash case" "$(grep crash f2.txt)"
"$PPCONV" regress "$tests/failures.toml" --out f --fresh --jobs 2 --quiet >f3.txt 2>f3.err
grep -q "7 runs: 3 passed, 4 failed" f3.txt && ! grep -q "kept" f3.err && ok "--fresh reruns all (the real ppconv: the crash and the missed fault now pass)" || fail "--fresh" "$(tail -1 f3.txt)"

# ---- a shard killed with SIGKILL, a local run stopped with SIGTERM
M=$tests/kill.toml
"$PPCONV" regress "$M" --out k --slurm --dry-run --shards 3 >k.txt 2>&1 && grep -q -- "--run-shard K --submission 1" k.txt &&
  ok "--slurm --dry-run writes the plan and prints how to run a shard" || fail "--dry-run" "$(cat k.txt)"
"$PPCONV" regress --run-shard 0 --submission 1 --out k >k0.txt 2>&1 &
pid=$!
for _ in $(seq 300); do [ -d "k/runs/fig11a,cycle,size=192" ] && break; sleep 0.1; done
sleep 0.5
{ kill -KILL $pid; wait $pid; } 2>/dev/null
"$PPCONV" regress --run-shard 1 --submission 1 --out k >k1.txt 2>&1 && "$PPCONV" regress --run-shard 2 --submission 1 --out k >k2.txt 2>&1 ||
  fail "shards 1 and 2" "$(cat k1.txt k2.txt)"
"$PPCONV" regress --collect k >kc.txt 2>&1
rc=$?
[ $rc -eq 1 ] && ok "collect after a killed shard exits 1" || fail "collect after a killed shard exits $rc"
line_has kc.txt 'fig11a,cycle,size=192' '^MISSING .*shard 0 of submission 1 stopped before this run finished without recording why \(killed with SIGKILL' &&
  ok "the SIGKILLed shard's run: MISSING, the shard stopped without recording why" || fail "the killed shard's run" "$(cat kc.txt)"
grep -q "3 runs: 2 passed, 0 failed, 1 missing" kc.txt && ok "the other shards' runs summarised" || fail "the others" "$(tail -1 kc.txt)"
sleep 1
pgrep -f "render builtin:fig11a --level cycle --quiet --set volume.size=192 .*--out $T/k/" >/dev/null &&
  fail "the killed shard's child outlived it" || ok "the killed shard's child did not outlive it"

"$PPCONV" regress "$M" --out s --jobs 1 >s.txt 2>s.err &
pid=$!
for _ in $(seq 300); do [ -d "s/runs/fig11a,cycle,size=192" ] && break; sleep 0.1; done
sleep 0.5
kill -TERM $pid
wait $pid
rc=$?
[ $rc -eq 143 ] && ok "a local run stopped with SIGTERM exits 143" || fail "a local run stopped with SIGTERM exits $rc"
line_has s.txt 'fig11a,cycle,size=192' '^MISSING .*the local run \(submission 1\) was killed by SIGTERM' &&
  ok "its unfinished runs: MISSING, killed by SIGTERM" || fail "its unfinished runs" "$(cat s.txt)"

# ---- bad matrices: exit 2, one line naming the file and the field, nothing written
bad() {  # bad NAME NEEDLE... -- TOML-TEXT
  local name=$1
  shift
  local needles=()
  while [ "$1" != -- ]; do needles+=("$1"); shift; done
  shift
  printf '%s\n' "$1" >"$name.toml"
  "$PPCONV" regress "$name.toml" --out "bad-$name" >bo.txt 2>be.txt
  local rc=$? n
  [ $rc -eq 2 ] || { fail "bad $name: exit $rc (expected 2)" "$(cat be.txt)"; return; }
  [ "$(wc -l <be.txt)" -eq 1 ] && [ ! -s bo.txt ] || { fail "bad $name: not one line" "$(cat be.txt bo.txt)"; return; }
  for n in "$name.toml" "${needles[@]}"; do
    grep -qF -- "$n" be.txt || { fail "bad $name: the line does not name '$n'" "$(cat be.txt)"; return; }
  done
  [ ! -e "bad-$name" ] || { fail "bad $name: wrote bad-$name"; return; }
  ok "bad $name: $(cat be.txt)"
}
H='[axes]
scene = ["builtin:fig11a"]
level = ["cycle"]
"volume.size" = [16]'
bad syntax "toml" "line 1" -- '[axes'
bad unknown-key "colour" -- 'colour = 1'
bad no-list "axes.level" "list" -- '[axes]
scene = ["builtin:fig11a"]
level = "cycle"'
bad no-level "axes.level" -- '[axes]
scene = ["builtin:fig11a"]'
bad level "axes.level" "warp" -- '[axes]
scene = ["builtin:fig11a"]
level = ["warp"]'
bad fault "axes.fault" "unknown fault 'skw'" -- "$H
fault = [\"skw\"]"
bad fault-golden "axes.fault" "golden-fixed" -- '[axes]
scene = ["builtin:fig11a"]
level = ["golden-fixed"]
fault = ["skew"]'
bad fault-tlm "axes.fault" "tlm" -- '[axes]
scene = ["builtin:fig11a"]
level = ["tlm"]
fault = ["j-delay+1"]'
bad scene "builtin:fig11z" -- '[axes]
scene = ["builtin:fig11z"]
level = ["cycle"]'
bad scene-key "volume.sise" -- '[axes]
scene = ["builtin:fig11a"]
level = ["cycle"]
"volume.sise" = [16]'
bad pipelines "axes" "hardware.pipelines" -- '[axes]
scene = ["builtin:fig11a"]
level = ["cycle"]
"hardware.pipelines" = [3]'
bad twice "axes.level" "twice" -- '[axes]
scene = ["builtin:fig11a"]
level = ["cycle", "cycle"]'
bad exclude "exclude[0].kernel.name" "names no axis" -- "$H
[[exclude]]
kernel.name = \"box\""
bad expect "expect[0].psnr" "unknown expectation" -- "$H
[[expect]]
psnr = 30"
bad expect-value "expect[0].cycles" "estimate" -- "$H
[[expect]]
cycles = \"measured\""
bad golden-cycles "cycles are measured" -- '[axes]
scene = ["builtin:fig11a"]
level = ["golden-fixed"]
[[expect]]
cycles = 5'
bad include "include[0]" "scene and level" -- '[[include]]
level = "cycle"'
bad table "include[0].table" "1-4" -- '[[include]]
table = 5'
bad table-expect "include[0].expect" "table run" -- '[[include]]
table = 3
expect = { psnr_min_db = 3 }'
bad names "two runs are named" -- '[[include]]
name = "a"
table = 1
[[include]]
name = "a"
table = 2'
bad product "matrix[0].name" -- '[[matrix]]
[matrix.axes]
scene = ["builtin:fig11a"]
level = ["cycle"]'
bad empty "no runs" -- 'name = "empty"'
"$PPCONV" regress missing.toml --out bad-missing >bo.txt 2>be.txt
[ $? -eq 2 ] && grep -q "missing.toml: matrix:" be.txt && [ ! -e bad-missing ] && ok "bad missing file: $(cat be.txt)" || fail "a missing matrix" "$(cat be.txt)"
printf '%s\n' "$H" >good.toml
"$PPCONV" regress good.toml --wait >bo.txt 2>be.txt
[ $? -eq 2 ] && grep -q "\-\-wait: belongs to --slurm" be.txt && ok "--wait without --slurm: $(cat be.txt)" || fail "--wait without --slurm" "$(cat be.txt)"
mkdir -p other && echo x >other/file
"$PPCONV" regress good.toml --out other >bo.txt 2>be.txt
[ $? -eq 2 ] && grep -q "other: --out: is not empty and holds no regression plan" be.txt && [ "$(ls other)" = file ] &&
  ok "a non-empty folder that is not a regression's: $(cat be.txt)" || fail "--out onto another folder" "$(cat be.txt)"
"$PPCONV" regress --collect other >bo.txt 2>be.txt
[ $? -eq 2 ] && grep -q "other: --collect: holds no regression plan" be.txt && ok "--collect on a folder without a plan: $(cat be.txt)" ||
  fail "--collect without a plan" "$(cat be.txt)"
"$PPCONV" regress "$tests/kill.toml" --out k >bo.txt 2>be.txt
[ $? -eq 0 ] || true
printf '%s\n' "$H" >good.toml
"$PPCONV" regress good.toml --out k >bo.txt 2>be.txt
[ $? -eq 2 ] && grep -q "plan.json: runs: holds the runs of another matrix" be.txt && ok "another matrix into a regression's folder: $(cat be.txt)" ||
  fail "another matrix into the folder" "$(cat be.txt)"

# ---- the estimate
"$PPCONV" render builtin:fig11a --set volume.size=16 --set hardware.pipelines=2 --level cycle --estimate --json >e.json &&
  "$PPCONV" render builtin:fig11a --set volume.size=16 --set hardware.pipelines=2 --level cycle --quiet --out e >/dev/null &&
  python3 -c "
import json; e = json.load(open('e.json')); r = json.load(open('e/report.json'))
assert e['cycles'] == r['cycles'] and e['time_s'] > 0 and e['memory_bytes'] > 0, (e, r['cycles'])" &&
  ok "render --estimate --json: the cycles the run then measures" || fail "render --estimate"
[ ! -e out ] && ok "--estimate writes no output" || fail "--estimate wrote out/"

test_summary
