// The Python module's one door into the C++ library: load, and the analysis facade
// (flightsim/analysis.hpp: TrimAt, LinearModelAt, AnalyzeModes, SimulateResponse, Sweep) with
// the Python keywords' names in its messages. module.cpp only converts these values to Python.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "flightsim/aircraft.hpp"
#include "flightsim/analysis.hpp"
#include "flightsim/analysis_signals.hpp"
#include "flightsim/handling_qualities.hpp"
#include "flightsim/inputs.hpp"
#include "flightsim/loading.hpp"
#include "flightsim/loop.hpp"
#include "flightsim/output_signals.hpp"
#include "flightsim/response_signals.hpp"
#include "flightsim/root_locus.hpp"
#include "flightsim/simulation.hpp"
#include "flightsim/state_space.hpp"
#include "flightsim/transfer.hpp"
#include "flightsim/types.hpp"

namespace flightsim::python {

// The keyword arguments of Aircraft.trim (SI, radians). Empty: the file's value (altitude,
// speed or mach) or not asked for (the trim kinds, the glide's throttle, the loading).
struct TrimArguments {
  std::optional<double> altitude, speed, mach;
  std::optional<double> gamma;  // empty: level (0), or solved by a glide
  std::optional<double> turn_rate, bank, sideslip, load_factor;
  bool glide = false;              // TrimRequest::glide
  std::optional<double> throttle;  // TrimRequest::throttle, a glide's fixed throttle
  Loading loading;                 // the mass and centre of mass (AircraftAtLoading)
};

// A flight about which the aircraft is analysed (the facade's OperatingPoint) and the aircraft.
struct OperatingPoint {
  std::shared_ptr<const Aircraft> aircraft;
  flightsim::OperatingPoint point;
};

// The modal analysis of an operating point and the file's handling-quality verdicts on it.
struct ModalAnalysis {
  ModesAnalysis analysis;
  std::optional<FlyingQualities> flying_qualities;  // the file's; empty: no verdicts
  std::vector<Verdict> verdicts;
};

// A file read: the aircraft and, beside it, the reader's non-fatal remarks.
struct LoadedFile {
  std::shared_ptr<const Aircraft> aircraft;
  std::vector<std::string> warnings;
};
LoadedFile Load(const std::string& path);

// Trims a file with `aerodynamics` (TrimAt) at the arguments' loading (the operating point then
// holds the aircraft at that loading); InputError for a stability-derivatives file and for a
// bad keyword, named as the Python keyword (`bank`, `load_factor`, `cg` for Loading::cg and
// ::cg_mac ...).
OperatingPoint TrimAircraft(const std::shared_ptr<const Aircraft>& aircraft,
                            const TrimArguments& arguments);

// The reference condition of a file with stability_derivatives only; InputError otherwise.
OperatingPoint Reference(const std::shared_ptr<const Aircraft>& aircraft);

// LinearModelAt: the numeric linearization at a trim, or the analytic model of a derivatives
// file (stability axes only).
LinearizedAircraft LinearModel(const OperatingPoint& point, Axes axes);

// The output signals (OutputSignalsAt: C and D over the 12 body-axes states, nz_sensor at
// `sensor_x` m ahead of the centre of mass) at a trim, and C in the axes of `model` (the same
// point's LinearModel): C_S = C_B T^-1 in stability axes, T the Jacobian of
// StabilityStateFromBody at the trim (exact, by automatic differentiation). Empty without a
// trim (a derivatives file's reference).
struct Outputs {
  OutputSignals body;
  Eigen::Matrix<double, kNumOutputSignals, kNumStates> C_model;
};
std::optional<Outputs> OutputsAt(const OperatingPoint& point, const LinearizedAircraft& model,
                                 double sensor_x);

// AnalyzeModes and HandlingQualities; CoupledFlightError (an InputError) at a banked, turning
// or sideslipping trim, whose separate blocks are not the dynamics.
ModalAnalysis Analyse(const OperatingPoint& point, Axes axes);

// DerivativesAt: the stability and control derivatives at the point (stability axes).
StabilityDerivativeSet Derivatives(const OperatingPoint& point);

// The single-input single-output block `input` -> `output` of the stability-axes linear model
// (LinearModelAt, MakeStateSpace), as the command line's tf and freq take it; its transfer
// function, and with a frequency grid its Bode data and figures.
struct Transfer {
  StateSpace block;
  TransferFunction tf;
  BodeData bode;  // empty without a grid
  BodeFigures figures;
};
Transfer TransferAt(const OperatingPoint& point, const std::string& input,
                    const std::string& output, const std::vector<double>& frequencies = {});

// A library message with the API fields and functions it names replaced by the Python keywords.
std::string KeywordsForFields(std::string message);

// LogSpace(w_min, w_max, points) with its messages in the keywords wmin, wmax, points.
std::vector<double> FrequencyGrid(double w_min, double w_max, int points);

// The loop from `input` to the measured combination (SignalLoopPlantAt: body axes; an output signal
// such as nz, nz_sensor at `sensor_x` m ahead of the centre of mass, the block of its C and D
// rows) closed by `design` (AnalyzeLoop), and either a step of `reference` in r on the closed
// loop (ReferenceStep) or, with a `disturbance`, the regulator view (RegulatorResponsesOf): the
// step of that input, SI, with no reference. InputError for `sensor_x` given without nz_sensor
// in `measure`.
struct Disturbance {
  LoopInput input = kGustInput;
  double amplitude = 1;  // m/s (gust), the measured signal's SI unit (noise), rad or 0..1 (input)
};
struct Loop {
  LoopPlant plant;
  LoopAnalysis analysis;
  std::optional<ClosedLoopStep> step;
  std::optional<RegulatorResponses> regulator;
};
Loop LoopAt(const OperatingPoint& point, const std::string& input,
            const std::vector<std::pair<std::string, double>>& measure, const LoopDesign& design,
            double reference, std::optional<double> sensor_x = std::nullopt,
            std::optional<Disturbance> disturbance = std::nullopt);

// The root locus of that loop against the gain k in series with the controller
// (ComputeRootLocus): `points` gains evenly spaced from min_gain to max_gain.
struct Locus {
  LoopPlant plant;
  RootLocus locus;
};
Locus LocusAt(const OperatingPoint& point, const std::string& input,
              const std::vector<std::pair<std::string, double>>& measure, const LoopDesign& design,
              std::optional<double> sensor_x, double min_gain, double max_gain, int points);

// A time response (SimulateResponse) from the operating point: the nonlinear run, the 12-state
// linear one (the only one a derivatives file has), or both on one time grid; with `outputs`,
// the runs' output signals (ResponseOutputsOf).
struct ResponseArguments {
  InputHistory inputs{std::vector<InputRow>(1)};
  SimulationOptions options;
  std::optional<Eigen::Vector3d> wind;  // a constant wind added to every row, m/s earth axes
  bool nonlinear = true, linear = false;
  bool outputs = false;  // ResponseOutputsOf: nz, nz_sensor, gamma, ay of each run
  double sensor_x = 0;   // m, nz_sensor ahead of the centre of mass
};
struct Response {
  ResponseRuns runs;
  ResponseOutputs outputs;  // empty unless asked for
};
Response Respond(const OperatingPoint& point, const ResponseArguments& arguments);

// The input history of a step, impulse or doublet (`shape`) of the control named `input`
// (StepInput, ImpulseInput, DoubletInput); InputError naming `input` for another name.
InputHistory PulseHistory(const std::string& shape, const std::string& input, double amplitude,
                          double width, double start);

// The interface's CSV columns after `t` (ResponseSignalsAt: the states, V, alpha, beta,
// altitude, the absolute controls), one row per sample of a run, SI and radians.
Eigen::MatrixXd ResponseSignals(const SimulationResult& run);

// Sweep over altitudes x (speeds or machs) x masses x (cgs or cg_macs) at the file's condition,
// straight flight (or a glide); each point handed to `sink` in grid order. The loading: one
// (`loading`, refused up front as an InputError where the aircraft refuses it, as
// Aircraft.trim) or grid axes (`masses`, `cgs`, `cg_macs`: a loading the aircraft refuses is
// that point's error), not both for one quantity.
struct SweepArguments {
  std::vector<double> altitudes, speeds, machs;
  unsigned threads = 0;            // 0: every core
  bool glide = false;              // TrimRequest::glide
  std::optional<double> throttle;  // TrimRequest::throttle
  Loading loading;                 // AircraftAtLoading
  std::vector<double> masses, cgs, cg_macs;
};
void SweepAircraft(const std::shared_ptr<const Aircraft>& aircraft, const SweepArguments& arguments,
                   const std::function<void(const SweepPoint&)>& sink);

}  // namespace flightsim::python
