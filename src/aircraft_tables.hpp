// Private to src/: `aerodynamics.tables` of an aircraft file (tables_aerodynamics.hpp), read
// and compiled into a daveml::Model program (docs/aircraft-format.md "Tables"). Part of step 2
// of the loader.
#pragma once

#include <memory>

#include "aircraft_tree.hpp"
#include "flightsim/tables_aerodynamics.hpp"

namespace flightsim::detail {

// The `tables` map of `aerodynamics` (the MapReader of `aerodynamics`).
std::shared_ptr<const TablesAerodynamics> ReadAerodynamicTables(const FileReader& reader,
                                                                const MapReader& aerodynamics);

}  // namespace flightsim::detail
