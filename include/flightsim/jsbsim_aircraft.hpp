// A JSBSim aircraft's aerodynamics flying in flightsim: the file's axes (LIFT/DRAG/SIDE or X/Y/Z,
// ROLL/PITCH/YAW), each a sum of JSBSim functions compiled at load into one flat program
// (daveml_program.hpp; the compiler is src/jsbsim_program.hpp, the reader
// src/jsbsim_aircraft_read.cpp). The program runs in JSBSim's units on the properties JSBSim
// derives from the state (JsbsimQuantity, with FGAuxiliary's and FGAerodynamics' definitions),
// and its sums become body-axis forces and moments about the CG as FGAerodynamics::Run makes
// them. Evaluation is templated on the scalar and allocates nothing: the slots live in a
// fixed-capacity JsbsimWorkspace on the caller's stack, whose capacity the reader checks once.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "flightsim/aero_axes.hpp"
#include "flightsim/aerodynamics.hpp"
#include "flightsim/air_data.hpp"
#include "flightsim/aircraft.hpp"
#include "flightsim/atmosphere.hpp"
#include "flightsim/daveml_program.hpp"
#include "flightsim/jsbsim_turboprop.hpp"
#include "flightsim/rotations.hpp"
#include "flightsim/types.hpp"

namespace flightsim {

// Exact SI values of JSBSim's English units.
inline constexpr double kJsbsimFoot = 0.3048;                 // m
inline constexpr double kJsbsimPoundForce = 4.4482216152605;  // N
inline constexpr double kJsbsimSlug = 14.593902937206364;     // kg
inline constexpr double kJsbsimSlugPerCubicFoot = kJsbsimSlug / (0.3048 * 0.3048 * 0.3048);
inline constexpr double kJsbsimPsf = kJsbsimPoundForce / (kJsbsimFoot * kJsbsimFoot);  // Pa
inline constexpr double kJsbsimRadToDeg = 57.295779513082320876;

// The JSBSim properties flightsim supplies from its state, in JSBSim's units (the property
// name's suffix). JSBSim's definitions (src/models/FGAuxiliary.cpp, FGAuxiliary::Run;
// FGAerodynamics.cpp, FGAerodynamics::Run; FGFCS.cpp, FGFCS::SetDePos ...):
//   aero/qbar-psf = rho Vt^2 / 2; aero/qbarUW-psf = rho (u^2 + w^2) / 2; qbarUV with u, v;
//   aero/qbar-area = qbar Sw; aero/alpha-rad = atan2(w, u), aero/alpha-wing-rad the same plus
//   the wing's incidence metrics/iw-rad (FGAerodynamics' alphaw); aero/beta-rad = atan2(v,
//   sqrt(u^2 + w^2)); aero/mag-beta = |beta|; aero/bi2vel = b / (2 Vt), aero/ci2vel = cbar /
//   (2 Vt); velocities/p|q|r-aero-rad_sec the body rates relative to the air (flightsim's
//   air is not rotating: the body rates); velocities/u|v|w-aero-fps the air-relative body
//   velocity; velocities/mach = Vt / a; aero/h_b-cg-ft = h_agl / b and aero/h_b-mac-ft the
//   same at the aerodynamic reference point (flightsim's ground is at sea level; the reference
//   point's height above the CG, under a foot, is left out: the fleet's ground-effect tables
//   are flat above h/b of about 1.1); aero/cl-squared = (lift / (qbar Sw))^2 with the lift of
//   the same evaluation (JSBSim takes the previous frame's: the same at a steady state);
//   aero/betadot is 0 (flightsim solves alphadot only); the surfaces in JSBSim's signs
//   (each surface positive trailing edge down: left aileron = -aileron, right aileron =
//   +aileron, elevator and rudder as flightsim's), -deg = -rad in degrees, mag- = |rad|,
//   -norm = rad over the travel limit on its side; velocities/ve-kts = Vt sqrt(rho / rho0) with
//   JSBSim's own rho0 (EquivalentAirspeedKts); atmosphere/T-R, P-psf and position/h-sl-ft the
//   ambient air's (AmbientAir: the dynamics' ISA at the altitude, or JSBSim's own air in a
//   comparison); attitude/phi|theta|psi (and roll|pitch|heading-true) the Euler angles
//   (FGPropagate::bind), velocities/v-north|east|down-fps the velocity relative to the Earth
//   and flight-path/gamma its angle above the horizontal (FGAuxiliary::Run; EarthKinematics);
//   velocities/vc-kts, the calibrated airspeed (FGAuxiliary::VcalibratedFromMach: the
//   Mach number that gives the pitot's impact pressure at JSBSim's standard sea level, times its
//   sea-level speed of sound; JsbsimCalibratedKts); aero/Re = Vt cbar / nu, nu = mu / rho with
//   Sutherland's mu = 2.26969e-8 T^1.5 / (T + 198.72) slug/(ft s), T in R
//   (FGAtmosphere::CalculateDerived).
// And what the aerodynamics read of the propulsion, computed before them (JSBSim's FGPropulsion
// runs before FGAerodynamics in FGFDMExec's model order): moments/l|m|n-prop-lbsft, the sum of
// the engines' moments about the CG in body axes (FGPropulsion::Run's vMoments, lbf ft), and per
// propeller engine i (FGPropeller::Calculate) propulsion/engine[i]/thrust-coefficient (C_T with
// its factor and Mach table), advance-ratio (J) and prop-induced-velocity_fps (McCormick's
// momentum theory, Vinduced), JsbsimEngineQuantity(i, ...); per turbine i
// propulsion/engine[i]/n2, the spool settled (FGTurbine::Run's Seek reached IdleN2 + throttle
// (MaxN2 - IdleN2)).
inline constexpr int kMaxJsbsimEngines = 8;  // the engines whose properties the aerodynamics read
enum class JsbsimEngineProperty : int {
  kThrustCoefficient,
  kAdvanceRatio,
  kInducedVelocityFps,
  kN2,  // a turbine's propulsion/engine[i]/n2
  kCount
};
inline constexpr int kNumJsbsimEngineProperties = static_cast<int>(JsbsimEngineProperty::kCount);
enum class JsbsimQuantity : int {
  kQbarPsf,
  kQbarUWPsf,
  kQbarUVPsf,
  kQbarArea,  // lbf
  kAlphaRad,
  kAlphaDeg,
  kAlphaWingRad,
  kBetaRad,
  kBetaDeg,
  kMagBetaRad,
  kMagBetaDeg,
  kAlphadotRadSec,
  kAlphadotDegSec,
  kBetadotRadSec,
  kBetadotDegSec,
  kBi2vel,  // s
  kCi2vel,
  kHOverBCg,
  kHOverBMac,
  kPAeroRadSec,
  kQAeroRadSec,
  kRAeroRadSec,
  kUAeroFps,
  kVAeroFps,
  kWAeroFps,
  kVtFps,
  kVtKts,
  kMach,
  kVeKts,
  kVcKts,     // velocities/vc-kts
  kReynolds,  // aero/Re
  kRhoSlugsFt3,
  kTemperatureR,
  kPressurePsf,
  kAltitudeFt,  // position/h-sl-ft, and h-agl-ft (the ground at sea level)
  kPhiRad,      // attitude/phi-rad, roll-rad
  kThetaRad,    // attitude/theta-rad, pitch-rad
  kPsiRad,      // attitude/psi-rad, heading-true-rad
  kPhiDeg,
  kThetaDeg,
  kPsiDeg,
  kGammaRad,  // flight-path/gamma-rad
  kGammaDeg,
  kVNorthFps,  // velocities/v-north-fps (FGPropagate's vVel, relative to the Earth)
  kVEastFps,
  kVDownFps,
  kElevatorRad,
  kElevatorDeg,
  kElevatorNorm,
  kMagElevatorRad,
  kLeftAileronRad,
  kLeftAileronDeg,
  kLeftAileronNorm,
  kMagLeftAileronRad,
  kRightAileronRad,
  kRightAileronDeg,
  kRightAileronNorm,
  kMagRightAileronRad,
  kRudderRad,
  kRudderDeg,
  kRudderNorm,
  kMagRudderRad,
  kThrottleNorm,  // fcs/throttle-pos-norm (every engine)
  kClSquared,
  kLoadFactor,            // forces/load-factor
  kPropRollMomentLbsft,   // moments/l-prop-lbsft
  kPropPitchMomentLbsft,  // moments/m-prop-lbsft
  kPropYawMomentLbsft,    // moments/n-prop-lbsft
  kEngineFirst,           // JsbsimEngineQuantity(0, first property)
  kCount = kEngineFirst + kMaxJsbsimEngines * kNumJsbsimEngineProperties
};
inline constexpr int kNumJsbsimQuantities = static_cast<int>(JsbsimQuantity::kCount);

// Engine `engine`'s (0 .. kMaxJsbsimEngines - 1) property p.
constexpr JsbsimQuantity JsbsimEngineQuantity(int engine, JsbsimEngineProperty p) {
  return static_cast<JsbsimQuantity>(static_cast<int>(JsbsimQuantity::kEngineFirst) +
                                     engine * kNumJsbsimEngineProperties + static_cast<int>(p));
}

// What the aerodynamics read of the propulsion at one state, in JSBSim's units (see above); the
// dynamics fill it from the engines (PropulsionAt in dynamics.hpp), zero without engines.
template <typename T>
struct JsbsimPropulsionProperties {
  Vector3<T> moment_lbsft = Vector3<T>::Zero();
  std::array<std::array<T, kNumJsbsimEngineProperties>, kMaxJsbsimEngines> engines{};
};

// The largest program a JSBSim aircraft evaluates in place (JsbsimWorkspace). The fleet's
// biggest aerodynamics (the f16's, with its FCS schedules) needs under 600 slots; a slot of
// ceres::Jet<double, 12> is 104 bytes, so the workspace stays under 120 kB of stack.
inline constexpr int kMaxJsbsimSlots = 1024;
inline constexpr int kMaxJsbsimStack = 64;
inline constexpr int kMaxJsbsimLookups = 256;

template <typename T>
using JsbsimWorkspace =
    daveml::FixedWorkspace<T, kMaxJsbsimSlots, kMaxJsbsimStack, kMaxJsbsimLookups>;

struct JsbsimInputBinding {
  int slot = 0;
  JsbsimQuantity quantity = JsbsimQuantity::kAlphaRad;
};

// FGAerodynamics' axis systems: forces in wind axes (LIFT, DRAG, SIDE; JSBSim's wind axes with
// beta, lift and drag positive up and aft), body axes (X, Y, Z), body axial/normal (AXIAL,
// SIDE, NORMAL: X and Z negated), stability axes; moments in body, stability or wind axes.
enum class JsbsimAxes { kWind, kBody, kBodyAxialNormal, kStability };

struct JsbsimAerodynamics {
  std::shared_ptr<const daveml::Model> model;
  std::vector<double> initial;  // every slot's value before a run (constants; NaN otherwise)
  std::vector<JsbsimInputBinding> inputs;
  // Per axis (force axes 0-2 in FGAerodynamics' order DRAG|X, SIDE|Y, LIFT|Z; moments 3-5 ROLL,
  // PITCH, YAW) the slots of its functions; the `apply_at_cg` force terms apart.
  std::array<std::vector<int>, 6> terms;
  std::array<std::vector<int>, 3> terms_at_cg;
  JsbsimAxes force_axes = JsbsimAxes::kWind;
  JsbsimAxes moment_axes = JsbsimAxes::kBody;
  // The aerodynamic reference point from the CG in body axes, ft (FGMassBalance::
  // StructuralToBody of AERORP: vDXYZcg of FGAerodynamics::Run).
  Eigen::Vector3d rp_from_cg_ft = Eigen::Vector3d::Zero();
  // The slot of <aero_ref_pt_shift_x>'s function, the reference point's shift aft in chords
  // (FGAerodynamics' AeroRPShift; the Concorde's of Mach), or -1.
  int rp_shift_slot = -1;
  double Sw_sqft = 0, bw_ft = 0, cbarw_ft = 0;
  double incidence_rad = 0;  // metrics/iw-rad, the wing's incidence (<wing_incidence>)
  // Travel limits of the surfaces in JSBSim's signs (rad), for the -norm properties.
  ControlLimit elevator, left_aileron, right_aileron, rudder;
  bool has_alphadot = false;      // the program reads aero/alphadot-*
  bool has_cl_squared = false;    // the program reads aero/cl-squared: evaluated twice
  bool has_load_factor = false;   // the program reads forces/load-factor: evaluated twice
  double weight_lbs = 1;          // JSBSim's Mass slugtolb (FGAuxiliary::GetNlf)
  bool reads_propulsion = false;  // the program reads a JsbsimPropulsionProperties quantity
  std::string file;
};

template <typename T>
using JsbsimQuantities = std::array<T, kNumJsbsimQuantities>;

namespace detail {
// FGAuxiliary::VcalibratedFromMach (src/models/FGAuxiliary.cpp) in kt: the pitot's total
// pressure (PitotTotalPressure: isentropic below Mach 1, Rayleigh's normal shock above), its
// impact pressure at JSBSim's standard sea-level pressure 2116.228 psf turned back into a Mach
// number (MachFromImpactPressure: eq. 4.12, and 10 iterations of eq. 4.17 above Mach 1),
// times the standard sea-level speed of sound sqrt(1.4 Reng0 518.67) ft/s.
template <typename T>
T JsbsimCalibratedKts(const T& mach, const T& pressure_psf) {
  using std::pow;
  using std::sqrt;
  constexpr double gamma = 1.4, p0 = 2116.228;
  // Reng0 = Rstar / Mair (FGAtmosphere.h): 8.31432 J/(mol K) over 28.9645 g/mol in ft lbf/(slug R).
  constexpr double reng0 = 8.31432 * 1000.0 / (28.9645 * 1.8 * 0.3048 * 0.3048);
  const double a0_fps = std::sqrt(gamma * reng0 * 518.67);
  const double fps_to_kts = 3600.0 * 0.3048 / 1852.0;
  T pt;
  if (mach < T(1.0)) {
    pt = pressure_psf * pow(T(1.0) + 0.2 * mach * mach, gamma / (gamma - 1));
  } else {
    const double b = gamma / (gamma - 1), c = 2 * b, d = 1 / (gamma - 1);
    const double coeff = std::pow(0.5 * (gamma + 1), b) * std::pow((gamma + 1) / (gamma - 1), d);
    pt = pressure_psf * coeff * pow(mach, c) / pow(c * mach * mach - 1.0, d);
  }
  const T A = (pt - pressure_psf) / p0 + 1.0;
  T m = sqrt(2 / (gamma - 1) * (pow(A, (gamma - 1) / gamma) - 1.0));
  if (m > T(1.0)) {
    const double c = 2 * gamma / (gamma - 1), d = 1 / (gamma - 1);
    const double coeff =
        std::pow(0.5 * (gamma + 1), -0.25 * c) * std::pow(0.5 * (gamma + 1) / gamma, -0.5 * d);
    for (int i = 0; i < 10; ++i) m = coeff * sqrt(A * pow(1.0 - 1.0 / (c * m * m), d));
  }
  return m * (a0_fps * fps_to_kts);
}

// rad / its travel limit on its side (FGFCS' -norm: 1 at the maximum, -1 at the minimum).
template <typename T>
T NormalizedDeflection(const T& rad, const ControlLimit& l) {
  if (rad >= T(0.0)) return l.max > 0 ? rad / l.max : T(0.0);
  return l.min < 0 ? rad / -l.min : T(0.0);
}
}  // namespace detail

// The properties at air data `air`, the ambient air (its altitude, temperature and pressure),
// the attitude and Earth velocity, body rates w_B, controls u, alphadot (rad/s) and the
// propulsion's properties; cl-squared and the load factor 0 (JsbsimLoadsAt sets them).
template <typename T>
JsbsimQuantities<T> JsbsimQuantitiesAt(const JsbsimAerodynamics& a, const AirData<T>& air,
                                       const AmbientAir<T>& ambient,
                                       const EarthKinematics<T>& kinematics, const Vector3<T>& w_B,
                                       const ControlVector<T>& u, const T& alphadot,
                                       const JsbsimPropulsionProperties<T>& propulsion) {
  using std::abs;
  using std::cos;
  using std::sin;
  using std::sqrt;
  using Q = JsbsimQuantity;
  JsbsimQuantities<T> q;
  auto set = [&q](Q k, const T& v) { q[static_cast<int>(k)] = v; };
  const T Vt = air.V / kJsbsimFoot;
  const T rho = air.rho / kJsbsimSlugPerCubicFoot;
  const T ca = cos(air.alpha), sa = sin(air.alpha), cb = cos(air.beta), sb = sin(air.beta);
  const T uf = Vt * ca * cb, vf = Vt * sb, wf = Vt * sa * cb;
  const T qbar = T(0.5) * rho * Vt * Vt;
  set(Q::kQbarPsf, qbar);
  set(Q::kQbarUWPsf, T(0.5) * rho * (uf * uf + wf * wf));
  set(Q::kQbarUVPsf, T(0.5) * rho * (uf * uf + vf * vf));
  set(Q::kQbarArea, qbar * a.Sw_sqft);
  set(Q::kAlphaRad, air.alpha);
  set(Q::kAlphaDeg, air.alpha * kJsbsimRadToDeg);
  set(Q::kAlphaWingRad, air.alpha + a.incidence_rad);  // FGAerodynamics::Run: alphaw
  set(Q::kBetaRad, air.beta);
  set(Q::kBetaDeg, air.beta * kJsbsimRadToDeg);
  set(Q::kMagBetaRad, abs(air.beta));
  set(Q::kMagBetaDeg, abs(air.beta) * kJsbsimRadToDeg);
  set(Q::kAlphadotRadSec, alphadot);
  set(Q::kAlphadotDegSec, alphadot * kJsbsimRadToDeg);
  set(Q::kBetadotRadSec, T(0.0));
  set(Q::kBetadotDegSec, T(0.0));
  set(Q::kBi2vel, a.bw_ft / (T(2) * Vt));
  set(Q::kCi2vel, a.cbarw_ft / (T(2) * Vt));
  const T h_ft = ambient.altitude / kJsbsimFoot;
  set(Q::kHOverBCg, h_ft / a.bw_ft);
  set(Q::kHOverBMac, h_ft / a.bw_ft);
  set(Q::kPAeroRadSec, w_B.x());
  set(Q::kQAeroRadSec, w_B.y());
  set(Q::kRAeroRadSec, w_B.z());
  set(Q::kUAeroFps, uf);
  set(Q::kVAeroFps, vf);
  set(Q::kWAeroFps, wf);
  set(Q::kVtFps, Vt);
  set(Q::kVtKts, air.V / (1852.0 / 3600.0));
  set(Q::kMach, air.mach);
  set(Q::kVeKts, jsbsim::EquivalentAirspeedKts(air.V * air.V, air.rho / kJsbsimSlugPerCubicFoot));
  const T pressure_psf = ambient.pressure / kJsbsimPsf, temperature_r = ambient.temperature * 1.8;
  set(Q::kVcKts, detail::JsbsimCalibratedKts(air.mach, pressure_psf));
  using std::pow;
  const T viscosity = 2.269690e-8 * pow(temperature_r, 1.5) / (198.72 + temperature_r);
  set(Q::kReynolds, Vt * a.cbarw_ft / (viscosity / rho));
  set(Q::kRhoSlugsFt3, rho);
  set(Q::kTemperatureR, ambient.temperature * 1.8);
  set(Q::kPressurePsf, ambient.pressure / kJsbsimPsf);
  set(Q::kAltitudeFt, h_ft);
  set(Q::kPhiRad, kinematics.phi);
  set(Q::kThetaRad, kinematics.theta);
  set(Q::kPsiRad, kinematics.psi);
  set(Q::kPhiDeg, kinematics.phi * kJsbsimRadToDeg);
  set(Q::kThetaDeg, kinematics.theta * kJsbsimRadToDeg);
  set(Q::kPsiDeg, kinematics.psi * kJsbsimRadToDeg);
  const T gamma = FlightPathAngle(kinematics.v_E);
  set(Q::kGammaRad, gamma);
  set(Q::kGammaDeg, gamma * kJsbsimRadToDeg);
  set(Q::kVNorthFps, kinematics.v_E.x() / kJsbsimFoot);
  set(Q::kVEastFps, kinematics.v_E.y() / kJsbsimFoot);
  set(Q::kVDownFps, kinematics.v_E.z() / kJsbsimFoot);
  const T de = u[kElevator], dal = -u[kAileron], dar = u[kAileron], dr = u[kRudder];
  set(Q::kElevatorRad, de);
  set(Q::kElevatorDeg, de * kJsbsimRadToDeg);
  set(Q::kElevatorNorm, detail::NormalizedDeflection(de, a.elevator));
  set(Q::kMagElevatorRad, abs(de));
  set(Q::kLeftAileronRad, dal);
  set(Q::kLeftAileronDeg, dal * kJsbsimRadToDeg);
  set(Q::kLeftAileronNorm, detail::NormalizedDeflection(dal, a.left_aileron));
  set(Q::kMagLeftAileronRad, abs(dal));
  set(Q::kRightAileronRad, dar);
  set(Q::kRightAileronDeg, dar * kJsbsimRadToDeg);
  set(Q::kRightAileronNorm, detail::NormalizedDeflection(dar, a.right_aileron));
  set(Q::kMagRightAileronRad, abs(dar));
  set(Q::kRudderRad, dr);
  set(Q::kRudderDeg, dr * kJsbsimRadToDeg);
  set(Q::kRudderNorm, detail::NormalizedDeflection(dr, a.rudder));
  set(Q::kMagRudderRad, abs(dr));
  set(Q::kThrottleNorm, u[kThrottle]);
  set(Q::kClSquared, T(0.0));
  set(Q::kLoadFactor, T(0.0));
  set(Q::kPropRollMomentLbsft, propulsion.moment_lbsft.x());
  set(Q::kPropPitchMomentLbsft, propulsion.moment_lbsft.y());
  set(Q::kPropYawMomentLbsft, propulsion.moment_lbsft.z());
  for (int i = 0; i < kMaxJsbsimEngines; ++i)
    for (int k = 0; k < kNumJsbsimEngineProperties; ++k)
      set(JsbsimEngineQuantity(i, static_cast<JsbsimEngineProperty>(k)), propulsion.engines[i][k]);
  return q;
}

// Body-axis aerodynamic force (lbf) and moment about the CG (lbf ft).
template <typename T>
struct JsbsimLoads {
  Vector3<T> force, moment;
};

namespace detail {
template <typename T>
T SumOfSlots(const std::vector<int>& slots, const T* s) {
  T sum(0.0);
  for (int i : slots) sum += s[i];
  return sum;
}

// One run of the program at the quantities q; FGAerodynamics::Run from the sums on.
template <typename T>
JsbsimLoads<T> RunJsbsimProgram(const JsbsimAerodynamics& a, const JsbsimQuantities<T>& q,
                                const T& alpha, const T& beta, JsbsimWorkspace<T>& w) {
  using std::cos;
  using std::sin;
  T* s = w.slots.data();
  const std::size_t n = a.initial.size();
  for (std::size_t i = 0; i < n; ++i) s[i] = T(a.initial[i]);
  for (const JsbsimInputBinding& b : a.inputs) s[b.slot] = q[static_cast<int>(b.quantity)];
  daveml::EvaluateProgram(*a.model, s, w.stack.data(), w.fracs.data(), w.cells.data());
  const T ca = cos(alpha), sa = sin(alpha), cb = cos(beta), sb = sin(beta);
  // FGAuxiliary's mTw2b (wind to body, with beta); FGAerodynamics' Ts2b (stability to body) is
  // the same rotation at beta = 0.
  const auto wind_to_body = [&](const Vector3<T>& v, const T& cos_beta, const T& sin_beta) {
    return Vector3<T>(ca * cos_beta * v.x() - ca * sin_beta * v.y() - sa * v.z(),
                      sin_beta * v.x() + cos_beta * v.y(),
                      sa * cos_beta * v.x() - sa * sin_beta * v.y() + ca * v.z());
  };
  const auto to_body = [&](JsbsimAxes axes, Vector3<T> v, bool force) {
    switch (axes) {
      case JsbsimAxes::kBody:
        return v;
      case JsbsimAxes::kBodyAxialNormal:
        return Vector3<T>(-v.x(), v.y(), -v.z());
      case JsbsimAxes::kWind:
        if (force) v = Vector3<T>(-v.x(), v.y(), -v.z());  // drag and lift positive aft, up
        return wind_to_body(v, cb, sb);
      case JsbsimAxes::kStability:
        if (force) v = Vector3<T>(-v.x(), v.y(), -v.z());
        return wind_to_body(v, T(1.0), T(0.0));
    }
    return v;
  };
  Vector3<T> native, at_cg, moment_mrc;
  for (int i = 0; i < 3; ++i) {
    native[i] = SumOfSlots(a.terms[i], s);
    at_cg[i] = SumOfSlots(a.terms_at_cg[i], s);
    moment_mrc[i] = SumOfSlots(a.terms[3 + i], s);
  }
  const Vector3<T> force = to_body(a.force_axes, native, true);
  // vDXYZcg = RPBody - vDeltaRP, vDeltaRP(eX) = AeroRPShift wingchord aft in the structural
  // frame, so forward in body x less (FGAerodynamics::Run).
  Vector3<T> rp_from_cg = a.rp_from_cg_ft.template cast<T>();
  if (a.rp_shift_slot >= 0) rp_from_cg.x() -= s[a.rp_shift_slot] * a.cbarw_ft;
  JsbsimLoads<T> loads;
  // vMoments = vMomentsMRCBodyXYZ + vDXYZcg x vForces; the at-CG forces are added after.
  loads.moment = to_body(a.moment_axes, moment_mrc, false) + rp_from_cg.cross(force);
  loads.force = force + to_body(a.force_axes, at_cg, true);
  return loads;
}
}  // namespace detail

// The aerodynamic loads at q (its cl-squared and load factor ignored): where the program reads
// aero/cl-squared or forces/load-factor, a first run gives the lift they are computed from
// (cl-squared with FGAerodynamics' qbar > 1 psf guard; the load factor FGAuxiliary::GetNlf's
// vFw(eLift) / (Mass slugtolb), the aerodynamic lift over the weight).
template <typename T>
JsbsimLoads<T> JsbsimLoadsAt(const JsbsimAerodynamics& a, JsbsimQuantities<T> q, const T& alpha,
                             const T& beta, JsbsimWorkspace<T>& w) {
  using std::cos;
  using std::sin;
  JsbsimLoads<T> loads = detail::RunJsbsimProgram(a, q, alpha, beta, w);
  if (!a.has_cl_squared && !a.has_load_factor) return loads;
  // The lift is -z of the body force in wind axes: sin(alpha) X - cos(alpha) Z.
  const T lift = sin(alpha) * loads.force.x() - cos(alpha) * loads.force.z();
  const T qbar_area = q[static_cast<int>(JsbsimQuantity::kQbarArea)];
  if (q[static_cast<int>(JsbsimQuantity::kQbarPsf)] > T(1.0)) {
    const T cl = lift / qbar_area;
    q[static_cast<int>(JsbsimQuantity::kClSquared)] = cl * cl;
  }
  q[static_cast<int>(JsbsimQuantity::kLoadFactor)] = lift / a.weight_lbs;
  return detail::RunJsbsimProgram(a, q, alpha, beta, w);
}

// The coefficients as the dynamics take them (aerodynamics.hpp: stability axes of alpha, about
// the CG, on flightsim's S, b, c). CL_alphadot_hat, when `with_alphadot_slope`, is the change
// of CL over a second evaluation at alphadot_hat + 1 (exact: the fleet's alphadot terms are
// linear in it, as the dynamics' alphadot solve requires).
template <typename T>
AeroCoefficients<T> JsbsimAeroCoefficients(const JsbsimAerodynamics& a, const Geometry& geo,
                                           const AirData<T>& air, const AmbientAir<T>& ambient,
                                           const EarthKinematics<T>& kinematics,
                                           const Vector3<T>& w_B, const AeroInputs<T>& in,
                                           bool with_alphadot_slope,
                                           const JsbsimPropulsionProperties<T>& propulsion) {
  JsbsimWorkspace<T> w;
  const T adot_per_hat = T(2) * air.V / geo.c;
  JsbsimQuantities<T> q = JsbsimQuantitiesAt(a, air, ambient, kinematics, w_B, in.controls,
                                             in.alphadot_hat * adot_per_hat, propulsion);
  const auto coefficients = [&](const JsbsimLoads<T>& loads) {
    const T qS = air.qbar * geo.S;
    const Vector3<T> F = loads.force * kJsbsimPoundForce / qS;
    const Vector3<T> M = loads.moment * (kJsbsimPoundForce * kJsbsimFoot) / qS;
    return StabilityFromBodyCoefficients(air.alpha, F.x(), F.y(), F.z(), M.x() / geo.b,
                                         M.y() / geo.c, M.z() / geo.b);
  };
  AeroCoefficients<T> c = coefficients(JsbsimLoadsAt(a, q, air.alpha, air.beta, w));
  if (with_alphadot_slope && a.has_alphadot) {
    const T adot = (in.alphadot_hat + T(1.0)) * adot_per_hat;
    q[static_cast<int>(JsbsimQuantity::kAlphadotRadSec)] = adot;
    q[static_cast<int>(JsbsimQuantity::kAlphadotDegSec)] = adot * kJsbsimRadToDeg;
    c.CL_alphadot_hat = coefficients(JsbsimLoadsAt(a, q, air.alpha, air.beta, w)).CL - c.CL;
  }
  return c;
}

}  // namespace flightsim
