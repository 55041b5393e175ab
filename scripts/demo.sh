#!/usr/bin/env bash
# README command 1: set up, build, and render the built-in default scene.
# Usage: scripts/demo.sh [SCENE] [ppconv render options...]   (default: builtin:demo, --out out/demo)
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
"$here/scripts/setup.sh" "$here/build"
scene=${1:-builtin:demo}
shift || true
out="$here/out/$(basename "${scene#builtin:}" .toml)"
"$here/build/ppconv" render "$scene" --out "$out" "$@"
echo "outputs are in $out (open final.png, or final.exr in any OpenEXR viewer)"
