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
#include "loop_spec.hpp"
#include "output_file.hpp"
#include "plot.hpp"
#include "plot_charts.hpp"
#include "range.hpp"
#include "response.hpp"
#include "units.hpp"

namespace flightsim::cli {
namespace {

struct Options {
  CommonOptions common;
  TrimOptions trim;
  std::string input, output, measure;
  std::optional<double> sensor_x;  // m, nz_sensor's position
  std::vector<double> pid;
  LoopDesign design;
  double reference = 1.0;
  std::string disturbance;  // gust, noise or input: the regulator view
  double disturbance_amplitude = 1.0;
  double wmin = 1e-3, wmax = 1e2;
  int points = 200;
  std::string csv, plot;
  std::string locus;  // KMIN:KMAX[:N]
  bool nonlinear = false;
  double duration = 30, rate = 20;
  std::string spec;  // --spec FILE: the general loop (loop_spec.cpp) instead of --input/--pid
};

using Measure = std::vector<std::pair<std::string, double>>;

// --output theta, or --measure q=1,theta=0.5.
Measure ParseMeasure(const Options& o) {
  if (!o.output.empty()) return {{o.output, 1.0}};
  Measure m;
  std::size_t start = 0;
  while (start <= o.measure.size()) {
    const std::size_t end = std::min(o.measure.find(',', start), o.measure.size());
    const std::string item = o.measure.substr(start, end - start);
    const std::size_t eq = item.find('=');
    const Decimal gain =
        eq == std::string::npos ? Decimal{} : ReadDecimal(std::string_view(item).substr(eq + 1));
    if (eq == std::string::npos || eq == 0 || gain.fit == DecimalFit::kNotDecimal)
      throw InputError("--measure: expected SIGNAL=GAIN[,SIGNAL=GAIN...], got '" + item + "'");
    if (gain.fit != DecimalFit::kFits)
      throw InputError("--measure: the gain of '" + item + "' " + DecimalFitText(gain.fit));
    m.push_back({item.substr(0, eq), gain.value});
    start = end + 1;
  }
  return m;
}

bool IsRate(const std::string& s) { return s == "p" || s == "q" || s == "r"; }

// Display scale of the measured signal: deg (deg/s) for angles and rates, m/s for velocities,
// g for a load factor, m for altitude, m/s^2 for ay.
struct Unit {
  double scale;
  std::string name;
};
Unit UnitOf(const Measure& m) {
  const std::string& s = m.front().first;
  if (s == "u" || s == "w" || s == "V" || s == "v") return {1.0, "m/s"};
  if (s == "nz" || s == "nz_sensor") return {1.0, "g"};
  if (s == "altitude") return {1.0, "m"};
  if (s == "ay") return {1.0, "m/s^2"};
  return {1.0 / kDegToRad, IsRate(s) ? "deg/s" : "deg"};
}

// The measured signal's unit in the tables and plots (--units imperial: ft, ft/s, ft/s^2; deg
// and g as they are): scale from SI and name. The typed --reference stays in UnitOf's unit.
Unit InTable(const Unit& u) {
  const Shown shown = InTableUnits(u.scale, u.name, ImperialSpeed::kFootPerSecond);
  return {shown.value, shown.unit};
}

std::string ActionName(LoopAction a) {
  return a == LoopAction::kMeasurement ? "measurement" : "error";
}

std::string Opt(std::optional<double> v, const char* fmt_spec, const char* unit) {
  return v ? fmt::format(fmt::runtime(fmt_spec), *v) + unit : "none";
}

std::string Pole(std::complex<double> p) {
  std::string s = fmt::format("{:12.6f}", p.real());
  if (p.imag() != 0.0) s += fmt::format(" {:+.6f}i", p.imag());
  if (std::abs(p.imag()) > 0.0 && p.imag() > 0) {
    const double wn = std::abs(p);
    s += fmt::format("   omega_n {:.4f} rad/s, zeta {:.4f}", wn, -p.real() / wn);
  } else if (p.imag() == 0.0 && p.real() != 0.0) {
    s += fmt::format("   tau {:.4f} s", -1.0 / p.real());
  }
  return s;
}

std::string NyquistCsv(const LoopFrequencyData& d) {
  std::string s = "frequency,re,im,magnitude_db,phase_deg\n";
  for (std::size_t k = 0; k < d.frequency.size(); ++k)
    s += fmt::format("{:.10g},{:.10g},{:.10g},{:.10g},{:.10g}\n", d.frequency[k], d.re[k], d.im[k],
                     d.magnitude_db[k], d.phase_deg[k]);
  return s;
}

// The regulator view (--disturbance): the closed loop's and the open plant's responses to one
// disturbance step, with no reference.
struct Regulator {
  std::string kind;  // gust, noise, input
  LoopInput input = kGustInput;
  double amplitude = 1;  // as given: m/s, the measured signal's unit, deg (throttle: 0..1)
  std::string unit;
  DisturbanceResponse closed;
  std::optional<DisturbanceResponse> open;  // the plant alone (gust, input)
};

// The --disturbance step: its loop input, its unit as given and its size in SI.
struct DisturbanceStepSize {
  LoopInput input = kGustInput;
  std::string unit;
  double si = 0;
};
DisturbanceStepSize DisturbanceOf(const Options& o, const Unit& unit) {
  const double a = o.disturbance_amplitude;
  if (o.disturbance == "gust") return {kGustInput, "m/s", a};
  if (o.disturbance == "noise") return {kNoiseInput, unit.name, a / unit.scale};
  const bool throttle = o.input == "throttle";
  return {kInputDisturbance, throttle ? "(0..1)" : "deg", throttle ? a : a * kDegToRad};
}

Regulator MakeRegulator(const Options& o, const LoopAnalysis& a, const LoopPlant& plant,
                        const Unit& unit) {
  Regulator g;
  g.kind = o.disturbance;
  g.amplitude = o.disturbance_amplitude;
  const DisturbanceStepSize size = DisturbanceOf(o, unit);
  g.input = size.input;
  g.unit = size.unit;
  RegulatorResponses r = RegulatorResponsesOf(plant, a, g.input, size.si);
  g.closed = std::move(r.closed);
  g.open = std::move(r.open);
  return g;
}

std::string RegulatorText(const RegulatorFigures& f, const std::string& signal, const Unit& unit) {
  return fmt::format(
      "peak {} {:.4f} {} at {:.3f} s, within 5% of the peak from {}, residual {:.4f} {}", signal,
      f.peak * unit.scale, unit.name, f.peak_time, Opt(f.recovery_time, "{:.2f}", " s"),
      f.residual * unit.scale, unit.name);
}

void RegulatorJson(JsonWriter& json, const std::optional<RegulatorFigures>& f) {
  json.Field("peak", f ? std::optional<double>(f->peak) : std::nullopt);
  json.Field("peak_time", f ? std::optional<double>(f->peak_time) : std::nullopt);
  json.Field("recovery_time", f ? f->recovery_time : std::nullopt);
  json.Field("residual", f ? std::optional<double>(f->residual) : std::nullopt);
}

PlotSeries Segment(const std::string& label, double x0, double y0, double x1, double y1,
                   bool dashed = true) {
  return {label, {x0, x1}, {y0, y1}, dashed};
}

// y(t) of a linear response in the display unit, at most ~2000 points drawn.
PlotSeries TimeSeries(const std::string& label, const TimeResponse& r, const Unit& unit,
                      bool dashed = false) {
  PlotSeries y{label, {}, {}, dashed};
  const std::size_t stride = r.t.size() / 2000 + 1;
  for (std::size_t k = 0; k < r.t.size(); k += stride) {
    y.x.push_back(r.t[k]);
    y.y.push_back(r.y[k] * unit.scale);
  }
  return y;
}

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
PlotPanel TimePanel(const ClosedLoopStep* step, const Regulator* regulator, const Unit& unit) {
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

void WriteJson(const Options& o, const LoopAnalysis& a, const LoopPlant& plant,
               const ClosedLoopStep* step, const Regulator* regulator, const Unit& unit) {
  JsonWriter json;
  json.BeginObject().Field("input", o.input).Field("output", plant.block.output);
  json.Key("pid").BeginObject();
  json.Field("kp", o.design.kp).Field("ki", o.design.ki).Field("kd", o.design.kd).EndObject();
  const StabilityMargins& m = a.margins;
  json.Key("open_loop").BeginObject();
  WriteHeadlineMargins(json, m);
  json.Key("phase_crossovers").BeginArray();
  for (const PhaseCrossover& p : m.phase_crossovers)
    json.BeginObject()
        .Field("frequency", p.frequency)
        .Field("gain_margin_db", p.gain_margin_db)
        .EndObject();
  json.EndArray().Key("gain_crossovers").BeginArray();
  for (const GainCrossover& g : m.gain_crossovers)
    json.BeginObject()
        .Field("frequency", g.frequency)
        .Field("phase_margin_deg", g.phase_margin_deg)
        .EndObject();
  json.EndArray();
  json.Field("unstable_poles", a.nyquist.open_loop_unstable)
      .Field("encirclements", a.nyquist.encirclements);
  json.Key("poles").BeginArray();
  for (const std::complex<double>& p : a.open_loop_tf.poles)
    json.BeginObject().Field("re", p.real()).Field("im", p.imag()).EndObject();
  json.EndArray().EndObject();
  json.Key("closed_loop").BeginObject().Key("poles").BeginArray();
  for (std::size_t i = 0; i < a.closed_loop_poles.size(); ++i)
    json.BeginObject()
        .Field("re", a.closed_loop_poles[i].real())
        .Field("im", a.closed_loop_poles[i].imag())
        .Field("mode", a.closed_loop_modes[i])
        .EndObject();
  json.EndArray().Field("stable", a.stable);
  json.Field("nyquist_unstable_poles", a.nyquist.closed_loop_unstable);
  json.Key("states").BeginArray();
  for (const std::string& s : a.closed_loop.states) json.Value(s);
  json.EndArray();
  if (step) {
    json.Key("step").BeginObject().Field("reference", o.reference / unit.scale);
    const std::optional<StepFigures>& f = step->figures;
    json.Field("final_value", f ? std::optional<double>(f->final_value) : std::nullopt);
    json.Field("rise_time", f ? f->rise_time : std::nullopt);
    json.Field("overshoot_percent", f ? f->overshoot_percent : std::nullopt);
    json.Field("settling_time", f ? f->settling_time : std::nullopt);
    json.EndObject();
  }
  if (regulator) {
    json.Key("disturbance").BeginObject().Field("kind", regulator->kind);
    json.Field("amplitude", regulator->amplitude).Field("unit", regulator->unit);
    RegulatorJson(json, regulator->closed.figures);
    json.Key("open_loop").BeginObject();
    RegulatorJson(json, regulator->open ? regulator->open->figures : std::nullopt);
    json.EndObject().EndObject();
  }
  json.EndObject();
  json.Key("design").BeginObject();
  json.Field("sign", o.design.sign)
      .Field("derivative_filter", o.design.derivative_filter)
      .Field("sensor_gain", o.design.sensor_gain)
      .Field("sensor_lag", o.design.sensor_lag)
      .Field("washout", o.design.washout)
      .Field("actuator_lag", o.design.actuator_lag)
      .Field("proportional_on", ActionName(o.design.proportional_on))
      .Field("derivative_on", ActionName(o.design.derivative_on))
      .Field("gust", plant.gust.empty() ? std::string("none") : plant.gust)
      .EndObject();
  json.EndObject();
  std::cout << json.str() << "\n";
}

void WriteTable(const Options& o, const Case& c, const LoopAnalysis& a, const LoopPlant& plant,
                const ClosedLoopStep* step, const Regulator* regulator, const Unit& typed) {
  const Unit unit = InTable(typed);
  std::string s = c.aircraft.name + "\n";
  s += fmt::format(
      "loop       {} -> {}, {} feedback, J(s) = KI/s + KP + KD s/(tau_d s + 1): KP {:g}, KI {:g}, "
      "KD {:g}, tau_d {:g} s\n",
      plant.block.output, o.input, o.design.sign < 0 ? "negative" : "positive", o.design.kp,
      o.design.ki, o.design.kd, o.design.derivative_filter);
  s += fmt::format(
      "           sensor {:g}/({:g} s + 1), washout {:g} s, actuator lag {:g} s "
      "(0: none)\n",
      o.design.sensor_gain, o.design.sensor_lag, o.design.washout, o.design.actuator_lag);
  if (o.design.derivative_on != LoopAction::kError ||
      o.design.proportional_on != LoopAction::kError)
    s += fmt::format("           KP on the {}, KD on the {} (the measurement: -z, e with r = 0)\n",
                     ActionName(o.design.proportional_on), ActionName(o.design.derivative_on));
  const StabilityMargins& m = a.margins;
  s += "open loop  L(s) = J A F H W\n";
  s += "  gain margin    " +
       (m.gain_margin ? fmt::format("{:.3f} dB at {:.4f} rad/s", m.gain_margin->gain_margin_db,
                                    m.gain_margin->frequency)
                      : std::string("none (no phase crossover)")) +
       "\n";
  s += "  phase margin   " +
       (m.phase_margin ? fmt::format("{:.3f} deg at {:.4f} rad/s", m.phase_margin->phase_margin_deg,
                                     m.phase_margin->frequency)
                       : std::string("none (no gain crossover)")) +
       "\n";
  if (m.phase_crossovers.size() > 1 || m.gain_crossovers.size() > 1) {
    for (const PhaseCrossover& p : m.phase_crossovers)
      s += fmt::format("    phase crossover {:10.4f} rad/s   GM {:8.3f} dB\n", p.frequency,
                       p.gain_margin_db);
    for (const GainCrossover& g : m.gain_crossovers)
      s += fmt::format("    gain crossover  {:10.4f} rad/s   PM {:8.3f} deg\n", g.frequency,
                       g.phase_margin_deg);
  }
  s += fmt::format(
      "  Nyquist        P = {} open-loop unstable, N = {} clockwise encirclements of "
      "-1, Z = N + P = {}\n",
      a.nyquist.open_loop_unstable, a.nyquist.encirclements, a.nyquist.closed_loop_unstable);
  s += fmt::format("closed loop  {} ({} poles)\n", a.stable ? "STABLE" : "UNSTABLE",
                   a.closed_loop_poles.size());
  for (std::size_t i = 0; i < a.closed_loop_poles.size(); ++i)
    if (a.closed_loop_poles[i].imag() >= 0)
      s += fmt::format("  {:<24}", a.closed_loop_modes[i]) + Pole(a.closed_loop_poles[i]) + "\n";
  if (regulator) {
    const Regulator& g = *regulator;
    const Shown amplitude = InTableUnits(g.amplitude, g.unit, ImperialSpeed::kFootPerSecond);
    s += fmt::format("disturbance  {} {:g} {} step, no reference (linear)\n",
                     g.kind == "gust"    ? "gust " + plant.gust
                     : g.kind == "noise" ? "sensor bias"
                                         : o.input,
                     amplitude.value, amplitude.unit);
    const std::string& y = plant.block.output;
    s += "  closed loop  " +
         (g.closed.figures ? RegulatorText(*g.closed.figures, y, unit)
                           : std::string("no figures (unstable, or no response)")) +
         "\n";
    if (g.open)
      s += "  open loop    " +
           (g.open->figures ? RegulatorText(*g.open->figures, y, unit)
                            : std::string("no figures (the plant alone is not stable)")) +
           "\n";
    std::cout << s;
    return;
  }
  s += fmt::format("step       reference {:g} {} (linear closed loop)\n",
                   InTableUnits(o.reference, typed.name, ImperialSpeed::kFootPerSecond).value,
                   unit.name);
  if (step->figures) {
    const StepFigures& f = *step->figures;
    s +=
        fmt::format("  final {:.4f} {}, rise time {}, overshoot {}, settling (2%) {}\n",
                    f.final_value * unit.scale, unit.name, Opt(f.rise_time, "{:.3f}", " s"),
                    Opt(f.overshoot_percent, "{:.2f}", " %"), Opt(f.settling_time, "{:.2f}", " s"));
  } else {
    s += "  no step figures (unstable, or G_yr(0) is 0)\n";
  }
  std::cout << s;
}

// What the nonlinear run's --disturbance is, as the table names it ("gust w_g", ...).
std::string DisturbanceName(const Options& o) {
  if (o.disturbance == "gust")
    return o.input == "aileron" || o.input == "rudder" ? "gust v_g" : "gust w_g";
  return o.disturbance == "noise" ? "sensor bias" : o.input;
}

void RunNonlinear(const Options& o, const Case& c, const TrimResult& trim, const Measure& measure,
                  const std::string& signal, const Unit& typed) {
  const Unit unit = InTable(typed);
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

// --locus KMIN:KMAX[:N] (N default 101).
void RunLocus(const Options& o, const Case& c, const LoopPlant& plant) {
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
  auto o = std::make_shared<Options>();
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
    const auto unit = UnitOf(measure);  // loop.cpp's Unit, not units.hpp's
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
      RunNonlinear(*o, c, *op.trim, measure, plant.block.output, unit);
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
      WriteJson(*o, a, plant, step_ptr, regulator_ptr, unit);
    else if (o->csv != "-" && o->plot != "-")
      WriteTable(*o, c, a, plant, step_ptr, regulator_ptr, unit);
  });
}

}  // namespace flightsim::cli
