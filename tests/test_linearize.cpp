// Linear models: the numeric linearization against exact Jet Jacobians, the analytic model of a
// stability-derivative file against the course notes' and Etkin's published 747 results, both
// routes against each other, and the derivatives of a build-up aircraft.
#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>

#include "fixtures.hpp"
#include "flightsim/derivatives.hpp"
#include "flightsim/dynamics.hpp"
#include "flightsim/errors.hpp"
#include "flightsim/linear_model.hpp"
#include "flightsim/linearize.hpp"
#include "flightsim/stability_axes.hpp"
#include "flightsim/state_space.hpp"
#include "flightsim/trim.hpp"

namespace flightsim {
namespace {

using testing::BusinessJet;
using testing::DataFile;
using Jet = ceres::Jet<double, kNumStates + kNumControls>;
using Complex = std::complex<double>;

const Aircraft& B747() { return testing::BundledAircraft("b747-cruise.yaml"); }
const Aircraft& B747Derivatives() { return testing::BundledAircraft("b747-derivatives.yaml"); }

// Exact Jacobian [df/dx, df/du] of the model through ceres::Jet.
Eigen::Matrix<double, kNumStates, kNumStates + kNumControls> JetJacobian(const Aircraft& ac,
                                                                         const TrimResult& t) {
  StateVector<Jet> x;
  ControlVector<Jet> u;
  for (int i = 0; i < kNumStates; ++i) x[i] = Jet(t.x[i], i);
  for (int i = 0; i < kNumControls; ++i) u[i] = Jet(t.u[i], kNumStates + i);
  const StateVector<Jet> f = StateDerivative(ac, x, u, t.environment);
  Eigen::Matrix<double, kNumStates, kNumStates + kNumControls> J;
  for (int i = 0; i < kNumStates; ++i) J.row(i) = f[i].v.transpose();
  return J;
}

// Exact Jacobian of the change of frame to stability axes, through Jets.
Eigen::Matrix<double, kNumStates, kNumStates> JetStabilityMap(const TrimResult& t) {
  StateVector<Jet> x;
  for (int i = 0; i < kNumStates; ++i) x[i] = Jet(t.x[i], i);
  const StateVector<Jet> s = StabilityStateFromBody(x, t.alpha);
  Eigen::Matrix<double, kNumStates, kNumStates> T;
  for (int i = 0; i < kNumStates; ++i) T.row(i) = s[i].v.head<kNumStates>().transpose();
  return T;
}

template <int N>
std::vector<Complex> SortedEigenvalues(const Eigen::Matrix<double, N, N>& A) {
  Eigen::EigenSolver<Eigen::Matrix<double, N, N>> solver(A, false);
  std::vector<Complex> e(solver.eigenvalues().data(), solver.eigenvalues().data() + N);
  std::sort(e.begin(), e.end(), [](Complex a, Complex b) {
    return a.real() != b.real() ? a.real() < b.real() : a.imag() < b.imag();
  });
  return e;
}

// Monic characteristic polynomial, highest power first, by Faddeev-LeVerrier (independent of
// the eigen-solver).
template <int N>
std::vector<double> CharacteristicPolynomial(const Eigen::Matrix<double, N, N>& A) {
  std::vector<double> c(N + 1, 0.0);
  c[0] = 1.0;
  Eigen::Matrix<double, N, N> M = Eigen::Matrix<double, N, N>::Zero();
  for (int k = 1; k <= N; ++k) {
    M = A * M + c[k - 1] * Eigen::Matrix<double, N, N>::Identity();
    c[k] = -(A * M).trace() / k;
  }
  return c;
}

// Finds the eigenvalue of `values` nearest `expected` and checks it within `relative` of
// |expected|, component by component relative to |expected|.
void ExpectEigenvalueNear(const std::vector<Complex>& values, Complex expected, double relative,
                          const char* what) {
  const Complex nearest = *std::min_element(
      values.begin(), values.end(),
      [&](Complex a, Complex b) { return std::abs(a - expected) < std::abs(b - expected); });
  EXPECT_NEAR(nearest.real(), expected.real(), relative * std::abs(expected.real())) << what;
  EXPECT_NEAR(nearest.imag(), expected.imag(), relative * std::abs(expected.imag()) + 1e-15)
      << what;
}

// --- Numeric linearization vs Jets ---------------------------------------------------------

// Central differences with steps 1e-5 of each variable's scale (finite_difference.hpp): the
// truncation error is ~h^2/6 |f'''| ~ 2e-11 and the rounding ~eps |f_terms| / h ~ 1e-12 / 1e-5
// of the derivative's scale. Each entry is checked within 1e-8 of (|J_ij| + the largest |J| of
// its column): a hundred times that expected error (observed below 1e-10), far below any
// physical effect.
template <typename M1, typename M2>
void ExpectJacobianNear(const M1& numeric, const M2& exact, double tolerance, const char* what) {
  for (int j = 0; j < exact.cols(); ++j) {
    const double column_scale = exact.col(j).cwiseAbs().maxCoeff();
    for (int i = 0; i < exact.rows(); ++i)
      EXPECT_NEAR(numeric(i, j), exact(i, j), tolerance * (std::abs(exact(i, j)) + column_scale))
          << what << " (" << i << ", " << j << ")";
  }
}

void CheckAgainstJets(const Aircraft& ac, const TrimRequest& request) {
  const TrimResult t = Trim(ac, request);
  const Eigen::Matrix<double, kNumStates, kNumStates + kNumControls> J = JetJacobian(ac, t);
  const LinearizedAircraft body = Linearize(ac, t, Axes::kBody);
  ExpectJacobianNear(*body.A_full, J.leftCols<kNumStates>(), 1e-8, "A body");
  ExpectJacobianNear(*body.B_full, J.rightCols<kNumControls>(), 1e-8, "B body");
  const Eigen::Matrix<double, kNumStates, kNumStates> T = JetStabilityMap(t);
  const Eigen::Matrix<double, kNumStates, kNumStates> A_s =
      T * J.leftCols<kNumStates>() * T.inverse();
  const Eigen::Matrix<double, kNumStates, kNumControls> B_s = T * J.rightCols<kNumControls>();
  const LinearizedAircraft stab = Linearize(ac, t, Axes::kStability);
  ExpectJacobianNear(*stab.A_full, A_s, 1e-8, "A stability");
  ExpectJacobianNear(*stab.B_full, B_s, 1e-8, "B stability");
}

TEST(Linearize, NumericEqualsJetJacobianStraight) { CheckAgainstJets(BusinessJet(), {}); }

TEST(Linearize, NumericEqualsJetJacobianTurn) {
  TrimRequest r;
  r.bank = 30 * kDegToRad;
  CheckAgainstJets(BusinessJet(), r);
}

// A slow descent, so that the stability and body frames differ: theta0 = gamma != 0 and
// alpha about 0.05 rad.
TrimResult SlowDescent(const Aircraft& ac) {
  TrimRequest r;
  r.condition = ac.condition;
  r.condition->gamma = -0.05;
  r.condition->speed = 45.0;
  return Trim(ac, r);
}

// Stability and body axes are the same motion in two frames: the same eigenvalues (to the
// eigen-solver's rounding on a 12x12 with entries spanning 1e-6..1e2: 1e-9 absolute).
TEST(Linearize, StabilityAndBodyAxesHaveTheSameEigenvalues) {
  const Aircraft ac = LoadAircraft(DataFile("cessna172.yaml")).aircraft;
  const TrimResult t = SlowDescent(ac);
  const std::vector<Complex> b = SortedEigenvalues<4>(Linearize(ac, t, Axes::kBody).longitudinal.A);
  const std::vector<Complex> s =
      SortedEigenvalues<4>(Linearize(ac, t, Axes::kStability).longitudinal.A);
  ASSERT_GT(t.alpha, 0.03);  // the frames really differ
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(std::abs(b[i] - s[i]), 0.0, 1e-9);
}

// The stability reference: theta0 of the stability x axis is gamma, the inertia is rotated.
TEST(Linearize, StabilityReferenceFlight) {
  const Aircraft ac = LoadAircraft(DataFile("cessna172.yaml")).aircraft;
  const TrimResult t = SlowDescent(ac);
  const ReferenceFlight ref = Linearize(ac, t).reference;
  EXPECT_NEAR(ref.theta0, -0.05, 1e-9);
  EXPECT_EQ(ref.alpha0, 0.0);
  const double a = t.alpha;
  // By hand for Ixz = 0: the body x axis is alpha above x_S, so a mass on x_B at distance s sits
  // at (s cos a, 0, -s sin a) in stability axes: Ixx_S = Ixx cos^2 a + Izz sin^2 a and
  // Ixz_S = int x z dm = (Ixx - Izz) sin(2a) / 2.
  EXPECT_NEAR(ref.inertia.Ixx,
              ac.inertia.Ixx * std::pow(std::cos(a), 2) + ac.inertia.Izz * std::pow(std::sin(a), 2),
              1e-9);
  EXPECT_NEAR(ref.inertia.Ixz, 0.5 * (ac.inertia.Ixx - ac.inertia.Izz) * std::sin(2 * a), 1e-9);
}

// --- The analytic model against published 747 results -------------------------------------

// The notes' eq. (5.21) built directly from the nondimensional derivatives (independent of
// Tables 3.3, 3.4 and of the dimensional system): E D x = F x, x = [beta, p_hat, r_hat, phi].
Eigen::Matrix4d NotesLateralNondimensional(const Aircraft& ac) {
  const StabilityDerivatives& d = *ac.stability_derivatives;
  const double rho = *d.density, S = ac.geometry.S, b = ac.geometry.b;
  const double mu = 2 * ac.mass / (rho * S * b);
  const double scale = rho * S * std::pow(b / 2, 3);
  const double Ix = ac.inertia.Ixx / scale, Iz = ac.inertia.Izz / scale,
               Ixz = ac.inertia.Ixz / scale;
  // The gravity term: Cw0 cos(theta0) (= CL0 in level flight; the notes write CL0).
  const double cw0 = ac.mass * kGravity / (0.5 * rho * d.speed * d.speed * S);
  Eigen::Matrix4d E, F;
  E << 2 * mu, 0, 0, 0, 0, Ix, -Ixz, 0, 0, -Ixz, Iz, 0, 0, 0, 0, 1;
  F << d.Cyb, d.Cyp, -(2 * mu - d.Cyr), cw0 * std::cos(d.theta0),  //
      d.Clb, d.Clp, d.Clr, 0,                                      //
      d.Cnb, d.Cnp, d.Cnr, 0,                                      //
      0, 1, std::tan(d.theta0), 0;
  return E.inverse() * F;
}

Eigen::Matrix4d LateralWithoutPsi(const LateralModel& m) { return m.A.topLeftCorner<4, 4>(); }

TEST(AnalyticModel, NondimensionalLateralIsNotesEquation521) {
  const NondimensionalModel nd = NondimensionalSystem(AnalyticModel(B747Derivatives()));
  const Eigen::Matrix4d notes = NotesLateralNondimensional(B747Derivatives());
  const Eigen::Matrix4d mine = LateralWithoutPsi(nd.lateral);
  // Two routes through the same numbers: rounding only.
  EXPECT_LT((mine - notes).cwiseAbs().maxCoeff(), 1e-12 * notes.cwiseAbs().maxCoeff());
  EXPECT_NEAR(nd.time_lateral, 59.64 / (2 * 235.9), 1e-15);
}

// Notes §5.5, eqs. (5.24), (5.25), from Etkin's data: coefficients within 0.3% and roots within
// 1% (shared/reference/aircraft-data.md: the notes' inertias differ from Etkin's by ~0.2%, and
// their Dutch-roll imaginary part disagrees with their own polynomial by 0.1%).
TEST(AnalyticModel, Boeing747LateralPolynomialAndRootsOfTheNotes) {
  const NondimensionalModel nd = NondimensionalSystem(AnalyticModel(B747Derivatives()));
  const Eigen::Matrix4d A = LateralWithoutPsi(nd.lateral);
  const std::vector<double> c = CharacteristicPolynomial<4>(A);
  const double expected[5] = {1.0, 8.040425e-2, 1.49776e-2, 1.03288e-3, 9.36733e-7};
  for (int i = 1; i <= 4; ++i) EXPECT_NEAR(c[i], expected[i], 3e-3 * expected[i]) << "a" << 4 - i;
  const std::vector<Complex> roots = SortedEigenvalues<4>(A);
  ExpectEigenvalueNear(roots, {-9.19103e-4, 0}, 0.01, "spiral");
  ExpectEigenvalueNear(roots, {-7.11989e-2, 0}, 0.01, "roll");
  ExpectEigenvalueNear(roots, {-4.1435e-3, 0.11972}, 0.01, "dutch roll");
  // psi adds the zero root of heading.
  const std::vector<Complex> with_psi = SortedEigenvalues<5>(nd.lateral.A);
  const Complex heading =
      *std::min_element(with_psi.begin(), with_psi.end(),
                        [](Complex a, Complex b) { return std::abs(a) < std::abs(b); });
  EXPECT_LT(std::abs(heading), 1e-12);  // rounding
}

// Etkin & Reid (3rd ed., §6.2), 747 at 40000 ft: short period -0.3719 +- 0.8875i, phugoid
// -0.003289 +- 0.06723i (1/s), within 1% of each part. The phugoid's damping is a small
// difference of terms; 1% of it is what the four-figure published derivatives support.
void ExpectEtkinLongitudinalRoots(const Eigen::Matrix4d& A) {
  const std::vector<Complex> roots = SortedEigenvalues<4>(A);
  ExpectEigenvalueNear(roots, {-0.3719, 0.8875}, 0.01, "short period");
  ExpectEigenvalueNear(roots, {-0.003289, 0.06723}, 0.01, "phugoid");
}

TEST(AnalyticModel, Boeing747LongitudinalRootsOfEtkin) {
  ExpectEtkinLongitudinalRoots(AnalyticModel(B747Derivatives()).longitudinal.A);
}

// Etkin's A matrix (ft, s units, Table 6.3 form): each entry within 0.5% (the published matrix is
// given to four figures); the units converted here by hand (1 ft = 0.3048 m).
TEST(AnalyticModel, Boeing747LongitudinalMatrixOfEtkin) {
  const double ft = 0.3048;
  Eigen::Matrix4d etkin;
  etkin << -0.006868, 0.01395, 0, -32.2 * ft,      //
      -0.09055, -0.3151, 773.98 * ft, 0,           //
      0.0001187 / ft, -0.001026 / ft, -0.4285, 0,  //
      0, 0, 1, 0;
  const Eigen::Matrix4d A = AnalyticModel(B747Derivatives()).longitudinal.A;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      EXPECT_NEAR(A(i, j), etkin(i, j), 5e-3 * std::abs(etkin(i, j))) << i << "," << j;
}

TEST(Linearize, Boeing747BuildUpLongitudinalRootsOfEtkin) {
  ExpectEtkinLongitudinalRoots(Linearize(B747(), Trim(B747(), {})).longitudinal.A);
}

// The build-up file is the derivative file converted (data/b747-cruise.yaml comments): its
// numeric stability-axes blocks equal the analytic ones within 1e-3 of each entry (plus 1e-9 of
// the column's scale for entries that are zero in one of them). The sources of difference: the
// file's CL0 = 0.654 against Cw0 = 0.65407 that the trim enforces (1e-4 relative, e.g. in
// Cxa = CL - CDa), and conversions rounded to 4-6 figures. The throttle column is not compared:
// Etkin gives no thrust derivative (Cxdp = 0), the build-up file has engines.
template <typename M1, typename M2>
void ExpectBlocksNear(const M1& numeric, const M2& analytic, const char* what) {
  for (int j = 0; j < analytic.cols(); ++j) {
    const double column_scale = analytic.col(j).cwiseAbs().maxCoeff();
    for (int i = 0; i < analytic.rows(); ++i)
      EXPECT_NEAR(numeric(i, j), analytic(i, j),
                  1e-3 * std::abs(analytic(i, j)) + 1e-9 * column_scale)
          << what << " (" << i << ", " << j << ")";
  }
}

TEST(Linearize, Boeing747BuildUpEqualsAnalyticModel) {
  const LinearizedAircraft numeric = Linearize(B747(), Trim(B747(), {}));
  const LinearizedAircraft analytic = AnalyticModel(B747Derivatives());
  ExpectBlocksNear(numeric.longitudinal.A, analytic.longitudinal.A, "A lon");
  ExpectBlocksNear(numeric.longitudinal.B.col(0), analytic.longitudinal.B.col(0), "B lon elevator");
  ExpectBlocksNear(numeric.lateral.A, analytic.lateral.A, "A lat");
  ExpectBlocksNear(numeric.lateral.B, analytic.lateral.B, "B lat");
}

TEST(AnalyticModel, RejectsDeflectionRateDerivatives) {
  Aircraft ac = B747Derivatives();
  ac.stability_derivatives->Cmdedot = -1.0;
  try {
    AnalyticModel(ac);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("stability_derivatives.control.Cmdedot"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(AnalyticModel(BusinessJet()), InputError);  // no stability_derivatives
}

// --- Derivatives of a build-up aircraft ----------------------------------------------------

// Etkin's derivatives come back from the build-up 747 at its trim within 0.2% (+1e-6 absolute
// for the tiny Cxde): the build-up coefficients were converted from them, and the trim's
// CL = Cw0 = 0.65407 against the published CL0 = 0.654 moves Cxa, Czu by ~1e-4. Cxdp is the
// engines' (Etkin gives none) and is checked against the file's thrust by hand instead.
TEST(Derivatives, Boeing747BuildUpReproducesEtkin) {
  const TrimResult trim = Trim(B747(), {});
  const StabilityDerivativeSet computed = ComputeStabilityDerivatives(B747(), trim);
  const StabilityDerivativeSet etkin = FileStabilityDerivatives(B747Derivatives());
  const std::vector<DerivativeRow> rows = DerivativeRows(computed),
                                   published = DerivativeRows(etkin);
  ASSERT_EQ(rows.size(), published.size());
  for (size_t i = 0; i < rows.size(); ++i) {
    if (rows[i].nondimensional == "Cxdp") continue;
    EXPECT_NEAR(rows[i].nondimensional_value, published[i].nondimensional_value,
                2e-3 * std::abs(published[i].nondimensional_value) + 1e-6)
        << rows[i].nondimensional;
  }
  // Cxdp: four engines of 200 kN at (rho/rho0)^0.75, over qbar S.
  const double thrust = 4 * 200e3 * std::pow(0.3045 / 1.225, 0.75);
  EXPECT_NEAR(computed.nondimensional.Cxdp, thrust / (0.5 * 0.3045 * 235.9 * 235.9 * 511.0), 1e-6);
  EXPECT_NEAR(computed.nondimensional.CL0, 0.65407, 1e-5);
  // CD at the trim by hand: CD0 + CDa alpha + CDde de + CDM (M - M_ref), K = 0.
  EXPECT_NEAR(computed.nondimensional.CD0,
              0.043 + 0.4347 * trim.alpha + 3.818e-6 * trim.elevator +
                  0.0275181 * (trim.condition.mach - 0.799473),
              1e-12);
}

// Tables 3.3, 3.4 by hand for two entries of Etkin's set.
TEST(Derivatives, DimensionalByTheTables) {
  const StabilityDerivativeSet set = FileStabilityDerivatives(B747Derivatives());
  const double rho = 0.3045, S = 511.0, c = 8.324, b = 59.64, u0 = 235.9;
  const double cw0 = 288759.16 * kGravity / (0.5 * rho * u0 * u0 * S);
  EXPECT_NEAR(set.dimensional.Zu, -rho * S * u0 * cw0 + 0.5 * rho * S * u0 * -0.1060, 1e-9 * 1e5);
  EXPECT_NEAR(set.dimensional.Mwdot, 0.25 * rho * S * c * c * -6.314, 1e-9 * 1e5);
  EXPECT_NEAR(set.dimensional.Lp, 0.25 * rho * S * b * b * u0 * -0.3295, 1e-9 * 1e8);
  EXPECT_NEAR(set.dimensional.Ndr, 0.5 * rho * u0 * u0 * S * b * -0.1257, 1e-9 * 1e8);
}

// Both routes meet: the build-up aircraft linearized numerically, and the same aircraft rebuilt
// from its computed derivatives through AnalyticModel, have the same eigenvalues. Differences
// are the central differences' (~1e-10 relative, twice over): 1e-7 of |lambda| + 1e-9.
void ExpectRoundTrip(const Aircraft& ac, const TrimRequest& request) {
  const TrimResult t = Trim(ac, request);
  const StabilityDerivativeSet set = ComputeStabilityDerivatives(ac, t);
  Aircraft rebuilt = ac;
  rebuilt.aerodynamics.reset();
  rebuilt.stability_derivatives = set.nondimensional;
  rebuilt.inertia = set.reference.inertia;  // the file's inertia is in stability axes
  const LinearizedAircraft numeric = Linearize(ac, t);
  const LinearizedAircraft analytic = AnalyticModel(rebuilt);
  const std::vector<Complex> lon_n = SortedEigenvalues<4>(numeric.longitudinal.A),
                             lon_a = SortedEigenvalues<4>(analytic.longitudinal.A);
  const std::vector<Complex> lat_n = SortedEigenvalues<5>(numeric.lateral.A),
                             lat_a = SortedEigenvalues<5>(analytic.lateral.A);
  for (int i = 0; i < 4; ++i)
    EXPECT_NEAR(std::abs(lon_n[i] - lon_a[i]), 0.0, 1e-7 * std::abs(lon_a[i]) + 1e-9) << i;
  for (int i = 0; i < 5; ++i)
    EXPECT_NEAR(std::abs(lat_n[i] - lat_a[i]), 0.0, 1e-7 * std::abs(lat_a[i]) + 1e-9) << i;
  // And the matrices themselves, entry by entry.
  ExpectJacobianNear(numeric.longitudinal.A, analytic.longitudinal.A, 1e-7, "A lon");
  ExpectJacobianNear(numeric.longitudinal.B, analytic.longitudinal.B, 1e-7, "B lon");
  ExpectJacobianNear(numeric.lateral.A, analytic.lateral.A, 1e-7, "A lat");
  ExpectJacobianNear(numeric.lateral.B, analytic.lateral.B, 1e-7, "B lat");
}

TEST(Derivatives, RoundTripCessnaSlowDescent) {
  const Aircraft ac = LoadAircraft(DataFile("cessna172.yaml")).aircraft;
  TrimRequest r;
  r.condition = ac.condition;
  r.condition->speed = 45.0;   // alpha 0.05 rad: stability and body axes differ
  r.condition->gamma = -0.05;  // theta0 != 0
  ExpectRoundTrip(ac, r);
}

TEST(Derivatives, RoundTripNavionFast) {
  const Aircraft ac = LoadAircraft(DataFile("navion.yaml")).aircraft;
  TrimRequest r;
  r.condition = ac.condition;
  r.condition->speed = 65.0;
  ExpectRoundTrip(ac, r);
}

TEST(Derivatives, RoundTripBusinessJetEveryTerm) { ExpectRoundTrip(BusinessJet(), {}); }

// The decoupling check: symmetric wings-level flight (straight, climb, pull-up) has no cross
// terms between the blocks but the central differences' noise; a bank, a turn or a sideslip of
// one degree has cross terms g cos(theta) dphi, p0, r0 of order 1e-2 of the blocks.
TEST(Decoupling, SymmetricFlightDecoupledBankTurnSideslipCoupled) {
  for (const char* file : {"b747-cruise.yaml", "navion.yaml", "cessna172.yaml"}) {
    const Aircraft ac = LoadAircraft(DataFile(file)).aircraft;
    for (Axes axes : {Axes::kStability, Axes::kBody}) {
      TrimRequest straight, climb, pull_up, bank, turn, slip;
      climb.condition = ac.condition;
      climb.condition->gamma = 0.5 * kDegToRad;
      pull_up.load_factor = 1.2;
      bank.bank = 1.0 * kDegToRad;
      turn.turn_rate = 1.0 * kDegToRad;
      slip.sideslip = 1.0 * kDegToRad;
      // Symmetric: exact zeros in the Jacobian; the differences leave < 1e-9 (steps 1e-5,
      // rounding 1e-16 / 1e-5 relative), far under the tolerance 1e-6.
      for (const TrimRequest& r : {straight, climb, pull_up}) {
        const LinearizedAircraft m = Linearize(ac, Trim(ac, r), axes);
        EXPECT_LT(LongitudinalLateralCoupling(m), 1e-9) << file;
        EXPECT_NO_THROW(RequireDecoupledBlocks(m));
      }
      for (const TrimRequest& r : {bank, turn, slip}) {
        const LinearizedAircraft m = Linearize(ac, Trim(ac, r), axes);
        EXPECT_GT(LongitudinalLateralCoupling(m), 1e-3) << file;
        EXPECT_THROW(RequireDecoupledBlocks(m), CoupledFlightError);
        EXPECT_THROW(MakeStateSpace(m, "aileron", "u"), CoupledFlightError);  // tf, freq, loop
      }
    }
  }
  // The analytic model (straight flight by construction) has no A_full: decoupled.
  EXPECT_EQ(LongitudinalLateralCoupling(AnalyticModel(B747Derivatives())), 0.0);
}

}  // namespace
}  // namespace flightsim
