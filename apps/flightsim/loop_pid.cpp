// The PID loop's measured signal (--output, --measure) and its unit, and the regulator view's
// disturbance step and figures.
#include "loop_pid.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <string_view>

#include "flightsim/analysis_signals.hpp"
#include "flightsim/errors.hpp"
#include "flightsim/number_text.hpp"
#include "units.hpp"

namespace flightsim::cli {

namespace {

bool IsRate(const std::string& s) { return s == "p" || s == "q" || s == "r"; }

}  // namespace

Measure ParseMeasure(const LoopOptions& o) {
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

LoopUnit UnitOf(const Measure& m) {
  const std::string& s = m.front().first;
  if (s == "u" || s == "w" || s == "V" || s == "v") return {1.0, "m/s"};
  if (s == "nz" || s == "nz_sensor") return {1.0, "g"};
  if (s == "altitude") return {1.0, "m"};
  if (s == "ay") return {1.0, "m/s^2"};
  return {1.0 / kDegToRad, IsRate(s) ? "deg/s" : "deg"};
}

// The measured signal's unit in the tables and plots (--units imperial: ft, ft/s, ft/s^2; deg
// and g as they are): scale from SI and name. The typed --reference stays in UnitOf's unit.
LoopUnit InTable(const LoopUnit& u) {
  const Shown shown = InTableUnits(u.scale, u.name, ImperialSpeed::kFootPerSecond);
  return {shown.value, shown.unit};
}

std::string ValueOrNone(std::optional<double> v, const char* fmt_spec, const char* unit) {
  return v ? fmt::format(fmt::runtime(fmt_spec), *v) + unit : "none";
}

DisturbanceStepSize DisturbanceOf(const LoopOptions& o, const LoopUnit& unit) {
  const double a = o.disturbance_amplitude;
  if (o.disturbance == "gust") return {kGustInput, "m/s", a};
  if (o.disturbance == "noise") return {kNoiseInput, unit.name, a / unit.scale};
  const bool throttle = o.input == "throttle";
  return {kInputDisturbance, throttle ? "(0..1)" : "deg", throttle ? a : a * kDegToRad};
}

Regulator MakeRegulator(const LoopOptions& o, const LoopAnalysis& a, const LoopPlant& plant,
                        const LoopUnit& unit) {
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

std::string RegulatorText(const RegulatorFigures& f, const std::string& signal,
                          const LoopUnit& unit) {
  return fmt::format(
      "peak {} {:.4f} {} at {:.3f} s, within 5% of the peak from {}, residual {:.4f} {}", signal,
      f.peak * unit.scale, unit.name, f.peak_time, ValueOrNone(f.recovery_time, "{:.2f}", " s"),
      f.residual * unit.scale, unit.name);
}

void RegulatorJson(JsonWriter& json, const std::optional<RegulatorFigures>& f) {
  json.Field("peak", f ? std::optional<double>(f->peak) : std::nullopt);
  json.Field("peak_time", f ? std::optional<double>(f->peak_time) : std::nullopt);
  json.Field("recovery_time", f ? f->recovery_time : std::nullopt);
  json.Field("residual", f ? std::optional<double>(f->residual) : std::nullopt);
}
}  // namespace flightsim::cli
