// The time-response commands' options and run (step, impulse, doublet, sim), and the pulse
// commands.
#include "response.hpp"

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>

#include "flightsim/analysis.hpp"
#include "flightsim/analysis_signals.hpp"
#include "flightsim/errors.hpp"
#include "flightsim/linear_model.hpp"
#include "flightsim/linearize.hpp"
#include "flightsim/response_signals.hpp"
#include "flightsim/sampling.hpp"
#include "flightsim/simulation.hpp"
#include "flightsim/trim.hpp"
#include "output_file.hpp"
#include "plot.hpp"
#include "response_report.hpp"
#include "units.hpp"

namespace flightsim::cli {

void AddResponseOptions(CLI::App* cmd, ResponseOptions& o) {
  AddCommonOptions(cmd, o.common);
  AddTrimOptions(cmd, o.trim);
  AddUnitsOption(cmd);
  cmd->add_option("--duration", o.duration, "Simulated time, s");
  cmd->add_option("--rate", o.rate,
                  "Output samples per second, Hz (default: 20 in the fastest mode's time "
                  "constant or period, 10 to 1000 Hz)");
  cmd->add_option("--rtol", o.rtol, "CVODE relative tolerance (default 1e-8)");
  cmd->add_option("--atol", o.atol, "CVODE absolute tolerance, every state (default 1e-8)");
  cmd->add_option("--method", o.method,
                  "CVODE's method: auto (the default: Adams-Moulton, or BDF where the Jacobian at "
                  "the start is stiff), adams or bdf")
      ->check(CLI::IsMember({"auto", "adams", "bdf"}));
  cmd->add_option("--wind", o.wind, "Constant wind X,Y,Z, m/s, earth axes (z down)")
      ->delimiter(',')
      ->expected(3);
  cmd->add_option("--csv", o.csv, "Write the time history as CSV (- for stdout)");
  cmd->add_option("--plot", o.plot, "Draw the main variables: FILE.svg, FILE.png or - (terminal)");
  cmd->add_flag("--outputs", o.outputs,
                "Add the output signals nz, nz_sensor, gamma, ay to the CSV (after its columns)");
  cmd->add_option("--sensor-x", o.sensor_x,
                  "Body x of nz_sensor, m ahead of the centre of mass (with --outputs; default 0)");
  cmd->add_flag("--stats", o.stats, "CVODE statistics on stderr");
  CLI::Option* linear = cmd->add_flag(
      "--linear", o.linear, "Run the input through the model linearized at the trim (body axes)");
  cmd->add_flag("--compare", o.compare,
                "Nonlinear and linearized runs side by side (CSV lin_* columns, plot, summary)")
      ->excludes(linear);
}

void RunResponse(const ResponseOptions& o, const ResponseInput& input, double default_duration) {
  const bool csv_stdout = o.csv == "-", plot_stdout = o.plot == "-";
  if (csv_stdout + plot_stdout + o.common.json > 1)
    throw InputError("--csv -, --plot - and --json all write on stdout: choose one");
  if (o.outputs && o.csv.empty())
    throw InputError("--outputs: adds the output-signal columns to the CSV; give --csv FILE");
  if (o.sensor_x && !o.outputs)
    throw InputError("--sensor-x: places the nz_sensor column of --outputs; give --outputs");
  const Case c = LoadCase(o.common, o.trim);
  const OperatingPoint op = OperatingPointOf(c, o.trim);
  if (o.outputs && !op.trim)
    throw InputError("--outputs: " + c.aircraft.name +
                     " is a stability-derivatives file; the output signals need the nonlinear "
                     "model (an `aerodynamics` block)");
  // Without a trim (a stability-derivatives file) the run starts from the reference: --linear
  // only.
  if (!op.trim && !o.linear)
    throw InputError(c.aircraft.name + ": " + (o.compare ? "--compare" : "the nonlinear run") +
                     " needs an `aerodynamics` block; a stability-derivatives file runs --linear");
  ResponseRequest request;
  request.inputs = input.history;
  if (!o.wind.empty()) {
    const Eigen::Vector3d wind(o.wind[0], o.wind[1], o.wind[2]);
    if (!(wind.stableNorm() <= kMaxWindSpeed))  // also nan
      throw InputError("--wind: must be finite and at most " + FormatNumber(kMaxWindSpeed) +
                       " m/s in magnitude, got " + FormatNumber(wind.stableNorm(), kMaxWindSpeed) +
                       " m/s");
    request.inputs.AddWind(wind);
  }
  request.options.duration = o.duration.value_or(default_duration);
  // Without --rate: from the fastest mode of the linearization at the operating point.
  std::optional<SampleRate> sampling;
  if (!o.rate) sampling = ResponseRateAt(c.aircraft, op);
  request.options.rate = o.rate ? *o.rate : sampling->rate;
  request.options.integrator.rtol = o.rtol;
  request.options.integrator.atol = o.atol;
  request.options.integrator.method = IntegrationMethodNamed(o.method);
  // The summary and the JSON report the extremes from the dense output.
  request.options.extremes = o.common.json || (o.csv.empty() && !plot_stdout);
  request.nonlinear = !o.linear;
  request.linear = o.linear || o.compare;
  ResponseRuns simulated = SimulateResponse(c.aircraft, op, request);
  const std::vector<CsvColumn> outputs =
      !o.csv.empty() && o.outputs
          ? OutputColumns(
                ResponseOutputsOf(c.aircraft, op, request, simulated, o.sensor_x.value_or(0)),
                simulated.nonlinear && simulated.linear)
          : std::vector<CsvColumn>{};
  const TrimResult& trim = simulated.start;
  Runs runs;
  runs.nonlinear = std::move(simulated.nonlinear);
  runs.linear = std::move(simulated.linear);
  runs.reference_only = !op.trim;

  if (!o.csv.empty()) WriteFileAtomically(o.csv, RunsCsv(runs, outputs));
  if (o.stats) std::cerr << StatsText(runs, o);
  if (!o.plot.empty()) DrawPlot(ResponsePlot(c, trim, input, runs), o.plot);
  if (o.common.json)
    std::cout << ResponseJson(c, trim, input, runs, request.options.rate);
  else if (o.csv.empty() && !plot_stdout)
    std::cout << ResponseSummary(c, trim, input, runs, o, request.options.rate, sampling);
  if (const std::optional<std::string> stop = StopMessage(runs)) throw NoSolutionError(*stop);
}

namespace {

void AddPulseOptions(CLI::App* cmd, PulseOptions& o, bool has_width) {
  cmd->add_option("--input", o.input, "Control: elevator, aileron, rudder or throttle")->required();
  cmd->add_option("--amplitude", o.amplitude,
                  "Increment from trim: deg (throttle: 0..1); impulse: strength, deg s")
      ->required();
  cmd->add_option("--start", o.start, "Time the input starts, s (default 0)");
  if (has_width) cmd->add_option("--width", o.width, "Duration of the pulse or doublet, s");
}

int PulseControl(const PulseOptions& o) {
  const std::optional<int> c = ControlIndexOf(o.input);
  if (!c)
    throw InputError("--input: unknown control '" + o.input +
                     "' (elevator, aileron, rudder, throttle)");
  return *c;
}

double PulseAmplitude(const PulseOptions& o) {
  if (!std::isfinite(o.amplitude)) throw InputError("--amplitude must be finite");
  return PulseControl(o) == kThrottle ? o.amplitude : o.amplitude * kDegToRad;
}

}  // namespace

void AddPulseCommand(CLI::App& app, const PulseShape& shape) {
  struct Options {
    ResponseOptions response;
    PulseOptions pulse;
  };
  auto opts = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(shape.name, shape.help);
  AddResponseOptions(cmd, opts->response);
  AddPulseOptions(cmd, opts->pulse, shape.default_width.has_value());
  cmd->callback([opts, shape] {
    const PulseOptions& p = opts->pulse;
    const int control = PulseControl(p);
    const double width = p.width.value_or(shape.default_width.value_or(0.0));
    ResponseInput input{shape.history(control, PulseAmplitude(p), width, p.start),
                        shape.description(p, control == kThrottle, width),
                        control == kAileron || control == kRudder, shape.name, p.input};
    RunResponse(opts->response, input, 60.0);
  });
}

}  // namespace flightsim::cli
