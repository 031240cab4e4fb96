// The root locus of one loop against its gain (notes ch. 7): the closed-loop poles of the loop
// L(s) = k L0(s) as the gain k in series with the controller runs over a range, tracked into
// branches, and the gain at which each branch crosses the imaginary axis (into the right
// half-plane: the gain that destabilises that mode). For the loop of loop.hpp, k multiplies
// the plant's control input (B, D of F(s)), which for a single loop is the same as multiplying
// J(s): only the product k J A F H W enters the characteristic equation 1 + k L0 = 0, and the
// compensator keeps its states at every k (also at k = 0, where kp = ki = kd = 0 would drop them).
#pragma once

#include <complex>
#include <string>
#include <vector>

#include "flightsim/loop.hpp"

namespace flightsim {

struct RootLocusCrossing {
  double gain = 0;       // k where the branch's real part is 0, to 1e-9 relative
  double frequency = 0;  // |Im| of the pole there, rad/s (0: a real pole through the origin)
  bool into_right_half_plane = true;  // with increasing k: left to right (or back, false)
};

struct RootLocusBranch {
  std::string mode;                          // the closed loop's name of the pole at gains[0]
  std::vector<std::complex<double>> poles;   // at each gain
  std::vector<RootLocusCrossing> crossings;  // increasing gain; on the upper root of a pair only
};

struct RootLocus {
  std::vector<double> gains;              // min_gain to max_gain, evenly spaced
  std::vector<RootLocusBranch> branches;  // one per closed-loop pole (a pair: two)
};

// The locus over `points` gains evenly spaced from min_gain to max_gain. Branches are tracked
// from one gain to the next by nearest poles (a greedy assignment, so where two poles meet, at a
// breakaway point, their branches may swap: a finer grid resolves it); a crossing is bracketed
// by a sign change of the branch's real part between neighbouring gains and refined by
// bisection on the gain (the pole nearest to the branch's interpolated position at each trial
// gain), so two crossings between the same neighbouring gains are missed; a pole on the axis at
// min_gain (within 1e-10 of max(1, |pole|): an integrator at k = 0) that leaves it is not a
// crossing. Throws InputError
// (naming the RootLocus arguments) for gains not finite, beyond kMaxLoopGain or not
// increasing, or points outside 2..kMaxRootLocusPoints; and as AnalyzeLoop for a bad design.
inline constexpr int kMaxRootLocusPoints = 100000;
RootLocus ComputeRootLocus(const LoopPlant& plant, const LoopDesign& design, double min_gain,
                           double max_gain, int points);

}  // namespace flightsim
