// flightsim check: runs the static check-cases (checkData/staticShot) of a DAVE-ML file, or of
// every DAVE-ML file an aircraft file uses.
#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <iostream>
#include <memory>

#include "cli.hpp"  // JsonWriter
#include "commands.hpp"
#include "flightsim/aircraft_file.hpp"
#include "flightsim/daveml.hpp"
#include "output_file.hpp"

namespace flightsim::cli {
namespace {

bool IsAircraftFile(const std::string& file) {
  const auto ends = [&file](const char* tail) {
    const std::string t(tail);
    return file.size() >= t.size() && file.compare(file.size() - t.size(), t.size(), t) == 0;
  };
  return ends(".yaml") || ends(".yml");
}

// One model's shots into `json` (an object's members) or as a table on stdout; the count that
// fail.
int ReportModel(const std::string& file, const std::vector<daveml::ShotResult>& results,
                JsonWriter* json) {
  int failed = 0;
  for (const daveml::ShotResult& r : results) failed += r.pass ? 0 : 1;
  if (json != nullptr) {
    json->Key("file").Value(file).Key("shots").BeginArray();
    for (const daveml::ShotResult& r : results)
      json->BeginObject()
          .Key("name")
          .Value(r.name)
          .Key("worst_output")
          .Value(r.worst_output)
          .Key("error")
          .Value(r.worst_error)
          .Key("tolerance")
          .Value(r.tolerance)
          .Key("pass")
          .Value(r.pass)
          .Key("refusal")
          .Value(r.refusal)
          .EndObject();
    json->EndArray().Key("failed").Value(failed);
    return failed;
  }
  std::size_t width = 4;  // "shot"
  for (const daveml::ShotResult& r : results) width = std::max(width, r.name.size());
  std::cout << fmt::format("{}: {} static check-cases\n", file, results.size());
  std::cout << fmt::format("{:<{}}  {:<32} {:>11} {:>11}  {}\n", "shot", width, "worst output",
                           "error", "tolerance", "result");
  for (const daveml::ShotResult& r : results)
    std::cout << fmt::format("{:<{}}  {:<32} {:>11.3g} {:>11.3g}  {}{}\n", r.name, width,
                             r.worst_output, r.worst_error, r.tolerance, r.pass ? "pass" : "FAIL",
                             r.refusal.empty() ? "" : ": " + r.refusal);
  return failed;
}

}  // namespace

void AddCheckCommand(CLI::App& app) {
  struct Options {
    std::string file;
    bool json = false;
  };
  auto opts = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "check",
      "Run the static check-cases of a DAVE-ML file, or of every DAVE-ML file an aircraft file "
      "uses; exit 1 when any fails");
  cmd->add_option("FILE", opts->file,
                  "DAVE-ML (AIAA S-119) model file, .dml, or an aircraft file, .yaml")
      ->required();
  cmd->add_flag("--json", opts->json, "One JSON document on stdout");
  cmd->callback([opts] {
    std::vector<std::string> files{opts->file};
    const bool aircraft = IsAircraftFile(opts->file);
    if (aircraft) {
      files = LoadAircraftFile(opts->file).aircraft.daveml_files;
      if (files.empty())
        throw InputError(opts->file +
                         ": the aircraft uses no DAVE-ML file (aerodynamics.daveml, "
                         "propulsion.daveml, mass_properties.daveml)");
    }
    // An aircraft's models without check-cases (F16_inertia.dml has none) are left out; a
    // .dml file given alone must have some.
    std::vector<daveml::Model> models;
    std::vector<std::string> checked;
    for (const std::string& f : files) {
      daveml::Model m = LoadModelFile(f);
      if (m.shots.empty() && !aircraft) throw InputError(f + ": no checkData staticShot to run");
      if (m.shots.empty()) continue;
      models.push_back(std::move(m));
      checked.push_back(f);
    }
    if (models.empty())
      throw InputError(opts->file + ": no DAVE-ML file it uses has a checkData staticShot");
    files = checked;
    int failed = 0, total = 0;
    JsonWriter json;
    if (opts->json && aircraft)
      json.BeginObject().Key("file").Value(opts->file).Key("models").BeginArray();
    for (std::size_t i = 0; i < models.size(); ++i) {
      const std::vector<daveml::ShotResult> results = daveml::RunCheckCases(models[i]);
      total += static_cast<int>(results.size());
      if (opts->json) json.BeginObject();
      if (!opts->json && i > 0) std::cout << "\n";
      failed += ReportModel(files[i], results, opts->json ? &json : nullptr);
      if (opts->json) json.EndObject();
    }
    if (opts->json && aircraft) json.EndArray().Key("failed").Value(failed).EndObject();
    if (opts->json) std::cout << json.str() << "\n";
    std::cout.flush();
    if (failed > 0)
      throw FailedVerdict(opts->file + ": " + std::to_string(failed) + " of " +
                          std::to_string(total) + " static check-cases fail");
  });
}

}  // namespace flightsim::cli
