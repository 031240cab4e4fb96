// A JSBSim piston engine's turbo/supercharger (FGPiston with <numboostspeeds> 1..3) at its steady
// state, templated on the scalar: the boost speed in use, the boosted manifold pressure and the
// power the supercharger takes (JSBSim's src/models/propulsion/FGPiston.cpp: the constructor,
// doBoostControl, doMAP). Read by ReadPiston (src/jsbsim_propulsion_read.cpp); used by
// PistonPower (flightsim/jsbsim_propulsion.hpp).
#pragma once

#include <cmath>

#include "flightsim/tables.hpp"

namespace flightsim::jsbsim {

inline constexpr int kMaxBoostSpeeds = 3;  // FGPiston's FG_MAX_BOOST_SPEEDS

// FGPiston's supercharger as its constructor leaves it (pressures in Pa, speeds in engine rpm).
// The defaults are FGPiston's: a speed the constructor's checks drop keeps them.
struct Supercharger {
  int speeds = 0;            // BoostSpeeds after the constructor's checks; 0: not boosted
  bool manual = false;       // <boostmanual>1: the speed is the property boost-speed (0 here)
  bool clipped = true;       // not <boostoverride>1: MAP clipped to the boost control's setting
  bool takeoff = false;      // bTakeoffBoost: <takeoffboost> above <ratedboost1>
  double loss_factor = 0.0;  // <boost-loss-factor>: 0 for a supercharger that takes no power
  double rated_rpm[kMaxBoostSpeeds] = {2500.0, 2500.0, 2500.0};          // RatedRPM
  double boost_mul[kMaxBoostSpeeds] = {1.0, 1.0, 1.0};                   // BoostMul
  double rated_map[kMaxBoostSpeeds] = {100000.0, 100000.0, 100000.0};    // RatedMAP, Pa
  double takeoff_map[kMaxBoostSpeeds] = {100000.0, 100000.0, 100000.0};  // TakeoffMAP, Pa
  double switch_pressure[kMaxBoostSpeeds - 1] = {0.0, 0.0};              // BoostSwitchPressure, Pa
  double switch_hysteresis = 1000.0;  // BoostSwitchHysteresis, Pa
};

// FGPiston::GetStdPressure100K: its polynomial fit of the standard pressure (psf) at an altitude
// (ft, held at 100,000 ft).
inline double StdPressure100K(double altitude_ft) {
  const double h = altitude_ft > 100000.0 ? 100000.0 : altitude_ft;
  const double coef[5] = {2116.217, -7.648932746E-2, 1.0925498604E-6, -7.1135726027E-12,
                          1.7470331356E-17};
  double power = 1.0, press = 0.0;
  for (const double c : coef) press += c * power, power *= h;
  return press;
}

// FGPiston::doBoostControl at steady state: the boost speed (0-based) in use at ambient pressure
// p_amb. Automatic: each step shifts one speed up where p_amb is below the speed's switch pressure
// less the hysteresis, one down where it is above the lower speed's plus the hysteresis; from the
// constructor's speed 0 the steps settle at the number of switch pressures p_amb is below by more
// than the hysteresis (inside a hysteresis band JSBSim's speed depends on its history; flightsim
// takes the one reached from speed 0). Manual: the property propulsion/engine[i]/boost-speed,
// 0 unless something writes it (flightsim does not read an FCS's writes to it). A step function
// of p_amb: its derivative is 0.
inline int BoostSpeedAt(const Supercharger& s, double p_amb_pa) {
  if (s.manual) return 0;
  int speed = 0;
  while (speed < s.speeds - 1 && p_amb_pa < s.switch_pressure[speed] - s.switch_hysteresis) ++speed;
  return speed;
}

// FGPiston::doMAP's boost: the manifold pressure MAP from the throttled one TMAP at engine speed
// rpm, MAP = TMAP ((BoostMul - 1) / RatedRPM rpm + 1), clipped (unless boostoverride) to RatedMAP,
// or TakeoffMAP at a throttle above 0.98 where a takeoff boost is set.
template <typename T>
T BoostedManifoldPressure(const Supercharger& s, const T& tmap, const T& rpm, const T& throttle,
                          double p_amb_pa) {
  if (s.speeds == 0) return tmap;
  const int k = BoostSpeedAt(s, p_amb_pa);
  const T map = tmap * ((s.boost_mul[k] - 1.0) / s.rated_rpm[k] * rpm + 1.0);
  if (!s.clipped) return map;
  const double limit =
      s.takeoff && table_detail::PartValue(throttle) > 0.98 ? s.takeoff_map[k] : s.rated_map[k];
  return map > limit ? T(limit) : map;
}

// FGPiston::doMAP's BoostLossHP, hp: the work of compressing the air flow v_dot_air (m^3/s, the
// settled doAirFlow's) from TMAP to MAP in one stage, gamma 1.414, times boost-loss-factor.
template <typename T>
T BoostLossHp(const Supercharger& s, const T& tmap, const T& map, const T& v_dot_air) {
  if (!(s.loss_factor > 0.0)) return T(0.0);
  using std::pow;
  constexpr double gamma = 1.414, n_stage = 1.0;
  return n_stage * tmap * v_dot_air * gamma / (gamma - 1.0) *
         (pow(map / tmap, (gamma - 1.0) / (n_stage * gamma)) - 1.0) * s.loss_factor / 745.7;
}

}  // namespace flightsim::jsbsim
