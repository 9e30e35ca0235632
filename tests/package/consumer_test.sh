#!/usr/bin/env bash
# Installs the build tree into a scratch prefix, builds examples/consumer against it with
# find_package(dctsync CONFIG REQUIRED) (and a pkg-config compile of the same file), and runs both.
# Usage: consumer_test.sh SOURCE_DIR BINARY_DIR SCRATCH_DIR
set -euo pipefail
source_dir=$1 binary_dir=$2 scratch=$3
rm -rf "$scratch" && mkdir -p "$scratch"
cmake --install "$binary_dir" --prefix "$scratch/prefix" >/dev/null
cmake -S "$source_dir/examples/consumer" -B "$scratch/build" -DCMAKE_PREFIX_PATH="$scratch/prefix" \
      -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$scratch/build" -j 2 >/dev/null
"$scratch/build/closed_loop_normal" | tee "$scratch/cmake_run.txt"
grep -q "positive gear: engaged yes" "$scratch/cmake_run.txt"

pc_dir=$(dirname "$(find "$scratch/prefix" -name dctsync.pc | head -1)")
# shellcheck disable=SC2046  # pkg-config prints several words on purpose
c++ -O2 -o "$scratch/closed_loop_normal_pc" "$source_dir/examples/consumer/closed_loop_normal.cpp" \
    $(PKG_CONFIG_PATH="$pc_dir" pkg-config --cflags --libs dctsync)
"$scratch/closed_loop_normal_pc" | cmp - "$scratch/cmake_run.txt"
echo "consumer_test: the find_package and pkg-config builds run the normal scenario alike"
