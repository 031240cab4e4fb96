// The output rate of a time response that shows its fastest mode (issue 12 item 7): at least
// kSamplesPerFastestTime samples in the shortest time constant or period of the linearization,
// so the roll mode of a fighter or a stiff short period is drawn as a curve, not a few corners.
#pragma once

#include <complex>
#include <string>

#include "flightsim/linear_model.hpp"

namespace flightsim {

inline constexpr double kSamplesPerFastestTime = 20;
// The rate is never below the former fixed default (a slow transport keeps its 10 Hz) and never
// above 1000 Hz: a 60 s run is then 60,001 rows (~15 MB of CSV), and a mode faster than 20 ms
// (an actuator, not a rigid-body mode of any aircraft file) is still shown by 20 samples.
inline constexpr double kMinAutomaticRate = 10, kMaxAutomaticRate = 1000;  // Hz

struct SampleRate {
  double rate = kMinAutomaticRate;  // Hz, a whole number
  double time = 0;                  // s, the shortest time constant or period (0: none)
  bool period = false;              // `time` is a period 2 pi / |Im lambda|, not 1 / |Re lambda|
  std::complex<double> eigenvalue;  // 1/s, the eigenvalue `time` belongs to
  bool capped = false;              // kSamplesPerFastestTime / time was above the cap
  std::string mode;                 // its name (Modes: roll, short_period, ...)
};

// The rate for `model`: over the named modes of its longitudinal and lateral blocks (Modes),
// the shortest of every time constant 1 / |Re lambda| and period 2 pi / |Im lambda|;
// eigenvalues under 1e-6 of the largest |lambda| are neutral and give none. The rate is
// kSamplesPerFastestTime / time rounded up to a whole Hz, within [kMinAutomaticRate,
// kMaxAutomaticRate].
SampleRate RateForFastestMode(const LinearizedAircraft& model);

}  // namespace flightsim
