// flightsim sweep: trim and modes over a grid of altitudes and speeds (or Mach numbers), on every
// core, in a deterministic order; a point without trim carries its error and the sweep goes on.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <memory>

#include "cli.hpp"
#include "commands.hpp"
#include "flightsim/analysis.hpp"
#include "flightsim/errors.hpp"
#include "flightsim/handling_qualities.hpp"
#include "flightsim/linearize.hpp"
#include "loading_flags.hpp"
#include "modes_report.hpp"
#include "number_flags.hpp"
#include "output_file.hpp"
#include "plot.hpp"
#include "plot_charts.hpp"
#include "range.hpp"
#include "units.hpp"

namespace flightsim::cli {

namespace {

// Per range flag, and points of the grid: the library's cap (about a minute of work).
constexpr double kMaxValues = static_cast<double>(kMaxSweepPoints);

// The columns a sweep's outputs add to the conditions': the swept loading, and the Levels.
struct SweepColumns {
  bool glide = false;   // the trims solve gamma: gamma, sink rate and glide ratio shown
  bool mass = false;    // masses swept
  bool cg = false;      // cgs swept, in m
  bool cg_mac = false;  // or in fractions of c (shown in %MAC)
  std::optional<FlyingQualities> levels;  // the aircraft's class and category: Levels shown
};

// The outputs of the sweep, grown point by point in grid order as Sweep hands them out: only
// the ones asked for, so a point's analysis is dropped once formatted.
class SweepOutputs {
 public:
  SweepOutputs(const std::string& name, bool csv, bool json, bool text, bool plot,
               const SweepColumns& columns)
      : csv_(csv), json_(json), text_(text), plot_(plot), glide_(columns.glide), columns_(columns) {
    if (csv_)
      csv_text_ = std::string("altitude,speed,mach") + (columns_.mass ? ",mass" : "") +
                  (columns_.cg ? ",cg" : "") + (columns_.cg_mac ? ",cg_mac" : "") +
                  ",mode,re,im,omega_n,zeta,error\n";
    if (json_) json_writer_.BeginObject().Key("points").BeginArray();
    if (text_) text_text_ = name + "\n" + Header() + "\n";
  }
  void Add(const SweepPoint& p) {
    if (csv_) AddCsv(p);
    if (json_) AddJson(p);
    if (text_) AddText(p);
    if (plot_) AddLocus(p);
  }
  const std::string& Csv() const { return csv_text_; }
  // The document, closed (call once).
  const std::string& Json() {
    json_writer_.EndArray().EndObject();
    return json_writer_.str();
  }
  const std::string& Text() const { return text_text_; }
  // The root locus across the sweep: each mode's eigenvalue (the pair's upper root) in the
  // complex plane, one series per mode name and altitude, connected along speed (or Mach) in
  // grid order; one colour per mode, one marker per altitude.
  // A sweep of many altitudes keeps its legend short: the first mode's entries name the
  // altitudes of the markers (one cycle of them), every other mode one entry of its colour.
  void PlotRootLocus(const std::string& path, const std::string& name) {
    PlotPanel locus = locus_;
    if (locus.series.size() > kMaxLegend) {
      std::vector<bool> named(mode_names_.size(), false);
      for (std::size_t i = 0; i < locus.series.size(); ++i) {
        PlotSeries& s = locus.series[i];
        const std::size_t mode = static_cast<std::size_t>(s.color - 1);
        const std::size_t altitude = series_altitude_[i];
        if (mode == 0 && altitude < kMarkers.size()) continue;
        s.label = mode != 0 && !named[mode] ? ModeLabel(mode_names_[mode]) : "";
        named[mode] = true;
      }
    }
    // The direction of the sweep: an arrow along each series; its first and last values
    // written at the ends of each mode's series at the first altitude, in the mode's colour.
    // A locus too short to read (under 3 % of the extent of all of them) has neither.
    std::vector<std::complex<double>> points;
    for (const PlotSeries& s : locus.series)
      for (std::size_t k = 0; k < s.x.size(); ++k) points.push_back({s.x[k], s.y[k]});
    const double extent = Extent(points);
    for (std::size_t i = 0; i < locus.series.size(); ++i) {
      const PlotSeries& s = locus.series[i];
      std::vector<std::complex<double>> own;
      for (std::size_t k = 0; k < s.x.size(); ++k) own.push_back({s.x[k], s.y[k]});
      if (Extent(own) < 0.03 * extent) continue;
      AddDirectionArrows(locus, s, 1, s.color);
      if (series_altitude_[i] != 0) continue;
      locus.labels.push_back({series_ends_[i].first, s.x.front(), s.y.front(), false, s.color});
      locus.labels.push_back({series_ends_[i].second, s.x.back(), s.y.back(), false, s.color});
    }
    FrameComplexPlane(locus, points, {});
    DrawPlot(Plot{name + ": modes across the sweep", {locus}, 1, ""}, path);
  }

 private:
  // The position of `value` in `seen`, appended when new: the colour of a mode, the marker of an
  // altitude, in the order the sweep meets them.
  template <class T>
  static std::size_t Index(std::vector<T>& seen, const T& value) {
    auto it = std::find(seen.begin(), seen.end(), value);
    if (it == seen.end()) it = seen.insert(it, value);
    return static_cast<std::size_t>(it - seen.begin());
  }

  // The diagonal of the box around `points`.
  static double Extent(const std::vector<std::complex<double>>& points) {
    if (points.empty()) return 0;
    double x_lo = points[0].real(), x_hi = x_lo, y_lo = points[0].imag(), y_hi = y_lo;
    for (const std::complex<double>& z : points)
      x_lo = std::min(x_lo, z.real()), x_hi = std::max(x_hi, z.real()),
      y_lo = std::min(y_lo, z.imag()), y_hi = std::max(y_hi, z.imag());
    return std::hypot(x_hi - x_lo, y_hi - y_lo);
  }

  // gnuplot's filled circle, square, triangles up and down, diamond, pentagon
  static constexpr std::array<int, 6> kMarkers = {7, 5, 9, 11, 13, 15};
  static constexpr std::size_t kMaxLegend = 12;

  static std::string ModeLabel(std::string name) {
    std::replace(name.begin(), name.end(), '_', ' ');  // gnuplot: _ is a subscript
    return name;
  }

  static std::vector<const Mode*> AllModes(const SweepPoint& p) {
    std::vector<const Mode*> all;
    for (const BlockModes* b : {&p.modes->longitudinal, &p.modes->lateral})
      for (const Mode& m : b->modes) all.push_back(&m);
    return all;
  }

  void AddCsv(const SweepPoint& p) {
    std::string where = p.condition ? fmt::format("{:.9g},{:.9g},{:.9g}", p.altitude,
                                                  p.condition->speed, p.condition->mach)
                                    : fmt::format("{:.9g},{},{}", p.altitude,
                                                  p.speed ? fmt::format("{:.9g}", *p.speed) : "",
                                                  p.mach ? fmt::format("{:.9g}", *p.mach) : "");
    for (const std::optional<double>& v : {p.mass, p.cg, p.cg_mac})
      if (v) where += fmt::format(",{:.9g}", *v);
    if (!p.modes) {
      std::string quoted = p.error;
      for (size_t i = quoted.find('"'); i != std::string::npos; i = quoted.find('"', i + 2))
        quoted.insert(i, "\"");
      csv_text_ += where + ",,,,,,\"" + quoted + "\"\n";
      return;
    }
    for (const Mode* m : AllModes(p))
      csv_text_ += fmt::format("{},{},{:.9g},{:.9g},{:.9g},{:.9g},\n", where, m->name,
                               m->dimensional.eigenvalue.real(), m->dimensional.eigenvalue.imag(),
                               m->dimensional.omega_n, m->dimensional.zeta);
  }

  void AddJson(const SweepPoint& p) {
    JsonWriter& json = json_writer_;
    json.BeginObject().Key("condition");
    if (p.condition) {
      WriteConditionJson(json, *p.condition);
    } else {
      json.BeginObject()
          .Field("altitude", p.altitude)
          .Field("speed", p.speed)
          .Field("mach", p.mach)
          .EndObject();
    }
    if (p.mass) json.Field("mass", *p.mass);
    if (p.cg) json.Field("cg", *p.cg);
    if (p.cg_mac) json.Field("cg_mac", *p.cg_mac);
    if (!p.modes) {
      json.Field("error", p.error).EndObject();
      return;
    }
    json.Key("trim");
    WriteTrimJson(json, *p.trim);
    json.Key("modes").BeginArray();
    for (const Mode* m : AllModes(p)) WriteModeJson(json, *m, true);
    json.EndArray().Field("static_margin", p.static_margin);
    if (columns_.levels) {
      json.Key("handling_qualities");
      WriteHandlingQualitiesJson(json, *columns_.levels, p.levels);
    }
    json.EndObject();
  }

  // The table's header, in the table units (units.hpp).
  std::string Header() const {
    auto unit = [](const char* si) { return InTableUnits(0, si).unit; };
    std::string s = fmt::format(" {:>11} {:>10} {:>7} |", "altitude " + unit("m"),
                                "speed " + unit("m/s"), "Mach");
    if (columns_.mass) s += fmt::format(" {:>9}", "mass " + unit("kg"));
    if (columns_.cg) s += fmt::format(" {:>8}     K_n", "cg " + unit("m"));
    if (columns_.cg_mac) s += "  cg %MAC     K_n";
    if (columns_.mass || columns_.cg || columns_.cg_mac) s += " |";
    if (glide_) s += fmt::format(" gamma deg {:>8}     L/D |", "sink " + unit("m/s"));
    s += "  short period wn   zeta |  phugoid wn   zeta | Dutch roll wn   zeta |  roll 1/s  spiral "
         "1/s";
    if (columns_.levels) s += " | MIL-F-8785C Level (worst; criteria past Level 1)";
    return s;
  }

  // The swept loading's columns: mass, cg (m or %MAC) and the static margin (none at a point
  // without trim).
  std::string LoadingColumns(const SweepPoint& p) const {
    if (!columns_.mass && !columns_.cg && !columns_.cg_mac) return "";
    std::string s;
    if (p.mass) s += fmt::format(" {:9.1f}", InTableUnits(*p.mass, "kg").value);
    if (p.cg) s += fmt::format(" {:8.4f}", InTableUnits(*p.cg, "m").value);
    if (p.cg_mac) s += fmt::format(" {:8.2f}", *p.cg_mac * 100);
    if (p.cg || p.cg_mac)
      s += p.static_margin ? fmt::format(" {:7.4f}", *p.static_margin) : fmt::format("{:>8}", "");
    return s + " |";
  }

  // The worst Level of the point's verdicts and, past Level 1, the criteria that gave it.
  static std::string LevelsColumn(const std::vector<Verdict>& verdicts) {
    int worst = 0;
    for (const Verdict& v : verdicts)
      if (v.level) worst = std::max(worst, *v.level);
    if (worst == 0) return " | -";
    std::string s = worst <= 3 ? fmt::format(" | {}", worst) : std::string(" | worse than 3");
    if (worst == 1) return s;
    const char* separator = ": ";
    for (const Verdict& v : verdicts)
      if (v.level == worst) s += separator + v.criterion, separator = ", ";
    return s;
  }

  // One line per point: omega_n and zeta of the conventional modes, roll and spiral roots.
  void AddText(const SweepPoint& p) {
    if (!p.modes) {
      // As given: fixed like the other rows, %g past 1e6 (any finite number fails, 1e300).
      auto given = [](double v, int decimals) {
        return std::abs(v) < 1e6 ? fmt::format("{:.{}f}", v, decimals) : FormatNumber(v);
      };
      text_text_ += fmt::format("  {:>10} {:>10} {:>7} |{} {}\n",
                                given(InTableUnits(p.altitude, "m").value, 1),
                                p.speed ? given(InTableUnits(*p.speed, "m/s").value, 2) : "",
                                p.mach ? given(*p.mach, 4) : "", LoadingColumns(p), p.error);
      return;
    }
    auto pair = [](const BlockModes& b, const char* n) {
      const Mode* m = FindMode(b, n);
      return m ? fmt::format("{:13.4f} {:6.3f}", m->dimensional.omega_n, m->dimensional.zeta)
               : fmt::format("{:>20}", "-");
    };
    auto real = [](const BlockModes& b, const char* n) {
      const Mode* m = FindMode(b, n);
      return m ? fmt::format("{:10.4f}", m->dimensional.eigenvalue.real())
               : fmt::format("{:>10}", "-");
    };
    const AircraftModes& m = *p.modes;
    text_text_ += fmt::format(
        "  {:10.1f} {:10.2f} {:7.4f} |{}{} {} | {} | {} | {}  {}{}\n",
        InTableUnits(p.altitude, "m").value, InTableUnits(p.condition->speed, "m/s").value,
        p.condition->mach, LoadingColumns(p), glide_ ? GlideColumns(*p.condition) : "",
        pair(m.longitudinal, "short_period"), pair(m.longitudinal, "phugoid"),
        pair(m.lateral, "dutch_roll"), real(m.lateral, "roll"), real(m.lateral, "spiral"),
        columns_.levels ? LevelsColumn(p.levels) : "");
  }

  // gamma, sink rate -V sin gamma and glide ratio -1/tan gamma (a descent only) of a glide.
  static std::string GlideColumns(const FlightCondition& c) {
    const std::string ratio =
        c.gamma < 0 ? fmt::format("{:7.2f}", -1 / std::tan(c.gamma)) : fmt::format("{:>7}", "-");
    return fmt::format(" {:9.3f} {:8.3f} {} |", c.gamma / kDegToRad,
                       InTableUnits(-c.speed * std::sin(c.gamma), "m/s").value, ratio);
  }

  void AddLocus(const SweepPoint& p) {
    if (!p.modes) return;
    for (const Mode* m : AllModes(p)) {
      const std::string label = fmt::format("{}, {:g} m", ModeLabel(m->name), p.altitude);
      auto it = std::find_if(locus_.series.begin(), locus_.series.end(),
                             [&](const PlotSeries& s) { return s.label == label; });
      if (it == locus_.series.end()) {
        const std::size_t altitude = Index(altitudes_, p.altitude);
        series_altitude_.insert(series_altitude_.begin() + (it - locus_.series.begin()), altitude);
        series_ends_.insert(series_ends_.begin() + (it - locus_.series.begin()),
                            std::pair<std::string, std::string>());
        PlotSeries series{label, {}, {}, false, kMarkers[altitude % kMarkers.size()]};
        series.color = 1 + static_cast<int>(Index(mode_names_, m->name));
        series.joined = true;
        it = locus_.series.insert(it, series);
      }
      // The swept value, as asked: the series's first and latest.
      auto& ends = series_ends_[static_cast<std::size_t>(it - locus_.series.begin())];
      ends.second = p.speed  ? fmt::format(" {:g} m/s", *p.speed)
                    : p.mach ? fmt::format(" Mach {:g}", *p.mach)
                             : std::string();
      if (ends.first.empty()) ends.first = ends.second;
      it->x.push_back(m->dimensional.eigenvalue.real());
      it->y.push_back(m->dimensional.eigenvalue.imag());
    }
  }

  bool csv_, json_, text_, plot_, glide_;
  SweepColumns columns_;
  std::string csv_text_, text_text_;
  std::vector<std::string> mode_names_;       // of the locus's colours
  std::vector<double> altitudes_;             // of its markers
  std::vector<std::size_t> series_altitude_;  // each locus series's, an index in altitudes_
  std::vector<std::pair<std::string, std::string>> series_ends_;  // its first and last values
  JsonWriter json_writer_;
  PlotPanel locus_{"root locus: dimensional eigenvalues λ, upper roots (1/s)",
                   "Re λ (1/s)",
                   "Im λ (rad/s)",
                   false,
                   {}};
};

}  // namespace

void AddSweepCommand(CLI::App& app) {
  struct Options {
    std::string aircraft_path;
    std::optional<std::string> altitude, speed, mach, mass, cg;
    std::optional<double> gamma_deg;
    TrimOptions trim;
    bool json = false;
    std::optional<std::string> csv;
    std::string plot;
    int threads = 0;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "sweep", "Trim and modes over a grid of altitudes and speeds or Mach numbers");
  // The grid flags take ranges, so this command defines its own condition flags rather than
  // AddCommonOptions' single numbers; the file and the rest go through LoadCase and Sweep.
  cmd->add_option("aircraft", o->aircraft_path, "Aircraft file (YAML)")->required();
  cmd->add_option("--altitude", o->altitude, "ISA altitudes, m: VALUE or START:STOP:STEP");
  auto* speed =
      cmd->add_option("--speed", o->speed, "True airspeeds, m/s: VALUE or START:STOP:STEP");
  auto* mach = cmd->add_option("--mach", o->mach,
                               "Mach numbers (instead of --speed): VALUE or START:STOP:STEP");
  speed->excludes(mach);
  cmd->add_option("--gamma", o->gamma_deg, "Flight path angle, deg (climb positive)");
  AddTrimOptions(cmd, o->trim, false);
  AddUnitsOption(cmd);
  cmd->add_option("--mass", o->mass,
                  "Masses, kg: VALUE or START:STOP:STEP (inertia about the file's centre of mass "
                  "kept, moved to each cg)");
  cmd->add_option("--cg", o->cg,
                  "Centres of mass aft of the file's, m: VALUE or START:STOP:STEP; or of the mean "
                  "aerodynamic chord aft of its leading edge: 20:35:5%MAC");
  cmd->add_flag("--json", o->json, "One JSON document on stdout");
  cmd->add_option(
      "--csv", o->csv,
      "Write one row per point and mode as CSV to FILE ('-': stdout) instead of the table");
  cmd->add_option("--plot", o->plot,
                  "Root locus of each mode across the sweep: FILE.svg, FILE.png or - (gnuplot)");
  cmd->add_option("--threads", o->threads, "Worker threads (default and at most: every core)")
      ->check(Positive());
  cmd->callback([o, cmd] {
    if ((o->csv == "-") + (o->plot == "-") + o->json > 1)
      throw InputError("--csv -, --plot - and --json all write on stdout: choose one");
    CommonOptions common;
    common.aircraft_path = o->aircraft_path;
    common.gamma_deg = o->gamma_deg;
    const Case base = LoadCase(common, o->trim);
    SweepRequest request;
    request.base = base.condition;
    request.trim = MakeTrimRequest(base, o->trim);
    if (o->altitude) request.altitudes = ParseRange("--altitude", *o->altitude, kMaxValues);
    if (o->speed) request.speeds = ParseRange("--speed", *o->speed, kMaxValues);
    if (o->mach) request.machs = ParseRange("--mach", *o->mach, kMaxValues);
    if (o->mass) request.masses = ParseRange("--mass", *o->mass, kMaxValues);
    if (o->cg) {
      CgValues cg = ParseCgRange(*o->cg, kMaxValues);
      (cg.mac ? request.cg_macs : request.cgs) = std::move(cg.values);
    }
    const double grid = std::max<double>(1, request.altitudes.size()) *
                        std::max<double>(1, request.speeds.size() + request.machs.size()) *
                        std::max<double>(1, request.masses.size()) *
                        std::max<double>(1, request.cgs.size() + request.cg_macs.size());
    if (grid > kMaxValues)
      throw InputError(std::string("--altitude x --speed/--mach") + (o->mass ? " x --mass" : "") +
                       (o->cg ? " x --cg" : "") + ": " + FormatNumber(grid) +
                       " points, more than " + FormatNumber(kMaxValues) + "; use larger steps");
    request.threads = static_cast<unsigned>(o->threads);
    // The CSV file is the output; the table is printed only without it (JSON always on --json).
    SweepColumns columns;
    columns.glide = IsGlide(base.aircraft, request.trim);
    columns.mass = !request.masses.empty();
    columns.cg = !request.cgs.empty();
    columns.cg_mac = !request.cg_macs.empty();
    columns.levels = base.aircraft.flying_qualities;
    SweepOutputs out(base.aircraft.name, o->csv.has_value(), o->json,
                     !o->json && !o->csv && o->plot != "-", !o->plot.empty(), columns);
    // A point's error in the command line's words (the flags for the API fields it names).
    const CLI::App& command_line = *cmd->get_parent();
    Sweep(base.aircraft, request, [&](const SweepPoint& p) {
      if (p.error.empty()) return out.Add(p);
      SweepPoint worded = p;
      worded.error = InCliWords(p.error, command_line);
      out.Add(worded);
    });
    if (o->csv) WriteFileAtomically(*o->csv, out.Csv());
    if (!o->plot.empty()) out.PlotRootLocus(o->plot, base.aircraft.name);
    if (o->json)
      std::cout << out.Json() << "\n";
    else if (!o->csv && o->plot != "-")
      std::cout << out.Text();
  });
}

}  // namespace flightsim::cli
