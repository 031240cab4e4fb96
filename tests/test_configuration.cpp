// Stability derivatives from the configuration (notes ch. 4): every formula against a hand
// computation with independent numbers, the neutral point as the root of Cma(h), the cg sweep's
// exact roots losing static stability at h_n, the configuration block of the aircraft file,
// the estimates used as aerodynamics, and the Cessna 172 estimates against its published set.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdlib>
#include <optional>
#include <string>

#include "cli_runner.hpp"
#include "fixtures.hpp"
#include "flightsim/aircraft_file.hpp"
#include "flightsim/cg_sweep.hpp"
#include "flightsim/condition.hpp"
#include "flightsim/configuration.hpp"
#include "flightsim/errors.hpp"
#include "flightsim/trim.hpp"

namespace flightsim {
namespace {

// Hand-made numbers (no published aircraft): every term switched on.
Geometry TestGeometry() { return Geometry{20.0, 2.0, 12.0}; }

Configuration TestConfiguration() {
  Configuration k;
  k.h = 0.30;
  k.wing_body.a_wb = 5.0;
  k.wing_body.h_nwb = 0.25;
  k.wing_body.Cm_ac = -0.04;
  k.wing_body.alpha0_wb = -0.05;
  k.wing_body.h_0 = 0.20;
  k.wing_body.dCm_ac_dq_hat = -0.1;
  k.horizontal_tail = {4.0, 6.0, 4.0, -0.01, 0.9, 0.4, 0.02};  // S_t l_t a_t i_t eta deps eps0
  k.vertical_tail = VerticalTail{3.0, 6.5, 1.2, 3.0, 0.1, 0.05, 0.02};
  k.propulsion.dCm_p_dalpha = 0.1;
  k.propulsion.CTM = 0.01;
  k.propulsion.dCD_dCT = 0.1;
  k.propulsion.dCL_dCT = 0.2;
  k.propulsion.dCm_dCT = -0.05;
  k.CD0 = 0.03, k.CDa = 0.1, k.K = 0.05;
  k.CLM = 0.2, k.CDM = 0.05, k.CmM = -0.1;
  return k;
}

// Sea level, 50 m/s, rho 1.2: qbar S = 0.5 1.2 50^2 20 = 30000 N; m g = 15000 N -> Cw0 = 0.5.
Aircraft TestAircraft() {
  Aircraft ac;
  ac.name = "configuration test";
  ac.mass = 15000.0 / kGravity;
  ac.inertia = {3000.0, 5000.0, 7000.0, 0.0};
  ac.geometry = TestGeometry();
  ac.propulsion.engines = {{5000.0, {0, 0, 0}, 0.0}};
  ac.propulsion.speed_exponent = -1.0;
  ac.propulsion.reference_speed = 50.0;
  ac.configuration = TestConfiguration();
  ac.condition.altitude = 0.0;
  ac.condition.speed = 50.0;
  ac.condition.density = 1.2;
  return ac;
}

// Rounding only: every hand value is written to 7 significant digits or exactly.
constexpr double kHand = 1e-6;

TEST(Configuration, TailVolumesAndNeutralPoint) {
  const Configuration k = TestConfiguration();
  const Geometry g = TestGeometry();
  // l_t_bar = 6 + (0.30 - 0.25) 2 = 6.1; V_H_bar = 6.1 * 4 / (2 * 20) = 0.61 (4.5)
  EXPECT_NEAR(TailVolumeBar(k, g), 0.61, 1e-12);
  // V_H = 6 * 4 / 40 = 0.60 = V_H_bar - S_t/S (h - h_nwb) = 0.61 - 0.2 * 0.05 (4.5)
  EXPECT_NEAR(TailVolume(k, g), 0.60, 1e-12);
  // V_V = 6.5 * 3 / (12 * 20) = 0.08125 (4.42)
  EXPECT_NEAR(FinVolume(*k.vertical_tail, g), 0.08125, 1e-12);
  // dCL_t/dalpha = 0.9 * 4 * (1 - 0.4) = 2.16; CLa = 5 + (4/20) 2.16 = 5.432 (4.3)
  EXPECT_NEAR(LiftSlope(k, g), 5.432, 1e-12);
  // h_n = 0.25 - (0 - 0.61 * 2.16 + 0.1) / 5.432 = 0.25 + 1.2176 / 5.432 = 0.4741532 (4.12)
  EXPECT_NEAR(NeutralPoint(k, g), 0.4741532, kHand);
  // Cma = 5.432 (0.30 - h_n) = 0.2716 - 1.3176 + 0.1 = -0.946 (4.10 = 4.11)
  EXPECT_NEAR(PitchStiffness(k, g), -0.946, 1e-12);
  EXPECT_NEAR(StaticMargin(k, g), 0.4741532 - 0.30, kHand);
}

TEST(Configuration, LiftAndMomentAtZeroAlpha) {
  const Configuration k = TestConfiguration();
  const Geometry g = TestGeometry();
  // alpha_wb = 0.05; alpha_t = 0.05 (1 - 0.4) - 0.02 + 0.01 = 0.02; eta CL_t = 0.9*4*0.02 = 0.072
  // CL0 = 5 * 0.05 + 0.2 * 0.072 = 0.2644 (4.3)
  EXPECT_NEAR(LiftAtZeroAlpha(k, g), 0.2644, 1e-12);
  // Cm0 = -0.04 + 0.1 * 0.05 + 0.2644 * 0.05 - 0.61 * 0.072 = -0.0657 (4.4)
  EXPECT_NEAR(PitchAtZeroAlpha(k, g), -0.0657, 1e-12);
}

TEST(Configuration, PitchRateAndAlphadotTerms) {
  const Configuration k = TestConfiguration();
  const Geometry g = TestGeometry();
  // (Czq)_t = -2 * 0.9 * 4 * 0.6 = -4.32 (4.20); (Cmq)_t = -4.32 * 6 / 2 = -12.96 (4.21)
  EXPECT_NEAR(TailCzq(k, g), -4.32, 1e-12);
  EXPECT_NEAR(TailCmq(k, g), -12.96, 1e-12);
  // (Czq)_wb = 2 * 5 * (0.30 - 0.20) = 1.0 (4.24)
  EXPECT_NEAR(WingBodyCzq(k), 1.0, 1e-12);
  // (Cmq)_wb = -0.1 - 2 * 5 * 0.1 * 0.05 = -0.15 (4.26)
  EXPECT_NEAR(WingBodyCmq(k), -0.15, 1e-12);
  // 4.27: h_bar = 0.225, Cmq_bar = -0.1 + 2.5 * 0.05^2 = -0.09375;
  // -0.09375 - 10 * 0.075^2 = -0.15, the same as 4.26
  const WingBodyPitchDampingPeak peak = WingBodyCmqPeak(k.wing_body);
  EXPECT_NEAR(peak.h_bar, 0.225, 1e-12);
  EXPECT_NEAR(peak.Cmq_bar, -0.09375, 1e-12);
  EXPECT_NEAR(peak.Cmq_bar - 2 * 5.0 * std::pow(k.h - peak.h_bar, 2), WingBodyCmq(k), 1e-12);
  // Czadot = -4.32 * 0.4 = -1.728 (4.30); Cmadot = -12.96 * 0.4 = -5.184 (4.32)
  EXPECT_NEAR(Czadot(k, g), -1.728, 1e-12);
  EXPECT_NEAR(Cmadot(k, g), -5.184, 1e-12);
}

TEST(Configuration, FinTerms) {
  const VerticalTail f = *TestConfiguration().vertical_tail;
  const Geometry g = TestGeometry();
  // Cyb = -3 * 0.9 * 3/20 = -0.405 (4.35)
  EXPECT_NEAR(FinCyb(f, g), -0.405, 1e-12);
  // bracket_p = 2 * 1.2/12 - 0.05 = 0.15; Cyp = -3 * 0.15 * 0.15 = -0.0675 (4.37)
  EXPECT_NEAR(FinCyp(f, g), -0.0675, 1e-12);
  // Cnp = 3 * 0.08125 * 0.15 = 0.0365625 (4.38)
  EXPECT_NEAR(FinCnp(f, g), 0.0365625, 1e-12);
  // bracket_r = 2 * 6.5/12 + 0.02 = 1.1033333; Cyr = 0.45 * 1.1033333 = 0.4965 (4.41)
  EXPECT_NEAR(FinCyr(f, g), 0.4965, 1e-12);
  // Cnr = -3 * 0.08125 * 1.1033333 = -0.2689375 (4.41)
  EXPECT_NEAR(FinCnr(f, g), -0.2689375, kHand);
}

double Estimate(const ConfigurationEstimates& e, const std::string& name) {
  for (const DerivativeEstimate& d : e.derivatives) {
    if (d.name == name) return d.value;
  }
  ADD_FAILURE() << "no estimate " << name;
  return NAN;
}

TEST(Configuration, AlphaAndSpeedDerivativesAtTheCondition) {
  const Aircraft ac = TestAircraft();
  const FlightCondition fc = ResolveCondition(ac.condition);
  const ConfigurationEstimates e = EstimateDerivatives(ac, fc);
  // CL_ref = Cw0 = 0.5; alpha_ref = (0.5 - 0.2644)/5.432 = 0.04337261;
  // CD_ref = 0.03 + 0.1 * 0.04337261 + 0.05 * 0.25 = 0.04683726
  EXPECT_NEAR(e.CL_ref, 0.5, 1e-12);
  EXPECT_NEAR(e.CD_ref, 0.04683726, kHand);
  // Cxa = 0.5 - (0.1 + 2 * 0.05 * 0.5 * 5.432) = 0.5 - 0.3716 = 0.1284 (4.8)
  EXPECT_NEAR(Estimate(e, "Cxa"), 0.1284, 1e-12);
  // Cza = -5.432 - 0.04683726 = -5.47883726 (4.9)
  EXPECT_NEAR(Estimate(e, "Cza"), -5.47883726, kHand);
  // Constant power (m = -1): CTu = (m - 2) CT0 = -3 * 0.04683726 = -0.14051178.
  // Cxu = M (0.01 - 0.05) + CTu (1 - 0.1) (4.16); Czu = -0.2 M - 0.2 CTu (4.17);
  // Cmu = -0.1 M - 0.05 CTu (4.18, +M0)
  const double M = 50.0 / 340.294;  // ISA sea-level speed of sound 340.294 m/s
  const double CTu = -0.14051178;
  EXPECT_NEAR(Estimate(e, "Cxu"), -0.04 * M + 0.9 * CTu, kHand);
  EXPECT_NEAR(Estimate(e, "Czu"), -0.2 * M - 0.2 * CTu, kHand);
  EXPECT_NEAR(Estimate(e, "Cmu"), -0.1 * M - 0.05 * CTu, kHand);
  // totals: Czq = -4.32 + 1.0, Cmq = -12.96 - 0.15
  EXPECT_NEAR(Estimate(e, "Czq"), -3.32, 1e-12);
  EXPECT_NEAR(Estimate(e, "Cmq"), -13.11, 1e-12);
  // no lateral values in this aircraft file: no Clb, Clp, Clr, Cnb entries
  for (const DerivativeEstimate& d : e.derivatives) EXPECT_FALSE(d.from_file) << d.name;
}

// The neutral point is the cg of zero Cma: bisection of Cma(h) with the cg moved (MoveCg keeps
// l_t_bar) must land on eq. 4.12. Tolerance: 60 halvings of [0, 1] leave ~1e-18, so rounding.
TEST(Configuration, NeutralPointIsWhereCmaVanishes) {
  const Configuration k = TestConfiguration();
  const Geometry g = TestGeometry();
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (PitchStiffness(MoveCg(k, mid, g), g) < 0 ? lo : hi) = mid;
  }
  EXPECT_NEAR(lo, NeutralPoint(k, g), 1e-12);
  EXPECT_NEAR(NeutralPoint(MoveCg(k, 0.1, g), g), NeutralPoint(k, g), 1e-12);
}

// The exact 4x4 model loses static stability where the constant coefficient of its
// characteristic polynomial, det(-A), changes sign: a real root crosses zero there. At
// lambda = 0 the theta column of notes eq. 2.48 (level flight) holds only the gravity term of
// the u row, so det(-A) = Cw0 [(Czu - 2 Cw0) Cma - Cza Cmu] times a positive factor (the -2 Cw0
// is the reference lift of Z_u, Table 3.3). With Cmu = 0 the sign change is at Cma = 0, h_n;
// with Cmu != 0 it moves to Cma* = Cza Cmu / (Czu - 2 Cw0), h* = h_n + Cma*/CLa (CLa, Cza, Czu,
// Cmu do not change with h). Tolerance: one sweep step (0.001), the sweep's resolution.
struct SignChange {
  std::optional<double> h;  // first swept h with det(-A) <= 0
  bool positive_real_root_aft = true;
  bool stable_forward = true;
};
SignChange ConstantCoefficientSignChange(const CgSweep& s) {
  SignChange c;
  for (const CgSweepPoint& p : s.points) {
    const double a0 = p.longitudinal.characteristic_polynomial[4];
    if (!c.h && a0 <= 0) c.h = p.h;
    if (!c.h && p.longitudinal.eigenvalues.real().maxCoeff() >= 0) c.stable_forward = false;
    if (c.h && p.h > *c.h) {
      bool found = false;  // a monic quartic with a0 < 0 has a positive real root
      for (int i = 0; i < 4; ++i) {
        const std::complex<double> l = p.longitudinal.eigenvalues[i];
        found = found || (l.real() > 0 && l.imag() == 0);
      }
      c.positive_real_root_aft = c.positive_real_root_aft && found;
    }
  }
  return c;
}

TEST(Configuration, ExactModelLosesStaticStabilityAtTheNeutralPoint) {
  Aircraft ac = TestAircraft();
  ac.configuration->CmM = 0.0;  // Cmu = M0 CmM + CTu dCm/dCT = 0
  ac.configuration->propulsion.dCm_dCT = 0.0;
  const FlightCondition fc = ResolveCondition(ac.condition);
  const CgSweep s = SweepCg(ac, fc, 0.20, 0.80, 0.001);
  EXPECT_NEAR(s.neutral_point, 0.4741532, kHand);
  const SignChange c = ConstantCoefficientSignChange(s);
  ASSERT_TRUE(c.h.has_value());
  EXPECT_GE(*c.h, s.neutral_point);
  EXPECT_NEAR(*c.h, s.neutral_point, 0.001);
  EXPECT_TRUE(c.stable_forward);  // every root stable forward of h_n
  EXPECT_TRUE(c.positive_real_root_aft);
  ASSERT_TRUE(s.unstable_from.has_value());
  EXPECT_NEAR(*s.unstable_from, s.neutral_point, 0.001);
  // forward of h_n the conventional pair of pairs, named by the modes library
  EXPECT_NE(FindMode(s.points.front().longitudinal, "short_period"), nullptr);
  EXPECT_NE(FindMode(s.points.front().longitudinal, "phugoid"), nullptr);
}

TEST(Configuration, SpeedStabilityMovesTheStaticBoundaryOffTheNeutralPoint) {
  const Aircraft ac = TestAircraft();
  const FlightCondition fc = ResolveCondition(ac.condition);
  const ConfigurationEstimates e = EstimateDerivatives(ac, fc);
  const StabilityDerivatives& d = e.set.nondimensional;
  const double CLa = 5.432;  // hand value of TailVolumesAndNeutralPoint
  const double h_star = e.neutral_point + d.Cza * d.Cmu / (d.Czu - 2.0 * e.set.reference.Cw0) / CLa;
  ASSERT_GT(std::abs(h_star - e.neutral_point), 0.003);  // the test below tells them apart
  const CgSweep s = SweepCg(ac, fc, 0.20, 0.80, 0.001);
  const SignChange c = ConstantCoefficientSignChange(s);
  ASSERT_TRUE(c.h.has_value());
  EXPECT_GE(*c.h, h_star);
  EXPECT_NEAR(*c.h, h_star, 0.001);
  EXPECT_TRUE(c.positive_real_root_aft);
}

TEST(Configuration, SweepRejectsBadRanges) {
  const Aircraft ac = TestAircraft();
  const FlightCondition fc = ResolveCondition(ac.condition);
  EXPECT_THROW(SweepCg(ac, fc, 0.2, 0.1, 0.01), InputError);
  EXPECT_THROW(SweepCg(ac, fc, 0.1, 0.2, 0.0), InputError);
  EXPECT_THROW(SweepCg(ac, fc, -2.0, 0.2, 0.01), InputError);
  Aircraft none = ac;
  none.configuration.reset();
  EXPECT_THROW(EstimateDerivatives(none, fc), InputError);
}

// ---------------------------------------------------------------------------------------------
// The aircraft file

const std::string kFile =
    "name: t\n"                                                                // 1
    "mass: 1529.574\n"                                                         // 2
    "inertia: {Ixx: 3000, Iyy: 5000, Izz: 7000}\n"                             // 3
    "geometry: {S: 20, c: 2, b: 12}\n"                                         // 4
    "propulsion:\n"                                                            // 5
    "  engines:\n"                                                             // 6
    "    - {max_thrust: 5000, position: [0, 0, 0]}\n"                          // 7
    "aerodynamics:\n"                                                          // 8
    "  from_configuration: true\n"                                             // 9
    "  drag: {CD0: 0.03, K: 0.05}\n"                                           // 10
    "  pitch: {Cmde: -1.2}\n"                                                  // 11
    "  lift: {CLde: 0.4}\n"                                                    // 12
    "  roll: {Clb: -0.08, Clp: -0.45, Clr: 0.1, Clda: -0.1}\n"                 // 13
    "  yaw: {Cnb: 0.09, Cndr: -0.07}\n"                                        // 14
    "condition: {altitude: 0, speed: 50, density: 1.2}\n"                      // 15
    "configuration:\n"                                                         // 16
    "  h: 0.30\n"                                                              // 17
    "  wing_body: {a_wb: 5.0, h_nwb: 0.25, Cm_ac: -0.04, alpha0_wb: -0.05}\n"  // 18
    "  horizontal_tail: {S_t: 4, l_t: 6, a_t: 4, i_t: -0.01, eta_t: 0.9, deps_dalpha: 0.4, "
    "eps0: 0.02}\n"                                               // 19
    "  vertical_tail: {S_f: 3, l_f: 6.5, z_f: 1.2, a_f: 3.0}\n";  // 20

TEST(ConfigurationFile, ParsesAndFillsTheAerodynamics) {
  const Aircraft ac = ParseAircraft(kFile, "t.yaml").aircraft;
  ASSERT_TRUE(ac.configuration.has_value());
  EXPECT_DOUBLE_EQ(ac.configuration->h, 0.30);
  EXPECT_DOUBLE_EQ(ac.configuration->horizontal_tail.eta_t, 0.9);
  EXPECT_DOUBLE_EQ(ac.configuration->vertical_tail->dsigma_dbeta, 0.0);
  EXPECT_FALSE(ac.configuration->wing_body.h_0.has_value());
  EXPECT_TRUE(ac.aerodynamics_from_configuration);
  const Aerodynamics& a = *ac.aerodynamics;
  // the estimates where the file is silent (hand values of the tests above, no h_0 here) ...
  EXPECT_NEAR(a.CLa, 5.432, 1e-12);
  EXPECT_NEAR(a.CL0, 0.2644, 1e-12);
  // the file has no propulsive moment (dCm_p_dalpha 0 instead of 0.1): Cma = -0.946 - 0.1,
  // Cm0 = -0.0657 - 0.1 * 0.05
  EXPECT_NEAR(a.Cm0, -0.0707, 1e-12);
  EXPECT_NEAR(a.Cma, -1.046, 1e-12);
  EXPECT_NEAR(a.CLq, 4.32, 1e-12);
  EXPECT_NEAR(a.Cmq, -12.96, 1e-12);
  EXPECT_NEAR(a.CLadot, 1.728, 1e-12);
  EXPECT_NEAR(a.CYb, -0.45, 1e-12);  // no sidewash: -3 * 3/20
  // ... and the file's own terms where it gives them
  EXPECT_DOUBLE_EQ(a.Cmde, -1.2);
  EXPECT_DOUBLE_EQ(a.Clb, -0.08);
  EXPECT_DOUBLE_EQ(a.CD0, 0.03);
}

// A file with only a configuration and a few aerodynamic terms trims (level flight at its
// condition; residual tolerance as the trim tests: the solver converges to ~1e-12).
TEST(ConfigurationFile, EstimatesAsAerodynamicsTrim) {
  const Aircraft ac = ParseAircraft(kFile, "t.yaml").aircraft;
  const TrimResult t = Trim(ac, TrimRequest{});
  EXPECT_LT(t.residual, 1e-9);
  // Cw0 = 0.5: alpha, elevator from the two linear equations CL = 0.5, Cm = 0 with the estimates:
  // [5.432 0.4; -1.046 -1.2] [a; de] = [0.2356; 0.0707] -> det = -6.5184 + 0.4184 = -6.1,
  // a = (0.2356 * -1.2 - 0.4 * 0.0707)/det = 0.0509836,
  // de = (5.432 * 0.0707 + 1.046 * 0.2356)/det = -0.1033574. Tolerance 2e-3 rad: the trim also
  // balances drag with thrust, and the lift of the nonlinear model is not exactly CL along -z
  // (L cos(alpha) + D sin(alpha), thrust component), which the linear pair leaves out.
  EXPECT_NEAR(t.alpha, 0.0509836, 2e-3);
  EXPECT_NEAR(t.elevator, -0.1033574, 2e-3);
}

TEST(ConfigurationFile, ErrorsNameFileLineAndKey) {
  const struct {
    std::string from, to, expected;
  } cases[] = {
      {"  h: 0.30\n", "  h: 0.30\n  hh: 1\n", "t.yaml:18: configuration.hh: unknown key"},
      {"a_wb: 5.0, ", "", "t.yaml:18: configuration.wing_body.a_wb: required key is missing"},
      {"S_t: 4,", "S_t: -4,", "t.yaml:19: configuration.horizontal_tail.S_t: must be > 0 m^2"},
      {"deps_dalpha: 0.4", "deps_dalpha: 1.2",
       "t.yaml:19: configuration.horizontal_tail.deps_dalpha: must be in [0, 1)"},
      {"  h: 0.30\n", "  h: 3\n", "t.yaml:17: configuration.h: must be in (-1, 2)"},
      {"z_f: 1.2, ", "", "t.yaml:20: configuration.vertical_tail.z_f: required key is missing"},
      {"a_f: 3.0}", "a_f: 3.0, a_F: 1}",
       "t.yaml:20: configuration.vertical_tail.a_F: unknown key (did you mean 'a_f'?)"},
      {"from_configuration: true", "from_configuration: yes please",
       "t.yaml:9: aerodynamics.from_configuration: expected true or false"},
  };
  for (const auto& c : cases) {
    try {
      ParseAircraft(testing::Replace(kFile, c.from, c.to), "t.yaml");
      ADD_FAILURE() << "accepted: " << c.expected;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(c.expected), std::string::npos)
          << e.what() << "\nexpected: " << c.expected;
    }
  }
  // from_configuration without a configuration
  const std::string no_config = kFile.substr(0, kFile.find("configuration:\n  h:"));
  EXPECT_THROW(
      {
        try {
          ParseAircraft(no_config, "t.yaml");
        } catch (const InputError& e) {
          EXPECT_NE(std::string(e.what()).find("configuration: required key is missing (needed "
                                               "by aerodynamics.from_configuration: true)"),
                    std::string::npos)
              << e.what();
          throw;
        }
      },
      InputError);
}

TEST(ConfigurationFile, DragNeededWithoutAerodynamics) {
  const std::string text =
      "name: t\nmass: 1000\ninertia: {Ixx: 1000, Iyy: 2000, Izz: 2500}\n"
      "geometry: {S: 10, c: 1.5, b: 10}\n"
      "stability_derivatives:\n  condition: {altitude: 0, speed: 40}\n  CL0: 1.0\n  CD0: 0.03\n"
      "configuration:\n  h: 0.3\n  wing_body: {a_wb: 5, h_nwb: 0.25}\n"
      "  horizontal_tail: {S_t: 2, l_t: 4, a_t: 4}\n";
  try {
    ParseAircraft(text, "t.yaml");
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("t.yaml:9: configuration.drag: required key is missing"),
              std::string::npos)
        << e.what();
  }
}

// ---------------------------------------------------------------------------------------------
// The Cessna 172: geometry of JSBSim's c172p.xml with textbook slopes (data/cessna172.yaml)
// against the file's published derivatives (UIUC / FlightGear, ~ Roskam's Cessna 182). The
// bounds are the differences found, rounded up, so that a change in a formula shows: the
// tail-only q and alphadot terms miss the fuselage and wing (-25% to -30%), Cma is 14% too
// stable with the assumed h_nwb = 0.25, CLa -1.6%, the fin's Cyb -12.5%, Cnr +8%. (Cnp has the
// wrong sign: the fin's term alone, the wing's has no formula in the notes; not bounded.)
TEST(ConfigurationFile, Cessna172EstimatesAgainstItsPublishedDerivatives) {
  const Aircraft ac = LoadAircraft(testing::DataFile("cessna172.yaml")).aircraft;
  const ConfigurationEstimates e = EstimateDerivatives(ac, ResolveCondition(ac.condition));
  const struct {
    const char* name;
    double max_relative;
  } bounds[] = {{"CLa", 0.02},    {"Cma", 0.15},    {"Cmq", 0.27}, {"Czq", 0.28},
                {"Cmadot", 0.28}, {"Czadot", 0.32}, {"Cyb", 0.13}, {"Cnr", 0.09}};
  for (const auto& b : bounds) {
    for (const DerivativeEstimate& d : e.derivatives) {
      if (d.name != b.name) continue;
      ASSERT_TRUE(d.measured.has_value()) << d.name;
      EXPECT_LT(std::abs(d.value / *d.measured - 1.0), b.max_relative)
          << d.name << " estimate " << d.value << " file " << *d.measured;
    }
  }
  EXPECT_NEAR(e.neutral_point, 0.413, 0.001);  // hand: 0.25 + 0.8245/5.062 = 0.4129
}

// ---------------------------------------------------------------------------------------------
// The command

// The number after "key": in a JSON document (the first occurrence), NaN for null.
double JsonNumber(const std::string& json, const std::string& key) {
  const std::size_t at = json.find("\"" + key + "\": ");
  if (at == std::string::npos) return std::nan("");
  return std::strtod(json.c_str() + at + key.size() + 4, nullptr);
}

// derivs --from-configuration --json has the shape of derivs --json, with the dimensional
// derivatives of notes Table 3.3 computed here by hand from its nondimensional ones and the
// Cessna's S = 16.16513 m^2, c = 1.49352 m, b = 10.91184 m, u0 = 60 m/s, rho = 1.05554632208;
// Z_u carries the reference lift -rho S u0 Cw0. Tolerance 1e-9 relative: the JSON's 12 figures.
TEST(DerivsCli, FromConfigurationJsonHasTheDimensionalDerivatives) {
  const testing::CliResult r = testing::RunCli("derivs " + testing::DataFile("cessna172.yaml") +
                                               " --from-configuration --json");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* key : {"\"trim\": null", "\"reference\": {", "\"nondimensional\": {",
                          "\"dimensional\": {", "\"Cxq\": null", "\"Xde\": null"})
    EXPECT_NE(r.out.find(key), std::string::npos) << key << "\n" << r.out;
  const double rho = 1.05554632208, S = 16.16513, c = 1.49352, b = 10.91184, u0 = 60.0;
  const double k = 0.5 * rho * S * u0;
  const double Cw0 = JsonNumber(r.out, "Cw0");
  const struct {
    const char* dimensional;
    const char* nondimensional;
    double factor, offset;
  } rows[] = {{"Xu", "Cxu", k, 0},
              {"Zu", "Czu", k, -rho * S * u0 * Cw0},
              {"Zw", "Cza", k, 0},
              {"Mw", "Cma", k * c, 0},
              {"Mq", "Cmq", 0.25 * rho * S * c * c * u0, 0},
              {"Zwdot", "Czadot", 0.25 * rho * S * c, 0},
              {"Nr", "Cnr", 0.25 * rho * S * b * b * u0, 0}};
  for (const auto& row : rows) {
    const double expected = row.factor * JsonNumber(r.out, row.nondimensional) + row.offset;
    EXPECT_NEAR(JsonNumber(r.out, row.dimensional), expected, 1e-9 * std::abs(expected))
        << row.dimensional;
  }
}

TEST(CgSweepCli, TableJsonAndErrors) {
  const testing::CliResult table =
      testing::RunCli("cg-sweep " + testing::DataFile("cessna172.yaml") + " --cg 0.2:0.5:0.1");
  EXPECT_EQ(table.status, 0) << table.err;
  EXPECT_NE(table.out.find("neutral point  h_n 0.4129"), std::string::npos) << table.out;
  const testing::CliResult json = testing::RunCli(
      "cg-sweep " + testing::DataFile("cessna172.yaml") + " --cg 0.2:0.5:0.1 --json");
  EXPECT_EQ(json.status, 0);
  EXPECT_EQ(json.out.rfind("{\"aircraft\": \"Cessna 172\"", 0), 0u) << json.out;
  EXPECT_NE(json.out.find("\"modes\": [{\"name\": \"short_period\""), std::string::npos)
      << json.out;
  const testing::CliResult bad =
      testing::RunCli("cg-sweep " + testing::DataFile("cessna172.yaml") + " --cg 0.2");
  EXPECT_EQ(bad.status, 1);
  EXPECT_TRUE(bad.out.empty());
  EXPECT_NE(bad.err.find("--cg: expected FIRST:LAST:STEP"), std::string::npos) << bad.err;
  const testing::CliResult none = testing::RunCli("cg-sweep " + testing::DataFile("navion.yaml"));
  EXPECT_EQ(none.status, 1);
  EXPECT_NE(none.err.find("no configuration block"), std::string::npos) << none.err;
}

}  // namespace
}  // namespace flightsim
