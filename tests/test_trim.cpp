// Trim: published reference condition, the definitions of each trim kind, and every failure.
#include <gtest/gtest.h>

#include <cmath>

#include "fixtures.hpp"
#include "flightsim/atmosphere.hpp"
#include "flightsim/dynamics.hpp"
#include "flightsim/errors.hpp"
#include "flightsim/trim.hpp"
#include "trim_residual.hpp"

namespace flightsim {
namespace {

using testing::DataFile;
using testing::ScaledResidual;

const Aircraft& B747() { return testing::BundledAircraft("b747-cruise.yaml"); }

// The build-up 747 is Etkin's aircraft in its own stability axes: at the reference condition
// alpha = 0 and elevator = 0 up to CL0 = 0.654 against Cw0 = 0.65407 (alpha ~ 1.5e-5 rad),
// and the throttle is drag over available thrust, computed here by hand from the file.
TEST(Trim, Boeing747ReferenceCondition) {
  const TrimResult t = Trim(B747(), {});
  EXPECT_NEAR(t.alpha, 0.0, 5e-5);
  EXPECT_NEAR(t.elevator, 0.0, 5e-5);
  EXPECT_NEAR(t.beta, 0.0, 1e-12);
  EXPECT_NEAR(t.phi, 0.0, 1e-12);
  const double qbar = 0.5 * 0.3045 * 235.9 * 235.9;
  const double dM = 235.9 / Isa(12192.0).speed_of_sound - 0.799473;  // ~ -3e-7
  // CD0 + CDa alpha + CDM dM (K = 0; CDde de ~ 4e-11 is below the tolerance)
  const double drag = qbar * 511.0 * (0.043 + 0.4347 * t.alpha + 0.0275181 * dM);
  const double available = 4 * 200000.0 * std::pow(0.3045 / kIsaRho0, 0.75);
  EXPECT_NEAR(t.throttle, drag / available, 1e-9);
  EXPECT_NEAR(t.thrust, drag, 1e-6 * drag);
  EXPECT_NEAR(t.load_factor, 1.0, 1e-9);
  EXPECT_LT(ScaledResidual(B747(), t), 1e-9);
  EXPECT_LT(t.residual, 1e-9);
}

// Steady climb, wings level: theta = alpha + gamma exactly (beta = 0 by symmetry).
TEST(Trim, ClimbHasThetaEqualAlphaPlusGamma) {
  Condition c = B747().condition;
  c.altitude = 6000.0;
  c.density.reset();
  c.speed = 200.0;
  c.gamma = 2.0 * kDegToRad;
  TrimRequest req;
  req.condition = c;
  const TrimResult t = Trim(B747(), req);
  EXPECT_NEAR(t.theta, t.alpha + c.gamma, 1e-12);
  EXPECT_NEAR(t.phi, 0.0, 1e-12);
  EXPECT_NEAR(t.beta, 0.0, 1e-10);
  EXPECT_LT(ScaledResidual(B747(), t), 1e-9);
  // Climbing needs more thrust than level flight at the same speed and altitude.
  req.condition->gamma = 0.0;
  EXPECT_GT(t.throttle, Trim(B747(), req).throttle);
}

// A coordinated (beta = 0) level turn. With no side force at beta = 0 (CYdr = 0 here), the
// exact kinematics of a steady level turn, derived from the body-axis y force equation
// (v_dot = 0: g cos(theta) sin(phi) = psi_dot V (cos(phi) cos(theta) cos(alpha) +
// sin(theta) sin(alpha))) and the horizontal velocity (tan(theta) = cos(phi) tan(alpha)),
// must hold to rounding; tan(phi) = V psi_dot / g is only their theta = 0 limit.
TEST(Trim, CoordinatedTurnMeetsItsKinematics) {
  Aircraft ac = B747();
  ac.aerodynamics->CYdr = 0.0;
  Condition c = ac.condition;
  c.altitude = 3000.0;
  c.density.reset();
  c.speed = 150.0;
  TrimRequest req;
  req.condition = c;
  req.turn_rate = 3.0 * kDegToRad;
  const TrimResult t = Trim(ac, req);
  const double V = 150.0, psi_dot = req.turn_rate.value();
  EXPECT_NEAR(t.turn_rate, psi_dot, 1e-12);
  EXPECT_NEAR(t.beta, 0.0, 1e-12);
  // Body rates are the turn rate resolved in body axes (notes eq. 2.18 with phi_dot = theta_dot =
  // 0).
  EXPECT_NEAR(t.x[kP], -psi_dot * std::sin(t.theta), 1e-12);
  EXPECT_NEAR(t.x[kQ], psi_dot * std::sin(t.phi) * std::cos(t.theta), 1e-12);
  EXPECT_NEAR(t.x[kR], psi_dot * std::cos(t.phi) * std::cos(t.theta), 1e-12);
  EXPECT_NEAR(std::tan(t.theta), std::cos(t.phi) * std::tan(t.alpha), 1e-10);
  const double lhs = kGravity * std::cos(t.theta) * std::sin(t.phi);
  const double rhs = psi_dot * V *
                     (std::cos(t.phi) * std::cos(t.theta) * std::cos(t.alpha) +
                      std::sin(t.theta) * std::sin(t.alpha));
  EXPECT_NEAR(lhs, rhs, 1e-9);
  EXPECT_GT(std::abs(std::atan(V * psi_dot / kGravity) - t.phi), 1e-5);  // theta != 0 matters
  EXPECT_NEAR(t.load_factor, 1.0 / std::cos(t.phi), 2e-2);  // point-mass estimate, alpha small
  EXPECT_LT(ScaledResidual(ac, t), 1e-9);
}

TEST(Trim, BankAngleTurnHitsItsBank) {
  TrimRequest req;
  req.bank = 30.0 * kDegToRad;
  const TrimResult t = Trim(B747(), req);
  EXPECT_NEAR(t.phi, 30.0 * kDegToRad, 1e-12);
  EXPECT_NEAR(t.beta, 0.0, 1e-12);
  EXPECT_GT(t.turn_rate, 0.0);
  EXPECT_LT(ScaledResidual(B747(), t), 1e-9);
}

// Symmetric pull-up: wings level, q = g (n - cos gamma)/V, and the achieved load factor is
// the requested one.
TEST(Trim, PullUpReachesItsLoadFactor) {
  const Aircraft ac = LoadAircraft(DataFile("navion.yaml")).aircraft;
  TrimRequest req;
  req.load_factor = 1.5;
  const TrimResult t = Trim(ac, req);
  EXPECT_NEAR(t.load_factor, 1.5, 1e-9);
  EXPECT_NEAR(t.x[kQ], kGravity * 0.5 / t.condition.speed, 1e-12);
  EXPECT_NEAR(t.phi, 0.0, 1e-12);
  EXPECT_LT(ScaledResidual(ac, t), 1e-9);
}

// Steady-heading sideslip: the sideslip asked, no turn, wings banked against the side force.
TEST(Trim, SteadySideslipHoldsHeading) {
  const Aircraft ac = LoadAircraft(DataFile("navion.yaml")).aircraft;
  TrimRequest req;
  req.sideslip = 5.0 * kDegToRad;
  const TrimResult t = Trim(ac, req);
  EXPECT_NEAR(t.beta, 5.0 * kDegToRad, 1e-12);
  EXPECT_NEAR(t.turn_rate, 0.0, 1e-12);
  EXPECT_NEAR(t.x.segment<3>(kP).norm(), 0.0, 1e-12);
  EXPECT_GT(std::abs(t.rudder), 1e-3);
  EXPECT_LT(ScaledResidual(ac, t), 1e-9);
}

// Robust and deterministic: the same condition gives bit-identical answers, and a sweep of
// speeds trims at every point with alpha falling as speed rises.
TEST(Trim, DeterministicAndRobustAcrossSpeeds) {
  const TrimResult a = Trim(B747(), {}), b = Trim(B747(), {});
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.u, b.u);
  Condition c = B747().condition;
  c.altitude = 6000.0;
  c.density.reset();
  double previous_alpha = 1.0;
  for (double V = 130.0; V <= 260.0; V += 10.0) {
    c.speed = V;
    TrimRequest req;
    req.condition = c;
    const TrimResult t = Trim(B747(), req);
    EXPECT_LT(t.alpha, previous_alpha) << V;
    EXPECT_LT(ScaledResidual(B747(), t), 1e-9) << V;
    previous_alpha = t.alpha;
  }
}

TEST(Trim, EveryBundledBuildUpAircraftTrims) {
  for (const char* f : {"b747-cruise.yaml", "navion.yaml"}) {
    const Aircraft ac = LoadAircraft(DataFile(f)).aircraft;
    const TrimResult t = Trim(ac, {});
    EXPECT_LT(ScaledResidual(ac, t), 1e-9) << f;
  }
}

// --- no solution is never a solution --------------------------------------------------------

template <typename E>
std::string MessageOf(const Aircraft& ac, const TrimRequest& req) {
  try {
    Trim(ac, req);
  } catch (const E& e) {
    return e.what();
  }
  return "no exception";
}

TEST(TrimFailure, ControlBeyondItsLimitSaysWhichAndByHowMuch) {
  TrimRequest req;
  req.load_factor = 2.0;  // needs 1.6 times the available thrust at 40000 ft
  const std::string msg = MessageOf<NoSolutionError>(B747(), req);
  EXPECT_NE(msg.find("throttle"), std::string::npos) << msg;
  EXPECT_NE(msg.find("beyond its limit [0, 1]"), std::string::npos) << msg;
  EXPECT_NE(msg.find("by 0.6"), std::string::npos) << msg;
}

TEST(TrimFailure, ElevatorLimitIsRespected) {
  Aircraft ac = B747();
  ac.controls.elevator = {-0.01, 0.01};  // the turn needs about -0.019 rad
  TrimRequest req;
  req.bank = 30.0 * kDegToRad;
  const std::string msg = MessageOf<NoSolutionError>(ac, req);
  EXPECT_NE(msg.find("elevator"), std::string::npos) << msg;
}

TEST(TrimFailure, AlphaBeyondAlphaMax) {
  Condition c = B747().condition;
  c.speed = 120.0;
  TrimRequest req;
  req.condition = c;
  const std::string msg = MessageOf<NoSolutionError>(B747(), req);
  EXPECT_NE(msg.find("alpha_max"), std::string::npos) << msg;
}

TEST(TrimFailure, NoPitchControlDoesNotConverge) {
  Aircraft ac = B747();
  ac.aerodynamics->Cm0 = 0.05;  // a pitching moment nothing can cancel
  ac.aerodynamics->Cma = 0.0;
  ac.aerodynamics->Cmde = 0.0;
  ac.aerodynamics->Cmq = 0.0;
  const std::string msg = MessageOf<NoSolutionError>(ac, {});
  EXPECT_NE(msg.find("did not converge"), std::string::npos) << msg;
  EXPECT_NE(msg.find("q_dot"), std::string::npos) << msg;
}

TEST(TrimFailure, StabilityDerivativeFileNeedsAerodynamics) {
  const Aircraft ac = LoadAircraft(DataFile("b747-derivatives.yaml")).aircraft;
  const std::string msg = MessageOf<InputError>(ac, {});
  EXPECT_NE(msg.find("aerodynamics"), std::string::npos) << msg;
}

TEST(TrimFailure, TwoTrimKindsAtOnceIsBadInput) {
  TrimRequest req;
  req.bank = 0.3;
  req.sideslip = 0.05;
  EXPECT_NE(MessageOf<InputError>(B747(), req).find("choose one"), std::string::npos);
}

TEST(TrimFailure, ConditionOutsideTheAtmosphereIsBadInput) {
  Condition c = B747().condition;
  c.altitude = 25000.0;
  TrimRequest req;
  req.condition = c;
  EXPECT_NE(MessageOf<InputError>(B747(), req).find("altitude"), std::string::npos);
  c.altitude = 1000.0;
  c.speed = -5.0;
  req.condition = c;
  EXPECT_NE(MessageOf<InputError>(B747(), req).find("speed must be > 0"), std::string::npos);
}

}  // namespace
}  // namespace flightsim
