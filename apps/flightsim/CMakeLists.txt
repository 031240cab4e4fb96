find_package(CLI11 2.1 REQUIRED CONFIG)
find_package(fmt 9 REQUIRED)

# The CLI's input/output plumbing (the output transaction, the signal-safe table of temporary
# files, printable messages, unit suffixes, the text of gnuplot scripts and the marks of its
# charts): a library of its own so the tests link it without the commands.
set(FLIGHTSIM_CLI_IO_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/output_file.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/plot_charts.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/plot_free_response.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/plot_script.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/printable.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/temporary_files.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/units.cpp)
add_library(flightsim_cli_io STATIC ${FLIGHTSIM_CLI_IO_SOURCES})
target_include_directories(flightsim_cli_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(flightsim_cli_io PUBLIC flightsim PRIVATE fmt::fmt-header-only)
target_compile_options(flightsim_cli_io PRIVATE ${FLIGHTSIM_WARNINGS})

# One file per command; main.cpp only dispatches.
file(GLOB FLIGHTSIM_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM FLIGHTSIM_APP_SOURCES ${FLIGHTSIM_CLI_IO_SOURCES})
add_executable(flightsim_cli ${FLIGHTSIM_APP_SOURCES})
set_target_properties(flightsim_cli PROPERTIES OUTPUT_NAME flightsim
  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
# fmt header-only: one shared object fewer to load (Debian ships no libfmt.a).
target_link_libraries(flightsim_cli PRIVATE flightsim_cli_io flightsim CLI11::CLI11
  fmt::fmt-header-only Threads::Threads)
flightsim_link_static_dependencies(flightsim_cli)
target_compile_options(flightsim_cli PRIVATE ${FLIGHTSIM_WARNINGS})
# `flightsim --version` prints the project's version (main.cpp only).
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/main.cpp PROPERTIES
  COMPILE_DEFINITIONS FLIGHTSIM_VERSION="${PROJECT_VERSION}")
install(TARGETS flightsim_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
