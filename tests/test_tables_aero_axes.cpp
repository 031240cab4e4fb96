// A body-axis set and a stability-axis set of the same aircraft agree: the Navion's build-up
// (data/navion-tables.yaml, stability axes) tabulated here in body axes on an alpha grid, and
// the exact Jacobian of the tabulated model against central differences.
#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "fixtures.hpp"
#include "flightsim/aircraft_file.hpp"
#include "flightsim/dynamics.hpp"
#include "flightsim/trim.hpp"
#include "jacobian_check.hpp"
#include "tables_fixtures.hpp"
#include "trim_residual.hpp"

namespace flightsim {
namespace {

using testing::CoefficientsAt;
using testing::DataFile;
using testing::List;
using testing::NavionWithAerodynamics;
using testing::ParseTables;

// Nelson's Navion derivatives (data/navion.yaml).
constexpr double CL0 = 0.41, CLa = 4.44, CLq = 3.8, CLde = 0.355, CD0 = 0.05, CDa = 0.33;
constexpr double Cma = -0.683, Cmadot = -4.36, Cmq = -9.96, Cmde = -0.923;
constexpr double CYb = -0.564, CYdr = 0.157;
constexpr double Clb = -0.074, Clp = -0.41, Clr = 0.107, Clda = -0.134, Cldr = 0.107;
constexpr double Cnb = 0.071, Cnp = -0.0575, Cnr = -0.125, Cnda = 0.0035, Cndr = -0.072;

// One table over alpha, or over alpha and a second variable on [lo, hi] whose value is
// f(alpha) times that variable (the build-up is linear in it), or over alpha times a rate.
std::string Table(const std::vector<double>& alpha, const std::function<double(double)>& f,
                  const std::string& second = "", double lo = 0, double hi = 0,
                  const std::string& times = "") {
  std::vector<double> values;
  for (const double a : alpha) {
    if (second.empty()) {
      values.push_back(f(a));
    } else {
      values.push_back(f(a) * lo);
      values.push_back(f(a) * hi);
    }
  }
  std::string s = "      - breakpoints: { alpha: " + List(alpha);
  if (!second.empty()) s += ", " + second + ": " + List({lo, hi});
  s += " }\n        values: " + List(values) + "\n        extrapolate: linear\n";
  if (!times.empty()) s += "        times: " + times + "\n";
  return s;
}

// The build-up in body axes at every alpha of the grid: CX = CL sin a - CD cos a,
// CZ = -CL cos a - CD sin a, Cl_b = Cl_s cos a - Cn_s sin a, Cn_b = Cl_s sin a + Cn_s cos a,
// with the stability-axis rates p_s = p cos a + r sin a, r_s = -p sin a + r cos a.
std::string BodySet(const std::vector<double>& alpha) {
  using std::cos;
  using std::sin;
  const auto CL = [](double a) { return CL0 + CLa * a; };
  const auto CD = [](double a) { return CD0 + CDa * a; };
  // d(Cl_s)/dp_b, d(Cl_s)/dr_b and the same of Cn_s.
  const auto lp = [](double a) { return Clp * cos(a) - Clr * sin(a); };
  const auto lr = [](double a) { return Clp * sin(a) + Clr * cos(a); };
  const auto np = [](double a) { return Cnp * cos(a) - Cnr * sin(a); };
  const auto nr = [](double a) { return Cnp * sin(a) + Cnr * cos(a); };
  const auto roll = [](double l, double n) {
    return [l, n](double a) { return l * cos(a) - n * sin(a); };
  };
  const auto yaw = [](double l, double n) {
    return [l, n](double a) { return l * sin(a) + n * cos(a); };
  };
  std::string s = "aerodynamics:\n  alpha_max: 0.25\n  tables:\n    axes: body\n";
  s += "    CX:\n" + Table(alpha, [&](double a) { return CL(a) * sin(a) - CD(a) * cos(a); }) +
       Table(
           alpha, [](double a) { return CLde * sin(a); }, "elevator", -0.35, 0.35) +
       Table(
           alpha, [](double a) { return CLq * sin(a); }, "", 0, 0, "q_hat");
  s += "    CZ:\n" + Table(alpha, [&](double a) { return -CL(a) * cos(a) - CD(a) * sin(a); }) +
       Table(
           alpha, [](double a) { return -CLde * cos(a); }, "elevator", -0.35, 0.35) +
       Table(
           alpha, [](double a) { return -CLq * cos(a); }, "", 0, 0, "q_hat");
  s += "    CY:\n" +
       Table(
           alpha, [](double) { return CYb; }, "beta", -0.3, 0.3) +
       Table(
           alpha, [](double) { return CYdr; }, "rudder", -0.5, 0.5);
  s += "    Cm:\n" + Table(alpha, [](double a) { return Cma * a; }) +
       Table(
           alpha, [](double) { return Cmde; }, "elevator", -0.35, 0.35) +
       Table(
           alpha, [](double) { return Cmq; }, "", 0, 0, "q_hat") +
       Table(
           alpha, [](double) { return Cmadot; }, "", 0, 0, "alphadot_hat");
  s += "    Cl:\n" + Table(alpha, roll(Clb, Cnb), "beta", -0.3, 0.3) +
       Table(alpha, roll(Clda, Cnda), "aileron", -0.35, 0.35) +
       Table(alpha, roll(Cldr, Cndr), "rudder", -0.5, 0.5) +
       Table(
           alpha, [&](double a) { return roll(lp(a), np(a))(a); }, "", 0, 0, "p_hat") +
       Table(
           alpha, [&](double a) { return roll(lr(a), nr(a))(a); }, "", 0, 0, "r_hat");
  s += "    Cn:\n" + Table(alpha, yaw(Clb, Cnb), "beta", -0.3, 0.3) +
       Table(alpha, yaw(Clda, Cnda), "aileron", -0.35, 0.35) +
       Table(alpha, yaw(Cldr, Cndr), "rudder", -0.5, 0.5) +
       Table(
           alpha, [&](double a) { return yaw(lp(a), np(a))(a); }, "", 0, 0, "p_hat") +
       Table(
           alpha, [&](double a) { return yaw(lr(a), nr(a))(a); }, "", 0, 0, "r_hat");
  return s;
}

const Aircraft& NavionTables() {
  static const Aircraft ac = LoadAircraft(DataFile("navion-tables.yaml")).aircraft;
  return ac;
}

// -0.1 to 0.3 rad every 0.02, and the stability set's level trim alpha.
std::vector<double> Grid() {
  std::vector<double> alpha;
  for (int i = 0; i <= 20; ++i) alpha.push_back(-0.1 + 0.02 * i);
  alpha.push_back(Trim(NavionTables(), {}).alpha);
  std::sort(alpha.begin(), alpha.end());
  return alpha;
}

const Aircraft& NavionBody() {
  static const Aircraft ac = ParseTables(NavionWithAerodynamics(BodySet(Grid())));
  return ac;
}

// At a breakpoint of alpha the body set's tables hold the build-up rotated exactly, and every
// other variable enters linearly: the two sets agree to rounding (the rotation and back, values
// below 10: 1e-13) for any sideslip, deflection and rate.
TEST(TablesAeroAxes, BodyAndStabilitySetsAgreeAtTheBreakpoints) {
  const Eigen::Vector3d controls(-0.07, 0.05, -0.11), w_B(0.3, -0.2, 0.25);
  for (const double alpha : {-0.1, 0.04, 0.2, 0.3}) {
    const AeroCoefficients<double> b =
        CoefficientsAt(NavionBody(), alpha, 0.06, controls, w_B, 0.4);
    const AeroCoefficients<double> s =
        CoefficientsAt(NavionTables(), alpha, 0.06, controls, w_B, 0.4);
    EXPECT_NEAR(b.CL, s.CL, 1e-13) << alpha;
    EXPECT_NEAR(b.CD, s.CD, 1e-13) << alpha;
    EXPECT_NEAR(b.CY, s.CY, 1e-13) << alpha;
    EXPECT_NEAR(b.Cl, s.Cl, 1e-13) << alpha;
    EXPECT_NEAR(b.Cm, s.Cm, 1e-13) << alpha;
    EXPECT_NEAR(b.Cn, s.Cn, 1e-13) << alpha;
  }
}

// The trim alpha is a breakpoint of the body set, so both trim to the same point: 1e-9 (rad,
// per unit throttle) leaves a factor 100 over the solver's residuals. The sideslip trim sits
// between breakpoints (alpha moves with beta), where the body set's chords of sin and cos
// differ from the build-up by h^2/8 |f''| = 0.02^2/8 x 2 = 1e-4 of a coefficient of order 1:
// alpha to 1e-4 rad.
TEST(TablesAeroAxes, BodyAndStabilitySetsTrimAlike) {
  const TrimResult b = Trim(NavionBody(), {});
  const TrimResult s = Trim(NavionTables(), {});
  EXPECT_LT(testing::ScaledResidual(NavionBody(), b), 1e-9);
  EXPECT_NEAR(b.alpha, s.alpha, 1e-9);
  EXPECT_NEAR(b.elevator, s.elevator, 1e-9);
  EXPECT_NEAR(b.throttle, s.throttle, 1e-9);
  TrimRequest slip;
  slip.sideslip = 4.0 * kDegToRad;
  const TrimResult bs = Trim(NavionBody(), slip);
  const TrimResult ss = Trim(NavionTables(), slip);
  EXPECT_LT(testing::ScaledResidual(NavionBody(), bs), 1e-9);
  EXPECT_NEAR(bs.alpha, ss.alpha, 1e-4);
  EXPECT_NEAR(bs.aileron, ss.aileron, 1e-3);
  EXPECT_NEAR(bs.rudder, ss.rudder, 1e-3);
}

// The Jacobian of the state derivative by ceres::Jet against central differences, inside a
// cell of every table (alpha 0.0537 between 0.04 and 0.06, and no other variable on a
// breakpoint), with alphadot terms. Step h = 1e-6 max(1, |x_j|): inside a cell the tables are
// affine, so the truncation error is h^2 times the curvature of the trigonometry and the air
// data (< 1e-9) and rounding eps |f| / h < 2e-16 x 100 / 1e-6 = 2e-8; tolerance 1e-6 max(1,
// |J|), while a lost chain-rule term is off by a table's slope (> 1e-3).
TEST(TablesAeroAxes, JetJacobianMatchesCentralDifferences) {
  const Aircraft& ac = NavionBody();
  Environment env;
  const StateVector<double> x = testing::JacobianCheckState(60.0, 0.0537, 0.031, 300.0);
  ControlVector<double> u;
  u << -0.037, 0.019, -0.023, 0.6;
  testing::ExpectJetJacobianMatchesCentralDifferences(ac, x, u, env);
}

}  // namespace
}  // namespace flightsim
