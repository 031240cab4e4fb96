// Extremes of a response from CVODE's dense output (response_extremes.hpp): the peak of a
// second-order step response against its closed form, where a 2 Hz grid is off by a tenth of a
// second; the 747's extremes against a far tighter run sampled at 1 kHz; off by default.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "falling_ode.hpp"
#include "fixtures.hpp"
#include "flightsim/aircraft_file.hpp"
#include "flightsim/inputs.hpp"
#include "flightsim/integrator.hpp"
#include "flightsim/response_extremes.hpp"
#include "flightsim/response_signals.hpp"
#include "flightsim/simulation.hpp"
#include "flightsim/trim.hpp"

namespace flightsim::testing {
namespace {

// y'' + 2 zeta w y' + w^2 y = w^2 from rest: the unit step response of a second-order system.
// Its first (and largest) peak is at t_p = pi / (w sqrt(1 - zeta^2)), of height
// 1 + exp(-zeta pi / sqrt(1 - zeta^2)); its smallest value is the start, 0 at t = 0.
constexpr double kOmega = 2.0, kZeta = 0.3;
struct SecondOrder {
  int Size() const { return 2; }
  void Rhs(double, const double* x, double* f) const {
    f[0] = x[1];
    f[1] = kOmega * kOmega * (1.0 - x[0]) - 2 * kZeta * kOmega * x[1];
  }
};

TEST(ResponseExtremes, SecondOrderPeakAtItsClosedFormTime) {
  const double damped = kOmega * std::sqrt(1 - kZeta * kZeta);
  const double t_peak = M_PI / damped;
  const double peak = 1 + std::exp(-kZeta * M_PI / std::sqrt(1 - kZeta * kZeta));
  ExtremesTracker tracker(1, [](const double* x, const double* x_dot, double* s, double* s_dot) {
    s[0] = x[0];
    s_dot[0] = x_dot[0];
  });
  // The default tolerances (rtol = atol = 1e-8) and a 2 Hz output grid.
  const IntegrationResult r =
      Integrate(SecondOrder{}, Eigen::Vector2d::Zero(), {0.0, 10.0, 2.0, {}}, {},
                [&](const StepInterpolant& step) { tracker.Observe(step); });
  ASSERT_EQ(tracker.extremes().size(), 1u);
  const SignalExtremes& e = tracker.extremes()[0];
  // The interpolant's derivative is off by about the local error over a step, ~1e-8; near the
  // peak y'' = -w^2 (y - 1) = -1.5, so its zero moves by ~1e-8 / 1.5 s. 1e-6 s leaves a factor
  // 100; the height is that of the interpolant, within the global error of the run, ~1e-7.
  EXPECT_NEAR(e.t_max, t_peak, 1e-6);
  EXPECT_NEAR(e.max, peak, 1e-6);
  // The smallest value is the start, y = w^2 t^2 / 2 near it: the interpolant there is off by
  // rounding (~1e-15), which moves the flat minimum's time by ~sqrt(1e-15 / 2) < 1e-7 s.
  EXPECT_NEAR(e.min, 0.0, 1e-12);
  EXPECT_NEAR(e.t_min, 0.0, 1e-6);
  // The sampled grid cannot do this: its largest sample is at 1.5 s, 0.15 s from the peak.
  std::size_t k_max = 0;
  for (std::size_t k = 0; k < r.trajectory.t.size(); ++k)
    if (r.trajectory.State(k)[0] > r.trajectory.State(k_max)[0]) k_max = k;
  EXPECT_GT(std::abs(r.trajectory.t[k_max] - t_peak), 0.1);
}

// The hook sees every step once, end to end from t0 to the event's time (falling_ode.hpp).
TEST(ResponseExtremes, TheStepHookSeesEveryStepEndToEnd) {
  std::vector<double> starts, ends;
  const IntegrationResult r =
      Integrate(Falling{}, Eigen::Vector2d(100.0, 0.0), {0.0, 10.0, 10.0, {2.0}}, {},
                [&](const StepInterpolant& s) {
                  starts.push_back(s.t_start());
                  ends.push_back(s.t_end());
                });
  ASSERT_EQ(static_cast<long>(starts.size()), r.stats.steps);
  EXPECT_EQ(starts.front(), 0.0);
  for (std::size_t i = 1; i < starts.size(); ++i) EXPECT_EQ(starts[i], ends[i - 1]);
  EXPECT_EQ(ends.back(), r.t_end);                                  // the root, 4.516 s
  EXPECT_NE(std::find(ends.begin(), ends.end(), 2.0), ends.end());  // the breakpoint
}

// The 747 after a 1 deg elevator step, 60 s: the extremes from the dense output of the default
// run against those of a run at rtol = atol = 1e-12 sampled at 1 kHz.
TEST(ResponseExtremes, The747MatchesATightRunSampledFinely) {
  const Aircraft ac = LoadAircraft(DataFile("b747-cruise.yaml")).aircraft;
  const TrimResult trim = Trim(ac, {});
  const InputHistory step = StepInput(kElevator, 1.0 * kDegToRad, 0.0);
  SimulationOptions opt;
  opt.duration = 60.0;
  EXPECT_TRUE(SimulateNonlinear(ac, trim, step, opt).extremes.empty());  // off by default
  opt.extremes = true;
  const SimulationResult run = SimulateNonlinear(ac, trim, step, opt);
  ASSERT_EQ(run.extremes.size(), static_cast<std::size_t>(kNumExtremeSignals));
  SimulationOptions fine = opt;
  fine.rate = 1000.0;
  fine.extremes = false;
  fine.integrator.rtol = fine.integrator.atol = 1e-12;
  const SimulationResult ref = SimulateNonlinear(ac, trim, step, fine);
  int checked = 0;
  for (int i = 0; i < kNumExtremeSignals; ++i) {
    std::size_t lo = 0, hi = 0;
    std::vector<double> v(ref.trajectory.t.size());
    for (std::size_t k = 0; k < v.size(); ++k) {
      v[k] = ResponseSignalsAt(ref, k)[i];
      if (v[k] < v[lo]) lo = k;
      if (v[k] > v[hi]) hi = k;
    }
    const double excursion = v[hi] - v[lo];
    if (excursion < 1e-6) continue;  // a lateral signal the symmetric step leaves alone
    ++checked;
    const SignalExtremes& e = run.extremes[i];
    // Values: the run's accuracy bar, 1e-6 of the excursion (the 1 kHz grid's own miss of a
    // peak, |s''| dt^2 / 8, is below 1e-8 of it here).
    EXPECT_NEAR(e.min, v[lo], 1e-6 * excursion) << kResponseSignalNames[i];
    EXPECT_NEAR(e.max, v[hi], 1e-6 * excursion) << kResponseSignalNames[i];
    // Times: the reference grid's spacing, 1 ms, plus what an error d in the value does to the
    // time of a peak of curvature s'': sqrt(2 d / |s''|), d the run's 1e-6 of the excursion,
    // s'' from the reference's second difference there (a peak at an end of the run has none).
    const double dt = 1.0 / fine.rate;
    const auto tolerance = [&](std::size_t k) {
      if (k == 0 || k + 1 == v.size()) return dt;
      const double curvature = std::abs(v[k - 1] - 2 * v[k] + v[k + 1]) / (dt * dt);
      return dt + std::sqrt(2e-6 * excursion / std::max(curvature, 1e-300));
    };
    EXPECT_NEAR(e.t_min, ref.trajectory.t[lo], tolerance(lo)) << kResponseSignalNames[i];
    EXPECT_NEAR(e.t_max, ref.trajectory.t[hi], tolerance(hi)) << kResponseSignalNames[i];
  }
  EXPECT_GE(checked, 7);  // x, z, u, w, q, theta, V, alpha, altitude
}

}  // namespace
}  // namespace flightsim::testing
