// The extremes of a time response found between CVODE's internal steps (issue 12 item 7): per
// step, the interpolant's value and first derivative (StepInterpolant, k = 0 and 1) locate each
// interior extremum of a signal, where its time derivative changes sign, to rounding by a
// bracketed root finder; the ends of every step are candidates too (a corner at a breakpoint,
// the start, the end). Not the sampled grid: a peak between two output times is found at its
// own time and value.
//
// A step holding two extrema of one signal (two sign changes of its derivative in one step) is
// seen as none: a step of an error-controlled run is a small fraction of the period of any
// oscillation it resolves (at the default rtol 1e-8 one step is a fraction of the short
// period's).
#pragma once

#include <array>
#include <functional>
#include <vector>

#include "flightsim/integrator.hpp"
#include "flightsim/types.hpp"

namespace flightsim {

// A signal's smallest and largest values over the run and their times (the first time each is
// reached). Units as the signal's (SI and radians).
struct SignalExtremes {
  double min = 0, t_min = 0;
  double max = 0, t_max = 0;
};

// Follows the extremes of n signals s(x) of an ODE's state x over the steps it is shown.
// `signals(x, x_dot, s, s_dot)` writes the n values and their time derivatives from the state
// and its time derivative (s_dot = ds/dx x_dot: the chain rule through the state).
class ExtremesTracker {
 public:
  using Signals =
      std::function<void(const double* x, const double* x_dot, double* s, double* s_dot)>;
  ExtremesTracker(int num_signals, Signals signals);

  // One step of the run (a StepHook).
  void Observe(const StepInterpolant& step);

  // The extremes so far, one per signal; empty before the first step.
  const std::vector<SignalExtremes>& extremes() const { return extremes_; }

 private:
  // s and s_dot at t from the step's interpolant.
  void SignalsAt(const StepInterpolant& step, double t, double* s, double* s_dot);
  void Candidate(int i, double t, double value);

  int n_;
  Signals signals_;
  std::vector<SignalExtremes> extremes_;
  std::vector<double> x_, x_dot_;                  // the state, scratch
  std::vector<double> s0_, d0_, s1_, d1_, s_, d_;  // signals and derivatives, scratch
};

// The response signals whose extremes a run reports: the 12 states, then V, alpha, beta and
// altitude (response_signals.hpp's order, before the controls).
inline constexpr int kNumExtremeSignals = kNumStates + 4;

// The tracker of those signals for the aircraft's state: V, alpha, beta from the body velocity
// (ComputeAirData's definitions, derivatives by forward-mode differentiation of the same
// functions), altitude = reference_altitude - z.
ExtremesTracker ResponseExtremesTracker(double reference_altitude);

}  // namespace flightsim
