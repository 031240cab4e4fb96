// Time responses of the nonlinear aircraft from a trim (notes ch. 6, with the full nonlinear
// model of ch. 2), integrated by CVODE (integrator.hpp).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "flightsim/aircraft.hpp"
#include "flightsim/inputs.hpp"
#include "flightsim/integrator.hpp"
#include "flightsim/linear_model.hpp"
#include "flightsim/response_extremes.hpp"
#include "flightsim/trim.hpp"
#include "flightsim/types.hpp"

namespace flightsim {

struct SimulationOptions {
  double duration = 60;  // s
  double rate = 10;      // output samples per second, Hz
  IntegratorOptions integrator;
  // Find SimulationResult::extremes from CVODE's dense output (off: the run pays nothing).
  bool extremes = false;
};

struct SimulationResult {
  Trajectory trajectory;                        // states at the output times
  std::vector<ControlVector<double>> controls;  // absolute controls at the same times
  IntegratorStats stats;
  // Why the run ended before `duration`: the limit of ModelValidity the aircraft crossed
  // (its last sample is at the crossing, found by CVODE's root finding).
  std::optional<std::string> stop_reason;
  double t_end = 0;               // s
  double reference_altitude = 0;  // m: altitude = reference_altitude - z
  // With SimulationOptions::extremes: the min and max with their times of the 12 states, V,
  // alpha, beta and altitude (kNumExtremeSignals, in that order) over [0, t_end], found between
  // CVODE's steps (response_extremes.hpp). Empty when not asked for, and when the run was cut
  // at a sample that left the model's validity without CVODE's root finding seeing it (the
  // steps then went past t_end).
  std::vector<SignalExtremes> extremes;
};

// The nonlinear aircraft x' = f(x, trim.u + du(t)) with the history's wind, from trim.x.
// Throws InputError (no `aerodynamics`, a control past its limit, a wind not finite or
// stronger than kMaxWindSpeed, bad options) or
// NoSolutionError (CVODE failed: the time and CVODE's reason).
SimulationResult SimulateNonlinear(const Aircraft& aircraft, const TrimResult& trim,
                                   const InputHistory& inputs, const SimulationOptions& options);

// The same input through the linearized model: the first-order expansion of the nonlinear model
// about the trim point (x0, u0),
//   x' = f(x0, u0) + A (x - x0) + B du(t),
// with the full 12-state A, B of `model` (Linearize(aircraft, trim, Axes::kBody): body axes, so
// x is the interface's state and trim + perturbation lands in the same columns). f(x0, u0) is
// the trim's steady motion: zero but for the position rates (and psi' in a turn), so the
// perturbation x - x0 - f(x0, u0) t obeys the textbook x' = A x + B u where A does not couple
// the positions back (level flight). A constant wind (the same in every row) carries the
// aircraft through f(x0, u0); the linear model has no wind input, so a gust (a wind that changes
// along the history) is an InputError. The same control limits and validity stops as
// SimulateNonlinear; the Jacobian CVODE uses is A itself.
// An aircraft with `aerodynamics` needs the model of Linearize(aircraft, trim, Axes::kBody); one
// with `stability_derivatives` only runs the model of AnalyticFullModel from ReferenceTrim
// (f(x0, u0) is then the reference's steady motion plus the constant wind, and the control
// limits are not checked: the trim deflections they apply to are not known).
SimulationResult SimulateLinear(const Aircraft& aircraft, const TrimResult& trim,
                                const LinearizedAircraft& model, const InputHistory& inputs,
                                const SimulationOptions& options);

// The 12-state perturbation model of a `stability_derivatives` file: AnalyticModel's blocks
// (stability axes of its reference condition) placed in the full state, with the positions of
// notes eq. (2.36): x_E' = u cos(theta0) + w sin(theta0) - u0 theta sin(theta0),
// y_E' = u0 cos(theta0) psi + v, z_E' = -u sin(theta0) + w cos(theta0) - u0 theta cos(theta0).
// Throws InputError as AnalyticModel does.
LinearizedAircraft AnalyticFullModel(const Aircraft& aircraft);

// The reference flight of `model` (AnalyticFullModel) at `condition` as a straight-flight trim:
// x = (0, 0, 0, u0, 0, 0, 0, 0, 0, 0, theta0, 0), alpha = 0 (stability axes), theta = gamma =
// theta0, controls 0 (the run's controls are increments from the unknown trim deflections).
TrimResult ReferenceTrim(const LinearizedAircraft& model, const FlightCondition& condition);

}  // namespace flightsim
