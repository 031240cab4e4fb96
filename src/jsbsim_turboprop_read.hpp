// A JSBSim <turboprop_engine> read into include/flightsim/jsbsim_turboprop.hpp's model
// (src/jsbsim_turboprop_read.cpp).
#pragma once

#include <string>

#include "flightsim/jsbsim_turboprop.hpp"
#include "xml_tree.hpp"

namespace flightsim::jsbsim {

// FGTurboProp::Load (src/models/propulsion/FGTurboProp.cpp) of the <turboprop_engine> `e` of
// `file`. InputError, one line naming the file, element and line: a missing <maxpower>,
// EnginePowerVC or EnginePowerRPM_N1 (JSBSim dereferences them unchecked), an EnginePowerVC of
// other properties than atmosphere/P-psf and velocities/ve-kts, a malformed table or number.
TurbopropEngine ReadTurboprop(const xml::Element& e, const std::string& file);

}  // namespace flightsim::jsbsim
