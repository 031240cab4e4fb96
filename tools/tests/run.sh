#!/bin/sh
# The harness tests (tools/tests) in the project's .venv, for a ctest entry such as
#   add_test(NAME jsbsim_compare_tests COMMAND /bin/sh ${PROJECT_SOURCE_DIR}/tools/tests/run.sh
#            ${PROJECT_SOURCE_DIR})
#   set_tests_properties(jsbsim_compare_tests PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
# Usage: run.sh ROOT [PYTHON]. Exit 77 (ctest's skip) where that Python has no jsbsim package.
root=$1
py=${2:-$root/.venv/bin/python}
if ! "$py" -c "import jsbsim, pytest" 2>/dev/null; then
  echo "jsbsim_compare_tests: skipped: $py has no jsbsim or pytest (python/requirements.txt pins them)"
  exit 77
fi
exec "$py" -m pytest -q -p no:cacheprovider "$root/tools/tests"
