// flightsim loop --locus: root locus table, JSON and picture (loop_locus.hpp).
#include "loop_locus.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "json.hpp"
#include "plot.hpp"
#include "plot_charts.hpp"

namespace flightsim::cli {
namespace {

std::string PoleText(std::complex<double> p) {
  return p.imag() == 0.0 ? fmt::format("{:.4f}", p.real())
                         : fmt::format("{:.4f}{:+.4f}i", p.real(), p.imag());
}

// The branches listed: all but the lower root of a pair at the first gain (its conjugate's
// mirror image).
std::vector<std::size_t> Listed(const RootLocus& locus) {
  std::vector<std::size_t> listed;
  for (std::size_t b = 0; b < locus.branches.size(); ++b)
    if (locus.branches[b].poles.front().imag() >= 0.0) listed.push_back(b);
  return listed;
}

}  // namespace

std::string RootLocusTable(const RootLocus& locus) {
  const std::vector<std::size_t> listed = Listed(locus);
  std::string s = fmt::format(
      "root locus  L(s) = k L0(s), k from {:g} to {:g} ({} gains; k = 1 is the design)\n",
      locus.gains.front(), locus.gains.back(), locus.gains.size());
  s += fmt::format("  {:<24}{:<26}{}\n", "mode (at the first k)", "pole there",
                   "crossings of the imaginary axis");
  for (std::size_t b : listed) {
    const RootLocusBranch& br = locus.branches[b];
    std::string crossings;
    for (const RootLocusCrossing& c : br.crossings) {
      if (!crossings.empty()) crossings += "; ";
      crossings +=
          fmt::format("{} at k = {:.9g} ({:.4f} rad/s)",
                      c.into_right_half_plane ? "unstable" : "stable again", c.gain, c.frequency);
    }
    if (crossings.empty()) {
      const bool crossed_by_pair =
          std::any_of(locus.branches.begin(), locus.branches.end(), [&](const RootLocusBranch& o) {
            return &o != &br && o.mode == br.mode && !o.crossings.empty();
          });
      if (crossed_by_pair) continue;  // reported on the other root of its pair
      const std::complex<double> p = br.poles.front(), q = br.poles.back();
      if (std::abs(p.real()) <= 1e-10 * std::max(1.0, std::abs(p)))
        crossings = q.real() < 0.0 ? "on the axis at the first k, then stable"
                                   : "on the axis at the first k, not stable";
      else
        crossings = p.real() < 0.0 ? "stable throughout" : "unstable throughout";
    }
    s += fmt::format("  {:<24}{:<26}{}\n", br.mode, PoleText(br.poles.front()), crossings);
  }
  s += "  gain      poles\n";
  for (std::size_t i = 0; i < locus.gains.size(); ++i) {
    s += fmt::format("  {:<10.5g}", locus.gains[i]);
    for (std::size_t b : listed) s += fmt::format("{:>22}", PoleText(locus.branches[b].poles[i]));
    s += "\n";
  }
  return s;
}

std::string RootLocusJson(const RootLocus& locus, const std::string& input,
                          const std::string& output) {
  JsonWriter json;
  json.BeginObject().Field("input", input).Field("output", output);
  json.Key("locus").BeginObject().Key("gains").BeginArray();
  for (double k : locus.gains) json.Value(k);
  json.EndArray().Key("branches").BeginArray();
  for (const RootLocusBranch& b : locus.branches) {
    json.BeginObject().Field("mode", b.mode).Key("poles").BeginArray();
    for (const std::complex<double>& p : b.poles)
      json.BeginObject().Field("re", p.real()).Field("im", p.imag()).EndObject();
    json.EndArray().Key("crossings").BeginArray();
    for (const RootLocusCrossing& c : b.crossings)
      json.BeginObject()
          .Field("gain", c.gain)
          .Field("frequency", c.frequency)
          .Field("into_right_half_plane", c.into_right_half_plane)
          .EndObject();
    json.EndArray().EndObject();
  }
  json.EndArray().EndObject().EndObject();
  return json.str() + "\n";
}

void PlotRootLocus(const RootLocus& locus, const std::string& aircraft, const std::string& input,
                   const std::string& output, const std::string& path) {
  PlotPanel panel{fmt::format("root locus, k from {:g} to {:g}: closed-loop poles (1/s)",
                              locus.gains.front(), locus.gains.back()),
                  "Re s (1/s)",
                  "Im s (1/s)",
                  false,
                  {}};
  panel.equal_axes = true;
  std::vector<std::string> modes;  // one colour per mode name
  std::vector<std::complex<double>> points;
  std::vector<PlotSeries> marks;
  for (const RootLocusBranch& b : locus.branches) {
    auto it = std::find(modes.begin(), modes.end(), b.mode);
    const bool first = it == modes.end();
    if (first) it = modes.insert(modes.end(), b.mode);
    std::string label = b.mode;  // gnuplot reads _ as a subscript
    std::replace(label.begin(), label.end(), '_', ' ');
    PlotSeries s{first ? label : "", {}, {}, false};
    s.color = static_cast<int>(it - modes.begin()) + 1;
    for (const std::complex<double>& p : b.poles) {
      s.x.push_back(p.real());
      s.y.push_back(p.imag());
      points.push_back(p);
    }
    PlotSeries start{"", {s.x.front()}, {s.y.front()}, false, 2};  // x at the first gain
    start.color = s.color;
    marks.push_back(start);
    for (const RootLocusCrossing& c : b.crossings) {
      PlotSeries cross{"", {0.0, 0.0}, {c.frequency, -c.frequency}, false, 7};
      cross.color = s.color;
      marks.push_back(cross);
      panel.labels.push_back(
          {fmt::format(" k = {:.4g}", c.gain), 0.0, c.frequency, false, s.color});
    }
    panel.series.push_back(s);
  }
  FrameComplexPlane(panel, points, {});
  for (std::size_t i = 0, n = panel.series.size(); i < n; ++i) {
    const PlotSeries& s = panel.series[i];
    if (s.grid || s.x.size() < 2) continue;
    AddDirectionArrows(panel, s, 1, s.color);
  }
  for (const PlotSeries& m : marks) panel.series.push_back(m);
  Plot plot;
  plot.title = aircraft + ": " + output + " fed back to " + input;
  plot.panels = {panel};
  DrawPlot(plot, path);
}

}  // namespace flightsim::cli
