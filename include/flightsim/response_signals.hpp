// The signals of a time response, one sample at a time: the interface's CSV columns after `t`
// (the 12 states, V, alpha, beta, altitude, the absolute controls), in SI and radians. The one
// list the command line's CSV, summary and JSON and the Python DataFrames read.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "flightsim/aircraft.hpp"
#include "flightsim/inputs.hpp"
#include "flightsim/simulation.hpp"
#include "flightsim/trim.hpp"
#include "flightsim/types.hpp"

namespace flightsim {

// Indices of the signals after the states: airspeed, angle of attack, sideslip, altitude; then
// the controls from kResponseControls on (kResponseControls + kElevator, ...).
enum ResponseSignal : int {
  kResponseAirspeed = kNumStates,
  kResponseAlpha,
  kResponseBeta,
  kResponseAltitude,
  kResponseControls
};
inline constexpr int kNumResponseSignals = kResponseControls + kNumControls;

inline constexpr const char* kResponseSignalNames[kNumResponseSignals] = {
    "x",     "y",   "z", "u",     "v",    "w",        "p",        "q",       "r",      "phi",
    "theta", "psi", "V", "alpha", "beta", "altitude", "elevator", "aileron", "rudder", "throttle"};
inline constexpr const char* kResponseSignalUnits[kNumResponseSignals] = {
    "m",   "m",   "m",   "m/s", "m/s", "m/s", "rad/s", "rad/s", "rad/s", "rad",
    "rad", "rad", "m/s", "rad", "rad", "m",   "rad",   "rad",   "rad",   ""};

using ResponseSignalVector = std::array<double, kNumResponseSignals>;

// Sample `k` of `run`: its state, the air data of the air-relative velocity (the body velocity
// is air-relative in the interface's state: ComputeAirData with the run's reference altitude),
// altitude = reference_altitude - z, and the absolute controls.
ResponseSignalVector ResponseSignalsAt(const SimulationResult& run, std::size_t k);

// The output signals a run adds after those columns (OutputSignalsAt's nz, nz_sensor, gamma,
// ay; its altitude, V, alpha and beta are columns already), whole values, SI and radians: nz in
// g (1 in level flight), gamma in rad, ay in m/s^2.
inline constexpr int kNumResponseOutputs = 4;
inline constexpr const char* kResponseOutputNames[kNumResponseOutputs] = {"nz", "nz_sensor",
                                                                          "gamma", "ay"};
inline constexpr const char* kResponseOutputUnits[kNumResponseOutputs] = {"", "", "rad", "m/s^2"};
using ResponseOutputVector = std::array<double, kNumResponseOutputs>;

// The output signals at every sample of a nonlinear run from `start` under `inputs` (its wind
// at each sample's time): NonlinearOutputSignals of the sample's state and controls, the sensor
// sensor_x m ahead of the centre of mass.
std::vector<ResponseOutputVector> NonlinearResponseOutputs(const Aircraft& aircraft,
                                                           const TrimResult& start,
                                                           const InputHistory& inputs,
                                                           const SimulationResult& run,
                                                           double sensor_x = 0);

// The same for a run of the linear model (SimulateLinear with Linearize(aircraft, start,
// Axes::kBody)): the trim's values plus C dx + D du (OutputSignalsAt), with dx = x - x0 - f(x0,
// u0) t (the perturbation about the trim's steady motion) and du = u - u0. Throws InputError as
// OutputSignalsAt does (no aerodynamics: a stability-derivative set).
std::vector<ResponseOutputVector> LinearResponseOutputs(const Aircraft& aircraft,
                                                        const TrimResult& start,
                                                        const InputHistory& inputs,
                                                        const SimulationResult& run,
                                                        double sensor_x = 0);

}  // namespace flightsim
