// Private to src/: the `daveml` references of an aircraft file (aerodynamics, propulsion,
// mass_properties): each names a .dml file (relative to the aircraft file) and maps the model's
// inputs to flightsim's flight quantities or to constants, and its outputs to what the aircraft
// needs (docs/aircraft-format.md "DAVE-ML references"). Part of step 2 of the loader.
#pragma once

#include <memory>

#include "aircraft_tree.hpp"
#include "flightsim/aircraft.hpp"
#include "flightsim/daveml_aircraft.hpp"

namespace flightsim::detail {

// `mass_properties` (the map at root key mass_properties): mass, inertia and the centre of mass
// from the moment reference centre, evaluated once with constant inputs. Sets ac.mass,
// ac.inertia and returns cg_from_mrc (body axes, m: the outputs cg_x, cg_y, cg_z) for the
// aerodynamics.
Eigen::Vector3d ReadDavemlMassProperties(const FileReader& reader, const MapReader& map,
                                         Aircraft& ac);

// `aerodynamics` with a `daveml` key; cg_from_mrc from ReadDavemlMassProperties (else 0).
std::shared_ptr<const DavemlAerodynamics> ReadDavemlAerodynamics(const FileReader& reader,
                                                                 const MapReader& map,
                                                                 const Eigen::Vector3d& cg_from_mrc,
                                                                 Aircraft& ac);

// `propulsion` with a `daveml` key.
std::shared_ptr<const DavemlPropulsion> ReadDavemlPropulsion(const FileReader& reader,
                                                             const MapReader& map, Aircraft& ac);

}  // namespace flightsim::detail
