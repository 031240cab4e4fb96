// flightsim cg-sweep: neutral point, static margin, trim elevator and the exact longitudinal
// roots against the cg position h, from the configuration (notes ch. 4, eq. 2.48, ch. 5).
#include "flightsim/cg_sweep.hpp"

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <complex>
#include <functional>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli.hpp"
#include "commands.hpp"
#include "flightsim/condition.hpp"
#include "flightsim/configuration.hpp"
#include "flightsim/dynamics.hpp"
#include "flightsim/errors.hpp"
#include "json.hpp"
#include "modes_report.hpp"
#include "plot.hpp"
#include "range.hpp"

namespace flightsim::cli {
namespace {

struct CgRange {
  double first = 0, last = 0, step = 0;
};

CgRange ParseCgRange(const std::string& text) {
  const std::optional<std::vector<double>> parts = SplitRange(text);
  if (!parts || parts->size() != 3) {
    throw InputError("--cg: expected FIRST:LAST:STEP (fractions of c, e.g. 0.15:0.45:0.01), got '" +
                     text + "'");
  }
  return {(*parts)[0], (*parts)[1], (*parts)[2]};
}

// "short_period -3.3520 +/- 5.3703i, phugoid -0.0272 +/- 0.2316i" (1/s), fastest first.
std::string ModesList(const BlockModes& b) {
  std::string out;
  for (const Mode& m : b.modes) {
    const std::complex<double> l = m.dimensional.eigenvalue;
    out += fmt::format("{}{} {:.4f}", out.empty() ? "" : ", ", m.name, l.real());
    if (l.imag() != 0) out += fmt::format(" +/- {:.4f}i", l.imag());
  }
  return out;
}

std::string SweepJson(const Aircraft& ac, const FlightCondition& fc, const CgSweep& s) {
  JsonWriter w;
  w.BeginObject().Field("aircraft", ac.name).Key("condition");
  WriteConditionJson(w, fc);
  w.Field("neutral_point", s.neutral_point);
  w.Field("unstable_from", s.unstable_from);
  w.Field("roots_model", s.roots_model);
  w.Key("points").BeginArray();
  for (const CgSweepPoint& p : s.points) {
    w.BeginObject().Field("h", p.h).Field("static_margin", p.static_margin);
    w.Field("Cma", p.Cma).Field("Cmq", p.Cmq).Field("Cmadot", p.Cmadot).Field("Czq", p.Czq);
    w.Field("elevator", p.elevator).Field("alpha", p.alpha);
    w.Key("characteristic_polynomial").BeginArray();
    for (int i = 0; i < 5; ++i) w.Value(p.longitudinal.characteristic_polynomial[i]);
    w.EndArray().Key("modes").BeginArray();
    for (const Mode& m : p.longitudinal.modes) WriteModeJson(w, m, true);
    w.EndArray().EndObject();
  }
  w.EndArray().EndObject();
  return w.str() + "\n";
}

std::string SweepText(const Aircraft& ac, const FlightCondition& fc, const CgSweep& s) {
  std::string out = ac.name + "\n" + ConditionText(fc);
  out += fmt::format("neutral point  h_n {:.4f} (Cma = 0; statically unstable for h > h_n)\n",
                     s.neutral_point);
  out += s.unstable_from ? fmt::format("roots          unstable from h = {:.4f} (first swept h)\n",
                                       *s.unstable_from)
                         : std::string("roots          stable over the sweep\n");
  out += "roots model    " + s.roots_model + "\n";
  out += fmt::format("  {:>7} {:>8} {:>8} {:>8} {:>10}  {}\n", "h", "K_n", "Cma", "Cmq", "elev deg",
                     "longitudinal roots (1/s), modes named by content");
  for (const CgSweepPoint& p : s.points) {
    const std::string elev = p.elevator ? fmt::format("{:.3f}", *p.elevator / kDegToRad) : "-";
    out += fmt::format("  {:>7.4f} {:>8.4f} {:>8.4f} {:>8.3f} {:>10}  {}{}\n", p.h, p.static_margin,
                       p.Cma, p.Cmq, elev, ModesList(p.longitudinal),
                       p.h > s.neutral_point ? "  unstable" : "");
  }
  return out;
}

// A vertical dashed line at h_n over the range of a panel's series, labelled.
PlotSeries NeutralPointMark(double hn, const std::vector<PlotSeries>& series) {
  double lo = 0, hi = 0;
  for (const PlotSeries& s : series)
    for (double y : s.y)
      if (std::isfinite(y)) lo = std::min(lo, y), hi = std::max(hi, y);
  PlotSeries mark{
      fmt::format("h_n = {:.3f}: statically unstable aft", hn), {hn, hn}, {lo, hi}, true};
  mark.color = 7;  // black, whatever the panel's curves
  return mark;
}

void PlotSweep(const std::string& path, const Aircraft& ac, const FlightCondition& fc,
               const CgSweep& s) {
  const char* x_label = "h (cg, fraction of c)";
  PlotPanel margin{"static margin K_n (fraction of c) and pitch stiffness C_{mα} (1/rad)",
                   x_label,
                   "K_n, C_{mα} (1/rad)",
                   false,
                   {{"K_n = h_n - h", {}, {}}, {"C_{mα}", {}, {}}}};
  PlotPanel elevator{
      "trim elevator δ_e (deg)", x_label, "δ_e (deg)", false, {{"elevator", {}, {}}}};
  PlotPanel roots{
      "exact longitudinal roots: real part Re λ (1/s)", x_label, "Re λ (1/s)", false, {}};
  for (int j = 0; j < 4; ++j)
    roots.series.push_back({fmt::format("root {} (by real part)", j + 1), {}, {}});
  for (const CgSweepPoint& p : s.points) {
    margin.series[0].x.push_back(p.h), margin.series[0].y.push_back(p.static_margin);
    margin.series[1].x.push_back(p.h), margin.series[1].y.push_back(p.Cma);
    if (p.elevator) {
      elevator.series[0].x.push_back(p.h);
      elevator.series[0].y.push_back(*p.elevator / kDegToRad);
    }
    std::vector<double> re(4);
    for (int j = 0; j < 4; ++j) re[j] = p.longitudinal.eigenvalues[j].real();
    std::sort(re.begin(), re.end(), std::greater<double>());
    for (int j = 0; j < 4; ++j)
      roots.series[j].x.push_back(p.h), roots.series[j].y.push_back(re[j]);
  }
  Plot plot{ac.name + ": centre-of-gravity sweep",
            {margin, elevator, roots},
            1,
            PlotConditionText(fc.altitude, fc.speed, fc.mach)};
  for (PlotPanel& panel : plot.panels)
    panel.series.push_back(NeutralPointMark(s.neutral_point, panel.series));
  DrawPlot(plot, path);
}

}  // namespace

void AddCgSweepCommand(CLI::App& app) {
  struct Options {
    CommonOptions common;
    std::string cg = "0.15:0.45:0.01";
    std::string plot;
  };
  auto opts = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "cg-sweep",
      "Neutral point, static margin, trim elevator and the exact longitudinal roots against "
      "the cg (from the file's configuration)");
  AddCommonOptions(cmd, opts->common);
  AddUnitsOption(cmd);
  cmd->add_option("--cg", opts->cg, "FIRST:LAST:STEP cg positions h, fractions of c")
      ->capture_default_str();
  cmd->add_option("--plot", opts->plot,
                  "Write the design picture to FILE.svg, FILE.png or - (gnuplot)");
  cmd->callback([opts] {
    const Case c = LoadCase(opts->common);
    const CgRange r = ParseCgRange(opts->cg);
    const FlightCondition fc = ResolveCondition(c.condition, MachLimitOf(c.aircraft));
    const CgSweep s = SweepCg(c.aircraft, fc, r.first, r.last, r.step);
    if (!opts->plot.empty()) PlotSweep(opts->plot, c.aircraft, fc, s);
    std::cout << (opts->common.json ? SweepJson(c.aircraft, fc, s) : SweepText(c.aircraft, fc, s));
  });
}

}  // namespace flightsim::cli
