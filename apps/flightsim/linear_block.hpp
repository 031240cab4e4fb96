// The single-input single-output block a linear command works on (tf, freq, and the closed
// loop): the aircraft, its small-perturbation model and --input/--output.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cli.hpp"
#include "flightsim/linear_model.hpp"
#include "flightsim/state_space.hpp"
#include "units.hpp"

namespace flightsim::cli {

struct BlockOptions {
  std::string input = "elevator", output = "theta";
  std::optional<double> sensor_x;  // m, body x of nz_sensor ahead of the centre of mass
};
// Adds --input, --output (with the legal names in the help) and --sensor-x.
void AddBlockOptions(CLI::App* command, BlockOptions& options);

struct LinearCase {
  Case c;
  LinearizedAircraft model;
  std::string reference_text;  // the condition line: trimmed, or the derivatives' reference
  StateSpace block;
  FlightCondition condition;  // the operating point's (for a plot's title)
};

// The case of the flags at its operating point (OperatingPointOf) and the small-perturbation
// model there in stability axes (LinearModelAt). The block of a state, alpha, V or beta comes
// from that model (MakeStateSpace); that of nz, nz_sensor, altitude, gamma or ay from the
// body-axes model's output signals (OutputSignalBlock), which needs a trim.
LinearCase LoadLinearCase(const CommonOptions& common, const TrimOptions& trim,
                          const BlockOptions& block);

// InputError naming `flag` for a signal of `measure` that is neither a decoupled block's
// (MakeStateSpace) nor an output signal (OutputSignalsAt), with the legal names.
void RequireKnownSignals(const std::vector<std::pair<std::string, double>>& measure,
                         const std::string& flag);

// --json owns stdout: with --plot - (the terminal picture on stdout) it is an InputError.
void RequireJsonAloneOnStdout(const CommonOptions& common, const std::string& plot_path);

// A value of `signal` (u, altitude, nz, a control: SI, rad) in the table units (--units):
// lengths in ft, speeds in ft/s, ay in ft/s^2 in imperial; g, rad and rad/s as they are.
Shown SignalInTableUnits(double si, const std::string& signal);

// `block` with its output in the table units (C and D scaled; the inputs are rad or throttle):
// its gains, numerator, magnitudes and step values are the SI ones converted.
StateSpace BlockInTableUnits(const StateSpace& block);

// Units of a signal (in the table units) and of a control, and "output / input" with the units
// of the gain.
std::string BlockText(const StateSpace& block);

}  // namespace flightsim::cli
