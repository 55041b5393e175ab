#!/usr/bin/env bash
# A benchmark (not a test): the rtl level's simulated cycles per second beside the cycle level and
# golden-fixed, in one session, over N_p 4 and 8, lagrange2 and lagrange3, 128^3 and 256^3,
# parallel and perspective (the lock-step at 128^3 only), on the configurations the build
# verilated (a row no built configuration serves says so), and Verilator against Icarus on one
# vector folder. Prints one line per scene and level.
# Usage: scripts/bench-rtl.sh [BUILD_DIR]
#   The default build verilates one of the matrix's four configurations (np4_m3_v256); a build with
#   all four besides the default ones (PPCONV_RTL_CONFIGS adds to them; several minutes each):
#     cmake -S . -B build-bench -DPPCONV_RTL_CONFIGS='np4_m2_v256:4:2:256:512:8:default:0:0;np8_m2_v256:8:2:256:512:8:default:0:0;np8_m3_v256:8:3:256:512:8:default:0:0'
#     cmake --build build-bench --target ppconv          (rtl/README.md, Performance)
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$here/build}
ppconv=$build/ppconv
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
row() {  # LABEL LEVEL ARGS...
  local label=$1 level=$2
  shift 2
  local extra=()
  [ "$level" = rtl+lockstep ] && extra=(--lockstep)
  rm -rf "$tmp/o"
  if ! "$ppconv" render "$@" --level "${level%+lockstep}" "${extra[@]}" --quiet --out "$tmp/o" >/dev/null 2>"$tmp/err"; then
    if grep -q "no verilated configuration" "$tmp/err"; then
      printf '%-40s %-13s (no built configuration serves it)\n' "$label" "$level"
      return 0
    fi
    cat "$tmp/err" >&2
    return 1
  fi
  python3 - "$tmp/o/report.json" "$label" "$level" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
sim = r.get("simulation_s", r["wall_s"])
cyc = r["cycles"]
rate = f"{cyc / sim / 1e6:6.3f} M cycles/s" if cyc else "        -        "
print(f"{sys.argv[2]:40s} {sys.argv[3]:13s} cycles {cyc if cyc else '-':>9}  sim {sim:7.2f} s  {rate}  wall {r['wall_s']:7.2f} s  {r['cross_check']['result'] if 'cross_check' in r else ''}")
PY
}
for np in 4 8; do
  for kernel in lagrange2 lagrange3; do
    for size in 128 256; do
      for proj in parallel perspective; do
        set -- builtin:demo --set volume.size=$size --set view.projection=$proj --set view.image=[256,256] \
          --set hardware.pipelines=$np --set kernel.name=$kernel
        levels="golden-fixed cycle rtl"
        [ "$size" = 128 ] && levels="$levels rtl+lockstep"
        for level in $levels; do row "${size}^3 $kernel N_p=$np $proj" $level "$@"; done
      done
    done
  done
done
# Verilator against Icarus on the same vector folder (the small configuration)
configs=$("$ppconv" rtl-configs)
if ! grep -q '^np2_m2_v32 ' <<<"$configs"; then
  echo "vectors: Verilator against Icarus needs np2_m2_v32 (the default build has it; this build does not)"
  exit 0
fi
"$ppconv" vectors builtin:fig11a --set volume.size=32 --set hardware.pipelines=2 --out "$tmp/v" >/dev/null
cycles=$(awk '$1 == "cycles" { print $2 }' "$tmp/v/meta.txt")
t0=$(date +%s.%N); "$ppconv" vectors --check "$tmp/v" >/dev/null; t1=$(date +%s.%N)
"$here/scripts/icarus-vectors.sh" "$tmp/v" > "$tmp/icarus.txt"; t2=$(date +%s.%N)
python3 - "$cycles" "$t0" "$t1" "$t2" "$tmp/icarus.txt" <<'PY'
import sys, re
c, t0, t1, t2 = int(sys.argv[1]), *map(float, sys.argv[2:5])
run = re.search(r"run ([0-9.]+) s", open(sys.argv[5]).read())
icarus = float(run.group(1)) if run else t2 - t1
print(f"vectors np2_m2_v32 fig11a 32^3: {c} cycles; Verilator replay (wall, elaboration included) {t1 - t0:.2f} s = {c / (t1 - t0) / 1e3:.1f} k cycles/s; Icarus run {icarus:.2f} s = {c / icarus / 1e3:.2f} k cycles/s; ratio {icarus / (t1 - t0):.0f}x")
PY
