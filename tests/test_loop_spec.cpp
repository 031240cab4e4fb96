// The general loop of a spec (notes Fig. 7.2, eqs. 7.1-7.6) against independent computations:
// one channel against the SISO loop of loop.hpp, closed-loop poles against eig(A - B J H D)
// built here, det(I + F H) against the ratio of the characteristic polynomials, the
// generalized Nyquist count against the poles, a loop's margins at its own point against a
// SISO loop with the other loop folded into the plant, and the spec file's one-line errors.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "fixtures.hpp"
#include "flightsim/aircraft_file.hpp"
#include "flightsim/analysis.hpp"
#include "flightsim/errors.hpp"
#include "flightsim/loop_spec.hpp"
#include "linear_systems.hpp"
#include "loop_fixtures.hpp"

namespace flightsim::testing {
namespace {

using Complex = std::complex<double>;

std::vector<Complex> Eig(const Eigen::MatrixXd& M) {
  Eigen::EigenSolver<Eigen::MatrixXd> es(M, false);
  return {es.eigenvalues().data(), es.eigenvalues().data() + es.eigenvalues().size()};
}

std::vector<Complex> Poles(const SpecAnalysis& a) {
  std::vector<Complex> p;
  for (const NamedPole& n : a.poles) p.push_back(n.pole);
  return p;
}

// Every element of `a` has a distinct partner in `b` within tol * max(1, |a|).
// Headline margins equal to `tol` relative (frequency and value).
void ExpectSameMargins(const StabilityMargins& a, const StabilityMargins& b, double tol) {
  ASSERT_EQ(a.gain_margin.has_value(), b.gain_margin.has_value());
  ASSERT_EQ(a.phase_margin.has_value(), b.phase_margin.has_value());
  auto near = [&](double x, double y) { EXPECT_NEAR(x, y, tol * std::max(1.0, std::abs(y))); };
  if (a.gain_margin) {
    near(a.gain_margin->frequency, b.gain_margin->frequency);
    near(a.gain_margin->gain_margin_db, b.gain_margin->gain_margin_db);
  }
  if (a.phase_margin) {
    near(a.phase_margin->frequency, b.phase_margin->frequency);
    near(a.phase_margin->phase_margin_deg, b.phase_margin->phase_margin_deg);
  }
}

SpecElement Element(const std::string& control, const std::string& feedback, double kp,
                    double ki = 0, double kd = 0) {
  SpecElement e;
  e.control = control, e.feedback = feedback, e.kp = kp, e.ki = ki, e.kd = kd;
  return e;
}

// Pitch-rate damper (q, proportional) inside pitch-attitude hold (theta, PI) on the elevator.
LoopSpec PitchSpec(double kq, double kth, double ki_th) {
  LoopSpec s;
  s.controls = {"elevator"};
  s.outputs = {"q", "theta"};
  s.feedback = {{"q", {{"q", 1.0}}, 0.0}, {"theta", {{"theta", 1.0}}, 0.0}};
  s.controller = {Element("elevator", "q", kq), Element("elevator", "theta", kth, ki_th)};
  s.step = {0.0, 0.0};
  return s;
}

// Yaw damper (r -> rudder) with roll-attitude hold (phi -> aileron), both proportional.
LoopSpec LateralSpec(double kr, double kphi) {
  LoopSpec s;
  s.controls = {"aileron", "rudder"};
  s.outputs = {"phi", "r"};
  s.feedback = {{"phi", {{"phi", 1.0}}, 0.0}, {"r", {{"r", 1.0}}, 0.0}};
  s.controller = {Element("aileron", "phi", kphi), Element("rudder", "r", kr)};
  s.step = {0.0, 0.0};
  return s;
}

// Rounding of a 6-to-8-state eigenproblem and of the margins' bisection (1e-10 relative in
// w): the two paths realize the same loop in different state orders, 1e-9 holds both.
constexpr double kSameLoop = 1e-9;

TEST(LoopSpec, OneChannelEqualsTheSisoLoop) {
  LoopSpec s;
  s.controls = {"elevator"};
  s.outputs = {"theta"};
  s.feedback = {{"theta", {{"theta", 1.0}}, 0.05}};
  s.controller = {Element("elevator", "theta", -2.0, -0.5, -0.3)};
  s.step = {0.0};
  const SpecAnalysis spec = AnalyzeLoopSpec(B747CruiseBodyModel(), s);
  LoopDesign d;
  d.kp = -2.0, d.ki = -0.5, d.kd = -0.3, d.sensor_lag = 0.05;
  const LoopAnalysis siso =
      AnalyzeLoop(MakeLoopPlant(B747CruiseBodyModel(), "elevator", {{"theta", 1.0}}), d);
  ExpectSameRoots(Poles(spec), siso.closed_loop_poles, kSameLoop);
  EXPECT_EQ(spec.stable, siso.stable);
  ASSERT_EQ(spec.loops.size(), 2u);  // at z theta and at c elevator: the same SISO loop
  for (const SpecLoopMargins& l : spec.loops) ExpectSameMargins(l.margins, siso.margins, kSameLoop);
  ASSERT_TRUE(siso.margins.gain_margin);  // the comparison compared something
}

TEST(LoopSpec, OneChannelYawDamperWithWashoutEqualsTheSisoLoop) {
  LoopSpec s;
  s.controls = {"rudder"};
  s.outputs = {"r"};
  s.feedback = {{"r", {{"r", 1.0}}, 0.1, 2.0}};
  s.controller = {Element("rudder", "r", 1.5)};
  s.step = {0.0};
  const SpecAnalysis spec = AnalyzeLoopSpec(B747CruiseBodyModel(), s);
  LoopDesign d;
  d.kp = 1.5, d.sensor_lag = 0.1, d.washout = 2.0;
  const LoopAnalysis siso =
      AnalyzeLoop(MakeLoopPlant(B747CruiseBodyModel(), "rudder", {{"r", 1.0}}), d);
  ExpectSameRoots(Poles(spec), siso.closed_loop_poles, kSameLoop);
  for (const SpecLoopMargins& l : spec.loops) ExpectSameMargins(l.margins, siso.margins, kSameLoop);
}

TEST(LoopSpec, ClosedLoopPolesAreTheEigenvaluesOfABJHD) {
  // Proportional elements, no lags, state outputs (E = 0): c = -J H D x, so the closed loop is
  // A - B J H D with D the rows of the measured states, built here from the model's blocks.
  const LinearizedAircraft& m = B747CruiseBodyModel();
  {
    const Eigen::Matrix4d A = m.longitudinal.A;
    const Eigen::Vector4d B = m.longitudinal.B.col(0);
    const Eigen::RowVector4d K(0, 0, -1.5, -2.0);  // J H D: kq on q, ktheta on theta
    ExpectSameRoots(Poles(AnalyzeLoopSpec(m, PitchSpec(-1.5, -2.0, 0.0))), Eig(A - B * K), 1e-9);
  }
  {
    const Eigen::Matrix4d A = m.lateral.A.topLeftCorner<4, 4>();  // psi: not read, left out
    const Eigen::Matrix<double, 4, 2> B = m.lateral.B.topRows<4>();
    Eigen::Matrix<double, 2, 4> K = Eigen::Matrix<double, 2, 4>::Zero();
    K(0, 3) = 0.8;   // aileron <- phi
    K(1, 2) = -1.2;  // rudder <- r
    ExpectSameRoots(Poles(AnalyzeLoopSpec(m, LateralSpec(-1.2, 0.8))), Eig(A - B * K), 1e-9);
  }
}

TEST(LoopSpec, ReturnDifferenceIsTheRatioOfCharacteristicPolynomials) {
  // det(I + F H) = det(sI - A_cl) / det(sI - A_ol) (E = 0): at points off every root, from the
  // eigenvalues of both. Rounding of 8-state products at |s| ~ 1: 1e-9 relative.
  const LinearizedAircraft& m = B747CruiseBodyModel();
  const LoopSpec s = PitchSpec(-1.5, -2.0, -0.4);
  const SpecAnalysis a = AnalyzeLoopSpec(m, s);
  std::vector<Complex> open = Eig(a.plant.A);
  open.push_back(0.0);  // the integral of the theta element
  for (const Complex z : {Complex(0.3, 0.7), Complex(-0.2, 2.5), Complex(1.0, 0.0)}) {
    Complex ratio = 1.0;
    for (const NamedPole& p : a.poles) ratio *= z - p.pole;
    for (const Complex& p : open) ratio /= z - p;
    const Complex det = ReturnDifference(a.plant, s, z);
    EXPECT_LT(std::abs(det - ratio), 1e-9 * std::abs(ratio)) << z;
  }
}

TEST(LoopSpec, GeneralizedNyquistCountsTheUnstablePoles) {
  const LinearizedAircraft& m = B747CruiseBodyModel();
  // Stable designs and two with the wrong sign (positive aileron per rad of bank error, positive
  // elevator per rad of pitch error): Z from det(I + F H) is the count of unstable poles.
  for (const LoopSpec& s : {PitchSpec(-1.5, -2.0, -0.4), LateralSpec(-1.2, 0.8),
                            LateralSpec(-1.2, 3.0), PitchSpec(1.5, 2.0, 0.0)}) {
    const SpecAnalysis a = AnalyzeLoopSpec(m, s);
    EXPECT_EQ(a.nyquist.closed_loop_unstable, a.nyquist.closed_loop_unstable_poles);
    int unstable = 0;
    for (const NamedPole& p : a.poles) unstable += p.pole.real() > 0;
    EXPECT_EQ(a.nyquist.closed_loop_unstable_poles, unstable);
    EXPECT_EQ(a.stable, unstable == 0);
  }
  EXPECT_GT(AnalyzeLoopSpec(m, LateralSpec(-1.2, 3.0)).nyquist.closed_loop_unstable, 0);
}

TEST(LoopSpec, MarginsAtOnePointWithTheOtherLoopFoldedIntoThePlant) {
  // Broken at z theta with the q damper closed: the SISO loop on the plant A - B kq' C_q
  // (c = kq (0 - q)), the theta PI element as the SISO design.
  const LinearizedAircraft& m = B747CruiseBodyModel();
  const double kq = -1.5, kth = -2.0, ki = -0.4;
  const SpecAnalysis a = AnalyzeLoopSpec(m, PitchSpec(kq, kth, ki));
  StateSpace inner;
  inner.A = m.longitudinal.A;
  inner.A.col(2) += -kq * m.longitudinal.B.col(0);  // the q loop folded in: A - kq B e_q^T
  inner.B = m.longitudinal.B.col(0);
  inner.C = Eigen::RowVector4d(0, 0, 0, 1);
  inner.states = {"u", "w", "q", "theta"};
  LoopDesign d;
  d.kp = kth, d.ki = ki;
  const LoopAnalysis siso = AnalyzeLoop(LoopPlantOf(inner), d);
  ASSERT_EQ(a.loops[1].name, "z theta");
  ExpectSameMargins(a.loops[1].margins, siso.margins, kSameLoop);
  ASSERT_TRUE(siso.margins.phase_margin);
  // And at z q with the theta loop (proportional) folded in.
  const SpecAnalysis b = AnalyzeLoopSpec(m, PitchSpec(kq, kth, 0.0));
  StateSpace outer = inner;
  outer.A = m.longitudinal.A;
  outer.A.col(3) += -kth * m.longitudinal.B.col(0);
  outer.C = Eigen::RowVector4d(0, 0, 1, 0);
  LoopDesign dq;
  dq.kp = kq;
  ASSERT_EQ(b.loops[0].name, "z q");
  ExpectSameMargins(b.loops[0].margins, AnalyzeLoop(LoopPlantOf(outer), dq).margins, kSameLoop);
}

TEST(LoopSpec, PolesAreNamedAsModes) {
  // A light pitch damper and roll hold keep the open-loop modes recognisable: each named
  // mode of modes.hpp appears among the closed-loop names.
  const SpecAnalysis a = AnalyzeLoopSpec(B747CruiseBodyModel(), PitchSpec(-0.05, -0.02, 0.0));
  std::vector<std::string> names;
  for (const NamedPole& p : a.poles) names.push_back(p.name);
  for (const char* mode : {"short_period", "phugoid"})
    EXPECT_EQ(std::count(names.begin(), names.end(), mode), 2) << mode;
  const SpecAnalysis l = AnalyzeLoopSpec(B747CruiseBodyModel(), LateralSpec(-0.05, 0.02));
  names.clear();
  for (const NamedPole& p : l.poles) names.push_back(p.name);
  EXPECT_EQ(std::count(names.begin(), names.end(), "dutch_roll"), 2);
  EXPECT_EQ(std::count(names.begin(), names.end(), "roll"), 1);
  EXPECT_EQ(std::count(names.begin(), names.end(), "spiral"), 1);
}

// The names of the closed-loop poles of `a` that lie on pairs, upper roots only, slowest first.
std::vector<std::string> PairNames(const SpecAnalysis& a) {
  std::vector<std::string> names;
  for (const NamedPole& p : a.poles)
    if (p.pole.imag() > 0.0) names.push_back(p.name);
  return names;
}

// |u| / |w| of the closed loop's eigenvector for `pole` (the plant's first two states).
double SpeedToIncidence(const SpecAnalysis& a, Complex pole) {
  const Eigen::EigenSolver<Eigen::MatrixXd> es(a.closed_loop.A, true);
  Eigen::Index k = 0;
  (es.eigenvalues().array() - pole).abs().minCoeff(&k);
  return std::abs(es.eigenvectors()(0, k)) / std::abs(es.eigenvectors()(1, k));
}

// The pitch-rate damper inside pitch-attitude hold of data/loops: two closed-loop pairs, the
// slow one (-0.18 +- 0.13i, omega_n 0.22 rad/s) and the fast one (-1.03 +- 1.40i, omega_n
// 1.74 rad/s). On the root locus from k = 0 the open loop's phugoid (omega_n 0.07) moves out to
// the slow pair and its short period to the fast one, so a designer calls them the phugoid and
// the short period. Attitude feedback drives the phugoid towards the zeros of theta/elevator
// (1/T_theta1, 1/T_theta2: motions at constant attitude, i.e. heave), so at the design both
// pairs are mostly incidence (|u| / |w| < 1): named by the eigenvector's largest modal share,
// both read short_period, which is why the names follow the branches.
TEST(LoopSpec, PitchExampleNamesThePhugoidAndTheShortPeriod) {
  const SpecAnalysis a = AnalyzeLoopSpec(B747CruiseBodyModel(),
                                         LoadLoopSpec(DataFile("loops/b747-pitch-attitude.yaml")));
  std::vector<const NamedPole*> pairs;
  for (const NamedPole& p : a.poles)
    if (p.pole.imag() > 0.0) pairs.push_back(&p);
  ASSERT_EQ(pairs.size(), 2u);
  const NamedPole &slow = *pairs[0], &fast = *pairs[1];  // slowest-decaying first
  EXPECT_EQ(slow.name, "phugoid");
  EXPECT_EQ(fast.name, "short_period");
  // Both pairs mostly incidence at the design (see above): content alone cannot tell them.
  EXPECT_LT(SpeedToIncidence(a, slow.pole), 1.0);
  EXPECT_LT(SpeedToIncidence(a, fast.pole), 1.0);
  EXPECT_LT(std::abs(slow.pole), std::abs(fast.pole));
  // The real poles: the attitude integral and the two sensors' lags.
  std::vector<std::string> real;
  for (const NamedPole& p : a.poles)
    if (p.pole.imag() == 0.0) real.push_back(p.name);
  EXPECT_EQ(real, (std::vector<std::string>{"integral elevator<-theta", "lag theta", "lag q"}));
}

// The yaw damper with roll-attitude hold of data/loops: by continuation from the open loop, the
// roll hold's slow pair (-0.087 +- 0.103i) is the spiral the loop has merged with the roll
// integral, the fast pair (-0.74 +- 0.13i) the roll subsidence merged with the washout, and
// the Dutch roll keeps its name (named by shares, the integral and a second dutch_roll).
TEST(LoopSpec, YawDamperRollHoldExampleNamesTheModes) {
  const SpecAnalysis a = AnalyzeLoopSpec(
      B747CruiseBodyModel(), LoadLoopSpec(DataFile("loops/b747-yaw-damper-roll-hold.yaml")));
  EXPECT_EQ(PairNames(a), (std::vector<std::string>{"spiral", "dutch_roll", "roll"}));
  std::vector<std::string> all;
  for (const NamedPole& p : a.poles) all.push_back(p.name);
  EXPECT_EQ(all, (std::vector<std::string>{"spiral", "spiral", "dutch_roll", "dutch_roll", "roll",
                                           "roll", "lag phi", "lag r"}));
}

// A plant whose control feeds its output directly (E: no output of a spec file has one) makes,
// with a feedback without lag, the algebraic loop I - k E J H singular at k = 1/2 on the way to
// the design (the first gain the continuation halves to): no path from k = 0, so the poles are
// named by their eigenvectors' largest shares, as the one loop does (ClosedLoopModeNamesAt);
// the design itself (I - E J H = -1) has a solution.
TEST(LoopSpec, AnAlgebraicLoopOnTheWayFallsBackToTheEigenvectors) {
  LoopSpec spec = PitchSpec(-0.5, 0.0, 0.0);
  spec.feedback.pop_back(), spec.controller.pop_back(), spec.step.pop_back();
  spec.outputs = {"q"};
  SpecPlant plant = MakeSpecPlant(B747CruiseBodyModel(), spec);
  // The element sees -z (e = r - z): I - k E J H = 1 - k E (-kp) = 1 - 2 k with E = 4.
  plant.E(0, 0) = 4.0;
  const SpecClosedLoop loop = MakeSpecClosedLoop(plant, spec);
  SpecPlant half = plant;
  half.B *= 0.5, half.E *= 0.5;
  EXPECT_THROW(MakeSpecClosedLoop(half, spec), InputError);
  std::vector<NamedPole> named;
  ASSERT_NO_THROW(named = NamePoles(B747CruiseBodyModel(), plant, spec, loop));
  std::vector<Complex> poles;
  for (const NamedPole& p : named) {
    poles.push_back(p.pole);
    EXPECT_TRUE(p.name == "short_period" || p.name == "phugoid") << p.name;
  }
  ExpectSameRoots(poles, Eig(loop.A), kSameLoop);
}

// The first line of the InputError of `text`, and that it is the only one.
std::string ErrorOf(const std::string& text) {
  try {
    ParseLoopSpec(text, "spec.yaml");
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    return what;
  }
  ADD_FAILURE() << "no error for\n" << text;
  return "";
}

const std::string kHead =
    "controls: [elevator]\n"
    "outputs: [q, theta]\n";
const std::string kBody =
    "feedback:\n"
    "  - {name: q, gains: {q: 1}}\n"
    "  - {name: theta, gains: {theta: 1}, lag: 0.1}\n"
    "controller:\n"
    "  - {control: elevator, feedback: q, kp: -1.5}\n"
    "  - {control: elevator, feedback: theta, kp: -2, ki: -0.4}\n";

TEST(LoopSpecFile, ReadsTheSpec) {
  const LoopSpec s = ParseLoopSpec(kHead + kBody + "gusts: [w_g]\nstep: {theta: 0.01}\n", "x");
  ASSERT_EQ(s.feedback.size(), 2u);
  EXPECT_EQ(s.feedback[1].lag, 0.1);
  EXPECT_EQ(s.controller[1].ki, -0.4);
  EXPECT_EQ(s.controller[1].derivative_filter, kDefaultDerivativeFilter);
  EXPECT_EQ(s.step, (std::vector<double>{0.0, 0.01}));
  EXPECT_EQ(s.gusts, std::vector<std::string>{"w_g"});
}

TEST(LoopSpecFile, BadInputIsOneLineNamingFileLineAndKey) {
  EXPECT_EQ(ErrorOf("controls: [elevator]\noutputs: [q, thetta]\n" + kBody)
                .rfind("spec.yaml:2: outputs[1]: unknown name 'thetta'; legal: u, w, q, theta", 0),
            0u);
  // H's row names an output that is not among `outputs` (a column H does not have).
  EXPECT_NE(ErrorOf(kHead + "feedback:\n  - {name: a, gains: {alpha: 1}}\n" +
                    "controller:\n  - {control: elevator, feedback: a, kp: 1}\n")
                .find("spec.yaml:4: feedback[0].gains.alpha: unknown key; allowed here: q, theta"),
            std::string::npos);
  // J's element names a feedback row that H does not have.
  EXPECT_NE(
      ErrorOf(kHead + kBody + "  - {control: elevator, feedback: phi, kp: 1}\n")
          .find("spec.yaml:9: controller[2].feedback: 'phi' is not the name of a `feedback` row"),
      std::string::npos);
  EXPECT_NE(ErrorOf(kHead + kBody + "  - {control: rudder, feedback: q, kp: 1}\n")
                .find("controller[2].control: 'rudder' is not one of `controls`"),
            std::string::npos);
  EXPECT_NE(ErrorOf(kHead + "feedback:\n  - {name: q, gains: {q: 1}}\ncontroller:\n" +
                    "  - {control: elevator, feedback: q, kp: 2e6}\n")
                .find("spec.yaml:6: controller[0].kp: must be in [-1e+06, 1e+06]"),
            std::string::npos);
  EXPECT_NE(ErrorOf(kHead + kBody + "  - {control: elevator, feedback: q, kp: 2}\n")
                .find("spec.yaml:9: controller[2]: a second element for elevator <- q"),
            std::string::npos);
  EXPECT_NE(ErrorOf(kHead + kBody + "gain: 3\n").find("spec.yaml:9: gain: unknown key"),
            std::string::npos);
  EXPECT_NE(ErrorOf("controls: [elevator, rudder]\noutputs: [q, theta]\n" + kBody)
                .find("no element drives control 'rudder'"),
            std::string::npos);
  // A control of a block no output reads: refused when the plant is built.
  LoopSpec s = PitchSpec(-1, -1, 0);
  s.controls.push_back("rudder");
  s.controller.push_back(Element("rudder", "q", 1.0));
  try {
    MakeSpecPlant(B747CruiseBodyModel(), s);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("LoopSpec::controls: 'rudder' moves the lateral block"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace flightsim::testing
