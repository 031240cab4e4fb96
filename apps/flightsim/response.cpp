#include "response.hpp"

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <iostream>
#include <iterator>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>

#include "flightsim/analysis.hpp"
#include "flightsim/analysis_signals.hpp"
#include "flightsim/digits.hpp"
#include "flightsim/errors.hpp"
#include "flightsim/linear_model.hpp"
#include "flightsim/linearize.hpp"
#include "flightsim/response_signals.hpp"
#include "flightsim/sampling.hpp"
#include "flightsim/simulation.hpp"
#include "flightsim/trim.hpp"
#include "output_file.hpp"
#include "plot.hpp"
#include "units.hpp"

namespace flightsim::cli {
namespace {

// The runs of one response: the nonlinear model, the linear one (--linear), or both on the same
// time grid (--compare: RunResponse makes both end at the same time, so they have one grid).
struct Runs {
  std::optional<SimulationResult> nonlinear, linear;
  bool reference_only = false;  // a stability-derivatives file: no trim, its reference condition
  const SimulationResult& Main() const { return nonlinear ? *nonlinear : *linear; }
  bool Both() const { return nonlinear && linear; }
  std::size_t Size() const { return Main().trajectory.t.size(); }
};

// The CSV: the interface's columns of the main run, then under --compare the linear run's
// states, V, alpha, beta, altitude as lin_* columns; with --outputs the output signals nz,
// nz_sensor, gamma, ay of the main run after them (and lin_nz, ... under --compare).
std::string Csv(const Runs& runs, const std::vector<CsvColumn>& outputs) {
  std::vector<CsvColumn> extra;
  if (runs.Both())
    for (int i = 0; i < kResponseControls; ++i) {
      CsvColumn column{std::string("lin_") + kResponseSignalNames[i], {}};
      for (std::size_t k = 0; k < runs.Size(); ++k)
        column.values.push_back(ResponseSignalsAt(*runs.linear, k)[i]);
      extra.push_back(column);
    }
  extra.insert(extra.end(), outputs.begin(), outputs.end());
  return ResponseCsv(runs.Main(), extra);
}

// The --outputs columns: each run's output signals (ResponseOutputsOf), the main run's first,
// lin_* after under --compare.
std::vector<CsvColumn> OutputColumns(const ResponseOutputs& outputs, bool both) {
  std::vector<CsvColumn> columns;
  auto add = [&](const std::vector<ResponseOutputVector>& values, const std::string& prefix) {
    for (int i = 0; i < kNumResponseOutputs; ++i) {
      CsvColumn column{prefix + kResponseOutputNames[i], {}};
      for (const ResponseOutputVector& v : values) column.values.push_back(v[i]);
      columns.push_back(column);
    }
  };
  if (!outputs.nonlinear.empty()) add(outputs.nonlinear, "");
  if (!outputs.linear.empty()) add(outputs.linear, both ? "lin_" : "");
  return columns;
}

// Display scale and unit of each signal in the summary and the plot.
struct Display {
  double scale;
  std::string unit;
};
// A dimensional signal in the table units (--units): in imperial the airspeed V in kt, as trim
// prints it and as a pilot reads it; the velocity components u, v, w in ft/s, as the linear
// model's states (linearize, tf); altitude and x, y, z in ft.
Display InTable(const char* si_unit, ImperialSpeed speed = ImperialSpeed::kKnot) {
  const Shown shown = InTableUnits(1.0, si_unit, speed);
  return {shown.value, shown.unit};
}
Display DisplayOf(int signal) {
  if (signal >= kP && signal <= kR) return {1 / kDegToRad, "deg/s"};
  if ((signal >= kPhi && signal <= kPsi) || signal == kResponseAlpha || signal == kResponseBeta)
    return {1 / kDegToRad, "deg"};
  if (signal >= kResponseControls && signal != kResponseControls + kThrottle)
    return {1 / kDegToRad, "deg"};
  if (signal == kResponseControls + kThrottle) return {1, ""};
  if (signal >= kU && signal <= kW) return InTable("m/s", ImperialSpeed::kFootPerSecond);
  if (signal == kResponseAirspeed) return InTable("m/s");
  return InTable("m");
}

std::vector<int> MainSignals(bool lateral) {
  if (lateral) return {kResponseBeta, kPhi, kP, kR, kPsi};
  return {kTheta, kResponseAlpha, kQ, kResponseAirspeed, kResponseAltitude};
}

// The variables of the summary: the longitudinal ones, then the lateral ones.
std::vector<int> ShownSignals() {
  std::vector<int> shown = MainSignals(false);
  for (int i : MainSignals(true)) shown.push_back(i);
  return shown;
}

std::string StatsText(const IntegratorStats& s, const ResponseOptions& o, const char* run = "") {
  return fmt::format(
      "integration  {}CVODE {} (Newton, dense, exact Jacobian), rtol {:g}, atol {:g}: {} steps, "
      "{} RHS evaluations, {} Jacobian evaluations, {} error-test failures, {} restarts\n",
      run, s.method == IntegrationMethod::kAdams ? "Adams-Moulton" : "BDF", o.rtol, o.atol, s.steps,
      s.rhs_evaluations, s.jacobian_evaluations, s.error_test_failures, s.restarts);
}

std::string StatsText(const Runs& runs, const ResponseOptions& o) {
  if (!runs.Both()) return StatsText(runs.Main().stats, o);
  return StatsText(runs.nonlinear->stats, o, "nonlinear: ") +
         StatsText(runs.linear->stats, o, "linear:    ");
}

// Where the linear run departs from the nonlinear one: for a signal, the largest
// |linear - nonlinear| over the shared grid and its time, beside the nonlinear run's largest
// excursion from its initial (trim) value, the scale the difference is small against.
struct Difference {
  int signal = 0;
  double largest = 0, t = 0, excursion = 0;
};

std::vector<Difference> Differences(const Runs& runs) {
  std::vector<Difference> out;
  const ResponseSignalVector start = ResponseSignalsAt(*runs.nonlinear, 0);
  for (int i : ShownSignals()) {
    Difference d;
    d.signal = i;
    for (std::size_t k = 0; k < runs.Size(); ++k) {
      const double nl = ResponseSignalsAt(*runs.nonlinear, k)[i];
      const double diff = std::abs(ResponseSignalsAt(*runs.linear, k)[i] - nl);
      if (diff > d.largest) {
        d.largest = diff;
        d.t = runs.nonlinear->trajectory.t[k];
      }
      d.excursion = std::max(d.excursion, std::abs(nl - start[i]));
    }
    out.push_back(d);
  }
  return out;
}

std::string DifferencesText(const Runs& runs) {
  std::string s = fmt::format("linear vs nonlinear, largest |linear - nonlinear| over {:g} s\n",
                              runs.nonlinear->t_end);
  s += fmt::format("  {:<10} {:>14} {:>10} {:>20} {:>9}\n", "", "difference", "at t (s)",
                   "nonlinear excursion", "ratio");
  for (const Difference& d : Differences(runs)) {
    const Display disp = DisplayOf(d.signal);
    // Below 5e-10 in display units is rounding (a symmetric input on the lateral variables).
    auto negligible = [&](double v) { return std::abs(v * disp.scale) < 5e-10; };
    const bool none = negligible(d.largest);
    const std::string at = none ? "-" : fmt::format("{:.2f}", d.t);
    const std::string ratio = none || negligible(d.excursion)
                                  ? "-"
                                  : fmt::format("{:.3g} %", 100 * d.largest / d.excursion);
    s += fmt::format("  {:<10} {:14.6g} {:>10} {:20.6g} {:>9}  {}\n",
                     kResponseSignalNames[d.signal], none ? 0.0 : d.largest * disp.scale, at,
                     negligible(d.excursion) ? 0.0 : d.excursion * disp.scale, ratio, disp.unit);
  }
  return s;
}

void WriteStatsJson(JsonWriter& json, const IntegratorStats& s) {
  json.BeginObject()
      .Field("steps", static_cast<double>(s.steps))
      .Field("rhs_evaluations", static_cast<double>(s.rhs_evaluations))
      .Field("jacobian_evaluations", static_cast<double>(s.jacobian_evaluations))
      .Field("error_test_failures", static_cast<double>(s.error_test_failures))
      .Field("nonlinear_iterations", static_cast<double>(s.nonlinear_iterations))
      .Field("nonlinear_convergence_failures",
             static_cast<double>(s.nonlinear_convergence_failures))
      .Field("restarts", s.restarts)
      .Field("last_step", s.last_step)
      .Field("last_order", s.last_order)
      .Field("method", std::string(IntegrationMethodName(s.method)))
      .Field("stiffness_ratio", s.stiffness_ratio)
      .EndObject();
}

// Why the response ended early, or nothing when it ran its duration.
std::optional<std::string> StopMessage(const Runs& runs) {
  std::string s;
  for (const auto* run : {&runs.nonlinear, &runs.linear}) {
    if (!*run || !(*run)->stop_reason) continue;
    const std::string which = !runs.Both()             ? ""
                              : run == &runs.nonlinear ? "the nonlinear run "
                                                       : "the linear run ";
    s += fmt::format("{}{}left the model's validity at t = {:.4g} s: {}", s.empty() ? "" : "; ",
                     which, (*run)->t_end, *(*run)->stop_reason);
  }
  if (s.empty()) return std::nullopt;
  return runs.Both() ? s + " (the comparison ends there)" : s;
}

const char* ModelName(const Runs& runs) {
  if (runs.Both()) return "compare";
  return runs.nonlinear ? "nonlinear" : "linear";
}

// The one line that says where the output rate came from when --rate was not given.
std::string SamplingText(const SampleRate& s) {
  if (s.time == 0)
    return fmt::format("sampling   {:g} Hz (no --rate; the model has no mode faster than that)\n",
                       s.rate);
  const std::string lambda =
      s.eigenvalue.imag() == 0.0
          ? fmt::format("{:.4g} 1/s", s.eigenvalue.real())
          : fmt::format("{:.4g} {} {:.4g}i 1/s", s.eigenvalue.real(),
                        s.eigenvalue.imag() < 0 ? "-" : "+", std::abs(s.eigenvalue.imag()));
  return fmt::format(
      "sampling   {:g} Hz (no --rate): {:g} samples in the {} mode's {} {:.4g} s (lambda {}){}\n",
      s.rate, kSamplesPerFastestTime, s.mode, s.period ? "period" : "time constant", s.time, lambda,
      s.capped                      ? fmt::format(", capped at {:g} Hz", kMaxAutomaticRate)
      : s.rate == kMinAutomaticRate ? fmt::format(", at least {:g} Hz", kMinAutomaticRate)
                                    : "");
}

// A signal's min and max with their times: from CVODE's dense output (SimulationResult::
// extremes, for the states, V, alpha, beta, altitude) when the run has them, else over the
// sampled rows.
SignalExtremes ExtremesOf(const SimulationResult& r, int signal) {
  if (signal < kNumExtremeSignals && !r.extremes.empty()) return r.extremes[signal];
  SignalExtremes e;
  for (std::size_t k = 0; k < r.trajectory.t.size(); ++k) {
    const double v = ResponseSignalsAt(r, k)[signal], t = r.trajectory.t[k];
    if (k == 0 || v < e.min) e.min = v, e.t_min = t;
    if (k == 0 || v > e.max) e.max = v, e.t_max = t;
  }
  return e;
}

std::string Summary(const Case& c, const TrimResult& trim, const ResponseInput& input,
                    const Runs& runs, const ResponseOptions& o, double rate,
                    const std::optional<SampleRate>& sampling) {
  const SimulationResult& r = runs.Main();
  std::string s = c.aircraft.name + "\n" + ConditionText(trim.condition);
  s += runs.reference_only ? fmt::format(
                                 "reference  stability derivatives, stability axes, theta0 "
                                 "{:.4f} deg; controls are increments from the trim\n",
                                 trim.theta / kDegToRad)
                           : TrimText(trim);
  const char* model = runs.Both()      ? "nonlinear and linearized models"
                      : runs.nonlinear ? "nonlinear model"
                                       : "linearized model";
  const std::size_t last = runs.Size() - 1;
  s += fmt::format("response   {} ({}), {:g} s at {:g} Hz\n", input.description, model,
                   r.trajectory.t[last], rate);
  if (sampling) s += SamplingText(*sampling);
  if (const std::optional<std::string> stop = StopMessage(runs)) s += "stopped    " + *stop + "\n";
  const ResponseSignalVector fin = ResponseSignalsAt(r, last);
  s += fmt::format(
      "final      t {:.2f} s, V {}, alpha {:.4f} deg, theta {:.4f} deg, altitude {}{}\n",
      r.trajectory.t[last], TableValue(fin[kResponseAirspeed], "m/s", 3),
      fin[kResponseAlpha] / kDegToRad, fin[kTheta] / kDegToRad,
      TableValue(fin[kResponseAltitude], "m", 2), runs.Both() ? " (nonlinear)" : "");
  s += fmt::format("  {:<10} {:>14} {:>9} {:>14} {:>9} {:>14}\n", "", "min", "at t (s)", "max",
                   "at t (s)", "final");
  for (int i : ShownSignals()) {
    const SignalExtremes e = ExtremesOf(r, i);
    const Display d = DisplayOf(i);
    auto show = [](double v) { return std::abs(v) < 5e-10 ? 0.0 : v; };
    // A signal that did not move (rounding only) has no time of its extremes.
    const bool still = std::abs((e.max - e.min) * d.scale) < 5e-10;
    auto at = [still](double t) { return still ? std::string("-") : fmt::format("{:.3f}", t); };
    s += fmt::format("  {:<10} {:14.6g} {:>9} {:14.6g} {:>9} {:14.6g}  {}\n",
                     kResponseSignalNames[i], show(e.min * d.scale), at(e.t_min),
                     show(e.max * d.scale), at(e.t_max), show(fin[i] * d.scale), d.unit);
  }
  if (runs.Both()) s += DifferencesText(runs);
  return s + StatsText(runs, o);
}

// "extremes": {"x": {"min", "t_min", "max", "t_max"}, ...} of the states, V, alpha, beta and
// altitude from CVODE's dense output (SI, rad); nothing when the run has none.
void WriteExtremesJson(JsonWriter& json, const SimulationResult& r) {
  if (r.extremes.empty()) return;
  json.Key("extremes").BeginObject();
  for (int i = 0; i < kNumExtremeSignals; ++i) {
    const SignalExtremes& e = r.extremes[i];
    json.Key(kResponseSignalNames[i]).BeginObject().Field("min", e.min).Field("t_min", e.t_min);
    json.Field("max", e.max).Field("t_max", e.t_max).EndObject();
  }
  json.EndObject();
}

void WriteFinalJson(JsonWriter& json, const SimulationResult& r, std::size_t last) {
  const ResponseSignalVector fin = ResponseSignalsAt(r, last);
  json.BeginObject().Field("t", r.trajectory.t[last]);
  for (int i = 0; i < kNumResponseSignals; ++i) json.Field(kResponseSignalNames[i], fin[i]);
  json.EndObject();
}

std::string Json(const Case& c, const TrimResult& trim, const ResponseInput& input,
                 const Runs& runs, double rate) {
  const SimulationResult& r = runs.Main();
  const std::size_t last = runs.Size() - 1;
  const double t_end = r.trajectory.t[last];
  JsonWriter json;
  BeginCaseJson(json, c.aircraft.name, trim.condition, trim);
  json.Key("input").BeginObject().Field("kind", input.kind).Field("description", input.description);
  json.EndObject();
  json.Field("model", ModelName(runs)).Field("rate", rate).Field("duration", t_end);
  const std::optional<std::string> stop = StopMessage(runs);
  json.Key("stop").BeginObject().Field("completed", !stop);
  json.Field("time", t_end);
  if (stop && !runs.Both())
    json.Field("reason", *r.stop_reason);
  else if (stop)
    json.Field("reason", *stop);
  else
    json.Key("reason").Null();
  json.EndObject();
  json.Key("final");
  WriteFinalJson(json, r, last);
  json.Key("stats");
  WriteStatsJson(json, r.stats);
  if (runs.Both()) {
    json.Key("linear").BeginObject().Key("final");
    WriteFinalJson(json, *runs.linear, last);
    json.Key("stats");
    WriteStatsJson(json, runs.linear->stats);
    WriteExtremesJson(json, *runs.linear);
    json.EndObject().Key("differences").BeginObject();
    for (const Difference& d : Differences(runs)) {
      json.Key(kResponseSignalNames[d.signal])
          .BeginObject()
          .Field("largest", d.largest)
          .Field("t", d.t);
      json.Field("excursion", d.excursion).EndObject();
    }
    json.EndObject();
  }
  WriteExtremesJson(json, r);
  json.EndObject();
  return json.str() + "\n";
}

// A signal's name on the plot: "pitch angle θ (deg)" as the panel title, "θ (deg)" on its axis.
struct PlotName {
  const char* name;
  const char* symbol;
};
PlotName PlotNameOf(int signal) {
  switch (signal) {
    case kTheta:
      return {"pitch angle", "θ"};
    case kResponseAlpha:
      return {"angle of attack", "α"};
    case kQ:
      return {"pitch rate", "q"};
    case kResponseAirspeed:
      return {"airspeed", "V"};
    case kResponseAltitude:
      return {"altitude", "h"};
    case kResponseBeta:
      return {"sideslip angle", "β"};
    case kPhi:
      return {"bank angle", "φ"};
    case kP:
      return {"roll rate", "p"};
    case kR:
      return {"yaw rate", "r"};
    case kPsi:
      return {"heading", "ψ"};
    default:
      return {kResponseSignalNames[signal], kResponseSignalNames[signal]};
  }
}

std::string WithUnit(const std::string& text, const std::string& unit) {
  return unit.empty() ? text : text + " (" + unit + ")";
}

// One quantity of the input history from t = 0 to `t_end`: the trim, then the history's own
// rows (jumps drawn as jumps) between its values at both ends. `value` reads it from the controls
// (increments from trim) and the wind.
template <class Value>
PlotSeries HistorySeries(const std::string& label, const InputHistory& history, double t_end,
                         Value value) {
  PlotSeries series{label, {}, {}};
  auto add = [&](double t, const ControlVector<double>& controls, const Eigen::Vector3d& wind) {
    series.x.push_back(t);
    series.y.push_back(value(controls, wind));
  };
  const InputValue first = history.At(0.0), last = history.At(t_end);
  add(0.0, ControlVector<double>::Zero(), first.wind_E);  // the trim: a step at t = 0 shows
  add(0.0, first.controls, first.wind_E);
  for (const InputRow& row : history.rows())
    if (row.t > 0.0 && row.t < t_end) add(row.t, row.controls, row.wind_E);
  add(t_end, last.controls, last.wind_E);
  return series;
}

// The controls moved, as deviations from the trim.
PlotPanel ControlPanel(const ResponseInput& input, double t_end, const std::vector<int>& controls) {
  PlotPanel in;
  bool angles = false, throttle = false;
  for (int k : controls) (k == kThrottle ? throttle : angles) = true;
  const char* unit = angles && throttle ? "deg; throttle 0..1" : angles ? "deg" : "0..1";
  in.title = WithUnit("control deviation from trim", unit);
  in.x_label = "t (s)";
  in.y_label = WithUnit(controls.size() == 1 ? std::string("Δ ") + kControlNames[controls[0]]
                                             : std::string("Δ control"),
                        unit);
  for (int k : controls) {
    const double scale = DisplayOf(kResponseControls + k).scale;
    in.series.push_back(HistorySeries(
        kControlNames[k], input.history, t_end,
        [&](const ControlVector<double>& u, const Eigen::Vector3d&) { return u[k] * scale; }));
  }
  return in;
}

// The gust: the wind's change from its value at t = 0, per earth axis that changes.
std::optional<PlotPanel> GustPanel(const ResponseInput& input, double t_end) {
  const Eigen::Vector3d start = input.history.At(0.0).wind_E;
  static const char* kAxes[] = {"x (north)", "y (east)", "z (down)"};
  PlotPanel gust{"gust: wind change from t = 0 (m/s)", "t (s)", "wind (m/s)", false, {}};
  for (int a = 0; a < 3; ++a) {
    PlotSeries series = HistorySeries(
        kAxes[a], input.history, t_end,
        [&](const ControlVector<double>&, const Eigen::Vector3d& w) { return w[a] - start[a]; });
    if (std::any_of(series.y.begin(), series.y.end(), [](double y) { return y != 0.0; }))
      gust.series.push_back(series);
  }
  if (gust.series.empty()) return std::nullopt;
  if (gust.series.size() == 1) gust.y_label = "wind " + gust.series[0].label + " (m/s)";
  return gust;
}

Plot ResponsePlot(const Case& c, const TrimResult& trim, const ResponseInput& input,
                  const Runs& runs) {
  const SimulationResult& r = runs.Main();
  Plot plot;
  plot.title = c.aircraft.name + ": " + input.description;
  if (runs.Both()) plot.title += ", nonlinear and linearized models";
  plot.condition =
      PlotConditionText(trim.condition.altitude, trim.condition.speed, trim.condition.mach);
  plot.columns = 2;
  std::vector<int> signals = MainSignals(input.lateral);
  std::vector<int> controls;
  for (int k = 0; k < kNumControls; ++k)
    if (input.plot_control.empty() ? true : input.plot_control == kControlNames[k]) {
      bool used = false;
      for (const InputRow& row : input.history.rows()) used = used || row.controls[k] != 0.0;
      if (used) controls.push_back(k);
    }
  for (int i : signals) {
    PlotPanel panel;
    const Display d = DisplayOf(i);
    const PlotName name = PlotNameOf(i);
    panel.title = WithUnit(std::string(name.name) + " " + name.symbol, d.unit);
    panel.x_label = "t (s)";
    panel.y_label = WithUnit(name.symbol, d.unit);
    for (const auto* run : {&runs.nonlinear, &runs.linear}) {
      if (!*run) continue;
      PlotSeries series;
      series.label = run == &runs.nonlinear ? "nonlinear" : "linear";
      series.dashed = run == &runs.linear;
      for (std::size_t k = 0; k < runs.Size(); ++k) {
        series.x.push_back((*run)->trajectory.t[k]);
        series.y.push_back(ResponseSignalsAt(**run, k)[i] * d.scale);
      }
      panel.series.push_back(series);
    }
    plot.panels.push_back(panel);
  }
  if (!controls.empty()) plot.panels.push_back(ControlPanel(input, r.t_end, controls));
  if (std::optional<PlotPanel> gust = GustPanel(input, r.t_end)) plot.panels.push_back(*gust);
  return plot;
}

}  // namespace

std::string ResponseCsv(const SimulationResult& r, const std::vector<CsvColumn>& extra) {
  std::string out = "t";
  for (const char* name : kResponseSignalNames) out.append(",").append(name);
  for (const CsvColumn& c : extra) out.append(",").append(c.name);
  out += '\n';
  // Room reserved for the longest rows, not filled (a resize would zero and fault in all of it
  // before a byte is written): each row is written in place into a buffer with room for its
  // longest numbers (and the words WriteDigits stores past the last), then appended, so only
  // what the CSV takes is ever touched.
  const std::size_t columns = 1 + kNumResponseSignals + extra.size(),
                    longest_row = columns * (MaxDigitsChars(10) + 1);
  out.reserve(out.size() + r.trajectory.t.size() * longest_row);
  std::vector<char> row(longest_row + kDigitsRoom);
  for (std::size_t k = 0; k < r.trajectory.t.size(); ++k) {
    char* p = row.data();
    const auto column = [&p](double v) {
      *p++ = ',';
      p = WriteDigits(p, v == 0.0 ? 0.0 : v, 10);  // -0 prints as 0
    };
    p = WriteDigits(p, r.trajectory.t[k], 10);
    for (double v : ResponseSignalsAt(r, k)) column(v);
    for (const CsvColumn& c : extra) column(c.values[k]);
    *p++ = '\n';
    out.append(row.data(), p);
  }
  return out;
}

void AddResponseOptions(CLI::App* cmd, ResponseOptions& o) {
  AddCommonOptions(cmd, o.common);
  AddTrimOptions(cmd, o.trim);
  AddUnitsOption(cmd);
  cmd->add_option("--duration", o.duration, "Simulated time, s");
  cmd->add_option("--rate", o.rate,
                  "Output samples per second, Hz (default: 20 in the fastest mode's time "
                  "constant or period, 10 to 1000 Hz)");
  cmd->add_option("--rtol", o.rtol, "CVODE relative tolerance (default 1e-8)");
  cmd->add_option("--atol", o.atol, "CVODE absolute tolerance, every state (default 1e-8)");
  cmd->add_option("--method", o.method,
                  "CVODE's method: auto (the default: Adams-Moulton, or BDF where the Jacobian at "
                  "the start is stiff), adams or bdf")
      ->check(CLI::IsMember({"auto", "adams", "bdf"}));
  cmd->add_option("--wind", o.wind, "Constant wind X,Y,Z, m/s, earth axes (z down)")
      ->delimiter(',')
      ->expected(3);
  cmd->add_option("--csv", o.csv, "Write the time history as CSV (- for stdout)");
  cmd->add_option("--plot", o.plot, "Draw the main variables: FILE.svg, FILE.png or - (terminal)");
  cmd->add_flag("--outputs", o.outputs,
                "Add the output signals nz, nz_sensor, gamma, ay to the CSV (after its columns)");
  cmd->add_option("--sensor-x", o.sensor_x,
                  "Body x of nz_sensor, m ahead of the centre of mass (with --outputs; default 0)");
  cmd->add_flag("--stats", o.stats, "CVODE statistics on stderr");
  CLI::Option* linear = cmd->add_flag(
      "--linear", o.linear, "Run the input through the model linearized at the trim (body axes)");
  cmd->add_flag("--compare", o.compare,
                "Nonlinear and linearized runs side by side (CSV lin_* columns, plot, summary)")
      ->excludes(linear);
}

void RunResponse(const ResponseOptions& o, const ResponseInput& input, double default_duration) {
  const bool csv_stdout = o.csv == "-", plot_stdout = o.plot == "-";
  if (csv_stdout + plot_stdout + o.common.json > 1)
    throw InputError("--csv -, --plot - and --json all write on stdout: choose one");
  if (o.outputs && o.csv.empty())
    throw InputError("--outputs: adds the output-signal columns to the CSV; give --csv FILE");
  if (o.sensor_x && !o.outputs)
    throw InputError("--sensor-x: places the nz_sensor column of --outputs; give --outputs");
  const Case c = LoadCase(o.common, o.trim);
  const OperatingPoint op = OperatingPointOf(c, o.trim);
  if (o.outputs && !op.trim)
    throw InputError("--outputs: " + c.aircraft.name +
                     " is a stability-derivatives file; the output signals need the nonlinear "
                     "model (an `aerodynamics` block)");
  // Without a trim (a stability-derivatives file) the run starts from the reference: --linear
  // only.
  if (!op.trim && !o.linear)
    throw InputError(c.aircraft.name + ": " + (o.compare ? "--compare" : "the nonlinear run") +
                     " needs an `aerodynamics` block; a stability-derivatives file runs --linear");
  ResponseRequest request;
  request.inputs = input.history;
  if (!o.wind.empty()) {
    const Eigen::Vector3d wind(o.wind[0], o.wind[1], o.wind[2]);
    if (!(wind.stableNorm() <= kMaxWindSpeed))  // also nan
      throw InputError("--wind: must be finite and at most " + FormatNumber(kMaxWindSpeed) +
                       " m/s in magnitude, got " + FormatNumber(wind.stableNorm(), kMaxWindSpeed) +
                       " m/s");
    request.inputs.AddWind(wind);
  }
  request.options.duration = o.duration.value_or(default_duration);
  // Without --rate: from the fastest mode of the linearization at the operating point.
  std::optional<SampleRate> sampling;
  if (!o.rate) sampling = ResponseRateAt(c.aircraft, op);
  request.options.rate = o.rate ? *o.rate : sampling->rate;
  request.options.integrator.rtol = o.rtol;
  request.options.integrator.atol = o.atol;
  request.options.integrator.method = IntegrationMethodNamed(o.method);
  // The summary and the JSON report the extremes from the dense output.
  request.options.extremes = o.common.json || (o.csv.empty() && !plot_stdout);
  request.nonlinear = !o.linear;
  request.linear = o.linear || o.compare;
  ResponseRuns simulated = SimulateResponse(c.aircraft, op, request);
  const std::vector<CsvColumn> outputs =
      !o.csv.empty() && o.outputs
          ? OutputColumns(
                ResponseOutputsOf(c.aircraft, op, request, simulated, o.sensor_x.value_or(0)),
                simulated.nonlinear && simulated.linear)
          : std::vector<CsvColumn>{};
  const TrimResult& trim = simulated.start;
  Runs runs;
  runs.nonlinear = std::move(simulated.nonlinear);
  runs.linear = std::move(simulated.linear);
  runs.reference_only = !op.trim;

  if (!o.csv.empty()) WriteFileAtomically(o.csv, Csv(runs, outputs));
  if (o.stats) std::cerr << StatsText(runs, o);
  if (!o.plot.empty()) DrawPlot(ResponsePlot(c, trim, input, runs), o.plot);
  if (o.common.json)
    std::cout << Json(c, trim, input, runs, request.options.rate);
  else if (o.csv.empty() && !plot_stdout)
    std::cout << Summary(c, trim, input, runs, o, request.options.rate, sampling);
  if (const std::optional<std::string> stop = StopMessage(runs)) throw NoSolutionError(*stop);
}

namespace {

void AddPulseOptions(CLI::App* cmd, PulseOptions& o, bool has_width) {
  cmd->add_option("--input", o.input, "Control: elevator, aileron, rudder or throttle")->required();
  cmd->add_option("--amplitude", o.amplitude,
                  "Increment from trim: deg (throttle: 0..1); impulse: strength, deg s")
      ->required();
  cmd->add_option("--start", o.start, "Time the input starts, s (default 0)");
  if (has_width) cmd->add_option("--width", o.width, "Duration of the pulse or doublet, s");
}

int PulseControl(const PulseOptions& o) {
  const std::optional<int> c = ControlIndexOf(o.input);
  if (!c)
    throw InputError("--input: unknown control '" + o.input +
                     "' (elevator, aileron, rudder, throttle)");
  return *c;
}

double PulseAmplitude(const PulseOptions& o) {
  if (!std::isfinite(o.amplitude)) throw InputError("--amplitude must be finite");
  return PulseControl(o) == kThrottle ? o.amplitude : o.amplitude * kDegToRad;
}

}  // namespace

void AddPulseCommand(CLI::App& app, const PulseShape& shape) {
  struct Options {
    ResponseOptions response;
    PulseOptions pulse;
  };
  auto opts = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(shape.name, shape.help);
  AddResponseOptions(cmd, opts->response);
  AddPulseOptions(cmd, opts->pulse, shape.default_width.has_value());
  cmd->callback([opts, shape] {
    const PulseOptions& p = opts->pulse;
    const int control = PulseControl(p);
    const double width = p.width.value_or(shape.default_width.value_or(0.0));
    ResponseInput input{shape.history(control, PulseAmplitude(p), width, p.start),
                        shape.description(p, control == kThrottle, width),
                        control == kAileron || control == kRudder, shape.name, p.input};
    RunResponse(opts->response, input, 60.0);
  });
}

}  // namespace flightsim::cli
