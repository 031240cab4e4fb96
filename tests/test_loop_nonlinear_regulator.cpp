// The regulator view of the nonlinear closed loop (loop_simulation.hpp: ClosedLoopInputs): a
// gust as the nonlinear model's wind, an input disturbance at the elevator, a sensor bias on
// the measurement, each against the linear closed loop's disturbance step (loop.hpp) for a
// small disturbance, with the same regulator figures.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "flightsim/aircraft_file.hpp"
#include "flightsim/linearize.hpp"
#include "flightsim/loop.hpp"
#include "flightsim/loop_simulation.hpp"
#include "flightsim/trim.hpp"
#include "linear_systems.hpp"
#include "loop_fixtures.hpp"
#include "response_at.hpp"

namespace flightsim::testing {
namespace {

// The pitch hold of docs/cli/loop.md's regulator example on the 747 at its cruise trim.
const TrimmedLoop& B747PitchHold() {
  static const TrimmedLoop c = B747CruiseLoop(
      [](const LinearizedAircraft& model, const TrimResult&) {
        return MakeLoopPlant(model, "elevator", {{"theta", 1.0}});
      },
      PitchAttitudeHold());
  return c;
}

void ExpectNonlinearRegulatorFollowsLinear(LoopInput input, double amplitude, double tolerance,
                                           double recovery_tolerance) {
  const TrimmedLoop& c = B747PitchHold();
  ASSERT_TRUE(c.analysis.stable);
  ClosedLoopInputs inputs;
  (input == kGustInput    ? inputs.gust
   : input == kNoiseInput ? inputs.noise
                          : inputs.input_disturbance) = amplitude;
  const double duration = 20.0;
  SimulationOptions opt;
  opt.duration = duration;
  opt.rate = 10.0;
  const ClosedLoopRun run = SimulateClosedLoop(c.aircraft, c.trim, "elevator", {{"theta", 1.0}},
                                               PitchAttitudeHold(), inputs, opt);
  ASSERT_FALSE(run.simulation.stop_reason);
  const DisturbanceResponse linear = DisturbanceStep(c.analysis, input, amplitude, duration);
  ASSERT_TRUE(linear.figures);
  const double peak = std::abs(linear.figures->peak);
  // The disturbance moved theta by at least 1e-4 rad: the comparison compares something.
  ASSERT_GT(peak, 1e-4);
  // Disturbances of ~1e-3 (rad, or m/s against 250 m/s) leave second-order terms of relative
  // size ~1e-3; the linearization's difference quotients err ~1e-6, CVODE 1e-8: `tolerance`
  // (a fraction of the peak, per case below) bounds them.
  const std::vector<double>& t = run.simulation.trajectory.t;
  for (std::size_t k = 0; k < t.size(); ++k)
    EXPECT_NEAR(run.measured[k], ResponseAt(linear.response, t[k]), tolerance * peak)
        << "t = " << t[k];
  EXPECT_TRUE(std::none_of(run.saturated.begin(), run.saturated.end(), [](bool b) { return b; }));
  EXPECT_TRUE(
      std::all_of(run.reference.begin(), run.reference.end(), [](double r) { return r == 0.0; }));

  // The same figures: the peak within the tolerance above, its time within two samples of the
  // nonlinear 10 Hz grid (the linear grid is finer, and a flat peak moves with the 2 %), the
  // residual (y at the end of the run there, y(inf) here) within the tolerance (the integral
  // has removed all but the slow tail by 20 s).
  const std::optional<RegulatorFigures> f = NonlinearRegulatorFigures(run);
  ASSERT_TRUE(f);
  EXPECT_NEAR(f->peak, linear.figures->peak, tolerance * peak);
  EXPECT_NEAR(f->peak_time, linear.figures->peak_time, 0.2);
  EXPECT_NEAR(f->residual, linear.figures->residual, tolerance * peak);
  ASSERT_TRUE(f->recovery_time);
  ASSERT_TRUE(linear.figures->recovery_time);
  // A sensor bias leaves a residual -n as large as the peak: the 5 % band about it is crossed
  // slowly and the residuals differ (y at 20 s against y(inf)), so its recovery is not compared.
  if (input == kNoiseInput) return;
  // Recovery into 5 % of the peak: the band's edge is crossed with a slope of ~peak/s or more,
  // so the difference in y and the different residuals move it by `recovery_tolerance` s.
  EXPECT_NEAR(*f->recovery_time, *linear.figures->recovery_time, recovery_tolerance);
}

TEST(LoopNonlinearRegulator, SmallGustAgreesWithTheLinearClosedLoop) {
  // A 0.5 m/s w_g. 4 % of the peak: the slow tail (t > 12 s) parts by up to 2.7 %, where the
  // phugoid's speed and height changes dominate theta (second-order terms, and the height and
  // its density change, which the 4-state block [u, w, q, theta] leaves out). Recovery within
  // 2.5 s: the tail crosses the 5 % band slowly (16.5 s nonlinear against 18.3 s linear).
  ExpectNonlinearRegulatorFollowsLinear(kGustInput, 0.5, 0.04, 2.5);
}

TEST(LoopNonlinearRegulator, SmallInputDisturbanceAgreesWithTheLinearClosedLoop) {
  ExpectNonlinearRegulatorFollowsLinear(kInputDisturbance, 0.1 * kDegToRad, 0.02, 1.0);
}

TEST(LoopNonlinearRegulator, SmallSensorBiasAgreesWithTheLinearClosedLoop) {
  ExpectNonlinearRegulatorFollowsLinear(kNoiseInput, 0.1 * kDegToRad, 0.02, 0.0);
}

}  // namespace
}  // namespace flightsim::testing
