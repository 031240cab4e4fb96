// The JSON report of a time response.
#include "flightsim/response_signals.hpp"
#include "json.hpp"
#include "response_report.hpp"

namespace flightsim::cli {
namespace {

void WriteStatsJson(JsonWriter& json, const IntegratorStats& s) {
  json.BeginObject()
      .Field("steps", static_cast<double>(s.steps))
      .Field("rhs_evaluations", static_cast<double>(s.rhs_evaluations))
      .Field("jacobian_evaluations", static_cast<double>(s.jacobian_evaluations))
      .Field("error_test_failures", static_cast<double>(s.error_test_failures))
      .Field("nonlinear_iterations", static_cast<double>(s.nonlinear_iterations))
      .Field("nonlinear_convergence_failures",
             static_cast<double>(s.nonlinear_convergence_failures))
      .Field("restarts", s.restarts)
      .Field("last_step", s.last_step)
      .Field("last_order", s.last_order)
      .Field("method", std::string(IntegrationMethodName(s.method)))
      .Field("stiffness_ratio", s.stiffness_ratio)
      .EndObject();
}

const char* ModelName(const Runs& runs) {
  if (runs.Both()) return "compare";
  return runs.nonlinear ? "nonlinear" : "linear";
}

// "extremes": {"x": {"min", "t_min", "max", "t_max"}, ...} of the states, V, alpha, beta and
// altitude from CVODE's dense output (SI, rad); nothing when the run has none.
void WriteExtremesJson(JsonWriter& json, const SimulationResult& r) {
  if (r.extremes.empty()) return;
  json.Key("extremes").BeginObject();
  for (int i = 0; i < kNumExtremeSignals; ++i) {
    const SignalExtremes& e = r.extremes[i];
    json.Key(kResponseSignalNames[i]).BeginObject().Field("min", e.min).Field("t_min", e.t_min);
    json.Field("max", e.max).Field("t_max", e.t_max).EndObject();
  }
  json.EndObject();
}

void WriteFinalJson(JsonWriter& json, const SimulationResult& r, std::size_t last) {
  const ResponseSignalVector fin = ResponseSignalsAt(r, last);
  json.BeginObject().Field("t", r.trajectory.t[last]);
  for (int i = 0; i < kNumResponseSignals; ++i) json.Field(kResponseSignalNames[i], fin[i]);
  json.EndObject();
}

}  // namespace

std::string ResponseJson(const Case& c, const TrimResult& trim, const ResponseInput& input,
                         const Runs& runs, double rate) {
  const SimulationResult& r = runs.Main();
  const std::size_t last = runs.Size() - 1;
  const double t_end = r.trajectory.t[last];
  JsonWriter json;
  BeginCaseJson(json, c.aircraft.name, trim.condition, trim);
  json.Key("input").BeginObject().Field("kind", input.kind).Field("description", input.description);
  json.EndObject();
  json.Field("model", ModelName(runs)).Field("rate", rate).Field("duration", t_end);
  const std::optional<std::string> stop = StopMessage(runs);
  json.Key("stop").BeginObject().Field("completed", !stop);
  json.Field("time", t_end);
  if (stop && !runs.Both())
    json.Field("reason", *r.stop_reason);
  else if (stop)
    json.Field("reason", *stop);
  else
    json.Key("reason").Null();
  json.EndObject();
  json.Key("final");
  WriteFinalJson(json, r, last);
  json.Key("stats");
  WriteStatsJson(json, r.stats);
  if (runs.Both()) {
    json.Key("linear").BeginObject().Key("final");
    WriteFinalJson(json, *runs.linear, last);
    json.Key("stats");
    WriteStatsJson(json, runs.linear->stats);
    WriteExtremesJson(json, *runs.linear);
    json.EndObject().Key("differences").BeginObject();
    for (const Difference& d : Differences(runs)) {
      json.Key(kResponseSignalNames[d.signal])
          .BeginObject()
          .Field("largest", d.largest)
          .Field("t", d.t);
      json.Field("excursion", d.excursion).EndObject();
    }
    json.EndObject();
  }
  WriteExtremesJson(json, r);
  json.EndObject();
  return json.str() + "\n";
}
}  // namespace flightsim::cli
