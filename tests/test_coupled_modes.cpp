// The modes of an aircraft that is not symmetric (a single propeller's torque, P-factor and
// slipstream): its straight-flight trim couples the longitudinal and lateral blocks a little, the
// modes are the blocks' (the notes' symmetric analysis), and each carries the root of the
// coupled model it becomes (PairWithCoupledModel). Checked against the coupled model's own
// matrix, independently of the pairing code, and the pairing's refusal where modes merge.
#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <cmath>
#include <complex>
#include <string>

#include "cli_runner.hpp"
#include "fixtures.hpp"
#include "flightsim/aircraft_file.hpp"
#include "flightsim/airspeed.hpp"
#include "flightsim/analysis.hpp"
#include "flightsim/atmosphere.hpp"
#include "flightsim/linearize.hpp"
#include "flightsim/modes.hpp"
#include "jsbsim_root.hpp"
#include "level_trim.hpp"

namespace flightsim {
namespace {

using testing::CliResult;
using testing::DataFile;
using testing::JsbsimRoot;
using testing::RunCli;

constexpr int kCoupledStates[8] = {kU, kW, kQ, kTheta, kV, kP, kR, kPhi};

Eigen::Matrix<std::complex<double>, 8, 8> Coupled(const LinearizedAircraft& linear) {
  Eigen::Matrix<std::complex<double>, 8, 8> A;
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j) A(i, j) = (*linear.A_full)(kCoupledStates[i], kCoupledStates[j]);
  return A;
}

// The smallest singular value of A - lambda I over the largest of A: 0 exactly at an eigenvalue.
// Round-off of the 8x8 SVD and of a root found by QR iteration is ~1e-15 ||A||; a root off by
// 1% of its own size (the c172x's roots are at least 0.01 of ||A||) leaves 1e-4: 1e-10 tells
// the two apart by decades.
double DistanceFromSingular(const Eigen::Matrix<std::complex<double>, 8, 8>& A,
                            std::complex<double> lambda) {
  const Eigen::Matrix<std::complex<double>, 8, 8> M =
      A - lambda * Eigen::Matrix<std::complex<double>, 8, 8>::Identity();
  const Eigen::JacobiSVD<Eigen::Matrix<std::complex<double>, 8, 8>> svd_M(M);
  const Eigen::JacobiSVD<Eigen::Matrix<std::complex<double>, 8, 8>> svd_A(A);
  return svd_M.singularValues()[7] / svd_A.singularValues()[0];
}

// The c172x (JSBSim's fleet, 90 KCAS at 5,000 ft): trimmed with sideslip, aileron and rudder
// against its propeller, it gives five named modes, each with a root of the coupled model near
// its own. 20% is the largest shift the fleet's single-propeller airplanes show on their
// oscillatory and fast modes (the spiral, a small difference of large terms, moves more and is
// held only to be a root and the nearest).
TEST(CoupledModes, C172xModesCarryTheCoupledModelsRoots) {
  const std::string root = JsbsimRoot();
  if (root.empty()) GTEST_SKIP() << "no JSBSim aircraft (set FLIGHTSIM_JSBSIM_ROOT)";
  const LoadedAircraft loaded = LoadAircraft(root + "/aircraft/c172x/c172x.xml");
  TrimRequest request = testing::LevelAtKcas(1524.0, 90);
  const ModesAnalysis a =
      AnalyzeModes(loaded.aircraft, TrimAt(loaded.aircraft, request), Axes::kStability);
  EXPECT_GT(a.coupling, kDecoupledBlocksTolerance);
  EXPECT_NE(a.trim->beta, 0.0);
  const Eigen::Matrix<std::complex<double>, 8, 8> A = Coupled(a.linear);
  int named = 0;
  for (const BlockModes* b : {&a.modes.longitudinal, &a.modes.lateral})
    for (const Mode& m : b->modes) {
      ++named;
      ASSERT_TRUE(m.coupled_eigenvalue) << m.name;
      EXPECT_LT(DistanceFromSingular(A, *m.coupled_eigenvalue), 1e-10) << m.name;
      const std::complex<double> block = m.dimensional.eigenvalue;
      if (m.name != "spiral") {
        EXPECT_LT(std::abs(*m.coupled_eigenvalue - block), 0.2 * std::abs(block)) << m.name;
      }
      EXPECT_EQ(block.imag() > 0, m.coupled_eigenvalue->imag() > 0) << m.name;
    }
  EXPECT_EQ(named, 5);
}

// A symmetric aircraft in straight flight: no coupling beyond round-off, no coupled roots.
TEST(CoupledModes, SymmetricAircraftHasNone) {
  const LoadedAircraft loaded = LoadAircraft(DataFile("navion.yaml"));
  const ModesAnalysis a =
      AnalyzeModes(loaded.aircraft, TrimAt(loaded.aircraft, TrimRequest{}), Axes::kStability);
  EXPECT_LE(a.coupling, kDecoupledBlocksTolerance);  // round-off of the numeric Jacobian
  for (const Mode& m : a.modes.longitudinal.modes) EXPECT_FALSE(m.coupled_eigenvalue);
  for (const Mode& m : a.modes.lateral.modes) EXPECT_FALSE(m.coupled_eigenvalue);
}

// Two blocks with the same root -1 (u and v, each alone in its row), the other roots apart
// (-2, -3, -4 and -5, -6, -7 on the diagonal), and a cross term eps between u and v: the coupled
// roots -1 +/- eps are both nearest the same block roots, so the modes have merged and the
// blocks' modes are not the aircraft's.
TEST(CoupledModes, MergedModesAreRefused) {
  LinearizedAircraft linear;
  linear.reference.u0 = 50;
  Eigen::Matrix<double, kNumStates, kNumStates> A =
      Eigen::Matrix<double, kNumStates, kNumStates>::Zero();
  const double diagonal[8] = {-1, -2, -3, -4, -1, -5, -6, -7};
  for (int i = 0; i < 8; ++i) A(kCoupledStates[i], kCoupledStates[i]) = diagonal[i];
  A(kU, kV) = A(kV, kU) = 0.1;
  linear.A_full = A;
  AircraftModes modes;
  modes.longitudinal.eigenvalues << -1, -2, -3, -4;
  modes.lateral.eigenvalues << -1, -5, -6, -7;
  EXPECT_THROW(PairWithCoupledModel(linear, modes), CoupledFlightError);
}

// The command line: the text names the coupling and prints each mode's coupled root; the JSON
// has `coupling` and each mode's `coupled_eigenvalue`.
TEST(CoupledModesCli, C172xTextAndJson) {
  const std::string root = JsbsimRoot();
  if (root.empty()) GTEST_SKIP() << "no JSBSim aircraft (set FLIGHTSIM_JSBSIM_ROOT)";
  const std::string file = root + "/aircraft/c172x/c172x.xml";
  const CliResult text = RunCli("modes " + file + " --altitude 1524 --cas 90kt");
  ASSERT_EQ(text.status, 0) << text.err;
  EXPECT_NE(text.out.find("coupling   the aircraft is not symmetric"), std::string::npos);
  EXPECT_NE(text.out.find("coupled model"), std::string::npos);
  const CliResult json = RunCli("modes " + file + " --altitude 1524 --cas 90kt --json");
  ASSERT_EQ(json.status, 0) << json.err;
  EXPECT_NE(json.out.find("\"coupling\":"), std::string::npos);
  EXPECT_NE(json.out.find("\"coupled_eigenvalue\":"), std::string::npos);
}

}  // namespace
}  // namespace flightsim
