// Private to src/: a JSBSim aircraft file (<fdm_config>) read into an Aircraft (the loader's
// entry, src/aircraft_file.cpp, sends every XML file here; docs/jsbsim.md).
#pragma once

#include <string>
#include <string_view>

#include "aircraft_tree.hpp"
#include "flightsim/aircraft_file.hpp"

namespace flightsim::detail {

// Whether `text` is XML (its first non-blank character is '<'): the loader's one test between
// a YAML aircraft file and a JSBSim one.
bool LooksLikeXml(std::string_view text);

// Reads the JSBSim model in `text` (the file `file`, whose folder holds its Engines/ and whose
// parent's parent is the JSBSim root with engine/). InputError "FILE:LINE: element: what" for
// anything it cannot fly.
LoadedAircraft ReadJsbsimAircraft(std::string_view text, const std::string& file,
                                  const JsbsimOptions& options);

// A YAML aircraft file's `jsbsim` block (`map`): the file it names (relative to the YAML
// file), read with the block's settings.
LoadedAircraft ReadJsbsimReference(const FileReader& reader, const MapReader& map);

}  // namespace flightsim::detail
