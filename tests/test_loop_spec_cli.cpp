// flightsim loop --spec end to end: the table and JSON of the example specs, the nonlinear CSV,
// and one-line errors with exit status 1 and nothing on stdout.
#include <gtest/gtest.h>

#include "cli_runner.hpp"

namespace flightsim::testing {
namespace {

const std::string kPitch =
    "loop " + Data("b747-cruise.yaml") + " --spec " + Data("loops/b747-pitch-attitude.yaml");
const std::string kLateral =
    "loop " + Data("b747-cruise.yaml") + " --spec " + Data("loops/b747-yaw-damper-roll-hold.yaml");

TEST(CliLoopSpec, TableOfTheExamples) {
  for (const std::string& args : {kPitch, kLateral}) {
    const CliResult r = RunCli(args);
    ASSERT_EQ(r.status, 0) << r.err;
    for (const char* text : {"closed loop  STABLE", "generalized Nyquist  det(I + F H)",
                             "Z = N + P = 0 (0 closed-loop poles", "loop margins", "DC gains G_yr"})
      EXPECT_NE(r.out.find(text), std::string::npos) << text << "\n" << r.out;
  }
  EXPECT_NE(RunCli(kPitch).out.find("z theta"), std::string::npos);
  EXPECT_NE(RunCli(kLateral).out.find("dutch_roll"), std::string::npos);
}

TEST(CliLoopSpec, JsonHasTheClosedLoopMatrices) {
  const CliResult r = RunCli(kPitch + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* key : {"\"closed_loop\": {\"stable\": true", "\"poles\"", "\"mode\"", "\"A\"",
                          "\"B\"", "\"C\"", "\"D\"", "\"nyquist\"", "\"loops\"",
                          "\"at\": \"z theta\"", "\"dc_gains\"", "\"G_yr\"", "\"G_yg\""})
    EXPECT_NE(r.out.find(key), std::string::npos) << key;
  EXPECT_EQ(r.out.find('\n'), r.out.size() - 1);  // one document, one line
}

TEST(CliLoopSpec, NonlinearCsv) {
  const CliResult r = RunCli(kPitch + " --nonlinear --duration 2 --rate 10 --csv -");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string header = r.out.substr(0, r.out.find('\n'));
  for (const char* col : {"y_q", "y_theta", "command_elevator", "saturated"})
    EXPECT_NE(header.find(col), std::string::npos) << col << "\n" << header;
  EXPECT_EQ(ParseCsv(r.out).size(), 21u);  // t = 0, 0.1, ..., 2 s
}

TEST(CliLoopSpec, BadInputIsOneLineAndExitOne) {
  ExpectCliError(kPitch + " --input elevator", 1, "--input excludes --spec");
  ExpectCliError(kPitch + " --csv x.csv", 1, "--csv: with --spec, only with --nonlinear");
  ExpectCliError("loop " + Data("b747-cruise.yaml") + " --spec " + Data("b747-cruise.yaml"), 1,
                 "b747-cruise.yaml:");
  ExpectCliError("loop " + Data("b747-cruise.yaml") + " --spec /nonexistent.yaml", 1,
                 "cannot read loop spec file '/nonexistent.yaml'");
  // Without --spec, --input and --pid stay required, with CLI11's words.
  ExpectCliError("loop " + Data("b747-cruise.yaml") + " --output theta --pid 1,0,0", 1,
                 "--input is required");
}

}  // namespace
}  // namespace flightsim::testing
