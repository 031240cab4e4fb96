#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, ASan + UBSan) in build-fuzz/ and runs them one after the
# other within one time budget, split between them: fuzz/fuzz_aircraft_file.cpp (the aircraft-
# file loader), seeded with data/*.yaml, the bad-input fixtures and every input it ever found
# (tests/data/fuzz-regressions/); and fuzz/fuzz_inputs.cpp (the inputs-CSV parser of
# `sim --inputs`), seeded with fuzz/inputs-seeds/, the bad-input fixtures and its findings
# (tests/data/fuzz-inputs-regressions/); and fuzz/fuzz_daveml.cpp (the DAVE-ML reader of
# `check`), seeded with data/*.dml, tests/data/daveml/ and its findings
# (tests/data/fuzz-daveml-regressions/). Usage: scripts/fuzz.sh [SECONDS] (default 120, at
# least 3: a third, rounded down, to the DAVE-ML reader; of the rest half, rounded up, to the
# aircraft file and the remainder to the inputs CSV). Fails on a
# crash, a hang (> 5 s per input), a leak or any sanitizer report; the input that did it is left
# in build-fuzz/findings/ (add it to the target's regressions directory).
# libomp-14-dev: SUNDIALS' CMake package asks for OpenMP, which clang finds only with it.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-120}
if ! [[ $seconds =~ ^[0-9]+$ ]] || [ "$seconds" -lt 3 ]; then
  echo "fuzz.sh: SECONDS must be a whole number >= 3 (split between three targets), got '$seconds'" >&2
  exit 1
fi
daveml_seconds=$((seconds / 3))
aircraft_seconds=$(((seconds - daveml_seconds + 1) / 2))
inputs_seconds=$((seconds - daveml_seconds - aircraft_seconds))
build_dir=${FLIGHTSIM_FUZZ_BUILD_DIR:-build-fuzz}
FLIGHTSIM_EXTRA_PACKAGES="clang libclang-rt-14-dev libomp-14-dev" FLIGHTSIM_BUILD_DIR=$build_dir FLIGHTSIM_PYTHON=0 \
  FLIGHTSIM_CMAKE_ARGS="-DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFLIGHTSIM_FUZZ=ON -DFLIGHTSIM_BUILD_TESTS=OFF -DFLIGHTSIM_BUILD_BENCH=OFF" \
  FLIGHTSIM_BUILD_TARGET=fuzz_aircraft_file bash scripts/setup.sh
cmake --build "$build_dir" -j "$(nproc)" --target fuzz_inputs fuzz_daveml
findings=$build_dir/findings
mkdir -p "$build_dir/corpus" "$build_dir/corpus-inputs" "$build_dir/corpus-daveml" "$findings"
export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
# New inputs go to the corpus directories in build-fuzz/; the seed directories are only read.
"$build_dir/fuzz/fuzz_aircraft_file" -max_total_time="$aircraft_seconds" -timeout=5 \
  -rss_limit_mb=2048 -max_len=65536 -dict=fuzz/aircraft.dict -artifact_prefix="$findings/" \
  -print_final_stats=1 "$build_dir/corpus" data tests/data/bad tests/data/fuzz-regressions
# -max_len past the 64 KiB line cap, so the fuzzer can reach it.
inputs_seeds=(fuzz/inputs-seeds tests/data/bad)
[ -d tests/data/fuzz-inputs-regressions ] && inputs_seeds+=(tests/data/fuzz-inputs-regressions)
"$build_dir/fuzz/fuzz_inputs" -max_total_time="$inputs_seconds" -timeout=5 -rss_limit_mb=2048 \
  -max_len=70000 -dict=fuzz/inputs.dict -artifact_prefix="$findings/inputs-" \
  -print_final_stats=1 "$build_dir/corpus-inputs" "${inputs_seeds[@]}"
# libFuzzer takes seed directories, not files: the shipped models are copied into one.
mkdir -p "$build_dir/seeds-daveml"
cp data/*.dml "$build_dir/seeds-daveml/"
daveml_seeds=("$build_dir/seeds-daveml" tests/data/daveml)
[ -d tests/data/fuzz-daveml-regressions ] && daveml_seeds+=(tests/data/fuzz-daveml-regressions)
"$build_dir/fuzz/fuzz_daveml" -max_total_time="$daveml_seconds" -timeout=5 -rss_limit_mb=2048 \
  -max_len=200000 -dict=fuzz/daveml.dict -artifact_prefix="$findings/daveml-" \
  -print_final_stats=1 "$build_dir/corpus-daveml" "${daveml_seeds[@]}"
