// Transfer functions, partial fractions and Bode data against published numbers (Etkin's 747),
// textbook closed forms and independent computations (dense complex LU, determinants, SVD).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/SVD>
#include <cmath>

#include "flightsim/errors.hpp"
#include "flightsim/transfer.hpp"
#include "flightsim/types.hpp"
#include "linear_systems.hpp"

namespace flightsim::testing {
namespace {

using Complex = std::complex<double>;

const Complex kTestPoints[] = {{0.0, 0.05}, {0.1, 1.0}, {-0.2, 0.3}, {1.5, -2.0}, {0.0, 20.0}};

TEST(TransferFunction, Etkin747PolesArePublished) {
  // Etkin & Reid §6.2: short period -0.3719 +- 0.8875i, phugoid -0.003289 +- 0.06723i, printed
  // to 4 significant figures: tolerance half a unit of the last printed digit.
  const TransferFunction tf = ComputeTransferFunction(Etkin747Elevator(3));
  ASSERT_EQ(tf.poles.size(), 4u);
  EXPECT_NEAR(tf.poles[0].real(), -0.3719, 5e-5);
  EXPECT_NEAR(tf.poles[0].imag(), 0.8875, 5e-5);
  EXPECT_NEAR(tf.poles[2].real(), -0.003289, 5e-7);
  EXPECT_NEAR(tf.poles[2].imag(), 0.06723, 5e-6);
  ASSERT_EQ(tf.denominator.size(), 5u);
  EXPECT_EQ(tf.denominator[0], 1.0);
}

TEST(TransferFunction, PolynomialsAgreeWithDirectSolveForEveryOutput) {
  for (int out = 0; out < 4; ++out) {
    const StateSpace ss = Etkin747Elevator(out);
    const TransferFunction tf = ComputeTransferFunction(ss);
    const HessenbergRealization h = MakeHessenbergRealization(ss);
    for (const Complex s : kTestPoints) {
      const Complex direct = DirectG(ss, s);
      const Complex poly =
          EvaluatePolynomial(tf.numerator, s) / EvaluatePolynomial(tf.denominator, s);
      // Rounding only: both paths are backward stable on a matrix of condition ~1e4 at these
      // points; 1e-9 relative leaves a wide margin over 1e4 * eps.
      EXPECT_LT(std::abs(poly - direct), 1e-9 * std::abs(direct)) << out << " " << s;
      EXPECT_LT(std::abs(EvaluateTransferFunction(h, s) - direct), 1e-11 * std::abs(direct))
          << out << " " << s;
    }
  }
}

TEST(TransferFunction, ThetaNumeratorIsCramersRule) {
  // theta / delta_e = det(sI - A with the theta column replaced by B) / det(sI - A): the
  // numerator is the polynomial through these determinants, degree 2 (relative degree 2).
  const StateSpace ss = Etkin747Elevator(3);
  const TransferFunction tf = ComputeTransferFunction(ss);
  ASSERT_EQ(tf.relative_degree, 2);
  ASSERT_EQ(tf.numerator.size(), 3u);
  for (const Complex s : kTestPoints) {
    Eigen::MatrixXcd M = s * Eigen::MatrixXcd::Identity(4, 4) - ss.A.cast<Complex>();
    M.col(3) = ss.B.cast<Complex>();
    const Complex cramer = M.determinant();
    EXPECT_LT(std::abs(EvaluatePolynomial(tf.numerator, s) - cramer),
              1e-10 * std::abs(cramer) + 1e-12);
  }
  EXPECT_NEAR(tf.gain, -1.158, 1e-12);  // C A B = M_delta_e row: the q entry of B
}

TEST(TransferFunction, ZerosMakeTheRosenbrockMatrixSingular) {
  for (int out = 0; out < 4; ++out) {
    const StateSpace ss = Etkin747Elevator(out);
    const TransferFunction tf = ComputeTransferFunction(ss);
    EXPECT_EQ(tf.zeros.size(), 4u - tf.relative_degree);
    for (const Complex z : tf.zeros) {
      Eigen::MatrixXcd P(5, 5);
      P.topLeftCorner(4, 4) = z * Eigen::MatrixXcd::Identity(4, 4) - ss.A.cast<Complex>();
      P.topRightCorner(4, 1) = -ss.B.cast<Complex>();
      P.bottomLeftCorner(1, 4) = ss.C.cast<Complex>();
      P(4, 4) = ss.D;
      const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXcd>(P).singularValues();
      // Singular to rounding: sigma_min / sigma_max at the level of eps times the spread of
      // the matrix' scales (|z| up to 1.4e3 for u): 1e-11.
      EXPECT_LT(sv(4) / sv(0), 1e-11) << out << " zero " << z;
    }
  }
}

TEST(TransferFunction, DcGainIsMinusCAInverseB) {
  const StateSpace ss = Etkin747Elevator(3);
  const TransferFunction tf = ComputeTransferFunction(ss);
  const double expected = -(ss.C * ss.A.partialPivLu().solve(ss.B)).value();
  ASSERT_TRUE(tf.dc_gain);
  EXPECT_NEAR(*tf.dc_gain, expected, 1e-10 * std::abs(expected));
  // q = s theta: a zero at the origin, DC gain 0.
  const TransferFunction q = ComputeTransferFunction(Etkin747Elevator(2));
  ASSERT_TRUE(q.dc_gain);
  EXPECT_EQ(*q.dc_gain, 0.0);
}

TEST(TransferFunction, PoleAtTheOriginHasNoDcGain) {
  // 1 / (s (s + 2)): G(0) is infinite, reported empty; s / (s (s + 2)) cancels to 1/2.
  EXPECT_FALSE(ComputeTransferFunction(Companion({1.0}, {1.0, 2.0, 0.0})).dc_gain);
  const TransferFunction cancelled =
      ComputeTransferFunction(Companion({1.0, 0.0}, {1.0, 2.0, 0.0}));
  ASSERT_TRUE(cancelled.dc_gain);
  EXPECT_NEAR(*cancelled.dc_gain, 0.5, 1e-12);
}

TEST(TransferFunction, DirectFeedthroughAndZeroBlock) {
  StateSpace ss = SecondOrder(2.0, 0.3);
  ss.D = 0.5;  // G = 0.5 + 4/(s^2 + 1.2 s + 4) = 0.5 (s^2 + 1.2 s + 12) / den
  const TransferFunction tf = ComputeTransferFunction(ss);
  EXPECT_EQ(tf.relative_degree, 0);
  ASSERT_EQ(tf.numerator.size(), 3u);
  EXPECT_NEAR(tf.numerator[0], 0.5, 1e-14);
  EXPECT_NEAR(tf.numerator[1], 0.6, 1e-12);
  EXPECT_NEAR(tf.numerator[2], 6.0, 1e-12);
  ss.D = 0.0;
  ss.B.setZero();
  const TransferFunction zero = ComputeTransferFunction(ss);
  EXPECT_EQ(zero.gain, 0.0);
  EXPECT_TRUE(zero.zeros.empty());
  EXPECT_EQ(*zero.dc_gain, 0.0);
}

TEST(PartialFractions, NotesExampleWithARepeatedPole) {
  // Notes eq. (6.12): (s^2 + 1) / ((s - 1)^2 (s^2 + s + 1)) = A/(s - 1) + B/(s - 1)^2 + ...
  // by hand: B = 2/3 (the cover-up rule), A = d/ds[(s^2 + 1)/(s^2 + s + 1)] at 1 = 0. The
  // companion matrix has a defective double eigenvalue, computed split by ~sqrt(eps) = 1.5e-8:
  // tolerance 1e-6.
  const TransferFunction tf =
      ComputeTransferFunction(Companion({1.0, 0.0, 1.0}, {1.0, -1.0, 0.0, -1.0, 1.0}));
  const PartialFractions pf = PartialFractionExpansion(tf);
  int found = 0;
  for (const PartialFractionTerm& t : pf.terms) {
    if (std::abs(t.pole - 1.0) > 1e-6) continue;
    ++found;
    EXPECT_NEAR(std::abs(t.coefficient - (t.power == 2 ? 2.0 / 3.0 : 0.0)), 0.0, 1e-6) << t.power;
  }
  EXPECT_EQ(found, 2);
  EXPECT_EQ(pf.terms.size(), 4u);
}

TEST(PartialFractions, ResiduesRebuildTheTransferFunction) {
  // Notes eqs. (6.8)-(6.11) in reverse: the sum of the terms is G(s) at any s.
  const StateSpace ss = Etkin747Elevator(3);
  const TransferFunction tf = ComputeTransferFunction(ss);
  const PartialFractions pf = PartialFractionExpansion(tf);
  ASSERT_EQ(pf.terms.size(), 4u);
  for (const Complex s : kTestPoints) {
    Complex sum = pf.direct;
    for (const PartialFractionTerm& t : pf.terms)
      sum += t.coefficient / std::pow(s - t.pole, t.power);
    EXPECT_LT(std::abs(sum - DirectG(ss, s)), 1e-9 * std::abs(DirectG(ss, s))) << s;
  }
  // Notes eq. (6.11) for 1/(s (s - l1)(s - l2)), l1 = -1, l2 = -3: A = 1/(l1 l2),
  // B = 1/(l1 (l1 - l2)), C = 1/(l2 (l2 - l1)) (corrected: the notes print l1 - l2 in C, which
  // breaks their own A + B + C = 0).
  const double l1 = -1.0, l2 = -3.0;
  const PartialFractions cf = PartialFractionExpansion(
      ComputeTransferFunction(Companion({1.0}, {1.0, -(l1 + l2), l1 * l2, 0.0})));
  ASSERT_EQ(cf.terms.size(), 3u);
  for (const PartialFractionTerm& t : cf.terms) {
    const double p = t.pole.real();
    const double expected = std::abs(p) < 1e-12       ? 1 / (l1 * l2)
                            : std::abs(p - l1) < 1e-9 ? 1 / (l1 * (l1 - l2))
                                                      : 1 / (l2 * (l2 - l1));
    EXPECT_NEAR(t.coefficient.real(), expected, 1e-12) << p;  // rounding
    EXPECT_EQ(t.power, 1);
  }
}

TEST(Bode, SecondOrderClosedForms) {
  // omega_n^2 / (s^2 + 2 zeta omega_n s + omega_n^2): resonance at omega_n sqrt(1 - 2 zeta^2)
  // with peak 1/(2 zeta sqrt(1 - zeta^2)); |G| = 1 at omega_n sqrt(2 (1 - 2 zeta^2)); the 3 dB
  // bandwidth omega_n sqrt(1 - 2 zeta^2 + sqrt(4 zeta^4 - 4 zeta^2 + 2)). The figures are
  // refined on the exact |G(i w)| to 1e-10 relative in w; tolerance 1e-8.
  const double wn = 2.0, zeta = 0.3;
  const StateSpace ss = SecondOrder(wn, zeta);
  const TransferFunction tf = ComputeTransferFunction(ss);
  const HessenbergRealization h = MakeHessenbergRealization(ss);
  const BodeData bode = Bode(h, tf, LogSpace(1e-2, 1e2, 200));
  const BodeFigures fig = ComputeBodeFigures(h, tf, bode);
  ASSERT_EQ(fig.resonances.size(), 1u);
  EXPECT_NEAR(fig.resonances[0].frequency, wn * std::sqrt(1 - 2 * zeta * zeta), 1e-8);
  EXPECT_NEAR(fig.resonances[0].magnitude_db,
              20 * std::log10(1 / (2 * zeta * std::sqrt(1 - zeta * zeta))), 1e-8);
  ASSERT_EQ(fig.gain_crossovers.size(), 1u);
  EXPECT_NEAR(fig.gain_crossovers[0], wn * std::sqrt(2 * (1 - 2 * zeta * zeta)), 1e-8);
  ASSERT_TRUE(fig.bandwidth);
  const double z2 = zeta * zeta;
  EXPECT_NEAR(*fig.bandwidth, wn * std::sqrt(1 - 2 * z2 + std::sqrt(4 * z2 * z2 - 4 * z2 + 2)),
              1e-8);
  // Phase: -atan2(2 zeta wn w, wn^2 - w^2) in (-180, 0], to rounding.
  for (size_t k = 0; k < bode.frequency.size(); ++k) {
    const double w = bode.frequency[k];
    EXPECT_NEAR(bode.phase_deg[k], -std::atan2(2 * zeta * wn * w, wn * wn - w * w) / kDegToRad,
                1e-9);
  }
}

TEST(Bode, PhaseIsUnwrappedEvenOnACoarseGrid) {
  // zeta = 0.002: the phase falls by ~180 deg within 0.4% of omega_n, between two points of a
  // 12-point grid. Each value must still equal the closed form (to rounding), where a
  // sample-to-sample unwrapping has no way to know the sign of a 170 deg jump. Cascaded twice
  // (4 poles) the phase must reach -360 deg, below the (-180, 180] range of arg.
  const std::vector<double> num{16.0};
  const std::vector<double> den{1.0, 0.016, 8.000064, 0.064, 16.0};  // (s^2 + 0.008 s + 4)^2
  const StateSpace ss = Companion(num, den);
  const TransferFunction tf = ComputeTransferFunction(ss);
  const BodeData bode = Bode(MakeHessenbergRealization(ss), tf, LogSpace(0.1, 30.0, 12));
  for (size_t k = 0; k < bode.frequency.size(); ++k) {
    const double w = bode.frequency[k];
    const double one = -std::atan2(2 * 0.002 * 2 * w, 4 - w * w) / kDegToRad;
    EXPECT_NEAR(bode.phase_deg[k], 2 * one, 1e-6) << w;
  }
  EXPECT_LT(bode.phase_deg.back(), -350.0);
}

TEST(Bode, Etkin747PhaseMatchesAFineUnwrapping) {
  // Independent: a 100 times finer grid of dense-LU values, unwrapped sample to sample (safe
  // there: the largest phase step is a few degrees), shifted to start in (-180, 180].
  const StateSpace ss = Etkin747Elevator(3);
  const TransferFunction tf = ComputeTransferFunction(ss);
  const BodeData bode = Bode(MakeHessenbergRealization(ss), tf, LogSpace(1e-3, 1e2, 200));
  const std::vector<double> fine = LogSpace(1e-3, 1e2, 199 * 100 + 1);
  double phase = std::arg(DirectG(ss, Complex(0, fine[0])));
  for (size_t k = 0; k < fine.size(); ++k) {
    const double p = std::arg(DirectG(ss, Complex(0, fine[k])));
    phase += std::remainder(p - phase, 2 * kPi);
    if (k % 100 == 0) {
      EXPECT_NEAR(bode.phase_deg[k / 100], phase / kDegToRad, 1e-8) << fine[k];
      EXPECT_NEAR(bode.magnitude_db[k / 100],
                  20 * std::log10(std::abs(DirectG(ss, Complex(0, fine[k])))), 1e-9);
    }
  }
}

TEST(Bode, GridIsValidated) {
  EXPECT_THROW(LogSpace(0.0, 1.0, 10), InputError);
  EXPECT_THROW(LogSpace(1.0, 1.0, 10), InputError);
  EXPECT_THROW(LogSpace(1e-3, 1.0, 1), InputError);
  const std::vector<double> w = LogSpace(1e-3, 1e2, 200);
  EXPECT_EQ(w.size(), 200u);
  EXPECT_DOUBLE_EQ(w.front(), 1e-3);
  EXPECT_DOUBLE_EQ(w.back(), 1e2);
}

}  // namespace
}  // namespace flightsim::testing
