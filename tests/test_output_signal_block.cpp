// The SISO blocks of the output signals (OutputSignalBlock): nz / elevator against the hand
// forms of its steady state and of its instant response (the D term through Z_de), gamma against
// theta - alpha, and a blended measurement against its parts.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <complex>

#include "fixtures.hpp"
#include "flightsim/analysis.hpp"
#include "flightsim/derivatives.hpp"
#include "flightsim/errors.hpp"
#include "flightsim/linearize.hpp"
#include "flightsim/loop.hpp"
#include "flightsim/output_signals.hpp"
#include "flightsim/state_space.hpp"
#include "flightsim/transfer.hpp"

namespace flightsim {
namespace {

using testing::DataFile;

struct Case {
  Aircraft aircraft;
  OperatingPoint op;
  LinearizedAircraft body, stability;
};

// A 2 deg climb, so theta0 is well away from 0 and the steady nz (-sin theta0 theta) is not tiny.
Case Climb(const std::string& file) {
  Case c{LoadAircraft(DataFile(file)).aircraft, {}, {}, {}};
  TrimRequest request;
  request.condition = c.aircraft.condition;
  request.condition->gamma = 2 * kDegToRad;
  c.op = TrimAt(c.aircraft, request);
  c.body = LinearModelAt(c.aircraft, c.op, Axes::kBody);
  c.stability = LinearModelAt(c.aircraft, c.op, Axes::kStability);
  return c;
}

std::complex<double> At(const StateSpace& ss, std::complex<double> s) {
  return EvaluateTransferFunction(MakeHessenbergRealization(ss), s);
}

TEST(OutputSignalBlock, NzPerElevatorSteadyStateIsTheWeightAlongTheTiltedBodyAxis) {
  // Once the response settles (u', w', q, theta' all 0) the specific force is minus the weight,
  // f_z = -g cos(theta) cos(phi), so d nz = -sin(theta0) d theta: the steady gain of nz is
  // -sin(theta0) times theta's, the latter from the stability-axes block of MakeStateSpace.
  const Case c = Climb("navion.yaml");
  const StateSpace nz = OutputSignalBlock(c.body, *c.op.trim, "elevator", "nz");
  const TransferFunction tf = ComputeTransferFunction(nz);
  const TransferFunction theta =
      ComputeTransferFunction(MakeStateSpace(c.stability, "elevator", "theta"));
  ASSERT_TRUE(tf.dc_gain && theta.dc_gain);
  const double theta0 = c.op.trim->x[kTheta];
  // Both from one Jacobian (the stability block is the body one rotated): 1e-6 of the
  // theta gain's size covers its round-off (relative ~1e-7 per entry, the rows cancel to
  // g sin(theta0) d theta ~ 0.1 of their terms).
  EXPECT_NEAR(*tf.dc_gain, -std::sin(theta0) * *theta.dc_gain, 1e-6 * std::abs(*theta.dc_gain));
  EXPECT_GT(std::abs(*tf.dc_gain), 1e-3);  // a real gain, not a vanished one
}

TEST(OutputSignalBlock, NzRespondsToElevatorAtOnceThroughZde) {
  // s -> infinity: only the instant force of the deflection is left. In stability axes the
  // plunge equation is (m - Z_wdot) w' = Z_de de + (states, 0 at t = 0+), so the normal force
  // is Z_de + Z_wdot w' = Z_de m / (m - Z_wdot) and the axial one X_de + X_wdot w'; along the
  // body z axis (alpha0 from the stability axes) f_z = (X sin(alpha0) + Z cos(alpha0)) / m and
  // nz = -f_z / g. The derivatives come from DerivativesAt, not from the Jacobian.
  const Case c = Climb("navion.yaml");
  const DimensionalDerivatives d = DerivativesAt(c.aircraft, c.op).dimensional;
  const double m = c.aircraft.mass;
  const double wdot = d.Zde / (m - d.Zwdot);
  const double Z = d.Zde + d.Zwdot * wdot, X = d.Xde + d.Xwdot * wdot;
  const double alpha0 = c.op.trim->alpha;
  const double by_hand = -(X * std::sin(alpha0) + Z * std::cos(alpha0)) / (m * kGravity);
  const StateSpace nz = OutputSignalBlock(c.body, *c.op.trim, "elevator", "nz");
  // The derivatives and the Jacobian are two differentiations of the same model: 1e-5 relative.
  EXPECT_NEAR(nz.D, by_hand, 1e-5 * std::abs(by_hand));
  EXPECT_GT(nz.D, 0.0);  // trailing edge down lifts: Z_de < 0, nz up
  EXPECT_NEAR(std::abs(At(nz, {0, 1e6})), std::abs(by_hand), 1e-4 * std::abs(by_hand));
}

TEST(OutputSignalBlock, GammaIsThetaMinusAlpha) {
  // To first order in wings-level flight gamma = theta - alpha; theta and alpha from
  // MakeStateSpace's stability-axes blocks, gamma from the body-axes output rows.
  const Case c = Climb("navion.yaml");
  const StateSpace gamma = OutputSignalBlock(c.body, *c.op.trim, "elevator", "gamma");
  const StateSpace theta = MakeStateSpace(c.stability, "elevator", "theta");
  const StateSpace alpha = MakeStateSpace(c.stability, "elevator", "alpha");
  for (double w : {0.01, 0.1, 0.3, 1.0, 3.0, 10.0, 30.0}) {
    const std::complex<double> s(0, w);
    const std::complex<double> expected = At(theta, s) - At(alpha, s);
    // One Jacobian in two axes: 1e-6 of the larger of the two parts (rounding ~1e-9).
    EXPECT_NEAR(std::abs(At(gamma, s) - expected), 0.0,
                1e-6 * std::max(std::abs(At(theta, s)), std::abs(At(alpha, s))))
        << "w = " << w;
  }
  EXPECT_EQ(gamma.D, 0.0);  // gamma is an integral of forces: no feedthrough
}

TEST(OutputSignalBlock, ABlendIsTheSumOfItsParts) {
  const Case c = Climb("navion.yaml");
  const StateSpace blend =
      OutputSignalBlock(c.body, *c.op.trim, "elevator", {{"nz", 1.0}, {"q", 2.5}});
  const StateSpace nz = OutputSignalBlock(c.body, *c.op.trim, "elevator", "nz");
  const StateSpace q = OutputSignalBlock(c.body, *c.op.trim, "elevator", "q");
  EXPECT_EQ(blend.output, "1*nz+2.5*q");
  for (double w : {0.05, 0.5, 5.0}) {
    const std::complex<double> s(0, w), sum = At(nz, s) + 2.5 * At(q, s);
    EXPECT_NEAR(std::abs(At(blend, s) - sum), 0.0, 1e-9 * std::abs(sum)) << "w = " << w;
  }
}

TEST(OutputSignalBlock, AltitudeIntegratesAndAyIsLateral) {
  const Case c = Climb("navion.yaml");
  const TransferFunction h =
      ComputeTransferFunction(OutputSignalBlock(c.body, *c.op.trim, "elevator", "altitude"));
  EXPECT_FALSE(h.dc_gain);  // a free integrator: a step of elevator changes the climb rate
  const StateSpace ay = OutputSignalBlock(c.body, *c.op.trim, "rudder", "ay");
  EXPECT_EQ(ay.states.front(), "v");
  EXPECT_NE(ay.D, 0.0);  // the rudder's side force acts at once
  EXPECT_THROW(OutputSignalBlock(c.body, *c.op.trim, "elevator", "ay"), InputError);
  EXPECT_THROW(OutputSignalBlock(c.body, *c.op.trim, "aileron", "nz"), InputError);
  EXPECT_THROW(OutputSignalBlock(c.body, *c.op.trim, "elevator", "flaps"), InputError);
  EXPECT_THROW(OutputSignalBlock(c.body, *c.op.trim, "elevator", {{"nz", 1.0}, {"nz", 2.0}}),
               InputError);
}

TEST(OutputSignalBlock, AProportionalLoopOnNzHasThePolesOfItsFeedthroughAlgebra) {
  // u = kp (r - y), y = C x + D u: u = kp (r - C x) / (1 + kp D), so the closed loop is
  // A - B kp C / (1 + kp D); the D of nz makes the 1 + kp D a real term (kp D ~ -0.1 here).
  const Case c = Climb("navion.yaml");
  const StateSpace nz =
      OutputSignalBlock(c.body, *c.op.trim, "elevator", {{"nz", 1.0}, {"q", 0.5}});
  LoopDesign design;
  design.kp = -0.05;  // rad of elevator per g: negative, as nz's steady gain is negative
  const LoopAnalysis a = AnalyzeLoop(LoopPlantOf(nz), design);
  const Eigen::MatrixXd closed = nz.A - design.kp * nz.B * nz.C / (1 + design.kp * nz.D);
  Eigen::EigenSolver<Eigen::MatrixXd> eig(closed);
  ASSERT_EQ(a.closed_loop_poles.size(), static_cast<std::size_t>(closed.rows()));
  for (int i = 0; i < closed.rows(); ++i) {
    double nearest = 1e300;
    for (const auto& p : a.closed_loop_poles)
      nearest = std::min(nearest, std::abs(p - eig.eigenvalues()[i]));
    // Two eigensolvers of the same 4x4 matrix: 1e-9 of the spectrum's size (~5 rad/s).
    EXPECT_LT(nearest, 1e-8) << eig.eigenvalues()[i];
  }
}

}  // namespace
}  // namespace flightsim
