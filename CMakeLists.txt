cmake_minimum_required(VERSION 3.20)
project(flightsim VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FLIGHTSIM_BUILD_TESTS "Build the test suite" ON)
option(FLIGHTSIM_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(FLIGHTSIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FLIGHTSIM_FUZZ "Build the libFuzzer target (needs clang)" OFF)
# Executables link the heavy dependencies' static archives (cmake/StaticDependencies.cmake):
# a short process no longer spends most of its time in the dynamic loader.
if(FLIGHTSIM_SANITIZE OR FLIGHTSIM_FUZZ)
  set(_static_deps_default OFF)
else()
  set(_static_deps_default ON)
endif()
option(FLIGHTSIM_STATIC_DEPS "Link executables against the dependencies' static archives"
       ${_static_deps_default})

if(FLIGHTSIM_SANITIZE)
  # -O1 (AddressSanitizer's recommended level) and line tables only (-g1: enough for the reports'
  # file:line): the sanitizer build is CI's longest stage, and -O2 -g costs it minutes.
  set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O1 -g1 -DNDEBUG")
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(SUNDIALS 6.4 REQUIRED COMPONENTS cvode nvecserial sunmatrixdense sunlinsoldense)
find_package(Ceres 2.1 REQUIRED)
find_package(yaml-cpp 0.7 REQUIRED)
find_package(EXPAT 2.2 REQUIRED)
find_package(Threads REQUIRED)
include(${PROJECT_SOURCE_DIR}/cmake/StaticDependencies.cmake)

include(GNUInstallDirs)

# The warnings of every target of the project. Aggregates here are brace-initialized by their
# leading members and rely on default member initializers for the rest (Plot{title, panels},
# TrimRequest{...}): GCC 12's -Wmissing-field-initializers flags exactly that idiom, so it is off.
set(FLIGHTSIM_WARNINGS -Wall -Wextra)

# The library: physics headers in include/flightsim, each heavy dependency in one src/ file.
file(GLOB FLIGHTSIM_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/*.cpp)
add_library(flightsim ${FLIGHTSIM_SOURCES})
add_library(flightsim::flightsim ALIAS flightsim)
target_include_directories(flightsim PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(flightsim
  PUBLIC Eigen3::Eigen
  PRIVATE Ceres::ceres yaml-cpp EXPAT::EXPAT SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunmatrixdense
          SUNDIALS::sunlinsoldense Threads::Threads)
target_compile_options(flightsim PRIVATE ${FLIGHTSIM_WARNINGS})
if(FLIGHTSIM_SANITIZE)
  # A sanitized static library needs the sanitizer runtimes wherever it is linked, also in an
  # installed consumer (tests/consumer).
  target_link_options(flightsim INTERFACE -fsanitize=address,undefined)
endif()
set_target_properties(flightsim PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_subdirectory(apps/flightsim)

if(FLIGHTSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  # The example programs of docs/library.md, built and run as ctests so they cannot rot.
  add_subdirectory(examples)
endif()
if(FLIGHTSIM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(FLIGHTSIM_FUZZ)
  add_subdirectory(fuzz)
endif()

# Install rules and the exported package: find_package(flightsim) + flightsim::flightsim.
include(CMakePackageConfigHelpers)
install(TARGETS flightsim EXPORT flightsimTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/flightsim DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT flightsimTargets NAMESPACE flightsim::
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/flightsim)
# The same package from the build tree (flightsimConfig.cmake below sits beside it): the Python
# module's build links this build's library instead of compiling src/ a second time.
export(EXPORT flightsimTargets NAMESPACE flightsim:: FILE ${PROJECT_BINARY_DIR}/flightsimTargets.cmake)
configure_package_config_file(cmake/flightsimConfig.cmake.in
  ${PROJECT_BINARY_DIR}/flightsimConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/flightsim)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/flightsimConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/flightsimConfig.cmake
  ${PROJECT_BINARY_DIR}/flightsimConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/flightsim)
install(DIRECTORY data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/flightsim FILES_MATCHING PATTERN "*.yaml")
