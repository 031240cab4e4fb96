// The nonlinear closed loop as one ODE for the CVODE integrator: aircraft states, then the
// controller's, with the control limits, the integrals' anti-windup and the actuator lags.
#include "loop_simulation_core.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include "flightsim/dynamics.hpp"
#include "flightsim/errors.hpp"
#include "flightsim/inputs.hpp"
#include "flightsim/loop_simulation.hpp"
#include "flightsim/output_signals.hpp"
#include "flightsim/rotations.hpp"
#include "flightsim/validity.hpp"

namespace flightsim::detail {
namespace {

// The output signals MeasuredSignal does not give (it has alpha, V and beta of the state), and
// whether each depends on the controls (through the aerodynamic force).
std::optional<int> ModelSignalIndex(const std::string& name) {
  if (name == "alpha" || name == "V" || name == "beta") return std::nullopt;
  return OutputSignalIndexOf(name);
}
bool DependsOnControls(const std::string& name) {
  return name == "nz" || name == "nz_sensor" || name == "ay";
}

struct ClosedLoopOde {
  const Aircraft& aircraft;
  const TrimResult& trim;
  const LoopController& k;
  const ClosedLoopSetup& setup;
  Environment environment;  // the trim's, with the gust's wind
  OutputSignalVector y_trim;
  bool needs_model_signals = false, needs_controls = false;

  struct Values {
    Eigen::VectorXd y, command, applied;  // measured (no noise), u_cmd, u_cmd within limits
    ControlVector<double> u;              // the controls applied to the aircraft
  };

  int Size() const { return kNumStates + k.NumStates(); }

  Eigen::VectorXd Measured(const double* x, const ControlVector<double>& u) const {
    const Eigen::Map<const StateVector<double>> xa(x);
    OutputSignalVector model;
    if (needs_model_signals)
      model = NonlinearOutputSignals(aircraft, xa, u, environment, setup.sensor_x);
    Eigen::VectorXd y(setup.measured.size());
    for (std::size_t i = 0; i < setup.measured.size(); ++i) {
      if (!needs_model_signals) {
        y(i) = MeasuredSignal(xa, trim.x, setup.measured[i]);
        continue;
      }
      double sum = 0;
      for (const auto& [name, gain] : setup.measured[i]) {
        const std::optional<int> j = ModelSignalIndex(name);
        sum += j ? gain * (model[*j] - y_trim[*j]) : MeasuredSignal(xa, trim.x, {{name, gain}});
      }
      y(i) = sum;
    }
    return y;
  }

  Eigen::VectorXd WithNoise(const Eigen::VectorXd& y) const {
    return setup.noise.size() > 0 && !setup.noise.isZero() ? Eigen::VectorXd(y + setup.noise) : y;
  }

  // The commands limited to the controls' ranges and the deflections they give.
  void Apply(const double* x, Values& v) const {
    v.applied = v.command;
    v.u = trim.u;
    for (std::size_t c = 0; c < setup.controls.size(); ++c) {
      const ControlLimit& limit = aircraft.controls[setup.controls[c]];
      const double u0 = trim.u[setup.controls[c]];
      // Exactly the command unless beyond a limit (u0 + c - u0 would round, and a rounding
      // difference must not read as saturation).
      if (u0 + v.command(c) < limit.min) v.applied(c) = limit.min - u0;
      if (u0 + v.command(c) > limit.max) v.applied(c) = limit.max - u0;
    }
    Eigen::VectorXd increment = v.applied;
    for (const LoopActuator& a : setup.actuators) increment(a.control) = x[kNumStates + a.state];
    for (std::size_t c = 0; c < setup.controls.size(); ++c) {
      v.u[setup.controls[c]] += increment(c);
      if (setup.input_disturbance.size() > 0 && setup.input_disturbance(c) != 0.0)
        v.u[setup.controls[c]] += setup.input_disturbance(c);
    }
  }

  Values Evaluate(const double* x) const {
    Values v;
    if (needs_controls) {
      // The signals that read the controls need the deflection first; no command depends on
      // them directly (checked before the run), so a first pass with them at 0 gives it.
      const Eigen::VectorXd y0 = Eigen::VectorXd::Zero(setup.measured.size());
      v.command = k.Commands(x + kNumStates, y0);
      Apply(x, v);
      v.y = Measured(x, v.u);
    } else {
      v.y = Measured(x, trim.u);
    }
    v.command = k.Commands(x + kNumStates, WithNoise(v.y));
    Apply(x, v);
    return v;
  }

  void Rhs(double, const double* x, double* x_dot) const {
    const Values v = Evaluate(x);
    const int nk = k.NumStates();
    k.Derivative(x + kNumStates, WithNoise(v.y), x_dot + kNumStates);
    Eigen::Map<Eigen::VectorXd> xk_dot(x_dot + kNumStates, nk);
    // The actuator follows the limited command (a branch: one-sided derivative there).
    for (const LoopActuator& a : setup.actuators)
      xk_dot(a.state) = (v.applied(a.control) - x[kNumStates + a.state]) / a.lag;
    // Clamping anti-windup: no integration while saturated and the error pushes further out.
    for (const LoopIntegral& i : setup.integrals) {
      const double excess = v.command(i.control) - v.applied(i.control);
      if (excess != 0.0 && i.gain * xk_dot(i.state) * excess > 0.0) xk_dot(i.state) = 0.0;
    }
    Eigen::Map<StateVector<double>> aircraft_dot(x_dot);
    aircraft_dot = StateDerivative(
        aircraft, StateVector<double>(Eigen::Map<const StateVector<double>>(x)), v.u, environment);
  }

  int NumEvents() const { return kNumValidityLimits; }
  void Events(double, const double* x, double* g) const {
    const std::array<double, kNumValidityLimits> m =
        ValidityMargins(Eigen::Map<const StateVector<double>>(x), environment);
    std::copy(m.begin(), m.end(), g);
  }
};

}  // namespace

void CheckMeasuredSignal(const std::string& name, const std::string& field) {
  if (ModelSignalIndex(name)) return;
  try {
    (void)MeasuredSignal(StateVector<double>::Zero(), StateVector<double>::Zero(), {{name, 1.0}});
  } catch (const InputError&) {
    throw InputError(field + ": unknown signal '" + name +
                     "'; legal: u, w, q, theta, alpha, V, v, p, r, phi, psi, beta, nz, "
                     "nz_sensor, altitude, gamma, ay");
  }
}

void CheckClosedLoopRun(const Aircraft& aircraft, const SimulationOptions& options) {
  if (!aircraft.aerodynamics)
    throw InputError(aircraft.name + ": the nonlinear closed loop needs an `aerodynamics` block");
  if (!(options.duration > 0.0) || !std::isfinite(options.duration))
    throw InputError("SimulationOptions::duration must be > 0 s");
}

ClosedLoopSamples RunClosedLoop(const Aircraft& aircraft, const TrimResult& trim,
                                const LoopController& controller, const ClosedLoopSetup& setup,
                                const SimulationOptions& options) {
  CheckClosedLoopRun(aircraft, options);
  ClosedLoopOde ode{aircraft, trim, controller, setup, trim.environment, {}};
  for (std::size_t i = 0; i < setup.measured.size(); ++i) {
    for (const auto& [name, gain] : setup.measured[i]) {
      if (ModelSignalIndex(name)) ode.needs_model_signals = true;
      if (!DependsOnControls(name)) continue;
      ode.needs_controls = true;
      for (std::size_t c = 0; c < setup.controls.size(); ++c) {
        const bool lagged = std::any_of(setup.actuators.begin(), setup.actuators.end(),
                                        [&](const LoopActuator& a) { return a.control == int(c); });
        if (!lagged && controller.FeedsThrough(static_cast<int>(c), static_cast<int>(i)))
          throw InputError(
              "LoopDesign::actuator_lag: the nonlinear loop on " + name +
              " (which reads the deflection through the aerodynamic force) with a direct "
              "proportional or derivative path to the control is an algebraic loop; give the "
              "actuator a lag > 0 s");
      }
    }
  }
  if (ode.needs_model_signals)
    ode.y_trim = NonlinearOutputSignals(aircraft, trim.x, trim.u, trim.environment, setup.sensor_x);

  Eigen::VectorXd x0 = Eigen::VectorXd::Zero(ode.Size());
  x0.head<kNumStates>() = trim.x;
  if (!setup.gust.isZero()) {
    const Eigen::Matrix3d R_EB = RotationEarthFromBody(trim.x[kPhi], trim.x[kTheta], trim.x[kPsi]);
    ode.environment.wind_E += R_EB * setup.gust;
    x0.segment<3>(kU) -= setup.gust;  // the air-relative velocity; the inertial one is steady
  }
  const IntegrationSpan span{0.0, options.duration, options.rate, {}};
  IntegratorOptions integrator = options.integrator;
  integrator.jacobian = JacobianSource::kDifferenceQuotient;
  const IntegrationResult run = Integrate(ode, x0, span, integrator);

  ClosedLoopSamples out;
  SimulationResult& sim = out.simulation;
  sim.reference_altitude = trim.environment.reference_altitude;
  sim.stats = run.stats;
  sim.t_end = run.t_end;
  if (run.stop_event >= 0) sim.stop_reason = kValidityReasons[run.stop_event];
  sim.trajectory.size = kNumStates;
  sim.trajectory.t = run.trajectory.t;
  for (std::size_t s = 0; s < run.trajectory.t.size(); ++s) {
    const Eigen::VectorXd x = run.trajectory.State(s);
    if (!sim.stop_reason && !x.allFinite()) sim.stop_reason = "the state is not finite";
    sim.trajectory.x.insert(sim.trajectory.x.end(), x.data(), x.data() + kNumStates);
    const ClosedLoopOde::Values v = ode.Evaluate(x.data());
    sim.controls.push_back(v.u);
    out.measured.push_back(v.y);
    out.command.push_back(v.command);
    out.applied.push_back(v.applied);
    out.controller.push_back(x.tail(controller.NumStates()));
  }
  return out;
}

}  // namespace flightsim::detail
