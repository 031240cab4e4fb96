// Aircraft files: the YAML reader's node and depth caps, and aliases within them.
#include <gtest/gtest.h>

#include <string>

#include "aircraft_file_fixtures.hpp"
#include "cli_runner.hpp"
#include "flightsim/aircraft.hpp"
#include "flightsim/aircraft_file.hpp"
#include "flightsim/errors.hpp"

namespace flightsim {
namespace {

using testing::kDerivs;
using testing::kHead;
using testing::Replace;

// The node and depth caps (issue 15 item 5): before them a 16 MB flow list took 17 s and
// 3.8 GB, a 1.2-million-key map 6.5 s and 1.1 GB, before the error. Here the same shapes at
// 1 MB: the reader stops at the first node past the cap, which the message's position proves
// (a full parse would fail, if at all, at the end of the file), with no clock involved.
std::string Refusal(const std::string& text) {
  try {
    ParseAircraft(text, "t.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(AircraftFile, HugeFlowListStopsAtTheNodeCap) {
  std::string text = "name: t\nmass: [0";
  while (text.size() < (1u << 20)) text += ", 0";
  text += "]\n";
  const std::string message = Refusal(text);
  EXPECT_NE(message.find("YAML too large: more than 20000 nodes"), std::string::npos) << message;
  // The 20,001st node is the list's 19,996th element (the root map, `name`, `t`, `mass` and the
  // list are the first five nodes), at column 8 + 3 * 19,995 of line 2: 60 kB into 1 MB.
  EXPECT_EQ(message.rfind("t.yaml:2:" + std::to_string(8 + 3 * 19995) + ":", 0), 0u) << message;
}

TEST(AircraftFile, HugeMapStopsAtTheNodeCap) {
  std::string text;
  for (int i = 0; text.size() < (1u << 20); ++i) text += "k" + std::to_string(i) + ": 0\n";
  // Line 10,000 of about 110,000: the 20,001st node is its key.
  const std::string message = Refusal(text);
  EXPECT_EQ(message.rfind("t.yaml:10000:8: YAML too large: more than 20000 nodes", 0), 0u)
      << message;
}

// The root map is level 1, so the 32nd '[' (column 6 + 32) is the 33rd level.
TEST(AircraftFile, DeepNestingStopsAtTheDepthCap) {
  const std::string text = "name: " + std::string(40, '[') + std::string(40, ']') + "\n";
  EXPECT_NE(Refusal(text).find("t.yaml:1:38: malformed YAML: collections nested too deeply "
                               "(more than 32 levels; an aircraft file nests 4)"),
            std::string::npos);
}

// Aliases share the node they name: a "billion laughs" file stays within the node cap.
TEST(AircraftFile, AliasesAreTheNodeTheyName) {
  const std::string text = Replace(kHead, "mass: 1000", "mass: &m 1000\nsource: *m") + kDerivs;
  const LoadedAircraft loaded = ParseAircraft(text, "t.yaml");
  EXPECT_EQ(loaded.aircraft.source, "1000");
  EXPECT_DOUBLE_EQ(loaded.aircraft.mass, 1000.0);
}
}  // namespace
}  // namespace flightsim
