// The nonlinear closed loop of a loop spec as one ODE for the CVODE integrator: aircraft
// states, then the feedback lags and the PID elements' states, with the control limits and the
// integrals' anti-windup.
#include <algorithm>
#include <array>
#include <cmath>

#include "flightsim/dynamics.hpp"
#include "flightsim/errors.hpp"
#include "flightsim/inputs.hpp"
#include "flightsim/loop_simulation.hpp"
#include "flightsim/loop_spec.hpp"
#include "flightsim/validity.hpp"
#include "loop_spec_stages.hpp"

namespace flightsim {
namespace {

struct SpecOde {
  const Aircraft& aircraft;
  const TrimResult& trim;
  const LoopSpec& spec;
  const detail::SpecStages& k;
  std::vector<int> controls;  // index of each spec control in the control vector
  Eigen::VectorXd reference;

  struct Values {
    Eigen::VectorXd y, z, command, applied;  // measured, feedback, u_cmd, u_cmd within limits
  };

  int ns() const { return static_cast<int>(k.As.rows()); }
  int nj() const { return static_cast<int>(k.Aj.rows()); }
  int Size() const { return kNumStates + ns() + nj(); }

  Values Evaluate(const double* x) const {
    const Eigen::Map<const StateVector<double>> xa(x);
    const Eigen::Map<const Eigen::VectorXd> xs(x + kNumStates, ns());
    const Eigen::Map<const Eigen::VectorXd> xj(x + kNumStates + ns(), nj());
    Values v;
    v.y.resize(spec.outputs.size());
    for (std::size_t i = 0; i < spec.outputs.size(); ++i)
      v.y(i) = MeasuredSignal(xa, trim.x, {{spec.outputs[i], 1.0}});
    v.z = k.Cs * xs + k.Ds * v.y;
    v.command = k.Cj * xj + k.Djz * v.z + k.Djr * reference;
    v.applied = v.command;
    for (std::size_t c = 0; c < controls.size(); ++c) {
      const ControlLimit& limit = aircraft.controls[controls[c]];
      const double u0 = trim.u[controls[c]];
      // Exactly the command unless beyond a limit (u0 + c - u0 would round).
      if (u0 + v.command(c) < limit.min) v.applied(c) = limit.min - u0;
      if (u0 + v.command(c) > limit.max) v.applied(c) = limit.max - u0;
    }
    return v;
  }

  void Rhs(double, const double* x, double* x_dot) const {
    const Eigen::Map<const Eigen::VectorXd> xs(x + kNumStates, ns());
    const Eigen::Map<const Eigen::VectorXd> xj(x + kNumStates + ns(), nj());
    const Values v = Evaluate(x);
    Eigen::Map<Eigen::VectorXd>(x_dot + kNumStates, ns()) = k.As * xs + k.Bs * v.y;
    Eigen::Map<Eigen::VectorXd> xj_dot(x_dot + kNumStates + ns(), nj());
    xj_dot = k.Aj * xj + k.Bjz * v.z + k.Bjr * reference;
    // Clamping anti-windup: no integration while saturated and the error pushes further out
    // (a branch: the derivative there is one-sided).
    for (const auto& [state, control] : k.integrals) {
      const double excess = v.command(control) - v.applied(control);
      if (excess != 0.0 && k.Cj(control, state) * xj_dot(state) * excess > 0.0) xj_dot(state) = 0.0;
    }
    ControlVector<double> u = trim.u;
    for (std::size_t c = 0; c < controls.size(); ++c) u[controls[c]] += v.applied(c);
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

SpecRun SimulateLoopSpec(const Aircraft& aircraft, const TrimResult& trim, const LoopSpec& spec,
                         const SimulationOptions& options) {
  if (!aircraft.aerodynamics)
    throw InputError(aircraft.name + ": the nonlinear closed loop needs an `aerodynamics` block");
  if (!(options.duration > 0.0) || !std::isfinite(options.duration))
    throw InputError("SimulationOptions::duration must be > 0 s");
  for (const std::string& y : spec.outputs) (void)MeasuredSignal(trim.x, trim.x, {{y, 1.0}});
  const detail::SpecStages k = detail::MakeSpecStages(spec);
  SpecOde ode{aircraft, trim, spec, k, {}, Eigen::VectorXd::Zero(spec.feedback.size())};
  for (const std::string& c : spec.controls) {
    const std::optional<int> index = ControlIndexOf(c);
    if (!index) throw InputError("LoopSpec::controls: unknown control '" + c + "'");
    ode.controls.push_back(*index);
  }
  for (std::size_t i = 0; i < spec.step.size() && i < spec.feedback.size(); ++i)
    ode.reference(i) = spec.step[i];

  Eigen::VectorXd x0 = Eigen::VectorXd::Zero(ode.Size());
  x0.head<kNumStates>() = trim.x;
  const IntegrationSpan span{0.0, options.duration, options.rate, {}};
  IntegratorOptions integrator = options.integrator;
  integrator.jacobian = JacobianSource::kDifferenceQuotient;
  const IntegrationResult run = Integrate(ode, x0, span, integrator);

  SpecRun out;
  SimulationResult& sim = out.simulation;
  sim.reference_altitude = trim.environment.reference_altitude;
  sim.stats = run.stats;
  sim.t_end = run.t_end;
  if (run.stop_event >= 0) sim.stop_reason = kValidityReasons[run.stop_event];
  sim.trajectory.size = kNumStates;
  sim.trajectory.t = run.trajectory.t;
  out.outputs.resize(spec.outputs.size());
  out.commands.resize(spec.controls.size());
  for (std::size_t s = 0; s < run.trajectory.t.size(); ++s) {
    const Eigen::VectorXd x = run.trajectory.State(s);
    if (!sim.stop_reason && !x.allFinite()) sim.stop_reason = "the state is not finite";
    sim.trajectory.x.insert(sim.trajectory.x.end(), x.data(), x.data() + kNumStates);
    const SpecOde::Values v = ode.Evaluate(x.data());
    ControlVector<double> u = trim.u;
    for (std::size_t c = 0; c < ode.controls.size(); ++c) {
      u[ode.controls[c]] += v.applied(c);
      out.commands[c].push_back(v.command(c));
    }
    sim.controls.push_back(u);
    for (std::size_t i = 0; i < spec.outputs.size(); ++i) out.outputs[i].push_back(v.y(i));
    out.saturated.push_back(v.command != v.applied);
  }
  return out;
}

}  // namespace flightsim
