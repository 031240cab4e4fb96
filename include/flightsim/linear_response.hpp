// Exact time responses of a linear block (notes ch. 6): step (eq. 6.17), impulse (eqs. 6.20,
// 6.21) and an arbitrary input by the convolution integral (eq. 6.26), from the matrix
// exponential (src/linear_response.cpp), not from a numerical integration.
#pragma once

#include <Eigen/Core>
#include <complex>
#include <optional>
#include <vector>

#include "flightsim/state_space.hpp"

namespace flightsim {

// Exact discretization over one step dt of an input linear between samples (first-order hold):
// x(t + dt) = Phi x(t) + Gamma0 f(t) + Gamma1 (f(t + dt) - f(t)) / dt, with Phi = e^(A dt),
// Gamma0 = int_0^dt e^(A s) B ds, Gamma1 = int_0^dt e^(A s) B (dt - s) ds: the convolution
// integral (eq. 6.26) over the step, evaluated in closed form. All three are blocks of the
// exponential of [[A, B, 0], [0, 0, 1], [0, 0, 0]] dt (scaling and squaring with Pade, Eigen).
struct DiscreteStateSpace {
  double dt = 0;
  Eigen::MatrixXd Phi;
  Eigen::VectorXd Gamma0, Gamma1;
};
DiscreteStateSpace Discretize(const StateSpace& ss, double dt);

struct TimeResponse {
  std::vector<double> t, y;  // t_k = k dt
};

// y(t) for an input f given at t_k = k dt (linear between samples), from rest: the convolution
// integral (eq. 6.26), exact for such an input. Throws InputError unless dt > 0 and f has at
// least one sample.
TimeResponse ForcedResponse(const StateSpace& ss, double dt, const std::vector<double>& input);

// Unit step from rest (eq. 6.17) on [0, duration]: exact at every sample.
TimeResponse StepResponse(const StateSpace& ss, double duration, double dt);

// Unit impulse (eqs. 6.20, 6.21): y(t) = C e^(A t) B for t > 0; the D delta(t) term of a block
// with D != 0 is not a function and is left out. Throws InputError unless 0 < dt <= duration.
TimeResponse ImpulseResponse(const StateSpace& ss, double duration, double dt);

// Step-response figures as engineers read them, from a sampled step response and its final
// value (the DC gain, notes eq. 6.6); crossings are interpolated linearly between samples.
struct StepFigures {
  double final_value = 0;
  std::optional<double> rise_time;          // s, from 10% to 90% of the final value
  std::optional<double> settling_time;      // s, last exit from the band +-2% of the final value
  std::optional<double> overshoot_percent;  // (peak - final) / |final| * 100, 0 if no overshoot
  double peak = 0, peak_time = 0;           // extreme value in the direction of the final value
};
// Throws InputError if final_value is 0 or not finite (the figures are relative to it). The
// settling time is empty when the response is still outside the band at the end.
StepFigures ComputeStepFigures(const TimeResponse& step, double final_value);

// A duration and step that resolve every pole of a stable block: ten times the slowest time
// constant, and a step of 1/50 of the fastest, at most 2e5 samples.
struct StepGrid {
  double duration = 0, dt = 0;
};
StepGrid StepGridFor(const std::vector<std::complex<double>>& poles);

// The same grid over a given window: `duration` when given (its step at most 1/200 of it),
// else StepGridFor(poles).
StepGrid StepGridFor(const std::vector<std::complex<double>>& poles,
                     std::optional<double> duration);

}  // namespace flightsim
