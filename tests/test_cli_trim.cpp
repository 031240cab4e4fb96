// flightsim trim end to end: exit statuses, one-line errors, the interface's JSON keys.
#include <gtest/gtest.h>

#include "cli_runner.hpp"

namespace flightsim::testing {
namespace {

TEST(CliTrim, TableAndJson) {
  const CliResult table = RunCli("trim " + Data("b747-cruise.yaml"));
  ASSERT_EQ(table.status, 0) << table.err;
  EXPECT_NE(table.out.find("alpha"), std::string::npos);
  EXPECT_NE(table.out.find("throttle"), std::string::npos);
  const CliResult json = RunCli("trim " + Data("b747-cruise.yaml") + " --json");
  ASSERT_EQ(json.status, 0) << json.err;
  for (const char* key :
       {"\"aircraft\"", "\"condition\"", "\"altitude\"", "\"speed\"",     "\"mach\"",
        "\"density\"",  "\"gamma\"",     "\"trim\"",     "\"alpha\"",     "\"beta\"",
        "\"theta\"",    "\"phi\"",       "\"elevator\"", "\"aileron\"",   "\"rudder\"",
        "\"throttle\"", "\"thrust\"",    "\"residual\"", "\"turn_rate\"", "\"load_factor\""})
    EXPECT_NE(json.out.find(key), std::string::npos) << key;
  EXPECT_EQ(json.out.find('\n'), json.out.size() - 1);  // one document, one line
}

TEST(CliTrim, SameCommandTwiceIsByteIdentical) {
  const std::string args = "trim " + Data("b747-cruise.yaml") + " --bank 25 --json";
  EXPECT_EQ(RunCli(args).out, RunCli(args).out);
}

TEST(CliTrim, FlagsOverrideTheCondition) {
  const CliResult r =
      RunCli("trim " + Data("b747-cruise.yaml") + " --altitude 6000 --mach 0.6 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("\"altitude\": 6000"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"mach\": 0.6"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("\"density\": 0.3045"), std::string::npos) << r.out;  // override dropped
}

TEST(CliTrim, ErrorsAreOneLineWithTheInterfaceStatus) {
  const std::string b747 = Data("b747-cruise.yaml"), trim = "trim " + b747 + " ";
  const CliErrorCase cases[] = {
      {trim + "--load-factor 2", 2, "throttle"},
      {trim + "--speed 120", 2, "alpha_max"},
      {trim + "--speed 200 --mach 0.6", 1, "excludes"},
      {trim + "--bank 20 --sideslip 2", 1, "excludes"},
      {trim + "--altitude 30000", 1, "altitude must be in [0, 20000] m"},
      {trim + "--speed -10", 1, "speed must be > 0"},
      {trim + "--mach 1.3", 1, "Mach"},
      {trim + "--speed fast", 1, "--speed"},
      {"trim " + Data("b747-derivatives.yaml"), 1, "needs an `aerodynamics` block"},
      {"trim /nonexistent/plane.yaml", 1, "/nonexistent/plane.yaml"},
      {"trim", 1, "aircraft"},
      {"fly " + b747, 1, "unknown command 'fly'"},
  };
  for (const CliErrorCase& c : cases) ExpectCliError(c.args, c.status, c.message);
}

}  // namespace
}  // namespace flightsim::testing
