// Derivative and proportional action on the measurement (LoopDesign::derivative_on,
// proportional_on): only the path from the reference changes. Checked against a closed loop
// derived by hand, the initial value of G_cr (s -> infinity) by hand, and the nonlinear Cessna
// 172 pitch hold whose reference step kicked the elevator to its limit through the derivative.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "fixtures.hpp"
#include "flightsim/aircraft_file.hpp"
#include "flightsim/errors.hpp"
#include "flightsim/loop.hpp"
#include "flightsim/loop_simulation.hpp"
#include "flightsim/trim.hpp"
#include "flightsim/types.hpp"
#include "linear_systems.hpp"

namespace flightsim::testing {
namespace {

using Complex = std::complex<double>;

LoopDesign Pd(double kp, double kd, LoopAction derivative_on) {
  LoopDesign d;
  d.kp = kp, d.kd = kd;
  d.derivative_filter = 0.05;
  d.derivative_on = derivative_on;
  return d;
}

// Plant 1/s, c = kp (r - y) - kd s / (tau s + 1) y (derivative on the measurement), y = c / s:
// G_yr = kp (tau s + 1) / (s (tau s + 1) + kp (tau s + 1) + kd s). On the error the numerator is
// kp (tau s + 1) + kd s and the denominator the same.
TEST(LoopMeasurement, ReferencePathIsTheHandDerivedOne) {
  const double kp = 2.0, kd = 0.7, tau = 0.05;
  const LoopPlant plant = LoopPlantOf(Companion({1.0}, {1.0, 0.0}));
  const LoopAnalysis on_y = AnalyzeLoop(plant, Pd(kp, kd, LoopAction::kMeasurement));
  const LoopAnalysis on_e = AnalyzeLoop(plant, Pd(kp, kd, LoopAction::kError));
  for (const Complex s : {Complex(0.3, 0.0), Complex(0.0, 2.0), Complex(-1.0, 5.0)}) {
    const Complex den = s * (tau * s + 1.0) + kp * (tau * s + 1.0) + kd * s;
    // Tolerance 1e-12 relative: one 3x3 complex LU against a closed form, both rounding only.
    const Complex g_y = DirectG(ClosedLoopBlock(on_y.closed_loop, kReferenceInput), s);
    EXPECT_LT(std::abs(g_y - kp * (tau * s + 1.0) / den), 1e-12 * std::abs(g_y)) << s;
    const Complex g_e = DirectG(ClosedLoopBlock(on_e.closed_loop, kReferenceInput), s);
    EXPECT_LT(std::abs(g_e - (kp * (tau * s + 1.0) + kd * s) / den), 1e-12 * std::abs(g_e)) << s;
  }
}

// The loop from y is the same: equal poles, margins, G_yn and G_yg (exactly the same matrices,
// so the comparisons are exact up to the order of the floating-point operations: 1e-12).
TEST(LoopMeasurement, PolesNoiseAndGustPathsDoNotChange) {
  LoopDesign d = PitchAttitudeHold();
  const LoopPlant plant = LoopPlantOf(Etkin747Elevator(3));
  const LoopAnalysis on_e = AnalyzeLoop(plant, d);
  d.derivative_on = LoopAction::kMeasurement;
  d.proportional_on = LoopAction::kMeasurement;
  const LoopAnalysis on_y = AnalyzeLoop(plant, d);
  ASSERT_EQ(on_e.closed_loop_poles.size(), on_y.closed_loop_poles.size());
  for (std::size_t i = 0; i < on_e.closed_loop_poles.size(); ++i)
    EXPECT_LT(std::abs(on_e.closed_loop_poles[i] - on_y.closed_loop_poles[i]),
              1e-12 * std::abs(on_e.closed_loop_poles[i]));
  EXPECT_NEAR(on_e.margins.gain_margin->gain_margin_db, on_y.margins.gain_margin->gain_margin_db,
              1e-12);
  EXPECT_TRUE(on_e.closed_loop.A.isApprox(on_y.closed_loop.A, 1e-15));
  EXPECT_EQ(on_e.closed_loop.B.col(kNoiseInput), on_y.closed_loop.B.col(kNoiseInput));
  EXPECT_EQ(on_e.closed_loop.B.col(kGustInput), on_y.closed_loop.B.col(kGustInput));
  // ...and the reference path does change: the derivative's kick is gone from G_yr.
  const Complex s(0.0, 1.0);
  EXPECT_GT(std::abs(DirectG(ClosedLoopBlock(on_e.closed_loop, kReferenceInput), s) -
                     DirectG(ClosedLoopBlock(on_y.closed_loop, kReferenceInput), s)),
            1e-3);
}

// Initial value of the control's response to a reference step, c(0+) = G_cr(s -> infinity) = D:
// kp + kd / tau_d through the filtered derivative on the error, kp alone on the measurement,
// 0 with both on the measurement (the reference then enters only through the integral).
TEST(LoopMeasurement, InitialControlIsKpTimesTheErrorOnly) {
  const double kp = -2.0, ki = -0.5, kd = -0.3, tau = 0.01;
  LoopDesign d;
  d.kp = kp, d.ki = ki, d.kd = kd, d.derivative_filter = tau;
  const LoopPlant plant = LoopPlantOf(Etkin747Elevator(3));
  auto initial = [&](const LoopDesign& design) {
    return ClosedLoopBlock(AnalyzeLoop(plant, design).closed_loop, kReferenceInput, true).D;
  };
  EXPECT_NEAR(initial(d), kp + kd / tau, 1e-12);
  d.derivative_on = LoopAction::kMeasurement;
  EXPECT_NEAR(initial(d), kp, 1e-12);
  d.proportional_on = LoopAction::kMeasurement;
  EXPECT_EQ(initial(d), 0.0);
  d.ki = 0;
  EXPECT_THROW(MakeCompensator(d), InputError);  // kp on y with no integral: r enters nowhere
}

// The case: the Cessna 172's pitch hold, KP -2, KI -0.5, KD -0.3, a 5 deg reference.
// On the error the filtered derivative commands (kp + kd / tau_d) 5 deg = -160 deg at t = 0 and
// the elevator sits at its limit; on the measurement the command at t = 0 is kp e = -10 deg.
TEST(LoopMeasurement, NonlinearCessnaReferenceStepNoLongerKicks) {
  const Aircraft ac = LoadAircraft(DataFile("cessna172.yaml")).aircraft;
  const TrimResult trim = Trim(ac, {});
  LoopDesign d;
  d.kp = -2.0, d.ki = -0.5, d.kd = -0.3;
  const double r = 5.0 * kDegToRad;
  SimulationOptions opt;
  opt.duration = 2.0;
  opt.rate = 20;
  const ClosedLoopRun kick = SimulateClosedLoop(ac, trim, "elevator", {{"theta", 1.0}}, d, r, opt);
  // y(0) is the trim's own theta minus itself, exactly 0, and every controller state is 0.
  EXPECT_NEAR(kick.command.front(), (d.kp + d.kd / d.derivative_filter) * r, 1e-12);
  EXPECT_TRUE(kick.saturated.front());
  d.derivative_on = LoopAction::kMeasurement;
  const ClosedLoopRun run = SimulateClosedLoop(ac, trim, "elevator", {{"theta", 1.0}}, d, r, opt);
  EXPECT_NEAR(run.command.front(), d.kp * r, 1e-12);
  EXPECT_FALSE(run.saturated.front());
  for (std::size_t i = 0; i < run.saturated.size(); ++i)
    EXPECT_FALSE(run.saturated[i]) << "t = " << run.simulation.trajectory.t[i];
}

}  // namespace
}  // namespace flightsim::testing
