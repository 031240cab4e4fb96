// JSBSim engines at their steady state: thrust of each engine and the force and moment of all of
// them about the CG in body axes, templated on the scalar (double for simulation, ceres::Jet for
// trim). Read from the files by src/jsbsim_propulsion_read.cpp; the definitions reproduced are
// JSBSim's (src/models/propulsion/FGTurbine.cpp, FGPiston.cpp, FGPropeller.cpp, FGThruster.cpp,
// FGForce.cpp), cited below. No allocation: the engine's data are read once, by the loader.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "flightsim/errors.hpp"
#include "flightsim/jsbsim_electric.hpp"
#include "flightsim/jsbsim_supercharger.hpp"
#include "flightsim/jsbsim_turboprop.hpp"
#include "flightsim/root_finding.hpp"
#include "flightsim/tables.hpp"
#include "flightsim/types.hpp"

namespace flightsim::jsbsim {

// A point of JSBSim's structural frame (x aft, y right, z up; m here) as a body-axes vector
// (x forward, y right, z down) from the CG: FGMassBalance::StructuralToBody.
template <typename T>
Vector3<T> StructuralToBody(const Vector3<double>& point_S, const Vector3<T>& cg_S) {
  return Vector3<T>(T(cg_S.x() - point_S.x()), T(point_S.y() - cg_S.y()),
                    T(cg_S.z() - point_S.z()));
}

// The conditions an engine runs in (SI): the air data of the flight condition and the
// aircraft's motion relative to the air, which a propeller feels at its own place.
template <typename T>
struct EngineConditions {
  T mach;
  T density_altitude;     // m: the standard-atmosphere altitude of the air's density (JSBSim's
                          // atmosphere/density-altitude; the altitude itself on a standard day)
  T pressure;             // Pa, static
  T temperature;          // K
  T density;              // kg/m^3
  T speed_of_sound;       // m/s
  Vector3<T> velocity_B;  // m/s: the CG's velocity relative to the air, body axes
  Vector3<T> angular_velocity_B;  // rad/s: body rates
};

// What an engine table's independent variable is: the property a turbine's table reads, or the
// argument FGPropeller and FGPiston pass to their tables.
enum class EngineTableInput {
  kMach,               // velocities/mach
  kDensityAltitudeFt,  // atmosphere/density-altitude, ft as JSBSim's tables hold it
  kAdvanceRatio,       // J = V / (n D)
  kBladePitchDeg,      // a variable-pitch propeller's blade angle
  kHelicalTipMach,     // CT_MACH, CP_MACH
  kFuelAirRatio,       // a piston engine's MIXTURE table
};
inline constexpr int kNumEngineTableInputs = 6;

// A table of an engine or propeller file (JSBSim's <table>), clamped at its ends as FGTable is
// (Extrapolation::kHold on every axis).
struct EngineTable {
  GriddedTable table;
  std::vector<EngineTableInput> inputs;  // one per axis, in the table's axis order
};

// The table at `by_input[static_cast<int>(input)]` for each axis.
template <typename T>
T EngineTableValue(const EngineTable& t, const T* by_input) {
  T x[kMaxTableDimensions];
  for (std::size_t k = 0; k < t.inputs.size(); ++k) x[k] = by_input[static_cast<int>(t.inputs[k])];
  return InterpolateTable(t.table, x);
}

// FGTurbine (src/models/propulsion/FGTurbine.cpp) with the values of its Load.
struct TurbineEngine {
  double mil_thrust = 10000.0 * 4.4482216152605;  // N: <milthrust>, JSBSim's default 10000 lbf
  double max_thrust = 10000.0 * 4.4482216152605;  // N: <maxthrust>
  double bleed = 0.0;                             // <bleed>, BleedDemand
  double idle_n2 = 60.0, max_n2 = 100.0;          // %: <idlen2>, <maxn2>
  // <augmented>1 with <augmethod>1: the AugThrust table at a throttle above 0.99 (FGTurbine::Run).
  // Augmethod 0 (a commanded property) and 2 (a throttle above 1) never augment at flightsim's
  // throttle 0..1.
  bool augments_at_full_throttle = false;
  EngineTable idle_thrust, mil_thrust_table, aug_thrust;  // aug_thrust when augments...
};

// FGPiston (src/models/propulsion/FGPiston.cpp) as its constructor leaves it, in its units
// (inches, horsepower, Pa, rpm): the defaults are JSBSim's (a Lycoming O-360, more or less),
// the airbox and throttle impedances and the ISFC worked out from the file as FGPiston does.
struct PistonEngine {
  double displacement_m3 = 360.0 * 0.0254 * 0.0254 * 0.0254;  // displacement_SI
  double max_hp = 200.0;
  double static_friction_hp = 1.5;
  double cycles = 4.0;
  double idle_rpm = 600.0;
  double isfc = 0.0;  // lbs/hp/hr (<bsfc>, or FGPiston's estimate)
  double volumetric_efficiency = 0.85;
  double compression_ratio = 8.5;
  double z_airbox = 0.0, z_throttle = 0.0;  // FGPiston's Z_airbox, Z_throttle
  double ram_air_factor = 1.0;
  double peak_mean_piston_speed_fps = 100.0;
  double fmep_dynamic = 18400.0;  // Pa/(m/s)
  double fmep_static = 46500.0;   // Pa
  double stroke_in = 4.375;
  EngineTable mixture_efficiency;  // MIXTURE: efficiency of the fuel/air ratio
  Supercharger boost;              // <numboostspeeds> 1..3 (flightsim/jsbsim_supercharger.hpp)
  // The mixture lever 0..1 (fcs/mixture-cmd-norm; FGPiston's thi_sea_level = 1.3 mixture). 1 is
  // full rich, as JSBSim's trims start: too rich above about 9500 ft, where the MIXTURE table's
  // efficiency falls to 0 and the engine stops.
  double mixture = 1.0;
};

// FGPropeller (src/models/propulsion/FGPropeller.cpp), in its units (ft, rpm, degrees of pitch).
struct Propeller {
  double diameter_ft = 0.001;
  double gear_ratio = 1.0;                  // engine rpm / propeller rpm
  double ixx_slugft2 = 1e-6;                // for the gyroscopic moment
  double min_pitch = 0.0, max_pitch = 0.0;  // equal: fixed pitch
  double min_rpm = 0.0, max_rpm = 0.0;      // the governor's range, propeller rpm
  bool constant_speed = false;
  double advance = 1.0;           // the pitch lever 0..1 (fcs/advance-cmd-norm): governed rpm
  double sense = 1.0;             // +1 clockwise seen from behind
  double sense_multiplier = 1.0;  // -1 for version > 1 files (FGPropeller's constructor)
  double p_factor = 0.0;
  double ct_factor = 1.0, cp_factor = 1.0;
  EngineTable c_thrust, c_power;  // of J (fixed pitch) or J and pitch
  bool has_ct_mach = false, has_cp_mach = false;
  EngineTable ct_mach, cp_mach;  // of the helical tip Mach number
};

// Where an engine's thrust acts: its thruster's location and axes
// (FGThruster: <location>, and <orient> roll/pitch/yaw through FGForce's custom transform, or
// <pointing>). JSBSim ignores the engine's own location and orientation; so does flightsim.
struct Thruster {
  Vector3<double> location_S = Vector3<double>::Zero();  // m, structural frame
  // FGForce's mT: the thruster's axes to body axes; its first column is the thrust direction.
  Matrix3<double> transform_B = Matrix3<double>::Identity();
};

enum class EngineKind { kTurbine, kPiston, kElectric, kTurboprop };

struct Engine {
  std::string name;
  EngineKind kind = EngineKind::kTurbine;
  TurbineEngine turbine;      // kTurbine, with a direct thruster or a propeller
  PistonEngine piston;        // kPiston, with a propeller
  ElectricEngine electric;    // kElectric, with a direct thruster (flightsim/jsbsim_electric.hpp)
  TurbopropEngine turboprop;  // kTurboprop, with a propeller (jsbsim_turboprop.hpp)
  // kTurbine driving a propeller: FGTurbine::Calculate hands its thrust (lbf) to the thruster's
  // Calculate, which FGPropeller takes as the shaft power (ft lbf/s).
  bool turbine_drives_propeller = false;
  Propeller propeller;
  Thruster thruster;
};

// Whether the engine turns a propeller (and has its rpm, J, C_T and induced velocity).
inline bool DrivesPropeller(const Engine& e) {
  return e.kind != EngineKind::kTurbine || e.turbine_drives_propeller;
}

struct Propulsion {
  std::vector<Engine> engines;
};

template <typename T>
struct PropulsionLoads {
  Vector3<T> force_B;   // N
  Vector3<T> moment_B;  // N m, about the CG
};

// FGTurbine at its steady state (FGTurbine::Run with the spool settled, which is also
// FGTurbine::Trim): N2 = IdleN2 + throttle (MaxN2 - IdleN2), so N2norm = throttle, and
//   idle = MilThrust IdleThrust(M, h), mil = (MilThrust - idle) MilThrust(M, h),
//   thrust = (idle + mil N2norm^2) (1 - bleed),
// or MaxThrust AugThrust(M, h) when augmenting (throttle > 0.99 and N2 > 97, augmethod 1; no
// bleed). The switch to augmentation is a step in throttle: its derivative there is one-sided.
template <typename T>
T TurbineThrust(const TurbineEngine& e, const EngineConditions<T>& c, const T& throttle) {
  T x[kNumEngineTableInputs]{};
  x[static_cast<int>(EngineTableInput::kMach)] = c.mach;
  x[static_cast<int>(EngineTableInput::kDensityAltitudeFt)] = c.density_altitude / 0.3048;
  if (e.augments_at_full_throttle) {
    const T n2 = e.idle_n2 + throttle * (e.max_n2 - e.idle_n2);
    if (throttle > 0.99 && n2 > 97.0) return e.max_thrust * EngineTableValue(e.aug_thrust, x);
  }
  const T idle = e.mil_thrust * EngineTableValue(e.idle_thrust, x);
  const T mil = (e.mil_thrust - idle) * EngineTableValue(e.mil_thrust_table, x);
  return (idle + mil * throttle * throttle) * (1.0 - e.bleed);
}

namespace propulsion_detail {

constexpr double kFoot = 0.3048;                                               // m
constexpr double kPoundForce = 4.4482216152605;                                // N
constexpr double kSlugPerFt3 = kPoundForce / kFoot / (kFoot * kFoot * kFoot);  // kg/m^3
constexpr double kPsf = kPoundForce / (kFoot * kFoot);                         // Pa
constexpr double kHpFtLbfPerSec = 550.0;  // FGJSBBase::hptoftlbssec
constexpr double kPi = 3.14159265358979323846;

template <typename T>
double Value(const T& x) {
  return table_detail::PartValue(x);
}

// The air as FGPiston and FGPropeller see it (FGFDMExec hands them psf, slug/ft^3, ft/s, R).
template <typename T>
struct EngineAir {
  T p_amb_pa;  // FGPiston: in.Pressure * psftopa, JSBSim's psftopa = 47.88
  T p_ram_pa;  // (p_total - p_amb) ram_air_factor + p_amb, p_total isentropic (M < 1)
  T t_amb_k;
  T rho_slugft3;
  T sound_fps;
  T vel_fps;             // the air's speed along the propeller axis at the propeller
  Vector3<T> local_fps;  // the local air velocity in the thruster's axes (mT^T), ft/s
  T pressure_psf;        // atmosphere/P-psf, and velocities/ve-kts: a turboprop's EnginePowerVC
  T ve_kts;
  T turbine_power;  // a turbine's thrust in lbf, its propeller's power in ft lbf/s (FGTurbine)
};

// FGPiston::Calculate at engine speed `rpm`, the mixture setting, magnetos both (doMAP, doAirFlow,
// doFuelFlow, doEnginePower, and doBoostControl for a supercharged one): the shaft power in ft
// lbf/s, and whether FGPiston keeps running (indicated power >= 0.125 hp).
template <typename T>
T PistonPower(const PistonEngine& e, const T& rpm, const T& throttle, const EngineAir<T>& a,
              bool* running) {
  const T mean_piston_speed = rpm * e.stroke_in / 360.0;
  // FGPiston's throttle impedance (1 - throttle)^2 Z_throttle is its own on [0, 1], and is held
  // at 0 (wide open) past 1: the square would mirror it there, and a trim solve that tries a
  // throttle past its limit would find a twin of every trim at 2 - throttle (the c172x's at
  // 0.738 and 1.262).
  const T open = throttle < 1.0 ? 1.0 - throttle : T(0.0);
  const T zt = open * open * e.z_throttle;
  const T ze = e.peak_mean_piston_speed_fps / mean_piston_speed;  // rpm > 0 here
  const T tmap = a.p_ram_pa * (ze / (ze + e.z_airbox + zt));      // TMAP settled
  const T pmep = (tmap - a.p_amb_pa) * e.volumetric_efficiency;   // of TMAP, boosted or not
  const T map = BoostedManifoldPressure(e.boost, tmap, rpm, throttle, Value(a.p_amb_pa));
  constexpr double gamma = 1.3;
  T mratio = map < 1.0 ? T(e.compression_ratio) : a.p_amb_pa / map;
  if (mratio > e.compression_ratio) mratio = T(e.compression_ratio);
  const T ve = (gamma - 1.0) / gamma +
               (e.compression_ratio - mratio) / (gamma * (e.compression_ratio - 1.0));
  const T v_dot_air = e.displacement_m3 * (rpm / 60.0) / 2.0 * e.volumetric_efficiency * ve;
  const T m_dot_air = v_dot_air * map / (287.3 * a.t_amb_k);            // R_air = 287.3
  const T equivalence_ratio = 1.3 * e.mixture * 101325.0 / a.p_amb_pa;  // thi_sea_level
  const T m_dot_fuel = m_dot_air * equivalence_ratio / 14.7;
  const T fuel_flow_pph = m_dot_fuel * 2.2046 * 3600.0;
  T x[kNumEngineTableInputs]{};
  x[static_cast<int>(EngineTableInput::kFuelAirRatio)] = equivalence_ratio / 14.7;
  const T me = EngineTableValue(e.mixture_efficiency, x);
  const T fmep = -e.fmep_dynamic * mean_piston_speed * kFoot - e.fmep_static;
  const T indicated_hp = fuel_flow_pph / e.isfc * me - e.static_friction_hp;
  const T pumping_hp = (pmep + fmep) * e.displacement_m3 * rpm / (e.cycles * 22371.0);
  *running = Value(indicated_hp) >= 0.125 && Value(rpm) >= 0.8 * e.idle_rpm;
  const T boost_loss_hp = BoostLossHp(e.boost, tmap, map, v_dot_air);
  return (indicated_hp + pumping_hp - boost_loss_hp) * kHpFtLbfPerSec;
}

// FGPropeller's power required (GetPowerRequired) and thrust coefficient at propeller speed
// `rps` and blade pitch `pitch`.
template <typename T>
struct PropellerPoint {
  T j, cp, ct, power_required;
};

template <typename T>
PropellerPoint<T> PropellerAt(const Propeller& p, const T& rps, const T& pitch,
                              const EngineAir<T>& a) {
  using std::sqrt;
  PropellerPoint<T> out;
  const double d = p.diameter_ft;
  out.j = rps > 0.01 ? a.vel_fps / (d * rps) : a.vel_fps / d;
  const T vtip = rps * d * kPi;
  const T tip_mach = sqrt(vtip * vtip + a.vel_fps * a.vel_fps) / a.sound_fps;
  T x[kNumEngineTableInputs]{};
  x[static_cast<int>(EngineTableInput::kAdvanceRatio)] = out.j;
  x[static_cast<int>(EngineTableInput::kBladePitchDeg)] = pitch;
  x[static_cast<int>(EngineTableInput::kHelicalTipMach)] = tip_mach;
  out.cp = EngineTableValue(p.c_power, x) * p.cp_factor;
  if (p.has_cp_mach) out.cp = out.cp * EngineTableValue(p.cp_mach, x);
  out.ct = EngineTableValue(p.c_thrust, x) * p.ct_factor;
  if (p.has_ct_mach) out.ct = out.ct * EngineTableValue(p.ct_mach, x);
  const T local_rps = rps < 0.01 ? T(0.01) : rps;
  out.power_required =
      out.cp * local_rps * local_rps * local_rps * (d * d * d * d * d) * a.rho_slugft3;
  return out;
}

// The power (ft lbf/s) a propeller's engine hands it at propeller speed rps (FGPiston,
// FGTurboProp and FGTurbine::Calculate's Thruster->Calculate argument).
template <typename T>
T ShaftPower(const Engine& e, const T& rps, const T& throttle, const EngineAir<T>& a,
             bool* running) {
  const T engine_rpm = rps * (60.0 * e.propeller.gear_ratio);
  if (e.kind == EngineKind::kPiston) return PistonPower(e.piston, engine_rpm, throttle, a, running);
  *running = true;
  if (e.kind == EngineKind::kTurbine) return a.turbine_power;
  return TurbopropPowerHp(e.turboprop, engine_rpm, throttle, a.pressure_psf, a.ve_kts) *
         kHpFtLbfPerSec;
}

// Engine power minus the propeller's power required at propeller speed rps and pitch.
template <typename T>
T PowerExcess(const Engine& e, const T& rps, const T& pitch, const T& throttle,
              const EngineAir<T>& a, bool* running) {
  return ShaftPower(e, rps, throttle, a, running) -
         PropellerAt(e.propeller, rps, pitch, a).power_required;
}

// The root of g on [lo, hi] (g(lo) > 0 > g(hi)), in double, to 1e-13 of it.
template <typename G>
double RootBetween(const G& g, double lo, double hi) {
  return BrentRoot(g, lo, hi, g(lo), g(hi), 1e-13, 0.0);
}

template <typename T>
EngineAir<double> ValueOf(const EngineAir<T>& a) {
  return {Value(a.p_amb_pa),
          Value(a.p_ram_pa),
          Value(a.t_amb_k),
          Value(a.rho_slugft3),
          Value(a.sound_fps),
          Value(a.vel_fps),
          Vector3<double>(Value(a.local_fps.x()), Value(a.local_fps.y()), Value(a.local_fps.z())),
          Value(a.pressure_psf),
          Value(a.ve_kts),
          Value(a.turbine_power)};
}

}  // namespace propulsion_detail

// One engine at its steady state: the thrust along its thruster and the force and moment about
// the CG in body axes, with what some aerodynamics read of it.
template <typename T>
struct EngineOutput {
  T thrust;              // N, along the thruster axis (JSBSim's thrust-lbs, in N)
  Vector3<T> force_B;    // N
  Vector3<T> moment_B;   // N m about the CG: r x F, the propeller's torque, gyroscopic
  T rpm;                 // propeller rpm (0 for a turbine)
  T advance_ratio;       // propulsion/engine[i]/advance-ratio
  T thrust_coefficient;  // propulsion/engine[i]/thrust-coefficient
  T induced_velocity;    // m/s, propulsion/engine[i]/prop-induced-velocity_fps in SI
  T n2;                  // %, propulsion/engine[i]/n2 of a turbine (0 for a piston engine)
};

// One engine at throttle 0..1 (`cg_S`, structural frame, m). A turbine drives a direct thruster
// (FGThruster::Calculate, reverser angle 0). A piston engine drives its propeller at the speed
// where the engine's power equals the power the propeller absorbs (FGPropeller::Calculate's
// ExcessTorque = 0): a fixed-pitch propeller at the rpm of that balance, a constant-speed one at
// the governed rpm MinRPM + advance (MaxRPM - MinRPM) with the pitch of the balance (the
// governor's Pitch -= dRPM dt settled), or at a pitch limit and the rpm of the balance there
// (of several balances, the one JSBSim's rpm reaches from its start at twice the idle rpm).
// The balance is found by Brent's method on the values and one Newton step in T, so a Jet carries
// the implicit derivatives. NoSolutionError when the engine cannot keep 80 % of its idle rpm
// (FGPiston stops there).
template <typename T>
EngineOutput<T> EngineAt(const Engine& e, const EngineConditions<T>& c, const T& throttle,
                         const Vector3<double>& cg_S) {
  using namespace propulsion_detail;
  using std::atan2;
  using std::sqrt;
  const Vector3<T> r_B = StructuralToBody(e.thruster.location_S, cg_S).template cast<T>();  // m
  const Vector3<T> dir = e.thruster.transform_B.col(0).template cast<T>();
  EngineOutput<T> out{T(0), Vector3<T>::Zero(), Vector3<T>::Zero(), T(0), T(0), T(0), T(0), T(0)};
  if (e.kind == EngineKind::kTurbine)  // the spool settled, with a jet or a propeller
    out.n2 = e.turbine.idle_n2 + throttle * (e.turbine.max_n2 - e.turbine.idle_n2);
  if (e.kind == EngineKind::kTurbine && !e.turbine_drives_propeller) {
    out.thrust = TurbineThrust(e.turbine, c, throttle);
    out.force_B = dir * out.thrust;
    out.moment_B = r_B.cross(out.force_B);
    return out;
  }
  if (e.kind == EngineKind::kElectric) {
    // FGThruster::Calculate(power): a direct thruster's thrust (lbf) is the number handed to it,
    // the engine's power in ft lbf/s (reverser angle 0).
    out.thrust = ElectricPowerFtLbfPerSec(e.electric, throttle) * kPoundForce;
    out.force_B = dir * out.thrust;
    out.moment_B = r_B.cross(out.force_B);
    return out;
  }
  // The propeller's local air velocity (FGPropeller::Calculate: Stevens & Lewis eq. 8.2-1) in
  // the thruster's axes; only its first row (along dir) enters the coefficients.
  const Vector3<T> local_B = c.velocity_B + c.angular_velocity_B.cross(r_B);
  EngineAir<T> a;
  a.p_amb_pa = c.pressure / kPsf * 47.88;
  if (e.kind == EngineKind::kPiston && Value(c.mach) >= 1.0)
    throw NoSolutionError("piston engine '" + e.name + "': Mach " + FormatNumber(Value(c.mach)) +
                          " >= 1, beyond a piston engine's inlet model");
  using std::pow;
  const T p_total = a.p_amb_pa * pow(1.0 + 0.2 * c.mach * c.mach, 3.5);
  a.p_ram_pa = (p_total - a.p_amb_pa) * e.piston.ram_air_factor + a.p_amb_pa;
  a.t_amb_k = c.temperature;
  a.rho_slugft3 = c.density / kSlugPerFt3;
  a.sound_fps = c.speed_of_sound / kFoot;
  a.vel_fps = dir.dot(local_B) / kFoot;
  a.local_fps = e.thruster.transform_B.transpose().template cast<T>() * local_B / kFoot;
  a.pressure_psf = c.pressure / kPsf;
  a.ve_kts = EquivalentAirspeedKts(c.velocity_B.squaredNorm(), a.rho_slugft3);
  a.turbine_power =
      e.kind == EngineKind::kTurbine ? TurbineThrust(e.turbine, c, throttle) / kPoundForce : T(0);
  const EngineAir<double> av = ValueOf(a);
  const double thr = Value(throttle);
  const Propeller& p = e.propeller;
  bool running = true;
  const auto excess_at_rpm = [&](double pitch) {
    return [&e, &av, thr, pitch, &running](double rps) {
      return PowerExcess(e, rps, pitch, thr, av, &running);
    };
  };
  // The rps of the power balance at a fixed pitch: the one JSBSim's rpm settles at from its
  // start at twice the idle rpm (FGPiston::InitRunning), found by stepping from there (upwards
  // while the engine has power to spare, downwards while it has not) and finding the root in the
  // step.
  // A turbine's or turboprop's propeller starts at rest (FGPropeller's RPM 0; its J switches at
  // 0.01 rps) and never stops.
  const auto balance_rps = [&](double pitch) {
    const double to_rps = 1.0 / (60.0 * p.gear_ratio);
    const bool piston = e.kind == EngineKind::kPiston;
    const double stop = piston ? 0.8 * e.piston.idle_rpm * to_rps : 0.0;
    const double start = piston ? 2.0 * e.piston.idle_rpm * to_rps : 0.01;
    const auto g = excess_at_rpm(pitch);
    double lo = start, hi = start;
    if (!piston && !(g(start) > 0.0))
      throw NoSolutionError("engine '" + e.name + "' at throttle " + FormatNumber(thr) +
                            ": its power does not turn the propeller from rest");
    if (g(start) > 0.0) {
      for (int i = 0; i < 100 && g(hi) > 0.0; ++i) lo = hi, hi *= 1.1;
    } else {
      for (int i = 1; i <= 64 && !(g(lo) > 0.0); ++i) hi = lo, lo = start - (start - stop) * i / 64;
      if (!(g(lo) > 0.0))
        throw NoSolutionError("piston engine '" + e.name + "' at throttle " + FormatNumber(thr) +
                              ": its power does not turn the propeller above 80 % of idle rpm (" +
                              FormatNumber(0.8 * e.piston.idle_rpm) +
                              "): the engine stops (fuel/air ratio " +
                              FormatNumber(1.3 * e.piston.mixture * 101325.0 / av.p_amb_pa / 14.7) +
                              " at mixture " + FormatNumber(e.piston.mixture) + ")");
    }
    return RootBetween(g, lo, hi);
  };
  double rps0 = 0.0, pitch0 = p.min_pitch;
  bool solve_pitch = false;
  if (p.min_pitch != p.max_pitch && p.constant_speed) {
    const double governed = (p.min_rpm + (p.max_rpm - p.min_rpm) * p.advance) / 60.0;
    const auto g = [&](double pitch) { return excess_at_rpm(pitch)(governed); };
    if (g(p.min_pitch) <= 0.0) {
      pitch0 = p.min_pitch;  // too little power even at fine pitch: the governor at its stop
      rps0 = balance_rps(pitch0);
    } else if (g(p.max_pitch) >= 0.0) {
      pitch0 = p.max_pitch;  // overspeed at coarse pitch
      rps0 = balance_rps(pitch0);
    } else {
      pitch0 = RootBetween(g, p.min_pitch, p.max_pitch);
      rps0 = governed;
      solve_pitch = true;
    }
  } else {
    rps0 = balance_rps(pitch0);
  }
  // One Newton step in T at the double root (the residual is zero in value, its derivative
  // carries d(rps)/d(inputs) or d(pitch)/d(inputs)); the slope by a central difference.
  T rps = T(rps0), pitch = T(pitch0);
  {
    const T residual = PowerExcess(e, T(rps0), T(pitch0), throttle, a, &running);
    if (solve_pitch) {
      const double h = 1e-6 * std::max(1.0, std::abs(pitch0));
      const double slope =
          (excess_at_rpm(pitch0 + h)(rps0) - excess_at_rpm(pitch0 - h)(rps0)) / (2.0 * h);
      pitch = T(pitch0) - residual / slope;
    } else {
      const double h = 1e-6 * rps0;
      const auto g = excess_at_rpm(pitch0);
      rps = T(rps0) - residual / ((g(rps0 + h) - g(rps0 - h)) / (2.0 * h));
    }
  }
  PowerExcess(e, T(rps0), T(pitch0), throttle, a, &running);
  if (!running)
    throw NoSolutionError("piston engine '" + e.name + "' at throttle " + FormatNumber(thr) +
                          ": not running at the power balance (" +
                          FormatNumber(rps0 * 60.0 * p.gear_ratio) + " rpm)");
  const PropellerPoint<T> pp = PropellerAt(p, rps, pitch, a);
  const double d = p.diameter_ft;
  const T thrust_lbf = pp.ct * rps * rps * (d * d * d * d) * a.rho_slugft3;
  // Induced velocity (McCormick eq. 6.15, FGPropeller::Calculate), ft/s.
  const double area = 0.25 * d * d * kPi;
  using std::abs;
  const T vel2sum = a.vel_fps * abs(a.vel_fps) + 2.0 * thrust_lbf / (a.rho_slugft3 * area);
  const T vinduced =
      vel2sum > 0.0 ? 0.5 * (-a.vel_fps + sqrt(vel2sum)) : 0.5 * (-a.vel_fps - sqrt(-vel2sum));
  out.thrust = thrust_lbf * kPoundForce;
  out.force_B = dir * out.thrust;
  out.rpm = rps * 60.0;
  out.advance_ratio = pp.j;
  out.thrust_coefficient = pp.ct;
  out.induced_velocity = vinduced * kFoot;
  // P-factor: the thrust acts off the shaft by Sense P_Factor angle / tangential (inches, in
  // the structural frame: y += factor w_local, z += factor v_local), FGPropeller::Calculate.
  Vector3<T> acting_B = r_B;
  if (p.p_factor > 0.0001) {
    const T v_local = a.local_fps.y(), w_local = a.local_fps.z();
    const T tangential = sqrt(v_local * v_local + w_local * w_local);
    if (tangential > 0.0001) {
      const T angle = atan2(tangential, a.vel_fps + vinduced);
      const T factor = p.sense * p.p_factor * angle / tangential;  // in per ft/s
      // structural y (right) = body y; structural z (up) = -body z
      acting_B.y() += factor * w_local * 0.0254;
      acting_B.z() -= factor * v_local * 0.0254;
    }
  }
  // The engine's torque on the airframe, -Sense P / omega along the shaft, and the
  // gyroscopic moment of the propeller's angular momentum (vMn = PQRi x (mT vH) + mT vTorque).
  const T omega = rps * (2.0 * kPi);
  bool ignored = true;
  const T power = ShaftPower(e, rps, throttle, a, &ignored);
  const T torque_ftlbf = -p.sense * power / (omega > 0.01 ? omega : T(0.01));
  if (e.kind == EngineKind::kTurboprop)
    TurbopropWithinIelu(e.turboprop, e.name, Value(torque_ftlbf), thr);
  const Vector3<T> h_B = dir * (p.ixx_slugft2 * omega * p.sense * p.sense_multiplier);
  const double ft_lbf = kFoot * kPoundForce;  // N m
  out.moment_B = acting_B.cross(out.force_B) + dir * (torque_ftlbf * ft_lbf) +
                 c.angular_velocity_B.cross(h_B) * ft_lbf;
  return out;
}

// Every engine at the same throttle (0..1): the sum of the thrusters' forces and their moments
// about the CG (`cg_S`, structural frame, m), body axes: FGForce::GetBodyForces, M = r x F.
// The first n_each engines' outputs are also written to each[0 .. n_each - 1].
template <typename T>
PropulsionLoads<T> ComputePropulsionLoads(const Propulsion& p, const EngineConditions<T>& c,
                                          const T& throttle, const Vector3<double>& cg_S,
                                          EngineOutput<T>* each = nullptr, std::size_t n_each = 0) {
  PropulsionLoads<T> loads{Vector3<T>::Zero(), Vector3<T>::Zero()};
  for (std::size_t i = 0; i < p.engines.size(); ++i) {
    const EngineOutput<T> o = EngineAt(p.engines[i], c, throttle, cg_S);
    loads.force_B += o.force_B;
    loads.moment_B += o.moment_B;
    if (i < n_each) each[i] = o;
  }
  return loads;
}

}  // namespace flightsim::jsbsim
