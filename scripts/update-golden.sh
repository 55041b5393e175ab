#!/usr/bin/env bash
# Re-pins golden-fixed's output for every built-in scene (vectors/golden-fixed/expected.json).
# Run it only when a change to the reference is intended, and say why in the commit
# (Verilator's --golden practice). Usage: scripts/update-golden.sh [BUILD_DIR]
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$here/build}
cmake --build "$build" --target ppconv_golden_tests -j"$(nproc)" >/dev/null
PPCONV_UPDATE_GOLDEN=1 "$build/ppconv_golden_tests" --gtest_filter='PinnedGolden.*'
git -C "$here" --no-pager diff --stat -- vectors/golden-fixed vectors/golden-float
