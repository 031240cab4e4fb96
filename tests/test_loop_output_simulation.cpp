// The nonlinear closed loop on an output signal (loop_simulation.hpp): a normal-load-factor
// command through the elevator, nz computed from the nonlinear model's specific force at each
// right-hand side, against the linear closed loop on the nz row of OutputSignalsAt for a small
// command, and for a large one the control limit the linear loop does not have.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "flightsim/aircraft_file.hpp"
#include "flightsim/errors.hpp"
#include "flightsim/linearize.hpp"
#include "flightsim/loop.hpp"
#include "flightsim/loop_simulation.hpp"
#include "flightsim/output_signals.hpp"
#include "flightsim/trim.hpp"
#include "loop_fixtures.hpp"
#include "response_at.hpp"

namespace flightsim::testing {
namespace {

// A small proportional gain on nz behind a 0.1 s actuator (nz reads the deflection through the
// aerodynamic force: without the lag the proportional path is an algebraic loop); GM 21 dB. No
// integral: nz/elevator is 0 at s = 0 (a steady flight is at 1 g whatever the elevator), so an
// integral of the nz error does not settle. The plant's gain nz/elevator is negative over the
// short period (trailing edge up pulls), so the gain is too.
LoopDesign NzCommand() {
  LoopDesign d;
  d.kp = -0.05, d.ki = 0.0, d.kd = 0.0;
  d.actuator_lag = 0.1;
  return d;
}

const TrimmedLoop& B747Nz() {
  static const TrimmedLoop c = B747CruiseLoop(
      [](const LinearizedAircraft& model, const TrimResult& trim) {
        return LoopPlantOf(OutputSignalBlock(model, trim, "elevator", "nz"));
      },
      NzCommand());
  return c;
}

ClosedLoopRun FlyNz(double reference, double duration) {
  const TrimmedLoop& c = B747Nz();
  SimulationOptions opt;
  opt.duration = duration;
  opt.rate = 10.0;
  return SimulateClosedLoop(c.aircraft, c.trim, "elevator", {{"nz", 1.0}}, NzCommand(), reference,
                            opt);
}

TEST(LoopOutputSimulation, SmallNzCommandAgreesWithTheLinearClosedLoop) {
  const TrimmedLoop& c = B747Nz();
  ASSERT_TRUE(c.analysis.stable);
  const double r = 0.05, duration = 10.0;  // g
  const ClosedLoopRun run = FlyNz(r, duration);
  ASSERT_FALSE(run.simulation.stop_reason);
  const ClosedLoopStep linear = ReferenceStep(c.analysis, r, duration);
  double peak = 0;
  for (double y : linear.response.y) peak = std::max(peak, std::abs(y));
  ASSERT_GT(peak, 0.2 * r);  // nz moved: the comparison compares something
  // The excursion, ~0.02 g, is 0.2 m/s^2 against the 9.8 m/s^2 the wing carries: second-order
  // terms of ~1 % of it (alpha, q and the speed move by ~1e-3 of their scales), the
  // linearization's difference quotients ~1e-6, CVODE 1e-8: 3 % of the excursion bounds them.
  const std::vector<double>& t = run.simulation.trajectory.t;
  for (std::size_t k = 0; k < t.size(); ++k)
    EXPECT_NEAR(run.measured[k], ResponseAt(linear.response, t[k]), 0.03 * peak) << "t = " << t[k];
  EXPECT_TRUE(std::none_of(run.saturated.begin(), run.saturated.end(), [](bool b) { return b; }));
}

TEST(LoopOutputSimulation, LargeNzCommandMeetsTheElevatorLimit) {
  // A 10 g command asks kp * 10 = -0.5 rad of elevator, beyond the file's -0.35 rad: the
  // nonlinear loop holds the elevator at its limit and its nz falls short of the linear loop's,
  // which has no limit.
  const TrimmedLoop& c = B747Nz();
  const double r = 10.0, duration = 10.0;
  const ClosedLoopRun run = FlyNz(r, duration);
  const ClosedLoopStep linear = ReferenceStep(c.analysis, r, duration);
  EXPECT_GT(std::count(run.saturated.begin(), run.saturated.end(), true), 10);
  double linear_peak = 0, nonlinear_peak = 0;
  for (double y : linear.response.y) linear_peak = std::max(linear_peak, y);
  for (double y : run.measured) nonlinear_peak = std::max(nonlinear_peak, y);
  EXPECT_LT(nonlinear_peak, 0.8 * linear_peak);  // the limited one does not come near
  const ControlLimit& limit = c.aircraft.controls.elevator;
  for (const ControlVector<double>& u : run.simulation.controls) {
    // The actuator state approaches the limit from inside; CVODE's local error control lets it
    // step past by 7.8e-8 rad here (measured): 1e-6 rad bounds that, far below a deflection.
    EXPECT_GE(u[kElevator], limit.min - 1e-6);
    EXPECT_LE(u[kElevator], limit.max + 1e-6);
  }
}

TEST(LoopOutputSimulation, NzFedStraightToTheElevatorIsAnAlgebraicLoop) {
  const TrimmedLoop& c = B747Nz();
  LoopDesign d = NzCommand();
  d.actuator_lag = 0;
  SimulationOptions opt;
  opt.duration = 1.0;
  EXPECT_THROW(SimulateClosedLoop(c.aircraft, c.trim, "elevator", {{"nz", 1.0}}, d, 0.05, opt),
               InputError);
  // Pure integral action has no direct path: it runs.
  d.kp = 0, d.ki = -0.02;
  EXPECT_NO_THROW(SimulateClosedLoop(c.aircraft, c.trim, "elevator", {{"nz", 1.0}}, d, 0.05, opt));
}

}  // namespace
}  // namespace flightsim::testing
