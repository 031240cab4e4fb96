// flightsim loop --spec end to end: the table and JSON of the example specs, the nonlinear CSV,
// one-line errors with exit status 1 and nothing on stdout, and every loop flag with --spec:
// an error naming both where it has no effect, working where it has one.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>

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
                 "/nonexistent.yaml: cannot read the loop spec file: No such file or directory");
  // Without --spec, --input and --pid stay required, with CLI11's words.
  ExpectCliError("loop " + Data("b747-cruise.yaml") + " --output theta --pid 1,0,0", 1,
                 "--input is required");
}

// The one loop's design, reference, regulator view, frequency data and root locus: the spec
// file describes the loop, so each is an error naming the flag and --spec (none is ignored).
TEST(CliLoopSpec, FlagsWithNoEffectAreErrors) {
  for (const char* flag :
       {"--sensor-x 10", "--derivative-filter 0.02", "--derivative-on measurement",
        "--proportional-on measurement", "--sensor-gain 2", "--sensor-lag 0.1", "--washout 1",
        "--actuator-lag 0.1", "--sign 1", "--reference 2", "--disturbance gust",
        "--disturbance noise --disturbance-amplitude 2", "--wmin 0.01", "--wmax 10", "--points 50",
        "--locus 0:2"}) {
    const std::string name = std::string(flag).substr(0, std::string(flag).find(' '));
    ExpectCliError(kPitch + " " + flag, 1, name + ": has no effect with --spec");
  }
  // Only the nonlinear run has a duration and a sample rate, and only it a CSV and a picture.
  ExpectCliError(kPitch + " --duration 5", 1, "--duration: with --spec, only with --nonlinear");
  ExpectCliError(kPitch + " --rate 50", 1, "--rate: with --spec, only with --nonlinear");
  ExpectCliError(kPitch + " --plot x.svg", 1, "--plot: with --spec, only with --nonlinear");
  ExpectCliError(kPitch + " --nonlinear --csv - --json", 1,
                 "--csv -, --plot - and --json all write on stdout: choose one");
}

// The flags that act with a spec: the flight condition (another trim, other poles), --json,
// --nonlinear with --duration, --rate, --csv and --plot.
TEST(CliLoopSpec, FlagsThatActKeepWorking) {
  const CliResult base = RunCli(kPitch), slower = RunCli(kPitch + " --speed 200");
  ASSERT_EQ(base.status, 0) << base.err;
  ASSERT_EQ(slower.status, 0) << slower.err;
  EXPECT_NE(base.out, slower.out);
  const CliResult json = RunCli(kLateral + " --nonlinear --duration 1 --rate 4 --json");
  ASSERT_EQ(json.status, 0) << json.err;
  EXPECT_NE(json.out.find("\"duration\": 1"), std::string::npos) << json.out;
  EXPECT_NE(json.out.find("\"final_outputs\": {\"phi\""), std::string::npos) << json.out;
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) GTEST_SKIP() << "no gnuplot";
  const std::string svg = ::testing::TempDir() + "loop_spec_nonlinear.svg";
  std::remove(svg.c_str());
  const CliResult plot = RunCli(kLateral + " --nonlinear --duration 2 --plot " + svg);
  ASSERT_EQ(plot.status, 0) << plot.err;
  EXPECT_NE(plot.out.find("nonlinear  closed loop 2 s from trim"), std::string::npos) << plot.out;
  const std::string picture = ReadAll(svg);
  for (const char* text :
       {"nonlinear closed loop of the spec", "controls applied", ">aileron<", ">rudder<", ">phi<"})
    EXPECT_NE(picture.find(text), std::string::npos) << text;
  std::remove(svg.c_str());
}

}  // namespace
}  // namespace flightsim::testing
