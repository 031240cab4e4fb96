// Every input the fuzzer (fuzz/fuzz_aircraft_file.cpp) ever found a problem with, kept in
// tests/data/fuzz-regressions/: the loader must answer each with an InputError (one line naming
// the file) promptly, never loop, crash or throw anything else.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "flightsim/aircraft_file.hpp"
#include "flightsim/errors.hpp"

namespace flightsim::testing {
namespace {

const std::string kDir = std::string(FLIGHTSIM_TEST_DATA_DIR) + "/fuzz-regressions";

std::string MessageFor(const std::string& name) {
  try {
    LoadAircraft(kDir + "/" + name);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(FuzzRegressions, EveryFindingIsAnInputError) {
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kDir)) {
    SCOPED_TRACE(entry.path().string());
    ++files;
    // The loops found took minutes and gigabytes; one that came back would hit the test's
    // ctest timeout rather than a clock here (no test depends on the machine's speed).
    const std::string message = MessageFor(entry.path().filename().string());
    EXPECT_EQ(message.rfind(entry.path().string() + ":", 0), 0u) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
  EXPECT_GE(files, 4);  // the directory is really read
}

// yaml-cpp 0.7 LoadAll looped forever, allocating, on a token that cannot start a node.
TEST(FuzzRegressions, LoneCommaIsMalformedYaml) {
  EXPECT_NE(
      MessageFor("lone-comma.yaml").find("lone-comma.yaml:1:1: malformed YAML: unexpected ','"),
      std::string::npos);
  EXPECT_NE(MessageFor("comma-in-second-document.yaml")
                .find("comma-in-second-document.yaml:3:1: malformed YAML: unexpected ','"),
            std::string::npos);
}

// The fuzzer's navion variant also holds a NUL byte (line 18); the reader refuses the bytes
// YAML does not allow before it parses, so that is what is reported now, not the comma.
TEST(FuzzRegressions, NulByteIsNamedNotMisread) {
  EXPECT_NE(MessageFor("timeout-lone-comma-in-navion.yaml")
                .find("timeout-lone-comma-in-navion.yaml:18:23: malformed YAML: control "
                      "character \\x00 is not allowed in YAML"),
            std::string::npos)
      << MessageFor("timeout-lone-comma-in-navion.yaml");
}

// yaml-cpp's depth guard throws with the message "bad file"; the reader's own depth cap (32)
// now stops such a file first, and says so.
TEST(FuzzRegressions, DeepNestingSaysSo) {
  EXPECT_NE(
      MessageFor("deep-flow-nesting.yaml").find("malformed YAML: collections nested too deeply"),
      std::string::npos);
}

}  // namespace
}  // namespace flightsim::testing
