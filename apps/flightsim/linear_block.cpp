#include "linear_block.hpp"

#include <fmt/format.h>

#include <CLI/CLI.hpp>

#include "flightsim/analysis_signals.hpp"
#include "flightsim/derivatives.hpp"
#include "flightsim/errors.hpp"
#include "flightsim/linearize.hpp"
#include "flightsim/output_signals.hpp"
#include "flightsim/state_space.hpp"
#include "units.hpp"

namespace flightsim::cli {

void AddBlockOptions(CLI::App* cmd, BlockOptions& o) {
  cmd->add_option("--input", o.input,
                  "Control: elevator, throttle, aileron, rudder (rad, throttle 0..1)")
      ->capture_default_str();
  cmd->add_option("--output", o.output,
                  "Signal: u, w, q, theta, alpha, V, nz, nz_sensor, altitude, gamma "
                  "(longitudinal); v, p, r, phi, psi, beta, ay (lateral); perturbations, SI and "
                  "rad, nz in g")
      ->capture_default_str();
  cmd->add_option("--sensor-x", o.sensor_x,
                  "Body x of the nz_sensor output, m ahead of the centre of mass (default 0)");
}

namespace {

// A signal of the decoupled blocks (MakeStateSpace's names).
bool IsBlockSignal(const std::string& name) {
  for (const char* n : kLongitudinalOutputs)
    if (name == n) return true;
  for (const char* n : kLateralOutputs)
    if (name == n) return true;
  return false;
}

StateSpace BlockOf(const Case& c, const OperatingPoint& op, const LinearizedAircraft& model,
                   const BlockOptions& block) {
  if (block.sensor_x && block.output != "nz_sensor")
    throw InputError("--sensor-x: places the nz_sensor output; give --output nz_sensor (got " +
                     block.output + ")");
  const std::vector<std::pair<std::string, double>> measure = {{block.output, 1.0}};
  RequireKnownSignals(measure, "--output");
  if (!NeedsOutputSignals(measure)) return MakeStateSpace(model, block.input, block.output);
  return InFlagTerms([&] {
    return OutputSignalBlockAt(c.aircraft, op, block.input, measure, block.sensor_x.value_or(0));
  });
}

}  // namespace

LinearCase LoadLinearCase(const CommonOptions& common, const TrimOptions& trim,
                          const BlockOptions& block) {
  LinearCase lc{LoadCase(common, trim), {}, {}, {}, {}};
  const OperatingPoint op = OperatingPointOf(lc.c, trim);
  lc.model = LinearModelAt(lc.c.aircraft, op, Axes::kStability);
  lc.reference_text = ConditionText(op.condition);
  lc.condition = op.condition;
  lc.block = BlockOf(lc.c, op, lc.model, block);
  return lc;
}

void RequireKnownSignals(const std::vector<std::pair<std::string, double>>& measure,
                         const std::string& flag) {
  for (const auto& m : measure) {
    if (IsBlockSignal(m.first) || OutputSignalIndexOf(m.first)) continue;
    std::string legal;
    for (const char* n : kLongitudinalOutputs) legal += std::string(", ") + n;
    for (const char* n : kLateralOutputs) legal += std::string(", ") + n;
    for (const char* n : kOutputSignalNames)
      if (!IsBlockSignal(n)) legal += std::string(", ") + n;
    throw InputError(flag + ": unknown signal '" + m.first + "'; legal: outputs " +
                     legal.substr(2));
  }
}

void RequireJsonAloneOnStdout(const CommonOptions& common, const std::string& plot_path) {
  if (common.json && plot_path == "-")
    throw InputError("--plot -: draws on stdout, which --json needs alone; give --plot FILE.svg");
}

namespace {
std::string SignalUnit(const std::string& s) {
  if (s == "u" || s == "w" || s == "v" || s == "V") return "m/s";
  if (s == "p" || s == "q" || s == "r") return "rad/s";
  if (s == "throttle") return "unit throttle";
  if (s == "nz" || s == "nz_sensor") return "g";
  if (s == "altitude") return "m";
  if (s == "ay") return "m/s^2";
  return "rad";
}
}  // namespace

Shown SignalInTableUnits(double si, const std::string& signal) {
  return InTableUnits(si, SignalUnit(signal), ImperialSpeed::kFootPerSecond);
}

StateSpace BlockInTableUnits(const StateSpace& b) {
  StateSpace shown = b;
  const double factor = SignalInTableUnits(1.0, b.output).value;
  shown.C *= factor;
  shown.D *= factor;
  return shown;
}

std::string BlockText(const StateSpace& b) {
  return fmt::format("{} / {} ({} per {})", b.output, b.input,
                     SignalInTableUnits(0.0, b.output).unit, SignalUnit(b.input));
}

}  // namespace flightsim::cli
