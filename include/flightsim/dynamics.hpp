// The nonlinear rigid-body 6-DOF model of notes ch. 2: one templated entry point for double
// (simulation) and ceres::Jet (exact Jacobians for trim and linearization).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>

#include "flightsim/aerodynamics.hpp"
#include "flightsim/air_data.hpp"
#include "flightsim/aircraft.hpp"
#include "flightsim/atmosphere.hpp"
#include "flightsim/condition.hpp"
#include "flightsim/daveml_aircraft.hpp"
#include "flightsim/environment.hpp"
#include "flightsim/jsbsim_aircraft.hpp"
#include "flightsim/jsbsim_propulsion.hpp"
#include "flightsim/propulsion.hpp"
#include "flightsim/rotations.hpp"
#include "flightsim/tables_aerodynamics.hpp"
#include "flightsim/types.hpp"

namespace flightsim {

// The state derivative and the quantities computed on the way that callers report.
template <typename T>
struct ModelEvaluation {
  StateVector<T> x_dot;
  AirData<T> air;
  AeroCoefficients<T> coefficients;
  T alphadot;           // rad/s, solved exactly (see below)
  Vector3<T> force_B;   // aerodynamic + thrust force, N (no weight)
  Vector3<T> moment_B;  // aerodynamic + thrust moment about the CG, N m
  T thrust;             // N
  T load_factor;        // n = -Z_W / (m g)
};

// Nondimensional aerodynamic inputs at air data `air` and body rates w_B, with alphadot_hat 0.
// Rates are in the stability axes of the instantaneous alpha (interface "Aerodynamic axes").
template <typename T>
AeroInputs<T> ComputeAeroInputs(const Geometry& geo, const AirData<T>& air, const Vector3<T>& w_B,
                                const ControlVector<T>& u) {
  using std::cos;
  using std::sin;
  const T ca = cos(air.alpha), sa = sin(air.alpha);
  const T p_s = w_B.x() * ca + w_B.z() * sa;
  const T r_s = -w_B.x() * sa + w_B.z() * ca;
  return AeroInputs<T>{air.alpha,
                       air.beta,
                       air.mach,
                       p_s * geo.b / (T(2) * air.V),
                       w_B.y() * geo.c / (T(2) * air.V),
                       r_s * geo.b / (T(2) * air.V),
                       T(0),
                       u};
}

// Aerodynamic force and moment in body axes from the coefficients at alpha.
template <typename T>
struct AeroLoads {
  Vector3<T> force_B, moment_B;
};
template <typename T>
AeroLoads<T> AeroLoadsInBodyAxes(const Geometry& geo, const T& qS, const T& alpha,
                                 const AeroCoefficients<T>& c) {
  using std::cos;
  using std::sin;
  const T ca = cos(alpha), sa = sin(alpha);
  AeroLoads<T> loads;
  // Lift and drag in the stability axes of alpha, notes eq. (4.1); side force along y_B.
  loads.force_B =
      Vector3<T>(qS * (c.CL * sa - c.CD * ca), qS * c.CY, qS * (-c.CL * ca - c.CD * sa));
  // Roll and yaw moments from stability axes back to body axes; pitch is common to both.
  const T L_s = qS * geo.b * c.Cl, N_s = qS * geo.b * c.Cn;
  loads.moment_B = Vector3<T>(L_s * ca - N_s * sa, qS * geo.c * c.Cm, L_s * sa + N_s * ca);
  return loads;
}

// The thrust from the aircraft's propulsion model: its engines, a DAVE-ML model or a JSBSim
// model's engines (every engine at flightsim's throttle, in the air `ambient`: its density
// altitude, pressure, temperature and speed of sound, with the air data's density); `thrust` is
// the force's x component. `read`, when given, receives what a JSBSim aerodynamics reads of the
// JSBSim engines (zero without them).
template <typename T>
PropulsionLoads<T> PropulsionAt(const Aircraft& ac, const AirData<T>& air,
                                const AmbientAir<T>& ambient, const Vector3<T>& w_B,
                                const ControlVector<T>& u,
                                JsbsimPropulsionProperties<T>* read = nullptr) {
  if (ac.propulsion.jsbsim) {
    using std::cos;
    using std::sin;
    const T cos_beta = cos(air.beta);
    const jsbsim::EngineConditions<T> conditions{
        air.mach,
        ambient.density_altitude,
        ambient.pressure,
        ambient.temperature,
        air.rho,
        ambient.speed_of_sound,
        Vector3<T>(air.V * cos(air.alpha) * cos_beta, air.V * sin(air.beta),
                   air.V * sin(air.alpha) * cos_beta),
        w_B};
    std::array<jsbsim::EngineOutput<T>, kMaxJsbsimEngines> each;
    const jsbsim::PropulsionLoads<T> p =
        jsbsim::ComputePropulsionLoads(*ac.propulsion.jsbsim, conditions, u[kThrottle],
                                       ac.propulsion.jsbsim_cg, each.data(), each.size());
    if (read != nullptr) {
      using JP = JsbsimEngineProperty;
      const std::size_t n = std::min(each.size(), ac.propulsion.jsbsim->engines.size());
      read->moment_lbsft = p.moment_B / (kJsbsimPoundForce * kJsbsimFoot);
      for (std::size_t i = 0; i < n; ++i) {
        auto& e = read->engines[i];
        e[static_cast<int>(JP::kThrustCoefficient)] = each[i].thrust_coefficient;
        e[static_cast<int>(JP::kAdvanceRatio)] = each[i].advance_ratio;
        e[static_cast<int>(JP::kInducedVelocityFps)] = each[i].induced_velocity / kJsbsimFoot;
        e[static_cast<int>(JP::kN2)] = each[i].n2;
      }
    }
    return PropulsionLoads<T>{p.force_B, p.moment_B, p.force_B.x()};
  }
  if (ac.propulsion.daveml)
    return DavemlPropulsionLoads(*ac.propulsion.daveml,
                                 FlightQuantitiesAt(air, ambient.altitude, w_B, u));
  return ComputePropulsion(ac.propulsion, u[kThrottle], air.rho, air.V);
}

// The aerodynamic coefficients from whichever model the aircraft's `aerodynamics` holds: the one
// place the dynamics choose between the linear build-up, the file's tables, a DAVE-ML model and
// a JSBSim model (the facade's variant, src/analysis_model.hpp, treats all as one nonlinear,
// trimmable kind). `*alphadot_matters` says whether the coefficients depend on alphadot_hat
// (the build-up's CLadot, Cmadot; tables with alphadot terms; a JSBSim model that reads
// aero/alphadot; a DAVE-ML model has no alphadot input), so the dynamics evaluate once where
// they do not; a caller that asks for it gets CL_alphadot_hat (a JSBSim model evaluates twice
// for it).
// `ambient` is the air the models read (the altitude, the atmosphere's state): the dynamics'
// ISA (IsaAmbientAir), or another implementation's air for a comparison (LoadsAt); `kinematics`
// (attitude, Earth velocity) is read by a JSBSim model only.
// `propulsion` is what a JSBSim aerodynamics reads of the engines at this state (PropulsionAt's
// `read`); without it, such an aerodynamics has the propulsion evaluated here first.
template <typename T>
AeroCoefficients<T> AeroCoefficientsAt(const Aircraft& ac, const AirData<T>& air,
                                       const AmbientAir<T>& ambient,
                                       const EarthKinematics<T>& kinematics, const Vector3<T>& w_B,
                                       const AeroInputs<T>& in, bool* alphadot_matters = nullptr,
                                       const JsbsimPropulsionProperties<T>* propulsion = nullptr) {
  const Aerodynamics& a = *ac.aerodynamics;
  if (alphadot_matters != nullptr)
    *alphadot_matters = a.tables   ? a.tables->has_alphadot
                        : a.jsbsim ? a.jsbsim->has_alphadot
                                   : !a.daveml;
  if (a.tables) return TablesAeroCoefficients(*a.tables, ac.geometry, air, w_B, in);
  if (a.jsbsim) {
    JsbsimPropulsionProperties<T> own;
    if (propulsion == nullptr && a.jsbsim->reads_propulsion)
      PropulsionAt(ac, air, ambient, w_B, in.controls, &own);
    return JsbsimAeroCoefficients(*a.jsbsim, ac.geometry, air, ambient, kinematics, w_B, in,
                                  alphadot_matters != nullptr,
                                  propulsion != nullptr ? *propulsion : own);
  }
  if (a.daveml)
    return DavemlAeroCoefficients(*a.daveml, ac.geometry,
                                  FlightQuantitiesAt(air, ambient.altitude, w_B, in.controls));
  return LinearAeroCoefficients(a, in);
}

// The highest Mach number the aircraft's aerodynamic model is flown at, naming the model, for
// ResolveCondition; the same choice of model as AeroCoefficientsAt. Each is flown subsonic
// only: the build-up's Mach terms are linear, the bundled tables stop below the transonic range,
// and neither a DAVE-ML nor a JSBSim model says where its data end.
inline MachLimit MachLimitOf(const Aircraft& ac) {
  if (!ac.aerodynamics) return {};
  const Aerodynamics& a = *ac.aerodynamics;
  const std::string whose = "aircraft '" + ac.name + "''s ";
  if (a.tables) return {kMaxMach, whose + "aerodynamics.tables are flown subsonic only"};
  if (a.jsbsim)
    return {kMaxMach, whose + "JSBSim model (" + a.jsbsim->file + ") is flown subsonic only"};
  if (a.daveml)
    return {kMaxMach,
            whose + "DAVE-ML aerodynamics (" + a.daveml->file + ") are flown subsonic only"};
  return {kMaxMach, whose +
                        "build-up aerodynamics are linear in Mach (CLM, CDM, CmM): subsonic "
                        "flight only"};
}

// Evaluates the model at state x, controls u. Requires aircraft.aerodynamics (the caller
// checks: trim and simulation refuse a stability-derivative-only file at the boundary).
template <typename T>
ModelEvaluation<T> EvaluateModel(const Aircraft& ac, const StateVector<T>& x,
                                 const ControlVector<T>& u, const Environment& env) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const Geometry& geo = ac.geometry;
  const double m = ac.mass;
  const Vector3<T> v_B = x.template segment<3>(kU);
  const Vector3<T> w_B = x.template segment<3>(kP);
  const T phi = x[kPhi], theta = x[kTheta], psi = x[kPsi];

  ModelEvaluation<T> ev;
  const AmbientAir<T> ambient = IsaAmbientAir(T(env.reference_altitude) - x[kZ], env);
  ev.air = ComputeAirData(v_B, ambient);
  const T& V = ev.air.V;
  AeroInputs<T> in = ComputeAeroInputs(geo, ev.air, w_B, u);

  // The propulsion first: a JSBSim aerodynamics may read it (JsbsimPropulsionProperties).
  JsbsimPropulsionProperties<T> engines;
  const PropulsionLoads<T> thrust = PropulsionAt(ac, ev.air, ambient, w_B, u, &engines);
  const Matrix3<T> R_EB = RotationEarthFromBody(phi, theta, psi);
  // Translational kinematics, notes eq. (2.13): r_dot_E = L_EB V + V_wE.
  ev.x_dot.template segment<3>(kX) = R_EB * v_B + env.wind_E.template cast<T>();
  const EarthKinematics<T> kinematics{phi, theta, psi, ev.x_dot.template segment<3>(kX)};

  // Everything in the translational acceleration except the aerodynamic force, notes eq. (2.21)
  // with constant-or-slowly-varying wind: v_dot = F/m + g_B - w x v - R_BE wind_rate_E.
  const Vector3<T> g_B(-kGravity * sin(theta), kGravity * cos(theta) * sin(phi),
                       kGravity * cos(theta) * cos(phi));
  const Vector3<T> a_rest = thrust.force_B / T(m) + g_B - w_B.cross(v_B) -
                            R_EB.transpose() * env.wind_rate_E.template cast<T>();

  // alphadot = (u w_dot - w u_dot)/(u^2 + w^2). Drag acts along (u, w), so it drops out of
  // u Z - w X = -V_xz qbar S CL: alphadot depends on the aerodynamics only through CL, which is
  // affine in alphadot_hat. Solving that one linear equation is exact (the m - Z_wdot of notes
  // eq. 2.48, in the nonlinear model); CD, quadratic in CL, is then evaluated at the solution.
  const T qS = ev.air.qbar * geo.S;
  const T Vxz2 = v_B.x() * v_B.x() + v_B.z() * v_B.z();
  const T Vxz = sqrt(Vxz2);
  bool alphadot_matters = true;
  const AeroCoefficients<T> c0 =
      AeroCoefficientsAt(ac, ev.air, ambient, kinematics, w_B, in, &alphadot_matters, &engines);
  const T k_hat = geo.c / (T(2) * V);  // alphadot_hat per alphadot
  const T numerator = -qS * c0.CL * Vxz / T(m) + v_B.x() * a_rest.z() - v_B.z() * a_rest.x();
  const T slope = qS * c0.CL_alphadot_hat * k_hat * Vxz / T(m);
  ev.alphadot = numerator / (Vxz2 + slope);
  in.alphadot_hat = ev.alphadot * k_hat;
  ev.coefficients = alphadot_matters ? AeroCoefficientsAt(ac, ev.air, ambient, kinematics, w_B, in,
                                                          nullptr, &engines)
                                     : c0;
  const AeroCoefficients<T>& c = ev.coefficients;
  const T ca = cos(ev.air.alpha), sa = sin(ev.air.alpha);

  const AeroLoads<T> aero = AeroLoadsInBodyAxes(geo, qS, ev.air.alpha, c);
  ev.force_B = aero.force_B + thrust.force_B;
  ev.moment_B = aero.moment_B + thrust.moment_B;
  ev.thrust = thrust.thrust;
  // Load factor: force along -z_W, z_W = (-sin alpha, 0, cos alpha) in body axes.
  ev.load_factor = (ev.force_B.x() * sa - ev.force_B.z() * ca) / T(m * kGravity);

  // Force equations, notes eq. (2.21).
  ev.x_dot.template segment<3>(kU) = aero.force_B / T(m) + a_rest;
  // Moment equations, notes eqs. (2.7), (2.22) with the corrected sign of Ixz(p^2 - r^2):
  // I w_dot = M - w x (I w + h*), solved with the primed inertias of notes eq. (2.39).
  const Inertia& I = ac.inertia;
  const Vector3<T> h_B(I.Ixx * w_B.x() - I.Ixz * w_B.z() + ac.propulsion.angular_momentum.x(),
                       I.Iyy * w_B.y() + ac.propulsion.angular_momentum.y(),
                       I.Izz * w_B.z() - I.Ixz * w_B.x() + ac.propulsion.angular_momentum.z());
  const Vector3<T> net = ev.moment_B - w_B.cross(h_B);
  const double det = I.Ixx * I.Izz - I.Ixz * I.Ixz;
  ev.x_dot[kP] = (I.Izz * net.x() + I.Ixz * net.z()) / det;
  ev.x_dot[kQ] = net.y() / I.Iyy;
  ev.x_dot[kR] = (I.Ixx * net.z() + I.Ixz * net.x()) / det;
  // Rotational kinematics, notes eq. (2.19).
  ev.x_dot.template segment<3>(kPhi) = EulerRates(phi, theta, w_B);
  return ev;
}

// The model's right-hand side x_dot = f(x, u): the entry point for simulation and Jacobians.
template <typename T>
StateVector<T> StateDerivative(const Aircraft& ac, const StateVector<T>& x,
                               const ControlVector<T>& u, const Environment& env) {
  return EvaluateModel(ac, x, u, env).x_dot;
}

// The aerodynamic and thrust loads at state x and controls u with alphadot GIVEN instead of
// solved: the entry for stability derivatives with respect to w_dot (notes Table 3.3), where
// alphadot is an independent variable. force_B and moment_B as in ModelEvaluation.
template <typename T>
AeroLoads<T> EvaluateLoads(const Aircraft& ac, const StateVector<T>& x, const ControlVector<T>& u,
                           const Environment& env, const T& alphadot) {
  const Geometry& geo = ac.geometry;
  const AmbientAir<T> ambient = IsaAmbientAir(T(env.reference_altitude) - x[kZ], env);
  const AirData<T> air = ComputeAirData<T>(x.template segment<3>(kU), ambient);
  const Vector3<T> w_B = x.template segment<3>(kP);
  AeroInputs<T> in = ComputeAeroInputs<T>(geo, air, w_B, u);
  in.alphadot_hat = alphadot * geo.c / (T(2) * air.V);
  JsbsimPropulsionProperties<T> engines;
  const PropulsionLoads<T> thrust = PropulsionAt(ac, air, ambient, w_B, u, &engines);
  const EarthKinematics<T> kinematics{
      x[kPhi], x[kTheta], x[kPsi],
      RotationEarthFromBody(x[kPhi], x[kTheta], x[kPsi]) * x.template segment<3>(kU) +
          env.wind_E.template cast<T>()};
  const AeroCoefficients<T> c =
      AeroCoefficientsAt(ac, air, ambient, kinematics, w_B, in, nullptr, &engines);
  AeroLoads<T> loads = AeroLoadsInBodyAxes(geo, air.qbar * geo.S, air.alpha, c);
  loads.force_B += thrust.force_B;
  loads.moment_B += thrust.moment_B;
  return loads;
}

}  // namespace flightsim
