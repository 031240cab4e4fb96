// The nonlinear closed loop of a loop spec: its two controller stages (the feedback lags, then
// the PID elements) as the controller of the closed-loop core (loop_simulation_core.hpp).
#include <cmath>

#include "flightsim/errors.hpp"
#include "flightsim/inputs.hpp"
#include "flightsim/loop_simulation.hpp"
#include "flightsim/loop_spec.hpp"
#include "loop_simulation_core.hpp"
#include "loop_spec_stages.hpp"

namespace flightsim {
namespace {

// xs' = As xs + Bs m, z = Cs xs + Ds m; xj' = Aj xj + Bjz z + Bjr r, c = Cj xj + Djz z + Djr r,
// the controller's states [xs, xj], the reference held.
class SpecController final : public detail::LoopController {
 public:
  SpecController(const detail::SpecStages& k, Eigen::VectorXd reference)
      : k_(k), reference_(std::move(reference)) {}
  int ns() const { return static_cast<int>(k_.As.rows()); }
  int nj() const { return static_cast<int>(k_.Aj.rows()); }
  int NumStates() const override { return ns() + nj(); }
  Eigen::VectorXd Commands(const double* x, const Eigen::VectorXd& m) const override {
    const Eigen::Map<const Eigen::VectorXd> xj(x + ns(), nj());
    return k_.Cj * xj + k_.Djz * Feedback(x, m) + k_.Djr * reference_;
  }
  void Derivative(const double* x, const Eigen::VectorXd& m, double* x_dot) const override {
    const Eigen::Map<const Eigen::VectorXd> xs(x, ns());
    const Eigen::Map<const Eigen::VectorXd> xj(x + ns(), nj());
    Eigen::Map<Eigen::VectorXd>(x_dot, ns()) = k_.As * xs + k_.Bs * m;
    Eigen::Map<Eigen::VectorXd>(x_dot + ns(), nj()) =
        k_.Aj * xj + k_.Bjz * Feedback(x, m) + k_.Bjr * reference_;
  }
  bool FeedsThrough(int control, int measured) const override {
    return (k_.Djz.row(control) * k_.Ds.col(measured)).value() != 0.0;
  }

 private:
  Eigen::VectorXd Feedback(const double* x, const Eigen::VectorXd& m) const {
    const Eigen::Map<const Eigen::VectorXd> xs(x, ns());
    return k_.Cs * xs + k_.Ds * m;
  }
  const detail::SpecStages& k_;
  Eigen::VectorXd reference_;
};

}  // namespace

SpecRun SimulateLoopSpec(const Aircraft& aircraft, const TrimResult& trim, const LoopSpec& spec,
                         const SimulationOptions& options) {
  detail::CheckClosedLoopRun(aircraft, options);
  for (const std::string& y : spec.outputs) (void)MeasuredSignal(trim.x, trim.x, {{y, 1.0}});
  const detail::SpecStages k = detail::MakeSpecStages(spec);
  Eigen::VectorXd reference = Eigen::VectorXd::Zero(spec.feedback.size());
  for (std::size_t i = 0; i < spec.step.size() && i < spec.feedback.size(); ++i)
    reference(i) = spec.step[i];
  const SpecController controller(k, reference);
  detail::ClosedLoopSetup setup;
  for (const std::string& y : spec.outputs) setup.measured.push_back({{y, 1.0}});
  for (const std::string& c : spec.controls) {
    const std::optional<int> index = ControlIndexOf(c);
    if (!index) throw InputError("LoopSpec::controls: unknown control '" + c + "'");
    setup.controls.push_back(*index);
  }
  const int ns = controller.ns();
  for (const auto& [state, control] : k.integrals)
    setup.integrals.push_back({ns + state, control, k.Cj(control, state)});
  const detail::ClosedLoopSamples run =
      detail::RunClosedLoop(aircraft, trim, controller, setup, options);

  SpecRun out;
  out.simulation = run.simulation;
  out.outputs.resize(spec.outputs.size());
  out.commands.resize(spec.controls.size());
  for (std::size_t s = 0; s < run.measured.size(); ++s) {
    for (std::size_t c = 0; c < spec.controls.size(); ++c)
      out.commands[c].push_back(run.command[s](c));
    for (std::size_t i = 0; i < spec.outputs.size(); ++i)
      out.outputs[i].push_back(run.measured[s](i));
    out.saturated.push_back(run.command[s] != run.applied[s]);
  }
  return out;
}

}  // namespace flightsim
