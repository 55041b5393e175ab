#!/usr/bin/env bash
# Runs the Verilog core (rtl/ppconv_core.v) under Icarus Verilog from a vector folder written by
# `ppconv vectors SCENE --out DIR` and checks its outputs bit for bit (testbench/icarus/tb_core.v).
#
# Usage: scripts/icarus-vectors.sh DIR [VVP_PLUSARG ...]
#   DIR/params.txt's -GNAME=value become iverilog's -P tb_core.NAME=value; meta.txt's bank_words
#   and base_words size the testbench's memories. Extra arguments go to vvp (e.g. +record=FILE,
#   which writes the outputs to FILE instead of comparing).
# Prints the testbench's result line (PASS C cycles, or MISMATCH cycle K port NAME lane L ...) and
# the wall time. Exit: 0 on PASS, 1 on a mismatch, 2 on bad usage, a missing file or a bad folder.
# Needs iverilog (-g2012) and vvp; builds into a temporary directory, removed at the end.
set -euo pipefail

usage() { echo "usage: $0 DIR [VVP_PLUSARG ...]" >&2; exit 2; }
[ $# -ge 1 ] || usage
case "$1" in -h|--help) usage ;; esac
dir=$1
shift
[ -d "$dir" ] || { echo "icarus-vectors: $dir: no such directory" >&2; exit 2; }
dir=$(cd "$dir" && pwd)
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
for t in iverilog vvp; do
  command -v "$t" >/dev/null || { echo "icarus-vectors: $t not found (apt-get install iverilog)" >&2; exit 2; }
done
record=0
for a in "$@"; do case "$a" in +record|+record=*) record=1 ;; esac; done
files=(params.txt meta.txt stimulus.hex)
[ $record -eq 1 ] || files+=(expected.hex)
for f in "${files[@]}"; do
  [ -f "$dir/$f" ] || { echo "icarus-vectors: $dir/$f: missing" >&2; exit 2; }
done
meta() { awk -v k="$1" '$1 == k { print $2; exit }' "$dir/meta.txt"; }
banks=$(meta banks)
bank_words=$(meta bank_words)
base_words=$(meta base_words)
for k in banks bank_words base_words; do
  [[ "${!k}" =~ ^[0-9]+$ ]] || { echo "icarus-vectors: $dir/meta.txt: no integer '$k'" >&2; exit 2; }
done
for ((n = 0; n < banks; n++)); do
  [ -f "$dir/bank$n.hex" ] || { echo "icarus-vectors: $dir/bank$n.hex: missing" >&2; exit 2; }
done

params=()
for g in $(cat "$dir/params.txt"); do
  [[ "$g" =~ ^-G([A-Za-z_][A-Za-z0-9_]*)=(-?[0-9]+)$ ]] ||
    { echo "icarus-vectors: $dir/params.txt: '$g' is not -GNAME=value" >&2; exit 2; }
  params+=(-P "tb_core.${BASH_REMATCH[1]}=${BASH_REMATCH[2]}")
done
[ ${#params[@]} -gt 0 ] || { echo "icarus-vectors: $dir/params.txt: no parameters" >&2; exit 2; }
# the first lines' widths: 25 hex digits of stimulus; {frame_done_o, bank_req_o, bp_rreq_o, bp_wreq_o,
# smp_o} in whole hex digits (a wider or narrower line would be read silently truncated or padded)
gp() { sed -nE "s/.*-G$1=(-?[0-9]+).*/\1/p" "$dir/params.txt"; }
np=$(gp N_P) bp=$(gp BP_ADDR_W) aa=$(gp ACC_A_W) ac=$(gp ACC_C_W) sw=$(gp SLOT_W) rw=$(gp RAY_W) vw=$(gp VOXEL_W)
width() { head -n 1 "$1" | tr -d '\r\n' | wc -c; }
if [ -n "$np" ] && [ -n "$bp" ] && [ -n "$aa" ] && [ -n "$ac" ] && [ -n "$sw" ] && [ -n "$rw" ] && [ -n "$vw" ]; then
  out_w=$((1 + np * (64 + 1 + bp + aa + 3 * ac + 1 + 3 * sw + 2 * rw + vw)))
  want=$(((out_w + 3) / 4))
  if [ $record -eq 0 ] && [ -s "$dir/expected.hex" ] && [ "$(width "$dir/expected.hex")" -ne $want ]; then
    echo "icarus-vectors: $dir/expected.hex: lines of $(width "$dir/expected.hex") hex digits, the ports need $want" >&2
    exit 2
  fi
fi
if [ -s "$dir/stimulus.hex" ] && [ "$(width "$dir/stimulus.hex")" -ne 25 ]; then
  echo "icarus-vectors: $dir/stimulus.hex: lines of $(width "$dir/stimulus.hex") hex digits, not 25" >&2
  exit 2
fi
# the memories no larger than the vectors need (at least a word, for the array's sake)
params+=(-P "tb_core.BANK_WORDS=$((bank_words > 0 ? bank_words : 1))" -P "tb_core.BASE_WORDS=$((base_words > 0 ? base_words : 1))")

work=$(mktemp -d /tmp/icarus-vectors.XXXXXX)
trap 'rm -rf "$work"' EXIT
cd "$root"
t0=$(date +%s.%N)
if ! iverilog -g2012 -I rtl -s tb_core "${params[@]}" -o "$work/sim" testbench/icarus/tb_core.v rtl/*.v \
    >"$work/compile.log" 2>&1; then
  cat "$work/compile.log" >&2
  echo "icarus-vectors: iverilog failed" >&2
  exit 2
fi
# iverilog's warnings, if any (the core is expected to compile clean)
[ -s "$work/compile.log" ] && cat "$work/compile.log" >&2
t1=$(date +%s.%N)
rc=0
vvp -n "$work/sim" "+vectors=$dir" "$@" | tee "$work/run.log" || rc=$?
t2=$(date +%s.%N)
awk -v c="$t1" -v a="$t0" -v b="$t2" 'BEGIN { printf "icarus-vectors: compile %.1f s, run %.1f s\n", c - a, b - c }'
if [ $rc -eq 0 ] && grep -q '^\(PASS\|RECORDED\) ' "$work/run.log"; then exit 0; fi
if grep -q '^MISMATCH ' "$work/run.log"; then exit 1; fi
echo "icarus-vectors: the run ended without a result (vvp exit $rc)" >&2
exit 2
