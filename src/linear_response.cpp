// Exact linear time responses from the matrix exponential (Eigen's MatrixFunctions lives here).
#include "flightsim/linear_response.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <unsupported/Eigen/MatrixFunctions>

#include "flightsim/errors.hpp"

namespace flightsim {

DiscreteStateSpace Discretize(const StateSpace& ss, double dt) {
  if (!(dt > 0) || !std::isfinite(dt))
    throw InputError("time step: must be > 0 s, got " + FormatNumber(dt));
  const int n = static_cast<int>(ss.A.rows());
  // exp of [[A, B, 0], [0, 0, 1], [0, 0, 0]] dt = [[Phi, Gamma0, Gamma1], [0, 1, dt], [0, 0, 1]].
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n + 2, n + 2);
  M.topLeftCorner(n, n) = ss.A * dt;
  M.block(0, n, n, 1) = ss.B * dt;
  M(n, n + 1) = 1.0;  // not dt: the last state is the input slope times dt, hence "* dt" below
  const Eigen::MatrixXd E = M.exp();
  DiscreteStateSpace d;
  d.dt = dt;
  d.Phi = E.topLeftCorner(n, n);
  d.Gamma0 = E.block(0, n, n, 1);
  d.Gamma1 = E.block(0, n + 1, n, 1) * dt;
  return d;
}

TimeResponse ForcedResponse(const StateSpace& ss, double dt, const std::vector<double>& input) {
  if (input.empty()) throw InputError("input history: needs at least one sample");
  const DiscreteStateSpace d = Discretize(ss, dt);
  TimeResponse r;
  r.t.resize(input.size());
  r.y.resize(input.size());
  Eigen::VectorXd x = Eigen::VectorXd::Zero(ss.A.rows());
  for (size_t k = 0; k < input.size(); ++k) {
    if (k > 0) {
      // x_k = Phi x_(k-1) + Gamma0 f_(k-1) + Gamma1 (f_k - f_(k-1)) / dt   (eq. 6.26 per step)
      x = d.Phi * x + d.Gamma0 * input[k - 1] + d.Gamma1 * ((input[k] - input[k - 1]) / dt);
    }
    r.t[k] = static_cast<double>(k) * dt;
    r.y[k] = ss.C.dot(x) + ss.D * input[k];
  }
  return r;
}

namespace {
size_t Samples(double duration, double dt) {
  if (!(dt > 0) || !(duration >= dt) || !std::isfinite(duration))
    throw InputError("duration: must be >= the time step (" + FormatNumber(dt) + " s), got " +
                     FormatNumber(duration, dt));
  return static_cast<size_t>(std::llround(duration / dt)) + 1;
}
}  // namespace

TimeResponse StepResponse(const StateSpace& ss, double duration, double dt) {
  return ForcedResponse(ss, dt, std::vector<double>(Samples(duration, dt), 1.0));  // eq. 6.17
}

TimeResponse ImpulseResponse(const StateSpace& ss, double duration, double dt) {
  const size_t n = Samples(duration, dt);
  const DiscreteStateSpace d = Discretize(ss, dt);
  TimeResponse r;
  r.t.resize(n);
  r.y.resize(n);
  Eigen::VectorXd x = ss.B;  // the impulse sets x(0+) = B (eqs. 6.19, 6.20)
  for (size_t k = 0; k < n; ++k) {
    if (k > 0) x = d.Phi * x;
    r.t[k] = static_cast<double>(k) * dt;
    r.y[k] = ss.C.dot(x);
  }
  return r;
}

StepFigures ComputeStepFigures(const TimeResponse& step, double final_value) {
  if (!std::isfinite(final_value) || final_value == 0.0)
    throw InputError("step figures: need a finite, nonzero final value, got " +
                     FormatNumber(final_value));
  StepFigures f;
  f.final_value = final_value;
  const std::vector<double>& t = step.t;
  const size_t n = t.size();
  std::vector<double> y(n);  // normalized: 1 at the final value
  for (size_t k = 0; k < n; ++k) y[k] = step.y[k] / final_value;
  // First time y reaches `level`, interpolated linearly between the samples that bracket it.
  auto first_reach = [&](double level) -> std::optional<double> {
    for (size_t k = 1; k < n; ++k) {
      if (y[k] >= level && y[k - 1] < level)
        return t[k - 1] + (t[k] - t[k - 1]) * (level - y[k - 1]) / (y[k] - y[k - 1]);
    }
    return std::nullopt;
  };
  const std::optional<double> t10 = first_reach(0.1), t90 = first_reach(0.9);
  if (t10 && t90) f.rise_time = *t90 - *t10;
  const size_t peak = static_cast<size_t>(std::max_element(y.begin(), y.end()) - y.begin());
  f.peak = step.y[peak];
  f.peak_time = t[peak];
  f.overshoot_percent = std::max(0.0, (y[peak] - 1.0) * 100.0);
  // Settling: the last sample outside the 2% band; the exit from it is interpolated.
  constexpr double kBand = 0.02;
  size_t last_out = n;
  for (size_t k = n; k-- > 0;) {
    if (std::abs(y[k] - 1.0) > kBand) {
      last_out = k;
      break;
    }
  }
  if (last_out == n) {
    f.settling_time = 0.0;
  } else if (last_out + 1 < n) {
    const double e0 = std::abs(y[last_out] - 1.0), e1 = std::abs(y[last_out + 1] - 1.0);
    f.settling_time = t[last_out] + (t[last_out + 1] - t[last_out]) * (e0 - kBand) / (e0 - e1);
  }
  return f;
}

StepGrid StepGridFor(const std::vector<std::complex<double>>& poles) {
  double slowest = 0, fastest = 0;
  for (const std::complex<double>& p : poles) {
    if (std::abs(p.real()) == 0.0) continue;
    const double decay = std::abs(p.real());
    slowest = slowest == 0 ? decay : std::min(slowest, decay);
    fastest = std::max(fastest, std::abs(p));
  }
  StepGrid g;
  if (slowest == 0) return {100.0, 0.01};  // no decaying pole: a plain 100 s window
  g.duration = 10.0 / slowest;
  g.dt = std::max(1.0 / (50.0 * fastest), g.duration / 2e5);
  return g;
}

StepGrid StepGridFor(const std::vector<std::complex<double>>& poles,
                     std::optional<double> duration) {
  StepGrid grid = StepGridFor(poles);
  if (duration) {
    grid.dt = std::min(grid.dt, *duration / 200.0);
    grid.duration = *duration;
  }
  return grid;
}

}  // namespace flightsim
