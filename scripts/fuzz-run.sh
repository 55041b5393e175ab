#!/usr/bin/env bash
# One bounded libFuzzer run (CTest label fuzz): FUZZER CORPUS SECONDS. New inputs go to a scratch
# folder (the committed seed corpus is read, not written); a crash leaves its input in
# fuzz-crashes/ of the working folder and fails the test.
# A longer run: scripts/fuzz-run.sh build-fuzz/fuzz/ppconv_fuzz_scene fuzz/corpus/scene 3600
set -u
fuzzer=$1 corpus=$2 seconds=${3:-30}
work=$(mktemp -d "${TMPDIR:-/tmp}/ppconv-fuzz.XXXXXX") || exit 2
trap 'rm -rf "$work"' EXIT
mkdir -p fuzz-crashes
"$fuzzer" -max_total_time="$seconds" -rss_limit_mb=2048 -timeout=20 -print_final_stats=1 \
  -artifact_prefix=fuzz-crashes/ "$work" "$corpus"
