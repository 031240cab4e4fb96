// Closed-loop poles followed along a gain (pole_continuation.hpp).
#include "pole_continuation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace flightsim::detail {
namespace {

using Complex = std::complex<double>;

std::vector<Complex> Follow(const PolesAtGain& poles, double k0, const std::vector<Complex>& p0,
                            double k1, const OnPiece& on_piece, int depth) {
  const std::vector<Complex> p1 = TrackPoles(p0, poles(k1));
  double scale = 1.0;
  for (const Complex& p : p0) scale = std::max(scale, std::abs(p));
  bool resolved = true;
  for (std::size_t b = 0; b < p0.size() && resolved; ++b) {
    double nearest = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < p0.size(); ++j)
      if (j != b) nearest = std::min(nearest, std::abs(p0[j] - p0[b]));
    resolved = std::abs(p1[b] - p0[b]) <= nearest / 3.0 + 1e-9 * scale;
  }
  if (resolved || depth >= 10) {
    on_piece(k0, p0, k1, p1);
    return p1;
  }
  const double km = 0.5 * (k0 + k1);
  const std::vector<Complex> pm = Follow(poles, k0, p0, km, on_piece, depth + 1);
  return Follow(poles, km, pm, k1, on_piece, depth + 1);
}

}  // namespace

std::vector<Complex> TrackPoles(const std::vector<Complex>& previous, std::vector<Complex> next) {
  std::vector<Complex> ordered;
  for (const Complex& p : previous) {
    std::size_t best = 0;
    for (std::size_t j = 1; j < next.size(); ++j)
      if (std::abs(next[j] - p) < std::abs(next[best] - p)) best = j;
    ordered.push_back(next[best]);
    next.erase(next.begin() + static_cast<std::ptrdiff_t>(best));
  }
  return ordered;
}

std::vector<Complex> FollowPoles(const PolesAtGain& poles, double k0,
                                 const std::vector<Complex>& p0, double k1,
                                 const OnPiece& on_piece) {
  return Follow(poles, k0, p0, k1, on_piece, 0);
}

std::vector<std::string> NamesByContinuation(const PolesAtGain& poles,
                                             const std::vector<Complex>& p0,
                                             const std::vector<std::string>& names0, double k,
                                             const std::vector<Complex>& at) {
  const std::vector<Complex> pk =
      k == 0.0 ? p0
               : FollowPoles(poles, 0.0, p0, k, [](double, const auto&, double, const auto&) {});
  std::vector<std::string> names(at.size());
  for (std::size_t i = 0; i < at.size(); ++i) {
    std::size_t best = 0;
    for (std::size_t j = 1; j < pk.size(); ++j)
      if (std::abs(pk[j] - at[i]) < std::abs(pk[best] - at[i])) best = j;
    names[i] = names0[best];
  }
  for (std::size_t i = 0; i < at.size(); ++i) {
    if (at[i].imag() >= 0.0) continue;
    for (std::size_t j = 0; j < at.size(); ++j)
      if (at[j] == std::conj(at[i])) names[i] = names[j];
  }
  return names;
}

}  // namespace flightsim::detail
