// flightsim linearize: A and B at trim (numeric, full and decoupled), or the analytic model of
// a stability-derivative file; table, --json, --csv-dir DIR.
#include "flightsim/linearize.hpp"

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli.hpp"
#include "commands.hpp"
#include "flightsim/analysis.hpp"
#include "flightsim/errors.hpp"
#include "flightsim/output_signals.hpp"
#include "output_file.hpp"
#include "round_off.hpp"
#include "units.hpp"

namespace flightsim::cli {
namespace {

const char* kStateUnits[kNumStates] = {"m",     "m",     "m",     "m/s", "m/s", "m/s",
                                       "rad/s", "rad/s", "rad/s", "rad", "rad", "rad"};
const char* kControlUnits[kNumControls] = {"rad", "rad", "rad", "1"};

// One matrix with its row and column names: rows are state derivatives, columns states or
// inputs, names looked up in the full vectors for their units.
struct NamedMatrix {
  std::string title;
  Eigen::MatrixXd M;
  std::vector<int> rows;  // state indices
  std::vector<int> cols;  // state or control indices
  bool input_columns = false;
};

// A state's or an input's unit in the table (--units: x, y, z in ft, u, v, w in ft/s) and one
// SI unit of it in that unit.
Shown TableUnitOf(int index, bool input) {
  return InTableUnits(1.0, input ? kControlUnits[index] : kStateUnits[index],
                      ImperialSpeed::kFootPerSecond);
}

std::string MatrixText(const NamedMatrix& m) {
  // Entry (i, j) is d(row i)/dt per column j: in the table units it is multiplied by row i's
  // factor and divided by column j's.
  std::vector<Shown> rows, cols;
  for (int k : m.rows) rows.push_back(TableUnitOf(k, false));
  for (int k : m.cols) cols.push_back(TableUnitOf(k, m.input_columns));
  std::string s = m.title + "\n" + fmt::format("  {:<16}", "d/dt of");
  for (size_t j = 0; j < m.cols.size(); ++j)
    s += fmt::format(
        " {:>15}",
        fmt::format("{} [{}]", m.input_columns ? kControlNames[m.cols[j]] : kStateNames[m.cols[j]],
                    cols[j].unit));
  s += "\n";
  for (size_t i = 0; i < m.rows.size(); ++i) {
    s += fmt::format("  {:<16}", fmt::format("{} [{}]", kStateNames[m.rows[i]], rows[i].unit));
    std::vector<double> row;
    for (size_t j = 0; j < m.cols.size(); ++j)
      row.push_back(m.M(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) *
                    rows[i].value / cols[j].value);
    // Round-off prints as 0: an entry below 1e-12 of the row's largest.
    double scale = 0;
    for (double v : row) scale = std::max(scale, std::abs(v));
    for (double v : row) s += fmt::format(" {:>15.5e}", WithoutRoundOff(v, scale));
    s += "\n";
  }
  return s;
}

// The CSV of one matrix: a header row of the column names, then the rows.
std::string MatrixCsv(const NamedMatrix& m) {
  std::string s;
  for (size_t j = 0; j < m.cols.size(); ++j)
    s += std::string(j ? "," : "") +
         (m.input_columns ? kControlNames[m.cols[j]] : kStateNames[m.cols[j]]);
  s += "\n";
  for (size_t i = 0; i < m.rows.size(); ++i) {
    for (size_t j = 0; j < m.cols.size(); ++j)
      s += fmt::format("{}{:.12g}", j ? "," : "", m.M(i, j));
    s += "\n";
  }
  return s;
}

// A system (full, longitudinal or lateral): its A and B.
struct NamedSystem {
  std::string key;  // JSON key and CSV suffix
  NamedMatrix A, B;
};

std::vector<int> Range(int n) {
  std::vector<int> v(n);
  for (int i = 0; i < n; ++i) v[i] = i;
  return v;
}

std::vector<NamedSystem> Systems(const LinearizedAircraft& model) {
  const std::string axes = model.axes == Axes::kStability ? "stability" : "body";
  const std::vector<int> lon_x(kLongitudinalStateIndices, kLongitudinalStateIndices + 4),
      lon_u(kLongitudinalInputIndices, kLongitudinalInputIndices + 2),
      lat_x(kLateralStateIndices, kLateralStateIndices + 5),
      lat_u(kLateralInputIndices, kLateralInputIndices + 2);
  std::vector<NamedSystem> systems;
  if (model.A_full) {
    systems.push_back(
        {"full",
         {"A full (" + axes + " axes)", *model.A_full, Range(kNumStates), Range(kNumStates), false},
         {"B full (" + axes + " axes)", *model.B_full, Range(kNumStates), Range(kNumControls),
          true}});
  }
  systems.push_back(
      {"lon",
       {"A longitudinal (" + axes + " axes)", model.longitudinal.A, lon_x, lon_x, false},
       {"B longitudinal (" + axes + " axes)", model.longitudinal.B, lon_x, lon_u, true}});
  systems.push_back({"lat",
                     {"A lateral (" + axes + " axes)", model.lateral.A, lat_x, lat_x, false},
                     {"B lateral (" + axes + " axes)", model.lateral.B, lat_x, lat_u, true}});
  return systems;
}

void WriteSystemJson(JsonWriter& json, const NamedSystem& s) {
  json.BeginObject().Key("states").BeginArray();
  for (int k : s.A.cols) json.Value(kStateNames[k]);
  json.EndArray().Key("inputs").BeginArray();
  for (int k : s.B.cols) json.Value(kControlNames[k]);
  json.EndArray().Key("A");
  WriteMatrixJson(json, s.A.M);
  json.Key("B");
  WriteMatrixJson(json, s.B.M);
  json.EndObject();
}

// The output signals' C and D over the 12 body-axes states (null for a model without a trim).
void WriteOutputsJson(JsonWriter& json, const OutputSignals& s) {
  json.BeginObject()
      .Field("axes", "body")
      .Field("sensor_x", s.sensor_x)
      .Key("signals")
      .BeginArray();
  for (const char* name : kOutputSignalNames) json.Value(name);
  json.EndArray().Key("units").BeginArray();
  for (const char* unit : kOutputSignalUnits) json.Value(unit);
  json.EndArray().Key("states").BeginArray();
  for (const char* name : kStateNames) json.Value(name);
  json.EndArray().Key("inputs").BeginArray();
  for (const char* name : kControlNames) json.Value(name);
  json.EndArray().Key("C");
  WriteMatrixJson(json, s.C);
  json.Key("D");
  WriteMatrixJson(json, s.D);
  json.EndObject();
}

}  // namespace

void AddLinearizeCommand(CLI::App& app) {
  struct Options {
    CommonOptions common;
    TrimOptions trim;
    std::string axes = "stability";
    std::optional<std::string> csv_dir;
    std::optional<std::string> csv;  // the one-file flag of the other commands: refused here
    std::optional<double> sensor_x;
  };
  auto opts = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "linearize", "A and B at trim, full and decoupled, in stability or body axes");
  AddCommonOptions(cmd, opts->common);
  AddTrimOptions(cmd, opts->trim);
  AddUnitsOption(cmd);
  cmd->add_option("--axes", opts->axes, "Axes of the perturbations: stability (default) or body")
      ->check(CLI::IsMember({"stability", "body"}));
  cmd->add_option("--csv-dir", opts->csv_dir,
                  "Write A_full.csv, B_full.csv, A_lon.csv, B_lon.csv, A_lat.csv, B_lat.csv "
                  "into this existing directory");
  // Not in --help: `--csv` is one file everywhere else; here it only says what to write.
  cmd->add_option("--csv", opts->csv)->group("");
  cmd->add_option("--sensor-x", opts->sensor_x,
                  "Body x of the nz_sensor output, m ahead of the centre of mass (--json)");
  cmd->callback([opts] {
    if (opts->csv)
      throw InputError(
          "--csv: linearize writes six files (A_full.csv ... B_lat.csv): give the "
          "directory with --csv-dir DIR");
    if (opts->sensor_x && !opts->common.json)
      throw InputError("--sensor-x: the output signals (C, D) are written with --json only");
    const Case c = LoadCase(opts->common, opts->trim);
    const Axes axes = opts->axes == "body" ? Axes::kBody : Axes::kStability;
    const OperatingPoint tc = OperatingPointOf(c, opts->trim);
    const LinearizedAircraft model =
        InFlagTerms([&] { return LinearModelAt(c.aircraft, tc, axes); });
    const std::vector<NamedSystem> systems = Systems(model);
    if (opts->csv_dir) {
      for (const NamedSystem& s : systems) {
        WriteFileAtomically(*opts->csv_dir + "/A_" + s.key + ".csv", MatrixCsv(s.A));
        WriteFileAtomically(*opts->csv_dir + "/B_" + s.key + ".csv", MatrixCsv(s.B));
      }
    }
    if (opts->common.json) {
      JsonWriter json;
      BeginCaseJson(json, c.aircraft.name, tc.condition, tc.trim);
      json.Field("axes", opts->axes);
      if (!model.A_full) json.Key("full").Null();
      for (const NamedSystem& s : systems) {
        json.Key(s.key == "full" ? "full" : s.key == "lon" ? "longitudinal" : "lateral");
        WriteSystemJson(json, s);
      }
      json.Key("outputs");
      if (tc.trim) {
        const LinearizedAircraft body =
            axes == Axes::kBody ? model : LinearModelAt(c.aircraft, tc, Axes::kBody);
        WriteOutputsJson(json, InFlagTerms([&] {
                           return OutputSignalsAt(body, *tc.trim, opts->sensor_x.value_or(0));
                         }));
      } else {
        json.Null();
      }
      json.EndObject();
      std::cout << json.str() << "\n";
      return;
    }
    std::string out = c.aircraft.name + "\n" + ConditionText(tc.condition);
    out += tc.trim ? TrimText(*tc.trim)
                   : "model      analytic, from the file's stability derivatives (no trim)\n";
    out += fmt::format("axes       {}; A in (row unit)/s per (column unit), B per input unit\n",
                       opts->axes);
    if (TableUnits() == UnitSystem::kImperial)
      out += "units      imperial: x, y, z in ft, u, v, w in ft/s; the entries converted\n";
    // At a coupled trim (bank, turn, sideslip) the separate blocks are not the aircraft's
    // dynamics: the table prints the full model only, and says why (modes refuses them).
    const double coupling = LongitudinalLateralCoupling(model);
    const bool coupled = coupling > kDecoupledBlocksTolerance;
    for (const NamedSystem& s : systems)
      if (!coupled || s.key == "full") out += "\n" + MatrixText(s.A) + "\n" + MatrixText(s.B);
    if (coupled)
      out +=
          "\nlongitudinal and lateral blocks not printed: this trim couples them (cross terms " +
          FormatNumber(coupling) +
          " of the blocks'), and they are the aircraft's dynamics only in symmetric "
          "wings-level flight (straight, climb or pull-up); --json and --csv-dir still give them\n";
    std::cout << out;
  });
}

}  // namespace flightsim::cli
