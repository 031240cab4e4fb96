// Every command runs on data/navion-tables.yaml and prints what it prints for
// data/navion.yaml, the build-up the tables were made from: the same text, and every number
// the same to 1e-6 relative or 1e-6 absolute. The tables reproduce the build-up to 1e-14
// (test_tables_aero.cpp), so the trims agree to the solver's 1e-12 and the linear models to
// as much; the residuals (1e-14 m/s^2) and the lateral states of a longitudinal simulation
// (1e-9 deg/s, from rounding) are noise of that size. A table lost or wrong moves a number by
// its share of the coefficient, percent, not 1e-6.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "cli_runner.hpp"
#include "fixtures.hpp"

namespace flightsim {
namespace {

using testing::DataFile;
using testing::RunCli;

// The words of an output: split at blanks and at JSON's and tables' punctuation.
std::vector<std::string> Words(const std::string& text) {
  std::vector<std::string> words;
  std::string word;
  for (const char c : text + " ") {
    if (std::string(" \n\t,:[]{}()\"|").find(c) != std::string::npos) {
      if (!word.empty()) words.push_back(word);
      word.clear();
    } else {
      word += c;
    }
  }
  return words;
}

void ExpectSameAsBuildUp(const std::string& command, const std::string& flags) {
  const std::string what = command + " " + flags;
  const testing::CliResult tables =
      RunCli(command + " " + DataFile("navion-tables.yaml") + " " + flags);
  const testing::CliResult build_up = RunCli(command + " " + DataFile("navion.yaml") + " " + flags);
  EXPECT_EQ(tables.status, 0) << what << "\n" << tables.err;
  EXPECT_EQ(build_up.status, 0) << what << "\n" << build_up.err;
  const std::vector<std::string> t = Words(tables.out + tables.err);
  const std::vector<std::string> b = Words(build_up.out + build_up.err);
  ASSERT_EQ(t.size(), b.size()) << what;
  ASSERT_GT(t.size(), 10u) << what;
  int numbers = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    char* end_t = nullptr;
    char* end_b = nullptr;
    const double vt = std::strtod(t[i].c_str(), &end_t);
    const double vb = std::strtod(b[i].c_str(), &end_b);
    if (*end_t == '\0' && *end_b == '\0' && end_t != t[i].c_str() && end_b != b[i].c_str() &&
        std::isfinite(vb)) {
      ++numbers;
      EXPECT_NEAR(vt, vb, 1e-6 * std::max(1.0, std::abs(vb))) << what << ", word " << i;
    } else {
      EXPECT_EQ(t[i], b[i]) << what << ", word " << i;
    }
  }
  EXPECT_GT(numbers, 0) << what;
}

TEST(TablesAeroCli, Trim) {
  ExpectSameAsBuildUp("trim", "");
  ExpectSameAsBuildUp("trim", "--bank 30 --json");
  ExpectSameAsBuildUp("trim", "--sideslip 3");
}

TEST(TablesAeroCli, Linearize) { ExpectSameAsBuildUp("linearize", "--json"); }

TEST(TablesAeroCli, Modes) { ExpectSameAsBuildUp("modes", ""); }

TEST(TablesAeroCli, StepCompare) {
  // As CSV: the table's "-" (no figure) for a lateral state at rounding noise would move words.
  ExpectSameAsBuildUp("step", "--input elevator --amplitude 1 --duration 20 --compare --csv -");
}

TEST(TablesAeroCli, TransferFunction) {
  ExpectSameAsBuildUp("tf", "--input elevator --output theta --residues");
}

TEST(TablesAeroCli, Loop) {
  ExpectSameAsBuildUp("loop", "--input elevator --output q --pid -0.5,0,0 --actuator-lag 0.1");
}

TEST(TablesAeroCli, Sweep) { ExpectSameAsBuildUp("sweep", "--speed 45:65:10"); }

}  // namespace
}  // namespace flightsim
