// A JSBSim electric engine (FGElectric, src/models/propulsion/FGElectric.cpp) at its steady
// state, templated on the scalar. Read by src/jsbsim_propulsion_read.cpp; used by EngineAt
// (flightsim/jsbsim_propulsion.hpp).
#pragma once

namespace flightsim::jsbsim {

// FGElectric's constructor: <power> (WATTS; JSBSim's default 745.7 W, 1 hp).
struct ElectricEngine {
  double power_w = 745.7;
};

// FGElectric::Calculate: HP = PowerWatts throttle / 745.7 (its hptowatts), handed to the thruster
// as HP hptoftlbssec, ft lbf/s, not below 0 while the thruster does not turn (a direct
// thruster's rpm is 0).
template <typename T>
T ElectricPowerFtLbfPerSec(const ElectricEngine& e, const T& throttle) {
  const T power = e.power_w * throttle / 745.7 * 550.0;
  return power < 0.0 ? T(0.0) : power;
}

}  // namespace flightsim::jsbsim
