#!/usr/bin/env bash
# Builds flightsim with AddressSanitizer + UndefinedBehaviorSanitizer (and LeakSanitizer) in
# build-asan/ and runs the C++ and command-line tests there (the unit tests, the CLI runs of the
# end-to-end tests, the docs examples). Not here: the Python tests and the JSBSim harness's (a
# sanitized extension does not load into an unsanitized interpreter; they run once, in the
# release stage) and the install check (packaging, not memory).
# Fails on any sanitizer report: every report is also written to build-asan/sanitizer-reports/
# (log_path), so a report from a CLI child process whose stderr a test captured is not missed.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${FLIGHTSIM_ASAN_BUILD_DIR:-build-asan}
FLIGHTSIM_BUILD_DIR=$build_dir FLIGHTSIM_PYTHON=0 FLIGHTSIM_BUILD_TARGET=all \
  FLIGHTSIM_CMAKE_ARGS="-DFLIGHTSIM_SANITIZE=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFLIGHTSIM_BUILD_BENCH=OFF" \
  bash scripts/setup.sh
reports=$PWD/$build_dir/sanitizer-reports
rm -rf "$reports"
mkdir -p "$reports"
# exitcode 86/87: a sanitized process never exits 1 or 2, the statuses the tests expect.
export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1:exitcode=86:log_path=$reports/asan:detect_stack_use_after_return=1:check_initialization_order=1:strict_init_order=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:exitcode=87:log_path=$reports/ubsan"
export LSAN_OPTIONS="exitcode=86:log_path=$reports/lsan"
status=0
ctest --test-dir "$build_dir" --output-on-failure -j "$(nproc)" -E '^(python_tests|jsbsim_compare_tests|install_consumer)$' ||
  status=$?
if [ -n "$(ls -A "$reports")" ]; then
  echo "sanitize: sanitizer reports:"
  for f in "$reports"/*; do
    echo "== $f"
    cat "$f"
  done
  exit 1
fi
exit $status
