// Tables print round-off as 0 (issue 12): a value below 1e-12 of its row's (or group's) scale.
#pragma once

#include <cmath>

namespace flightsim::cli {

// Below this fraction of the scale of the numbers beside it a table entry is round-off: exact
// zeros come out of the arithmetic ~1e-16 of it, and the central differences' noise is ~1e-10.
inline constexpr double kRoundOff = 1e-12;

// `v`, or 0 where it is round-off beside `scale` (the largest magnitude it is printed with).
inline double WithoutRoundOff(double v, double scale) {
  return std::abs(v) < kRoundOff * scale ? 0.0 : v;
}

}  // namespace flightsim::cli
