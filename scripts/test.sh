#!/usr/bin/env bash
# README command 2: set up, build, and run the default test suite (CTest, one job per core).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
"$here/scripts/setup.sh" "$here/build"
cd "$here/build"
# The default suite leaves out the long runs (label slow); any arguments replace that choice,
# e.g. scripts/test.sh -L slow, or scripts/test.sh -L cycle.
if [ $# -eq 0 ]; then set -- -LE slow; fi
ctest --output-on-failure -j"$(nproc)" "$@"
