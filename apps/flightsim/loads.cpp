// flightsim loads: the aerodynamic and propulsive forces and moments (body axes, about the CG)
// at the states of a states file, each at its own air data (LoadsAt): for comparing a model
// with another implementation of it (docs/cli/loads.md).
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include "cli.hpp"
#include "commands.hpp"
#include "flightsim/analysis.hpp"
#include "printable.hpp"
#include "units.hpp"

namespace flightsim::cli {
namespace {

void WriteVectorJson(JsonWriter& json, const char* key, const Eigen::Vector3d& v) {
  json.Key(key).BeginArray().Value(v.x()).Value(v.y()).Value(v.z()).EndArray();
}

void WritePartJson(JsonWriter& json, const char* key, const Eigen::Vector3d& force,
                   const Eigen::Vector3d& moment) {
  json.Key(key).BeginObject();
  WriteVectorJson(json, "force", force);
  WriteVectorJson(json, "moment", moment);
  json.EndObject();
}

}  // namespace

void AddLoadsCommand(CLI::App& app) {
  struct Options {
    std::string aircraft;
    std::string states;
    bool json = false;
  };
  auto opts = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "loads",
      "Aerodynamic and propulsive forces and moments (body axes, about the CG) at given states, "
      "each at its own air data");
  cmd->add_option("AIRCRAFT", opts->aircraft, "Aircraft file (.yaml) or JSBSim aircraft (.xml)")
      ->required();
  cmd->add_option("--states", opts->states,
                  "JSON file of states: {\"states\": [{altitude, density_altitude, temperature, "
                  "pressure, density, speed_of_sound, uvw, pqr, alphadot, elevator, aileron, "
                  "rudder, throttle}, ...]} (SI, rad)")
      ->required();
  cmd->add_flag("--json", opts->json, "One JSON document on stdout");
  AddUnitsOption(cmd);
  cmd->callback([opts] {
    const LoadedAircraft loaded = LoadAircraftFile(opts->aircraft);
    for (const std::string& w : loaded.warnings) std::cerr << "warning: " << Printable(w) << "\n";
    if (!loaded.aircraft.aerodynamics)
      throw InputError(opts->aircraft +
                       ": the aircraft has no `aerodynamics` (a stability-derivative set has no "
                       "loads away from its reference)");
    const std::vector<LoadsState> states = LoadLoadsStatesFile(opts->states);
    std::vector<BodyLoads> loads;
    loads.reserve(states.size());
    for (std::size_t i = 0; i < states.size(); ++i) {
      try {
        loads.push_back(LoadsAt(loaded.aircraft, states[i]));
      } catch (const NoSolutionError& e) {  // an engine without a steady state there
        throw NoSolutionError(opts->states + ": states[" + std::to_string(i) + "]: " + e.what());
      }
    }
    if (opts->json) {
      JsonWriter json;
      json.BeginObject()
          .Field("aircraft", loaded.aircraft.name)
          .Field("axes", "body: x forward, y right, z down; moments about the CG; N, N m")
          .Key("states")
          .BeginArray();
      for (const BodyLoads& l : loads) {
        json.BeginObject();
        WritePartJson(json, "aero", l.aero_force, l.aero_moment);
        WritePartJson(json, "prop", l.thrust_force, l.thrust_moment);
        json.EndObject();
      }
      json.EndArray().EndObject();
      std::cout << json.str() << "\n";
      return;
    }
    const std::string force_unit = InTableUnits(1.0, "N").unit;
    const std::string moment_unit = InTableUnits(1.0, "N m").unit;
    std::cout << fmt::format(
        "{}: {} states; body axes (x forward, y right, z down), about the CG; forces {}, moments "
        "{}\n",
        loaded.aircraft.name, states.size(), force_unit, moment_unit);
    std::cout << fmt::format("{:>5}  {:<4}", "state", "");
    for (const char* c : {"X", "Y", "Z", "L", "M", "N"}) std::cout << fmt::format(" {:>12}", c);
    std::cout << "\n";
    for (std::size_t i = 0; i < loads.size(); ++i) {
      const BodyLoads& l = loads[i];
      for (const auto& [part, force, moment] :
           {std::tuple{"aero", &l.aero_force, &l.aero_moment},
            std::tuple{"prop", &l.thrust_force, &l.thrust_moment}}) {
        std::cout << fmt::format("{:>5}  {:<4}", part[0] == 'a' ? std::to_string(i) : "", part);
        for (int k = 0; k < 3; ++k)
          std::cout << fmt::format(" {:>12.6g}", InTableUnits((*force)[k], "N").value);
        for (int k = 0; k < 3; ++k)
          std::cout << fmt::format(" {:>12.6g}", InTableUnits((*moment)[k], "N m").value);
        std::cout << "\n";
      }
    }
  });
}

}  // namespace flightsim::cli
