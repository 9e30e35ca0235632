#!/usr/bin/env bash
# Installs what is needed, builds (Release) and runs the main job on the built-in defaults: the
# linear design of the transport loop, then `dctsync tune` of the thesis controller, which writes
# the gain tables.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh release
out=dctsync-out
build/release/apps/dctsync design --out "$out/design"
status=0
build/release/apps/dctsync tune --verbose --out "$out/tune" || status=$?
if [[ $status -gt 1 ]]; then exit "$status"; fi
echo "report: $(pwd)/$out/tune/tune.html (gain tables: gain_table.md, .csv, .json, .h; tuned_config.json; tune.json)"
echo "design: $(pwd)/$out/design/design.html"
exit "$status"
