// The nonlinear SISO closed loop: the loop's compensator as the controller of the closed-loop
// core (loop_simulation_core.hpp), and the signals it measures.
#include "flightsim/loop_simulation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "flightsim/dynamics.hpp"
#include "flightsim/errors.hpp"
#include "flightsim/inputs.hpp"
#include "loop_simulation_core.hpp"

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

// The SISO compensator (loop.hpp) as the closed-loop core's controller, the reference held.
class SisoController final : public detail::LoopController {
 public:
  SisoController(const Compensator& k, double reference) : k_(k), reference_(reference) {}
  int NumStates() const override { return static_cast<int>(k_.A.rows()); }
  Eigen::VectorXd Commands(const double* x, const Eigen::VectorXd& m) const override {
    const Eigen::Map<const Eigen::VectorXd> xk(x, NumStates());
    return Eigen::VectorXd::Constant(
        1, k_.command_C.dot(xk) + k_.command_D(0) * m(0) + k_.command_D(1) * reference_);
  }
  void Derivative(const double* x, const Eigen::VectorXd& m, double* x_dot) const override {
    const Eigen::Map<const Eigen::VectorXd> xk(x, NumStates());
    Eigen::Map<Eigen::VectorXd>(x_dot, NumStates()) =
        k_.A * xk + k_.B.col(0) * m(0) + k_.B.col(1) * reference_;
  }
  bool FeedsThrough(int, int) const override { return k_.command_D(0) != 0.0; }

 private:
  const Compensator& k_;
  double reference_;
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
                                 const LoopDesign& design, const ClosedLoopInputs& inputs,
                                 const SimulationOptions& options) {
  detail::CheckClosedLoopRun(aircraft, options);
  for (const auto& [field, v] : {std::pair<const char*, double>{"reference", inputs.reference},
                                 {"noise", inputs.noise},
                                 {"gust", inputs.gust},
                                 {"input_disturbance", inputs.input_disturbance}})
    if (!std::isfinite(v))
      throw InputError(std::string("SimulateClosedLoop(") + field + ") must be finite");
  const std::optional<int> control = ControlIndexOf(input);
  if (!control)
    throw InputError("SimulateClosedLoop(input): unknown control '" + input +
                     "'; legal: elevator, throttle, aileron, rudder");
  for (const auto& m : measure) detail::CheckMeasuredSignal(m.first, "SimulateClosedLoop(measure)");
  const Compensator k = MakeCompensator(design);
  const SisoController controller(k, inputs.reference);
  detail::ClosedLoopSetup setup;
  setup.measured = {measure};
  setup.sensor_x = inputs.sensor_x;
  setup.controls = {*control};
  if (k.integral_state >= 0)
    setup.integrals.push_back({k.integral_state, 0, k.command_C(k.integral_state)});
  if (k.actuator_state >= 0) setup.actuators.push_back({k.actuator_state, 0, k.actuator_lag});
  setup.noise = Eigen::VectorXd::Constant(1, inputs.noise);
  setup.input_disturbance = Eigen::VectorXd::Constant(1, inputs.input_disturbance);
  const bool lateral = *control == kAileron || *control == kRudder;
  setup.gust = lateral ? Eigen::Vector3d(0, inputs.gust, 0) : Eigen::Vector3d(0, 0, inputs.gust);
  const detail::ClosedLoopSamples run =
      detail::RunClosedLoop(aircraft, trim, controller, setup, options);

  ClosedLoopRun out;
  out.simulation = run.simulation;
  for (std::size_t s = 0; s < run.measured.size(); ++s) {
    out.reference.push_back(inputs.reference);
    out.measured.push_back(run.measured[s](0));
    out.command.push_back(run.command[s](0));
    out.saturated.push_back(run.command[s](0) != run.applied[s](0));
    out.integral.push_back(k.integral_state >= 0 ? run.controller[s](k.integral_state) : 0.0);
  }
  return out;
}

ClosedLoopRun SimulateClosedLoop(const Aircraft& aircraft, const TrimResult& trim,
                                 const std::string& input,
                                 const std::vector<std::pair<std::string, double>>& measure,
                                 const LoopDesign& design, double reference,
                                 const SimulationOptions& options) {
  ClosedLoopInputs inputs;
  inputs.reference = reference;
  return SimulateClosedLoop(aircraft, trim, input, measure, design, inputs, options);
}

std::optional<RegulatorFigures> NonlinearRegulatorFigures(const ClosedLoopRun& run) {
  if (run.measured.empty()) return std::nullopt;
  const TimeResponse y{run.simulation.trajectory.t, run.measured};
  const RegulatorFigures f = ComputeRegulatorFigures(y, run.measured.back());
  if (f.peak == 0.0) return std::nullopt;
  return f;
}

}  // namespace flightsim
