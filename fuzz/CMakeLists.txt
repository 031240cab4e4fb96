# libFuzzer target over the aircraft-file loader (configure with clang and -DFLIGHTSIM_FUZZ=ON;
# scripts/fuzz.sh does it). The loader's source is compiled here with coverage instrumentation
# and ASan + UBSan; yaml-cpp is Debian's (not instrumented, but its memory errors are still
# caught by ASan's interceptors and its recursion by ASan's stack check).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "FLIGHTSIM_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
endif()

# The aircraft-file target: the loader layer of tests/layers.txt, taken by name so that a new
# loader file is fuzzed without a list to forget — the aircraft file's reader, schema, block
# readers and resolve step (aircraft_*), the YAML reader, the XML model readers (DAVE-ML,
# JSBSim, and their element tree) and the input-file reader — and what the resolve step calls:
# the from_configuration fill (configuration.cpp) and the derivative tables it fills
# (derivatives.cpp). No trim, no linearization, no modal analysis, no Ceres, no CVODE
# (tests/layers.txt keeps it so).
file(GLOB FUZZ_LOADER_SOURCES CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/src/aircraft_*.cpp ${PROJECT_SOURCE_DIR}/src/yaml_reader.cpp
  ${PROJECT_SOURCE_DIR}/src/daveml*.cpp ${PROJECT_SOURCE_DIR}/src/jsbsim_*.cpp
  ${PROJECT_SOURCE_DIR}/src/xml_tree.cpp ${PROJECT_SOURCE_DIR}/src/input_file.cpp)
set(FUZZ_LOADER_NEEDS
  ${PROJECT_SOURCE_DIR}/src/configuration.cpp ${PROJECT_SOURCE_DIR}/src/derivatives.cpp)
add_executable(fuzz_aircraft_file fuzz_aircraft_file.cpp ${FUZZ_LOADER_SOURCES}
  ${FUZZ_LOADER_NEEDS})
target_include_directories(fuzz_aircraft_file PRIVATE ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(fuzz_aircraft_file PRIVATE Eigen3::Eigen yaml-cpp EXPAT::EXPAT)
target_compile_options(fuzz_aircraft_file PRIVATE ${FLIGHTSIM_WARNINGS} -g
  -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
target_link_options(fuzz_aircraft_file PRIVATE -fsanitize=fuzzer,address,undefined)

# libFuzzer target over the inputs-CSV parser (sim --inputs FILE): src/inputs.cpp (and the file
# reader it links), with
# the same instrumentation.
add_executable(fuzz_inputs fuzz_inputs.cpp ${PROJECT_SOURCE_DIR}/src/inputs.cpp
  ${PROJECT_SOURCE_DIR}/src/input_file.cpp)
target_include_directories(fuzz_inputs PRIVATE ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(fuzz_inputs PRIVATE Eigen3::Eigen)
target_compile_options(fuzz_inputs PRIVATE ${FLIGHTSIM_WARNINGS} -g
  -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
target_link_options(fuzz_inputs PRIVATE -fsanitize=fuzzer,address,undefined)

# libFuzzer target over the DAVE-ML reader (flightsim check FILE.dml): src/daveml*.cpp with the
# same instrumentation; Debian's expat (not instrumented, as yaml-cpp above).
find_package(EXPAT 2.2 REQUIRED)
file(GLOB FUZZ_DAVEML_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/daveml*.cpp)
add_executable(fuzz_daveml fuzz_daveml.cpp ${FUZZ_DAVEML_SOURCES}
  ${PROJECT_SOURCE_DIR}/src/xml_tree.cpp ${PROJECT_SOURCE_DIR}/src/input_file.cpp)
target_include_directories(fuzz_daveml PRIVATE ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(fuzz_daveml PRIVATE EXPAT::EXPAT)
target_compile_options(fuzz_daveml PRIVATE ${FLIGHTSIM_WARNINGS} -g
  -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
target_link_options(fuzz_daveml PRIVATE -fsanitize=fuzzer,address,undefined)
