// The nonlinear closed loop (controller inside the CVODE run) against the linear closed loop of
// an independent central-difference linearization, and its anti-windup at a control limit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "fixtures.hpp"
#include "flightsim/aircraft_file.hpp"
#include "flightsim/dynamics.hpp"
#include "flightsim/loop.hpp"
#include "flightsim/loop_simulation.hpp"
#include "flightsim/trim.hpp"
#include "linear_systems.hpp"

namespace flightsim::testing {
namespace {

// The body-axes longitudinal block [u, w, q, theta] x elevator by central differences of the
// model at the trim (steps 1e-6 of the variable's scale): independent of the library's
// linearization.
StateSpace PitchPlantByDifferences(const Aircraft& ac, const TrimResult& trim) {
  const int idx[4] = {kU, kW, kQ, kTheta};
  StateSpace ss;
  ss.A.resize(4, 4);
  ss.B.resize(4);
  auto f = [&](const StateVector<double>& x, const ControlVector<double>& u) {
    return StateDerivative(ac, x, u, trim.environment);
  };
  for (int j = 0; j < 4; ++j) {
    const double h = 1e-6 * (idx[j] == kU || idx[j] == kW ? trim.condition.speed : 1.0);
    StateVector<double> xp = trim.x, xm = trim.x;
    xp[idx[j]] += h;
    xm[idx[j]] -= h;
    const StateVector<double> d = (f(xp, trim.u) - f(xm, trim.u)) / (2 * h);
    for (int i = 0; i < 4; ++i) ss.A(i, j) = d[idx[i]];
  }
  ControlVector<double> up = trim.u, um = trim.u;
  up[kElevator] += 1e-6;
  um[kElevator] -= 1e-6;
  const StateVector<double> d = (f(trim.x, up) - f(trim.x, um)) / 2e-6;
  for (int i = 0; i < 4; ++i) ss.B(i) = d[idx[i]];
  ss.C = Eigen::RowVector4d(0, 0, 0, 1);
  ss.states = {"u", "w", "q", "theta"};
  return ss;
}

TEST(LoopSimulation, SmallReferenceAgreesWithTheLinearClosedLoop) {
  const Aircraft ac = LoadAircraft(DataFile("b747-cruise.yaml")).aircraft;
  const TrimResult trim = Trim(ac, {});
  const LoopAnalysis a =
      AnalyzeLoop(LoopPlantOf(PitchPlantByDifferences(ac, trim)), PitchAttitudeHold());
  ASSERT_TRUE(a.stable);
  const double r = 0.1 * kDegToRad;
  SimulationOptions opt;
  opt.duration = 20.0;
  opt.rate = 10.0;
  const ClosedLoopRun run =
      SimulateClosedLoop(ac, trim, "elevator", {{"theta", 1.0}}, PitchAttitudeHold(), r, opt);
  ASSERT_FALSE(run.simulation.stop_reason);
  const ClosedLoopStep linear = ReferenceStep(a, r, 20.0);
  // Compare at the nonlinear samples (t = k/10 s) with the linear response interpolated. A
  // 0.1 deg step leaves second-order terms of ~(0.1 deg)^2 relative ~ 2e-3, the difference
  // Jacobian errs ~1e-6, CVODE 1e-8: 1% of the reference bounds them.
  int compared = 0;
  for (std::size_t k = 0; k < run.simulation.trajectory.t.size(); ++k) {
    const double t = run.simulation.trajectory.t[k];
    const std::vector<double>& lt = linear.response.t;
    const std::size_t j = std::min<std::size_t>(
        std::upper_bound(lt.begin(), lt.end(), t) - lt.begin(), lt.size() - 1);
    if (j == 0) continue;
    const double s = (t - lt[j - 1]) / (lt[j] - lt[j - 1]);
    const double y_lin =
        linear.response.y[j - 1] + s * (linear.response.y[j] - linear.response.y[j - 1]);
    EXPECT_NEAR(run.measured[k], y_lin, 0.01 * r) << "t = " << t;
    ++compared;
  }
  EXPECT_GT(compared, 150);
  EXPECT_NEAR(run.measured.back(), r, 0.02 * r);  // the integral holds the reference
}

TEST(LoopSimulation, AntiWindupClampsTheIntegralAtTheElevatorLimit) {
  // A 15 deg pitch step with kp = -3: the command -0.8 rad is far beyond the elevator's
  // -0.35 rad limit. The deflection never leaves its range, and while the command is beyond
  // it with the error pushing further the integral state does not move.
  const Aircraft ac = LoadAircraft(DataFile("b747-cruise.yaml")).aircraft;
  const TrimResult trim = Trim(ac, {});
  LoopDesign d = PitchAttitudeHold();
  d.kp = -3.0;
  SimulationOptions opt;
  opt.duration = 8.0;
  opt.rate = 20.0;
  const ClosedLoopRun run =
      SimulateClosedLoop(ac, trim, "elevator", {{"theta", 1.0}}, d, 15.0 * kDegToRad, opt);
  const ControlLimit& limit = ac.controls.elevator;
  int saturated = 0, frozen = 0;
  for (std::size_t k = 0; k < run.simulation.controls.size(); ++k) {
    const double de = run.simulation.controls[k][kElevator];
    EXPECT_GE(de, limit.min - 1e-12);
    EXPECT_LE(de, limit.max + 1e-12);
    if (!run.saturated[k]) continue;
    ++saturated;
    // Below the lower limit with a positive error (r - y > 0, ki < 0 pushes down): frozen.
    if (k > 0 && run.saturated[k - 1] && run.command[k] < 0 &&
        run.reference[k] - run.measured[k] > 0 && run.reference[k - 1] - run.measured[k - 1] > 0) {
      // CVODE's interpolation between steps on a switching right-hand side: 1e-9 rad s.
      EXPECT_NEAR(run.integral[k], run.integral[k - 1], 1e-9) << k;
      ++frozen;
    }
  }
  EXPECT_GT(saturated, 5);
  EXPECT_GT(frozen, 5);
}

}  // namespace
}  // namespace flightsim::testing
