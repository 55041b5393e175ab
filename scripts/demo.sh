#!/usr/bin/env bash
# README command 1, the main job: set up, build, render the demo scene (builtin:demo: the 128^3
# engine block, perspective, lagrange3, N_p = 4) through every level into out/demo/LEVEL/
# (golden-float, golden-fixed, tlm, the cycle level cross-checked against golden-fixed with a waves
# window and its GTKWave save file, the rtl level: the Verilog core, verilated), then print the
# speed-for-accuracy trade for the scene (`ppconv bench`'s rows: speed against error per level, what
# each gives up; also out/demo/trade.md and trade.json).
# Usage: scripts/demo.sh [SCENE] [ppconv render options...]   (default: builtin:demo; with a SCENE,
# it is rendered at its default level into out/NAME, as before, and nothing else is run)
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
"$here/scripts/setup.sh" "$here/build"
ppconv="$here/build/ppconv"
if [ $# -gt 0 ]; then
  scene=$1
  shift
  out="$here/out/$(basename "${scene#builtin:}" .toml)"
  "$ppconv" render "$scene" --out "$out" "$@"
  echo "outputs are in $out (open final.png, or final.exr in any OpenEXR viewer)"
  exit 0
fi
out="$here/out/demo"
mkdir -p "$out"
t0=$(date +%s%N)
status=0
for level in golden-float golden-fixed tlm cycle rtl; do
  extra=()
  # the cycle level: a waves window of 256 cycles mid-frame (about slice 64 of 128), every signal of
  # the core, and the save file beside it (pipelines, groups, the paper's registers W0-D, W<s>-c)
  [ "$level" = cycle ] && extra=(--waves "$out/cycle/waves.fst" --waves-window 262144:262399)
  echo "== $level"
  rc=0
  summary=$(mktemp)
  "$ppconv" render builtin:demo --level "$level" --out "$out/$level" "${extra[@]}" >"$summary" 2>&1 || rc=$?
  mkdir -p "$out/$level"
  mv "$summary" "$out/$level/summary.txt"
  chmod 644 "$out/$level/summary.txt"
  if [ "$rc" -eq 0 ]; then
    grep -E '^(cycles|  rate|cross-check|samples|vs golden-float|waves|  open with)' "$out/$level/summary.txt" || true
  elif [ "$level" = rtl ] && [ "$rc" -eq 2 ]; then
    # a build whose verilated configurations do not serve the scene (ppconv rtl-configs)
    echo "no rtl run: $(tail -1 "$out/$level/summary.txt")"
  else
    cat "$out/$level/summary.txt"
    status=1
  fi
done
echo
echo "== the trade: speed against error per level (ppconv bench --scene engine128-persp-lagrange3-np4, each run a child process)"
"$ppconv" bench --scene engine128-persp-lagrange3-np4 --markdown "$out/trade.md" --json "$out/trade.json" || status=1
t1=$(date +%s%N)
echo
echo "outputs are in $out/LEVEL/ (final.png, final.exr, report.json, summary.txt), the trade in $out/trade.md;"
echo "waves: gtkwave $out/cycle/waves.fst $out/cycle/waves.gtkw"
echo "demo: $(( (t1 - t0) / 1000000000 )) s (after the build)"
exit $status
