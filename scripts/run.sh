#!/usr/bin/env bash
# Installs what is needed, builds (Release) and runs the main job on the built-in defaults.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh release
out=dctsync-out/design
build/release/apps/dctsync design --out "$out"
echo "report: $(pwd)/$out/design.html (and design.md, design.json)"
