// Reading aircraft files (YAML, format in docs/aircraft-format.md) into plain Aircraft data.
// The loader has three steps (src/aircraft_read.hpp): a strict YAML reader (yaml-cpp lives only
// in src/yaml_reader.cpp), one schema table per block (flightsim/aircraft_schema.hpp) and the
// cross-field rules.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "flightsim/aircraft.hpp"

namespace flightsim {

// An aircraft and the non-fatal remarks found while reading its file (CL0 more than 1% from
// Cw0, inertias rounded past a triangle inequality by up to 1%), each one line naming the file
// and line. The library never prints them; the CLI writes them on stderr.
struct LoadedAircraft {
  Aircraft aircraft;
  std::vector<std::string> warnings;
};

// The configuration a JSBSim aircraft file (<fdm_config>, docs/jsbsim.md) is flown in: the
// fixed settings of what flightsim does not fly as a control.
struct JsbsimOptions {
  std::optional<double> fuel;  // every tank's contents as a fraction of its capacity, 0-1;
                               // none: the contents the file gives
  double flaps_deg = 0;        // fcs/flap-pos-deg
  bool gear_down = false;      // gear/gear-pos-norm 1 (else 0: up)
  double speedbrake = 0;       // fcs/speedbrake-pos-norm, 0-1
  double spoilers = 0;         // fcs/spoiler-pos-norm, 0-1
};

// Reads and validates the file at `path`: a YAML aircraft file, or a JSBSim aircraft file
// (XML, root element <fdm_config>; flown with `jsbsim`, which a YAML file's `jsbsim` block
// overrides). Throws InputError with a one-line message naming the
// file, the key path, the line and the legal range (`b747.yaml:4: mass: must be > 0 kg, got -3`).
LoadedAircraft LoadAircraft(const std::string& path, const JsbsimOptions& jsbsim = {});

// Same, from text already in memory; `file_name` is used in messages.
LoadedAircraft ParseAircraft(const std::string& text, const std::string& file_name);

}  // namespace flightsim
