// y of a sampled linear response at any time, for comparing it with a nonlinear run's samples.
#pragma once

#include <algorithm>

#include "flightsim/linear_response.hpp"

namespace flightsim::testing {

// y(t) interpolated linearly between the samples of `r` (its first value before them, its last
// after them).
inline double ResponseAt(const TimeResponse& r, double t) {
  const std::size_t j = std::min<std::size_t>(
      std::upper_bound(r.t.begin(), r.t.end(), t) - r.t.begin(), r.t.size() - 1);
  if (j == 0) return r.y.front();
  const double s = (t - r.t[j - 1]) / (r.t[j] - r.t[j - 1]);
  return r.y[j - 1] + s * (r.y[j] - r.y[j - 1]);
}

}  // namespace flightsim::testing
