find_package(CLI11 2.1 REQUIRED CONFIG)
find_package(fmt 9 REQUIRED)

# The CLI's input/output plumbing (the output transaction, the signal-safe table of temporary
# files, printable messages, unit suffixes, the text of gnuplot scripts and the marks of its
# charts): a library of its own so the tests link it without the commands.
set(FLIGHTSIM_CLI_IO_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/fmt_compiled.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/output_file.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/plot_charts.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/plot_free_response.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/plot_script.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/printable.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/temporary_files.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/units.cpp)
add_library(flightsim_cli_io STATIC ${FLIGHTSIM_CLI_IO_SOURCES})
target_include_directories(flightsim_cli_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# fmt's headers only (not its shared library): fmt_compiled.cpp compiles its implementation once.
get_target_property(FLIGHTSIM_FMT_INCLUDE_DIRS fmt::fmt INTERFACE_INCLUDE_DIRECTORIES)
target_include_directories(flightsim_cli_io SYSTEM PUBLIC ${FLIGHTSIM_FMT_INCLUDE_DIRS})
target_link_libraries(flightsim_cli_io PUBLIC flightsim)
target_compile_options(flightsim_cli_io PRIVATE ${FLIGHTSIM_WARNINGS})

# One file per command; main.cpp only dispatches.
file(GLOB FLIGHTSIM_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM FLIGHTSIM_APP_SOURCES ${FLIGHTSIM_CLI_IO_SOURCES})
add_executable(flightsim_cli ${FLIGHTSIM_APP_SOURCES})
set_target_properties(flightsim_cli PROPERTIES OUTPUT_NAME flightsim
  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(flightsim_cli PRIVATE flightsim_cli_io flightsim CLI11::CLI11
  Threads::Threads)
# Compiled in unity batches of seven: every command file includes CLI11, whose header alone costs
# 7 s of CPU at -O3 (its validators' objects), and the analysis headers; once per batch instead
# of once per file takes the program from about 230 to 80 s of CPU (docs/architecture.md).
set_target_properties(flightsim_cli PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 7)
# For tests/CMakeLists.txt's cli_sources_as_one_unit (any two files may share a batch).
set(FLIGHTSIM_CLI_UNITY_SOURCES ${FLIGHTSIM_APP_SOURCES} PARENT_SCOPE)
flightsim_link_static_dependencies(flightsim_cli)
target_compile_options(flightsim_cli PRIVATE ${FLIGHTSIM_WARNINGS})
# `flightsim --version` prints the project's version (main.cpp only).
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/main.cpp PROPERTIES
  COMPILE_DEFINITIONS FLIGHTSIM_VERSION="${PROJECT_VERSION}")
install(TARGETS flightsim_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
