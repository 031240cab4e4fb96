// The CVODE integrator against closed forms: x' = Ax against the matrix exponential, events,
// breakpoints, failures and exceptions from the right-hand side.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <stdexcept>
#include <string>
#include <unsupported/Eigen/MatrixFunctions>

#include "falling_ode.hpp"
#include "flightsim/errors.hpp"
#include "flightsim/integrator.hpp"
#include "linear_systems.hpp"

namespace flightsim {
namespace {

using testing::LinearOdeWithJacobian;

// A lightly damped oscillator (a short-period-like pair) and a slow real root.
Eigen::MatrixXd TestMatrix() {
  Eigen::MatrixXd A(3, 3);
  A << -0.3, 1.2, 0.0,  //
      -2.5, -0.4, 0.1,  //
      0.0, 0.05, -0.02;
  return A;
}

TEST(Integrator, LinearSystemMatchesTheMatrixExponential) {
  const LinearOdeWithJacobian ode{{TestMatrix()}};
  const Eigen::VectorXd x0 = Eigen::Vector3d(1.0, -0.5, 2.0);
  for (JacobianSource jac : {JacobianSource::kSystem, JacobianSource::kDifferenceQuotient}) {
    IntegratorOptions opt;
    opt.rtol = 1e-10;
    opt.atol = 1e-12;
    opt.jacobian = jac;
    const IntegrationResult r = Integrate(ode, x0, {0.0, 20.0, 5.0, {}}, opt);
    ASSERT_EQ(r.trajectory.t.size(), 101u);
    EXPECT_DOUBLE_EQ(r.trajectory.t.back(), 20.0);
    EXPECT_EQ(r.stop_event, -1);
    double worst = 0;
    for (std::size_t k = 0; k < r.trajectory.t.size(); ++k) {
      const Eigen::MatrixXd Phi = (ode.A * r.trajectory.t[k]).exp();
      const Eigen::VectorXd exact = Phi * x0;
      worst = std::max(worst, (r.trajectory.State(k) - exact).cwiseAbs().maxCoeff());
    }
    // Global error of a BDF run is a modest multiple of the local tolerance (here |x| ~ 2,
    // rtol 1e-10): 1e-7 leaves a factor ~500 for error accumulation over ~20 time constants.
    EXPECT_LT(worst, 1e-7) << static_cast<int>(jac);
    EXPECT_GT(r.stats.steps, 0);
    EXPECT_GT(r.stats.rhs_evaluations, r.stats.steps);
    EXPECT_GT(r.stats.jacobian_evaluations, 0);
    if (jac == JacobianSource::kSystem)
      EXPECT_EQ(r.stats.rhs_evaluations_jacobian, 0);
    else
      EXPECT_GT(r.stats.rhs_evaluations_jacobian, 0);
  }
}

// Scalar x' = b(t) with b a step at t = 1: exact x = max(0, t - 1). Without the breakpoint the
// error control would straddle the jump; with it the answer is exact to the tolerance.
struct StepForced {
  int Size() const { return 1; }
  void Rhs(double t, const double*, double* f) const { f[0] = t >= 1.0 ? 1.0 : 0.0; }
};

TEST(Integrator, BreakpointsRestartAtDiscontinuities) {
  IntegratorOptions opt;
  opt.rtol = 1e-10;
  opt.atol = 1e-12;
  const IntegrationResult r =
      Integrate(StepForced{}, Eigen::VectorXd::Zero(1), {0.0, 3.0, 4.0, {1.0}}, opt);
  for (std::size_t k = 0; k < r.trajectory.t.size(); ++k)
    EXPECT_NEAR(r.trajectory.x[k], std::max(0.0, r.trajectory.t[k] - 1.0), 1e-9);
  EXPECT_EQ(r.stats.restarts, 1);
}

// Free fall from height 100 m (falling_ode.hpp); the event "height <= 0" stops the run at
// sqrt(2h/g).
using testing::Falling;

TEST(Integrator, EventStopsTheRunAtTheRoot) {
  const IntegrationResult r =
      Integrate(Falling{}, Eigen::Vector2d(100.0, 0.0), {0.0, 10.0, 10.0, {}});
  EXPECT_EQ(r.stop_event, 0);
  // CVODE locates the root of its interpolant to ~100 eps (|t| + |h|); the interpolant itself
  // is off by the integration error, ~rtol |x| = 1e-6 m at the default rtol 1e-8, i.e.
  // 1e-6 m / 44 m/s = 2e-8 s in time: 1e-7 s.
  EXPECT_NEAR(r.t_end, std::sqrt(2.0 * 100.0 / 9.80665), 1e-7);
  EXPECT_NEAR(r.trajectory.State(r.trajectory.t.size() - 1)[0], 0.0, 1e-7);
  EXPECT_EQ(r.trajectory.t.size(), 47u);  // 0, 0.1, ..., 4.5 and the root at 4.5160 s
}

// Every output sample is the interpolant of the step it falls in, as the step hook reads it at
// the same time, to the last bit: with many outputs a step (rtol 1e-6, 50 Hz), by Adams and by
// BDF, across a breakpoint and up to an event's root. (That the step's polynomial is CVODE's
// CVodeGetDky to the last bit is test_integrator_step_polynomial.cpp.)
void ExpectOutputsAreTheirStepsInterpolant(
    const IntegrationResult& r, const std::vector<std::pair<double, Eigen::VectorXd>>& ref) {
  std::size_t checked = 0;
  for (std::size_t k = 1; k < r.trajectory.t.size(); ++k) {
    for (const auto& [t, x] : ref) {
      if (t != r.trajectory.t[k]) continue;
      for (int i = 0; i < r.trajectory.size; ++i) EXPECT_EQ(r.trajectory.State(k)[i], x[i]) << t;
      ++checked;
    }
  }
  // Every sample but the start (and the root's, CVODE's own state there) was checked.
  EXPECT_EQ(checked + (r.stop_event >= 0 ? 1 : 0), r.trajectory.t.size() - 1);
  // More than two outputs a step: the polynomial's own sums, not only the first call's.
  EXPECT_GT(ref.size(), 2 * static_cast<std::size_t>(r.stats.steps));
}

TEST(Integrator, EveryOutputIsTheInterpolantOfItsStep) {
  constexpr double kRate = 50.0;
  const auto run = [&](const auto& ode, const Eigen::VectorXd& x0, const IntegrationSpan& span,
                       IntegrationMethod method) {
    std::vector<std::pair<double, Eigen::VectorXd>> ref;
    IntegratorOptions opt;
    opt.rtol = 1e-6;
    opt.method = method;
    const IntegrationResult r = Integrate(ode, x0, span, opt, [&](const StepInterpolant& s) {
      for (long k = 1;; ++k) {
        const double t = span.t0 + k * (1.0 / span.rate);
        if (t > s.t_end()) break;
        if (t <= s.t_start()) continue;
        Eigen::VectorXd x(s.size());
        s.Evaluate(t, 0, x.data());
        ref.emplace_back(t, x);
      }
    });
    ExpectOutputsAreTheirStepsInterpolant(r, ref);
    return r;
  };
  for (IntegrationMethod method : {IntegrationMethod::kAdams, IntegrationMethod::kBdf}) {
    const IntegrationResult linear =
        run(LinearOdeWithJacobian{{TestMatrix()}}, Eigen::Vector3d(1.0, -0.5, 2.0),
            {0.0, 20.0, kRate, {7.0}}, method);
    EXPECT_EQ(linear.stats.restarts, 1);
    const IntegrationResult falling =
        run(Falling{}, Eigen::Vector2d(100.0, 0.0), {0.0, 10.0, kRate, {}}, method);
    EXPECT_EQ(falling.stop_event, 0);
  }
}

// The step hook's interpolant is valid inside its step only: a time past it is refused, not
// extrapolated, whether or not the step's polynomial was already read.
TEST(Integrator, TheStepInterpolantRefusesATimeOutsideItsStep) {
  int refused = 0, steps = 0;
  Integrate(Falling{}, Eigen::Vector2d(100.0, 0.0), {0.0, 2.0, 10.0, {}}, {},
            [&](const StepInterpolant& s) {
              double x[2];
              if (steps++ % 2 == 0) s.Evaluate(0.5 * (s.t_start() + s.t_end()), 0, x);
              const double past = s.t_end() + (s.t_end() - s.t_start());
              try {
                s.Evaluate(past, 1, x);
              } catch (const NoSolutionError& e) {
                ++refused;
                EXPECT_NE(std::string(e.what()).find("StepInterpolant::Evaluate"),
                          std::string::npos);
              }
            });
  EXPECT_EQ(refused, steps);
  EXPECT_GT(steps, 2);
}

struct Throwing {
  int Size() const { return 1; }
  void Rhs(double t, const double*, double* f) const {
    if (t > 0.5) throw std::domain_error("model exploded");
    f[0] = 1.0;
  }
};

TEST(Integrator, ExceptionsCrossTheCallbackAndAreRethrown) {
  EXPECT_THROW(Integrate(Throwing{}, Eigen::VectorXd::Zero(1), {0.0, 1.0, 10.0, {}}),
               std::domain_error);
}

TEST(Integrator, CvodeFailureSaysWhenAndWhy) {
  IntegratorOptions opt;
  opt.max_steps_per_output = 2;  // far fewer than the ~100 steps of the first 0.1 s at rtol 1e-8
  try {
    Integrate(LinearOdeWithJacobian{{TestMatrix()}}, Eigen::Vector3d(1, 1, 1), {0.0, 1.0, 10.0, {}},
              opt);
    FAIL() << "expected NoSolutionError";
  } catch (const NoSolutionError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("integration failed at t = "), std::string::npos) << what;
    EXPECT_NE(what.find("CV_TOO_MUCH_WORK"), std::string::npos) << what;
  }
}

TEST(Integrator, RejectsBadSpansAndTolerances) {
  const LinearOdeWithJacobian ode{{TestMatrix()}};
  const Eigen::VectorXd x0 = Eigen::Vector3d(1, 1, 1);
  IntegratorOptions bad;
  bad.rtol = 0.0;
  EXPECT_THROW(Integrate(ode, x0, {0.0, 1.0, 10.0, {}}, bad), InputError);
  EXPECT_THROW(Integrate(ode, x0, {0.0, 0.0, 10.0, {}}), InputError);
  EXPECT_THROW(Integrate(ode, x0, {0.0, 1.0, 0.0, {}}), InputError);
  EXPECT_THROW(Integrate(ode, Eigen::VectorXd::Zero(2), {0.0, 1.0, 10.0, {}}), InputError);
}

}  // namespace
}  // namespace flightsim
