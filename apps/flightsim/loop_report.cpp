// The linear PID loop's reports: the table and the JSON of its margins, poles and figures, and
// the Nyquist/Nichols CSV.
#include <fmt/format.h>

#include <cmath>
#include <complex>
#include <iostream>

#include "loop_json.hpp"
#include "loop_pid.hpp"
#include "units.hpp"

namespace flightsim::cli {

namespace {

std::string ActionName(LoopAction a) {
  return a == LoopAction::kMeasurement ? "measurement" : "error";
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

}  // namespace

std::string NyquistCsv(const LoopFrequencyData& d) {
  std::string s = "frequency,re,im,magnitude_db,phase_deg\n";
  for (std::size_t k = 0; k < d.frequency.size(); ++k)
    s += fmt::format("{:.10g},{:.10g},{:.10g},{:.10g},{:.10g}\n", d.frequency[k], d.re[k], d.im[k],
                     d.magnitude_db[k], d.phase_deg[k]);
  return s;
}

void WriteLoopJson(const LoopOptions& o, const LoopAnalysis& a, const LoopPlant& plant,
                   const ClosedLoopStep* step, const Regulator* regulator, const LoopUnit& unit) {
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

void WriteLoopTable(const LoopOptions& o, const Case& c, const LoopAnalysis& a,
                    const LoopPlant& plant, const ClosedLoopStep* step, const Regulator* regulator,
                    const LoopUnit& typed) {
  const LoopUnit unit = InTable(typed);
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
                    f.final_value * unit.scale, unit.name, ValueOrNone(f.rise_time, "{:.3f}", " s"),
                    ValueOrNone(f.overshoot_percent, "{:.2f}", " %"),
                    ValueOrNone(f.settling_time, "{:.2f}", " s"));
  } else {
    s += "  no step figures (unstable, or G_yr(0) is 0)\n";
  }
  std::cout << s;
}
}  // namespace flightsim::cli
