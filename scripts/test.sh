#!/usr/bin/env bash
# README command 2: set up, build, and run the whole test suite (CTest, 2 jobs).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
"$here/scripts/setup.sh" "$here/build"
cd "$here/build"
ctest --output-on-failure -j"$(nproc)" "$@"
