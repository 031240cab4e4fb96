// The output signals of a time response (response_signals.hpp): the nonlinear ones from the
// model's specific force, checked at a pull-up against the kinematics of the steady
// manoeuvre, and the linear ones (trim + C dx + D du) against the nonlinear ones in a small
// elevator step.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "fixtures.hpp"
#include "flightsim/analysis.hpp"
#include "flightsim/output_signals.hpp"
#include "flightsim/response_signals.hpp"

namespace flightsim {
namespace {

using testing::DataFile;

TEST(ResponseOutputs, NzOfAPullUpIsTheSpecificForceOfTheSteadyManoeuvre) {
  // Steady, wings level: v' = F/m + g_B - w x v = 0, so the specific force is
  // f = w x v - g_B and f_z = p v - q u - g cos(theta) cos(phi): nz = (q u - p v + g cos theta
  // cos phi) / g, from the trim's state alone, against the model's force / mass.
  const Aircraft ac = LoadAircraft(DataFile("navion.yaml")).aircraft;
  TrimRequest request;
  request.load_factor = 1.5;
  const OperatingPoint op = TrimAt(ac, request);
  const TrimResult& t = *op.trim;
  const StateVector<double>& x = t.x;
  const OutputSignalVector y = NonlinearOutputSignals(ac, x, t.u, t.environment, 2.0);
  const double by_hand =
      (x[kQ] * x[kU] - x[kP] * x[kV] + kGravity * std::cos(x[kTheta]) * std::cos(x[kPhi])) /
      kGravity;
  // The trim's residual (its accelerations, < 1e-9 m/s^2 scaled) bounds the difference: 1e-8 g.
  EXPECT_NEAR(y[0], by_hand, 1e-8);
  // At the sensor q' = 0 and p = 0 in the steady pull-up: the same nz.
  EXPECT_NEAR(y[1], y[0], 1e-8);
  // The load factor 1.5 is along the wind axes; along z_B it is 1.5 cos(alpha) less the
  // thrust's and drag's share: within 5 % of 1.5 for the Navion's few degrees of alpha.
  EXPECT_NEAR(y[0], 1.5, 0.075);
  EXPECT_NEAR(y[3], 0.0, 1e-9);  // level pull-up: gamma 0 at the bottom
}

// Over a 10 s elevator step of `degrees` from 0.5 s, for output column i: the largest
// |linear - nonlinear| over the largest nonlinear excursion from the trim.
double RelativeDifference(const Aircraft& ac, const OperatingPoint& op, double degrees, int i) {
  ResponseRequest request;
  request.inputs = StepInput(kElevator, degrees * kDegToRad, 0.5);
  request.options.duration = 10;
  request.options.rate = 20;
  request.linear = true;
  const ResponseRuns runs = SimulateResponse(ac, op, request);
  const auto nl = NonlinearResponseOutputs(ac, runs.start, request.inputs, *runs.nonlinear, 1.5);
  const auto lin = LinearResponseOutputs(ac, runs.start, request.inputs, *runs.linear, 1.5);
  EXPECT_EQ(nl.size(), lin.size());
  EXPECT_NEAR(lin[0][i], nl[0][i], 1e-12);  // both start at the trim's values
  double excursion = 0, difference = 0;
  for (std::size_t k = 0; k < nl.size() && k < lin.size(); ++k) {
    excursion = std::max(excursion, std::abs(nl[k][i] - nl[0][i]));
    difference = std::max(difference, std::abs(lin[k][i] - nl[k][i]));
  }
  EXPECT_GT(excursion, 1e-5);
  return difference / excursion;
}

TEST(ResponseOutputs, LinearOutputsDepartFromTheNonlinearOnesAtSecondOrder) {
  // trim + C dx + D du is the first-order expansion of the nonlinear signals, so their
  // difference relative to the excursion shrinks with the amplitude: a tenth of the step, a
  // tenth of the ratio. Measured (Navion): nz 3.4 % at 0.2 deg, 0.33 % at 0.02 deg; gamma 1.9 %
  // and 0.19 %. A wrong row or a missing D term is a first-order error, the same ratio at every
  // amplitude. The bound 0.15 leaves room for the third-order terms (measured 0.097).
  const Aircraft ac = LoadAircraft(DataFile("navion.yaml")).aircraft;
  const OperatingPoint op = TrimAt(ac, TrimRequest{});
  for (int i : {0, 1, 2}) {  // nz, nz_sensor, gamma (ay: nothing lateral in a symmetric step)
    const double big = RelativeDifference(ac, op, 0.2, i);
    const double small = RelativeDifference(ac, op, 0.02, i);
    EXPECT_LT(big, 0.05) << kResponseOutputNames[i];
    EXPECT_LT(small, 0.15 * big) << kResponseOutputNames[i];
  }
}

}  // namespace
}  // namespace flightsim
