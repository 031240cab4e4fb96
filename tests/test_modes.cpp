// Modal analysis against published results: the notes' Boeing 747 lateral example (§5.5,
// eqs. 5.24-5.25, Tables 5.3-5.5), the longitudinal Tables 5.1-5.2 and Etkin's 747 modes, plus
// constructed unconventional cases and the free response against direct integration.
#include <gtest/gtest.h>

#include <cmath>
#include <unsupported/Eigen/MatrixFunctions>

#include "fixtures.hpp"
#include "flightsim/aircraft_file.hpp"
#include "flightsim/handling_qualities.hpp"
#include "flightsim/mode_approximations.hpp"
#include "flightsim/modes.hpp"
#include "linear_fixtures.hpp"

namespace flightsim::testing {
namespace {

const Aircraft& Boeing747Derivatives() { return testing::BundledAircraft("b747-derivatives.yaml"); }

BlockModes Lateral747() {
  const Aircraft& ac = Boeing747Derivatives();
  const ReferenceFlight r = ReferenceOf(ac);
  return LateralModes(LateralFromNotes(*ac.stability_derivatives, r), r);
}

BlockModes Longitudinal747() {
  const Aircraft& ac = Boeing747Derivatives();
  const ReferenceFlight r = ReferenceOf(ac);
  return LongitudinalModes(LongitudinalFromNotes(*ac.stability_derivatives, r), r);
}

const EigenvectorComponent& Get(const Mode& m, const std::string& state) {
  for (const EigenvectorComponent& c : m.eigenvector)
    if (state == c.state) return c;
  throw std::runtime_error("no component " + state);
}

const Mode& Named(const BlockModes& b, const std::string& name) {
  const Mode* m = FindMode(b, name);
  if (!m) throw std::runtime_error("no mode " + name);
  return *m;
}

// Phase difference wrapped to (-180, 180].
double PhaseDiff(double a, double b) {
  double d = std::fmod(a - b + 540.0, 360.0) - 180.0;
  return d;
}

TEST(Modes, FiguresOfOneRoot) {
  // lambda = -0.5 +- 2i: omega_n = sqrt(4.25), zeta = 0.5/omega_n, T = pi, t_half = ln2/0.5,
  // N_half = t_half/T, delta = 0.5 pi (eqs. 5.5-5.8, closed forms; tolerance: rounding).
  const ModeFigures f = Figures({-0.5, 2.0});
  EXPECT_NEAR(f.omega_n, std::sqrt(4.25), 1e-14);
  EXPECT_NEAR(f.zeta, 0.5 / std::sqrt(4.25), 1e-14);
  EXPECT_NEAR(*f.period, kPi, 1e-14);
  EXPECT_NEAR(*f.time_to_half, std::log(2.0) / 0.5, 1e-14);
  EXPECT_FALSE(f.time_to_double);
  EXPECT_NEAR(*f.cycles_to_half, std::log(2.0) / 0.5 / kPi, 1e-14);
  EXPECT_NEAR(*f.log_decrement, 0.5 * kPi, 1e-14);
  // delta ~ +0.693/N2 (eq. 5.8 corrected sign): exactly ln2/N2.
  EXPECT_NEAR(*f.log_decrement, std::log(2.0) / *f.cycles_to_half, 1e-13);
  const ModeFigures g = Figures({0.1, 0.0});  // unstable real root
  EXPECT_FALSE(g.period);
  EXPECT_FALSE(g.time_to_half);
  EXPECT_NEAR(*g.time_to_double, std::log(2.0) / 0.1, 1e-14);
  EXPECT_FALSE(g.cycles_to_double);
  EXPECT_FALSE(g.log_decrement);
  EXPECT_DOUBLE_EQ(g.zeta, -1.0);
}

// Notes §5.5, eqs. (5.24), (5.25): the notes used inertias slightly different from Etkin's
// (Iz ~0.2% larger), so the polynomial agrees within 0.3% and the roots within 1%
// (shared/reference/aircraft-data.md); the tolerances are that size, not tighter.
TEST(Modes, Boeing747LateralExampleOfTheNotes) {
  const BlockModes lat = Lateral747();
  const double expected[5] = {1.0, 8.040425e-2, 1.49776e-2, 1.03288e-3, 9.36733e-7};
  for (int k = 1; k < 5; ++k)
    EXPECT_NEAR(lat.characteristic_polynomial_nondimensional[k], expected[k], 3e-3 * expected[k])
        << "a" << 4 - k;
  // The dimensional polynomial is the same one rescaled: a_k = a_hat_k / tau^k.
  const double tau = Boeing747Derivatives().geometry.b / (2.0 * 235.9);
  EXPECT_NEAR(lat.characteristic_polynomial[4] * std::pow(tau, 4), expected[4], 3e-3 * expected[4]);
  ASSERT_EQ(lat.modes.size(), 3u);
  const std::complex<double> spiral = Named(lat, "spiral").nondimensional.eigenvalue;
  const std::complex<double> roll = Named(lat, "roll").nondimensional.eigenvalue;
  const std::complex<double> dutch = Named(lat, "dutch_roll").nondimensional.eigenvalue;
  EXPECT_NEAR(spiral.real(), -9.19103e-4, 1e-2 * 9.19103e-4);
  EXPECT_EQ(spiral.imag(), 0.0);
  EXPECT_NEAR(roll.real(), -7.11989e-2, 1e-2 * 7.11989e-2);
  EXPECT_NEAR(dutch.real(), -4.1435e-3, 1e-2 * 4.1435e-3);
  EXPECT_NEAR(dutch.imag(), 0.11972, 1e-2 * 0.11972);
  // Spiral approximation (5.29): -a0/a1 = -9.06914e-4 in the notes (their a0, a1).
  EXPECT_NEAR(-expected[4] / expected[3], -9.06914e-4, 1e-9);
}

// Tables 5.3-5.5: which components dominate each mode and their phases. Magnitudes within 3%
// and phases within 2 deg: the notes' slightly different inertias move the roots by up to 1%
// and the eigenvector ratios by about as much again.
TEST(Modes, Boeing747LateralEigenvectorsHaveTheShapeOfTables5_3To5_5) {
  const BlockModes lat = Lateral747();
  struct Row {
    const char* state;
    double magnitude, phase_deg;
  };
  auto check = [](const Mode& m, const std::vector<Row>& rows) {
    for (const Row& row : rows) {
      const EigenvectorComponent& c = Get(m, row.state);
      EXPECT_NEAR(c.magnitude(), row.magnitude, 0.03 * row.magnitude) << m.name << " " << row.state;
      EXPECT_NEAR(PhaseDiff(c.phase_deg(), row.phase_deg), 0.0, 2.0) << m.name << " " << row.state;
    }
  };
  // Table 5.5, Dutch roll: beta and psi nearly equal and opposite, p_hat leads phi by ~92 deg.
  check(Named(lat, "dutch_roll"), {{"phi", 1.0, 0.0},
                                   {"beta", 0.327081, -28.1},
                                   {"psi", 0.306955, 155.7},
                                   {"p_hat", 0.119788, 92.0},
                                   {"r_hat", 0.036770, -112.3},
                                   {"y_E_hat", 0.242012, -164.2}});
  // Table 5.4, roll: a rotation about x, p_hat the main aerodynamic variable.
  check(Named(lat, "roll"), {{"phi", 1.0, 0.0},
                             {"beta", 0.019789, 180.0},
                             {"psi", 0.055953, 180.0},
                             {"p_hat", 0.071200, 180.0},
                             {"r_hat", 0.003984, 0.0},
                             {"y_E_hat", 1.063815, 0.0}});
  // Table 5.3 is normalized with psi = 1 (phi 0.176319 at 180 deg): compare the ratios to phi.
  const double phi = 0.176319;
  check(Named(lat, "spiral"), {{"phi", 1.0, 0.0},
                               {"psi", 1.0 / phi, 180.0},
                               {"beta", 0.001188 / phi, 0.0},
                               {"p_hat", 0.000162 / phi, 180.0},
                               {"r_hat", 0.000919 / phi, 0.0},
                               {"y_E_hat", 1086.72 / phi, 0.0}});
}

// Etkin & Reid §6.2 (747 cruise, Table 6.1 data): short period -0.3719 +- 0.8875i, phugoid
// -0.003289 +- 0.06723i (1/s). Etkin quotes 4 significant figures: 0.2% tolerance.
TEST(Modes, Boeing747LongitudinalModesOfEtkin) {
  const BlockModes lon = Longitudinal747();
  ASSERT_EQ(lon.modes.size(), 2u);
  const std::complex<double> sp = Named(lon, "short_period").dimensional.eigenvalue;
  const std::complex<double> ph = Named(lon, "phugoid").dimensional.eigenvalue;
  EXPECT_NEAR(sp.real(), -0.3719, 2e-3 * 0.3719);
  EXPECT_NEAR(sp.imag(), 0.8875, 2e-3 * 0.8875);
  EXPECT_NEAR(ph.real(), -0.003289, 2e-3 * 0.003289);
  EXPECT_NEAR(ph.imag(), 0.06723, 2e-3 * 0.06723);
  EXPECT_EQ(lon.modes[0].name, "short_period");  // fastest first
}

// Tables 5.1, 5.2: the magnitudes fit the 747 case (2 significant figures printed: 5%); the
// printed phases do not (style.md), but q_hat = lambda_hat theta exactly, so q_hat leads theta by
// arg(lambda_hat) (112.7 and 92.8 deg) -- rounding tolerance.
TEST(Modes, Boeing747LongitudinalEigenvectorsHaveTheShapeOfTables5_1And5_2) {
  const BlockModes lon = Longitudinal747();
  const Mode& sp = Named(lon, "short_period");
  const Mode& ph = Named(lon, "phugoid");
  EXPECT_NEAR(Get(sp, "u_hat").magnitude(), 0.029, 0.05 * 0.029);
  EXPECT_NEAR(Get(sp, "alpha").magnitude(), 1.081, 0.05 * 1.081);
  EXPECT_NEAR(Get(sp, "q_hat").magnitude(), 0.017, 0.05 * 0.017);
  EXPECT_NEAR(Get(ph, "u_hat").magnitude(), 0.623, 0.05 * 0.623);
  EXPECT_NEAR(Get(ph, "alpha").magnitude(), 0.036, 0.05 * 0.036);
  EXPECT_NEAR(Get(ph, "q_hat").magnitude(), 0.0012, 0.05 * 0.0012);
  for (const Mode* m : {&sp, &ph}) {
    EXPECT_EQ(Get(*m, "theta").magnitude(), 1.0);
    EXPECT_EQ(Get(*m, "theta").phase_deg(), 0.0);
    EXPECT_NEAR(Get(*m, "q_hat").phase_deg(), std::arg(m->nondimensional.eigenvalue) / kDegToRad,
                1e-9);
    EXPECT_NEAR(Get(*m, "q_hat").magnitude(), std::abs(m->nondimensional.eigenvalue), 1e-12);
  }
  EXPECT_NEAR(Get(sp, "q_hat").phase_deg(), 112.7, 0.1);
  EXPECT_NEAR(Get(ph, "q_hat").phase_deg(), 92.8, 0.1);
}

TEST(Modes, PolynomialRootsAreTheEigenvalues) {
  for (const BlockModes& b : {Longitudinal747(), Lateral747()}) {
    for (int i = 0; i < 4; ++i) {
      std::complex<double> p = 0, scale = 0;
      for (int k = 0; k < 5; ++k) {
        p = p * b.eigenvalues[i] + b.characteristic_polynomial[k];
        scale +=
            std::abs(b.characteristic_polynomial[k]) * std::pow(std::abs(b.eigenvalues[i]), 4 - k);
      }
      EXPECT_LT(std::abs(p), 1e-12 * std::abs(scale));  // rounding relative to the terms
    }
  }
}

// A CG far aft of the neutral point (Cma = +0.4; Cmu = 0 to leave out the 747's Mach tuck)
// splits the short period into two real roots, one unstable (the pitch divergence); both are
// named by their alpha content, and the phugoid stays a pair.
TEST(Modes, AftCgSplitsTheShortPeriodIntoRealRoots) {
  const Aircraft& ac = Boeing747Derivatives();
  StabilityDerivatives d = *ac.stability_derivatives;
  d.Cma = +0.4;
  d.Cmu = 0.0;
  const ReferenceFlight r = ReferenceOf(ac);
  const BlockModes lon = LongitudinalModes(LongitudinalFromNotes(d, r), r);
  int short_real = 0, unstable = 0;
  for (const Mode& m : lon.modes) {
    if (m.name == "short_period_real") ++short_real;
    if (m.dimensional.eigenvalue.real() > 0) ++unstable;
  }
  EXPECT_EQ(short_real, 2);
  EXPECT_EQ(unstable, 1);
  EXPECT_EQ(FindMode(lon, "short_period"), nullptr);
  ASSERT_NE(FindMode(lon, "phugoid"), nullptr);  // still a pair with speed content
}

// A strong dihedral effect with proverse yaw due to roll rate (Cnp > 0) and weak roll damping
// couples roll and spiral into one oscillation (the "lateral phugoid"); the Dutch roll stays the
// pair with sideslip content.
TEST(Modes, StrongDihedralAndProverseYawGiveARollSpiralOscillation) {
  const Aircraft& ac = Boeing747Derivatives();
  StabilityDerivatives d = *ac.stability_derivatives;
  d.Clb = -0.6;
  d.Cnb = 0.2;
  d.Clp = -0.25;
  d.Cnp = +0.1;
  d.Clr = 0.3;
  d.Cnr = -0.4;
  const ReferenceFlight r = ReferenceOf(ac);
  const BlockModes lat = LateralModes(LateralFromNotes(d, r), r);
  ASSERT_EQ(lat.modes.size(), 2u) << lat.eigenvalues.transpose();
  EXPECT_NE(FindMode(lat, "dutch_roll"), nullptr);
  ASSERT_NE(FindMode(lat, "roll_spiral_oscillation"), nullptr);
  EXPECT_GT(Get(Named(lat, "dutch_roll"), "beta").magnitude(),
            5 * Get(Named(lat, "roll_spiral_oscillation"), "beta").magnitude());
}

TEST(Modes, UnstableSpiralIsStillTheSpiral) {
  const Aircraft& ac = Boeing747Derivatives();
  StabilityDerivatives d = *ac.stability_derivatives;
  d.Clb = -0.02;  // little dihedral effect: a0 < 0, spiral divergence
  const ReferenceFlight r = ReferenceOf(ac);
  const BlockModes lat = LateralModes(LateralFromNotes(d, r), r);
  const Mode& spiral = Named(lat, "spiral");
  EXPECT_GT(spiral.dimensional.eigenvalue.real(), 0.0);
  EXPECT_TRUE(spiral.dimensional.time_to_double);
  EXPECT_NE(FindMode(lat, "roll"), nullptr);
  EXPECT_NE(FindMode(lat, "dutch_roll"), nullptr);
}

// The notes' longitudinal and lateral models of derivatives `d` about `r`.
LinearizedAircraft NotesModel(const StabilityDerivatives& d, const ReferenceFlight& r) {
  LinearizedAircraft lin;
  lin.reference = r;
  lin.longitudinal = LongitudinalFromNotes(d, r);
  lin.lateral = LateralFromNotes(d, r);
  return lin;
}

// Etkin's 747 through them.
LinearizedAircraft Linear747() {
  const Aircraft& ac = Boeing747Derivatives();
  return NotesModel(*ac.stability_derivatives, ReferenceOf(ac));
}

// Modal superposition (5.38-5.42) against the matrix exponential of the same A (a second,
// independent solution of x' = A x). Tolerance 1e-9 relative to the initial state: both are
// exact up to rounding in the eigenvector solve (condition number ~1e3 here).
TEST(Modes, FreeResponseMatchesTheMatrixExponential) {
  const LinearizedAircraft lin = Linear747();
  const AircraftModes modes = Modes(lin);
  Eigen::Vector4d x0_lon(1.0, 235.9 * 2 * kDegToRad, 0.5 * kDegToRad, 0.0);
  Eigen::Matrix<double, 5, 1> x0_lat;
  x0_lat << 235.9 * 2 * kDegToRad, 0.0, 0.0, 5 * kDegToRad, 1 * kDegToRad;
  const FreeResponse resp = ModalFreeResponse(modes, x0_lon, x0_lat, 60.0, 2.0);
  ASSERT_EQ(resp.t.size(), 121u);
  for (size_t i = 0; i < resp.t.size(); i += 10) {
    const Eigen::Matrix4d E_lon = (lin.longitudinal.A * resp.t[i]).exp();
    const Eigen::Matrix<double, 5, 5> E_lat = (lin.lateral.A * resp.t[i]).exp();
    const Eigen::Vector4d lon = E_lon * x0_lon;
    const Eigen::Matrix<double, 5, 1> lat = E_lat * x0_lat;
    EXPECT_LT((resp.longitudinal[i] - lon).norm(), 1e-9 * x0_lon.norm()) << resp.t[i];
    EXPECT_LT((resp.lateral[i] - lat).norm(), 1e-9 * x0_lat.norm()) << resp.t[i];
  }
}

}  // namespace
}  // namespace flightsim::testing

namespace flightsim::testing {
namespace {

AircraftModes Modes747() { return Modes(Linear747()); }

const Verdict& Criterion(const std::vector<Verdict>& v, const std::string& name) {
  for (const Verdict& x : v)
    if (x.criterion == name) return x;
  throw std::runtime_error("no verdict " + name);
}

// MIL-F-8785C Levels of the 747 (class III, category B) worked by hand from Etkin's roots and the
// notes' lateral roots: short period zeta = 0.3719/0.9623 = 0.386 (Level 1: 0.30..2.00); CAP =
// 0.926 / ((4.920 - 0.043)/0.654 = 7.46) = 0.124 (Level 1: 0.085..3.6); phugoid zeta = 0.0489
// (Level 1: >= 0.04); Dutch roll lambda = (-4.14e-3 +- 0.1197i)/0.1264 s: zeta 0.035 (Level 2:
// >= 0.02), zeta omega_n 0.033 rad/s (below Level 2's 0.05: Level 3), omega_n 0.95 (Level 1);
// roll tau = 0.1264/0.0712 = 1.78 s (Level 2: <= 3.0); spiral stable (Level 1).
TEST(HandlingQualities, Boeing747CruiseLevels) {
  const AircraftModes modes = Modes747();
  const Aircraft& ac = Boeing747Derivatives();
  const ReferenceFlight r = ReferenceOf(ac);
  const StabilityDerivatives& d = *ac.stability_derivatives;
  const double n_alpha = (-d.Cza - d.CD0) / r.Cw0;
  const std::vector<Verdict> v = HandlingQualities(modes, {3, 'B'}, n_alpha);
  EXPECT_EQ(Criterion(v, "short_period_damping").level, 1);
  EXPECT_NEAR(Criterion(v, "short_period_damping").value, 0.386, 0.002);
  EXPECT_EQ(Criterion(v, "control_anticipation_parameter").level, 1);
  EXPECT_NEAR(Criterion(v, "control_anticipation_parameter").value, 0.124, 0.002);
  EXPECT_EQ(Criterion(v, "phugoid_damping").level, 1);
  EXPECT_EQ(Criterion(v, "dutch_roll_damping").level, 2);
  EXPECT_EQ(Criterion(v, "dutch_roll_zeta_omega_n").level, 3);
  EXPECT_EQ(Criterion(v, "dutch_roll_omega_n").level, 1);
  EXPECT_EQ(Criterion(v, "roll_time_constant").level, 2);
  EXPECT_NEAR(Criterion(v, "roll_time_constant").value, 1.78, 0.02);
  EXPECT_EQ(Criterion(v, "spiral_time_to_double").level, 1);
  // The verdict names the limits that decided it: Level 1 failed, Level 2 met.
  EXPECT_EQ(Criterion(v, "roll_time_constant").limits,
            "Level 1: tau_R <= 1.4; Level 2: tau_R <= 3");
  EXPECT_EQ(Criterion(v, "roll_time_constant").paragraph, "3.3.1.2");
  // Category A, class III: the roll limits are the same, the Dutch roll needs zeta >= 0.19.
  const std::vector<Verdict> a = HandlingQualities(modes, {3, 'A'}, n_alpha);
  EXPECT_EQ(Criterion(a, "dutch_roll_damping").level, 2);
  EXPECT_EQ(Criterion(a, "control_anticipation_parameter").level, 3);  // 0.124 < 0.16 (Level 2)
}

TEST(HandlingQualities, UnstableModesAreLevel3OrWorse) {
  const Aircraft& ac = Boeing747Derivatives();
  const ReferenceFlight r = ReferenceOf(ac);
  StabilityDerivatives d = *ac.stability_derivatives;
  d.Cma = +0.4;  // pitch divergence: no stable short period
  d.Cmu = 0.0;
  d.Clb = -0.02;  // spiral divergence
  const std::vector<Verdict> v = HandlingQualities(Modes(NotesModel(d, r)), {3, 'B'}, std::nullopt);
  EXPECT_EQ(Criterion(v, "short_period_damping").level, 4);
  const Verdict& spiral = Criterion(v, "spiral_time_to_double");
  EXPECT_GT(spiral.value, 0.0);
  EXPECT_EQ(spiral.level, spiral.value >= 20  ? 1
                          : spiral.value >= 8 ? 2
                          : spiral.value >= 4 ? 3
                                              : 4);
}

// The approximations of the notes against the exact 747 roots. Independent checks: Lanchester's
// phugoid (5.20) is omega_n = sqrt(2) g/u0 exactly when CL0 = Cw0 (0.654 vs 0.65407: 1e-4), and
// the Dutch roll (5.37), roll (5.35), short period (5.14) land within the errors textbooks quote
// for the 747 (short period within 2% of omega_n; roll within 25%, Dutch roll within 10%).
TEST(ModeApproximations, Boeing747AgainstExactRoots) {
  const AircraftModes modes = Modes747();
  const Aircraft& ac = Boeing747Derivatives();
  const ReferenceFlight r = ReferenceOf(ac);
  const StabilityDerivatives& d = *ac.stability_derivatives;
  const NondimensionalMass m = NondimensionalMassOf(r);
  EXPECT_NEAR(PhugoidLanchesterApproximation(d, m).omega_n, std::sqrt(2.0) * kGravity / 235.9,
              2e-4 * std::sqrt(2.0) * kGravity / 235.9);
  const ApproximateMode sp = ShortPeriodApproximation(d, m);
  EXPECT_LT(std::abs(ErrorOf(sp, modes.longitudinal)->omega_n_relative), 0.02);
  EXPECT_LT(std::abs(ErrorOf(sp, modes.longitudinal)->zeta_absolute), 0.02);
  EXPECT_LT(std::abs(ErrorOf(RollApproximation(d, m), modes.lateral)->omega_n_relative), 0.25);
  EXPECT_LT(std::abs(ErrorOf(DutchRollApproximation(d, m), modes.lateral)->omega_n_relative), 0.10);
  // Spiral (5.29): the notes' -a0/a1 = -9.06914e-4 vs their root -9.19103e-4 (1.3%).
  const ApproximateMode spiral = SpiralApproximation(modes.lateral.characteristic_polynomial);
  EXPECT_NEAR(spiral.eigenvalue.real() * m.tau_a, -9.06914e-4, 1e-2 * 9.06914e-4);
}

}  // namespace
}  // namespace flightsim::testing
