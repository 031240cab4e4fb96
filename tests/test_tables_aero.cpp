// Tabulated aerodynamics in the aircraft file (aerodynamics.tables): data/navion-tables.yaml
// against the build-up of data/navion.yaml it was tabulated from, interpolation through the
// compiled program against hand values for each extrapolation rule, the moment transfer, and a
// trim on a kink.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>

#include "fixtures.hpp"
#include "flightsim/aircraft_file.hpp"
#include "flightsim/dynamics.hpp"
#include "flightsim/errors.hpp"
#include "flightsim/trim.hpp"
#include "tables_fixtures.hpp"
#include "trim_residual.hpp"

namespace flightsim {
namespace {

using testing::CoefficientsAt;
using testing::DataFile;
using testing::NavionWithAerodynamics;
using testing::ParseTables;
using testing::ScaledResidual;

const Aircraft& Navion() {
  static const Aircraft ac = LoadAircraft(DataFile("navion.yaml")).aircraft;
  return ac;
}
const Aircraft& NavionTables() {
  static const Aircraft ac = LoadAircraft(DataFile("navion-tables.yaml")).aircraft;
  return ac;
}

// The tables hold CL0 + CLa alpha, ... at breakpoints written to the digits of the products
// (0.41 + 4.44 x 0.1 = 0.854), and interpolate linearly: the coefficients are the build-up's
// up to a few rounding errors of values below 10, 1e-14 absolute.
constexpr double kTabulationRoundoff = 1e-14;

TEST(TablesAero, NavionTablesGiveTheBuildUpCoefficients) {
  ASSERT_TRUE(NavionTables().aerodynamics->tables);
  const Eigen::Vector3d controls(-0.07, 0.05, -0.11);
  const Eigen::Vector3d w_B(0.3, -0.2, 0.25);
  // Inside the grid, on a breakpoint, and beyond it on both sides (linear extrapolation).
  for (const double alpha : {-0.23, -0.1, 0.037, 0.2, 0.41}) {
    const AeroCoefficients<double> t =
        CoefficientsAt(NavionTables(), alpha, 0.06, controls, w_B, 0.4);
    const AeroCoefficients<double> b = CoefficientsAt(Navion(), alpha, 0.06, controls, w_B, 0.4);
    EXPECT_NEAR(t.CL, b.CL, kTabulationRoundoff) << alpha;
    EXPECT_NEAR(t.CD, b.CD, kTabulationRoundoff) << alpha;
    EXPECT_NEAR(t.CY, b.CY, kTabulationRoundoff) << alpha;
    EXPECT_NEAR(t.Cl, b.Cl, kTabulationRoundoff) << alpha;
    EXPECT_NEAR(t.Cm, b.Cm, kTabulationRoundoff) << alpha;
    EXPECT_NEAR(t.Cn, b.Cn, kTabulationRoundoff) << alpha;
    EXPECT_NEAR(t.CL_alphadot_hat, b.CL_alphadot_hat, kTabulationRoundoff) << alpha;
  }
}

// The same coefficients give the same trims: the solver stops at 1e-11-ish residuals, so the
// two files agree to 1e-9 (rad, and per unit of throttle) at every trim kind.
TEST(TablesAero, NavionTablesTrimAsTheBuildUp) {
  TrimRequest level, turn, slip, pull;
  turn.bank = 30.0 * kDegToRad;
  slip.sideslip = 4.0 * kDegToRad;
  pull.load_factor = 1.5;
  for (const TrimRequest& req : {level, turn, slip, pull}) {
    const TrimResult t = Trim(NavionTables(), req);
    const TrimResult b = Trim(Navion(), req);
    EXPECT_LT(ScaledResidual(NavionTables(), t), 1e-9);
    EXPECT_NEAR(t.alpha, b.alpha, 1e-9);
    EXPECT_NEAR(t.beta, b.beta, 1e-9);
    EXPECT_NEAR(t.phi, b.phi, 1e-9);
    EXPECT_NEAR(t.elevator, b.elevator, 1e-9);
    EXPECT_NEAR(t.aileron, b.aileron, 1e-9);
    EXPECT_NEAR(t.rudder, b.rudder, 1e-9);
    EXPECT_NEAR(t.throttle, b.throttle, 1e-9);
  }
}

double HandCL(const Aircraft& ac, double alpha) {
  return CoefficientsAt(ac, alpha, 0.0, Eigen::Vector3d::Zero()).CL;
}

// Hand values: linear interpolation of a few decimals, exact to a few ulps of 10.
constexpr double kHand = 1e-14;

TEST(TablesAero, InterpolatesAtBreakpointsBetweenAndOutsideForEachRule) {
  const Aircraft hold = ParseTables(NavionWithAerodynamics(testing::SmallTables("hold")));
  // alpha comes back from the velocity through atan2, to an ulp: kHand covers slope 20 x 1e-16.
  EXPECT_NEAR(HandCL(hold, 0.0), 1.0, kHand);
  EXPECT_NEAR(HandCL(hold, 0.1), 3.0, kHand);
  EXPECT_NEAR(HandCL(hold, 0.3), 4.0, kHand);
  EXPECT_NEAR(HandCL(hold, 0.05), 2.0, kHand);
  EXPECT_NEAR(HandCL(hold, 0.2), 3.5, kHand);
  EXPECT_NEAR(HandCL(hold, -0.1), 1.0, kHand);
  EXPECT_NEAR(HandCL(hold, 0.4), 4.0, kHand);
  const Aircraft linear = ParseTables(NavionWithAerodynamics(testing::SmallTables("linear")));
  EXPECT_NEAR(HandCL(linear, -0.05), 0.0, kHand);  // 1 - 20 x 0.05
  EXPECT_NEAR(HandCL(linear, 0.4), 4.5, kHand);    // 4 + 5 x 0.1
  const Aircraft refuse = ParseTables(NavionWithAerodynamics(testing::SmallTables("refuse")));
  EXPECT_NEAR(HandCL(refuse, 0.2), 3.5, kHand);
  try {
    HandCL(refuse, 0.31);
    ADD_FAILURE() << "no error beyond the grid";
  } catch (const NoSolutionError& e) {
    EXPECT_EQ(std::string(e.what()),
              "table 'aerodynamics.tables.CL[0]': alpha = 0.31 outside its breakpoints [0, 0.3]");
  }
  // The 2-D table: rows alpha 0 and 0.2, columns elevator -0.2, 0, 0.2 (the last fastest).
  const auto Cm = [&](double alpha, double de) {
    return CoefficientsAt(hold, alpha, 0.0, Eigen::Vector3d(de, 0, 0)).Cm;
  };
  EXPECT_NEAR(Cm(0.2, -0.2), 5.0, kHand);
  EXPECT_NEAR(Cm(0.1, 0.1), 0.25 * (2 + 3 + 7 + 9), kHand);  // centre of the cell
  EXPECT_NEAR(Cm(0.05, -0.1), 0.75 * 1.5 + 0.25 * 6.0, kHand);
  EXPECT_NEAR(Cm(0.3, 0.5), 9.0, kHand);  // held on both axes
}

// The transfer from the moment reference centre to the centre of mass, by hand: constant
// body-axis CX = -0.05, CY = 0.1, CZ = -0.5, no moments about the MRC, and the centre of mass
// 0.2 m ahead of, 0.3 m right of and 0.1 m below the MRC. r = MRC from CG = (-0.2, -0.3, -0.1);
// Cl = (r_y CZ - r_z CY)/b, Cm = (r_z CX - r_x CZ)/c, Cn = (r_x CY - r_y CX)/b, at alpha = 0
// where the body and stability axes coincide (Navion c = 1.73736 m, b = 10.18032 m).
TEST(TablesAero, MomentsMoveFromTheReferenceCentreToTheCentreOfMass) {
  const std::string body =
      "aerodynamics:\n"
      "  tables:\n"
      "    axes: body\n"
      "    cg_from_mrc: [0.2, 0.3, 0.1]\n"
      "    CX: [{ breakpoints: { alpha: [-1, 1] }, values: [-0.05, -0.05] }]\n"
      "    CY: [{ breakpoints: { alpha: [-1, 1] }, values: [0.1, 0.1] }]\n"
      "    CZ: [{ breakpoints: { alpha: [-1, 1] }, values: [-0.5, -0.5] }]\n"
      "    Cl: [{ breakpoints: { alpha: [-1, 1] }, values: [0, 0] }]\n"
      "    Cm: [{ breakpoints: { alpha: [-1, 1] }, values: [0, 0] }]\n"
      "    Cn: [{ breakpoints: { alpha: [-1, 1] }, values: [0, 0] }]\n";
  const double c = 1.737360, b = 10.18032;
  const double Cl = (-0.3 * -0.5 - -0.1 * 0.1) / b;    // 0.16 / b
  const double Cm = (-0.1 * -0.05 - -0.2 * -0.5) / c;  // -0.095 / c: nose down, CG ahead
  const double Cn = (-0.2 * 0.1 - -0.3 * -0.05) / b;   // -0.035 / b
  const AeroCoefficients<double> k =
      CoefficientsAt(ParseTables(NavionWithAerodynamics(body)), 0.0, 0.0, Eigen::Vector3d::Zero());
  EXPECT_NEAR(k.Cl, Cl, kHand);
  EXPECT_NEAR(k.Cm, Cm, kHand);
  EXPECT_NEAR(k.Cn, Cn, kHand);
  EXPECT_NEAR(k.CL, 0.5, kHand);
  EXPECT_NEAR(k.CD, 0.05, kHand);
  // The same forces as a stability-axis set (at alpha = 0: CL = -CZ, CD = -CX) move the same.
  std::string stability = body;
  for (const auto& [from, to] :
       {std::pair<std::string, std::string>{"axes: body", "axes: stability"},
        {"CX: [{ breakpoints: { alpha: [-1, 1] }, values: [-0.05, -0.05]",
         "CD: [{ breakpoints: { alpha: [-1, 1] }, values: [0.05, 0.05]"},
        {"CZ: [{ breakpoints: { alpha: [-1, 1] }, values: [-0.5, -0.5]",
         "CL: [{ breakpoints: { alpha: [-1, 1] }, values: [0.5, 0.5]"}})
    stability.replace(stability.find(from), from.size(), to);
  const AeroCoefficients<double> s = CoefficientsAt(ParseTables(NavionWithAerodynamics(stability)),
                                                    0.0, 0.0, Eigen::Vector3d::Zero());
  EXPECT_NEAR(s.Cl, Cl, kHand);
  EXPECT_NEAR(s.Cm, Cm, kHand);
  EXPECT_NEAR(s.Cn, Cn, kHand);
}

// A kink exactly at the trim: the Navion's CL table gets a breakpoint at the trim alpha found
// first, with the lift slope 4.44 below it and 6.0 above (the same CL there, so the trim is the
// same point). The Jacobian at the kink is one-sided; the trim must still converge to the
// solver's tolerance, on the kink.
TEST(TablesAero, TrimExactlyOnABreakpointConverges) {
  const TrimResult first = Trim(NavionTables(), {});
  const double a = first.alpha;
  const double CL_a = 0.41 + 4.44 * a;
  const std::string text = testing::FileText(DataFile("navion-tables.yaml"));
  const std::string from =
      "      - breakpoints: { alpha: [-0.1, 0.0, 0.1, 0.2, 0.3] }\n"
      "        values: [-0.034, 0.41, 0.854, 1.298, 1.742]";
  const std::string to = "      - breakpoints: { alpha: " + testing::List({-0.1, a, 0.3}) +
                         " }\n        values: " +
                         testing::List({CL_a - 4.44 * (a + 0.1), CL_a, CL_a + 6.0 * (0.3 - a)});
  std::string kinked = text;
  ASSERT_NE(kinked.find(from), std::string::npos);
  kinked.replace(kinked.find(from), from.size(), to);
  const Aircraft ac = ParseTables(kinked);
  const TrimResult t = Trim(ac, {});
  EXPECT_LT(ScaledResidual(ac, t), 1e-9);
  EXPECT_NEAR(t.alpha, a, 1e-9);
  EXPECT_NEAR(t.elevator, first.elevator, 1e-9);
}

}  // namespace
}  // namespace flightsim
