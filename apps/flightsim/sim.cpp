// flightsim sim: response to arbitrary control and gust histories from a CSV file.
#include <CLI/CLI.hpp>
#include <memory>

#include "commands.hpp"
#include "response.hpp"

namespace flightsim::cli {

void AddSimCommand(CLI::App& app) {
  struct Options {
    ResponseOptions response;
    std::string inputs;
  };
  auto opts = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "sim", "Response to control increments and gusts from a CSV file (--inputs FILE)");
  AddResponseOptions(cmd, opts->response);
  cmd->add_option("--inputs", opts->inputs,
                  "CSV: t, then any of elevator, aileron, rudder (rad), throttle (increments "
                  "from trim), wind_x, wind_y, wind_z (m/s, earth axes)")
      ->required();
  cmd->callback([opts] {
    InputHistory history = LoadInputHistoryFile(opts->inputs);
    bool lateral = false;
    for (const InputRow& row : history.rows())
      lateral = lateral || row.controls[kAileron] != 0.0 || row.controls[kRudder] != 0.0 ||
                row.wind_E.y() != 0.0;
    const double last = history.rows().back().t;
    ResponseInput input{history, "inputs from " + opts->inputs, lateral, "sim", ""};
    RunResponse(opts->response, input, last > 0.0 ? last : 60.0);
  });
}

}  // namespace flightsim::cli
