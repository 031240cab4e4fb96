// The text summary of a time response: the trim, the input, the final state, the extremes.
#include <fmt/format.h>

#include <cmath>

#include "flightsim/response_signals.hpp"
#include "response_report.hpp"
#include "units.hpp"

namespace flightsim::cli {
namespace {

std::string DifferencesText(const Runs& runs) {
  std::string s = fmt::format("linear vs nonlinear, largest |linear - nonlinear| over {:g} s\n",
                              runs.nonlinear->t_end);
  s += fmt::format("  {:<10} {:>14} {:>10} {:>20} {:>9}\n", "", "difference", "at t (s)",
                   "nonlinear excursion", "ratio");
  for (const Difference& d : Differences(runs)) {
    const SignalDisplay disp = DisplayOf(d.signal);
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

}  // namespace

std::string ResponseSummary(const Case& c, const TrimResult& trim, const ResponseInput& input,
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
    const SignalDisplay d = DisplayOf(i);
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

}  // namespace flightsim::cli
