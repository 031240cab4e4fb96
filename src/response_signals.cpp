// The signals of a response sample (response_signals.hpp).
#include "flightsim/response_signals.hpp"

#include "flightsim/air_data.hpp"
#include "flightsim/dynamics.hpp"
#include "flightsim/environment.hpp"
#include "flightsim/linearize.hpp"
#include "flightsim/output_signals.hpp"

namespace flightsim {

ResponseSignalVector ResponseSignalsAt(const SimulationResult& r, std::size_t k) {
  ResponseSignalVector s;
  const StateVector<double> x = r.trajectory.State(k);
  for (int i = 0; i < kNumStates; ++i) s[i] = x[i];
  Environment env;
  env.reference_altitude = r.reference_altitude;
  const double altitude = r.reference_altitude - x[kZ];
  const AirData<double> air = ComputeAirData(Vector3<double>(x.segment<3>(kU)), altitude, env);
  s[kResponseAirspeed] = air.V;
  s[kResponseAlpha] = air.alpha;
  s[kResponseBeta] = air.beta;
  s[kResponseAltitude] = altitude;
  for (int c = 0; c < kNumControls; ++c) s[kResponseControls + c] = r.controls[k][c];
  return s;
}

namespace {

// The output columns of one evaluation of OutputSignals' order.
ResponseOutputVector OutputColumns(const OutputSignalVector& y) {
  return {y[0], y[1], y[3], y[4]};  // nz, nz_sensor, gamma, ay
}

Environment EnvironmentAt(const TrimResult& start, const InputHistory& inputs, double t) {
  Environment env = start.environment;
  const InputValue in = inputs.At(t);
  env.wind_E = in.wind_E;
  env.wind_rate_E = in.wind_rate_E;
  return env;
}

}  // namespace

std::vector<ResponseOutputVector> NonlinearResponseOutputs(const Aircraft& aircraft,
                                                           const TrimResult& start,
                                                           const InputHistory& inputs,
                                                           const SimulationResult& run,
                                                           double sensor_x) {
  std::vector<ResponseOutputVector> out;
  for (std::size_t k = 0; k < run.trajectory.t.size(); ++k) {
    const StateVector<double> x = run.trajectory.State(k);
    out.push_back(OutputColumns(
        NonlinearOutputSignals(aircraft, x, run.controls[k],
                               EnvironmentAt(start, inputs, run.trajectory.t[k]), sensor_x)));
  }
  return out;
}

std::vector<ResponseOutputVector> LinearResponseOutputs(const Aircraft& aircraft,
                                                        const TrimResult& start,
                                                        const InputHistory& inputs,
                                                        const SimulationResult& run,
                                                        double sensor_x) {
  const OutputSignals rows =
      OutputSignalsAt(Linearize(aircraft, start, Axes::kBody), start, sensor_x);
  const Environment env0 = EnvironmentAt(start, inputs, 0.0);
  const OutputSignalVector y0 = NonlinearOutputSignals(aircraft, start.x, start.u, env0, sensor_x);
  const StateVector<double> f0 = EvaluateModel(aircraft, start.x, start.u, env0).x_dot;
  std::vector<ResponseOutputVector> out;
  for (std::size_t k = 0; k < run.trajectory.t.size(); ++k) {
    const StateVector<double> dx = run.trajectory.State(k) - start.x - f0 * run.trajectory.t[k];
    const ControlVector<double> du = run.controls[k] - start.u;
    out.push_back(OutputColumns(y0 + rows.C * dx + rows.D * du));
  }
  return out;
}

}  // namespace flightsim
