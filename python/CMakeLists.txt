# The Python extension flightsim._flightsim, built by scikit-build-core (pyproject.toml).
#
# It links the flightsim library of a build of the repository: scripts/setup.sh passes
# FLIGHTSIM_LIBRARY_DIR, the build directory that has just built the library and the command line
# (its build-tree package, flightsimConfig.cmake), so src/ is compiled once for both and a change
# under src/ relinks the module. Without it (`pip install ./python` on its own) the repository
# root is added as a subdirectory (EXCLUDE_FROM_ALL, tests and benchmarks off) and only the
# library target and this module are compiled, with the same flags.
cmake_minimum_required(VERSION 3.20)
project(flightsim_python LANGUAGES CXX)

set(FLIGHTSIM_LIBRARY_DIR "" CACHE PATH "A flightsim build directory whose library to link")
if(FLIGHTSIM_LIBRARY_DIR)
  find_package(flightsim CONFIG REQUIRED PATHS ${FLIGHTSIM_LIBRARY_DIR} NO_DEFAULT_PATH)
else()
  set(FLIGHTSIM_BUILD_TESTS OFF)
  set(FLIGHTSIM_BUILD_BENCH OFF)
  add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/.. flightsim EXCLUDE_FROM_ALL)
endif()

# pybind11 from Debian (pybind11-dev), on the interpreter scikit-build-core runs.
set(PYBIND11_FINDPYTHON ON)
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 REQUIRED CONFIG)

pybind11_add_module(_flightsim src/module.cpp src/bind_aircraft.cpp src/bind_analyses.cpp
  src/bind_bench.cpp src/bind_mode.cpp src/bind_operating_point.cpp src/convert.cpp
  src/pipeline.cpp)
target_link_libraries(_flightsim PRIVATE flightsim::flightsim)
target_compile_options(_flightsim PRIVATE -Wall -Wextra)
target_compile_features(_flightsim PRIVATE cxx_std_17)

# Only this component goes into the wheel (the library's own install rules stay out).
install(TARGETS _flightsim LIBRARY DESTINATION flightsim COMPONENT python)
