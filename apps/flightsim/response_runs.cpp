// The runs of a time response: the signals shown and their display units, the integrator's
// statistics, the differences between the linear and nonlinear runs, why a run stopped.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "flightsim/response_signals.hpp"
#include "response_report.hpp"
#include "units.hpp"

namespace flightsim::cli {
namespace {

// A dimensional signal in the table units (--units): in imperial the airspeed V in kt, as trim
// prints it and as a pilot reads it; the velocity components u, v, w in ft/s, as the linear
// model's states (linearize, tf); altitude and x, y, z in ft.
SignalDisplay InTable(const char* si_unit, ImperialSpeed speed = ImperialSpeed::kKnot) {
  const Shown shown = InTableUnits(1.0, si_unit, speed);
  return {shown.value, shown.unit};
}

std::string StatsText(const IntegratorStats& s, const ResponseOptions& o, const char* run = "") {
  return fmt::format(
      "integration  {}CVODE {} (Newton, dense, exact Jacobian), rtol {:g}, atol {:g}: {} steps, "
      "{} RHS evaluations, {} Jacobian evaluations, {} error-test failures, {} restarts\n",
      run, s.method == IntegrationMethod::kAdams ? "Adams-Moulton" : "BDF", o.rtol, o.atol, s.steps,
      s.rhs_evaluations, s.jacobian_evaluations, s.error_test_failures, s.restarts);
}

}  // namespace

SignalDisplay DisplayOf(int signal) {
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

std::string StatsText(const Runs& runs, const ResponseOptions& o) {
  if (!runs.Both()) return StatsText(runs.Main().stats, o);
  return StatsText(runs.nonlinear->stats, o, "nonlinear: ") +
         StatsText(runs.linear->stats, o, "linear:    ");
}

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
}  // namespace flightsim::cli
