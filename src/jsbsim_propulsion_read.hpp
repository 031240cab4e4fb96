// The <propulsion> block of a JSBSim aircraft (<fdm_config>) read into the steady-state engine
// model of include/flightsim/jsbsim_propulsion.hpp, and its tanks as point masses. Engine and
// thruster files are found as JSBSim finds them (FGPropulsion::FindFullPathName,
// src/models/FGPropulsion.cpp; CheckPathName, src/input_output/FGModelLoader.cpp).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "flightsim/jsbsim_propulsion.hpp"
#include "xml_tree.hpp"

namespace flightsim::jsbsim {

// A tank's contents as a point mass for the mass balance (FGPropulsion::GetTanksWeight,
// GetTanksMoment, CalculateTankInertias: each tank a point mass at its location).
struct TankMass {
  std::string name;                                      // the name attribute, may be empty
  Vector3<double> location_S = Vector3<double>::Zero();  // m, structural frame
  double mass = 0.0;                                     // kg: the contents
  double capacity = 0.0;                                 // kg
  int line = 0;
};

// Where an engine and its thruster came from.
struct EngineSource {
  std::string engine_file;    // the path read (empty when defined inline)
  std::string thruster_file;  // the path read (empty when defined inline)
  std::vector<int> feed;      // the <feed> tank numbers, in order
  int line = 0;               // of the <engine> element
};

struct PropulsionRead {
  Propulsion propulsion;
  std::vector<EngineSource> sources;  // one per engine
  std::vector<TankMass> tanks;
};

// The folders JSBSim searches for the file `name` of an engine or thruster, in its order: the
// aircraft's folder's Engines/, engines/, Engine/, engine/, then the root's engine/ (JSBSim's
// EnginePath). `aircraft_file` is the <fdm_config> file; the root is two folders above the
// aircraft's folder (ROOT/aircraft/NAME/NAME.xml) unless `engine_dir` names the root's engine/.
std::vector<std::string> EngineSearchFolders(const std::string& aircraft_file,
                                             const std::string& engine_dir);

// The path of `name` (".xml" appended unless it ends so) in the first of `folders` that holds
// it; nothing when none does.
std::optional<std::string> FindEngineFile(const std::string& name,
                                          const std::vector<std::string>& folders);

// Reads `propulsion` (an element of `aircraft_file`). `fuel`, when given (0..1), sets every
// tank's contents to that fraction of its capacity. `engine_dir` empty: the root's engine/
// found from the aircraft file's place. InputError, one line naming the file, element and line:
// a missing engine or thruster file, an engine kind or thruster flightsim does not model, a table
// it cannot read, a bad unit or number, contents above capacity.
PropulsionRead ReadPropulsion(const xml::Element& propulsion, const std::string& aircraft_file,
                              std::optional<double> fuel = std::nullopt,
                              const std::string& engine_dir = "");

}  // namespace flightsim::jsbsim
