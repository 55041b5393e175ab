#!/usr/bin/env bash
# Renders builtin:fig11a at the cycle level with waves of pipeline 1 and the address generator for
# cycles 40000-40200 (slice 39), and refreshes waves/fig11a.gtkw (the committed save file: it names the dump
# relative to the repository's root, out/waves/fig11a.fst, so that `gtkwave waves/fig11a.gtkw` opens it from
# there). Usage: scripts/waves-demo.sh [BUILD_DIR]
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$here/build}
"$build/ppconv" render builtin:fig11a --level cycle --out "$here/out/waves" \
  --waves "$here/out/waves/fig11a.fst" --waves-window 40000:40200 --waves-scope 'top.core.pipe[1],top.core.address_generator'
# the committed copy: dump path relative to the repository's root, no absolute [savefile] line
sed -e 's#^\[dumpfile\] .*#[dumpfile] "out/waves/fig11a.fst"#' -e '/^\[savefile\]/d' \
  "$here/out/waves/fig11a.gtkw" > "$here/waves/fig11a.gtkw"
echo "open with (from $here): gtkwave waves/fig11a.gtkw"
