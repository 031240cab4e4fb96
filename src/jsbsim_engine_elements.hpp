// The pieces of a JSBSim engine or propeller file that every engine reader reads
// (src/jsbsim_propulsion_read.cpp, src/jsbsim_turboprop_read.cpp): the one-line failure, a plain
// number, FGTable's tables. Defined in src/jsbsim_engine_elements.cpp.
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "flightsim/jsbsim_propulsion.hpp"
#include "flightsim/tables.hpp"
#include "xml_tree.hpp"

namespace flightsim::jsbsim {

// InputError "file:line: element: what".
[[noreturn]] void Fail(const std::string& file, const xml::Element& e, const std::string& what);

// The number of `parent`'s child element `child` (its unit attribute ignored), or `fallback`.
double Plain(const xml::Element& parent, const char* child, double fallback,
             const std::string& file);

// `e`'s child <table name=NAME>, or nullptr.
const xml::Element* NamedTable(const xml::Element& e, const char* name);

// The properties a <propulsion> declares (<property value="V">NAME</property>, JSBSim's
// FGPropertyReader::Load: V, 0 without it), by CanonicalProperty, at their values: nothing in
// flightsim sets them (the Concorde's fcs/ground-idle and fcs/intake-subsonic-pos, 0).
using DeclaredProperties = std::map<std::string, double>;

// A <table> of one to three variables (FGTable), clamped at its ends: 1-D "x y" per line; 2-D a
// first line of column breakpoints, then "row v1 v2 ..."; 3-D (a lookup="table" key) 2-D
// <tableData breakPoint=B> sub-tables blended linearly in B. `positional` empty: the variables
// are the independentVar properties (a turbine's velocities/mach and
// atmosphere/density-altitude; a `declared` property is fixed at its value, the table sliced
// there); otherwise the arguments FGPropeller and FGPiston pass (GetValue(J), GetValue(J,
// Pitch)), the dimension inferred from the data as for an "internal" table, and it must have one
// axis per argument.
EngineTable ReadTable(const xml::Element& table, const std::string& file, const std::string& name,
                      const std::vector<EngineTableInput>& positional,
                      const DeclaredProperties& declared = {});

// A <function name=NAME> of a turbine file holding one <table> of velocities/mach and
// atmosphere/density-altitude (every turbine of JSBSim 1.3.3's fleet but two), and of
// `declared` properties (the Concorde's).
EngineTable ReadEngineTable(const xml::Element& function, const std::string& file,
                            const DeclaredProperties& declared);

// A <table> of `dimensions` axes (1 or 2; its independentVar elements not read: the caller's)
// read as ReadTable reads FGPropeller's and FGPiston's tables.
GriddedTable ReadGrid(const xml::Element& table, const std::string& file, const std::string& name,
                      std::size_t dimensions);

}  // namespace flightsim::jsbsim
