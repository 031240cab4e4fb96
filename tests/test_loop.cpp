// The feedback loop (notes ch. 7) against closed forms and independent computations: margins of
// K/(s(s+1)(s+2)), eigenvalues of A - B K C, roots of 1 + FJH, a dense brute-force sweep, the
// Nyquist count of an open-loop-unstable plant, and the gust input against its air-relative form.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "flightsim/errors.hpp"
#include "flightsim/loop.hpp"
#include "flightsim/types.hpp"
#include "linear_systems.hpp"

namespace flightsim::testing {
namespace {

using Complex = std::complex<double>;

// Roots of a polynomial (highest power first) as the eigenvalues of its companion matrix.
std::vector<Complex> Roots(std::vector<double> p) {
  while (!p.empty() && p.front() == 0.0) p.erase(p.begin());
  const int n = static_cast<int>(p.size()) - 1;
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n, n);
  for (int j = 0; j < n; ++j) M(0, j) = -p[j + 1] / p[0];
  for (int i = 1; i < n; ++i) M(i, i - 1) = 1.0;
  return Eig(M);
}

// Every element of `a` has a distinct partner in `b` within tol * max(1, |a|).
LoopDesign Pid(double kp, double ki = 0, double kd = 0) {
  LoopDesign d;
  d.kp = kp, d.ki = ki, d.kd = kd;
  return d;
}

// K / (s (s + 1) (s + 2)) as a plant with a proportional controller of gain K.
LoopAnalysis ThirdOrderLoop(double K) {
  return AnalyzeLoop(LoopPlantOf(Companion({1.0}, {1.0, 3.0, 2.0, 0.0})), Pid(K));
}

TEST(Loop, MarginsOfKOverSSPlus1SPlus2AreTheClosedForms) {
  for (double K : {1.0, 3.0}) {
    const LoopAnalysis a = ThirdOrderLoop(K);
    // Phase -90 - atan w - atan(w/2) = -180 at w = sqrt 2, where |L| = K/6: GM = 20 log10(6/K)
    // (15.563 dB for K = 1). Bisection to 1e-10 relative in w: 1e-8 absolute is rounding.
    ASSERT_EQ(a.margins.phase_crossovers.size(), 1u);
    EXPECT_NEAR(a.margins.gain_margin->frequency, std::sqrt(2.0), 1e-8);
    EXPECT_NEAR(a.margins.gain_margin->gain_margin_db, 20.0 * std::log10(6.0 / K), 1e-8);
    // Gain crossover: K^2 = w^2 (w^2 + 1)(w^2 + 4), a cubic in x = w^2 solved by Newton here.
    double x = 0.5;
    for (int i = 0; i < 100; ++i) x -= (x * (x + 1) * (x + 4) - K * K) / (3 * x * x + 10 * x + 4);
    const double wc = std::sqrt(x);
    const double pm = 180.0 - 90.0 - (std::atan(wc) + std::atan(wc / 2.0)) / kDegToRad;
    ASSERT_EQ(a.margins.gain_crossovers.size(), 1u);
    EXPECT_NEAR(a.margins.phase_margin->frequency, wc, 1e-8);
    EXPECT_NEAR(a.margins.phase_margin->phase_margin_deg, pm, 1e-6);
    EXPECT_TRUE(a.stable);  // K < 6
  }
  // K = 1: the published numbers (e.g. Ogata), 15.56 dB, PM 53.4 deg at 0.446 rad/s.
  const LoopAnalysis a = ThirdOrderLoop(1.0);
  EXPECT_NEAR(a.margins.gain_margin->gain_margin_db, 15.56, 0.005);
  EXPECT_NEAR(a.margins.phase_margin->phase_margin_deg, 53.4, 0.05);
  EXPECT_NEAR(a.margins.phase_margin->frequency, 0.446, 0.0005);
}

TEST(Loop, GainBeyondTheMarginIsUnstable) {
  // K = 12 > 6: GM = -6.02 dB, and the closed loop has two right-half-plane poles; the Nyquist
  // count sees them without the closed-loop poles (P = 0, N = 2).
  const LoopAnalysis a = ThirdOrderLoop(12.0);
  EXPECT_NEAR(a.margins.gain_margin->gain_margin_db, -20.0 * std::log10(2.0), 1e-8);
  EXPECT_FALSE(a.stable);
  EXPECT_EQ(a.nyquist.open_loop_unstable, 0);
  EXPECT_EQ(a.nyquist.encirclements, 2);
  const int rhp =
      static_cast<int>(std::count_if(a.closed_loop_poles.begin(), a.closed_loop_poles.end(),
                                     [](Complex p) { return p.real() > 0; }));
  EXPECT_EQ(rhp, 2);
}

TEST(Loop, OpenLoopUnstablePlantHasAPhaseCrossoverAtDc) {
  // L = K / (s - 1): closed loop s - 1 + K = 0, stable for K > 1. L(0) = -K is real and negative,
  // a phase crossover at w = 0 with GM = 20 log10(1/K) < 0 dB (a gain reduction by 1/K reaches
  // instability); arg L = -(180 - atan w) rises above -180 for w > 0, so it is the only one.
  // |L| = 1 at w = sqrt(K^2 - 1) with PM = atan w. Closed forms: 1e-10 dB is rounding of the
  // DC gain; the gain crossover is bisected to 1e-10 relative (1e-8 absolute, 1e-6 deg).
  for (double K : {2.0, 4.0}) {
    const LoopAnalysis a = AnalyzeLoop(LoopPlantOf(Companion({1.0}, {1.0, -1.0})), Pid(K));
    ASSERT_EQ(a.margins.phase_crossovers.size(), 1u);
    ASSERT_TRUE(a.margins.gain_margin);
    EXPECT_EQ(a.margins.gain_margin->frequency, 0.0);
    EXPECT_NEAR(a.margins.gain_margin->gain_margin_db, 20.0 * std::log10(1.0 / K), 1e-10);
    const double wc = std::sqrt(K * K - 1.0);
    ASSERT_EQ(a.margins.gain_crossovers.size(), 1u);
    EXPECT_NEAR(a.margins.phase_margin->frequency, wc, 1e-8);
    EXPECT_NEAR(a.margins.phase_margin->phase_margin_deg, std::atan(wc) / kDegToRad, 1e-6);
    EXPECT_TRUE(a.stable);
    EXPECT_EQ(a.nyquist.open_loop_unstable, 1);
    EXPECT_EQ(a.nyquist.closed_loop_unstable, 0);
  }
  // The same plant with positive L(0) (K < 0: L(0) = -K > 0, phase 0 at DC) has no crossover at 0.
  const LoopAnalysis b = AnalyzeLoop(LoopPlantOf(Companion({1.0}, {1.0, -1.0})), Pid(-2.0));
  EXPECT_TRUE(b.margins.phase_crossovers.empty());
  EXPECT_FALSE(b.stable);
}

TEST(Loop, ProportionalPolesAreEigenvaluesOfAMinusBKC) {
  // Pitch-attitude feedback on Etkin's 747: u = kp (r - theta), so A_cl = A - B kp C.
  const StateSpace f = Etkin747Elevator(3);
  const double kp = -2.0;
  const LoopAnalysis a = AnalyzeLoop(LoopPlantOf(f), Pid(kp));
  // Two eigenvalue computations of the same 4x4 matrix: rounding, 1e-10 relative.
  ExpectSameRoots(a.closed_loop_poles, Eig(f.A - f.B * kp * f.C), 1e-10);
}

TEST(Loop, ClosedLoopPolesAreTheRootsOfOnePlusFJH) {
  // A full loop (PID with derivative filter, sensor lag, actuator lag) on the 747's pitch: the
  // eigenvalues of the closed-loop A against the roots of den(L) + num(L), the numerator of
  // 1 + F J H. The polynomial roots are ill-conditioned (the phugoid and the integrator are
  // clustered near 0 against a filter pole at -100): 1e-6 relative.
  LoopDesign d = Pid(-3.0, -0.5, -1.0);
  d.sensor_lag = 0.05;
  d.actuator_lag = 0.1;
  const LoopAnalysis a = AnalyzeLoop(LoopPlantOf(Etkin747Elevator(3)), d);
  std::vector<double> p = a.open_loop_tf.denominator;
  const std::vector<double>& num = a.open_loop_tf.numerator;
  for (size_t k = 0; k < num.size(); ++k) p[p.size() - num.size() + k] += num[k];
  ExpectSameRoots(a.closed_loop_poles, Roots(p), 1e-6);
  ASSERT_EQ(a.closed_loop_poles.size(), 4u + 4u);  // plant, actuator, sensor, integral, filter
}

TEST(Loop, OpenLoopIsTheProductOfTheBlocks) {
  // L = J(s) A(s) F(s) H(s) W(s) for negative feedback, each factor written out here.
  LoopDesign d = Pid(-3.0, -0.5, -1.0);
  d.sensor_lag = 0.05, d.sensor_gain = 0.8, d.actuator_lag = 0.1, d.washout = 2.0;
  const StateSpace f = Etkin747Elevator(2);
  const LoopAnalysis a = AnalyzeLoop(LoopPlantOf(f), d);
  for (const Complex s : {Complex(0.0, 0.1), Complex(0.3, 1.0), Complex(0.0, 30.0)}) {
    const Complex J = d.ki / s + d.kp + d.kd * s / (d.derivative_filter * s + 1.0);
    const Complex H = d.sensor_gain / (d.sensor_lag * s + 1.0);
    const Complex W = d.washout * s / (d.washout * s + 1.0);
    const Complex act = 1.0 / (d.actuator_lag * s + 1.0);
    const Complex expected = J * act * DirectG(f, s) * H * W;
    // Rounding of two evaluations: 1e-10 relative.
    EXPECT_LT(std::abs(DirectG(a.open_loop, s) - expected), 1e-10 * std::abs(expected)) << s;
    // Positive feedback flips the sign of L (the closed loop is still 1 + L = 0).
    LoopDesign pos = d;
    pos.sign = +1;
    const StateSpace l_pos = OpenLoop(LoopPlantOf(f), MakeCompensator(pos));
    EXPECT_LT(std::abs(DirectG(l_pos, s) + expected), 1e-10 * std::abs(expected)) << s;
  }
}

TEST(Loop, ReferenceAndNoiseTransferFunctionsAreEq76) {
  // G_yr = F J / (1 + F J H), G_yn = -F J H / (1 + F J H) (eqs. 7.6, 7.9), from the blocks.
  LoopDesign d = Pid(-2.0, -0.3, -0.8);
  d.sensor_lag = 0.05;
  const StateSpace f = Etkin747Elevator(3);
  const LoopAnalysis a = AnalyzeLoop(LoopPlantOf(f), d);
  for (const Complex s : {Complex(0.0, 0.2), Complex(0.5, 2.0)}) {
    const Complex J = d.ki / s + d.kp + d.kd * s / (d.derivative_filter * s + 1.0);
    const Complex H = 1.0 / (d.sensor_lag * s + 1.0);
    const Complex FJ = DirectG(f, s) * J;
    const Complex g_yr = DirectG(ClosedLoopBlock(a.closed_loop, kReferenceInput), s);
    const Complex g_yn = DirectG(ClosedLoopBlock(a.closed_loop, kNoiseInput), s);
    EXPECT_LT(std::abs(g_yr - FJ / (1.0 + FJ * H)), 1e-10 * std::abs(g_yr));
    EXPECT_LT(std::abs(g_yn + FJ * H / (1.0 + FJ * H)), 1e-10 * std::abs(g_yn));
  }
}

TEST(Loop, NyquistCountsTheEncirclementOfAnUnstablePlant) {
  // 1/(s - 1) with K = 2: P = 1, L(i w) = 2/(i w - 1) circles -1 once counter-clockwise
  // (N = -1), Z = 0: stable, closed-loop pole at -1. With K = 0.5 the circle misses -1:
  // N = 0, Z = 1, closed-loop pole at +0.5.
  const LoopPlant p = LoopPlantOf(Companion({1.0}, {1.0, -1.0}));
  const LoopAnalysis a = AnalyzeLoop(p, Pid(2.0));
  EXPECT_EQ(a.nyquist.open_loop_unstable, 1);
  EXPECT_EQ(a.nyquist.encirclements, -1);
  EXPECT_EQ(a.nyquist.closed_loop_unstable, 0);
  EXPECT_TRUE(a.stable);
  EXPECT_NEAR(a.closed_loop_poles[0].real(), -1.0, 1e-12);
  const LoopAnalysis b = AnalyzeLoop(p, Pid(0.5));
  EXPECT_EQ(b.nyquist.encirclements, 0);
  EXPECT_EQ(b.nyquist.closed_loop_unstable, 1);
  EXPECT_FALSE(b.stable);
  EXPECT_NEAR(b.closed_loop_poles[0].real(), 0.5, 1e-12);
  // With an integrator (a pole of L on the imaginary axis) the contour is indented to its right.
  const LoopAnalysis c = AnalyzeLoop(p, Pid(2.0, 0.5));  // s^2 + s + 0.5: stable
  EXPECT_EQ(c.nyquist.closed_loop_unstable, 0);
  EXPECT_TRUE(c.stable);
}

TEST(Loop, MarginsAgreeWithADenseSweep) {
  // Pitch loops of the 747 (with an integrator: a pole at 0, and the phugoid's sharp phase
  // swing): the refined crossovers against linear interpolation of 2e5 log-spaced samples of
  // an independent dense-LU L(i w) over 1e-4..1e3 rad/s. The sweep's interpolation error,
  // (d ln w)^2 ~ (8e-5)^2 relative, and the phase slope bound the tolerances: 1e-5 relative in
  // frequency, 1e-3 dB and 1e-3 deg.
  for (const LoopDesign& d : {Pid(-2.0, -0.3, -0.8), Pid(-0.5), Pid(-6.0, -2.0, -3.0)}) {
    const LoopAnalysis a = AnalyzeLoop(LoopPlantOf(Etkin747Elevator(3)), d);
    const int n = 200000;
    std::vector<PhaseCrossover> pcs;
    std::vector<GainCrossover> gcs;
    Complex prev;
    double w_prev = 0;
    for (int k = 0; k < n; ++k) {
      const double w = std::pow(10.0, -4.0 + 7.0 * k / (n - 1));
      const Complex l = DirectG(a.open_loop, Complex(0.0, w));
      if (k > 0) {
        if ((std::abs(prev) - 1.0) * (std::abs(l) - 1.0) < 0) {
          const double t = (std::abs(prev) - 1.0) / (std::abs(prev) - std::abs(l));
          const Complex lc = prev + t * (l - prev);
          gcs.push_back({w_prev + t * (w - w_prev), std::arg(-lc) / kDegToRad});
        }
        if (prev.imag() * l.imag() < 0 && prev.real() + l.real() < 0) {
          const double t = prev.imag() / (prev.imag() - l.imag());
          const Complex lc = prev + t * (l - prev);
          pcs.push_back({w_prev + t * (w - w_prev), -20.0 * std::log10(std::abs(lc.real()))});
        }
      }
      prev = l, w_prev = w;
    }
    ASSERT_EQ(pcs.size(), a.margins.phase_crossovers.size());
    ASSERT_EQ(gcs.size(), a.margins.gain_crossovers.size());
    for (size_t i = 0; i < pcs.size(); ++i) {
      EXPECT_NEAR(a.margins.phase_crossovers[i].frequency, pcs[i].frequency,
                  1e-5 * pcs[i].frequency);
      EXPECT_NEAR(a.margins.phase_crossovers[i].gain_margin_db, pcs[i].gain_margin_db, 1e-3);
    }
    for (size_t i = 0; i < gcs.size(); ++i) {
      EXPECT_NEAR(a.margins.gain_crossovers[i].frequency, gcs[i].frequency,
                  1e-5 * gcs[i].frequency);
      EXPECT_NEAR(a.margins.gain_crossovers[i].phase_margin_deg, gcs[i].phase_margin_deg, 1e-3);
    }
  }
}

TEST(Loop, GustIsTheAirRelativeDisturbanceOfTheNotes) {
  // With air-relative states x_a a frozen gust w_g enters as x_a' = A x_a - e_w w_g' (the
  // derivative of the wind), y = C x_a: G_yg = -s C (sI - A)^-1 e_w for every output, air-
  // relative (w) or not (theta). The loop's T = -A e_w, D_g = -C e_w must give the same.
  LoopDesign off = Pid(0.0);
  for (int out : {1, 3}) {
    StateSpace f = Etkin747Elevator(out);
    LoopPlant p = LoopPlantOf(f);
    p.gust_B = -f.A.col(1);
    p.gust_D = -f.C(1);
    const LoopAnalysis a = AnalyzeLoop(p, off);
    StateSpace air = f;
    air.B = Eigen::VectorXd::Unit(4, 1);
    for (const Complex s : {Complex(0.0, 0.05), Complex(0.2, 1.0)}) {
      const Complex expected = -s * DirectG(air, s);
      const Complex g = DirectG(ClosedLoopBlock(a.closed_loop, kGustInput), s);
      EXPECT_LT(std::abs(g - expected), 1e-10 * std::abs(expected)) << out << " " << s;
    }
  }
}

TEST(Loop, ReferenceStepOfAPitchHold) {
  // PI pitch hold: the integral makes G_yr(0) = 1, so the step settles on the reference.
  const LoopAnalysis a = AnalyzeLoop(LoopPlantOf(Etkin747Elevator(3)), Pid(-2.0, -0.5, -1.0));
  ASSERT_TRUE(a.stable);
  const ClosedLoopStep step = ReferenceStep(a, 0.1);
  ASSERT_TRUE(step.figures);
  EXPECT_NEAR(step.figures->final_value, 0.1, 1e-9);  // G_yr(0) = 1 to rounding
  EXPECT_NEAR(step.response.y.back(), 0.1, 0.002);    // inside the 2% band at 10 slowest taus
  EXPECT_TRUE(step.figures->rise_time);
}

TEST(Loop, BadDesignsAreInputErrors) {
  LoopDesign d = Pid(1.0, 0.0, 1.0);
  d.derivative_filter = 0;
  EXPECT_THROW(MakeCompensator(d), InputError);
  d = Pid(1.0);
  d.sign = 2;
  EXPECT_THROW(MakeCompensator(d), InputError);
  d = Pid(1.0);
  d.washout = -1;
  EXPECT_THROW(MakeCompensator(d), InputError);
}

}  // namespace
}  // namespace flightsim::testing
