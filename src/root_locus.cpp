// The root locus against the loop gain (root_locus.hpp): closed loops of the scaled plant,
// branches tracked by nearest poles (pole_continuation.hpp), crossings of the imaginary axis
// refined by bisection.
#include "flightsim/root_locus.hpp"

#include <algorithm>
#include <cmath>

#include "flightsim/errors.hpp"
#include "flightsim/types.hpp"
#include "pole_continuation.hpp"

namespace flightsim {
namespace {

using Complex = std::complex<double>;

struct LoopAtGain {
  const LoopPlant& plant;
  const Compensator& compensator;

  ClosedLoop Closed(double k) const {
    LoopPlant scaled = plant;
    scaled.block.B *= k;  // k in series with the controller: L = k L0
    scaled.block.D *= k;
    return MakeClosedLoop(scaled, compensator);
  }
  std::vector<Complex> Poles(double k) const { return PolesOf(Closed(k).A); }
  detail::PolesAtGain AsFunction() const {
    return [this](double k) { return Poles(k); };
  }
};

Complex Nearest(const std::vector<Complex>& poles, Complex target) {
  Complex best = poles.front();
  for (const Complex& p : poles)
    if (std::abs(p - target) < std::abs(best - target)) best = p;
  return best;
}

// The gain in [k0, k1] where the branch from p0 (at k0) to p1 (at k1) has real part 0, by
// bisection to 1e-9 relative in k (at most 200 halvings: a crossing at k = 0 has no relative
// scale); the pole followed at a trial gain is the one nearest to the branch's linear
// interpolation between the bracket's ends.
RootLocusCrossing Refine(const LoopAtGain& loop, double k0, Complex p0, double k1, Complex p1) {
  const bool rising = p0.real() < 0.0;
  for (int i = 0; i < 200 && k1 - k0 > 1e-9 * std::max(std::abs(k0), std::abs(k1)); ++i) {
    const double km = 0.5 * (k0 + k1);
    const Complex pm = Nearest(loop.Poles(km), 0.5 * (p0 + p1));
    if ((pm.real() < 0.0) == rising) {
      k0 = km, p0 = pm;
    } else {
      k1 = km, p1 = pm;
    }
  }
  const double t = p1.real() == p0.real() ? 0.5 : -p0.real() / (p1.real() - p0.real());
  return {k0 + t * (k1 - k0), std::abs((p0 + t * (p1 - p0)).imag()), rising};
}

// The names of the poles `at` (in their order) of the loop at gain k, followed from k = 0,
// where the plant and the compensator are apart and ClosedLoopModeNames names each pole by its
// own eigenvector.
std::vector<std::string> NamesByContinuation(const LoopAtGain& loop, double k,
                                             const std::vector<Complex>& at) {
  const ClosedLoop open = loop.Closed(0.0);
  const std::vector<Complex> p0 = PolesOf(open.A);
  return detail::NamesByContinuation(loop.AsFunction(), p0, ClosedLoopModeNames(open, p0), k, at);
}

}  // namespace

std::vector<std::string> ClosedLoopModeNamesAt(const LoopPlant& plant,
                                               const Compensator& compensator, double gain,
                                               const std::vector<Complex>& poles) {
  const LoopAtGain loop{plant, compensator};
  try {
    return NamesByContinuation(loop, gain, poles);
  } catch (const InputError&) {
    // A gain on the way at which plant and controller feedthrough make an algebraic loop
    // (1 - k D_F D_J = 0): no path from 0; the poles are named by their own eigenvectors.
    return ClosedLoopModeNames(loop.Closed(gain), poles);
  }
}

RootLocus ComputeRootLocus(const LoopPlant& plant, const LoopDesign& design, double min_gain,
                           double max_gain, int points) {
  for (double k : {min_gain, max_gain})
    if (!std::isfinite(k) || std::abs(k) > kMaxLoopGain)
      throw InputError("ComputeRootLocus(min_gain, max_gain): must be finite and within +-" +
                       FormatNumber(kMaxLoopGain) + ", got " + FormatNumber(k, kMaxLoopGain));
  if (!(min_gain < max_gain))
    throw InputError("ComputeRootLocus(min_gain, max_gain): needs min_gain < max_gain, got " +
                     FormatNumber(min_gain) + " and " + FormatNumber(max_gain));
  if (points < 2 || points > kMaxRootLocusPoints)
    throw InputError("ComputeRootLocus(points): must be 2 to " +
                     std::to_string(kMaxRootLocusPoints) + ", got " + std::to_string(points));
  const Compensator compensator = MakeCompensator(design);
  const LoopAtGain loop{plant, compensator};
  const detail::PolesAtGain poles_at = loop.AsFunction();

  RootLocus locus;
  for (int i = 0; i < points; ++i)
    locus.gains.push_back(i + 1 == points ? max_gain
                                          : min_gain + (max_gain - min_gain) * i / (points - 1));
  std::vector<Complex> previous = loop.Poles(min_gain);
  const std::vector<std::string> names = NamesByContinuation(loop, min_gain, previous);
  for (std::size_t b = 0; b < previous.size(); ++b)
    locus.branches.push_back({names[b], {previous[b]}, {}});
  auto crossings = [&](double k0, const std::vector<Complex>& p0, double k1,
                       const std::vector<Complex>& p1) {
    for (std::size_t b = 0; b < p0.size(); ++b) {
      if ((p0[b].real() < 0.0) == (p1[b].real() < 0.0)) continue;
      // A pole that starts on the axis (an integrator at k = 0) leaves it: no crossing.
      if (k0 == min_gain && std::abs(p0[b].real()) <= 1e-10 * std::max(1.0, std::abs(p0[b])))
        continue;
      // A pair crosses on both its roots at one gain: listed on the upper one.
      if (p0[b].imag() + p1[b].imag() >= 0.0)
        locus.branches[b].crossings.push_back(Refine(loop, k0, p0[b], k1, p1[b]));
    }
  };
  for (int i = 1; i < points; ++i) {
    previous =
        detail::FollowPoles(poles_at, locus.gains[i - 1], previous, locus.gains[i], crossings);
    for (std::size_t b = 0; b < previous.size(); ++b)
      locus.branches[b].poles.push_back(previous[b]);
  }
  return locus;
}

}  // namespace flightsim
