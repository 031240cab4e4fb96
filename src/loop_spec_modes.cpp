// The closed-loop poles of a loop spec named as modes: each pole followed along the gain k
// that scales every controller gain, from the open loop (k = 0: the plant's modes of modes.hpp,
// the compensator's states) to the design (k = 1), as the one loop's poles (root_locus.hpp);
// where a gain on the way makes an algebraic loop, each eigenvector of the closed loop in the
// open-loop modal coordinates, named after the coordinate with the largest share.
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <map>

#include "flightsim/errors.hpp"
#include "flightsim/loop_spec.hpp"
#include "flightsim/modes.hpp"
#include "pole_continuation.hpp"

namespace flightsim {
namespace {

using Complex = std::complex<double>;

// The name of the mode of `modes` whose root is lambda or its conjugate.
std::string ModeName(const BlockModes& modes, Complex lambda) {
  const Mode* best = nullptr;
  double distance = 0;
  for (const Mode& m : modes.modes) {
    const Complex e = m.dimensional.eigenvalue;
    const double d = std::min(std::abs(e - lambda), std::abs(std::conj(e) - lambda));
    if (!best || d < distance) best = &m, distance = d;
  }
  return best ? best->name : "plant";
}

// The open-loop modal matrix and the names of its coordinates: block diagonal in the plant's
// blocks (each column a mode), identity on the compensator's states (each its own mode).
struct OpenLoopModes {
  Eigen::MatrixXcd V;
  std::vector<std::string> names;
  std::vector<Complex> eigenvalues;  // of each plant coordinate (the compensator's: unused)
};

OpenLoopModes ModesOf(const LinearizedAircraft& model, const SpecPlant& plant,
                      const SpecClosedLoop& loop) {
  const int n = static_cast<int>(loop.A.rows()), np = loop.num_plant_states;
  OpenLoopModes o{Eigen::MatrixXcd::Identity(n, n),
                  std::vector<std::string>(loop.states.begin(), loop.states.end()),
                  std::vector<Complex>(n, Complex(0.0))};
  if (plant.longitudinal >= 0) {
    const BlockModes m = LongitudinalModes(model.longitudinal, model.reference);
    o.V.block(plant.longitudinal, plant.longitudinal, 4, 4) = m.eigenvectors;
    for (int k = 0; k < 4; ++k) {
      o.names[plant.longitudinal + k] = ModeName(m, m.eigenvalues(k));
      o.eigenvalues[plant.longitudinal + k] = m.eigenvalues(k);
    }
  }
  if (plant.lateral >= 0) {
    const BlockModes m = LateralModes(model.lateral, model.reference);
    o.V.block(plant.lateral, plant.lateral, 4, 4) = m.eigenvectors;
    for (int k = 0; k < 4; ++k) {
      o.names[plant.lateral + k] = ModeName(m, m.eigenvalues(k));
      o.eigenvalues[plant.lateral + k] = m.eigenvalues(k);
    }
    if (plant.lateral + 4 < np) {  // psi: the heading integrator, its own mode at 0
      o.V.block(plant.lateral + 4, plant.lateral, 1, 4) = m.psi;
      o.names[plant.lateral + 4] = "heading";
    }
  }
  return o;
}

// Each pole named after the open-loop coordinate with the largest share of its eigenvector (a
// pole whose eigenvector is largest in a compensator state: that state's).
std::vector<NamedPole> NamesByShare(const OpenLoopModes& open, const SpecClosedLoop& loop) {
  const int n = static_cast<int>(loop.A.rows()), np = loop.num_plant_states;
  const Eigen::PartialPivLU<Eigen::MatrixXcd> modal(open.V);
  const Eigen::EigenSolver<Eigen::MatrixXd> eigen(loop.A, true);
  std::vector<NamedPole> poles;
  for (int k = 0; k < n; ++k) {
    const Eigen::VectorXcd v = eigen.eigenvectors().col(k);
    Eigen::Index top = 0;
    v.cwiseAbs().maxCoeff(&top);
    if (top >= np) {
      poles.push_back({eigen.eigenvalues()(k), open.names[top]});
      continue;
    }
    const Eigen::VectorXcd xi = modal.solve(v);
    std::map<std::string, double> share;
    for (int i = 0; i < np; ++i) share[open.names[i]] += std::abs(xi(i));
    const auto best =
        std::max_element(share.begin(), share.end(),
                         [](const auto& a, const auto& b) { return a.second < b.second; });
    poles.push_back({eigen.eigenvalues()(k), best->first});
  }
  return poles;
}

// The open loop's poles p0 (k = 0: every controller gain 0, the plant and the compensator
// apart) named: the plant's poles are its modes' roots, the compensator's its states' own roots
// (the compensator's block of A(0) is lower triangular: each lag and washout is driven by the
// ones before it, the elements' integrals and derivative filters are diagonal), each pole of p0
// taking the nearest root not yet taken.
std::vector<std::string> OpenLoopNames(const OpenLoopModes& open, const SpecClosedLoop& at_zero,
                                       const std::vector<Complex>& p0) {
  std::vector<Complex> roots = open.eigenvalues;
  for (int i = at_zero.num_plant_states; i < static_cast<int>(roots.size()); ++i)
    roots[i] = at_zero.A(i, i);
  std::vector<bool> taken(roots.size(), false);
  std::vector<std::string> names;
  for (const Complex& p : p0) {
    std::size_t best = roots.size();
    for (std::size_t j = 0; j < roots.size(); ++j)
      if (!taken[j] && (best == roots.size() || std::abs(roots[j] - p) < std::abs(roots[best] - p)))
        best = j;
    taken[best] = true;
    names.push_back(open.names[best]);
  }
  return names;
}

// The spec's closed loop with every controller gain scaled by k: k in series with J, at the
// plant's control input (B, E), so the compensator keeps its states at k = 0.
SpecClosedLoop ClosedAtGain(const SpecPlant& plant, const LoopSpec& spec, double k) {
  SpecPlant scaled = plant;
  scaled.B *= k;
  scaled.E *= k;
  return MakeSpecClosedLoop(scaled, spec);
}

}  // namespace

std::vector<NamedPole> NamePoles(const LinearizedAircraft& model, const SpecPlant& plant,
                                 const LoopSpec& spec, const SpecClosedLoop& loop) {
  const OpenLoopModes open = ModesOf(model, plant, loop);
  std::vector<NamedPole> named;
  try {
    const SpecClosedLoop at_zero = ClosedAtGain(plant, spec, 0.0);
    const std::vector<Complex> p0 = PolesOf(at_zero.A), poles = PolesOf(loop.A);
    const std::vector<std::string> names = detail::NamesByContinuation(
        [&](double k) { return PolesOf(ClosedAtGain(plant, spec, k).A); }, p0,
        OpenLoopNames(open, at_zero, p0), 1.0, poles);
    for (std::size_t i = 0; i < poles.size(); ++i) named.push_back({poles[i], names[i]});
  } catch (const InputError&) {
    // A gain on the way at which the plant's and the controller's feedthrough make an algebraic
    // loop (I - k E J H singular): no path from 0; each pole named by its own eigenvector.
    named = NamesByShare(open, loop);
  }
  // Slowest-decaying first, then by frequency, as a table reads them.
  std::sort(named.begin(), named.end(), [](const NamedPole& a, const NamedPole& b) {
    if (a.pole.real() != b.pole.real()) return a.pole.real() > b.pole.real();
    return a.pole.imag() > b.pole.imag();
  });
  return named;
}

}  // namespace flightsim
