// step, impulse, doublet, sim end to end: the CSV of the interface, validity stops, CVODE
// failures, bad input, plots, determinism.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "cli_runner.hpp"
#include "flightsim/aircraft_file.hpp"
#include "flightsim/derivatives.hpp"
#include "flightsim/integrator.hpp"
#include "flightsim/linear_model.hpp"
#include "flightsim/linear_response.hpp"
#include "flightsim/state_space.hpp"
#include "flightsim/types.hpp"

namespace flightsim::testing {
namespace {

constexpr const char* kHeader =
    "t,x,y,z,u,v,w,p,q,r,phi,theta,psi,V,alpha,beta,altitude,elevator,aileron,rudder,throttle";

TEST(CliResponse, StepCsvHasTheInterfaceColumns) {
  const CliResult r = RunCli("step " + Data("b747-cruise.yaml") +
                             " --input elevator --amplitude 1 --duration 20 --rate 10 --csv -");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out.substr(0, r.out.find('\n')), kHeader);
  const auto rows = ParseCsv(r.out);
  ASSERT_EQ(rows.size(), 201u);  // 0 .. 20 s at 10 Hz
  for (const auto& row : rows) ASSERT_EQ(row.size(), 21u);
  EXPECT_DOUBLE_EQ(rows[0][16], 12192.0);  // altitude = -z + the initial altitude
  EXPECT_DOUBLE_EQ(rows[100][0], 10.0);
  EXPECT_EQ(rows[100][17], rows[0][17]);  // a step at t = 0: trim + 1 deg from the first row
  EXPECT_LT(rows[1][8], 0.0);             // q goes negative first (nose-down elevator)
}

TEST(CliResponse, SummaryJsonAndStats) {
  const std::string args =
      "impulse " + Data("b747-cruise.yaml") + " --input rudder --amplitude 1 --duration 30 --stats";
  const CliResult text = RunCli(args);
  ASSERT_EQ(text.status, 0) << text.err;
  for (const char* word : {"final", "beta", "phi", "min", "max", "integration", "steps"})
    EXPECT_NE(text.out.find(word), std::string::npos) << word;
  EXPECT_NE(text.err.find("Jacobian evaluations"), std::string::npos) << text.err;
  const CliResult json = RunCli(args + " --json");
  ASSERT_EQ(json.status, 0) << json.err;
  for (const char* key :
       {"\"aircraft\"", "\"condition\"", "\"trim\"", "\"input\"", "\"stop\"", "\"completed\": true",
        "\"final\"", "\"altitude\"", "\"stats\"", "\"steps\"", "\"rhs_evaluations\"",
        "\"jacobian_evaluations\"", "\"error_test_failures\""})
    EXPECT_NE(json.out.find(key), std::string::npos) << key;
}

// --method chooses CVODE's method; the JSON says which ran and the stiffness ratio auto chose by
// (0 when the method was named). Auto takes Adams-Moulton for the 747: its ratio is positive and
// below kStiffnessRatio. Both methods meet rtol 1e-8, so the final theta agrees within 1e-6 rad:
// against a 1e-12 reference the two runs are within 3.5e-7 and 3.2e-6 of each state's excursion
// (test_integrator_method.cpp), and theta's excursion here is about 0.1 rad (its extremes in the
// JSON: -0.0998 to 0.0608 rad), so they differ by under 4e-7 rad.
TEST(CliResponse, MethodChoosesAdamsOrBdfAndTheJsonSaysWhich) {
  const std::string args =
      "step " + Data("b747-cruise.yaml") + " --input elevator --amplitude 1 --duration 600 --json";
  const auto number_after = [](const std::string& out, const std::string& key, std::size_t from) {
    const std::size_t at = out.find("\"" + key + "\": ", from);
    EXPECT_NE(at, std::string::npos) << key << "\n" << out;
    return at == std::string::npos ? std::nan("") : std::stod(out.substr(at + key.size() + 4));
  };
  double theta[2];
  int i = 0;
  for (const char* method : {"auto", "bdf"}) {
    const CliResult r = RunCli(args + " --method " + method);
    ASSERT_EQ(r.status, 0) << r.err;
    const char* ran = i == 0 ? "\"method\": \"adams\"" : "\"method\": \"bdf\"";
    EXPECT_NE(r.out.find(ran), std::string::npos) << r.out;
    const double ratio = number_after(r.out, "stiffness_ratio", 0);
    if (i == 0) {
      EXPECT_GT(ratio, 0.0);
      EXPECT_LT(ratio, kStiffnessRatio);
    } else {
      EXPECT_EQ(ratio, 0.0);
    }
    theta[i++] = number_after(r.out, "theta", r.out.find("\"final\""));
  }
  EXPECT_NEAR(theta[0], theta[1], 1e-6);
  const CliResult bad = RunCli(args + " --method rk4");
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.err.find("--method: rk4 not in {auto,adams,bdf}"), std::string::npos) << bad.err;
}

// A tolerance CVODE cannot meet (it failed with CV_TOO_MUCH_ACC, exit 2) is now refused as
// input; the integrator's own failures are tested in test_integrator.cpp.
TEST(CliResponse, ToleranceBelowRoundingIsRefusedAsInput) {
  const CliResult r = RunCli("step " + Data("b747-cruise.yaml") +
                             " --input elevator --amplitude 1 --rtol 1e-30 --atol 1e-30");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("--rtol must be in [1e-14, 0.001], got 1e-30"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;  // one line
  EXPECT_TRUE(r.out.empty());
}

TEST(CliResponse, SimReadsControlsAndGustsFromCsv) {
  const std::string inputs = ::testing::TempDir() + "controls.csv";
  std::ofstream(inputs) << "t,aileron,wind_y\n0,0,0\n1,0.02,0\n3,0.02,5\n5,0,5\n";
  const CliResult r =
      RunCli("sim " + Data("b747-cruise.yaml") + " --inputs " + inputs + " --rate 2 --csv -");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = ParseCsv(r.out);
  ASSERT_EQ(rows.size(), 11u);  // default duration: the last row's time, 5 s at 2 Hz
  EXPECT_NEAR(rows[1][18] - rows[0][18], 0.01, 1e-12);  // aileron interpolated at t = 0.5 s
  EXPECT_NE(rows[10][5], rows[0][5]);                   // the side gust moved v
}

TEST(CliResponse, SameCommandTwiceIsByteIdentical) {
  const std::string args = "doublet " + Data("navion.yaml") +
                           " --altitude 1000 --input aileron --amplitude 5 --duration 10 --csv -";
  const CliResult a = RunCli(args), b = RunCli(args);
  ASSERT_EQ(a.status, 0) << a.err;
  EXPECT_EQ(a.out, b.out);
}

TEST(CliResponse, CompareWritesTheLinearRunBesideTheNonlinearOne) {
  const std::string step = "step " + Data("b747-cruise.yaml") +
                           " --input elevator --amplitude 0.5 --duration 30 --rate 10";
  const CliResult both = RunCli(step + " --compare --csv -");
  ASSERT_EQ(both.status, 0) << both.err;
  // The columns exactly as README documents them: the interface's, then the linear run's
  // states, V, alpha, beta, altitude prefixed lin_.
  EXPECT_EQ(both.out.substr(0, both.out.find('\n')),
            std::string(kHeader) +
                ",lin_x,lin_y,lin_z,lin_u,lin_v,lin_w,lin_p,lin_q,lin_r,lin_phi,lin_theta,lin_psi,"
                "lin_V,lin_alpha,lin_beta,lin_altitude");
  const auto rows = ParseCsv(both.out);
  ASSERT_EQ(rows.size(), 301u);  // one grid, 0 .. 30 s at 10 Hz
  for (const auto& row : rows) ASSERT_EQ(row.size(), 37u);
  // Both start at the trim, and the linear run is --linear's: the same numbers in its columns.
  for (int i = 1; i <= 16; ++i) EXPECT_EQ(rows[0][i], rows[0][20 + i]) << i;
  const auto linear = ParseCsv(RunCli(step + " --linear --csv -").out);
  ASSERT_EQ(linear.size(), rows.size());
  for (std::size_t k = 0; k < rows.size(); ++k)
    for (int i = 0; i < 21; ++i)
      ASSERT_EQ(linear[k][i], i >= 1 && i <= 16 ? rows[k][20 + i] : rows[k][i]) << k << " " << i;
  // 0.5 deg is small: theta agrees within 3 % of its excursion over these 30 s (measured
  // 1.3 %; the library test finds the relative difference ~0.1 per degree of elevator over
  // 120 s, so at most 5 % here, less over the first quarter of a phugoid), and they differ.
  double diff = 0, excursion = 0;
  for (const auto& row : rows) {
    diff = std::max(diff, std::abs(row[11] - row[31]));
    excursion = std::max(excursion, std::abs(row[11] - rows[0][11]));
  }
  EXPECT_GT(diff, 0.0);
  EXPECT_LT(diff, 0.03 * excursion);

  const CliResult summary = RunCli(step + " --compare");
  ASSERT_EQ(summary.status, 0) << summary.err;
  for (const char* word : {"nonlinear and linearized models", "linear vs nonlinear", "difference",
                           "nonlinear excursion", "integration  linear:"})
    EXPECT_NE(summary.out.find(word), std::string::npos) << word;
  const CliResult json = RunCli(step + " --compare --json");
  ASSERT_EQ(json.status, 0) << json.err;
  for (const char* key :
       {"\"model\": \"compare\"", "\"linear\"", "\"differences\"", "\"largest\"", "\"excursion\""})
    EXPECT_NE(json.out.find(key), std::string::npos) << key;
  EXPECT_EQ(RunCli(step + " --compare --csv -").out, both.out);  // byte-identical twice
}

TEST(CliResponse, CompareEndsWhereTheNonlinearRunLeavesTheValidity) {
  const std::string csv = ::testing::TempDir() + "navion_compare.csv";
  std::remove(csv.c_str());
  const CliResult r =
      RunCli("step " + Data("navion.yaml") +
             " --altitude 100 --input elevator --amplitude 3 --compare --csv " + csv);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("the nonlinear run left the model's validity at t = "), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("(the comparison ends there)"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_FALSE(std::ifstream(csv).good());  // exit 2: no output installed
}

TEST(CliResponse, LinearRefusesAGustAndCompareExcludesLinear) {
  const std::string inputs = ::testing::TempDir() + "gust.csv";
  std::ofstream(inputs) << "t,wind_z\n0,0\n5,-3\n";
  const CliResult gust =
      RunCli("sim " + Data("b747-cruise.yaml") + " --inputs " + inputs + " --linear --csv -");
  EXPECT_EQ(gust.status, 1);
  EXPECT_NE(gust.err.find("the linear model has no wind input"), std::string::npos) << gust.err;
  EXPECT_TRUE(gust.out.empty());
  const CliResult both = RunCli("step " + Data("b747-cruise.yaml") +
                                " --input elevator --amplitude 1 --linear --compare");
  EXPECT_EQ(both.status, 1);
  EXPECT_NE(both.err.find("--linear excludes --compare"), std::string::npos) << both.err;
  EXPECT_TRUE(both.out.empty());
}

TEST(CliResponse, HugeDurationOrRateIsStatus1NamingTheBound) {
  // duration x rate beyond the 1e6 output samples: a one-line InputError before any allocation
  // (was std::bad_alloc, exit 3), for every command that integrates.
  const std::string b747 = Data("b747-cruise.yaml");
  const std::string inputs = ::testing::TempDir() + "huge_rate.csv";
  std::ofstream(inputs) << "t,aileron\n0,0\n1,0.02\n";
  const std::string loop = "loop " + b747 + " --input elevator --output theta --pid -2,0,0 ";
  for (const std::string& args :
       {"step " + b747 + " --input elevator --amplitude 1 --rate 1e12",
        "step " + b747 + " --input elevator --amplitude 1 --linear --rate 1e12",
        "impulse " + b747 + " --input elevator --amplitude 1 --duration 1e300",
        "sim " + b747 + " --inputs " + inputs + " --rate 1e12",
        "sim " + b747 + " --inputs " + inputs + " --compare --duration 1e300",
        loop + "--nonlinear --duration 1e300", loop + "--nonlinear --rate 1e12"}) {
    const CliResult r = RunCli(args);
    EXPECT_EQ(r.status, 1) << args << "\n" << r.err;
    EXPECT_NE(r.err.find("samples, more than 1e+06; shorten --duration or lower --rate"),
              std::string::npos)
        << args << "\n"
        << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
    EXPECT_TRUE(r.out.empty()) << args;
  }
}

TEST(CliResponse, LinearRunsAStabilityDerivativesFile) {
  // --linear on b747-derivatives.yaml: the 12-state model assembled from AnalyticModel's blocks.
  // Its longitudinal part against the exact step response (convolution of the matrix
  // exponential, linear_response.hpp) of the same elevator -> u, w, q, theta blocks: CVODE at
  // rtol = atol = 1e-10 over 40 s: its global error, ~2e-8 of the signal's peak (w: 5 m/s), and
  // the CSV's 10 digits are inside 1e-7 of max(1, peak) (rad, rad/s, m/s).
  const std::string file = Data("b747-derivatives.yaml");
  const CliResult r = RunCli("step " + file +
                             " --input elevator --amplitude 1 --linear --duration 40 --rate 10 "
                             "--rtol 1e-10 --atol 1e-10 --csv -");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = ParseCsv(r.out);
  ASSERT_EQ(rows.size(), 401u);
  const LinearizedAircraft model = AnalyticModel(LoadAircraft(file).aircraft);
  const double u0 = model.reference.u0;
  // CSV columns (t first): u 4, w 6, q 8, theta 11; the trim value is u0 for u, 0 for the others.
  const struct {
    const char* signal;
    int column;
    double trim;
  } signals[] = {{"u", 4, u0}, {"w", 6, 0.0}, {"q", 8, 0.0}, {"theta", 11, 0.0}};
  for (const auto& s : signals) {
    const TimeResponse exact = StepResponse(MakeStateSpace(model, "elevator", s.signal), 40.0, 0.1);
    ASSERT_EQ(exact.y.size(), rows.size());
    double largest = 0;
    for (double y : exact.y) largest = std::max(largest, std::abs(kDegToRad * y));
    for (std::size_t k = 0; k < rows.size(); ++k) {
      EXPECT_NEAR(rows[k][0], exact.t[k], 1e-12);
      EXPECT_NEAR(rows[k][s.column] - s.trim, kDegToRad * exact.y[k], 1e-7 * std::max(1.0, largest))
          << s.signal << " at t = " << rows[k][0];
    }
    EXPECT_GT(largest, 1e-4) << s.signal;  // the response is not trivially zero
  }
  // The elevator column is trim (unknown: 0) + the step; the lateral states stay at rest.
  EXPECT_NEAR(rows.back()[17], kDegToRad, 1e-12);  // the CSV's 10 significant digits
  EXPECT_EQ(rows.back()[5], 0.0);
  EXPECT_EQ(rows.back()[10], 0.0);
  // Level reference flight: the altitude falls by -z, z' = -u0 theta + w (eq. 2.36, theta0 = 0).
  EXPECT_NEAR(rows[0][16], 12192.0, 1e-9);
  EXPECT_LT(rows.back()[16], rows[0][16]);

  // --compare and the nonlinear run need `aerodynamics`.
  for (const char* extra : {"", " --compare"}) {
    const CliResult no = RunCli("step " + file + " --input elevator --amplitude 1" + extra);
    EXPECT_EQ(no.status, 1) << extra;
    EXPECT_NE(no.err.find("needs an `aerodynamics` block; a stability-derivatives file runs "
                          "--linear"),
              std::string::npos)
        << no.err;
    EXPECT_TRUE(no.out.empty());
  }
}

TEST(CliResponse, PlotsWithGnuplotAndSaysHowToInstallIt) {
  const std::string svg = ::testing::TempDir() + "step.svg";
  const std::string csv = ::testing::TempDir() + "step_plot.csv";
  std::remove(csv.c_str());
  const std::string args = "step " + Data("b747-cruise.yaml") +
                           " --input elevator --amplitude 1 --duration 20 --csv " + csv +
                           " --plot ";
  const CliResult ok = RunCli(args + svg);
  ASSERT_EQ(ok.status, 0) << ok.err;
  std::ifstream f(svg);
  std::stringstream ss;
  ss << f.rdbuf();
  EXPECT_NE(ss.str().find("<svg"), std::string::npos);
  const CliResult dumb = RunCli("step " + Data("b747-cruise.yaml") +
                                " --input elevator --amplitude 1 --duration 20 --plot -");
  ASSERT_EQ(dumb.status, 0) << dumb.err;
  EXPECT_NE(dumb.out.find("pitch angle"), std::string::npos);
  // Without gnuplot on the PATH: a clear error, and no CSV either (outputs are installed only
  // when the command succeeds).
  std::remove(csv.c_str());
  const std::string path = std::getenv("PATH");
  setenv("PATH", "/nonexistent", 1);
  const CliResult missing = RunCli(args + svg);
  setenv("PATH", path.c_str(), 1);
  EXPECT_EQ(missing.status, 1);
  EXPECT_NE(missing.err.find("apt-get install gnuplot-nox"), std::string::npos) << missing.err;
  EXPECT_FALSE(std::ifstream(csv).good());
}

// The pictures read as a report (issue 13): a page of panels 1200 x 900, a single plot 900 x 600;
// panels titled with the quantity and its unit; no legend for a single curve; the input panel
// from the trim (a throttle step of 0.05 from its trim 0.661 runs from 0 to 0.05, so no tick of
// the trim value appears); a gust drawn as the wind's change; the Bode plot in ω with its phase
// ticks every 45°.
TEST(CliResponse, PlotsReadAsAReport) {
  const std::string b747 = Data("b747-cruise.yaml");
  const std::string svg = ::testing::TempDir() + "report.svg";
  auto draw = [&](const std::string& args) {
    std::remove(svg.c_str());
    const CliResult r = RunCli(args + " --plot " + svg);
    EXPECT_EQ(r.status, 0) << args << ": " << r.err;
    return ReadAll(svg);
  };
  const std::string step =
      draw("step " + b747 + " --input throttle --amplitude 0.05 --duration 20");
  for (const char* text : {"width=\"1200\" height=\"900\"", ">pitch angle θ (deg)<",
                           ">control deviation from trim (0..1)<", "> 0.05<", "Mach 0.799"})
    EXPECT_NE(step.find(text), std::string::npos) << text;
  EXPECT_EQ(step.find("> 0.66"), std::string::npos);             // the trim throttle is not drawn
  EXPECT_EQ(step.find("nonlinear</tspan>"), std::string::npos);  // one curve: no legend
  const std::string compare =
      draw("step " + b747 + " --input elevator --amplitude 1 --duration 20 --compare");
  EXPECT_NE(compare.find(">nonlinear</tspan>"), std::string::npos);
  const std::string gust_csv = ::testing::TempDir() + "report_gust.csv";
  std::ofstream(gust_csv) << "t,wind_x\n0,0\n5,0\n6,5\n";
  const std::string gust = draw("sim " + b747 + " --inputs " + gust_csv + " --duration 10");
  for (const char* text : {">gust: wind change from t = 0 (m/s)<", ">wind x (north) (m/s)<"})
    EXPECT_NE(gust.find(text), std::string::npos) << text;
  EXPECT_EQ(gust.find(">control deviation from trim"), std::string::npos);  // no control moved
  std::remove(gust_csv.c_str());
  const std::string bode = draw("freq " + b747);
  for (const char* text : {">ω (rad/s)<", ">-135<", ">-225<"})
    EXPECT_NE(bode.find(text), std::string::npos) << text;
  const std::string map = draw("tf " + b747);
  EXPECT_NE(map.find("width=\"900\" height=\"600\""), std::string::npos);
  std::remove(svg.c_str());
}

TEST(CliResponse, BadInputIsStatus1WithAClearMessage) {
  const std::string b747 = " " + Data("b747-cruise.yaml");
  const std::string step = "step" + b747, elevator = step + " --input elevator --amplitude 1";
  const std::string bad_csv = ::testing::TempDir() + "bad_controls.csv";
  std::ofstream(bad_csv) << "t,elevator\n0,0\n1,x\n";
  const struct {
    std::string args, message;
  } cases[] = {
      {step + " --input flaps --amplitude 1", "unknown control 'flaps'"},
      {step + " --input elevator", "--amplitude"},
      {step + " --input throttle --amplitude 0.5", "throttle: trim 0.661131"},
      {elevator + " --rate 0", "rate must be > 0"},
      {elevator + " --rtol 0", "--rtol must be in [1e-14, 0.001]"},
      {elevator + " --duration -1", "--duration must be > 0"},
      {"impulse" + b747 + " --input elevator --amplitude 1 --width 0", "--width must be > 0"},
      {elevator + " --plot a.pdf", "must end in .svg"},
      {elevator + " --csv - --json", "choose one"},
      {"sim" + b747 + " --inputs " + bad_csv, bad_csv + ":3: elevator: 'x'"},
      {"sim" + b747 + " --inputs /nonexistent.csv",
       "/nonexistent.csv: cannot read the inputs CSV file"},
      {"step " + Data("b747-derivatives.yaml") + " --input elevator --amplitude 1", "aerodynamics"},
  };
  for (const auto& c : cases) ExpectCliError(c.args, 1, c.message);
}

}  // namespace
}  // namespace flightsim::testing
