#!/usr/bin/env bash
# Sets up (scripts/setup.sh: the library, the program, the Python module), builds the rest (the
# tests, the example programs, the benchmarks) and runs the whole test suite with ctest. Prints
# how long each of the three took.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${FLIGHTSIM_BUILD_DIR:-build}
t0=$(date +%s)
bash scripts/setup.sh
t1=$(date +%s)
cmake --build "$build_dir" -j "$(nproc)"
t2=$(date +%s)
ctest --test-dir "$build_dir" --output-on-failure -j "$(nproc)"
t3=$(date +%s)
echo "test.sh: set-up $((t1 - t0)) s, the rest of the build $((t2 - t1)) s, ctest $((t3 - t2)) s"
