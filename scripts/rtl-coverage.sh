#!/usr/bin/env bash
# The Verilog core's coverage over the regression's scenes on the configurations built with
# coverage (np2_m2_v32, np8_m4_v64), merged: Verilator's line coverage with the lines no scene
# reached, and the functional counts (the cover points of rtl/convolution_group.v: folded and
# left-folded operands, disabled slots, results that did not fit; each principal axis and slice
# order the runs rendered).
# Usage: scripts/rtl-coverage.sh [--toggle] [BUILD_DIR] [OUT_DIR]   (default: build, out/rtl-coverage)
#   --toggle: toggle coverage besides, from a build of its own (BUILD_DIR-toggle, only the ppconv
#             target, one configuration np2_m2_v32 verilated with --coverage-toggle; the first
#             run builds it, minutes) and only the N_p = 2 runs.
# Writes OUT_DIR/<run>.dat (one per run), OUT_DIR/merged.dat, OUT_DIR/annotated/ (the sources with
# each line's count; lines under the threshold marked with %), OUT_DIR/runs.tsv (each run's
# principal axis, slice order, N_p, M, formats, samples and cycles), OUT_DIR/functional.tsv (each
# cover point's count per group) and prints the totals.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
toggle=0
if [ "${1:-}" = --toggle ]; then toggle=1; shift; fi
case "${1:-}" in -*) echo "rtl-coverage: unknown option $1 (usage: scripts/rtl-coverage.sh [--toggle] [BUILD_DIR] [OUT_DIR])" >&2; exit 2;; esac
build=${1:-$here/build}
out=${2:-$here/out/rtl-coverage}
if ((toggle)); then
  tbuild=$build-toggle
  echo "rtl-coverage: building ppconv with np2_m2_v32 verilated with toggle coverage in $tbuild" >&2
  cmake -S "$here" -B "$tbuild" -DCMAKE_BUILD_TYPE=Release \
    "-DPPCONV_RTL_DEFAULT_CONFIGS=np2_m2_v32:2:2:32:64:8:default:0:2" >/dev/null
  cmake --build "$tbuild" -j"$(nproc)" --target ppconv >/dev/null
  build=$tbuild
fi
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
  ((toggle)) && continue
  # shellcheck disable=SC2086
  run "np8_view$i" narrow builtin:fig11b volume.size=40 hardware.pipelines=8 kernel.name=box kernel.width=4 $v
done
for s in fig11a fig11b fig11c fig11d fig11e fig11f opaque grazing extreme-perspective; do
  run "np2_$s" default "builtin:$s" volume.size=32 hardware.pipelines=2 kernel.name=lagrange2
done
verilator_coverage -write "$out/merged.dat" "$out"/*.dat
verilator_coverage --annotate "$out/annotated" --annotate-min 1 "$out/merged.dat" | tee "$out/summary.txt"
# the functional counts: each cover point summed over the pipelines and stages of a group, and
# the principal axes and slice orders the runs rendered (from their reports)
python3 - "$out/merged.dat" "$out/runs.tsv" > "$out/functional.tsv" <<'PY'
import collections, re, sys
counts = collections.Counter()
places = collections.Counter()
toggles = [0, 0]
for line in open(sys.argv[1], encoding="latin-1"):
    m = re.match(r"C '(.*)' (\d+)$", line.rstrip("\n"))
    if not m:
        continue
    f = dict(kv.split("\x02", 1) for kv in m.group(1).split("\x01") if "\x02" in kv)
    n = int(m.group(2))
    if f.get("page", "").startswith("v_toggle"):
        toggles[0] += 1
        toggles[1] += n > 0
        continue
    if not f.get("page", "").startswith("v_user"):
        continue
    h = f.get("h", "")
    g = re.search(r"\.([ijk])_group", h)
    key = (f.get("o", "?").split(".")[-1] or h.split(".")[-1], g.group(1) + "_group" if g else "-")
    counts[key] += n
    places[key] += 1
print("cover_point\tgroup\tplaces\tcount")
for key in sorted(counts):
    print(f"{key[0]}\t{key[1]}\t{places[key]}\t{counts[key]}")
seen = collections.Counter(row.split("\t")[2] for row in list(open(sys.argv[2]))[1:])
for axis in ("i", "j", "k"):
    for order in ("+", "-"):
        print(f"principal_axis_order\t{axis}{order}\t-\t{seen.get(axis + order, 0)}")
if toggles[0]:
    print(f"toggle_points\t-\t{toggles[0]}\t{toggles[1]}")
PY
column -t -s $'\t' "$out/functional.tsv"
echo "rtl-coverage: $n runs; per-run table $out/runs.tsv; annotated sources $out/annotated/"
