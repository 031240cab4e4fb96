// The root locus against the loop gain (root_locus.hpp) against eig(A - B k K C) built here, a
// closed-form crossing (K / (s (s + 1) (s + 2)) at K = 6, w = sqrt 2) and the gain margin
// (k_cross = 10^(GM/20) for a loop whose instability is at its phase crossover).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "flightsim/errors.hpp"
#include "flightsim/loop.hpp"
#include "flightsim/root_locus.hpp"
#include "linear_systems.hpp"

namespace flightsim::testing {
namespace {

using Complex = std::complex<double>;

// The locus's poles at gain index i, as a set equal to `expected` within tol * max(1, |p|).
void ExpectPolesAt(const RootLocus& locus, std::size_t i, std::vector<Complex> expected,
                   double tol) {
  ASSERT_EQ(locus.branches.size(), expected.size());
  for (const RootLocusBranch& b : locus.branches) {
    const Complex x = b.poles[i];
    auto best = std::min_element(expected.begin(), expected.end(), [&](Complex p, Complex q) {
      return std::abs(p - x) < std::abs(q - x);
    });
    EXPECT_LT(std::abs(*best - x), tol * std::max(1.0, std::abs(x)))
        << "k = " << locus.gains[i] << ": " << x << " vs " << *best;
    expected.erase(best);
  }
}

// The Etkin 747's theta from elevator with a proportional controller: c = kp (r - y), so the
// closed loop is x' = (A - B k kp C) x; with an actuator 1/(tau s + 1) the state [x, x_a] has
// x' = A x + B x_a, x_a' = (-k kp C x - x_a) / tau. Tolerance 1e-9 relative: two eigenvalue
// computations of the same (well-conditioned, distinct-root) matrices, each to ~1e-13.
TEST(RootLocus, PolesAreTheEigenvaluesOfAMinusBkKC) {
  const StateSpace f = Etkin747Elevator(3);
  const double kp = -1.5, tau = 0.1;
  LoopDesign d;
  d.kp = kp;
  const RootLocus plain = ComputeRootLocus(LoopPlantOf(f), d, 0.0, 4.0, 9);
  d.actuator_lag = tau;
  const RootLocus lagged = ComputeRootLocus(LoopPlantOf(f), d, 0.0, 4.0, 9);
  ASSERT_EQ(plain.gains.size(), 9u);
  for (std::size_t i = 0; i < plain.gains.size(); ++i) {
    const double k = plain.gains[i];
    EXPECT_DOUBLE_EQ(k, 0.5 * static_cast<double>(i));
    ExpectPolesAt(plain, i, Eig(f.A - f.B * (k * kp) * f.C), 1e-9);
    Eigen::MatrixXd M = Eigen::MatrixXd::Zero(5, 5);
    M.topLeftCorner(4, 4) = f.A;
    M.topRightCorner(4, 1) = f.B;
    M.bottomLeftCorner(1, 4) = -k * kp * f.C / tau;
    M(4, 4) = -1.0 / tau;
    ExpectPolesAt(lagged, i, Eig(M), 1e-9);
  }
}

// 1 + K / (s (s + 1) (s + 2)) = 0: s^3 + 3 s^2 + 2 s + K, Routh: unstable for K > 6, where the
// pair crosses at s = +-i sqrt 2. The bisection's 1e-9 relative in k, then the linear
// interpolation of Re across the last bracket, gives k to well within 1e-8 relative.
TEST(RootLocus, ThirdOrderLoopCrossesAtKSixAndOmegaRootTwo) {
  LoopDesign d;
  d.kp = 1.0;
  const RootLocus locus =
      ComputeRootLocus(LoopPlantOf(Companion({1.0}, {1.0, 3.0, 2.0, 0.0})), d, 0.0, 10.0, 41);
  std::vector<RootLocusCrossing> all;
  for (const RootLocusBranch& b : locus.branches)
    all.insert(all.end(), b.crossings.begin(), b.crossings.end());
  ASSERT_EQ(all.size(), 1u);  // the pair's upper root only
  EXPECT_TRUE(all[0].into_right_half_plane);
  EXPECT_NEAR(all[0].gain, 6.0, 6e-8);
  EXPECT_NEAR(all[0].frequency, std::sqrt(2.0), 1e-6);
  // The real pole from the origin (k = 0) starts on the axis: not "stable", and no crossing is
  // claimed for it between samples where its real part keeps its sign.
  EXPECT_THROW(ComputeRootLocus(LoopPlantOf(Companion({1.0}, {1.0, 1.0})), d, 1.0, 1.0, 5),
               InputError);
  EXPECT_THROW(ComputeRootLocus(LoopPlantOf(Companion({1.0}, {1.0, 1.0})), d, 0.0, 1.0, 1),
               InputError);
}

// The 747 pitch-attitude hold of docs/cli/loop.md on the Etkin 747: its gain margin at the
// phase crossover (the only one) is the gain that destabilises it, k = 10^(GM/20); the mode
// crosses at the phase-crossover frequency. Tolerance 1e-6 relative: GM's crossover is refined
// to 1e-10 in w and the locus's crossing to 1e-9 in k.
TEST(RootLocus, CrossingGainIsTheGainMargin) {
  const LoopDesign d = PitchAttitudeHold();
  const LoopPlant plant = LoopPlantOf(Etkin747Elevator(3));
  const LoopAnalysis a = AnalyzeLoop(plant, d);
  ASSERT_TRUE(a.stable);
  ASSERT_EQ(a.margins.phase_crossovers.size(), 1u);
  const double k_margin = std::pow(10.0, a.margins.gain_margin->gain_margin_db / 20.0);
  const RootLocus locus = ComputeRootLocus(plant, d, 0.0, 1.5 * k_margin, 51);
  std::vector<RootLocusCrossing> all;
  for (const RootLocusBranch& b : locus.branches)
    all.insert(all.end(), b.crossings.begin(), b.crossings.end());
  ASSERT_EQ(all.size(), 1u);
  EXPECT_TRUE(all[0].into_right_half_plane);
  EXPECT_NEAR(all[0].gain / k_margin, 1.0, 1e-6);
  EXPECT_NEAR(all[0].frequency / a.margins.gain_margin->frequency, 1.0, 1e-6);
}

}  // namespace
}  // namespace flightsim::testing
