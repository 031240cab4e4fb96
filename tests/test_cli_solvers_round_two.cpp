// Solver reliability through the real executable (issue 15 items 2, 3, 5, 10, 14, 17, 18):
// inputs that used to fail to integrate now integrate; bad numbers are exit 1 naming the flag;
// the CLI names the flags the library's API fields stand for, and only flags that were given.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "cli_runner.hpp"

namespace flightsim::testing {
namespace {

std::string Solvers(const std::string& name) {
  return std::string(FLIGHTSIM_TEST_DATA_DIR) + "/solvers/" + name;
}

std::string WriteTemp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

// Two runs of the same response agree in every state column (t, x ... altitude: the control
// columns jump at the input's own time, which the two runs place 1e-7 s apart) within `rel` of
// the column's largest magnitude (plus 1e-9 for columns that stay at zero).
void ExpectSameResponse(const std::string& a_args, const std::string& b_args, double rel) {
  const CliResult a = RunCli(a_args), b = RunCli(b_args);
  ASSERT_EQ(a.status, 0) << a_args << "\n" << a.err;
  ASSERT_EQ(b.status, 0) << b_args << "\n" << b.err;
  const auto ra = ParseCsv(a.out), rb = ParseCsv(b.out);
  ASSERT_EQ(ra.size(), rb.size()) << a_args;
  ASSERT_GT(ra.size(), 10u) << a_args;
  constexpr std::size_t kFirstControlColumn = 17;  // elevator (interface "CSV columns")
  for (std::size_t col = 1; col < kFirstControlColumn; ++col) {
    double scale = 0;
    for (const auto& row : ra) scale = std::max(scale, std::abs(row[col]));
    for (std::size_t k = 0; k < ra.size(); ++k)
      ASSERT_NEAR(ra[k][col], rb[k][col], rel * scale + 1e-9)
          << a_args << "\nrow " << k << " column " << col;
  }
}

// Inputs whose breakpoint fell one rounding step before an output time: "integration failed
// ... CV_TOO_CLOSE" (exit 2) before. Each now runs and matches the same input 1e-7 s later.
// Tolerance 1e-5 of each column's range: a start 1e-7 s later moves a response by at most its
// largest rate x 1e-7 (< 1e-6 of its range for these rigid-body responses), and the two runs'
// integration errors (rtol 1e-8 per step, a few hundred steps) add ~1e-6.
TEST(CliBreakpoints, StartsNextToAnOutputTimeIntegrate) {
  const std::string navion = Data("navion.yaml"), b747 = Data("b747-cruise.yaml");
  const struct {
    std::string command, start, later;
  } cases[] = {
      {"step " + navion + " --input elevator --amplitude 1 --duration 5", "0.3", "0.3000001"},
      {"impulse " + navion + " --input elevator --amplitude 1 --duration 5", "0.7", "0.7000001"},
      {"step " + b747 + " --input elevator --amplitude 1 --duration 10", "2.3", "2.3000001"},
  };
  for (const auto& c : cases)
    ExpectSameResponse(c.command + " --start " + c.start + " --csv -",
                       c.command + " --start " + c.later + " --csv -", 1e-5);
}

TEST(CliBreakpoints, InputHistoriesWithRowsNextToOutputTimesIntegrate) {
  const std::string sim = "sim " + Data("navion.yaml") + " --duration 3 --csv - --inputs ";
  // A row at t = 0.3 s (3 x 0.1 is 0.30000000000000004).
  const std::string at = WriteTemp("row_at_0.3.csv", "t,elevator\n0,0\n0.3,0.01\n3,0.01\n");
  const std::string later =
      WriteTemp("row_after_0.3.csv", "t,elevator\n0,0\n0.3000001,0.01\n3,0.01\n");
  ExpectSameResponse(sim + at, sim + later, 1e-5);  // tolerance as above
  // The same ramp-and-hold elevator sampled at 10 kHz and by its three corners: one function.
  std::string fast = "t,elevator\n";
  for (int k = 0; k <= 30000; ++k) {
    char row[64];
    std::snprintf(row, sizeof row, "%.4f,%.9f\n", k * 1e-4, 0.01 * std::min(k * 1e-4, 1.0));
    fast += row;
  }
  const std::string dense = WriteTemp("ten_kilohertz.csv", fast);
  const std::string corners = WriteTemp("three_corners.csv", "t,elevator\n0,0\n1,0.01\n3,0.01\n");
  // The 10 kHz rows are rounded to 1e-9 rad (1e-7 of the 0.01 rad held), but CVODE restarts at
  // each of the 30000 rows, at order 1 with a local error up to rtol |x| + atol (~3e-8 m on z's
  // 2 m): if every restart added its bound, 1e-3 m. Observed 2.7e-5 m of z's 2.1 m; 1e-4 of the
  // range stays below the all-add bound and far below any error a user would see.
  ExpectSameResponse(sim + dense, sim + corners, 1e-4);
}

// Aircraft on which the trim's solve fails or overflows (the loader accepts them today; it may
// refuse some later, which is also one line): one line on stderr, no Ceres or glog log lines
// (34-386 of them before), no result on stdout.
TEST(CliTrimFailures, ExtremeAircraftGiveOneLineAndNoLog) {
  std::ifstream in(Data("navion.yaml"));
  const std::string navion((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const struct {
    const char *from, *to;
  } edits[] = {{"mass: 1247.379", "mass: 4e-320"},
               {"S: 17.09416", "S: 1e300"},
               {"density_exponent: 1.0", "density_exponent: 1e300"},
               {"Ixx: 1420.897, Iyy: 4067.454", "Ixx: 1e300, Iyy: 1e300"}};
  int k = 0;
  for (const auto& e : edits) {
    std::string text = navion;
    const std::size_t at = text.find(e.from);
    ASSERT_NE(at, std::string::npos) << e.from;
    text.replace(at, std::string(e.from).size(), e.to);
    const std::string file = WriteTemp("extreme_" + std::to_string(++k) + ".yaml", text);
    const CliResult r = RunCli("trim " + file);
    EXPECT_NE(r.status, 0) << e.to << "\n" << r.out;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << e.to << "\n" << r.err;  // one line
    EXPECT_EQ(r.err.rfind("flightsim: ", 0), 0u) << e.to << "\n" << r.err;
    EXPECT_TRUE(r.out.empty()) << e.to << "\n" << r.out;
  }
}

// Bad numbers and sizes: exit 1, one line, naming the flag (or the inputs' columns).
TEST(CliBadNumbers, AreExitOneNamingTheFlag) {
  const std::string navion = " " + Data("navion.yaml"), b747 = " " + Data("b747-cruise.yaml");
  const std::string step = "step" + navion + " --input elevator --amplitude 1";
  const std::string loop = "loop" + b747 + " --input elevator";
  const std::string gust = WriteTemp("gust_1e300.csv", "t,wind_z\n0,0\n1,1e300\n");
  const struct {
    std::string args, message;
  } cases[] = {
      {"trim" + navion + " --altitude 0x10", "--altitude: '0x10' is not a decimal number"},
      {"trim" + navion + " --speed 0x1p6", "--speed: '0x1p6' is not a decimal number"},
      {"freq" + b747 + " --points 010", "--points: '010' is not a decimal number"},
      {"freq" + b747 + " --points 0x10", "--points: '0x10' is not a decimal number"},
      {"freq" + b747 + " --points 2147483647",
       "--points: must be in [2, 100000] (1e4 points a decade over ten decades"},
      {loop + " --output theta --pid -2,0,0 --points 200000", "--points: must be in [2, 100000]"},
      {step + " --wind nan,0,0",
       "--wind: must be finite and at most 150 m/s in magnitude, got nan"},
      {step + " --wind 1e300,0,0",
       "--wind: must be finite and at most 150 m/s in magnitude, got 1e+300 m/s"},
      {"sim" + navion + " --inputs " + gust,
       "gust_1e300.csv:3: wind_z: must be within +-150 m/s (past the strongest winds of the "
       "atmosphere), got 1e+300"},
      {loop + " --output theta --pid 1e308,1e308,1e308",
       "--pid: gains must be within +-1e+06 (SI, per rad of error), got 1e+308"},
      {loop + " --measure q=1,q=2 --pid -1,0,0", "--output/--measure: 'q' is named twice"},
      {loop + " --output theta --pid -2,0,0 --reference nan",
       "--reference must be finite, got nan"},
      {"modes" + navion + " --perturb ''", "--perturb: '' must be NAME=NUMBER"},
      {step + " --start nan", "--start must be finite, got nan"},
      {"impulse" + navion + " --input elevator --amplitude 1 --start inf",
       "--start must be finite, got inf"},
      {step + " --rtol 10", "--rtol must be in [1e-14, 0.001], got 10"},
      {step + " --rtol 1e-30", "--rtol must be in [1e-14, 0.001], got 1e-30"},
      {step + " --atol 1e300", "--atol must be in [1e-14, 0.0001], got 1e+300"},
      {"trim" + navion + " --altitude 20000.0000001",
       "condition: altitude must be in [0, 20000] m (ISA model), got 20000.0000001"},
  };
  for (const auto& c : cases) ExpectCliError(c.args, 1, c.message);
}

// The CLI still speaks in flags (the library in API fields), and a coupled trim reached
// without any trim flag blames none (the offset engine couples straight flight: `modes` gives
// the blocks' modes with the coupled roots, docs/cli/modes.md, but a transfer function of one
// block is refused).
TEST(CliVocabulary, MessagesNameOnlyTheFlagsGiven) {
  const std::string offset = Solvers("navion-offset-engine.yaml");
  const CliResult modes = RunCli("modes " + offset);
  EXPECT_EQ(modes.status, 0) << modes.err;
  EXPECT_NE(modes.out.find("coupling   the aircraft is not symmetric"), std::string::npos);
  const CliResult r = RunCli("tf " + offset + " --input elevator --output q");
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_EQ(r.err.rfind("flightsim: the decoupled longitudinal/lateral analysis needs", 0), 0u)
      << r.err;
  for (const char* flag : {"--bank", "--turn-rate", "--sideslip"})
    EXPECT_EQ(r.err.find(flag), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("TrimRequest"), std::string::npos) << r.err;
  ExpectCliError("modes " + Data("navion.yaml") + " --bank 30", 1,
                 "flightsim: --bank: the decoupled longitudinal/lateral analysis needs");
  ExpectCliError("modes " + Data("navion.yaml") + " --sideslip 3", 1,
                 "flightsim: --sideslip: the decoupled longitudinal/lateral analysis needs");
}

}  // namespace
}  // namespace flightsim::testing
