find_package(GTest 1.12 REQUIRED CONFIG)
include(GoogleTest)

# One test binary over every tests/test_*.cpp; the CLI tests run the real flightsim executable.
file(GLOB FLIGHTSIM_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(flightsim_tests ${FLIGHTSIM_TEST_SOURCES})
# SUNDIALS directly too: the step polynomial is tested against a bare CVODE run.
target_link_libraries(flightsim_tests PRIVATE flightsim flightsim_cli_io Ceres::ceres GTest::gtest GTest::gtest_main
  SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunmatrixdense SUNDIALS::sunlinsoldense)
target_compile_options(flightsim_tests PRIVATE ${FLIGHTSIM_WARNINGS})
target_compile_definitions(flightsim_tests PRIVATE
  FLIGHTSIM_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
  FLIGHTSIM_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  FLIGHTSIM_EXE="$<TARGET_FILE:flightsim_cli>")
add_dependencies(flightsim_tests flightsim_cli)
gtest_discover_tests(flightsim_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# The library is consumable: install it into a scratch prefix and build a tiny consumer with
# find_package(flightsim).
add_test(NAME install_consumer
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer_work
    -DGENERATOR=${CMAKE_GENERATOR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.cmake)
set_tests_properties(install_consumer PROPERTIES TIMEOUT 600)

# The manual cannot drift: every example block and every comparison with the course notes in
# README.md and docs/**/*.md is re-run against this build's flightsim (scripts/check_docs.py),
# and a self-test proves the checker fails on a wrong page.
find_package(Python3 3.8 REQUIRED COMPONENTS Interpreter)
add_test(NAME docs_examples
  COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/scripts/check_docs.py --check
    --root ${PROJECT_SOURCE_DIR} --binary $<TARGET_FILE:flightsim_cli>)
add_test(NAME docs_checker_selftest
  COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/scripts/test_check_docs.py
    $<TARGET_FILE:flightsim_cli>
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(docs_examples docs_checker_selftest PROPERTIES TIMEOUT 600)
# The layers of tests/layers.txt hold for every include of include/, src/ and apps/ (no lower
# layer includes a higher one, no include cycle, no library file includes apps/); the self-test
# proves each rule fails on a tree made to break it.
add_test(NAME check_layers
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py
          --root ${PROJECT_SOURCE_DIR})
add_test(NAME check_layers_self_test
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.py --self-test)

# The Python module (python/): its pytest suite in the .venv that scripts/setup.sh makes, checked
# against this build's flightsim command line. Skipped only where there is no .venv.
add_test(NAME python_tests
  COMMAND /bin/sh ${PROJECT_SOURCE_DIR}/python/tests/run.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(python_tests PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600
  ENVIRONMENT "FLIGHTSIM_EXE=$<TARGET_FILE:flightsim_cli>")

# The JSBSim comparison harness (tools/jsbsim_compare.py, docs/jsbsim-fleet.md): its pytest
# suite in the .venv, against JSBSim itself (the pinned jsbsim package), with this build's
# flightsim for the loads compared at JSBSim's states. Skipped only where the .venv has no jsbsim.
add_test(NAME jsbsim_compare_tests
  COMMAND /bin/sh ${PROJECT_SOURCE_DIR}/tools/tests/run.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(jsbsim_compare_tests PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600
  ENVIRONMENT "FLIGHTSIM_EXE=$<TARGET_FILE:flightsim_cli>")

# The program's command files are compiled in unity batches (apps/flightsim/CMakeLists.txt), and
# which files share a batch follows from the file list: this test compiles them all as one unit
# (syntax only), so two files' private names can never meet in some later batch.
set(FLIGHTSIM_CLI_ONE_UNIT "")
foreach(source IN LISTS FLIGHTSIM_CLI_UNITY_SOURCES)
  string(APPEND FLIGHTSIM_CLI_ONE_UNIT "#include \"${source}\"\n")
endforeach()
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/cli_as_one_unit.cpp
     CONTENT "${FLIGHTSIM_CLI_ONE_UNIT}")
add_test(NAME cli_sources_as_one_unit
         COMMAND ${CMAKE_CXX_COMPILER} -std=c++17 -fsyntax-only -Wall -Wextra
                 -DFLIGHTSIM_VERSION="0"
                 "-I$<JOIN:$<FILTER:$<TARGET_PROPERTY:flightsim_cli,INCLUDE_DIRECTORIES>,EXCLUDE,^/usr/include$>,;-I>"
                 ${CMAKE_CURRENT_BINARY_DIR}/cli_as_one_unit.cpp
         COMMAND_EXPAND_LISTS)
