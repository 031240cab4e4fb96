// The CLI's words for the library's: the library's messages name API fields
// (`TrimRequest::bank`, `SimulationOptions::duration`, `LogSpace(points)`); the command line
// names flags. One table maps the one to the other, and the CLI rewrites every library message
// through it before printing it.
#pragma once

#include <string>

namespace CLI {
class App;
}

namespace flightsim::cli {

// `message` with every API field the table knows replaced by its flag. A group of alternatives
// (`TrimRequest::bank/turn_rate/sideslip: ...`, where the library cannot know which one the
// caller set) names only the flags given on the command line `app` parsed, and is dropped with
// its ": " when none of them was given.
std::string InCliWords(const std::string& message, const CLI::App& app);

// The command-line flag of an API field a ReferenceConditionError names ("TrimRequest::bank":
// "--bank"; "axes": "--axes body"), from the same table; the field itself when it has none.
std::string FlagOfField(const std::string& field);

}  // namespace flightsim::cli
