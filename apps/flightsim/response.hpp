// The common part of the time-response commands (step, impulse, doublet, sim): options, the
// run from a trim, the CSV of the interface, the summary, the JSON and the plot.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "cli.hpp"
#include "flightsim/inputs.hpp"
#include "flightsim/simulation.hpp"

namespace CLI {
class App;
}

namespace flightsim::cli {

struct ResponseOptions {
  CommonOptions common;
  TrimOptions trim;
  std::optional<double> duration;  // s
  std::optional<double> rate;      // Hz; none: from the fastest mode (RateForFastestMode)
  double rtol = 1e-8, atol = 1e-8;
  std::string method = "auto";  // IntegrationMethodNamed
  std::vector<double> wind;     // earth axes, m/s
  std::string csv, plot;
  bool stats = false;
  bool linear = false;             // the linearized model instead of the nonlinear one
  bool compare = false;            // both, side by side
  bool outputs = false;            // the output signals as CSV columns
  std::optional<double> sensor_x;  // m, nz_sensor's position
};

// Adds the aircraft, condition, trim, integration and output options.
void AddResponseOptions(CLI::App* command, ResponseOptions& options);

// What the response is to: the history (increments from trim), a description for the summary
// and the JSON, and whether the lateral variables are the ones to show.
struct ResponseInput {
  InputHistory history;
  std::string description;
  bool lateral = false;
  std::string kind;          // "step", "impulse", "doublet", "sim"
  std::string plot_control;  // the control to draw in the plot's input panel (empty: all used)
};

// Runs the response: trim, simulate (nonlinear, --linear or --compare), write the CSV and plot,
// print the summary or JSON. Throws NoSolutionError when a run left the model's validity (after
// writing everything).
void RunResponse(const ResponseOptions& options, const ResponseInput& input,
                 double default_duration);

// A control pulse of step, impulse or doublet, as typed: --input, --amplitude, --start, --width.
struct PulseOptions {
  std::string input;
  double amplitude = 0;         // deg (throttle: 0..1); impulse: deg s (throttle s)
  double start = 0;             // s
  std::optional<double> width;  // s
};

// What tells the pulse commands apart: the name (also the JSON's input kind), the help, the
// default --width (none: the shape has no --width), the history (increments from trim) of a
// control index, amplitude in SI (rad or throttle), width and start, and the description for
// the summary and the JSON.
struct PulseShape {
  std::string name, help;
  std::optional<double> default_width;  // s
  std::function<InputHistory(int control, double amplitude, double width, double start)> history;
  std::function<std::string(const PulseOptions& typed, bool throttle, double width)> description;
};

// Adds a pulse command: the response options, --input, --amplitude, --start (and --width), and
// the run from trim (lateral variables shown for aileron and rudder).
void AddPulseCommand(CLI::App& app, const PulseShape& shape);

// The interface's CSV of a run (`t,x,...,throttle`), then the `extra` columns (one value per
// sample each).
struct CsvColumn {
  std::string name;
  std::vector<double> values;
};
std::string ResponseCsv(const SimulationResult& run, const std::vector<CsvColumn>& extra = {});

}  // namespace flightsim::cli
