// The output rate from the fastest mode (sampling.hpp): every mode of the 12-state Jacobian
// gets at least 20 samples in its time constant and its period, within the cap.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "fixtures.hpp"
#include "flightsim/analysis.hpp"
#include "flightsim/sampling.hpp"

namespace flightsim {
namespace {

using testing::DataFile;

// The shortest time constant or period among the eigenvalues of A_full (positions x, y left
// out; |lambda| under 1e-6 of the largest is neutral), computed here from the full Jacobian,
// not from the named modes of the decoupled blocks the rate is chosen from.
double ShortestTime(const LinearizedAircraft& body) {
  const Eigen::MatrixXd A = body.A_full->bottomRightCorner(kNumStates - kZ, kNumStates - kZ);
  const Eigen::VectorXcd e = Eigen::EigenSolver<Eigen::MatrixXd>(A, false).eigenvalues();
  double largest = 0, shortest = 1e300;
  for (int i = 0; i < e.size(); ++i) largest = std::max(largest, std::abs(e[i]));
  for (int i = 0; i < e.size(); ++i) {
    if (std::abs(e[i]) < 1e-6 * largest) continue;
    if (e[i].real() != 0) shortest = std::min(shortest, 1 / std::abs(e[i].real()));
    if (e[i].imag() != 0) shortest = std::min(shortest, 2 * kPi / std::abs(e[i].imag()));
  }
  return shortest;
}

TEST(Sampling, AFastRollingFighterGetsTwentySamplesInItsFastestMode) {
  for (const char* file : {"f16.yaml", "navion.yaml", "b747-cruise.yaml"}) {
    const Aircraft ac = LoadAircraft(DataFile(file)).aircraft;
    const OperatingPoint op = TrimAt(ac, TrimRequest{});
    const LinearizedAircraft body = LinearModelAt(ac, op, Axes::kBody);
    const SampleRate s = RateForFastestMode(body);
    const double T = ShortestTime(body);
    // The decoupled blocks' eigenvalues are the full model's in straight flight (the coupling
    // is zero), to the rounding of the eigensolvers: 1e-9 relative.
    EXPECT_NEAR(s.time, T, 1e-9 * T) << file;
    EXPECT_GE(s.rate * T, kSamplesPerFastestTime) << file;
    EXPECT_LT((s.rate - 1) * T, kSamplesPerFastestTime) << file;  // the least whole Hz that does
    EXPECT_EQ(s.rate, std::ceil(s.rate));
    EXPECT_FALSE(s.capped) << file;
  }
}

TEST(Sampling, ADerivativeSetUsesItsBlocks) {
  // No A_full: the rate comes from the stability-axes blocks alone.
  const Aircraft ac = LoadAircraft(DataFile("b747-derivatives.yaml")).aircraft;
  const SampleRate s = RateForFastestMode(
      LinearModelAt(ac, TrimAt(ac, TrimRequest{}), Axes::kStability, AxesRule::kModelsOwn));
  EXPECT_GT(s.time, 0.0);
  EXPECT_GE(s.rate * s.time, kSamplesPerFastestTime);
  EXPECT_FALSE(s.mode.empty());
}

TEST(Sampling, AModeFasterThanTheCapIsCapped) {
  // The Navion's dynamics 1000 times faster (A scaled: every eigenvalue times 1000): its roll
  // mode would want ~1.7e5 Hz.
  const Aircraft ac = LoadAircraft(DataFile("navion.yaml")).aircraft;
  LinearizedAircraft fast = LinearModelAt(ac, TrimAt(ac, TrimRequest{}), Axes::kStability);
  fast.A_full.reset();
  fast.longitudinal.A *= 1000;
  fast.lateral.A *= 1000;
  const SampleRate s = RateForFastestMode(fast);
  EXPECT_TRUE(s.capped);
  EXPECT_EQ(s.rate, kMaxAutomaticRate);
}

}  // namespace
}  // namespace flightsim
