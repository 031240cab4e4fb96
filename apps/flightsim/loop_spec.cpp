// flightsim loop AIRCRAFT --spec FILE: the notes' general loop (Fig. 7.2, eqs. 7.1-7.6) of a
// spec file: closed-loop poles named as modes, the generalized Nyquist count on det(I + F H),
// each loop's margins at its own point with the others closed, the DC gains of G_yr, G_yn,
// G_yg (with --json: the closed loop's state-space matrices).
#include "loop_spec.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "flightsim/analysis.hpp"
#include "flightsim/errors.hpp"
#include "flightsim/inputs.hpp"
#include "flightsim/loop_spec.hpp"
#include "loop_json.hpp"
#include "output_file.hpp"
#include "plot.hpp"
#include "response.hpp"

namespace flightsim::cli {
namespace {

std::string Join(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

std::string PoleText(const NamedPole& p) {
  const std::complex<double> z = p.pole;
  std::string s = fmt::format("{:12.6f}", z.real());
  s += z.imag() != 0.0 ? fmt::format(" {:+11.6f}i", z.imag()) : std::string(13, ' ');
  std::string figures;
  if (z.imag() > 0.0)
    figures =
        fmt::format("omega_n {:.4f} rad/s, zeta {:.4f}", std::abs(z), -z.real() / std::abs(z));
  else if (z.imag() == 0.0 && z.real() != 0.0)
    figures = fmt::format("tau {:.4f} s", -1.0 / z.real());
  return fmt::format("  {}   {:<38} {}\n", s, figures, p.name);
}

std::string MarginText(const StabilityMargins& m) {
  const std::string gm = m.gain_margin
                             ? fmt::format("GM {:8.3f} dB at {:8.4f} rad/s",
                                           m.gain_margin->gain_margin_db, m.gain_margin->frequency)
                             : std::string("GM none (no phase crossover)   ");
  const std::string pm =
      m.phase_margin ? fmt::format("PM {:8.3f} deg at {:8.4f} rad/s",
                                   m.phase_margin->phase_margin_deg, m.phase_margin->frequency)
                     : std::string("PM none (no gain crossover)");
  return gm + "   " + pm;
}

std::string GainTable(const std::string& title, const Eigen::MatrixXd& g,
                      const std::vector<std::string>& rows, const std::vector<std::string>& cols) {
  if (g.cols() == 0) return "";
  // Round-off prints as 0: below 1e-12 of the table's largest finite entry.
  double scale = 0;
  for (int i = 0; i < g.rows(); ++i)
    for (int j = 0; j < g.cols(); ++j)
      if (std::isfinite(g(i, j))) scale = std::max(scale, std::abs(g(i, j)));
  std::string s = title + "\n" + fmt::format("  {:<12}", "");
  for (const std::string& c : cols) s += fmt::format(" {:>13}", c);
  s += "\n";
  for (int i = 0; i < g.rows(); ++i) {
    s += fmt::format("  {:<12}", rows[i]);
    for (int j = 0; j < g.cols(); ++j) {
      const double v = std::abs(g(i, j)) < 1e-12 * scale ? 0.0 : g(i, j);
      s += std::isfinite(v) ? fmt::format(" {:13.6g}", v) : fmt::format(" {:>13}", "inf");
    }
    s += "\n";
  }
  return s;
}

void WriteTable(const std::string& aircraft, const std::string& path, const LoopSpec& spec,
                const SpecAnalysis& a) {
  std::vector<std::string> refs, noises;
  for (const SpecFeedback& f : spec.feedback) refs.push_back("r " + f.name);
  for (const std::string& y : spec.outputs) noises.push_back("n " + y);
  std::string s = aircraft + "\n";
  s += fmt::format("loop spec  {}: controls {}; outputs {}; feedback {}\n", path,
                   Join(spec.controls), Join(spec.outputs), [&] {
                     std::vector<std::string> names;
                     for (const SpecFeedback& f : spec.feedback) names.push_back(f.name);
                     return Join(names);
                   }());
  s += fmt::format("closed loop  {} ({} poles; mode: followed from the open loop along the gain)\n",
                   a.stable ? "STABLE" : "UNSTABLE", a.poles.size());
  for (const NamedPole& p : a.poles)
    if (p.pole.imag() >= 0) s += PoleText(p);
  const SpecNyquist& n = a.nyquist;
  s += fmt::format(
      "generalized Nyquist  det(I + F H): P = {} open-loop unstable, N = {} clockwise "
      "encirclements of 0, Z = N + P = {} ({} closed-loop poles in the right half-plane)\n",
      n.open_loop_unstable, n.encirclements, n.closed_loop_unstable, n.closed_loop_unstable_poles);
  s += "loop margins  each loop broken at its own point, the others closed\n";
  for (const SpecLoopMargins& l : a.loops)
    s += fmt::format("  {:<14} {}\n", l.name, MarginText(l.margins));
  s += GainTable("DC gains G_yr(0)  (rows: outputs y; columns: references r)", a.dc_yr,
                 spec.outputs, refs);
  s += GainTable("DC gains G_yn(0)  (columns: sensor noises n)", a.dc_yn, spec.outputs, noises);
  s += GainTable("DC gains G_yg(0)  (columns: gusts g, m/s)", a.dc_yg, spec.outputs, spec.gusts);
  std::cout << s;
}

void WriteJson(const std::string& aircraft, const OperatingPoint& op, const SpecAnalysis& a) {
  JsonWriter json;
  BeginCaseJson(json, aircraft, op.condition, op.trim);
  auto names = [&](const std::string& key, const std::vector<std::string>& v) {
    json.Key(key).BeginArray();
    for (const std::string& s : v) json.Value(s);
    json.EndArray();
  };
  const SpecClosedLoop& cl = a.closed_loop;
  json.Key("closed_loop").BeginObject().Field("stable", a.stable);
  json.Key("poles").BeginArray();
  for (const NamedPole& p : a.poles)
    json.BeginObject()
        .Field("re", p.pole.real())
        .Field("im", p.pole.imag())
        .Field("mode", p.name)
        .EndObject();
  json.EndArray();
  names("states", cl.states);
  names("inputs", cl.inputs);
  names("outputs", cl.outputs);
  json.Key("A");
  WriteMatrixJson(json, cl.A);
  json.Key("B");
  WriteMatrixJson(json, cl.B);
  json.Key("C");
  WriteMatrixJson(json, cl.C);
  json.Key("D");
  WriteMatrixJson(json, cl.D);
  json.EndObject();
  json.Key("nyquist")
      .BeginObject()
      .Field("open_loop_unstable", a.nyquist.open_loop_unstable)
      .Field("encirclements", a.nyquist.encirclements)
      .Field("closed_loop_unstable", a.nyquist.closed_loop_unstable)
      .Field("closed_loop_unstable_poles", a.nyquist.closed_loop_unstable_poles)
      .EndObject();
  json.Key("loops").BeginArray();
  for (const SpecLoopMargins& l : a.loops) {
    const StabilityMargins& m = l.margins;
    json.BeginObject().Field("at", l.name);
    WriteHeadlineMargins(json, m);
    json.EndObject();
  }
  json.EndArray();
  json.Key("dc_gains").BeginObject();
  json.Key("G_yr");
  WriteMatrixJson(json, a.dc_yr);
  json.Key("G_yn");
  WriteMatrixJson(json, a.dc_yn);
  json.Key("G_yg");
  WriteMatrixJson(json, a.dc_yg);
  json.EndObject().EndObject();
  std::cout << json.str() << "\n";
}

// --plot with --nonlinear: the measured outputs (perturbations from trim, SI) and the applied
// controls (deg; throttle 0..1) against time.
void PlotRun(const std::string& aircraft, const LoopSpec& spec, const SpecRun& run,
             const std::string& path) {
  const std::vector<double>& t = run.simulation.trajectory.t;
  PlotPanel y{"measured outputs y, perturbation from trim (SI: rad, rad/s, m/s)",
              "t (s)",
              "y (SI)",
              false,
              {}};
  for (std::size_t i = 0; i < spec.outputs.size(); ++i)
    y.series.push_back({spec.outputs[i], t, run.outputs[i], false});
  PlotPanel u{"controls applied (deg; throttle 0..1)", "t (s)", "control", false, {}};
  for (const std::string& name : spec.controls) {
    const int ci = *ControlIndexOf(name);
    PlotSeries us{name, t, {}, false};
    for (const ControlVector<double>& cv : run.simulation.controls)
      us.y.push_back(cv[ci] * (ci == kThrottle ? 1.0 : 1.0 / kDegToRad));
    u.series.push_back(us);
  }
  Plot plot;
  plot.title = aircraft + ": nonlinear closed loop of the spec";
  plot.columns = 2;
  plot.panels = {y, u};
  DrawPlot(plot, path);
}

// --nonlinear: the spec's loop around the nonlinear aircraft from trim (CVODE).
void RunNonlinear(const Case& c, const TrimResult& trim, const LoopSpec& spec,
                  const LoopSpecOptions& o, bool json_output) {
  SimulationOptions sim;
  sim.duration = o.duration;
  sim.rate = o.rate;
  const SpecRun run = SimulateLoopSpec(c.aircraft, trim, spec, sim);
  std::size_t n_sat = 0;
  for (bool b : run.saturated) n_sat += b;
  if (!o.csv.empty()) {
    std::vector<CsvColumn> extra;
    for (std::size_t i = 0; i < spec.outputs.size(); ++i)
      extra.push_back({"y_" + spec.outputs[i], run.outputs[i]});
    for (std::size_t k = 0; k < spec.controls.size(); ++k)
      extra.push_back({"command_" + spec.controls[k], run.commands[k]});
    std::vector<double> saturated;
    for (bool b : run.saturated) saturated.push_back(b ? 1.0 : 0.0);
    extra.push_back({"saturated", saturated});
    WriteFileAtomically(o.csv, ResponseCsv(run.simulation, extra));
  }
  if (!o.plot.empty()) PlotRun(c.aircraft.name, spec, run, o.plot);
  const std::size_t samples = run.simulation.trajectory.t.size();
  if (json_output) {
    JsonWriter json;
    json.BeginObject().Field("model", "nonlinear").Field("duration", run.simulation.t_end);
    json.Key("final_outputs").BeginObject();
    for (std::size_t i = 0; i < spec.outputs.size(); ++i)
      json.Field(spec.outputs[i], run.outputs[i].back());
    json.EndObject();
    json.Field("saturated_samples", static_cast<double>(n_sat));
    json.Field("completed", !run.simulation.stop_reason).EndObject();
    std::cout << json.str() << "\n";
  } else if (o.csv != "-" && o.plot != "-") {
    std::string finals;
    for (std::size_t i = 0; i < spec.outputs.size(); ++i)
      finals += fmt::format("{}{} {:.6g}", i ? ", " : "", spec.outputs[i], run.outputs[i].back());
    std::cout << fmt::format(
        "nonlinear  closed loop {:g} s from trim: final y (SI) {}; {} of {} samples at a control "
        "limit\n",
        run.simulation.t_end, finals, n_sat, samples);
  }
  if (run.simulation.stop_reason)
    throw NoSolutionError(
        fmt::format("the closed loop left the model's validity at t = {:.4g} s: {}",
                    run.simulation.t_end, *run.simulation.stop_reason));
}

}  // namespace

void RejectFlagsWithoutEffect(const CLI::App& loop, bool nonlinear) {
  for (const char* flag :
       {"--sensor-x", "--derivative-filter", "--derivative-on", "--proportional-on",
        "--sensor-gain", "--sensor-lag", "--washout", "--actuator-lag", "--sign", "--reference",
        "--disturbance", "--disturbance-amplitude", "--wmin", "--wmax", "--points", "--locus"})
    if (loop.count(flag) > 0)
      throw InputError(std::string(flag) +
                       ": has no effect with --spec (the spec file describes the loop; its "
                       "reference is the file's `step`)");
  for (const char* flag : {"--duration", "--rate"})
    if (!nonlinear && loop.count(flag) > 0)
      throw InputError(std::string(flag) + ": with --spec, only with --nonlinear");
}

void RunLoopSpec(const CommonOptions& common, const TrimOptions& trim,
                 const LoopSpecOptions& options) {
  if ((options.csv == "-") + (options.plot == "-") + common.json > 1)
    throw InputError("--csv -, --plot - and --json all write on stdout: choose one");
  const LoopSpec spec = LoadLoopSpec(options.path);
  const Case c = LoadCase(common, trim);
  const OperatingPoint op = OperatingPointOf(c, trim);
  // The linear model's closed loop checks the spec's names before a nonlinear run too.
  const SpecAnalysis a = LoopSpecAt(c.aircraft, op, spec);
  if (options.nonlinear) {
    if (!op.trim) throw InputError(c.aircraft.name + ": --nonlinear needs an `aerodynamics` block");
    RunNonlinear(c, *op.trim, spec, options, common.json);
    return;
  }
  if (!options.csv.empty()) throw InputError("--csv: with --spec, only with --nonlinear");
  if (!options.plot.empty())
    throw InputError("--plot: with --spec, only with --nonlinear (the time history)");
  if (common.json)
    WriteJson(c.aircraft.name, op, a);
  else
    WriteTable(c.aircraft.name, options.path, spec, a);
}

}  // namespace flightsim::cli
