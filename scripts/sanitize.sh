#!/usr/bin/env bash
# The sanitizer build of the whole suite, one command: everything (the model, the Verilog core's
# verilated configurations, the testbench, the tests) compiled with AddressSanitizer and
# UndefinedBehaviorSanitizer in a tree of its own, then the default suite run in it.
#
# Usage: scripts/sanitize.sh [CTEST-ARGS...]        (default: -LE slow)
#   PPCONV_ASAN_BUILD=DIR      the tree (default build-asan)
#   PPCONV_ASAN_CMAKE_ARGS=... more configure options, e.g.
#     -DPPCONV_RTL_DEFAULT_CONFIGS="np2_m2_v32:2:2:32:64:8:default:0:1" (one Verilog configuration:
#     a quicker build; the rtl tests that need the others then fail or skip, as in any such tree)
#
# A report of either sanitizer ends the process that made it (halt_on_error), so the test fails.
# UBSan's reports are recoverable (no -fno-sanitize-recover) only so that scripts/sanitize.supp
# can suppress the third-party ones it lists, each with its reason; nothing of the project's code
# is suppressed. The same options hold for a test run by hand in the tree:
#   source <(scripts/sanitize.sh --env); ctest --test-dir build-asan -R NAME
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
supp=$root/scripts/sanitize.supp
env_lines() {
  echo "export ASAN_OPTIONS='halt_on_error=1:abort_on_error=0:detect_leaks=1:strict_string_checks=1:check_initialization_order=1'"
  echo "export UBSAN_OPTIONS='halt_on_error=1:print_stacktrace=1:suppressions=$supp'"
}
if [ "${1:-}" = "--env" ]; then
  env_lines
  exit 0
fi
B=${PPCONV_ASAN_BUILD:-build-asan}
flags="-fsanitize=address,undefined -fno-omit-frame-pointer -g"
eval "extra=(${PPCONV_ASAN_CMAKE_ARGS:-})"  # (shell words: quotes as on a command line)
nice -n 10 cmake -S . -B "$B" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_C_FLAGS="$flags" -DCMAKE_CXX_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined" \
  "${extra[@]}"
nice -n 10 cmake --build "$B" -j "$(nproc)"
eval "$(env_lines)"
[ $# -gt 0 ] || set -- -LE slow
cd "$B"
nice -n 10 ctest --output-on-failure -j "$(nproc)" "$@"
