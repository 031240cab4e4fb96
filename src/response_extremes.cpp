// The extremes of a response between CVODE's steps (response_extremes.hpp).
#include "flightsim/response_extremes.hpp"

#include <ceres/jet.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "flightsim/air_data.hpp"
#include "flightsim/environment.hpp"

namespace flightsim {
namespace {

constexpr double kRoundingFraction = 1e-12;

// Root of f on [a, b], f(a) and f(b) of opposite signs (neither zero), by the Illinois variant
// of false position: superlinear on a smooth f, and the bracket never lost. It stops when the
// bracket is a few ulps of the times wide or after kMaxIterations (bisection's 60 halvings
// of a step already reach the rounding of t).
template <typename F>
double IllinoisRoot(const F& f, double a, double b, double fa, double fb) {
  constexpr int kMaxIterations = 100;
  const double tol =
      4 * std::numeric_limits<double>::epsilon() * std::max(std::abs(a), std::abs(b));
  int side = 0;  // which end was kept last time: -1 a, +1 b
  double c = a;
  for (int it = 0; it < kMaxIterations && b - a > tol; ++it) {
    c = (a * fb - b * fa) / (fb - fa);
    if (!(c > a && c < b)) c = 0.5 * (a + b);  // rounding put the secant outside: bisect
    const double fc = f(c);
    if (fc == 0) return c;
    if ((fc < 0) == (fa < 0)) {
      a = c, fa = fc;
      if (side == -1) fb *= 0.5;  // a moved twice running: halve the stale end's weight
      side = -1;
    } else {
      b = c, fb = fc;
      if (side == +1) fa *= 0.5;
      side = +1;
    }
  }
  return c;
}

}  // namespace

ExtremesTracker::ExtremesTracker(int num_signals, Signals signals)
    : n_(num_signals),
      signals_(std::move(signals)),
      s0_(num_signals),
      d0_(num_signals),
      s1_(num_signals),
      d1_(num_signals),
      s_(num_signals),
      d_(num_signals) {}

void ExtremesTracker::SignalsAt(const StepInterpolant& step, double t, double* s, double* s_dot) {
  x_.resize(step.size());
  x_dot_.resize(step.size());
  step.Evaluate(t, 0, x_.data());
  step.Evaluate(t, 1, x_dot_.data());
  signals_(x_.data(), x_dot_.data(), s, s_dot);
}

void ExtremesTracker::Candidate(int i, double t, double value) {
  SignalExtremes& e = extremes_[i];
  if (value < e.min) e.min = value, e.t_min = t;
  if (value > e.max) e.max = value, e.t_max = t;
}

void ExtremesTracker::Observe(const StepInterpolant& step) {
  const double a = step.t_start(), b = step.t_end();
  SignalsAt(step, a, s0_.data(), d0_.data());
  SignalsAt(step, b, s1_.data(), d1_.data());
  if (extremes_.empty()) {  // the first step: its start is the run's start
    extremes_.resize(n_);
    for (int i = 0; i < n_; ++i) extremes_[i] = {s0_[i], a, s0_[i], a};
  }
  for (int i = 0; i < n_; ++i) {
    Candidate(i, a, s0_[i]);
    // An interior extremum: the derivative changes sign strictly inside the step (a zero at an
    // end is the end's value, a candidate already). A signal that moves less than 1e-12 of
    // max(1, |s|) over the step is rounding (a lateral variable under a symmetric input): no
    // printed digit can change, and its sign changes at every step would triple the run's cost.
    const double scale = std::max({1.0, std::abs(s0_[i]), std::abs(s1_[i])});
    const bool rounding =
        std::max(std::abs(d0_[i]), std::abs(d1_[i])) * (b - a) < kRoundingFraction * scale;
    if (!rounding && d0_[i] != 0 && d1_[i] != 0 && (d0_[i] < 0) != (d1_[i] < 0)) {
      const double t = IllinoisRoot(
          [&](double tc) {
            SignalsAt(step, tc, s_.data(), d_.data());
            return d_[i];
          },
          a, b, d0_[i], d1_[i]);
      SignalsAt(step, t, s_.data(), d_.data());
      Candidate(i, t, s_[i]);
    }
    Candidate(i, b, s1_[i]);
  }
}

ExtremesTracker ResponseExtremesTracker(double reference_altitude) {
  return ExtremesTracker(
      kNumExtremeSignals,
      [reference_altitude](const double* x, const double* x_dot, double* s, double* s_dot) {
        for (int i = 0; i < kNumStates; ++i) s[i] = x[i], s_dot[i] = x_dot[i];
        // The air data of the body velocity as functions of time: one dual number, d/dt.
        using Jet = ceres::Jet<double, 1>;
        Vector3<Jet> v_t;
        for (int j = 0; j < 3; ++j) {
          v_t[j] = Jet(x[kU + j]);
          v_t[j].v[0] = x_dot[kU + j];
        }
        Environment env;
        env.reference_altitude = reference_altitude;
        Jet altitude(reference_altitude - x[kZ]);
        altitude.v[0] = -x_dot[kZ];
        const AirData<Jet> air = ComputeAirData(v_t, altitude, env);
        const Jet values[] = {air.V, air.alpha, air.beta, altitude};
        for (int j = 0; j < 4; ++j)
          s[kNumStates + j] = values[j].a, s_dot[kNumStates + j] = values[j].v[0];
      });
}

}  // namespace flightsim
