// Pieces every command shares: the aircraft argument, the flight-condition flags, --json, and
// the one place that turns them into an Aircraft and a Condition.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "flag_vocabulary.hpp"
#include "flightsim/aircraft.hpp"
#include "flightsim/aircraft_file.hpp"
#include "flightsim/analysis.hpp"
#include "flightsim/condition.hpp"
#include "flightsim/daveml.hpp"
#include "flightsim/inputs.hpp"
#include "flightsim/loop_spec.hpp"
#include "flightsim/trim.hpp"
#include "json.hpp"
#include "loading_flags.hpp"

namespace CLI {
class App;
class Option;
}  // namespace CLI

namespace flightsim::cli {

struct CommonOptions {
  std::string aircraft_path;
  std::optional<double> altitude;  // m
  std::optional<double> speed;     // m/s
  std::optional<double> mach;
  std::optional<double> eas, cas;   // m/s equivalent, calibrated airspeed (ISA)
  std::optional<double> gamma_deg;  // deg
  bool json = false;
};

// Adds AIRCRAFT.yaml, --altitude, --speed, --mach, --eas, --cas, --gamma and --json to a
// command.
void AddCommonOptions(CLI::App* command, CommonOptions& options);

// Adds --units si|imperial (the tables' units, units.hpp's SetTableUnits) to a command whose
// every table converts its values (InTableUnits); returns it (for the loop's excludes).
CLI::Option* AddUnitsOption(CLI::App* command);

// The command line's doors to the library's loaders: a command reads its files only through
// these, and each registers every file the loader read (the aircraft's and the spec's
// `files_read`, the history's own path) as an input of the command (output_file.hpp), so no
// output of any command replaces a file it read. (CliOutputIdentity.OnlyTheLoadersOfCliCommonRead
// checks that no other file of apps/ calls a library loader.)
LoadedAircraft LoadAircraftFile(const std::string& path);
daveml::Model LoadModelFile(const std::string& path);
LoopSpec LoadLoopSpecFile(const std::string& path);
InputHistory LoadInputHistoryFile(const std::string& path);
std::vector<LoadsState> LoadLoadsStatesFile(const std::string& path);

struct Case {
  Aircraft aircraft;
  Condition condition;         // StartCondition with the command line's overrides
  ConditionFieldsGiven given;  // which of them the command line gave
};

// Loads the aircraft (printing its warnings on stderr: the one place of the CLI that reads
// them) and applies the condition flags to its StartCondition: --speed, --mach, --eas and --cas
// replace each other (--eas, --cas: the true airspeed at the condition's altitude and density,
// airspeed.hpp), --altitude drops a `density` override.
Case LoadCase(const CommonOptions& options);
// The condition flags of `options` applied to `condition` (what LoadCase does after loading).
void ApplyConditionFlags(const CommonOptions& options, Condition& condition);

// Trim flags shared by trim, modes, linearize, derivs and the responses, with the loading
// (--mass, --cg).
struct TrimOptions {
  std::optional<double> turn_rate_deg, bank_deg, sideslip_deg, load_factor;
  LoadingOptions loading;
  bool glide = false;              // --glide
  std::optional<double> throttle;  // --throttle: a glide at this fixed throttle
};
// `loading`: false for a command that defines --mass and --cg itself (sweep's ranges).
void AddTrimOptions(CLI::App* command, TrimOptions& options, bool loading = true);
// LoadCase with the aircraft at the loading of `trim` (AircraftAtLoading; a
// ReferenceConditionError comes out naming the flag).
Case LoadCase(const CommonOptions& options, const TrimOptions& trim);
TrimRequest MakeTrimRequest(const Case& c, const TrimOptions& options);

// The operating point of the flags (TrimAt): a build-up file trimmed, or a stability-derivative
// file at its reference condition, where a condition or trim flag is an InputError naming the
// flag (ReferenceConditionError, its API field mapped to the flag).
OperatingPoint OperatingPointOf(const Case& c, const TrimOptions& trim);

// Calls f(); a ReferenceConditionError comes out as an InputError whose message starts with
// the flag instead of the field.
template <typename F>
decltype(auto) InFlagTerms(F&& f) {
  try {
    return f();
  } catch (const ReferenceConditionError& e) {
    throw InputError(FlagOfField(e.field()) + std::string(e.what()).substr(e.field().size()));
  }
}

// JSON blocks of the interface shared by several commands.
void WriteConditionJson(JsonWriter& json, const FlightCondition& condition);
void WriteTrimJson(JsonWriter& json, const TrimResult& trim);
// Opens the document's object with its first keys: aircraft, condition and trim (null without
// one).
void BeginCaseJson(JsonWriter& json, const std::string& aircraft_name,
                   const FlightCondition& condition, const std::optional<TrimResult>& trim);
// A matrix as an array of rows.
template <typename Matrix>
void WriteMatrixJson(JsonWriter& json, const Matrix& m) {
  json.BeginArray();
  for (int i = 0; i < m.rows(); ++i) {
    json.BeginArray();
    for (int j = 0; j < m.cols(); ++j) json.Value(m(i, j));
    json.EndArray();
  }
  json.EndArray();
}

// Human-readable condition line and trim table.
std::string ConditionText(const FlightCondition& condition);
std::string TrimText(const TrimResult& trim);

}  // namespace flightsim::cli
