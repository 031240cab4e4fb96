// The facade's output-signal and regulator calls (include/flightsim/analysis_signals.hpp).
#include "flightsim/analysis_signals.hpp"

#include "flightsim/errors.hpp"
#include "flightsim/output_signals.hpp"

namespace flightsim {

ResponseOutputs ResponseOutputsOf(const Aircraft& aircraft, const OperatingPoint& op,
                                  const ResponseRequest& request, const ResponseRuns& runs,
                                  double sensor_x) {
  if (!op.trim)
    throw InputError("ResponseRequest::outputs: " + aircraft.name +
                     " has stability_derivatives only; the output signals need the nonlinear "
                     "model (an `aerodynamics` block)");
  ResponseOutputs out;
  if (runs.nonlinear)
    out.nonlinear =
        NonlinearResponseOutputs(aircraft, runs.start, request.inputs, *runs.nonlinear, sensor_x);
  if (runs.linear)
    out.linear =
        LinearResponseOutputs(aircraft, runs.start, request.inputs, *runs.linear, sensor_x);
  return out;
}

StateSpace OutputSignalBlockAt(const Aircraft& aircraft, const OperatingPoint& op,
                               const std::string& input,
                               const std::vector<std::pair<std::string, double>>& measure,
                               double sensor_x) {
  if (!op.trim)
    throw InputError("OutputSignalBlockAt(measure): " + aircraft.name +
                     " is a stability-derivatives file; the output signals nz, nz_sensor, "
                     "altitude, gamma, ay need the nonlinear model's trim (an `aerodynamics` "
                     "block)");
  return OutputSignalBlock(LinearModelAt(aircraft, op, Axes::kBody), *op.trim, input, measure,
                           sensor_x);
}

LoopPlant SignalLoopPlantAt(const Aircraft& aircraft, const OperatingPoint& op,
                            const std::string& input,
                            const std::vector<std::pair<std::string, double>>& measure,
                            double sensor_x) {
  if (!NeedsOutputSignals(measure)) return LoopPlantAt(aircraft, op, input, measure);
  return LoopPlantOf(OutputSignalBlockAt(aircraft, op, input, measure, sensor_x));
}

RegulatorResponses RegulatorResponsesOf(const LoopPlant& plant, const LoopAnalysis& analysis,
                                        LoopInput input, double amplitude) {
  if (input == kReferenceInput)
    throw InputError(
        "RegulatorResponsesOf(disturbance): the reference is not a disturbance (gust, noise or "
        "input)");
  if (input == kGustInput && plant.gust_B.isZero() && plant.gust_D == 0.0)
    throw InputError("RegulatorResponsesOf(disturbance): the plant " + plant.block.output + " -> " +
                     plant.block.input + " has no " + (plant.gust.empty() ? "gust" : plant.gust) +
                     " input (no w or v state)");
  RegulatorResponses r{DisturbanceStep(analysis, input, amplitude), std::nullopt};
  if (input != kNoiseInput) r.open = OpenLoopDisturbanceStep(plant, input, amplitude);
  return r;
}

}  // namespace flightsim
