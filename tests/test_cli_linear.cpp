// flightsim tf and freq end to end: the interface's JSON keys, the lateral quartic of the
// notes' 747, the build-up and derivative files agreeing, CSV columns, one-line errors.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "cli_runner.hpp"

namespace flightsim::testing {
namespace {

TEST(CliTf, JsonHasExactlyTheInterfaceKeys) {
  const CliResult r =
      RunCli("tf " + Data("b747-cruise.yaml") + " --input elevator --output theta --json");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* key : {"\"input\": \"elevator\"", "\"output\": \"theta\"", "\"numerator\"",
                          "\"denominator\": [1, ", "\"poles\"", "\"zeros\"", "\"gain\"",
                          "\"dc_gain\"", "\"re\"", "\"im\""})
    EXPECT_NE(r.out.find(key), std::string::npos) << key;
  EXPECT_EQ(r.out.find("residues"), std::string::npos);
  EXPECT_EQ(r.out.find('\n'), r.out.size() - 1);
}

TEST(CliTf, LateralDenominatorIsTheNotesQuartic) {
  // Notes §5.5: lambda^4 + 8.040425e-2 lambda^3 + 1.49776e-2 lambda^2 + 1.03288e-3 lambda +
  // 9.36733e-7 in t^ = 2 u0 t / b; dimensional coefficient k is the notes' times (2u0/b)^k.
  // Tolerance 0.3%: the notes' inertias differ from Etkin's table by ~0.2%
  // (shared/reference/aircraft-data.md).
  const CliResult r =
      RunCli("tf " + Data("b747-derivatives.yaml") + " --input aileron --output p --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const size_t at = r.out.find("\"denominator\": [");
  ASSERT_NE(at, std::string::npos);
  double c[5];
  ASSERT_EQ(std::sscanf(r.out.c_str() + at, "\"denominator\": [%lf, %lf, %lf, %lf, %lf]", &c[0],
                        &c[1], &c[2], &c[3], &c[4]),
            5)
      << r.out;  // p does not see psi: a quartic, not s times it
  const double notes[5] = {1.0, 8.040425e-2, 1.49776e-2, 1.03288e-3, 9.36733e-7};
  const double scale = 2 * 235.9 / 59.64;
  for (int k = 1; k < 5; ++k)
    EXPECT_NEAR(c[k], notes[k] * std::pow(scale, k), 3e-3 * notes[k] * std::pow(scale, k)) << k;
}

TEST(CliTf, HeadingHasAPoleAtTheOriginAndNoDcGain) {
  const CliResult r =
      RunCli("tf " + Data("b747-derivatives.yaml") + " --input rudder --output psi --json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("\"dc_gain\": null"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("0.00367634545063, 0]"), std::string::npos) << r.out;  // s factor
}

TEST(CliTf, BuildUpAndDerivativeFilesAgree) {
  // Same 747 (the build-up file is derived from Etkin's derivatives): the short-period gain of
  // theta/elevator, C A B = M_delta_e / I_y, within 0.5% (the build-up trims at alpha 1e-5 rad,
  // CL0 vs Cw0, and its Mach terms are approximations; data/README.md).
  auto gain = [](const std::string& file) {
    const CliResult r = RunCli("tf " + Data(file) + " --json");
    EXPECT_EQ(r.status, 0) << r.err;
    double g = 0;
    std::sscanf(r.out.c_str() + r.out.find("\"gain\": "), "\"gain\": %lf", &g);
    return g;
  };
  const double a = gain("b747-cruise.yaml"), b = gain("b747-derivatives.yaml");
  EXPECT_LT(a, 0.0);
  EXPECT_NEAR(a, b, 5e-3 * std::abs(b));
}

TEST(CliTf, ResiduesTable) {
  const CliResult r = RunCli("tf " + Data("b747-derivatives.yaml") + " --residues");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("partial fractions"), std::string::npos);
  EXPECT_NE(r.out.find("settling time"), std::string::npos);
  const CliResult j = RunCli("tf " + Data("b747-derivatives.yaml") + " --residues --json");
  EXPECT_NE(j.out.find("\"residues\": [{\"pole\""), std::string::npos) << j.out;
}

TEST(CliFreq, CsvAndJson) {
  const std::string csv = ::testing::TempDir() + "flightsim_freq_test.csv";
  const CliResult r =
      RunCli("freq " + Data("b747-cruise.yaml") + " --points 50 --csv " + csv + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* key :
       {"\"input\"", "\"output\"", "\"frequency\"", "\"magnitude_db\"", "\"phase_deg\"",
        "\"gain_crossovers\"", "\"resonances\"", "\"bandwidth\""})
    EXPECT_NE(r.out.find(key), std::string::npos) << key;
  const std::string text = ReadAll(csv);
  EXPECT_EQ(text.rfind("frequency,magnitude_db,phase_deg\n0.001,", 0), 0u) << text.substr(0, 80);
  int lines = 0;
  for (char ch : text) lines += ch == '\n';
  EXPECT_EQ(lines, 51);
  std::remove(csv.c_str());
}

struct ErrorCase {
  std::string args, message;
};

TEST(CliLinear, ErrorsAreOneLineExitOneNothingOnStdout) {
  const std::string b747 = Data("b747-cruise.yaml"), derivs = Data("b747-derivatives.yaml");
  const ErrorCase cases[] = {
      {"tf " + b747 + " --input aileron --output theta", "decoupled"},
      {"tf " + b747 + " --output chi", "legal: outputs u, w, q, theta, alpha, V, v, p"},
      {"tf " + b747 + " --input flaps", "legal: elevator, throttle, aileron, rudder"},
      {"tf " + derivs + " --speed 200", "--speed: "},
      {"freq " + b747 + " --wmin 0", "--wmin"},
      {"freq " + b747 + " --wmin 10 --wmax 1", "--wmax"},
      {"freq " + b747 + " --points 1", "--points"},
      {"freq " + b747 + " --json --plot -", "--plot -"},
  };
  for (const ErrorCase& c : cases) ExpectCliError(c.args, 1, c.message);
}

}  // namespace
}  // namespace flightsim::testing
