// Reliability of the solvers, round two (issue 15 items 2, 3, 10, 11, 14): a failed trim is a
// NoSolutionError and prints nothing, breakpoints next to output times integrate, tolerances
// and loop gains are bounded, library messages name API fields, and one number formatter.
#include <dirent.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <regex>
#include <string>
#include <vector>

#include "fixtures.hpp"
#include "flightsim/aircraft_file.hpp"
#include "flightsim/dynamics.hpp"
#include "flightsim/errors.hpp"
#include "flightsim/format.hpp"
#include "flightsim/inputs.hpp"
#include "flightsim/integrator.hpp"
#include "flightsim/loop.hpp"
#include "flightsim/simulation.hpp"
#include "flightsim/transfer.hpp"
#include "flightsim/trim.hpp"

namespace flightsim {
namespace {

using testing::DataFile;

const Aircraft& Navion() { return testing::BundledAircraft("navion.yaml"); }

// ---- Trim: success is judged afresh, failures are one NoSolutionError, nothing is logged ----

// Aircraft the loader accepts today (or that a program builds in code, past any loader) on
// which the old test `final_cost < 1e-20` passed with nan or inf results: every one must be a
// NoSolutionError, and Ceres/glog must write nothing on stderr.
TEST(TrimReliability, ExtremeAircraftAreNoSolutionAndSilent) {
  const struct {
    const char* what;
    void (*edit)(Aircraft&);
  } cases[] = {
      {"mass 4e-320 (denormal)", [](Aircraft& a) { a.mass = 4e-320; }},
      // Converged on vanishing angular accelerations with the moments unbalanced (exit 0, an
      // elevator of 0.023 deg for 0.041 deg) before the moment check.
      {"inertia 1e300", [](Aircraft& a) { a.inertia.Ixx = a.inertia.Iyy = 1e300; }},
      {"wing area 1e300", [](Aircraft& a) { a.geometry.S = 1e300; }},
      {"chord 1e300", [](Aircraft& a) { a.geometry.c = 1e300; }},
      {"density exponent 1e300", [](Aircraft& a) { a.propulsion.density_exponent = 1e300; }},
      {"density 1e300", [](Aircraft& a) { a.condition.density = 1e300; }},
  };
  for (const auto& c : cases) {
    Aircraft ac = Navion();
    c.edit(ac);
    ::testing::internal::CaptureStderr();
    try {
      const TrimResult t = Trim(ac, {});
      ADD_FAILURE() << c.what << ": trimmed with residual " << t.residual << ", load factor "
                    << t.load_factor << ", thrust " << t.thrust;
    } catch (const NoSolutionError& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.rfind("no trim: ", 0), 0u) << c.what << ": " << what;
      EXPECT_EQ(what.find('\n'), std::string::npos) << c.what << ": " << what;
    }
    EXPECT_EQ(::testing::internal::GetCapturedStderr(), "") << c.what;
  }
}

// Whatever Trim returns is finite and satisfies the model afresh: the scaled residual of the
// six accelerations below 1e-9 (the solver's test, 0.5 |r|^2 < 1e-20, bounds |r| by 1.4e-10).
TEST(TrimReliability, AReturnedTrimIsFiniteAndBalanced) {
  for (double speed : {30.0, 53.64, 90.0}) {
    Aircraft ac = Navion();
    ac.condition.speed = speed;
    try {
      const TrimResult t = Trim(ac, {});
      for (double v : {t.alpha, t.theta, t.elevator, t.throttle, t.thrust, t.load_factor})
        EXPECT_TRUE(std::isfinite(v)) << speed;
      const StateVector<double> f = StateDerivative(ac, t.x, t.u, t.environment);
      EXPECT_LT(f.segment<3>(kU).cwiseAbs().maxCoeff() / kGravity, 1e-9) << speed;
    } catch (const NoSolutionError& e) {
      // A speed the Navion cannot fly (a control past its limit) is a stated failure.
      EXPECT_NE(std::string(e.what()).find("no trim: "), std::string::npos) << e.what();
    }
  }
}

// A request of the four manoeuvre fields (turn rate, bank, sideslip, load factor), the rest
// default.
TrimRequest Maneuver(std::optional<double> turn_rate, std::optional<double> bank,
                     std::optional<double> sideslip, std::optional<double> load_factor) {
  TrimRequest r;
  r.turn_rate = turn_rate;
  r.bank = bank;
  r.sideslip = sideslip;
  r.load_factor = load_factor;
  return r;
}

TEST(TrimReliability, RequestMessagesNameTheApiField) {
  const struct {
    TrimRequest request;
    const char* message;
  } cases[] = {
      {Maneuver(std::nullopt, 1.5, std::nullopt, std::nullopt),
       "trim: TrimRequest::bank must be within (-80, 80) deg"},
      {Maneuver(2.0, std::nullopt, std::nullopt, std::nullopt),
       "trim: TrimRequest::turn_rate must be within [-57.3, 57.3] deg/s"},
      {Maneuver(std::nullopt, std::nullopt, 0.6, std::nullopt),
       "trim: TrimRequest::sideslip must be within (-30, 30) deg"},
      {Maneuver(std::nullopt, std::nullopt, std::nullopt, 11.0),
       "trim: TrimRequest::load_factor must be in (0, 10]"},
  };
  for (const auto& c : cases) {
    try {
      Trim(Navion(), c.request);
      ADD_FAILURE() << c.message;
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()), c.message);
    }
  }
}

// ---- Breakpoints next to output times (issue 15 item 3) ----

// x' = 1 from the breakpoint b on, 0 before: x(t) = max(0, t - b). BDF integrates a linear
// function exactly, so away from the restart the only error is rounding.
struct RampFrom {
  double b;
  int Size() const { return 1; }
  void Rhs(double t, const double*, double* f) const { f[0] = t >= b ? 1.0 : 0.0; }
};

TEST(IntegratorBreakpoints, ABreakpointOneRoundingFromAnOutputTimeIntegrates) {
  // 0.3 against 3 x 0.1 = 0.30000000000000004, 0.7 against 7 x 0.1, 2.3 against 23 x 0.1, one
  // ulp on either side, and a breakpoint one ulp after t0 or before t_final.
  const double cases[] = {0.3,
                          0.7,
                          2.3,
                          std::nextafter(0.3, 0.0),
                          std::nextafter(0.30000000000000004, 1.0),
                          std::nextafter(0.0, 1.0),
                          std::nextafter(5.0, 0.0)};
  for (double b : cases) {
    const IntegrationResult r =
        Integrate(RampFrom{b}, Eigen::VectorXd::Zero(1), {0.0, 5.0, 10.0, {b}});
    ASSERT_EQ(r.trajectory.t.size(), 51u) << b;
    for (std::size_t k = 0; k < r.trajectory.t.size(); ++k) {
      const double t = r.trajectory.t[k];
      EXPECT_DOUBLE_EQ(t, static_cast<double>(k) * 0.1) << b;  // the grid, unchanged
      // The restart is within a few ulps of b: x differs from max(0, t - b) by that and by the
      // tolerance of the error control on a ramp (rtol 1e-8 of x <= 5, atol 1e-8): 1e-7.
      EXPECT_NEAR(r.trajectory.x[k], std::max(0.0, t - b), 1e-7) << b << " at " << t;
    }
  }
}

// A 10 kHz history (breakpoints every 1e-4 s, as a CSV reader parses them) under a 10 Hz grid.
TEST(IntegratorBreakpoints, ATenKilohertzHistoryIntegrates) {
  std::vector<double> breaks;
  for (int k = 1; k < 20000; ++k) {
    char text[32];
    std::snprintf(text, sizeof text, "%.4f", k * 1e-4);
    breaks.push_back(std::strtod(text, nullptr));
  }
  const IntegrationResult r =
      Integrate(RampFrom{0.3}, Eigen::VectorXd::Zero(1), {0.0, 2.0, 10.0, breaks});
  ASSERT_EQ(r.trajectory.t.size(), 21u);
  EXPECT_NEAR(r.trajectory.x.back(), 1.7, 1e-7);  // max(0, 2 - 0.3), tolerance as above
  EXPECT_GT(r.stats.restarts, 19000);             // every breakpoint but the merged ones
}

// ---- Tolerances bounded (issue 15 item 10) ----

TEST(IntegratorTolerances, OutsideTheirRangeAreInputErrorsNamingTheField) {
  const struct {
    double rtol, atol;
    const char* message;
  } cases[] = {
      {10.0, 1e-8, "IntegratorOptions::rtol must be in [1e-14, 0.001], got 10"},
      {1e-30, 1e-8, "IntegratorOptions::rtol must be in [1e-14, 0.001], got 1e-30"},
      {0.0, 1e-8, "IntegratorOptions::rtol must be in [1e-14, 0.001], got 0"},
      {std::nan(""), 1e-8, "IntegratorOptions::rtol must be in [1e-14, 0.001], got nan"},
      {1e-8, 1e300, "IntegratorOptions::atol must be in [1e-14, 0.0001], got 1e+300"},
      {1e-8, 0.00010000001,
       "IntegratorOptions::atol must be in [1e-14, 0.0001], got 0.00010000001"},
      {1e-8, -1.0, "IntegratorOptions::atol must be in [1e-14, 0.0001], got -1"},
  };
  for (const auto& c : cases) {
    IntegratorOptions o;
    o.rtol = c.rtol;
    o.atol = c.atol;
    try {
      Integrate(RampFrom{0.5}, Eigen::VectorXd::Zero(1), {0.0, 1.0, 10.0, {}}, o);
      ADD_FAILURE() << c.message;
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()), c.message);
    }
  }
  IntegratorOptions edge;  // the bounds themselves are legal
  edge.rtol = kMaxRelativeTolerance;
  edge.atol = kMaxAbsoluteTolerance;
  EXPECT_NO_THROW(Integrate(RampFrom{0.5}, Eigen::VectorXd::Zero(1), {0.0, 1.0, 10.0, {}}, edge));
}

// ---- Bad numbers of the library's inputs (issue 15 items 14, 17, 18) ----

TEST(LibraryInputs, NonFiniteStartsHugeWindsAndGainsAreInputErrors) {
  const double nan = std::nan("");
  const auto message = [](auto f) {
    try {
      f();
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no InputError");
  };
  EXPECT_EQ(message([&] { StepInput(kElevator, 0.01, nan); }),
            "StepInput(start) must be finite, got nan");
  EXPECT_EQ(message([&] { ImpulseInput(kElevator, 0.01, 0.1, nan); }),
            "ImpulseInput(start) must be finite, got nan");
  EXPECT_EQ(message([&] { DoubletInput(kElevator, 0.01, 1.0, nan); }),
            "DoubletInput(start) must be finite, got nan");

  const TrimResult trim = Trim(Navion(), {});
  std::vector<InputRow> rows(2);
  rows[1].t = 1.0;
  rows[1].wind_E = Eigen::Vector3d(0, 0, 1e300);
  SimulationOptions sim;
  sim.duration = 2;
  EXPECT_EQ(message([&] { SimulateNonlinear(Navion(), trim, InputHistory(rows), sim); }),
            "inputs: the wind (wind_x, wind_y, wind_z, plus InputHistory::AddWind) at t = 1 s is "
            "1e+300 m/s; it must be finite and at most 150 m/s");

  LoopDesign pid;
  pid.kp = pid.ki = pid.kd = 1e308;
  EXPECT_EQ(message([&] { MakeCompensator(pid); }),
            "LoopDesign::kp/ki/kd: gains must be within +-1e+06 (SI, per rad of error), got "
            "1e+308");
  EXPECT_EQ(message([&] {
              LogSpace(0.1, 10.0, 2147483647);
            }).rfind("LogSpace(points): must be in [2, 100000]", 0),
            0u);
}

// ---- One vocabulary per layer (issue 10 item 3) ----

// No string literal of the library (src/, include/flightsim/) names a command-line flag: the
// library speaks of API fields, the CLI maps them (apps/flightsim/flag_vocabulary.cpp).
TEST(Vocabulary, NoLibraryStringNamesAFlag) {
  const std::string root = std::string(FLIGHTSIM_DATA_DIR) + "/..";
  const std::regex literal_with_flag("\"([^\"\\\\]|\\\\.)*--[a-z]([^\"\\\\]|\\\\.)*\"");
  int files = 0;
  for (const char* dir : {"/src", "/include/flightsim"}) {
    DIR* d = opendir((root + dir).c_str());
    ASSERT_NE(d, nullptr) << root + dir;
    while (const dirent* e = readdir(d)) {
      const std::string name = e->d_name;
      if (name.size() < 4 ||
          (name.substr(name.size() - 4) != ".cpp" && name.substr(name.size() - 4) != ".hpp"))
        continue;
      ++files;
      std::ifstream in(root + dir + "/" + name);
      std::string line;
      for (int n = 1; std::getline(in, line); ++n) {
        const std::size_t comment = line.find("//");
        const std::string code = line.substr(0, comment);  // no "//" inside these literals
        EXPECT_FALSE(std::regex_search(code, literal_with_flag))
            << dir << "/" << name << ":" << n << ": " << line;
      }
    }
    closedir(d);
  }
  EXPECT_GT(files, 20);
}

// ---- One number formatter (issue 10 item 3, issue 15 item 18) ----

TEST(FormatNumber, ShortExponentsAndEnoughDigitsToDifferFromTheBound) {
  EXPECT_EQ(FormatNumber(std::numeric_limits<double>::max()), "1.79769e+308");
  EXPECT_EQ(FormatNumber(1e300), "1e+300");
  EXPECT_EQ(FormatNumber(0.5), "0.5");
  EXPECT_EQ(FormatNumber(std::nan("")), "nan");
  EXPECT_EQ(FormatNumber(-std::numeric_limits<double>::infinity()), "-inf");
  EXPECT_EQ(FormatNumber(20000.0000001, 20000.0), "20000.0000001");
  EXPECT_EQ(FormatNumber(20000.0, 20000.0), "20000");
  EXPECT_EQ(FormatNumber(30000.0, 20000.0), "30000");
  EXPECT_EQ(FormatNumber(std::nextafter(20000.0, 1e9), 20000.0), "20000.000000000004");
}

}  // namespace
}  // namespace flightsim
