// flightsim loop's designer options end to end: the root locus's JSON and its crossing at the
// gain margin, the regulator view's JSON, the mode of each closed-loop pole, and one-line
// errors (exit 1, nothing on stdout) for the options' bad forms and combinations.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "cli_runner.hpp"

namespace flightsim::testing {
namespace {

const std::string kPitch = " --input elevator --output theta --pid -2,-0.5,-1 --actuator-lag 0.1";

// The number after `key` in `json` (the first occurrence).
double NumberAfter(const std::string& json, const std::string& key) {
  const std::size_t at = json.find(key);
  EXPECT_NE(at, std::string::npos) << key;
  return at == std::string::npos ? NAN : std::stod(json.substr(at + key.size()));
}

TEST(CliLoopDesign, LocusJsonCrossesAtTheGainMargin) {
  const CliResult loop = RunCli("loop " + Data("b747-cruise.yaml") + kPitch + " --json");
  ASSERT_EQ(loop.status, 0) << loop.err;
  const double gm = NumberAfter(loop.out, "\"gain_margin_db\": ");
  const CliResult r =
      RunCli("loop " + Data("b747-cruise.yaml") + kPitch + " --locus 0:100:21 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* key : {"\"locus\"", "\"gains\"", "\"branches\"", "\"mode\"", "\"crossings\"",
                          "\"into_right_half_plane\": true"})
    EXPECT_NE(r.out.find(key), std::string::npos) << key;
  // The JSON prints 12 significant digits: 1e-9 relative is the locus's own bisection.
  EXPECT_NEAR(NumberAfter(r.out, "\"crossings\": [{\"gain\": ") / std::pow(10.0, gm / 20.0), 1.0,
              1e-8);
}

TEST(CliLoopDesign, RegulatorJsonAndNamedPoles) {
  const CliResult r = RunCli("loop " + Data("b747-cruise.yaml") +
                             " --input rudder --output r --pid -2,0,0 --washout 3 "
                             "--actuator-lag 0.1 --disturbance gust --json");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* key : {"\"disturbance\": {\"kind\": \"gust\"", "\"peak\"", "\"peak_time\"",
                          "\"recovery_time\"", "\"residual\"", "\"mode\": \"dutch_roll\"",
                          "\"mode\": \"actuator\"", "\"mode\": \"spiral\""})
    EXPECT_NE(r.out.find(key), std::string::npos) << key;
  EXPECT_EQ(r.out.find("\"step\""), std::string::npos);  // no reference, no step
}

TEST(CliLoopDesign, BadOptionsAreOneLineAndExitOne) {
  for (const std::string& args :
       {kPitch + " --locus 5:1", kPitch + " --locus 0:1:1", kPitch + " --locus 0:x",
        kPitch + " --locus 0:10:2.5", kPitch + " --locus 0:10 --nonlinear",
        kPitch + " --locus 0:10 --csv x.csv", kPitch + " --disturbance wind",
        kPitch + " --disturbance gust --reference 2", kPitch + " --disturbance-amplitude 2",
        kPitch + " --derivative-on reference",
        std::string(" --input elevator --output theta --pid -2,0,0 --proportional-on "
                    "measurement")}) {
    const CliResult r = RunCli("loop " + Data("b747-cruise.yaml") + args);
    EXPECT_EQ(r.status, 1) << args;
    EXPECT_TRUE(r.out.empty()) << args;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << args << ": " << r.err;
  }
}

}  // namespace
}  // namespace flightsim::testing
