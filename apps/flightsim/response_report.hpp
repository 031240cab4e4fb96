// The runs of one time response and its reports (the CSV, the summary, the JSON, the plot),
// shared by response.cpp and the response_*.cpp files that write them.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "flightsim/analysis.hpp"
#include "flightsim/analysis_signals.hpp"
#include "flightsim/sampling.hpp"
#include "flightsim/simulation.hpp"
#include "plot.hpp"
#include "response.hpp"

namespace flightsim::cli {

// The runs of one response: the nonlinear model, the linear one (--linear), or both on the same
// time grid (--compare: RunResponse makes both end at the same time, so they have one grid).
struct Runs {
  std::optional<SimulationResult> nonlinear, linear;
  bool reference_only = false;  // a stability-derivatives file: no trim, its reference condition
  const SimulationResult& Main() const { return nonlinear ? *nonlinear : *linear; }
  bool Both() const { return nonlinear && linear; }
  std::size_t Size() const { return Main().trajectory.t.size(); }
};

// Display scale and unit of each signal in the summary and the plot.
struct SignalDisplay {
  double scale;
  std::string unit;
};
SignalDisplay DisplayOf(int signal);

// The signals drawn (the lateral ones for an aileron or rudder input, else the longitudinal).
std::vector<int> MainSignals(bool lateral);

// The variables of the summary: the longitudinal ones, then the lateral ones.
std::vector<int> ShownSignals();

// The integrator's statistics, one line per run ("nonlinear: " and "linear: " under --compare).
std::string StatsText(const Runs& runs, const ResponseOptions& options);

// Where the linear run departs from the nonlinear one: for a signal, the largest
// |linear - nonlinear| over the shared grid and its time, beside the nonlinear run's largest
// excursion from its initial (trim) value, the scale the difference is small against.
struct Difference {
  int signal = 0;
  double largest = 0, t = 0, excursion = 0;
};
std::vector<Difference> Differences(const Runs& runs);

// Why the response ended early, or nothing when it ran its duration.
std::optional<std::string> StopMessage(const Runs& runs);

// The CSV: the interface's columns of the main run, then under --compare the linear run's
// states, V, alpha, beta, altitude as lin_* columns; with --outputs the output signals nz,
// nz_sensor, gamma, ay of the main run after them (and lin_nz, ... under --compare).
std::string RunsCsv(const Runs& runs, const std::vector<CsvColumn>& outputs);

// The --outputs columns: each run's output signals (ResponseOutputsOf), the main run's first,
// lin_* after under --compare.
std::vector<CsvColumn> OutputColumns(const ResponseOutputs& outputs, bool both);

// The text summary: the trim, the input, the sampling, the final state, each shown signal's
// extremes, under --compare the differences, and the integrator's statistics.
std::string ResponseSummary(const Case& c, const TrimResult& trim, const ResponseInput& input,
                            const Runs& runs, const ResponseOptions& options, double rate,
                            const std::optional<SampleRate>& sampling);

// The JSON: the case, the input, the model, why it stopped, the final state, the statistics and
// the extremes (under --compare the linear run's and the differences too).
std::string ResponseJson(const Case& c, const TrimResult& trim, const ResponseInput& input,
                         const Runs& runs, double rate);

// The plot: the main signals of each run, the controls moved and the gust.
Plot ResponsePlot(const Case& c, const TrimResult& trim, const ResponseInput& input,
                  const Runs& runs);

}  // namespace flightsim::cli
