// flightsim linearize and derivs end to end: JSON keys of the interface, CSV files, the
// analytic path of a stability-derivative file, and bad input.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "cli_runner.hpp"

namespace flightsim::testing {
namespace {

bool Has(const std::string& s, const std::string& what) {
  return s.find(what) != std::string::npos;
}

TEST(CliLinearize, JsonHasTheInterfaceKeys) {
  const CliResult r = RunCli("linearize " + Data("b747-cruise.yaml") + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* key :
       {"\"aircraft\": ", "\"condition\": {", "\"trim\": {", "\"axes\": \"stability\"",
        "\"full\": {\"states\": [\"x\", \"y\", \"z\", \"u\"",
        "\"longitudinal\": {\"states\": [\"u\", \"w\", \"q\", \"theta\"], "
        "\"inputs\": [\"elevator\", \"throttle\"], \"A\": [[",
        "\"lateral\": {\"states\": [\"v\", \"p\", \"r\", \"phi\", \"psi\"], "
        "\"inputs\": [\"aileron\", \"rudder\"]"})
    EXPECT_TRUE(Has(r.out, key)) << key << "\n" << r.out;
  EXPECT_EQ(r.out.back(), '\n');
}

TEST(CliLinearize, DerivativeFileGivesTheAnalyticModel) {
  const CliResult r = RunCli("linearize " + Data("b747-derivatives.yaml") + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(Has(r.out, "\"trim\": null")) << r.out;
  EXPECT_TRUE(Has(r.out, "\"full\": null")) << r.out;
  // X_u/m of Etkin's 747 A matrix (-0.006868 1/s) to the three figures printed here.
  EXPECT_TRUE(Has(r.out, "\"A\": [[-0.00686")) << r.out;
  ExpectCliError("linearize " + Data("b747-derivatives.yaml") + " --axes body", 1, "--axes body");
  ExpectCliError("linearize " + Data("b747-derivatives.yaml") + " --speed 200", 1, "--speed");
}

TEST(CliLinearize, CsvWritesSixMatrices) {
  const std::string dir = ::testing::TempDir();
  const CliResult r = RunCli("linearize " + Data("navion.yaml") + " --axes body --csv-dir " + dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(Has(r.out, "A full (body axes)")) << r.out;
  const std::string a_lon = ReadAll(dir + "/A_lon.csv");
  EXPECT_EQ(a_lon.substr(0, a_lon.find('\n')), "u,w,q,theta");
  EXPECT_EQ(std::count(a_lon.begin(), a_lon.end(), '\n'), 5);
  const std::string b_full = ReadAll(dir + "/B_full.csv");
  EXPECT_EQ(b_full.substr(0, b_full.find('\n')), "elevator,aileron,rudder,throttle");
  EXPECT_EQ(std::count(b_full.begin(), b_full.end(), '\n'), 13);
  for (const char* f : {"A_full", "B_full", "A_lon", "B_lon", "A_lat", "B_lat"}) {
    EXPECT_FALSE(ReadAll(dir + "/" + f + ".csv").empty()) << f;
    std::remove((dir + "/" + f + ".csv").c_str());
  }
}

TEST(CliLinearize, BadInput) {
  ExpectCliError("linearize " + Data("navion.yaml") + " --axes wind", 1, "--axes");
  const CliResult dir = RunCli("linearize " + Data("navion.yaml") + " --csv-dir /nonexistent/dir");
  EXPECT_EQ(dir.status, 1);
  EXPECT_TRUE(Has(dir.err, "/nonexistent/dir/A_full.csv")) << dir.err;
  const CliResult notrim = RunCli("linearize " + Data("b747-cruise.yaml") + " --load-factor 2");
  EXPECT_EQ(notrim.status, 2);
  EXPECT_TRUE(notrim.out.empty());
}

TEST(CliDerivs, BuildUpJsonReproducesEtkin) {
  const CliResult r = RunCli("derivs " + Data("b747-cruise.yaml") + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* key : {"\"aircraft\": ", "\"condition\": {", "\"trim\": {",
                          "\"nondimensional\": {\"CL0\": ", "\"Cma\": -1.023", "\"Cmq\": -23.92",
                          "\"dimensional\": {\"Xu\": ", "\"Ndr\": "})
    EXPECT_TRUE(Has(r.out, key)) << key << "\n" << r.out;
}

TEST(CliDerivs, DerivativeFileTable) {
  const CliResult r = RunCli("derivs " + Data("b747-derivatives.yaml"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(Has(r.out, "no trim")) << r.out;
  EXPECT_TRUE(Has(r.out, "Cnr")) << r.out;
  EXPECT_TRUE(Has(r.out, "kg m^2/s")) << r.out;
  ExpectCliError("derivs " + Data("b747-derivatives.yaml") + " --bank 30", 1, "--bank");
}

}  // namespace
}  // namespace flightsim::testing
