#!/usr/bin/env bash
# CTest rtl_icarus_vectors: the Verilog core under Icarus Verilog reproduces a vector folder that
# the rtl level (Verilator, in lock-step with the SystemC cycle core) wrote, bit for bit, and a
# folder with one output bit flipped fails.
# Usage: scripts/test-icarus.sh PATH/TO/ppconv
set -euo pipefail
ppconv=${1:?usage: $0 PATH/TO/ppconv}
here=$(cd "$(dirname "$0")/.." && pwd)
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
"$ppconv" vectors builtin:fig11a --set volume.size=16 --set hardware.pipelines=2 --out "$dir/v"
"$here/scripts/icarus-vectors.sh" "$dir/v"
cp -r "$dir/v" "$dir/bad"
# flip the last bit of the output line of edge 1500 (smp_o lane 0's sample)
awk 'NR == 1501 { c = substr($0, length($0)); sub(/.$/, (c == "1" ? "0" : "1")) } { print }' \
  "$dir/v/expected.hex" > "$dir/bad/expected.hex"
if "$here/scripts/icarus-vectors.sh" "$dir/bad"; then
  echo "test-icarus: a flipped output bit went unnoticed" >&2
  exit 1
fi
echo "test-icarus: the flipped bit was caught"
