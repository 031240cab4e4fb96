// --mass and --cg: the loading (AircraftAtLoading) of every command that trims.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "flightsim/loading.hpp"

namespace CLI {
class App;
}

namespace flightsim::cli {

struct LoadingOptions {
  std::optional<double> mass;     // kg
  std::optional<std::string> cg;  // "X" m aft of the reference point, or "P%" (%MAC)
};

// Adds --mass KG and --cg X|P% to a command.
void AddLoadingOptions(CLI::App* command, LoadingOptions& options);

// --cg's text split from its %MAC suffix ("25%", "25%MAC": percent, the number "25").
struct CgText {
  std::string number;
  bool percent = false;
};
CgText SplitCgPercent(const std::string& text);

// The values of sweep's --cg VALUE or START:STOP:STEP (range.hpp): metres aft of the reference
// point (a length suffix on each number allowed), or, when the text ends with % or %MAC,
// fractions of the mean aerodynamic chord (each number a plain percentage, a % on each
// allowed); InputError naming --cg otherwise, or past `max_values` values.
struct CgValues {
  std::vector<double> values;
  bool mac = false;  // fractions of c (Loading::cg_mac) rather than metres (Loading::cg)
};
CgValues ParseCgRange(const std::string& text, double max_values);

// The Loading of the flags; InputError naming --cg for a value that is neither a number of
// metres nor a percentage of the mean aerodynamic chord.
Loading LoadingOf(const LoadingOptions& options);

}  // namespace flightsim::cli
