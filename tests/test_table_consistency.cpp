// Issue 12, item 8, the points this branch mends: derivs prints round-off as 0, linearize writes
// its six files with --csv-dir (--csv is one file everywhere), and --help lists only the flags a
// command takes. (test_conditions.cpp holds the points that were already there.)
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <regex>
#include <sstream>
#include <string>

#include "cli_runner.hpp"

namespace flightsim::testing {
namespace {

// Every derivative the derivs table prints is 0 or at least 1e-12 of its group's largest
// (nondimensional), or its group's largest in the same unit (dimensional); the navion's Cxq,
// Cmu and Cxde (round-off of exact zeros: 1e-13 .. 1e-14, `derivs --json` keeps them) are 0.
TEST(TableConsistency, DerivativesPrintRoundOffAsZero) {
  const CliResult r = RunCli("derivs " + Data("navion.yaml"));
  ASSERT_EQ(r.status, 0) << r.err;
  const std::regex row("^  (\\w+) +(\\S+) +(\\w+) +(\\S+) (.+)$");
  std::map<std::string, double> largest;  // by group, and by group and unit
  struct Row {
    std::string group, unit, name;
    double nondimensional, dimensional;
  };
  std::vector<Row> rows;
  std::istringstream in(r.out);
  std::string group;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("longitudinal", 0) == 0 || line.rfind("lateral", 0) == 0 ||
        line.rfind("control", 0) == 0)
      group = line.substr(0, line.find(' '));
    std::smatch m;
    if (group.empty() || !std::regex_match(line, m, row)) continue;
    rows.push_back({group, m[5], m[1], std::stod(m[2]), std::stod(m[4])});
    double& g = largest[group];
    double& u = largest[group + " " + rows.back().unit];
    g = std::max(g, std::abs(rows.back().nondimensional));
    u = std::max(u, std::abs(rows.back().dimensional));
  }
  ASSERT_GE(rows.size(), 30u);
  for (const Row& x : rows) {
    if (x.nondimensional != 0) {
      EXPECT_GE(std::abs(x.nondimensional), 1e-12 * largest[x.group]);
    }
    if (x.dimensional != 0) {
      EXPECT_GE(std::abs(x.dimensional), 1e-12 * largest[x.group + " " + x.unit]) << x.name;
    }
    if (x.name == "Cxq" || x.name == "Cmu" || x.name == "Cxde") {
      EXPECT_EQ(x.nondimensional, 0) << x.name;
      EXPECT_EQ(x.dimensional, 0) << x.name;
    }
  }
  // The JSON keeps the computed numbers.
  const CliResult json = RunCli("derivs " + Data("navion.yaml") + " --json");
  EXPECT_EQ(json.out.find("\"Cxq\": 0,"), std::string::npos) << json.out.substr(0, 300);
}

// linearize writes six matrices: --csv-dir DIR; --csv (a file everywhere else) says so.
TEST(TableConsistency, LinearizeWritesItsFilesWithCsvDir) {
  ExpectCliError("linearize " + Data("navion.yaml") + " --csv " + ::testing::TempDir(), 1,
                 "--csv: linearize writes six files (A_full.csv ... B_lat.csv): give the "
                 "directory with --csv-dir DIR");
  const CliResult help = RunCli("linearize --help");
  EXPECT_NE(help.out.find("--csv-dir"), std::string::npos) << help.out;
  EXPECT_EQ(help.out.find("--csv "), std::string::npos) << help.out;
}

}  // namespace
}  // namespace flightsim::testing
