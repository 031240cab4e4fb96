// The plot of a time response: the main signals of each run, the controls moved, the gust.
#include <algorithm>

#include "flightsim/response_signals.hpp"
#include "response_report.hpp"

namespace flightsim::cli {
namespace {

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

}  // namespace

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
    const SignalDisplay d = DisplayOf(i);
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
}  // namespace flightsim::cli
