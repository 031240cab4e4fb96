// The nonlinear closed loop as one ODE for the CVODE integrator: aircraft states, then the
// compensator's states, with the control limits and the integral's anti-windup.
#include "flightsim/loop_simulation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "flightsim/dynamics.hpp"
#include "flightsim/errors.hpp"
#include "flightsim/inputs.hpp"
#include "flightsim/validity.hpp"

namespace flightsim {
namespace {

double Signal(const StateVector<double>& x, const std::string& name) {
  static const std::array<std::pair<const char*, int>, 9> kStates = {{{"u", kU},
                                                                      {"w", kW},
                                                                      {"q", kQ},
                                                                      {"theta", kTheta},
                                                                      {"v", kV},
                                                                      {"p", kP},
                                                                      {"r", kR},
                                                                      {"phi", kPhi},
                                                                      {"psi", kPsi}}};
  for (const auto& [n, i] : kStates)
    if (name == n) return x[i];
  const double V = x.segment<3>(kU).norm();
  if (name == "alpha") return std::atan2(x[kW], x[kU]);
  if (name == "V") return V;
  if (name == "beta") return std::asin(x[kV] / V);
  throw InputError("SimulateClosedLoop(measure): unknown signal '" + name +
                   "'; legal: u, w, q, theta, alpha, V, v, p, r, phi, psi, beta");
}

struct ClosedLoopOde {
  const Aircraft& aircraft;
  const TrimResult& trim;
  const Compensator& k;
  const std::vector<std::pair<std::string, double>>& measure;
  int control;
  double reference;

  struct Values {
    double y, command, applied_command;  // measured, u_cmd, u_cmd within the control limits
  };

  int Size() const { return kNumStates + static_cast<int>(k.A.rows()); }

  Values Evaluate(const double* x) const {
    const Eigen::Map<const StateVector<double>> xa(x);
    const Eigen::Map<const Eigen::VectorXd> xk(x + kNumStates, k.A.rows());
    Values v;
    v.y = MeasuredSignal(xa, trim.x, measure);
    v.command = k.command_C.dot(xk) + k.command_D(0) * v.y + k.command_D(1) * reference;
    // Within the limits the command is applied as it is: (u_trim + c) - u_trim is not c in
    // floating point, and a rounding difference must not read as saturation.
    const ControlLimit& limit = aircraft.controls[control];
    const double applied = trim.u[control] + v.command;
    v.applied_command = applied < limit.min   ? limit.min - trim.u[control]
                        : applied > limit.max ? limit.max - trim.u[control]
                                              : v.command;
    return v;
  }

  void Rhs(double, const double* x, double* x_dot) const {
    const int nk = static_cast<int>(k.A.rows());
    const Eigen::Map<const Eigen::VectorXd> xk(x + kNumStates, nk);
    const Values v = Evaluate(x);
    Eigen::Map<Eigen::VectorXd> xk_dot(x_dot + kNumStates, nk);
    xk_dot = k.A * xk + k.B.col(0) * v.y + k.B.col(1) * reference;
    double increment = v.applied_command;
    if (k.actuator_state >= 0) {
      // The actuator follows the limited command (a branch: one-sided derivative there).
      xk_dot(k.actuator_state) = (v.applied_command - xk(k.actuator_state)) / k.actuator_lag;
      increment = xk(k.actuator_state);
    }
    // Clamping anti-windup: no integration while saturated and the error pushes further out.
    const double excess = v.command - v.applied_command;
    if (k.integral_state >= 0 && excess != 0.0 &&
        k.command_C(k.integral_state) * xk_dot(k.integral_state) * excess > 0.0)
      xk_dot(k.integral_state) = 0.0;
    ControlVector<double> u = trim.u;
    u[control] += increment;
    Eigen::Map<StateVector<double>> aircraft_dot(x_dot);
    aircraft_dot =
        StateDerivative(aircraft, StateVector<double>(Eigen::Map<const StateVector<double>>(x)), u,
                        trim.environment);
  }

  int NumEvents() const { return kNumValidityLimits; }
  void Events(double, const double* x, double* g) const {
    const std::array<double, kNumValidityLimits> m =
        ValidityMargins(Eigen::Map<const StateVector<double>>(x), trim.environment);
    std::copy(m.begin(), m.end(), g);
  }
};

}  // namespace

double MeasuredSignal(const StateVector<double>& x, const StateVector<double>& x_trim,
                      const std::vector<std::pair<std::string, double>>& measure) {
  double y = 0;
  for (const auto& [name, gain] : measure) y += gain * (Signal(x, name) - Signal(x_trim, name));
  return y;
}

ClosedLoopRun SimulateClosedLoop(const Aircraft& aircraft, const TrimResult& trim,
                                 const std::string& input,
                                 const std::vector<std::pair<std::string, double>>& measure,
                                 const LoopDesign& design, double reference,
                                 const SimulationOptions& options) {
  if (!aircraft.aerodynamics)
    throw InputError(aircraft.name + ": the nonlinear closed loop needs an `aerodynamics` block");
  if (!(options.duration > 0.0) || !std::isfinite(options.duration))
    throw InputError("SimulationOptions::duration must be > 0 s");
  if (!std::isfinite(reference)) throw InputError("SimulateClosedLoop(reference) must be finite");
  const std::optional<int> control = ControlIndexOf(input);
  if (!control)
    throw InputError("SimulateClosedLoop(input): unknown control '" + input +
                     "'; legal: elevator, throttle, aileron, rudder");
  for (const auto& m : measure) (void)Signal(trim.x, m.first);  // names checked before the run
  const Compensator k = MakeCompensator(design);
  const ClosedLoopOde ode{aircraft, trim, k, measure, *control, reference};

  Eigen::VectorXd x0 = Eigen::VectorXd::Zero(ode.Size());
  x0.head<kNumStates>() = trim.x;
  const IntegrationSpan span{0.0, options.duration, options.rate, {}};
  IntegratorOptions integrator = options.integrator;
  integrator.jacobian = JacobianSource::kDifferenceQuotient;
  IntegrationResult run = Integrate(ode, x0, span, integrator);

  ClosedLoopRun out;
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
    ControlVector<double> u = trim.u;
    u[*control] += k.actuator_state >= 0 ? x(kNumStates + k.actuator_state) : v.applied_command;
    sim.controls.push_back(u);
    out.reference.push_back(reference);
    out.measured.push_back(v.y);
    out.command.push_back(v.command);
    out.saturated.push_back(v.command != v.applied_command);
    out.integral.push_back(k.integral_state >= 0 ? x(kNumStates + k.integral_state) : 0.0);
  }
  return out;
}

}  // namespace flightsim
