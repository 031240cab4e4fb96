// flightsim loop: one feedback loop with a PID controller (notes ch. 7): closed-loop poles,
// margins, Nyquist criterion, Nyquist/Nichols data and pictures, linear step to a reference,
// and the nonlinear closed loop in CVODE.
#include "flightsim/loop.hpp"

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <memory>
#include <optional>

#include "cli.hpp"
#include "commands.hpp"
#include "flightsim/analysis.hpp"
#include "flightsim/analysis_signals.hpp"
#include "flightsim/errors.hpp"
#include "flightsim/loop_simulation.hpp"
#include "flightsim/number_text.hpp"
#include "flightsim/output_signals.hpp"
#include "flightsim/root_locus.hpp"
#include "linear_block.hpp"
#include "loop_json.hpp"
#include "loop_locus.hpp"
#include "loop_pid.hpp"
#include "loop_spec.hpp"
#include "output_file.hpp"
#include "plot.hpp"
#include "plot_charts.hpp"
#include "range.hpp"
#include "response.hpp"
#include "units.hpp"

namespace flightsim::cli {

namespace {

// --locus KMIN:KMAX[:N] (N default 101).
void RunLocus(const LoopOptions& o, const Case& c, const LoopPlant& plant) {
  const std::optional<std::vector<double>> v = SplitRange(o.locus);
  if (!v || v->size() < 2 || v->size() > 3 || (v->size() == 3 && ((*v)[2] != std::floor((*v)[2]))))
    throw InputError("--locus: expected KMIN:KMAX[:N] (N a whole number of gains), got '" +
                     o.locus + "'");
  const double kmin = (*v)[0], kmax = (*v)[1];
  const double n = v->size() == 3 ? (*v)[2] : 101.0;
  if (!(kmin < kmax) || !std::isfinite(kmin) || !std::isfinite(kmax) ||
      std::max(std::abs(kmin), std::abs(kmax)) > kMaxLoopGain)
    throw InputError(fmt::format("--locus: needs finite KMIN < KMAX within +-{:g}, got '{}'",
                                 kMaxLoopGain, o.locus));
  if (!(n >= 2 && n <= kMaxRootLocusPoints))
    throw InputError(fmt::format("--locus: N must be 2 to {}, got {:g}", kMaxRootLocusPoints, n));
  const RootLocus locus = ComputeRootLocus(plant, o.design, kmin, kmax, static_cast<int>(n));
  if (!o.plot.empty()) PlotRootLocus(locus, c.aircraft.name, o.input, plant.block.output, o.plot);
  if (o.common.json)
    std::cout << RootLocusJson(locus, o.input, plant.block.output);
  else if (o.plot != "-")
    std::cout << c.aircraft.name + "\n" + RootLocusTable(locus);
}

}  // namespace

void AddLoopCommand(CLI::App& app) {
  auto o = std::make_shared<LoopOptions>();
  CLI::App* cmd = app.add_subcommand(
      "loop", "Closed loop with a PID controller: poles, margins, Nyquist/Nichols, responses");
  AddCommonOptions(cmd, o->common);
  AddTrimOptions(cmd, o->trim);
  // --input and --pid are required unless --spec is given (checked in the callback).
  auto* input = cmd->add_option("--input", o->input,
                                "Control the loop drives: elevator, throttle, aileron, rudder");
  auto* out = cmd->add_option("--output", o->output,
                              "Measured signal: u, w, q, theta, alpha, V, nz, nz_sensor, altitude, "
                              "gamma (longitudinal); v, p, r, phi, psi, beta, ay (lateral)");
  auto* meas =
      cmd->add_option("--measure", o->measure,
                      "Measured combination SIGNAL=GAIN,... of one block (e.g. q=1,theta=0.5)");
  out->excludes(meas);
  cmd->add_option("--sensor-x", o->sensor_x,
                  "Body x of the nz_sensor signal, m ahead of the centre of mass (default 0)");
  auto* pid =
      cmd->add_option("--pid", o->pid,
                      "KP,KI,KD: J(s) = KI/s + KP + KD s/(tau_d s + 1), SI per rad of error")
          ->delimiter(',')
          ->expected(3);
  // The --spec and --locus tables print no dimensional value in a unit --units would change.
  CLI::Option* units = AddUnitsOption(cmd);
  cmd->add_option("--spec", o->spec,
                  "General loop of a spec file (docs/cli/loop-spec.md) instead of --input/--pid")
      ->excludes(units)
      ->excludes(input)
      ->excludes(pid)
      ->excludes(out)
      ->excludes(meas);
  cmd->add_option("--derivative-filter", o->design.derivative_filter,
                  "tau_d of the derivative filter s/(tau_d s + 1), s (default 0.01)");
  const std::map<std::string, LoopAction> actions{{"error", LoopAction::kError},
                                                  {"measurement", LoopAction::kMeasurement}};
  cmd->add_option("--derivative-on", o->design.derivative_on,
                  "Signal of the KD term: error (e = r - z, default) or measurement (-z: no "
                  "kick on a reference step)")
      ->transform(CLI::CheckedTransformer(actions));
  cmd->add_option("--proportional-on", o->design.proportional_on,
                  "Signal of the KP term: error (default) or measurement (-z; needs KI != 0)")
      ->transform(CLI::CheckedTransformer(actions));
  cmd->add_option("--sensor-gain", o->design.sensor_gain, "Sensor gain k_s (default 1)");
  cmd->add_option("--sensor-lag", o->design.sensor_lag, "Sensor lag tau_s, s (default 0: none)");
  cmd->add_option("--washout", o->design.washout,
                  "Washout s tau/(tau s + 1) on the measured signal, tau in s (default 0: none)");
  cmd->add_option("--actuator-lag", o->design.actuator_lag,
                  "Actuator lag 1/(tau s + 1), tau in s (default 0: none)");
  cmd->add_option("--sign", o->design.sign, "Feedback sign: -1 e = r - y (default), +1 e = r + y");
  auto* reference = cmd->add_option(
      "--reference", o->reference,
      "Reference step: deg (deg/s) for an angle (rate), m/s for u, w, V, v (default 1)");
  auto* disturbance =
      cmd->add_option("--disturbance", o->disturbance,
                      "Regulator view, no reference: the step response to a gust (m/s), noise "
                      "(a sensor bias, the measured unit) or input (at the control, deg; throttle "
                      "0..1)")
          ->check(CLI::IsMember({"gust", "noise", "input"}));
  cmd->add_option("--disturbance-amplitude", o->disturbance_amplitude,
                  "Size of the --disturbance step (default 1)")
      ->needs(disturbance);
  cmd->add_option("--wmin", o->wmin, "Lowest frequency of the Nyquist/Nichols data, rad/s (1e-3)");
  cmd->add_option("--wmax", o->wmax, "Highest frequency, rad/s (default 100)");
  cmd->add_option("--points", o->points, "Frequencies, log-spaced (default 200)");
  cmd->add_option("--csv", o->csv,
                  "CSV: frequency,re,im,magnitude_db,phase_deg (with --nonlinear: the time "
                  "history); - for stdout");
  cmd->add_option("--plot", o->plot,
                  "Nichols, Nyquist and step: FILE.svg, FILE.png or - (terminal)");
  disturbance->excludes(reference);
  auto* locus = cmd->add_option(
      "--locus", o->locus,
      "Root locus against the loop gain k (L = k L0): KMIN:KMAX[:N], N gains (default 101)");
  auto* nonlinear = cmd->add_flag(
      "--nonlinear", o->nonlinear,
      "Simulate the nonlinear closed loop from trim (CVODE, control limits, anti-windup)");
  locus->excludes(nonlinear)->excludes(disturbance)->excludes(reference)->excludes(units);
  cmd->add_option("--duration", o->duration, "Nonlinear run, s (default 30)");
  cmd->add_option("--rate", o->rate, "Nonlinear output samples per second, Hz (default 20)");
  cmd->callback([o, cmd] {
    if (!o->spec.empty()) {
      RejectFlagsWithoutEffect(*cmd, o->nonlinear);
      return RunLoopSpec(o->common, o->trim,
                         {o->spec, o->nonlinear, o->duration, o->rate, o->csv, o->plot});
    }
    if (o->input.empty()) throw CLI::RequiredError("--input");
    if (o->pid.empty()) throw CLI::RequiredError("--pid");
    if ((o->csv == "-") + (o->plot == "-") + o->common.json > 1)
      throw InputError("--csv -, --plot - and --json all write on stdout: choose one");
    if (o->output.empty() && o->measure.empty())
      throw InputError("--output or --measure: name the measured signal");
    o->design.kp = o->pid[0], o->design.ki = o->pid[1], o->design.kd = o->pid[2];
    const Measure measure = ParseMeasure(*o);
    const auto unit = UnitOf(measure);  // loop_pid.hpp's LoopUnit, not units.hpp's Unit
    const Case c = LoadCase(o->common, o->trim);
    const OperatingPoint op = OperatingPointOf(c, o->trim);
    if (o->nonlinear && !op.trim)
      throw InputError(c.aircraft.name + ": --nonlinear needs an `aerodynamics` block");
    // A state, alpha, V or beta: the decoupled body-axes blocks; an output signal (nz, ...):
    // the body-axes model's C and D rows (SignalLoopPlantAt).
    RequireKnownSignals(measure, o->output.empty() ? "--measure" : "--output");
    if (o->sensor_x && std::none_of(measure.begin(), measure.end(),
                                    [](const auto& m) { return m.first == "nz_sensor"; }))
      throw InputError("--sensor-x: places the nz_sensor output; measure nz_sensor");
    const LoopPlant plant = InFlagTerms([&] {
      return SignalLoopPlantAt(c.aircraft, op, o->input, measure, o->sensor_x.value_or(0));
    });
    if (!o->locus.empty()) {
      if (!o->csv.empty()) throw InputError("--csv: not written with --locus (use --json)");
      RunLocus(*o, c, plant);
      return;
    }
    if (o->nonlinear) {
      MakeCompensator(o->design);  // bad design flags fail before the run
      RunNonlinearLoop(*o, c, *op.trim, measure, plant.block.output, unit);
      return;
    }
    const LoopAnalysis a = AnalyzeLoop(plant, o->design);
    std::optional<ClosedLoopStep> step;
    std::optional<Regulator> regulator;
    if (o->disturbance.empty())
      step = ReferenceStep(a, o->reference / unit.scale);
    else
      regulator = MakeRegulator(*o, a, plant, unit);
    const LoopFrequencyData data = OpenLoopFrequencyData(a.open_loop_hessenberg, a.open_loop_tf,
                                                         LogSpace(o->wmin, o->wmax, o->points));
    if (!o->csv.empty()) WriteFileAtomically(o->csv, NyquistCsv(data));
    if (!o->plot.empty())
      DrawPlot(FrequencyPlot(c.aircraft.name + ": " + plant.block.output + " -> " + o->input,
                             OpenLoopFrequencyData(a.open_loop_hessenberg, a.open_loop_tf,
                                                   PlotFrequencies(o->wmin, o->wmax, o->points)),
                             a.margins,
                             TimePanel(step ? &*step : nullptr, regulator ? &*regulator : nullptr,
                                       InTable(unit))),
               o->plot);
    const ClosedLoopStep* step_ptr = step ? &*step : nullptr;
    const Regulator* regulator_ptr = regulator ? &*regulator : nullptr;
    if (o->common.json)
      WriteLoopJson(*o, a, plant, step_ptr, regulator_ptr, unit);
    else if (o->csv != "-" && o->plot != "-")
      WriteLoopTable(*o, c, a, plant, step_ptr, regulator_ptr, unit);
  });
}

}  // namespace flightsim::cli
