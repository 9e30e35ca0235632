#!/usr/bin/env bash
# Makes the .deb with cpack, unpacks it into a scratch root (dpkg-deb -x) and runs the packaged
# `dctsync design` and a Python `import dctsync` from there; checks the package's dependencies.
# Usage: deb_test.sh BINARY_DIR SCRATCH_DIR [PYTHON]   (PYTHON: the interpreter the module was built for)
set -euo pipefail
binary_dir=$1 scratch=$2 python=${3:-python3}
rm -rf "$scratch" && mkdir -p "$scratch"
(cd "$scratch" && cpack --config "$binary_dir/CPackConfig.cmake" -G DEB -B "$scratch/package" >/dev/null)
deb=$(find "$scratch/package" -maxdepth 1 -name 'dctsync_*.deb' | head -1)
[[ -n "$deb" ]] || { echo "deb_test: cpack made no .deb" >&2; exit 1; }
depends=$(dpkg-deb -f "$deb" Depends)
echo "deb_test: $(basename "$deb"): Depends: $depends"
for needed in python3-numpy libnlopt coinor-libipopt; do
  grep -q "$needed" <<<"$depends" || { echo "deb_test: Depends lacks $needed" >&2; exit 1; }
done
root="$scratch/root"
dpkg-deb -x "$deb" "$root"
for path in usr/bin/dctsync usr/include/dctsync/sim/closed_loop/closed_loop.hpp usr/lib/cmake/dctsync/dctsyncConfig.cmake \
            usr/lib/python3/dist-packages/dctsync/__init__.py usr/share/doc/dctsync/examples/python/margin_map.py; do
  [[ -e "$root/$path" ]] || { echo "deb_test: the package lacks /$path" >&2; exit 1; }
done
"$root/usr/bin/dctsync" design --out "$scratch/design" 2>/dev/null
"$python" -c 'import json, sys; d = json.load(open(sys.argv[1])); assert d["loops"], d' "$scratch/design/design.json"
(cd "$scratch" && PYTHONPATH="$root/usr/lib/python3/dist-packages" "$python" -c '
import dctsync, sys
assert dctsync.__file__.startswith(sys.argv[1]), dctsync.__file__
print("deb_test: import dctsync", dctsync.__version__, "from", dctsync.__file__)
print("deb_test: normal scenario engaged:", [e["engaged"] for e in dctsync.simulate(scenario="normal", trace=False)["engagements"]])
' "$root")
