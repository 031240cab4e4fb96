// A level straight-flight trim request at a calibrated airspeed, as JSBSim's fleet is flown
// (docs/jsbsim-fleet.md: 5,000 ft, 50-350 KCAS): the true airspeed from the ISA at the altitude.
#pragma once

#include "flightsim/aircraft.hpp"
#include "flightsim/airspeed.hpp"
#include "flightsim/atmosphere.hpp"
#include "flightsim/trim.hpp"

namespace flightsim::testing {

inline TrimRequest LevelAtKcas(double altitude, double kcas) {
  Condition c;
  c.altitude = altitude;
  c.speed = TrueAirspeedFromCalibrated(kcas * 1852.0 / 3600.0, Isa(altitude));
  TrimRequest r;
  r.condition = c;
  return r;
}

}  // namespace flightsim::testing
