// flightsim loop --nonlinear: the PID loop closed around the nonlinear model in CVODE.
#include <fmt/format.h>

#include <cmath>
#include <iostream>

#include "flightsim/errors.hpp"
#include "flightsim/loop_simulation.hpp"
#include "loop_pid.hpp"
#include "output_file.hpp"
#include "response.hpp"
#include "units.hpp"

namespace flightsim::cli {

namespace {

// What the nonlinear run's --disturbance is, as the table names it ("gust w_g", ...).
std::string DisturbanceName(const LoopOptions& o) {
  if (o.disturbance == "gust")
    return o.input == "aileron" || o.input == "rudder" ? "gust v_g" : "gust w_g";
  return o.disturbance == "noise" ? "sensor bias" : o.input;
}

}  // namespace

void RunNonlinearLoop(const LoopOptions& o, const Case& c, const TrimResult& trim,
                      const Measure& measure, const std::string& signal, const LoopUnit& typed) {
  const LoopUnit unit = InTable(typed);
  SimulationOptions sim;
  sim.duration = o.duration;
  sim.rate = o.rate;
  ClosedLoopInputs inputs;
  inputs.sensor_x = o.sensor_x.value_or(0);
  std::optional<DisturbanceStepSize> disturbance;
  if (o.disturbance.empty()) {
    inputs.reference = o.reference / typed.scale;
  } else {
    disturbance = DisturbanceOf(o, typed);
    double& step = disturbance->input == kGustInput    ? inputs.gust
                   : disturbance->input == kNoiseInput ? inputs.noise
                                                       : inputs.input_disturbance;
    step = disturbance->si;
  }
  const ClosedLoopRun run =
      SimulateClosedLoop(c.aircraft, trim, o.input, measure, o.design, inputs, sim);
  const std::optional<RegulatorFigures> figures =
      disturbance ? NonlinearRegulatorFigures(run) : std::nullopt;
  std::vector<double> saturated;
  for (bool b : run.saturated) saturated.push_back(b ? 1.0 : 0.0);
  if (!o.csv.empty())
    WriteFileAtomically(o.csv, ResponseCsv(run.simulation, {{"reference", run.reference},
                                                            {"measured", run.measured},
                                                            {"command", run.command},
                                                            {"integral", run.integral},
                                                            {"saturated", saturated}}));
  const std::vector<double>& t = run.simulation.trajectory.t;
  if (!o.plot.empty()) {
    Plot plot;
    plot.title = c.aircraft.name + ": nonlinear closed loop";
    plot.columns = 2;
    PlotPanel y{"measured signal y and reference r (" + unit.name + ")",
                "t (s)",
                "y, r (" + unit.name + ")",
                false,
                {}};
    PlotSeries ys{"y", t, run.measured, false}, rs{"r", t, run.reference, true};
    for (double& v : ys.y) v *= unit.scale;
    for (double& v : rs.y) v *= unit.scale;
    y.series = {ys, rs};
    const std::string u_unit = o.input == "throttle" ? "0..1" : "deg";
    PlotPanel u{"control " + o.input + " (" + u_unit + ")",
                "t (s)",
                o.input + " (" + u_unit + ")",
                false,
                {}};
    const int ci = *ControlIndexOf(o.input);
    PlotSeries us{o.input, t, {}, false};
    for (const ControlVector<double>& cv : run.simulation.controls)
      us.y.push_back(cv[ci] * (ci == kThrottle ? 1.0 : 1.0 / kDegToRad));
    u.series = {us};
    plot.panels = {y, u};
    DrawPlot(plot, o.plot);
  }
  const std::size_t last = t.size() - 1;
  if (o.common.json) {
    JsonWriter json;
    json.BeginObject().Field("input", o.input).Field("model", "nonlinear");
    json.Field("duration", run.simulation.t_end).Field("reference", inputs.reference);
    json.Field("final_measured", run.measured[last]);
    double peak = 0;
    for (double v : run.measured) peak = std::abs(v) > std::abs(peak) ? v : peak;
    json.Field("peak_measured", peak);
    std::size_t n_sat = 0;
    for (bool b : run.saturated) n_sat += b;
    json.Field("saturated_samples", static_cast<double>(n_sat));
    json.Field("completed", !run.simulation.stop_reason);
    if (disturbance) {
      json.Key("disturbance").BeginObject().Field("kind", o.disturbance);
      json.Field("amplitude", o.disturbance_amplitude).Field("unit", disturbance->unit);
      RegulatorJson(json, figures);
      json.EndObject();
    }
    json.EndObject();
    std::cout << json.str() << "\n";
  } else if (o.csv != "-" && o.plot != "-") {
    std::size_t n_sat = 0;
    for (bool b : run.saturated) n_sat += b;
    if (disturbance) {
      const Shown amplitude =
          InTableUnits(o.disturbance_amplitude, disturbance->unit, ImperialSpeed::kFootPerSecond);
      std::cout << fmt::format(
          "nonlinear  closed loop {:g} s from trim, {} {:g} {} step, no reference: {}, {} of {} "
          "samples at a control limit\n",
          run.simulation.t_end, DisturbanceName(o), amplitude.value, amplitude.unit,
          figures ? RegulatorText(*figures, signal, unit) : std::string("no response"), n_sat,
          t.size());
    } else {
      std::cout << fmt::format(
          "nonlinear  closed loop {:g} s from trim, reference {:g} {}: final y {:.4f} {}, "
          "{} of {} samples at a control limit\n",
          run.simulation.t_end,
          InTableUnits(o.reference, typed.name, ImperialSpeed::kFootPerSecond).value, unit.name,
          run.measured[last] * unit.scale, unit.name, n_sat, t.size());
    }
  }
  if (run.simulation.stop_reason)
    throw NoSolutionError(
        fmt::format("the closed loop left the model's validity at t = {:.4g} s: {}",
                    run.simulation.t_end, *run.simulation.stop_reason));
}
}  // namespace flightsim::cli
