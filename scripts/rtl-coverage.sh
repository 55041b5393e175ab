#!/usr/bin/env bash
# The Verilog core's line coverage over the regression's scenes on the configurations built with
# coverage (np2_m2_v32, np8_m4_v64), merged, with the lines no scene reached.
# Usage: scripts/rtl-coverage.sh [BUILD_DIR] [OUT_DIR]   (default: build, out/rtl-coverage)
# Writes OUT_DIR/<run>.dat (one per run), OUT_DIR/merged.dat, OUT_DIR/annotated/ (the sources with
# each line's count; lines under the threshold marked with %), OUT_DIR/runs.tsv (the functional
# side: each run's principal axis, slice order, N_p, M, formats, samples and cycles) and prints
# the totals.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$here/build}
out=${2:-$here/out/rtl-coverage}
ppconv=$build/ppconv
[ -x "$ppconv" ] || { echo "rtl-coverage: $ppconv: not built (scripts/setup.sh)" >&2; exit 2; }
command -v verilator_coverage >/dev/null || { echo "rtl-coverage: verilator_coverage not found" >&2; exit 2; }
rm -rf "$out"
mkdir -p "$out"
narrow="--set format.weight_frac_bits=8 --set format.phase_bits=6 --set format.guard_bits=2 --set format.lut_bits=10
 --set format.color_bits=12 --set format.alpha_bits=12 --set format.rounding=truncate --set format.saturation=wrap"
views=("view.projection=parallel view.yaw=20 view.pitch=10"
  "view.projection=perspective view.yaw=25 view.pitch=15 view.distance=3"
  "view.projection=perspective view.yaw=200 view.pitch=-20 view.distance=3"
  "view.projection=parallel view.yaw=95 view.pitch=5"
  "view.projection=perspective view.yaw=-80 view.pitch=10 view.distance=4"
  "view.projection=parallel view.yaw=10 view.pitch=80"
  "view.projection=perspective view.yaw=0 view.pitch=-75 view.distance=4")
printf 'run\tconfiguration\taxis_order\tNp\tM\tformats\tcycles\tsamples\tresult\n' > "$out/runs.tsv"
n=0
run() {  # NAME FORMATS SCENE SETS...
  local name=$1 fmt=$2 scene=$3
  shift 3
  local sets=()
  for s in "$@"; do sets+=(--set "$s"); done
  n=$((n + 1))
  local dir="$out/runs/$name"
  # shellcheck disable=SC2086
  "$ppconv" render "$scene" --level rtl --quiet --out "$dir" --coverage "$out/$name.dat" "${sets[@]}" \
    $([ "$fmt" = narrow ] && echo $narrow) >/dev/null
  python3 - "$dir/report.json" "$name" "$fmt" >> "$out/runs.tsv" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
c = r["config"]
print("\t".join(str(x) for x in [sys.argv[2], r["rtl"]["configuration"], c["principal_axis"] + ("-" if c["mirrored"] else "+"), c["Np"], c["M"],
      sys.argv[3], r["cycles"], r["samples"], r["cross_check"]["result"]]))
PY
}
i=0
for v in "${views[@]}"; do
  i=$((i + 1))
  # shellcheck disable=SC2086
  run "np2_view$i" default builtin:fig11a volume.name=blobs volume.size=32 hardware.pipelines=2 $v
  # shellcheck disable=SC2086
  run "np8_view$i" narrow builtin:fig11b volume.size=40 hardware.pipelines=8 kernel.name=box kernel.width=4 $v
done
for s in fig11a fig11b fig11c fig11d fig11e fig11f opaque grazing extreme-perspective; do
  run "np2_$s" default "builtin:$s" volume.size=32 hardware.pipelines=2 kernel.name=lagrange2
done
verilator_coverage -write "$out/merged.dat" "$out"/*.dat
verilator_coverage --annotate "$out/annotated" --annotate-min 1 "$out/merged.dat" | tee "$out/summary.txt"
echo "rtl-coverage: $n runs; per-run table $out/runs.tsv; annotated sources $out/annotated/"
