// Air data from the air-relative body velocity: V, alpha, beta, dynamic pressure, Mach.
#pragma once

#include <cmath>

#include "flightsim/atmosphere.hpp"
#include "flightsim/environment.hpp"
#include "flightsim/types.hpp"

namespace flightsim {

template <typename T>
struct AirData {
  T V;      // airspeed |(u, v, w)|, m/s
  T alpha;  // atan2(w, u), rad
  T beta;   // asin(v / V), rad
  T rho;    // kg/m^3
  T qbar;   // rho V^2 / 2, Pa
  T mach;
};

// The air at the aircraft as the models read it: the altitude and the density altitude their
// tables read, and the atmosphere's state there. The dynamics fly the ISA (IsaAmbientAir); a
// comparison with another implementation gives that implementation's own air (LoadsAt).
template <typename T>
struct AmbientAir {
  T altitude;          // m: what the models read as the altitude (JSBSim's position/h-sl-ft)
  T density_altitude;  // m: the standard-atmosphere altitude of the density (engine tables)
  T temperature;       // K
  T pressure;          // Pa, static
  T density;           // kg/m^3
  T speed_of_sound;    // m/s
};

// The ISA at geopotential `altitude`, its density times env.density_factor (temperature and
// pressure the ISA's); the density altitude is the altitude (a standard day).
template <typename T>
AmbientAir<T> IsaAmbientAir(const T& altitude, const Environment& env) {
  const AtmosphereState<T> atm = Isa(altitude);
  return {
      altitude,          altitude, atm.temperature, atm.pressure, atm.density * env.density_factor,
      atm.speed_of_sound};
}

// Interface "Aerodynamic axes and the precise model": alpha = atan2(w, u), beta = asin(v/V).
template <typename T>
AirData<T> ComputeAirData(const Vector3<T>& v_B, const AmbientAir<T>& ambient) {
  using std::asin;
  using std::atan2;
  AirData<T> a;
  a.V = v_B.norm();
  a.alpha = atan2(v_B.z(), v_B.x());
  a.beta = asin(v_B.y() / a.V);
  a.rho = ambient.density;
  a.qbar = T(0.5) * a.rho * a.V * a.V;
  a.mach = a.V / ambient.speed_of_sound;
  return a;
}

// The same in the ISA at `altitude` (IsaAmbientAir).
template <typename T>
AirData<T> ComputeAirData(const Vector3<T>& v_B, const T& altitude, const Environment& env) {
  return ComputeAirData(v_B, IsaAmbientAir(altitude, env));
}

}  // namespace flightsim
