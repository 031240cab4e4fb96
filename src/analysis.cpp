// The analysis facade (include/flightsim/analysis.hpp): each call visits the aircraft's model
// kind (analysis_model.hpp) once.
#include "flightsim/analysis.hpp"

#include <cmath>
#include <string>
#include <tuple>
#include <variant>

#include "analysis_finite.hpp"
#include "analysis_model.hpp"
#include "flightsim/dynamics.hpp"
#include "flightsim/format.hpp"
#include "flightsim/linearize.hpp"
#include "flightsim/types.hpp"

namespace flightsim {

namespace {

template <typename F>
decltype(auto) VisitModel(const Aircraft& aircraft, F&& f) {
  return std::visit(std::forward<F>(f), detail::ModelOf(aircraft));
}

// Normal load factor per radian of alpha, qbar S CL_alpha / (m g) = CL_alpha / Cw0, with
// CL_alpha = -Cza - CD0 in stability axes (Cza = -(CL_alpha + CD0)).
double LoadFactorPerAlpha(const StabilityDerivatives& d, const ReferenceFlight& r) {
  const double qbar = 0.5 * r.rho * r.u0 * r.u0;
  return qbar * r.geometry.S * (-d.Cza - d.CD0) / (r.mass * kGravity);
}

}  // namespace

Condition StartCondition(const Aircraft& aircraft) {
  return VisitModel(aircraft, [](const auto& model) { return model.Start(); });
}

BodyLoads LoadsAt(const Aircraft& aircraft, const LoadsState& state) {
  if (!aircraft.aerodynamics)
    throw InputError("LoadsAt: the aircraft has no `aerodynamics` (a stability-derivative set)");
  const AmbientAir<double>& ambient = state.ambient;
  for (const auto& [field, value, positive] :
       {std::tuple{"ambient.altitude", ambient.altitude, false},
        std::tuple{"ambient.density_altitude", ambient.density_altitude, false},
        std::tuple{"ambient.temperature", ambient.temperature, true},
        std::tuple{"ambient.pressure", ambient.pressure, true},
        std::tuple{"ambient.density", ambient.density, true},
        std::tuple{"ambient.speed_of_sound", ambient.speed_of_sound, true},
        std::tuple{"alphadot", state.alphadot, false}})
    if (!std::isfinite(value) || (positive && value <= 0))
      throw InputError(std::string("LoadsState::") + field + " must be " +
                       (positive ? "finite and > 0" : "finite") + ", got " + FormatNumber(value));
  if (!state.v_B.allFinite() || state.v_B.norm() <= 0)
    throw InputError("LoadsState::v_B must be finite with a nonzero airspeed");
  if (!state.w_B.allFinite()) throw InputError("LoadsState::w_B must be finite");
  if (!state.u.allFinite()) throw InputError("LoadsState::u must be finite");
  if (!state.euler.allFinite()) throw InputError("LoadsState::euler must be finite");
  const Eigen::Vector3d& e = state.euler;
  const EarthKinematics<double> kinematics{e.x(), e.y(), e.z(),
                                           RotationEarthFromBody(e.x(), e.y(), e.z()) * state.v_B};
  const AirData<double> air = ComputeAirData(state.v_B, ambient);
  AeroInputs<double> in = ComputeAeroInputs(aircraft.geometry, air, state.w_B, state.u);
  in.alphadot_hat = state.alphadot * aircraft.geometry.c / (2 * air.V);
  JsbsimPropulsionProperties<double> engines;
  const PropulsionLoads<double> thrust =
      PropulsionAt(aircraft, air, ambient, state.w_B, state.u, &engines);
  const AeroCoefficients<double> c =
      AeroCoefficientsAt(aircraft, air, ambient, kinematics, state.w_B, in, nullptr, &engines);
  const AeroLoads<double> aero =
      AeroLoadsInBodyAxes(aircraft.geometry, air.qbar * aircraft.geometry.S, air.alpha, c);
  return {aero.force_B, aero.moment_B, thrust.force_B, thrust.moment_B};
}

BodyLoads LoadsAt(const Aircraft& aircraft, double altitude, const Eigen::Vector3d& v_B,
                  const Eigen::Vector3d& w_B, const ControlVector<double>& u, double alphadot) {
  return LoadsAt(aircraft, LoadsState{IsaAmbientAir(altitude, Environment{}), v_B, w_B,
                                      Eigen::Vector3d::Zero(), u, alphadot});
}

OperatingPoint TrimAt(const Aircraft& aircraft, const TrimRequest& request) {
  return VisitModel(aircraft, [&](const auto& model) {
    TrimRequest r = request;
    if (!r.condition) r.condition = model.Start();
    return model.At(r);
  });
}

LinearizedAircraft LinearModelAt(const Aircraft& aircraft, const OperatingPoint& op, Axes axes,
                                 AxesRule rule) {
  return VisitModel(aircraft, [&](const auto& model) { return model.Linear(op, axes, rule); });
}

StabilityDerivativeSet DerivativesAt(const Aircraft& aircraft, const OperatingPoint& op) {
  return VisitModel(aircraft, [&](const auto& model) { return model.Derivatives(op); });
}

ModesAnalysis AnalyzeModes(const Aircraft& aircraft, const OperatingPoint& op, Axes axes) {
  ModesAnalysis a;
  a.condition = op.condition;
  a.trim = op.trim;
  a.linear = LinearModelAt(aircraft, op, axes, AxesRule::kModelsOwn);
  a.coupling = LongitudinalLateralCoupling(a.linear);
  const bool symmetric_flight =
      !a.trim || a.trim->kind == TrimKind::kStraight || a.trim->kind == TrimKind::kPullUp;
  if (!symmetric_flight) RequireDecoupledBlocks(a.linear);
  a.modes = Modes(a.linear);
  if (a.coupling > kDecoupledBlocksTolerance) PairWithCoupledModel(a.linear, a.modes);
  a.derivatives = DerivativesAt(aircraft, op).nondimensional;
  a.longitudinal_approximations = LongitudinalApproximations(*a.derivatives, a.linear.reference);
  a.n_alpha = LoadFactorPerAlpha(*a.derivatives, a.linear.reference);
  a.lateral_approximations =
      LateralApproximations(a.derivatives, a.linear.reference, a.modes.lateral);
  detail::RequireFinite(a);
  return a;
}

LoopPlant LoopPlantAt(const Aircraft& aircraft, const OperatingPoint& op, const std::string& input,
                      const std::vector<std::pair<std::string, double>>& measure) {
  return MakeLoopPlant(LinearModelAt(aircraft, op, Axes::kBody, AxesRule::kModelsOwn), input,
                       measure);
}

SampleRate ResponseRateAt(const Aircraft& aircraft, const OperatingPoint& op) {
  return RateForFastestMode(LinearModelAt(aircraft, op, Axes::kBody, AxesRule::kModelsOwn));
}

SpecAnalysis LoopSpecAt(const Aircraft& aircraft, const OperatingPoint& op, const LoopSpec& spec) {
  return AnalyzeLoopSpec(LinearModelAt(aircraft, op, Axes::kBody, AxesRule::kModelsOwn), spec);
}

}  // namespace flightsim
