// The regulator view of a loop (loop.hpp): the input disturbance and the sensor bias against
// closed forms, the regulator figures of responses known in closed form, and the closed-loop
// poles named as the aircraft's modes.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "fixtures.hpp"
#include "flightsim/aircraft_file.hpp"
#include "flightsim/analysis.hpp"
#include "flightsim/errors.hpp"
#include "flightsim/loop.hpp"
#include "flightsim/modes.hpp"
#include "linear_systems.hpp"

namespace flightsim::testing {
namespace {

using Complex = std::complex<double>;

// Plant F = 1/(s + 1), c = kp (r - (y + n)) through an actuator 1/(tau s + 1), d added at the
// plant's input after the actuator: y = F (A c + d), so G_yd = F / (1 + kp A F) and
// G_yn = -kp A F / (1 + kp A F).
TEST(LoopRegulator, InputDisturbanceAndSensorBiasAreTheHandDerivedBlocks) {
  const double kp = 3.0, tau = 0.2;
  LoopDesign d;
  d.kp = kp;
  d.actuator_lag = tau;
  const LoopAnalysis a = AnalyzeLoop(LoopPlantOf(Companion({1.0}, {1.0, 1.0})), d);
  for (const Complex s : {Complex(0.0, 0.0), Complex(0.0, 1.5), Complex(-0.5, 4.0)}) {
    const Complex F = 1.0 / (s + 1.0), A = 1.0 / (tau * s + 1.0);
    const Complex g_yd = DirectG(ClosedLoopBlock(a.closed_loop, kInputDisturbance), s);
    const Complex g_yn = DirectG(ClosedLoopBlock(a.closed_loop, kNoiseInput), s);
    // 1e-12 relative: a 2x2 complex LU against the closed form, rounding only.
    EXPECT_LT(std::abs(g_yd - F / (1.0 + kp * A * F)), 1e-12 * std::abs(g_yd)) << s;
    EXPECT_LT(std::abs(g_yn + kp * A * F / (1.0 + kp * A * F)), 1e-12 * std::abs(g_yn)) << s;
  }
}

// Without the actuator: y = (1 - exp(-(1 + kp) t)) / (1 + kp) for a unit input disturbance.
// Peak = residual = 1 / (1 + kp) (reached at the end of the window), and |y - residual| falls to
// 5 % of the peak at t = ln 20 / (1 + kp). The sampled figures are within one step of the grid.
TEST(LoopRegulator, FiguresOfAFirstOrderRegulator) {
  const double kp = 3.0;
  LoopDesign d;
  d.kp = kp;
  const LoopPlant plant = LoopPlantOf(Companion({1.0}, {1.0, 1.0}));
  const LoopAnalysis a = AnalyzeLoop(plant, d);
  const DisturbanceResponse r = DisturbanceStep(a, kInputDisturbance, 2.0);
  ASSERT_TRUE(r.figures);
  const double dt = r.response.t[1] - r.response.t[0];
  EXPECT_NEAR(r.figures->residual, 2.0 / (1.0 + kp), 1e-12);
  // The peak is the last sample, y(T) = 2 (1 - exp(-4 T)) / 4 (the window ends at 10 time
  // constants); 1e-9 relative: the step response's own accuracy is far better than that.
  const double T = r.response.t.back();
  EXPECT_NEAR(r.figures->peak, 0.5 * (1.0 - std::exp(-4.0 * T)), 1e-9);
  EXPECT_DOUBLE_EQ(r.figures->peak_time, T);
  ASSERT_TRUE(r.figures->recovery_time);
  EXPECT_NEAR(*r.figures->recovery_time, std::log(20.0) / (1.0 + kp), 1.01 * dt);
  // The plant alone: peak and residual 2, back within 5 % at ln 20.
  const DisturbanceResponse open = OpenLoopDisturbanceStep(plant, kInputDisturbance, 2.0);
  ASSERT_TRUE(open.figures);
  const double dt_open = open.response.t[1] - open.response.t[0];
  EXPECT_NEAR(open.figures->residual, 2.0, 1e-12);
  EXPECT_NEAR(*open.figures->recovery_time, std::log(20.0), 1.01 * dt_open);
  EXPECT_THROW(DisturbanceStep(a, kReferenceInput, 1.0), InputError);
  EXPECT_THROW(OpenLoopDisturbanceStep(plant, kNoiseInput, 1.0), InputError);
  EXPECT_THROW(DisturbanceStep(a, kInputDisturbance, 0.0), InputError);
}

// y = t exp(-t): peak exp(-1) at t = 1, residual 0, and t exp(-t) = 0.05 exp(-1) after the peak
// at the root found here by Newton's method; sampled at 1e-3 s, the figures are within a step.
TEST(LoopRegulator, FiguresOfARiseAndDecay) {
  TimeResponse r;
  const double dt = 1e-3;
  for (int k = 0; k <= 20000; ++k) {
    r.t.push_back(k * dt);
    r.y.push_back(k * dt * std::exp(-k * dt));
  }
  const RegulatorFigures f = ComputeRegulatorFigures(r, 0.0);
  EXPECT_NEAR(f.peak, std::exp(-1.0), 1e-6);  // the peak's curvature: dt^2 / 2 relative
  EXPECT_NEAR(f.peak_time, 1.0, dt);
  double t = 5.0;
  for (int i = 0; i < 50; ++i)
    t -= (t * std::exp(-t) - 0.05 * std::exp(-1.0)) / ((1 - t) * std::exp(-t));
  ASSERT_TRUE(f.recovery_time);
  EXPECT_NEAR(*f.recovery_time, t, dt);
  // A response still outside the band at the end has no recovery time.
  r.y.back() = 1.0;
  EXPECT_FALSE(ComputeRegulatorFigures(r, 0.0).recovery_time);
}

// At a vanishing gain the closed loop's plant poles are the aircraft's own, and their names
// must be the ones Modes() gives them; the compensator's poles are named after its states.
TEST(LoopRegulator, ClosedLoopPolesAtATinyGainAreNamedAsTheAircraftsModes) {
  const Aircraft ac = LoadAircraft(DataFile("b747-cruise.yaml")).aircraft;
  const OperatingPoint op = TrimAt(ac, {});
  const LinearizedAircraft lin = LinearModelAt(ac, op, Axes::kBody, AxesRule::kModelsOwn);
  const AircraftModes open = Modes(lin);
  struct Case {
    const char* input;
    const char* output;
    const BlockModes* block;
  } cases[] = {{"elevator", "theta", &open.longitudinal}, {"rudder", "r", &open.lateral}};
  for (const Case& c : cases) {
    LoopDesign d;
    d.kp = -1e-6, d.ki = -1e-7, d.kd = -1e-6;
    d.actuator_lag = 0.1;
    const LoopAnalysis a = AnalyzeLoop(MakeLoopPlant(lin, c.input, {{c.output, 1.0}}), d);
    for (const Mode& m : c.block->modes) {
      if (m.dimensional.eigenvalue == 0.0) continue;  // psi's neutral root (no plant state)
      // The nearest closed-loop pole: gains of 1e-6 move a pole by about 1e-6 1/s (1.4e-6 for
      // the spiral here), far below the 7e-3 1/s between the slowest two roots.
      std::size_t best = 0;
      for (std::size_t i = 0; i < a.closed_loop_poles.size(); ++i)
        if (std::abs(a.closed_loop_poles[i] - m.dimensional.eigenvalue) <
            std::abs(a.closed_loop_poles[best] - m.dimensional.eigenvalue))
          best = i;
      EXPECT_LT(std::abs(a.closed_loop_poles[best] - m.dimensional.eigenvalue), 1e-5);
      EXPECT_EQ(a.closed_loop_modes[best], m.name) << c.input << " " << m.dimensional.eigenvalue;
    }
    for (const char* state : {"actuator", "integral", "derivative_filter"})
      EXPECT_EQ(std::count(a.closed_loop_modes.begin(), a.closed_loop_modes.end(), state), 1)
          << state;
  }
}

// The 747 yaw damper of docs/cli/loop.md (r -> rudder, KP -2, washout 3 s, actuator 0.1 s)
// damps the Dutch roll from zeta 0.035 to about 0.26: that pair is the dutch_roll (followed
// from gain 0), not the better-damped roll-washout pair the loop forms.
TEST(LoopRegulator, YawDamperDutchRollIsNamedByWhereItComesFrom) {
  const Aircraft ac = LoadAircraft(DataFile("b747-cruise.yaml")).aircraft;
  const OperatingPoint op = TrimAt(ac, {});
  LoopDesign d;
  d.kp = -2.0, d.washout = 3.0, d.actuator_lag = 0.1;
  const LoopAnalysis a = AnalyzeLoop(LoopPlantAt(ac, op, "rudder", {{"r", 1.0}}), d);
  int pairs = 0;
  for (std::size_t i = 0; i < a.closed_loop_poles.size(); ++i) {
    const Complex p = a.closed_loop_poles[i];
    if (p.imag() <= 0.0) continue;
    ++pairs;
    const double zeta = -p.real() / std::abs(p);
    if (a.closed_loop_modes[i] == "dutch_roll") {
      EXPECT_NEAR(zeta, 0.26, 0.01);
    }
  }
  EXPECT_EQ(pairs, 2);
  EXPECT_EQ(std::count(a.closed_loop_modes.begin(), a.closed_loop_modes.end(), "dutch_roll"), 2);
}

}  // namespace
}  // namespace flightsim::testing
