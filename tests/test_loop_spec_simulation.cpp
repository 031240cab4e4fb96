// The nonlinear closed loop of a loop spec (CVODE) against its linear closed loop for small
// reference steps, and the control limits with anti-windup for a large one.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "fixtures.hpp"
#include "flightsim/aircraft_file.hpp"
#include "flightsim/analysis.hpp"
#include "flightsim/linear_response.hpp"
#include "flightsim/loop_spec.hpp"

namespace flightsim::testing {
namespace {

struct Case747 {
  Aircraft aircraft;
  OperatingPoint op;
  LinearizedAircraft model;
};

const Case747& B747() {
  static const Case747 c = [] {
    Case747 k;
    k.aircraft = LoadAircraft(DataFile("b747-cruise.yaml")).aircraft;
    k.op = TrimAt(k.aircraft, {});
    k.model = LinearModelAt(k.aircraft, k.op, Axes::kBody, AxesRule::kModelsOwn);
    return k;
  }();
  return c;
}

// y_out(t) of the linear closed loop for the steps of spec.step (superposed), at time t
// (linear interpolation on a 1 ms grid: its error, ~1e-6 of the response, is far below the
// tolerance).
double LinearOutput(const SpecClosedLoop& cl, const LoopSpec& spec, int out, double duration,
                    std::vector<TimeResponse>& cache, double t) {
  const double dt = 1e-3;
  if (cache.empty()) {
    for (std::size_t i = 0; i < spec.feedback.size(); ++i) {
      StateSpace ss;
      ss.A = cl.A;
      ss.B = cl.B.col(i);
      ss.C = cl.C.row(out);
      ss.D = cl.D(out, i);
      cache.push_back(StepResponse(ss, duration, dt));
    }
  }
  double y = 0;
  for (std::size_t i = 0; i < spec.feedback.size(); ++i) {
    const TimeResponse& r = cache[i];
    const std::size_t j = std::min<std::size_t>(static_cast<std::size_t>(t / dt), r.t.size() - 2);
    const double s = (t - r.t[j]) / dt;
    y += spec.step[i] * (r.y[j] + s * (r.y[j + 1] - r.y[j]));
  }
  return y;
}

// `min_peak`: the least peak of the output (a fraction of the step) for the comparison to mean
// something.
void ExpectNonlinearFollowsLinear(const std::string& file, int out, double step,
                                  double min_peak = 0.2) {
  const Case747& c = B747();
  LoopSpec spec = LoadLoopSpec(DataFile("loops/" + file));
  std::fill(spec.step.begin(), spec.step.end(), 0.0);
  spec.step[0] = step;
  const SpecAnalysis a = AnalyzeLoopSpec(c.model, spec);
  ASSERT_TRUE(a.stable);
  SimulationOptions opt;
  opt.duration = 20.0;
  opt.rate = 10.0;
  const SpecRun run = SimulateLoopSpec(c.aircraft, *c.op.trim, spec, opt);
  ASSERT_FALSE(run.simulation.stop_reason);
  std::vector<TimeResponse> cache;
  const std::vector<double>& t = run.simulation.trajectory.t;
  double peak = 0;
  for (std::size_t k = 0; k < t.size(); ++k)
    peak = std::max(peak, std::abs(LinearOutput(a.closed_loop, spec, out, 20.0, cache, t[k])));
  ASSERT_GT(peak, min_peak * step);  // the output moved: the comparison compares something
  // A step of 0.1 deg leaves second-order terms of relative size ~ the step in rad (2e-3) and
  // the numeric linearization errs ~1e-6, CVODE 1e-8: 1 % of the response's peak bounds them.
  for (std::size_t k = 0; k < t.size(); ++k)
    EXPECT_NEAR(run.outputs[out][k], LinearOutput(a.closed_loop, spec, out, 20.0, cache, t[k]),
                0.01 * peak)
        << file << " t = " << t[k];
  EXPECT_TRUE(std::none_of(run.saturated.begin(), run.saturated.end(), [](bool b) { return b; }));
}

TEST(LoopSpecSimulation, SmallPitchStepAgreesWithTheLinearClosedLoop) {
  ExpectNonlinearFollowsLinear("b747-pitch-attitude.yaml", 1, 0.1 * kDegToRad);  // theta
  ExpectNonlinearFollowsLinear("b747-pitch-attitude.yaml", 0, 0.1 * kDegToRad);  // q
}

TEST(LoopSpecSimulation, SmallBankStepAgreesWithTheLinearClosedLoop) {
  ExpectNonlinearFollowsLinear("b747-yaw-damper-roll-hold.yaml", 0, 0.1 * kDegToRad);  // phi
  // The yaw rate of a bank step is small (~5 % of the step in rad/s): the test compares it at
  // 1 % of its own peak.
  ExpectNonlinearFollowsLinear("b747-yaw-damper-roll-hold.yaml", 1, 0.1 * kDegToRad, 0.02);
}

TEST(LoopSpecSimulation, ControlsStayWithinTheirLimitsWithAntiWindup) {
  // A 20 deg pitch step: the attitude element's proportional command alone, -2 x 0.35 rad, is
  // twice the elevator's travel. The deflection never leaves its range.
  const Case747& c = B747();
  LoopSpec spec = LoadLoopSpec(DataFile("loops/b747-pitch-attitude.yaml"));
  spec.step = {0.0, 20.0 * kDegToRad};
  SimulationOptions opt;
  opt.duration = 10.0;
  opt.rate = 20.0;
  const SpecRun run = SimulateLoopSpec(c.aircraft, *c.op.trim, spec, opt);
  const ControlLimit& limit = c.aircraft.controls.elevator;
  for (const ControlVector<double>& u : run.simulation.controls) {
    EXPECT_GE(u[kElevator], limit.min - 1e-12);
    EXPECT_LE(u[kElevator], limit.max + 1e-12);
  }
  EXPECT_GT(std::count(run.saturated.begin(), run.saturated.end(), true), 5);
}

}  // namespace
}  // namespace flightsim::testing
