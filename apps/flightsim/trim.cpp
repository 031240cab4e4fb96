// flightsim trim: steady flight of every kind, as a table or the interface's JSON.
#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>

#include "cli.hpp"
#include "commands.hpp"

namespace flightsim::cli {

void AddTrimCommand(CLI::App& app) {
  struct Options {
    CommonOptions common;
    TrimOptions trim;
  };
  auto opts = std::make_shared<Options>();
  CLI::App* cmd =
      app.add_subcommand("trim", "Trim: level, climb (--gamma), turn, sideslip, pull-up");
  AddCommonOptions(cmd, opts->common);
  AddTrimOptions(cmd, opts->trim);
  AddUnitsOption(cmd);
  cmd->callback([opts] {
    const Case c = LoadCase(opts->common, opts->trim);
    const TrimResult t = Trim(c.aircraft, MakeTrimRequest(c, opts->trim));
    if (opts->common.json) {
      JsonWriter json;
      BeginCaseJson(json, c.aircraft.name, t.condition, t);
      json.EndObject();
      std::cout << json.str() << "\n";
    } else {
      std::cout << c.aircraft.name << "\n" << ConditionText(t.condition) << TrimText(t);
    }
  });
}

}  // namespace flightsim::cli
