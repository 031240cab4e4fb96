// The linear PID loop's picture: the Nichols chart, the Nyquist diagrams and the time response.
#include <fmt/format.h>

#include <algorithm>

#include "loop_pid.hpp"
#include "plot_charts.hpp"

namespace flightsim::cli {

namespace {

PlotSeries Segment(const std::string& label, double x0, double y0, double x1, double y1,
                   bool dashed = true) {
  return {label, {x0, x1}, {y0, y1}, dashed};
}

// y(t) of a linear response in the display unit, at most ~2000 points drawn.
PlotSeries TimeSeries(const std::string& label, const TimeResponse& r, const LoopUnit& unit,
                      bool dashed = false) {
  PlotSeries y{label, {}, {}, dashed};
  const std::size_t stride = r.t.size() / 2000 + 1;
  for (std::size_t k = 0; k < r.t.size(); k += stride) {
    y.x.push_back(r.t[k]);
    y.y.push_back(r.y[k] * unit.scale);
  }
  return y;
}

}  // namespace

Plot FrequencyPlot(const std::string& title, const LoopFrequencyData& d, const StabilityMargins& m,
                   const PlotPanel& time) {
  Plot plot;
  plot.title = title;
  plot.columns = 2;  // 2 x 2: the Nichols chart and the Nyquist diagram wide enough to read
  PlotPanel nichols{
      "Nichols chart of L(iω) (dB, deg)", "arg L(iω) (deg)", "|L(iω)| (dB)", false, {}};
  nichols.series.push_back({"L(iω)", d.phase_deg, d.magnitude_db, false});
  double lo = 0, hi = 0;
  for (double v : d.magnitude_db) lo = std::min(lo, v), hi = std::max(hi, v);
  nichols.series.push_back(Segment("-180 deg", -180, lo, -180, hi));
  if (m.gain_margin)
    nichols.series.push_back(Segment(fmt::format("GM {:.2f} dB", m.gain_margin->gain_margin_db),
                                     -180, 0, -180, -m.gain_margin->gain_margin_db, false));
  if (m.phase_margin)
    nichols.series.push_back(Segment(fmt::format("PM {:.1f} deg", m.phase_margin->phase_margin_deg),
                                     -180, 0, -180 + m.phase_margin->phase_margin_deg, 0, false));
  AddNicholsGrid(nichols);
  PlotPanel full{"Nyquist diagram of L(iω), ω > 0: full view", "Re L(iω)", "Im L(iω)", false, {}};
  full.series.push_back({"L(iω)", d.re, d.im, false});
  PlotSeries minus_one{"", {-1.0}, {0.0}, false, 7};  // a filled circle
  minus_one.color = 2;
  full.series.push_back(minus_one);
  AddDirectionArrows(full, full.series.front(), 3, 1);
  PlotPanel nyquist{
      "Nyquist diagram of L(iω), ω > 0, around −1", "Re L(iω)", "Im L(iω)", false, {}};
  nyquist.series.push_back({"L(iω)", d.re, d.im, false});
  FrameNyquist(nyquist);
  plot.panels = {nichols, nyquist, full, time};
  return plot;
}

// The time panel of the picture: the step of the reference, or the regulator's response with
// the open plant's beside it.
PlotPanel TimePanel(const ClosedLoopStep* step, const Regulator* regulator, const LoopUnit& unit) {
  const std::string y = "y (" + unit.name + ")";
  if (!regulator) {
    PlotPanel time{"closed-loop step of the reference, linear: " + y, "t (s)", y, false, {}};
    time.series.push_back(TimeSeries("y", step->response, unit));
    return time;
  }
  PlotPanel time{"response to a " + regulator->kind + " step, linear: " + y, "t (s)", y, false, {}};
  time.series.push_back(TimeSeries("closed loop", regulator->closed.response, unit));
  if (regulator->open) {
    // The open plant drawn over the closed loop's time span only.
    TimeResponse open = regulator->open->response;
    const double end = regulator->closed.response.t.back();
    std::size_t n = 0;
    while (n < open.t.size() && open.t[n] <= end) ++n;
    open.t.resize(n), open.y.resize(n);
    time.series.push_back(TimeSeries("open loop (the plant alone)", open, unit, true));
  }
  return time;
}
}  // namespace flightsim::cli
