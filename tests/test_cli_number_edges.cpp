// Numbers at the edges of a double on the command line (issue 27 item 6, issue 22 item 7): a
// value that overflows or underflows, with or without a unit suffix, in a single flag, a range or
// a NAME=VALUE list, is a one-line range error naming the flag, exit 1 (before: "internal error:
// stod", exit 3, or a value silently taken as 0 or inf); a range check prints its bound as people
// write it (before: 309 digits).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "cli_runner.hpp"
#include "flightsim/number_text.hpp"

namespace flightsim::testing {
namespace {

const std::string kAircraft = std::string(FLIGHTSIM_DATA_DIR) + "/b747-cruise.yaml";

struct Case {
  std::string args;     // after the command and the aircraft
  std::string message;  // the whole line after "flightsim: "
};

constexpr char kPast[] = "is past the largest double (1.8e308)";
constexpr char kBelow[] = "is below the smallest normal double (2.2e-308) and not 0";

TEST(CliNumberEdges, OverflowAndUnderflowAreRangeErrorsNamingTheFlag) {
  const std::string help = " (see --help)";  // CLI11's own flags carry it; the parsed lists not
  const std::vector<std::pair<std::string, Case>> cases = {
      {"step", {"--duration 1e999", "--duration: '1e999' " + std::string(kPast) + help}},
      {"trim", {"--altitude 1e999ft", "--altitude: '1e999ft' " + std::string(kPast) + help}},
      {"trim", {"--speed 1e-320kt", "--speed: '1e-320kt' " + std::string(kBelow) + help}},
      {"trim", {"--mass 1e999lb", "--mass: '1e999lb' " + std::string(kPast) + help}},
      {"trim", {"--eas 1e999kt", "--eas: '1e999kt' " + std::string(kPast) + help}},
      {"trim",
       {"--turn-rate 1e-320rad/s", "--turn-rate: '1e-320rad/s' " + std::string(kBelow) + help}},
      // 1e-400 rounds to 0: still a nonzero number the user wrote, not a lag of 0 (none).
      {"loop",
       {"--input elevator --output theta --pid -1,0,0 --actuator-lag 1e-400min",
        "--actuator-lag: '1e-400min' " + std::string(kBelow) + help}},
      // A finite number times its unit's factor past a double: 1e308 ft is 3e307 m, 1e308 lb is
      // fine, but 1.7e308 km is not.
      {"trim", {"--altitude 1.7e308km", "--altitude: '1.7e308km' " + std::string(kPast) + help}},
      {"trim", {"--cg 1e999%", "--cg: '1e999%' " + std::string(kPast)}},
      {"trim", {"--cg 1e-320", "--cg: '1e-320' " + std::string(kBelow)}},
      {"sweep", {"--altitude 0ft:1e999ft:1000ft", "--altitude: '1e999ft' " + std::string(kPast)}},
      {"sweep",
       {"--altitude 0:1e999:1000", "--altitude: '1e999' in '0:1e999:1000' " + std::string(kPast)}},
      {"modes",
       {"--perturb alpha=1e999", "--perturb: the value of 'alpha=1e999' " + std::string(kPast)}},
      {"loop",
       {"--input elevator --measure theta=1e999 --pid -1,0,0",
        "--measure: the gain of 'theta=1e999' " + std::string(kPast)}},
  };
  for (const auto& [command, c] : cases) {
    SCOPED_TRACE(command + " " + c.args);
    const CliResult r = ExpectCliError(command + " " + kAircraft + " " + c.args, 1, c.message);
    EXPECT_EQ(r.err, "flightsim: " + c.message + "\n");
  }
}

TEST(CliNumberEdges, RangeMessagesPrintTheirBoundsAsPeopleWriteThem) {
  ExpectCliError("sweep " + kAircraft + " --threads 0", 1, "--threads: must be > 0, got 0");
  ExpectCliError("modes " + kAircraft + " --perturb alpha=2 --duration 0", 1,
                 "--duration: must be > 0, got 0");
}

// The library's reading of a number, on its own: the fit of each kind of text.
TEST(NumberText, ReadDecimalSaysWhetherADoubleHoldsTheNumber) {
  EXPECT_EQ(ReadDecimal("12.5").fit, DecimalFit::kFits);
  EXPECT_EQ(ReadDecimal("12.5").value, 12.5);
  EXPECT_EQ(ReadDecimal("1.7976931348623157e308").fit, DecimalFit::kFits);  // DBL_MAX
  EXPECT_EQ(ReadDecimal("1.8e308").fit, DecimalFit::kTooLarge);
  EXPECT_EQ(ReadDecimal("-1e999").fit, DecimalFit::kTooLarge);
  EXPECT_EQ(ReadDecimal("2.2250738585072014e-308").fit, DecimalFit::kFits);  // DBL_MIN
  EXPECT_EQ(ReadDecimal("1e-320").fit, DecimalFit::kTooSmall);               // a subnormal
  EXPECT_EQ(ReadDecimal("1e-400").fit, DecimalFit::kTooSmall);               // rounds to 0
  EXPECT_EQ(ReadDecimal("0e-400").fit, DecimalFit::kFits);                   // zero is zero
  EXPECT_EQ(ReadDecimal("-0.0").fit, DecimalFit::kFits);
  EXPECT_EQ(ReadDecimal("0x10").fit, DecimalFit::kNotDecimal);
  EXPECT_EQ(ReadDecimal("inf").fit, DecimalFit::kNotDecimal);
  EXPECT_EQ(ReadDecimal("").fit, DecimalFit::kNotDecimal);
}

}  // namespace
}  // namespace flightsim::testing
