// DAVE-ML 2.0 (AIAA S-119) models: a file is read and checked once (src/daveml.cpp, the only
// translation unit that sees the XML library) into a flat program over numbered variable
// slots (daveml_program.hpp: the Model and Evaluate, which runs it on any scalar with no XML,
// no string look-up and no allocation), and its static check-cases are run.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "flightsim/daveml_program.hpp"
#include "flightsim/errors.hpp"

namespace flightsim::daveml {

// The most numbers a compiled model's tables and look-ups hold (64 MiB): values and breakpoints,
// a table counted once per distinct use (functions of one table on the same inputs share it; on
// other inputs each holds a copy). A single table has at most kMaxTablePoints points
// (tables.hpp); the F-16's aerodynamics holds 1,043 numbers.
inline constexpr std::size_t kMaxModelNumbers = std::size_t{1} << 23;

// Reads and compiles a .dml file. InputError "FILE:LINE: element: what" on anything it does not
// support or that is wrong (units, cycles, undefined variables, table sizes, breakpoints, values)
// or past a limit (the XML tree's in src/xml_tree.hpp, kMaxTablePoints, kMaxModelNumbers, a
// dependency chain of 2,000 variables); "FILE: ..." when the model does not fit in memory. No
// step recurses as deep as the file nests, so any file is safe on a thread's small stack.
Model LoadModel(const std::string& path);
// The same from text in memory; file_name is for messages.
Model ParseModel(std::string_view xml, const std::string& file_name);

// One static check-case: the output furthest from its expected value, relative to its
// tolerance.
struct ShotResult {
  std::string name;
  std::string worst_output;  // signalName
  double worst_error = 0.0;  // |computed - expected|, file units
  double tolerance = 0.0;    // of that output
  bool pass = true;          // every output within its tolerance
  std::string refusal;       // why the model could not be evaluated there (then pass = false)
};

// Runs every staticShot: inputs not given take their initialValue. A shot the model refuses to
// evaluate (a look-up at NaN or beyond a breakpoint set that may not be extrapolated) fails with
// the refusal, and the other shots still run.
std::vector<ShotResult> RunCheckCases(const Model& model);

// The SI factor of an S-119 units string (ft_s, slugft2, _rad, deg, pct, nd, ...): numerator
// and denominator split at '_', each a product of known units with integer powers; nothing when
// the string is not of that form or names a unit flightsim does not know.
std::optional<double> UnitsToSi(std::string_view units);

}  // namespace flightsim::daveml
