// The integrator's choice of Adams-Moulton or BDF from the stiffness of the Jacobian at the start
// (IntegratorOptions::method = kAuto), and the accuracy of the chosen method on the 600 s 747
// elevator step against a far tighter reference run.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <unsupported/Eigen/MatrixFunctions>

#include "fixtures.hpp"
#include "flightsim/aircraft_file.hpp"
#include "flightsim/errors.hpp"
#include "flightsim/inputs.hpp"
#include "flightsim/integrator.hpp"
#include "flightsim/simulation.hpp"
#include "flightsim/trim.hpp"
#include "linear_systems.hpp"

namespace flightsim::testing {
namespace {

// x' = A x: LinearOde leaves the method choice to the difference quotients of f,
// LinearOdeWithJacobian gives it the exact Jacobian (linear_systems.hpp).

// A slow mode at -0.1 and a fast one at `fast`, coupled.
Eigen::MatrixXd TwoRates(double fast) {
  Eigen::MatrixXd A(2, 2);
  A << -0.1, 0.05,  //
      0.0, fast;
  return A;
}

TEST(IntegratorMethod, AutoTakesAdamsForANonStiffSystemAndBdfForAStiffOne) {
  const IntegrationSpan span{0.0, 10.0, 10.0, {}};
  const Eigen::Vector2d x0(1.0, 1.0);
  // Ratio |-2| / max(0.1, 1 / 10 s) = 20: not stiff.
  const IntegrationResult mild = Integrate(LinearOdeWithJacobian{{TwoRates(-2.0)}}, x0, span);
  EXPECT_EQ(mild.stats.method, IntegrationMethod::kAdams);
  EXPECT_NEAR(mild.stats.stiffness_ratio, 20.0, 1e-9);  // exact eigenvalues of a triangular A
  // Ratio 1e4 / 0.1 = 1e5: stiff. The same from difference quotients (no Jacobian()), whose
  // relative error ~sqrt(eps) = 1.5e-8 moves the ratio by far less than 1 %.
  const IntegrationResult stiff = Integrate(LinearOdeWithJacobian{{TwoRates(-1e4)}}, x0, span);
  EXPECT_EQ(stiff.stats.method, IntegrationMethod::kBdf);
  EXPECT_NEAR(stiff.stats.stiffness_ratio, 1e5, 1e-6 * 1e5);
  const IntegrationResult quotients = Integrate(LinearOde{TwoRates(-1e4)}, x0, span);
  EXPECT_EQ(quotients.stats.method, IntegrationMethod::kBdf);
  EXPECT_NEAR(quotients.stats.stiffness_ratio, 1e5, 1e-2 * 1e5);
  // BDF on the stiff system takes 209 steps where Adams-Moulton, held to its low A-stable orders
  // or to h |lambda| inside its stability region, takes 560: more than twice.
  IntegratorOptions adams;
  adams.method = IntegrationMethod::kAdams;
  const IntegrationResult forced =
      Integrate(LinearOdeWithJacobian{{TwoRates(-1e4)}}, x0, span, adams);
  EXPECT_EQ(forced.stats.method, IntegrationMethod::kAdams);
  EXPECT_GT(forced.stats.steps, 2 * stiff.stats.steps);
  // Both methods answer to the tolerance: against the matrix exponential at t = 10 s, the global
  // error a modest multiple of rtol |x| + atol (rtol = atol = 1e-8, |x| <= 1): 1e-6.
  const Eigen::Vector2d exact = (TwoRates(-1e4) * 10.0).exp() * x0;
  for (const IntegrationResult* r : {&stiff, &forced})
    EXPECT_LT((r->trajectory.State(r->trajectory.t.size() - 1) - exact).cwiseAbs().maxCoeff(),
              1e-6);
}

TEST(IntegratorMethod, AnExplicitMethodIsTaken) {
  IntegratorOptions bdf;
  bdf.method = IntegrationMethod::kBdf;
  const IntegrationResult r = Integrate(LinearOdeWithJacobian{{TwoRates(-2.0)}},
                                        Eigen::Vector2d(1, 1), {0.0, 1.0, 10.0, {}}, bdf);
  EXPECT_EQ(r.stats.method, IntegrationMethod::kBdf);
  EXPECT_EQ(r.stats.stiffness_ratio, 0.0);  // not computed
}

TEST(IntegratorMethod, NamesAreTheCommandLinesAndPythonsWords) {
  for (IntegrationMethod m :
       {IntegrationMethod::kAuto, IntegrationMethod::kAdams, IntegrationMethod::kBdf})
    EXPECT_EQ(IntegrationMethodNamed(IntegrationMethodName(m)), m);
  EXPECT_STREQ(IntegrationMethodName(IntegrationMethod::kAdams), "adams");
  try {
    IntegrationMethodNamed("Adams");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "IntegratorOptions::method must be auto, adams or bdf, got 'Adams'");
  }
}

// Largest |x - x_ref| over the 6001 samples of the 600 s 747 elevator step, over the state's
// excursion in the reference (a BDF run at rtol = atol = 1e-12, which an Adams-Moulton run at
// 1e-13 matches to 1.5e-9 of each excursion), the worst over the states. A state moved by less
// than 1e-6 (m, m/s, rad, rad/s) is one a symmetric longitudinal step leaves alone: its
// "excursion" is rounding noise of 1e-11 and below.
double WorstRelativeError(const IntegratorOptions& integrator) {
  const Aircraft ac = LoadAircraft(DataFile("b747-cruise.yaml")).aircraft;
  const TrimResult trim = Trim(ac, {});
  const InputHistory step = StepInput(kElevator, 1.0 * kDegToRad, 0.0);
  SimulationOptions opt;
  opt.duration = 600.0;
  opt.integrator = integrator;
  const SimulationResult run = SimulateNonlinear(ac, trim, step, opt);
  EXPECT_EQ(run.stats.method, IntegrationMethod::kAdams);  // kAuto: the 747 is not stiff
  SimulationOptions tight = opt;
  tight.integrator.rtol = tight.integrator.atol = 1e-12;
  tight.integrator.method = IntegrationMethod::kBdf;
  const SimulationResult ref = SimulateNonlinear(ac, trim, step, tight);
  EXPECT_EQ(run.trajectory.t.size(), ref.trajectory.t.size());
  double worst = 0;
  for (int i = 0; i < kNumStates; ++i) {
    double excursion = 0, error = 0;
    for (std::size_t k = 0; k < ref.trajectory.t.size(); ++k) {
      excursion = std::max(excursion, std::abs(ref.trajectory.State(k)[i] - trim.x[i]));
      error = std::max(error, std::abs(run.trajectory.State(k)[i] - ref.trajectory.State(k)[i]));
    }
    if (excursion >= 1e-6) worst = std::max(worst, error / excursion);
  }
  return worst;
}

// The bar at the default tolerances (rtol = atol = 1e-8): every state within 1e-6 of its
// excursion. Adams-Moulton (orders up to 6) is at 3.5e-7; the BDF run it replaces was at 3.2e-6.
TEST(IntegratorMethod, The747ElevatorStepIsWithinOneMillionthOfEachExcursion) {
  EXPECT_LT(WorstRelativeError({}), 1e-6);
}

}  // namespace
}  // namespace flightsim::testing
