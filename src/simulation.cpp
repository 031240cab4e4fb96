// The nonlinear aircraft as an ODE system for the integrator, with its exact Jacobian by
// ceres::Jet through the templated model (ceres/jet.h only: no Ceres solver here).
#include "flightsim/simulation.hpp"

#include <ceres/jet.h>

#include <array>
#include <cmath>
#include <optional>
#include <string>

#include "flightsim/derivatives.hpp"
#include "flightsim/dynamics.hpp"
#include "flightsim/errors.hpp"
#include "flightsim/validity.hpp"

namespace flightsim {
namespace {

// The model's validity limits as event functions: the run stops where one reaches 0.
void ValidityEvents(const Environment& env, const double* x, double* g) {
  const std::array<double, kNumValidityLimits> m =
      ValidityMargins(Eigen::Map<const StateVector<double>>(x), env);
  std::copy(m.begin(), m.end(), g);
}

struct AircraftOde {
  const Aircraft& aircraft;
  const Environment& environment;  // reference altitude and density; wind from the inputs
  const InputHistory& inputs;
  const ControlVector<double>& trim_u;

  int Size() const { return kNumStates; }

  Environment EnvironmentAt(const InputValue& in) const {
    Environment env = environment;
    env.wind_E = in.wind_E;
    env.wind_rate_E = in.wind_rate_E;
    return env;
  }

  void Rhs(double t, const double* x, double* x_dot) const {
    const InputValue in = inputs.At(t);
    Eigen::Map<StateVector<double>> out(x_dot);
    out = StateDerivative(aircraft, StateVector<double>(Eigen::Map<const StateVector<double>>(x)),
                          ControlVector<double>(trim_u + in.controls), EnvironmentAt(in));
  }

  // df/dx by forward-mode automatic differentiation: exact to rounding. Kept over CVODE's
  // difference quotients because it is faster (bench_sim, 747, 600 s after a 1 deg elevator
  // step, rtol 1e-8, CPU time on the 2-core machine: exact 6.70 ms, 933 steps, 16 Jacobians,
  // 1085 RHS evaluations; difference quotients 6.94 ms, 947 steps, 17 Jacobians,
  // 1096 + 204 RHS evaluations).
  void Jacobian(double t, const double* x, double* J) const {
    using Jet = ceres::Jet<double, kNumStates>;
    const InputValue in = inputs.At(t);
    StateVector<Jet> xj;
    for (int i = 0; i < kNumStates; ++i) xj[i] = Jet(x[i], i);
    const ControlVector<Jet> uj = (trim_u + in.controls).cast<Jet>();
    const StateVector<Jet> f = StateDerivative(aircraft, xj, uj, EnvironmentAt(in));
    for (int col = 0; col < kNumStates; ++col)
      for (int row = 0; row < kNumStates; ++row) J[col * kNumStates + row] = f[row].v[col];
  }

  int NumEvents() const { return kNumValidityLimits; }
  void Events(double, const double* x, double* g) const { ValidityEvents(environment, x, g); }
};

// The linearized aircraft x' = f0 + A (x - x0) + B du(t) (simulation.hpp): its Jacobian is A.
struct LinearOde {
  const Eigen::Matrix<double, kNumStates, kNumStates>& A;
  const Eigen::Matrix<double, kNumStates, kNumControls>& B;
  const StateVector<double>& x0;
  const StateVector<double>& f0;
  const Environment& environment;
  const InputHistory& inputs;

  int Size() const { return kNumStates; }
  void Rhs(double t, const double* x, double* x_dot) const {
    Eigen::Map<StateVector<double>> out(x_dot);
    out = f0 + A * (Eigen::Map<const StateVector<double>>(x) - x0) + B * inputs.At(t).controls;
  }
  void Jacobian(double, const double*, double* J) const {
    Eigen::Map<Eigen::Matrix<double, kNumStates, kNumStates>> J_map(J);  // column-major, as CVODE
    J_map = A;
  }
  int NumEvents() const { return kNumValidityLimits; }
  void Events(double, const double* x, double* g) const { ValidityEvents(environment, x, g); }
};

// Every control stays within its limit over the whole history (it is piecewise linear, so
// its extremes are at the rows).
void CheckControlLimits(const Aircraft& ac, const TrimResult& trim, const InputHistory& inputs) {
  for (const InputRow& row : inputs.rows()) {
    for (int c = 0; c < kNumControls; ++c) {
      const double value = trim.u[c] + row.controls[c];
      const ControlLimit& limit = ac.controls[c];
      if (value >= limit.min && value <= limit.max) continue;
      const bool angle = c != kThrottle;
      const double scale = angle ? 1.0 / kDegToRad : 1.0;
      const std::string unit = angle ? " deg" : "";
      throw InputError(std::string(kControlNames[c]) + ": trim " + FormatNumber(trim.u[c] * scale) +
                       unit + " plus the input reaches " + FormatNumber(value * scale) + unit +
                       " at t = " + FormatNumber(row.t) + " s, beyond its limit [" +
                       FormatNumber(limit.min * scale) + ", " + FormatNumber(limit.max * scale) +
                       "]" + unit + " (controls." + kControlNames[c] + ")");
    }
  }
}

// Every row's wind is finite and within kMaxWindSpeed (piecewise linear: its extremes are at
// the rows).
void CheckWinds(const InputHistory& inputs) {
  for (const InputRow& row : inputs.rows()) {
    const double speed = row.wind_E.stableNorm();  // no overflow of the squares at 1e300
    if (std::isfinite(speed) && speed <= kMaxWindSpeed) continue;
    throw InputError(
        "inputs: the wind (wind_x, wind_y, wind_z, plus InputHistory::AddWind) at t = " +
        FormatNumber(row.t) + " s is " + FormatNumber(speed, kMaxWindSpeed) +
        " m/s; it must be finite and at most " + FormatNumber(kMaxWindSpeed) + " m/s");
  }
}

void CheckDuration(const SimulationOptions& options) {
  if (!(options.duration > 0.0) || !std::isfinite(options.duration))
    throw InputError("SimulationOptions::duration must be > 0 s");
}

// Integrates `ode` from the trim over the options' span and collects the result: the stop at a
// validity limit and the absolute controls at the output times.
template <typename Ode>
SimulationResult Run(const Ode& ode, const TrimResult& trim, const InputHistory& inputs,
                     const SimulationOptions& options) {
  const Environment& env = trim.environment;
  IntegrationSpan span{0.0, options.duration, options.rate, inputs.Breakpoints()};
  std::optional<ExtremesTracker> tracker;
  StepHook on_step;
  if (options.extremes) {
    tracker = ResponseExtremesTracker(env.reference_altitude);
    on_step = [&tracker](const StepInterpolant& step) { tracker->Observe(step); };
  }
  IntegrationResult run =
      Integrate(ode, Eigen::VectorXd(trim.x), span, options.integrator, on_step);

  SimulationResult result;
  if (tracker) result.extremes = tracker->extremes();
  result.reference_altitude = env.reference_altitude;
  result.stats = run.stats;
  result.t_end = run.t_end;
  if (run.stop_event >= 0) result.stop_reason = kValidityReasons[run.stop_event];
  // Backstop at the samples: a limit the root finding could not see (a margin that was exactly
  // zero at the start), or a state that is not finite.
  Trajectory& tr = run.trajectory;
  for (std::size_t k = 0; k < tr.t.size(); ++k) {
    const std::optional<std::string> why = ModelValidity(StateVector<double>(tr.State(k)), env);
    if (!why || (result.stop_reason && k + 1 == tr.t.size())) continue;
    result.stop_reason = *why;
    result.t_end = tr.t[k];
    result.extremes.clear();
    tr.t.resize(k + 1);
    tr.x.resize((k + 1) * tr.size);
    break;
  }
  result.controls.reserve(tr.t.size());
  for (double t : tr.t) result.controls.push_back(trim.u + inputs.At(t).controls);
  result.trajectory = std::move(tr);
  return result;
}

}  // namespace

SimulationResult SimulateNonlinear(const Aircraft& aircraft, const TrimResult& trim,
                                   const InputHistory& inputs, const SimulationOptions& options) {
  if (!aircraft.aerodynamics)
    throw InputError(aircraft.name + ": the nonlinear simulation needs an `aerodynamics` block");
  CheckDuration(options);
  CheckControlLimits(aircraft, trim, inputs);
  CheckWinds(inputs);
  const AircraftOde ode{aircraft, trim.environment, inputs, trim.u};
  return Run(ode, trim, inputs, options);
}

SimulationResult SimulateLinear(const Aircraft& aircraft, const TrimResult& trim,
                                const LinearizedAircraft& model, const InputHistory& inputs,
                                const SimulationOptions& options) {
  if (!model.A_full || !model.B_full || (aircraft.aerodynamics && model.axes != Axes::kBody))
    throw InputError(
        "the linear simulation needs the full body-axes model of Linearize(aircraft, trim, "
        "Axes::kBody), or AnalyticFullModel for a stability-derivatives file");
  if (!aircraft.aerodynamics && !aircraft.stability_derivatives)
    throw InputError(aircraft.name +
                     ": the linear simulation needs `aerodynamics` or `stability_derivatives`");
  CheckDuration(options);
  if (aircraft.aerodynamics) CheckControlLimits(aircraft, trim, inputs);
  CheckWinds(inputs);
  const Eigen::Vector3d wind_E = inputs.rows().front().wind_E;
  for (const InputRow& row : inputs.rows())
    if (row.wind_E != wind_E)
      throw InputError(
          "SimulateLinear: the linear model has no wind input, so a gust (wind_x, wind_y, "
          "wind_z changing along the history, here at t = " +
          FormatNumber(row.t) +
          " s) cannot run through it; a constant wind (InputHistory::AddWind) can");
  Environment env = trim.environment;
  env.wind_E = wind_E;
  StateVector<double> f0 = StateVector<double>::Zero();
  if (aircraft.aerodynamics) {
    f0 = StateDerivative(aircraft, trim.x, trim.u, env);
  } else {  // the reference's steady straight flight (eq. 2.36 at the reference) in the wind
    const double u0 = trim.x[kU], theta0 = trim.x[kTheta];
    f0.head<3>() = Eigen::Vector3d(u0 * std::cos(theta0), 0.0, -u0 * std::sin(theta0)) + wind_E;
  }
  const LinearOde ode{*model.A_full, *model.B_full, trim.x, f0, trim.environment, inputs};
  return Run(ode, trim, inputs, options);
}

LinearizedAircraft AnalyticFullModel(const Aircraft& aircraft) {
  LinearizedAircraft model = AnalyticModel(aircraft);
  Eigen::Matrix<double, kNumStates, kNumStates> A =
      Eigen::Matrix<double, kNumStates, kNumStates>::Zero();
  Eigen::Matrix<double, kNumStates, kNumControls> B =
      Eigen::Matrix<double, kNumStates, kNumControls>::Zero();
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j)
      A(kLongitudinalStateIndices[i], kLongitudinalStateIndices[j]) = model.longitudinal.A(i, j);
    for (int j = 0; j < 2; ++j)
      B(kLongitudinalStateIndices[i], kLongitudinalInputIndices[j]) = model.longitudinal.B(i, j);
  }
  for (int i = 0; i < 5; ++i) {
    for (int j = 0; j < 5; ++j)
      A(kLateralStateIndices[i], kLateralStateIndices[j]) = model.lateral.A(i, j);
    for (int j = 0; j < 2; ++j)
      B(kLateralStateIndices[i], kLateralInputIndices[j]) = model.lateral.B(i, j);
  }
  // Positions, notes eq. (2.36).
  const double u0 = model.reference.u0, c = std::cos(model.reference.theta0),
               s = std::sin(model.reference.theta0);
  A(kX, kU) = c, A(kX, kW) = s, A(kX, kTheta) = -u0 * s;
  A(kY, kV) = 1.0, A(kY, kPsi) = u0 * c;
  A(kZ, kU) = -s, A(kZ, kW) = c, A(kZ, kTheta) = -u0 * c;
  model.A_full = A;
  model.B_full = B;
  return model;
}

TrimResult ReferenceTrim(const LinearizedAircraft& model, const FlightCondition& condition) {
  TrimResult trim;
  trim.condition = condition;
  trim.theta = model.reference.theta0;
  trim.x[kU] = model.reference.u0;
  trim.x[kTheta] = model.reference.theta0;
  trim.environment = condition.environment();
  return trim;
}

}  // namespace flightsim
