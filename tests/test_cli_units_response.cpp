// `--units imperial` on the time responses (step, doublet, impulse, sim): the summary's V in kt
// and altitude in ft are the SI ones converted by hand with the exact factors (1852/3600 m/s per
// kt, 0.3048 m/ft) to the printed digits, angles the same; JSON and CSV byte-identical.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "cli_runner.hpp"
#include "table_units_check.hpp"

namespace flightsim::testing {
namespace {

// The summary's min/max/final rows of the SI and imperial prints: V's in kt, altitude's in ft,
// every other row the same line.
void ExpectSummaryConverted(const std::string& si, const std::string& imperial) {
  const std::regex row("^  (\\w+) +(\\S+) +(\\S+) +(\\S+) +(\\S+) +(\\S+)  (.*)$");
  const std::string header = "min  at t (s)            max  at t (s)          final\n";
  const std::size_t at_si = si.find(header), at_im = imperial.find(header);
  ASSERT_NE(at_si, std::string::npos) << si;
  ASSERT_NE(at_im, std::string::npos) << imperial;
  std::istringstream a(si.substr(at_si + header.size())), b(imperial.substr(at_im + header.size()));
  int rows = 0, converted = 0;
  for (std::string x, y; std::getline(a, x) && std::getline(b, y);) {
    std::smatch p, q;
    if (!std::regex_match(x, p, row)) break;
    ASSERT_TRUE(std::regex_match(y, q, row)) << y;
    ++rows;
    EXPECT_EQ(p[1], q[1]);
    const std::string unit = q[7];
    if (unit == "kt" || unit == "ft") {
      EXPECT_EQ(p[7], unit == "kt" ? "m/s" : "m");
      // min, max and final converted; the times of the extremes the same.
      for (int k : {2, 4, 6}) ExpectConverted(p[k], q[k], unit == "kt" ? kKt : kFt, x + "\n" + y);
      for (int k : {3, 5}) EXPECT_EQ(p[k], q[k]) << x << "\n" << y;
      ++converted;
    } else {
      EXPECT_EQ(x, y);  // angles and rates stay in deg and deg/s
    }
  }
  EXPECT_EQ(rows, 10);
  EXPECT_EQ(converted, 2);  // V and altitude
  // The final line: V and altitude converted, alpha and theta the same.
  const std::regex final("V (\\S+) (\\S+), (alpha .* deg), altitude (\\S+) (\\w+)");
  const std::vector<std::string> p = Groups(si, "final", final),
                                 q = Groups(imperial, "final", final);
  EXPECT_EQ(q[2], "kt");
  EXPECT_EQ(q[5], "ft");
  ExpectConverted(p[1], q[1], kKt, "final V");
  ExpectConverted(p[4], q[4], kFt, "final altitude");
  EXPECT_EQ(p[3], q[3]);
}

// One command's table, JSON and CSV with and without --units imperial.
void ExpectResponseConverted(const std::string& args) {
  const CliResult si = Ok(args), imperial = Ok(args + " --units imperial");
  ExpectSummaryConverted(si.out, imperial.out);
  // The condition line as trim prints it (TableUnitsCli.TrimTable checks its numbers).
  EXPECT_NE(Line(imperial.out, "condition").find(" ft, speed "), std::string::npos);
  EXPECT_EQ(Ok(args + " --json").out, Ok(args + " --json --units imperial").out) << args;
  EXPECT_EQ(Ok(args + " --csv - --outputs").out,
            Ok(args + " --csv - --outputs --units imperial").out)
      << args;
}

TEST(TableUnitsResponse, Step) {
  ExpectResponseConverted("step " + Data("navion.yaml") +
                          " --input elevator --amplitude -1 --duration 10 --rate 20");
}

TEST(TableUnitsResponse, Doublet) {
  ExpectResponseConverted("doublet " + Data("navion.yaml") +
                          " --input rudder --amplitude 2 --duration 5 --rate 20");
}

TEST(TableUnitsResponse, Impulse) {
  ExpectResponseConverted("impulse " + Data("cessna172.yaml") +
                          " --input elevator --amplitude 1 --duration 5 --rate 20");
}

TEST(TableUnitsResponse, Sim) {
  const std::string inputs = ::testing::TempDir() + "units_sim_inputs.csv";
  std::ofstream(inputs) << "t,elevator,wind_z\n0,0,0\n1,-0.01,0\n2,0,1\n";
  ExpectResponseConverted("sim " + Data("navion.yaml") + " --inputs " + inputs +
                          " --duration 5 --rate 20");
}

// --compare: the differences table's V and altitude rows in kt and ft.
TEST(TableUnitsResponse, CompareDifferences) {
  const std::string args = "step " + Data("navion.yaml") +
                           " --input elevator --amplitude -1 --duration 5 --rate 20 --compare";
  const CliResult si = Ok(args), imperial = Ok(args + " --units imperial");
  const std::regex row("^  (V|altitude) +(\\S+) +(\\S+) +(\\S+) +(\\S+ %)  (\\S+)$");
  int rows = 0;
  std::istringstream a(si.out.substr(si.out.find("linear vs nonlinear"))),
      b(imperial.out.substr(imperial.out.find("linear vs nonlinear")));
  for (std::string x, y; std::getline(a, x) && std::getline(b, y);) {
    std::smatch p, q;
    if (!std::regex_match(x, p, row)) continue;
    ASSERT_TRUE(std::regex_match(y, q, row)) << y;
    const double factor = q[6] == "kt" ? kKt : kFt;
    EXPECT_EQ(q[6], p[1] == "V" ? "kt" : "ft");
    ExpectConverted(p[2], q[2], factor, x + "\n" + y);  // the difference
    EXPECT_EQ(p[3], q[3]);                              // its time
    ExpectConverted(p[4], q[4], factor, x + "\n" + y);  // the excursion
    EXPECT_EQ(p[5], q[5]);                              // their ratio
    ++rows;
  }
  EXPECT_EQ(rows, 2);
}

}  // namespace
}  // namespace flightsim::testing
