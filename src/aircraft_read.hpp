// The aircraft-file loader in three steps (private to src/):
// 1. yaml_reader: text -> positioned tree (strict YAML, caps, no tags);
// 2. aircraft_read: each block through its schema table -> Aircraft, every key checked against
//    its own legal range, no rule that relates two keys;
// 3. aircraft_resolve: the cross-field rules (which blocks a file needs, speed or Mach, the
//    inertia's triangle inequalities, min < max, the configuration fill, CL0 against the
//    weight), with the warnings they give.
#pragma once

#include <string>
#include <vector>

#include "aircraft_tree.hpp"
#include "flightsim/aircraft.hpp"

namespace flightsim::detail {

// Step 2. `root` is the top-level map. aerodynamics.from_configuration is read but not applied.
// `warnings`: those of a `jsbsim` file's reader.
Aircraft ReadAircraftBlocks(const FileReader& reader, const MapReader& root,
                            std::vector<std::string>& warnings);

// The derivative sub-blocks of `aerodynamics` (lift, drag, ...) over `out`: a term the file
// does not give keeps its value in `out`.
void ReadAerodynamicTerms(const MapReader& aerodynamics, Aerodynamics& out);

// One of `choices` (the string key `key` of the block, required), as its index; `what` lists
// them for the message.
std::size_t ReadChoice(const FileReader& reader, const MapReader& map, const std::string& key,
                       const std::vector<std::string>& choices, const std::string& what);

// Step 3. Throws InputError where a rule fails; returns the warnings.
std::vector<std::string> ResolveAircraft(const FileReader& reader, const MapReader& root,
                                         Aircraft& aircraft);

}  // namespace flightsim::detail
