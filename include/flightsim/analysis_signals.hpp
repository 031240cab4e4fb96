// The analysis facade's calls on output signals and the regulator view (beside analysis.hpp):
// the output signals of a time response, the loop plant of any measured signal (a state or an
// output signal of the linear model), and a closed loop's response to a disturbance with its
// open-loop counterpart. Library calls, value types in and out, no printing; messages name the
// API fields.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "flightsim/aircraft.hpp"
#include "flightsim/analysis.hpp"
#include "flightsim/loop.hpp"
#include "flightsim/response_signals.hpp"
#include "flightsim/state_space.hpp"

namespace flightsim {

// The output signals (nz, nz_sensor, gamma, ay: response_signals.hpp) of each run of `runs`,
// SimulateResponse(aircraft, op, request): NonlinearResponseOutputs of the nonlinear run,
// LinearResponseOutputs of the linear one, from the runs' start under request.inputs, nz_sensor
// `sensor_x` m ahead of the centre of mass; one vector per sample, empty for a run not made.
// InputError (field "ResponseRequest::outputs") without a trim (a stability-derivative set).
struct ResponseOutputs {
  std::vector<ResponseOutputVector> nonlinear, linear;
};
ResponseOutputs ResponseOutputsOf(const Aircraft& aircraft, const OperatingPoint& op,
                                  const ResponseRequest& request, const ResponseRuns& runs,
                                  double sensor_x = 0);

// The block `input` -> `measure` on the output signals (nz, nz_sensor at `sensor_x` m ahead of
// the centre of mass, altitude, gamma, ay, and states): OutputSignalBlock of the body-axes model
// at the trim of `op`. InputError (field "OutputSignalBlockAt(measure)") without a trim.
StateSpace OutputSignalBlockAt(const Aircraft& aircraft, const OperatingPoint& op,
                               const std::string& input,
                               const std::vector<std::pair<std::string, double>>& measure,
                               double sensor_x = 0);

// The plant of a loop at `op` measuring `measure`: LoopPlantAt where it names states, alpha, V
// and beta only; where it names an output signal (NeedsOutputSignals), LoopPlantOf the
// OutputSignalBlockAt block, with no gust input.
LoopPlant SignalLoopPlantAt(const Aircraft& aircraft, const OperatingPoint& op,
                            const std::string& input,
                            const std::vector<std::pair<std::string, double>>& measure,
                            double sensor_x = 0);

// The regulator view of a closed loop (no reference): the response of `analysis` (AnalyzeLoop
// of `plant`) to a step of `amplitude` in the disturbance `input` (kGustInput, m/s;
// kNoiseInput, the measured signal's SI unit; kInputDisturbance, the control's: rad, throttle
// 0..1), DisturbanceStep, and, but for the noise, the plant's alone (OpenLoopDisturbanceStep).
// InputError (field "RegulatorResponsesOf(disturbance)") for the reference input, or a gust on
// a plant without a gust input (no w or v state: the plant of an output signal has none).
struct RegulatorResponses {
  DisturbanceResponse closed;
  std::optional<DisturbanceResponse> open;
};
RegulatorResponses RegulatorResponsesOf(const LoopPlant& plant, const LoopAnalysis& analysis,
                                        LoopInput input, double amplitude);

}  // namespace flightsim
