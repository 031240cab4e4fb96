// The analysis facade: the pipeline trim -> linear model -> modes (and the sweep over a grid of
// conditions) as library calls, value types in and out, no printing. Whatever the aircraft's
// aerodynamic model is (a linear build-up `aerodynamics` block, or textbook
// `stability_derivatives` at one reference condition), these calls take it; the model kind is
// decided in one place (src/analysis.cpp) and no caller branches on it.
//
//   const Aircraft ac = LoadAircraft("data/b747-cruise.yaml").aircraft;
//   TrimRequest request;                       // straight flight at the file's condition
//   const OperatingPoint op = TrimAt(ac, request);
//   const ModesAnalysis modes = AnalyzeModes(ac, op, Axes::kStability);
//
// Errors: InputError (bad request; messages name the API field, e.g. `TrimRequest::bank`),
// NoSolutionError (no trim), as the lower-level calls throw them.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "flightsim/air_data.hpp"
#include "flightsim/aircraft.hpp"
#include "flightsim/condition.hpp"
#include "flightsim/derivatives.hpp"
#include "flightsim/errors.hpp"
#include "flightsim/handling_qualities.hpp"
#include "flightsim/linear_model.hpp"
#include "flightsim/loop.hpp"
#include "flightsim/loop_spec.hpp"
#include "flightsim/mode_approximations.hpp"
#include "flightsim/modes.hpp"
#include "flightsim/sampling.hpp"
#include "flightsim/simulation.hpp"
#include "flightsim/trim.hpp"

namespace flightsim {

// Where an analysis is made: the resolved flight condition and, for a model that is trimmed
// (a build-up), the trim. A stability-derivative set holds at its own reference condition
// only: there `trim` is empty and `condition` is that reference.
struct OperatingPoint {
  FlightCondition condition;
  std::optional<TrimResult> trim;
};

// A request that asks a fixed-condition model (a stability-derivative set) for another
// condition or a trim. `field()` is the API field, e.g. "TrimRequest::bank",
// "Condition::altitude", "axes"; what() starts with it.
class ReferenceConditionError : public InputError {
 public:
  ReferenceConditionError(const std::string& field, const std::string& reason)
      : InputError(field + ": " + reason), field_(field) {}
  const std::string& field() const { return field_; }

 private:
  std::string field_;
};

// The aerodynamic and propulsive loads at one state, apart: body axes, about the CG, N and N m.
struct BodyLoads {
  Eigen::Vector3d aero_force = Eigen::Vector3d::Zero(), aero_moment = Eigen::Vector3d::Zero();
  Eigen::Vector3d thrust_force = Eigen::Vector3d::Zero(), thrust_moment = Eigen::Vector3d::Zero();
};

// One state at which LoadsAt evaluates the models: the air the models read (AmbientAir: the
// altitude and density altitude their tables read, temperature, pressure, density, speed of
// sound; SI), the air-relative body velocity v_B (m/s), body rates w_B (rad/s), controls u,
// alphadot (rad/s, given, not solved) and the Euler angles (phi, theta, psi; rad; level by
// default), which a JSBSim model may read (its attitude/ properties; flight-path/gamma of v_B
// in still air).
struct LoadsState {
  AmbientAir<double> ambient{};
  Eigen::Vector3d v_B = Eigen::Vector3d::Zero(), w_B = Eigen::Vector3d::Zero();
  Eigen::Vector3d euler = Eigen::Vector3d::Zero();
  ControlVector<double> u = ControlVector<double>::Zero();
  double alphadot = 0;
};

// The loads of an aircraft with `aerodynamics` at `state`, through the dynamics' own model
// calls (AeroCoefficientsAt, PropulsionAt) with the state's air instead of the ISA: for
// comparing a model with another implementation of it at that implementation's own air data (a
// JSBSim model with JSBSim: docs/jsbsim-fleet.md). InputError naming the field
// (`LoadsState::ambient.density`, `LoadsState::v_B`, ...) for a value that is not finite, an
// atmosphere value or an airspeed that is not positive.
BodyLoads LoadsAt(const Aircraft& aircraft, const LoadsState& state);

// The same in the ISA at `altitude` (m): the state's ambient air IsaAmbientAir(altitude).
BodyLoads LoadsAt(const Aircraft& aircraft, double altitude, const Eigen::Vector3d& v_B,
                  const Eigen::Vector3d& w_B, const ControlVector<double>& u, double alphadot);

// The states of a JSON states file (docs/cli/loads.md: `{"states": [{"altitude": ..., ...}]}`,
// SI and rad), read by the aircraft loader's strict reader (JSON is YAML's flow style; its cap
// of 20,000 nodes holds about 600 states). InputError, one line `FILE:LINE: states[I].KEY: ...`,
// for a missing, unknown or repeated key or a value outside its range.
std::vector<LoadsState> LoadLoadsStates(const std::string& path);

// The condition analyses start from: the file's `condition`, or, for a stability-derivative
// set without `aerodynamics`, its reference condition (altitude, speed, density).
Condition StartCondition(const Aircraft& aircraft);

// The operating point of `request` (its condition defaults to StartCondition). A build-up is
// trimmed (Trim); a stability-derivative set gives its reference condition, and then every
// request field that changes it or is given (TrimRequest::given; Condition::altitude,
// ::density, ::mach, ::speed, ::gamma, in that order) or asks for a trim (TrimRequest::turn_rate,
// ::bank, ::sideslip, ::load_factor) is a ReferenceConditionError naming the first such field.
OperatingPoint TrimAt(const Aircraft& aircraft, const TrimRequest& request);

// How LinearModelAt takes `axes` for a model that exists in one set of axes only (a
// stability-derivative set: the stability axes of its reference).
enum class AxesRule {
  kExact,      // other axes are a ReferenceConditionError (field "axes")
  kModelsOwn,  // the model's own axes are returned (LinearizedAircraft::axes says which)
};

// The small-perturbation model at `op`: the numeric Jacobian of the nonlinear model at the
// trim (Linearize, in `axes`), or the analytic model of a stability-derivative set
// (AnalyticModel). Decoupled blocks always; A_full/B_full where the model has them.
LinearizedAircraft LinearModelAt(const Aircraft& aircraft, const OperatingPoint& op, Axes axes,
                                 AxesRule rule = AxesRule::kExact);

// The stability and control derivatives at `op` (stability axes): computed at the trim
// (ComputeStabilityDerivatives), or the file's set (FileStabilityDerivatives).
StabilityDerivativeSet DerivativesAt(const Aircraft& aircraft, const OperatingPoint& op);

// The modal analysis at an operating point (notes ch. 5).
struct ModesAnalysis {
  FlightCondition condition;
  std::optional<TrimResult> trim;  // empty for a stability-derivative set
  LinearizedAircraft linear;
  AircraftModes modes;                              // named modes, figures, eigenvectors
  std::optional<StabilityDerivatives> derivatives;  // nondimensional, stability axes
  std::vector<ApproximateMode> longitudinal_approximations, lateral_approximations;
  std::optional<double> n_alpha;  // load factor per radian of alpha, for the CAP
  // LongitudinalLateralCoupling of the trim: 0 for a symmetric aircraft in symmetric flight;
  // above kDecoupledBlocksTolerance each mode has its coupled_eigenvalue (PairWithCoupledModel).
  double coupling = 0;
};

// LinearModelAt (AxesRule::kModelsOwn: a derivative set is analysed in its stability axes),
// the modes, DerivativesAt's nondimensional set and the approximations of notes §5.2-5.4.
// Throws CoupledFlightError at a coupled trim (bank, turn, sideslip): the separate blocks are
// not the aircraft's dynamics there. An asymmetric aircraft (a propeller) in straight flight or
// a pull-up couples them a little: the modes are the blocks', each with the coupled model's
// root beside (PairWithCoupledModel, which throws where the two do not pair). NoSolutionError
// naming the first number of the analysis that is not finite (no printer prints nan or inf). The
// handling-quality Levels follow from HandlingQualities(analysis.modes, flying_qualities,
// analysis.n_alpha).
ModesAnalysis AnalyzeModes(const Aircraft& aircraft, const OperatingPoint& op, Axes axes);

// ---------------------------------------------------------------------------------------
// Open-loop responses.

struct ResponseRequest {
  InputHistory inputs{std::vector<InputRow>(1)};  // increments from the start (and a wind);
                                                  // default: none, the start held
  SimulationOptions options;                      // duration, output rate, tolerances
  bool nonlinear = true;                          // run the nonlinear model (a build-up only)
  bool linear = false;  // run the 12-state body-axes linear model at the operating point
};

struct ResponseRuns {
  // The state both runs start from: the trim, or a stability-derivative set's reference
  // flight as a straight-flight trim (ReferenceTrim: controls are increments from it).
  TrimResult start;
  std::optional<SimulationResult> nonlinear, linear;
};

// The response at `op` of the nonlinear model (SimulateNonlinear), the linear one
// (SimulateLinear with Linearize(aircraft, trim, Axes::kBody) or AnalyticFullModel), or both.
// Both: the linear run covers the nonlinear one's span, so both share one time grid; if the
// linear run leaves the model's validity first, the nonlinear run is redone up to there.
// Throws InputError for neither run, or for the nonlinear run of a stability-derivative set.
ResponseRuns SimulateResponse(const Aircraft& aircraft, const OperatingPoint& op,
                              const ResponseRequest& request);

// The output rate that shows the fastest mode at `op` (RateForFastestMode, sampling.hpp, of
// the linear model in body axes): SimulationOptions::rate where the caller gives none.
SampleRate ResponseRateAt(const Aircraft& aircraft, const OperatingPoint& op);

// ---------------------------------------------------------------------------------------
// Closed loop.

// The plant of a loop at `op`: the control `input` to the signal `measure` of the linear model
// in body axes, the axes the sensors measure in (a stability-derivative set: its stability
// axes), MakeLoopPlant. AnalyzeLoop(plant, design) (loop.hpp) then closes it.
LoopPlant LoopPlantAt(const Aircraft& aircraft, const OperatingPoint& op, const std::string& input,
                      const std::vector<std::pair<std::string, double>>& measure);

// The notes' general loop (Fig. 7.2, eqs. 7.1-7.6; loop_spec.hpp) at `op`: the spec's plant
// from the linear model in body axes (as LoopPlantAt), closed by AnalyzeLoopSpec.
SpecAnalysis LoopSpecAt(const Aircraft& aircraft, const OperatingPoint& op, const LoopSpec& spec);

// ---------------------------------------------------------------------------------------
// Sweep: trim and modes over a grid of conditions.

// Largest grid (and largest number of values along one axis): about a minute of a shared 2-core
// machine. Measured: 251,001 points of the 747 (trim, linearization, modes) took 27.8 s of CPU
// (0.11 ms a point), 91 s of wall time on 2 threads at load 13 (14 s on 2 free cores), 147 MB
// peak with the CSV; the old cap of 1e6 took 12 min and 5.4 GB. A point whose trim fails costs
// ~10 times more (451 such points of the 747 at 0-1000 m, 260-300 m/s: 0.51 s of CPU), so a
// grid of failures only, at the cap, is a few minutes.
inline constexpr std::size_t kMaxSweepPoints = 250000;

struct SweepRequest {
  Condition base;  // every point: its speed/Mach, gamma (altitude and density: the point's ISA)
  std::vector<double> altitudes;  // m; empty: base.altitude only
  std::vector<double> speeds;     // m/s true airspeed, or
  std::vector<double> machs;      // Mach (at most one of the two); empty both: base's
  // The loading of every point (AircraftAtLoading, loading.hpp), swept inside the conditions:
  std::vector<double> masses;   // kg (Loading::mass); empty: the aircraft's
  std::vector<double> cgs;      // m aft of the reference point (Loading::cg), or
  std::vector<double> cg_macs;  // fractions of c (Loading::cg_mac); at most one of the two
  TrimRequest trim;             // the kind of steady flight at every point; condition unused
  unsigned threads = 0;         // worker threads; 0: every core; capped to the cores
};

// One grid point. A point whose condition is illegal or without a trim carries the message in
// `error` (and no trim or modes); `condition` is set once the condition resolved.
struct SweepPoint {
  double altitude = 0;
  std::optional<double> speed, mach;       // as asked
  std::optional<double> mass, cg, cg_mac;  // the loading, as asked (none: the aircraft's)
  std::optional<FlightCondition> condition;
  std::optional<TrimResult> trim;
  std::optional<AircraftModes> modes;
  // Static margin K_n = -Cm_alpha / CL_alpha at the point's loading (fraction of c; notes eq.
  // 4.11), CL_alpha = -Cza - CD0 (stability axes).
  std::optional<double> static_margin;
  // The MIL-F-8785C verdicts (HandlingQualities) where the aircraft has flying_qualities.
  std::vector<Verdict> levels;
  std::string error;
};

// Solves every point of altitudes x (speeds or machs) x masses x (cgs or cg_macs), in that
// nested order, each with AnalyzeModes (stability axes) at its loading, on
// min(threads, cores) threads, and hands each point to `sink` in grid order, whatever the
// threads did. Memory stays bounded: points are solved in batches and only a batch is held.
// A loading AircraftAtLoading refuses is that point's error. Throws InputError before any work
// for a grid past kMaxSweepPoints, both speeds and machs, both cgs and cg_macs, a glide with
// a given flight-path angle (trim.given.gamma: no point could trim), or
// an aircraft that is not trimmed (a stability-derivative set); CoupledFlightError (the
// first in grid order) at a coupled trim, which refuses the whole sweep. An exception thrown by
// `sink` or a worker ends the sweep after every thread has been joined.
void Sweep(const Aircraft& aircraft, const SweepRequest& request,
           const std::function<void(const SweepPoint&)>& sink);

}  // namespace flightsim
