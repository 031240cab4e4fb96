// The one table of the CLI's words for the library's (flag_vocabulary.cpp): a
// ReferenceConditionError's field (FlagOfField) and a message's text (InCliWords) come out as
// the same flag, for every field a stability-derivative file refuses.
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "cli_runner.hpp"

namespace flightsim::testing {
namespace {

TEST(FlagVocabulary, EveryRefusedFieldNamesItsFlag) {
  const std::string file = " " + Data("b747-derivatives.yaml") + " ";
  // Flags given to `modes` (to `linearize` for --axes: modes takes the model's own), the flag
  // the message starts with (Condition::density is --altitude's too).
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--altitude 1000", "--altitude"},
      {"--mach 0.5", "--mach"},
      {"--speed 200", "--speed"},
      {"--eas 100", "--speed"},  // a true airspeed to the library
      {"--gamma 1", "--gamma"},
      {"--bank 10", "--bank"},
      {"--turn-rate 1", "--turn-rate"},
      {"--sideslip 1", "--sideslip"},
      {"--load-factor 2", "--load-factor"},
      {"--glide", "--glide"},
      {"--throttle 0.5", "--throttle"},
      {"--mass 1000", "--mass"},
      {"--cg 0.1", "--cg"},
      {"--cg 20%", "--cg"},
      {"--axes body", "--axes body"},
  };
  for (const auto& [flags, flag] : cases) {
    const std::string args = (flag == "--axes body" ? "linearize" : "modes") + file + flags;
    const CliResult r = RunCli(args);
    EXPECT_EQ(r.status, 1) << args;
    EXPECT_EQ(r.err.rfind("flightsim: " + flag + ": ", 0), 0u) << args << "\n" << r.err;
    EXPECT_EQ(r.err.find("::"), std::string::npos) << args << "\n" << r.err;  // no API field
  }
}

// --units (the tables' units) is listed by every command whose table prints a dimensional value
// (a length, a speed, a force, a mass), and by no other: check's errors are in the DAVE-ML file's
// own units.
TEST(FlagVocabulary, UnitsWhereATablePrintsADimensionalValue) {
  for (const char* command : {"trim", "linearize", "derivs", "modes", "sweep", "step", "impulse",
                              "doublet", "sim", "cg-sweep", "tf", "freq", "loop", "loads"}) {
    const CliResult help = RunCli(std::string(command) + " --help");
    EXPECT_EQ(help.status, 0) << command;
    EXPECT_NE(help.out.find("--units"), std::string::npos) << command << "\n" << help.out;
  }
  const CliResult check = RunCli("check --help");
  EXPECT_EQ(check.status, 0);
  EXPECT_NE(check.out.find("--json"), std::string::npos) << check.out;
  EXPECT_EQ(check.out.find("--units"), std::string::npos) << check.out;
}

}  // namespace
}  // namespace flightsim::testing
