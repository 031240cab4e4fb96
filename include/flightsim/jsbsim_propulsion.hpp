// JSBSim engines at their steady state: thrust of each engine and the force and moment of all of
// them about the CG in body axes, templated on the scalar (double for simulation, ceres::Jet for
// trim). Read from the files by src/jsbsim_propulsion_read.cpp; the definitions reproduced are
// JSBSim's (src/models/propulsion/FGTurbine.cpp, FGThruster.cpp, FGForce.cpp), cited below.
#pragma once

#include <string>
#include <vector>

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

// The air data an engine's thrust depends on.
template <typename T>
struct EngineAirData {
  T mach;
  T density_altitude;  // m: the standard-atmosphere altitude of the air's density (JSBSim's
                       // atmosphere/density-altitude; the altitude itself on a standard day)
};

// What an engine table's independent variable is (the property JSBSim's table reads).
enum class EngineTableInput {
  kMach,               // velocities/mach
  kDensityAltitudeFt,  // atmosphere/density-altitude, ft as JSBSim's tables hold it
};

// A table of an engine's file (JSBSim's <function name="..."><table>), clamped at its ends as
// FGTable is (Extrapolation::kHold on every axis).
struct EngineTable {
  GriddedTable table;
  std::vector<EngineTableInput> inputs;  // one per axis, in the table's axis order
};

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

// Where an engine's thrust acts: its thruster's location and the direction of its x axis
// (FGThruster: <location>, and <orient> roll/pitch/yaw through FGForce's custom transform, or
// <pointing>). JSBSim ignores the engine's own location and orientation; so does flightsim.
struct Thruster {
  Vector3<double> location_S = Vector3<double>::Zero();  // m, structural frame
  Vector3<double> direction_B = Vector3<double>::UnitX();
};

struct Engine {
  std::string name;
  TurbineEngine turbine;  // the only engine kind the reader builds so far
  Thruster thruster;
};

struct Propulsion {
  std::vector<Engine> engines;
};

template <typename T>
struct PropulsionLoads {
  Vector3<T> force_B;   // N
  Vector3<T> moment_B;  // N m, about the CG
};

template <typename T>
T EngineTableValue(const EngineTable& t, const EngineAirData<T>& air) {
  T x[kMaxTableDimensions];
  for (std::size_t k = 0; k < t.inputs.size(); ++k)
    x[k] = t.inputs[k] == EngineTableInput::kMach ? air.mach : air.density_altitude / 0.3048;
  return InterpolateTable(t.table, x);
}

// FGTurbine at its steady state (FGTurbine::Run with the spool settled, which is also
// FGTurbine::Trim): N2 = IdleN2 + throttle (MaxN2 - IdleN2), so N2norm = throttle, and
//   idle = MilThrust IdleThrust(M, h), mil = (MilThrust - idle) MilThrust(M, h),
//   thrust = (idle + mil N2norm^2) (1 - bleed),
// or MaxThrust AugThrust(M, h) when augmenting (throttle > 0.99 and N2 > 97, augmethod 1; no
// bleed). The switch to augmentation is a step in throttle: its derivative there is one-sided.
template <typename T>
T TurbineThrust(const TurbineEngine& e, const EngineAirData<T>& air, const T& throttle) {
  if (e.augments_at_full_throttle) {
    const T n2 = e.idle_n2 + throttle * (e.max_n2 - e.idle_n2);
    if (throttle > 0.99 && n2 > 97.0) return e.max_thrust * EngineTableValue(e.aug_thrust, air);
  }
  const T idle = e.mil_thrust * EngineTableValue(e.idle_thrust, air);
  const T mil = (e.mil_thrust - idle) * EngineTableValue(e.mil_thrust_table, air);
  return (idle + mil * throttle * throttle) * (1.0 - e.bleed);
}

// One engine's thrust (N) along its thruster's axis; a direct thruster passes the engine's
// thrust on (FGThruster::Calculate, reverser angle 0).
template <typename T>
T EngineThrust(const Engine& e, const EngineAirData<T>& air, const T& throttle) {
  return TurbineThrust(e.turbine, air, throttle);
}

// Every engine at the same throttle (0..1): the sum of the thrusters' forces and their moments
// about the CG (`cg_S`, structural frame, m), body axes: FGForce::GetBodyForces, M = r x F.
template <typename T>
PropulsionLoads<T> ComputePropulsionLoads(const Propulsion& p, const EngineAirData<T>& air,
                                          const T& throttle, const Vector3<T>& cg_S) {
  PropulsionLoads<T> loads{Vector3<T>::Zero(), Vector3<T>::Zero()};
  for (const Engine& e : p.engines) {
    const Vector3<T> f = e.thruster.direction_B.template cast<T>() * EngineThrust(e, air, throttle);
    loads.force_B += f;
    loads.moment_B += StructuralToBody(e.thruster.location_S, cg_S).cross(f);
  }
  return loads;
}

}  // namespace flightsim::jsbsim
