#!/usr/bin/env bash
# Compares ppconv's golden-float with VolPack (Lacroute's shear-warp library) on one scene:
# writes OUT/volpack.exr, OUT/ppconv-post.exr (golden-float, post-classification, its default)
# and OUT/ppconv-pre.exr (golden-float in VolPack-matching mode: pre-classification, opacity
# correction, 8-bit voxel alpha), with .png previews, prints the PSNRs, then checks the written
# files with `ppconv compare`.
#
# Usage: scripts/volpack-compare.sh [BUILD_DIR [OUT_DIR [ppconv_bench volpack-compare options...]]]
#   BUILD_DIR  an existing CMake build folder (default: build); rebuilt if ppconv or ppconv_bench
#              is missing (run scripts/setup.sh first to create it)
#   OUT_DIR    output folder (default: out/volpack-compare)
#   options    e.g. --scene builtin:brainsmall --set view.yaw=-60 --set view.pitch=10
#              (8-bit volumes and parallel views only: VolPack's limits)
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$here/build}
out=${2:-$here/out/volpack-compare}
shift 2 2>/dev/null || shift $# || true

if [[ ! -f "$build/CMakeCache.txt" ]]; then
  echo "volpack-compare: $build is not a CMake build folder; run scripts/setup.sh \"$build\" first" >&2
  exit 2
fi
if [[ ! -x "$build/ppconv" || ! -x "$build/ppconv_bench" ]]; then
  echo "volpack-compare: building ppconv and ppconv_bench in $build" >&2
  cmake --build "$build" -j"$(nproc)" --target ppconv ppconv_bench
fi

"$build/ppconv_bench" volpack-compare --out "$out" "$@"

echo
echo "ppconv compare (from the EXR files, half floats):"
for mode in post pre; do
  echo "-- volpack.exr vs ppconv-$mode.exr"
  "$build/ppconv" compare "$out/volpack.exr" "$out/ppconv-$mode.exr"
done
echo
echo "images are in $out (open the .png previews, or the .exr files in any OpenEXR viewer)"
