// The output rate from the fastest mode (sampling.hpp).
#include "flightsim/sampling.hpp"

#include <algorithm>
#include <cmath>

#include "flightsim/modes.hpp"
#include "flightsim/types.hpp"

namespace flightsim {

SampleRate RateForFastestMode(const LinearizedAircraft& model) {
  const AircraftModes modes = Modes(model);
  double largest = 0;
  for (const BlockModes* block : {&modes.longitudinal, &modes.lateral})
    for (const Mode& m : block->modes)
      largest = std::max(largest, std::abs(m.dimensional.eigenvalue));
  SampleRate out;
  for (const BlockModes* block : {&modes.longitudinal, &modes.lateral})
    for (const Mode& m : block->modes) {
      const std::complex<double> l = m.dimensional.eigenvalue;
      if (!(std::abs(l) > 1e-6 * largest)) continue;  // neutral (heading, altitude); also nan
      auto consider = [&](double time, bool period) {
        if (std::isfinite(time) && time > 0 && (out.time == 0 || time < out.time)) {
          out.time = time;
          out.period = period;
          out.eigenvalue = l;
          out.mode = m.name;
        }
      };
      if (l.real() != 0) consider(1 / std::abs(l.real()), false);
      if (l.imag() != 0) consider(2 * kPi / std::abs(l.imag()), true);
    }
  if (out.time == 0) return out;
  const double wanted = std::ceil(kSamplesPerFastestTime / out.time);
  out.capped = wanted > kMaxAutomaticRate;
  out.rate = std::clamp(wanted, kMinAutomaticRate, kMaxAutomaticRate);
  return out;
}

}  // namespace flightsim
