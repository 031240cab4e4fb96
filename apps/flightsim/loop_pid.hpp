// The PID loop command (`flightsim loop` without --spec): its options, the measured signal and
// its unit, the regulator view, and the reports, shared by loop.cpp and the loop_*.cpp files.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cli.hpp"
#include "flightsim/analysis.hpp"
#include "flightsim/loop.hpp"
#include "json.hpp"
#include "plot.hpp"

namespace flightsim::cli {

struct LoopOptions {
  CommonOptions common;
  TrimOptions trim;
  std::string input, output, measure;
  std::optional<double> sensor_x;  // m, nz_sensor's position
  std::vector<double> pid;
  LoopDesign design;
  double reference = 1.0;
  std::string disturbance;  // gust, noise or input: the regulator view
  double disturbance_amplitude = 1.0;
  double wmin = 1e-3, wmax = 1e2;
  int points = 200;
  std::string csv, plot;
  std::string locus;  // KMIN:KMAX[:N]
  bool nonlinear = false;
  double duration = 30, rate = 20;
  std::string spec;  // --spec FILE: the general loop (loop_spec.cpp) instead of --input/--pid
};

using Measure = std::vector<std::pair<std::string, double>>;

// --output theta, or --measure q=1,theta=0.5.
Measure ParseMeasure(const LoopOptions& o);

// Display scale of the measured signal: deg (deg/s) for angles and rates, m/s for velocities,
// g for a load factor, m for altitude, m/s^2 for ay.
struct LoopUnit {
  double scale;
  std::string name;
};
LoopUnit UnitOf(const Measure& m);

// The measured signal's unit in the tables and plots (--units imperial: ft, ft/s, ft/s^2; deg
// and g as they are): scale from SI and name. The typed --reference stays in UnitOf's unit.
LoopUnit InTable(const LoopUnit& u);

// A figure formatted with `fmt_spec` and `unit`, or "none".
std::string ValueOrNone(std::optional<double> v, const char* fmt_spec, const char* unit);

// The regulator view (--disturbance): the closed loop's and the open plant's responses to one
// disturbance step, with no reference.
struct Regulator {
  std::string kind;  // gust, noise, input
  LoopInput input = kGustInput;
  double amplitude = 1;  // as given: m/s, the measured signal's unit, deg (throttle: 0..1)
  std::string unit;
  DisturbanceResponse closed;
  std::optional<DisturbanceResponse> open;  // the plant alone (gust, input)
};

// The --disturbance step: its loop input, its unit as given and its size in SI.
struct DisturbanceStepSize {
  LoopInput input = kGustInput;
  std::string unit;
  double si = 0;
};
DisturbanceStepSize DisturbanceOf(const LoopOptions& o, const LoopUnit& unit);

// The regulator view's linear responses (closed loop, open plant) to the --disturbance step.
Regulator MakeRegulator(const LoopOptions& o, const LoopAnalysis& a, const LoopPlant& plant,
                        const LoopUnit& unit);

// "peak y ... at ... s, within 5% of the peak from ..., residual ..." in the display unit.
std::string RegulatorText(const RegulatorFigures& f, const std::string& signal,
                          const LoopUnit& unit);

// The regulator figures' fields: peak, peak_time, recovery_time, residual (null: none).
void RegulatorJson(JsonWriter& json, const std::optional<RegulatorFigures>& f);

// The Nyquist/Nichols data: frequency,re,im,magnitude_db,phase_deg.
std::string NyquistCsv(const LoopFrequencyData& d);

// The linear loop's JSON (margins, poles, the step or regulator figures, the design) on stdout.
void WriteLoopJson(const LoopOptions& o, const LoopAnalysis& a, const LoopPlant& plant,
                   const ClosedLoopStep* step, const Regulator* regulator, const LoopUnit& unit);

// The linear loop's table (the loop, margins, Nyquist count, closed-loop poles, the step or
// regulator figures) on stdout.
void WriteLoopTable(const LoopOptions& o, const Case& c, const LoopAnalysis& a,
                    const LoopPlant& plant, const ClosedLoopStep* step, const Regulator* regulator,
                    const LoopUnit& typed);

// The picture: the Nichols chart, the Nyquist diagram (around -1 and in full) and `time`.
Plot FrequencyPlot(const std::string& title, const LoopFrequencyData& d, const StabilityMargins& m,
                   const PlotPanel& time);

// The time panel of the picture: the step of the reference, or the regulator's response with
// the open plant's beside it.
PlotPanel TimePanel(const ClosedLoopStep* step, const Regulator* regulator, const LoopUnit& unit);

// --nonlinear: the closed loop from trim in CVODE: the CSV, the plot, the JSON or the line of
// figures; throws NoSolutionError when the run left the model's validity.
void RunNonlinearLoop(const LoopOptions& o, const Case& c, const TrimResult& trim,
                      const Measure& measure, const std::string& signal, const LoopUnit& typed);

}  // namespace flightsim::cli
