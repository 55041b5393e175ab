#!/usr/bin/env bash
# ppconv regress --slurm on a real one-node Slurm cluster (CTest `regress_slurm`, label slurm):
# starts the cluster (scripts/slurm-cluster.sh: munge, slurmctld, slurmd on loopback), runs
# regress/small.toml through it as a job array and requires the same results as the local run,
# then cancels one task of a running array and requires --collect to report its runs as missing
# (the shard was killed) while it summarises the others, and a resubmission to rerun only those.
# Stops the daemons it started, by their pid files, whatever happens.
# Skipped (exit 77, CTest SKIP_RETURN_CODE) where it cannot run: not root, or slurm-wlm missing.
# Usage: scripts/test-slurm.sh PATH-TO-PPCONV
set -u
if [ $# -lt 1 ] || [ ! -x "$1" ]; then
  echo "usage: $0 PATH-TO-PPCONV" >&2
  exit 2
fi
PPCONV=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
here=$(cd "$(dirname "$0")/.." && pwd)
if [ "$(id -u)" -ne 0 ]; then
  echo "SKIPPED: the Slurm test needs root (slurmd runs the jobs as their user); run it as root"
  exit 77
fi
for p in slurmctld slurmd sbatch squeue scancel munged; do
  if ! command -v "$p" >/dev/null 2>&1 && [ ! -x "/usr/sbin/$p" ]; then
    echo "SKIPPED: $p is not installed (apt-get install slurm-wlm munge; scripts/setup.sh installs them)"
    exit 77
  fi
done

T=$(mktemp -d "${TMPDIR:-/tmp}/ppconv-slurm.XXXXXX") || exit 2
cleanup() {
  "$here/scripts/slurm-cluster.sh" stop "$T/cluster"
  rm -rf "$T"
}
trap cleanup EXIT

passed=0
failed=0
ok() { echo "ok   $1 [${SECONDS} s]"; passed=$((passed + 1)); }
fail() { echo "FAIL $1${2:+ -- $2}"; failed=$((failed + 1)); }

t0=$(date +%s.%N)
out=$("$here/scripts/slurm-cluster.sh" start "$T/cluster" 2>&1)
rc=$?
if [ $rc -ne 0 ]; then
  echo "$out"
  [ $rc -eq 77 ] && { echo "SKIPPED: $out"; exit 77; }
  echo "FAIL the cluster did not start"
  exit 1
fi
export SLURM_CONF=$T/cluster/etc/slurm.conf
ok "a one-node cluster (munge, slurmctld, slurmd) started in $(python3 -c "print(round($(date +%s.%N) - $t0, 1))") s"

# The same matrix locally and as a job array: the same runs, verdicts and checks.
"$PPCONV" regress "$here/regress/small.toml" --out "$T/local" --jobs 2 --quiet >"$T/local.txt" 2>&1
rc_local=$?
t1=$(date +%s.%N)
"$PPCONV" regress "$here/regress/small.toml" --out "$T/slurm" --slurm --shards 4 --wait --junit "$T/slurm.xml" \
  >"$T/slurm.txt" 2>&1
rc_slurm=$?
echo "     the small matrix on Slurm (4 array tasks, --wait): $(python3 -c "print(round($(date +%s.%N) - $t1, 1))") s"
[ $rc_local -eq 0 ] && [ $rc_slurm -eq 0 ] && ok "small matrix: local and Slurm exit 0" ||
  fail "small matrix: exit local $rc_local, slurm $rc_slurm" "$(tail -3 "$T/slurm.txt")"
if python3 - "$T/local/summary.json" "$T/slurm/summary.json" <<'EOF'; then ok "the same results (every run's status, checks and cycles)"; else fail "the Slurm results differ from the local ones"; fi
import json, sys
def key(path):
    s = json.load(open(path))
    return [(r["id"], r["status"], r.get("cycles"), [(c["check"], c["ok"], c["detail"]) for c in r["checks"]]) for r in s["runs"]]
a, b = key(sys.argv[1]), key(sys.argv[2])
if a != b:
    for x, y in zip(a, b):
        if x != y: print("local", x, "\nslurm", y)
    sys.exit(1)
print("     %d runs compared" % len(a))
EOF
[ -s "$T/slurm.xml" ] && python3 -c "import xml.etree.ElementTree as E,sys; r=E.parse(sys.argv[1]).getroot(); assert r.get('tests')=='42' and r.get('failures')=='0'" "$T/slurm.xml" &&
  ok "--junit: 42 tests, 0 failures" || fail "--junit"
[ "$(ls "$T/slurm/shards" | wc -l)" -eq 4 ] && ok "4 shards recorded their state" || fail "shard states" "$(ls "$T/slurm/shards")"

# A killed task: the 192^3 run (the slowest, shard 0) is cancelled while it runs.
M=$here/testbench/regress/tests/kill.toml
"$PPCONV" regress "$M" --out "$T/kill" --slurm --shards 3 >"$T/kill.txt" 2>&1 || fail "submit the kill matrix" "$(cat "$T/kill.txt")"
job=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['submissions'][-1]['job_id'])" "$T/kill/plan.json")
for _ in $(seq 300); do
  [ -s "$T/kill/shards/1-0.json" ] && grep -q running "$T/kill/shards/1-0.json" && [ -d "$T/kill/runs/fig11a,cycle,size=192" ] && break
  sleep 0.1
done
sleep 0.5
scancel "${job}_0"
for _ in $(seq 300); do
  [ -z "$(squeue -h -j "$job" 2>/dev/null)" ] && break
  sleep 0.2
done
"$PPCONV" regress --collect "$T/kill" >"$T/collect.txt" 2>&1
rc=$?
[ $rc -eq 1 ] && ok "collect after a cancelled task exits 1" || fail "collect after a cancelled task exits $rc" "$(cat "$T/collect.txt")"
grep -q "^MISSING .*fig11a,cycle,size=192 .*shard 0 of submission 1 (slurm job ${job}_0) was killed by SIGTERM" "$T/collect.txt" &&
  ok "the cancelled shard's run: missing, the shard killed by SIGTERM" || fail "the cancelled shard's run" "$(cat "$T/collect.txt")"
[ "$(grep -c '^pass ' "$T/collect.txt")" -eq 2 ] && ok "the other shards' runs summarised (2 passed)" ||
  fail "the other shards' runs" "$(cat "$T/collect.txt")"
grep -q "3 runs: 2 passed, 0 failed, 1 missing" "$T/collect.txt" && ok "the totals" || fail "the totals" "$(tail -1 "$T/collect.txt")"

# Resubmitting reruns only the missing run.
"$PPCONV" regress "$M" --out "$T/kill" --slurm --wait >"$T/resub.txt" 2>&1
rc=$?
[ $rc -eq 0 ] && ok "the resubmission passes" || fail "the resubmission exits $rc" "$(cat "$T/resub.txt")"
grep -q "2 passed runs kept, 1 failed or missing runs run again" "$T/resub.txt" && ok "it reran only the missing run" ||
  fail "what the resubmission reran" "$(head -3 "$T/resub.txt")"
python3 -c "
import json,sys; p=json.load(open(sys.argv[1])); s=p['submissions'][-1]
assert s['number']==2 and list(s['shard_of'])==['fig11a,cycle,size=192'], s" "$T/kill/plan.json" &&
  ok "submission 2 holds the one run" || fail "submission 2"

echo "$passed passed, $failed failed"
[ $failed -eq 0 ]
