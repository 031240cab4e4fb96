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
  const std::string file = " " + Data("b747-derivatives.yaml");
  // Flag given, the flag the message starts with (Condition::density is --altitude's too).
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"modes" + file + " --altitude 1000", "--altitude"},
      {"modes" + file + " --mach 0.5", "--mach"},
      {"modes" + file + " --speed 200", "--speed"},
      {"modes" + file + " --eas 100", "--speed"},  // a true airspeed to the library
      {"modes" + file + " --gamma 1", "--gamma"},
      {"modes" + file + " --bank 10", "--bank"},
      {"modes" + file + " --turn-rate 1", "--turn-rate"},
      {"modes" + file + " --sideslip 1", "--sideslip"},
      {"modes" + file + " --load-factor 2", "--load-factor"},
      {"modes" + file + " --glide", "--glide"},
      {"modes" + file + " --throttle 0.5", "--throttle"},
      {"modes" + file + " --mass 1000", "--mass"},
      {"modes" + file + " --cg 0.1", "--cg"},
      {"modes" + file + " --cg 20%", "--cg"},
      {"linearize" + file + " --axes body", "--axes body"},  // modes takes the model's own
  };
  for (const auto& [args, flag] : cases) {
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
                              "doublet", "sim", "cg-sweep", "tf", "freq", "loop"}) {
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
