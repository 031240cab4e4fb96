// ComputeMargins (src/loop_margins.cpp: crossovers from the polynomials of L, solved on the exact
// L(i w)) against a dense scan of an independent L(i w) in the test: every sign change of
// |L| - 1 and of Im L (where Re L < 0) over the margin span, each bisected to rounding.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <functional>
#include <vector>

#include "flightsim/loop.hpp"
#include "flightsim/types.hpp"
#include "linear_systems.hpp"

namespace flightsim::testing {
namespace {

using Complex = std::complex<double>;

// Bisection in log w of a sign change of f between w0 and w1, to 1e-15 relative.
double Bisect(const std::function<double(double)>& f, double w0, double w1) {
  double a = std::log(w0), b = std::log(w1);
  const bool negative_at_a = f(w0) < 0;
  while (b - a > 1e-15 * std::max(1.0, std::abs(a)))
    ((f(std::exp(0.5 * (a + b))) < 0) == negative_at_a ? a : b) = 0.5 * (a + b);
  return std::exp(0.5 * (a + b));
}

struct Scan {
  std::vector<GainCrossover> gain;
  std::vector<PhaseCrossover> phase;
};

// 10 000 points a decade over the span of MarginGrid (the span ComputeMargins searches).
Scan DenseScan(const StateSpace& l, const TransferFunction& tf) {
  const std::vector<double> grid = MarginGrid(tf);
  const double lo = grid.front(), hi = grid.back();
  const int n = static_cast<int>(10000 * std::log10(hi / lo));
  auto at = [&](double w) { return DirectG(l, Complex(0.0, w)); };
  auto magnitude = [&](double w) { return std::abs(at(w)) - 1.0; };
  auto imaginary = [&](double w) { return at(w).imag(); };
  Scan scan;
  double w0 = lo;
  Complex l0 = at(w0);
  for (int k = 1; k <= n; ++k) {
    const double w1 = lo * std::pow(hi / lo, static_cast<double>(k) / n);
    const Complex l1 = at(w1);
    if ((std::abs(l0) < 1.0) != (std::abs(l1) < 1.0)) {
      const double w = Bisect(magnitude, w0, w1);
      scan.gain.push_back({w, std::arg(-at(w)) / kDegToRad});
    }
    if ((l0.imag() < 0) != (l1.imag() < 0) && l0.real() + l1.real() < 0) {
      const double w = Bisect(imaginary, w0, w1);
      scan.phase.push_back({w, -20.0 * std::log10(std::abs(at(w)))});
    }
    w0 = w1, l0 = l1;
  }
  return scan;
}

LoopDesign Design(double kp, double ki, double kd) {
  LoopDesign d;
  d.kp = kp, d.ki = ki, d.kd = kd;
  return d;
}

TEST(LoopMargins, EveryCrossoverIsTheDenseScansToOneBillionth) {
  // Loops with one to several crossovers of each kind: the 747 pitch hold of the benchmark and
  // others on theta, q (with a washout and a sensor lag) and w (positive feedback), a textbook
  // third-order plant at a stable and an unstable gain, and a lightly damped pair under PI
  // (crossovers crowded about its resonance). Both sides solve the same equations on two
  // evaluations of L that agree to ~1e-13; the bar, 1e-9 relative in w and 1e-9 dB / deg, is
  // the "same results to 1e-9" the margins were asked to keep.
  std::vector<std::pair<StateSpace, LoopDesign>> loops;
  LoopDesign pitch = Design(-2.0, -0.5, -1.0);
  pitch.actuator_lag = 0.1;
  loops.push_back({Etkin747Elevator(3), pitch});
  loops.push_back({Etkin747Elevator(3), Design(-2.0, -0.3, -0.8)});
  loops.push_back({Etkin747Elevator(3), Design(-0.5, 0.0, 0.0)});
  loops.push_back({Etkin747Elevator(3), Design(-6.0, -2.0, -3.0)});
  LoopDesign damper = Design(-1.5, 0.0, -0.2);
  damper.washout = 1.0;
  damper.sensor_lag = 0.05;
  damper.actuator_lag = 0.1;
  loops.push_back({Etkin747Elevator(2), damper});
  LoopDesign positive = Design(0.02, 0.0, 0.0);
  positive.sign = 1;
  loops.push_back({Etkin747Elevator(1), positive});
  loops.push_back({Companion({1.0}, {1.0, 3.0, 2.0, 0.0}), Design(1.0, 0.0, 0.0)});
  loops.push_back({Companion({1.0}, {1.0, 3.0, 2.0, 0.0}), Design(12.0, 0.0, 0.0)});
  loops.push_back({SecondOrder(2.0, 0.01), Design(0.8, 0.3, 0.0)});
  loops.push_back({SecondOrder(2.0, 0.01), Design(0.05, 0.01, 0.0)});  // |L| > 1 again at 2 rad/s
  LoopDesign lagged = Design(0.05, 0.01, 0.0);
  lagged.actuator_lag = 0.5;
  lagged.sensor_lag = 0.2;
  loops.push_back({SecondOrder(2.0, 0.01), lagged});
  int crossovers = 0;
  for (const auto& [plant, design] : loops) {
    const LoopAnalysis a = AnalyzeLoop(LoopPlantOf(plant), design);
    const Scan scan = DenseScan(a.open_loop, a.open_loop_tf);
    std::vector<PhaseCrossover> phase;
    for (const PhaseCrossover& p : a.margins.phase_crossovers)
      if (p.frequency > 0) phase.push_back(p);  // w = 0 is no sign change of a scan
    ASSERT_EQ(a.margins.gain_crossovers.size(), scan.gain.size());
    ASSERT_EQ(phase.size(), scan.phase.size());
    for (size_t i = 0; i < scan.gain.size(); ++i) {
      const GainCrossover& g = a.margins.gain_crossovers[i];
      EXPECT_NEAR(g.frequency, scan.gain[i].frequency, 1e-9 * scan.gain[i].frequency);
      EXPECT_NEAR(g.phase_margin_deg, scan.gain[i].phase_margin_deg, 1e-9);
    }
    for (size_t i = 0; i < scan.phase.size(); ++i) {
      EXPECT_NEAR(phase[i].frequency, scan.phase[i].frequency, 1e-9 * scan.phase[i].frequency);
      EXPECT_NEAR(phase[i].gain_margin_db, scan.phase[i].gain_margin_db, 1e-9);
    }
    crossovers += static_cast<int>(scan.gain.size() + scan.phase.size());
  }
  EXPECT_GE(crossovers, 25);  // 25 over these loops: the search is exercised
}

}  // namespace
}  // namespace flightsim::testing
