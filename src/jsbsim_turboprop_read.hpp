// A JSBSim <turboprop_engine> read into include/flightsim/jsbsim_turboprop.hpp's model
// (src/jsbsim_turboprop_read.cpp), with the pieces of src/jsbsim_propulsion_read.cpp's reader it
// shares (defined there).
#pragma once

#include <cstddef>
#include <string>

#include "flightsim/jsbsim_turboprop.hpp"
#include "flightsim/tables.hpp"
#include "xml_tree.hpp"

namespace flightsim::jsbsim {

// FGTurboProp::Load (src/models/propulsion/FGTurboProp.cpp) of the <turboprop_engine> `e` of
// `file`. InputError, one line naming the file, element and line: a missing <maxpower>,
// EnginePowerVC or EnginePowerRPM_N1 (JSBSim dereferences them unchecked), an EnginePowerVC of
// other properties than atmosphere/P-psf and velocities/ve-kts, a malformed table or number.
TurbopropEngine ReadTurboprop(const xml::Element& e, const std::string& file);

namespace propulsion_read {

// InputError "file:line: element: what".
[[noreturn]] void Fail(const std::string& file, const xml::Element& e, const std::string& what);

// The number of `parent`'s child element `child` (its unit attribute ignored), or `fallback`.
double Plain(const xml::Element& parent, const char* child, double fallback,
             const std::string& file);

// `e`'s child <table name=NAME>, or nullptr.
const xml::Element* NamedTable(const xml::Element& e, const char* name);

// A <table> of `dimensions` axes (1 or 2; its independentVar elements not read: the caller's)
// read as the engine reader reads FGPropeller's and FGPiston's tables: clamped at its ends.
GriddedTable ReadGrid(const xml::Element& table, const std::string& file, const std::string& name,
                      std::size_t dimensions);

}  // namespace propulsion_read
}  // namespace flightsim::jsbsim
