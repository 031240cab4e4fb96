// The closed-loop poles of a loop spec named as modes: each eigenvector of the closed loop in
// the open-loop modal coordinates (the plant modes of modes.hpp, the compensator's states),
// named after the coordinate with the largest share.
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <map>

#include "flightsim/loop_spec.hpp"
#include "flightsim/modes.hpp"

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

}  // namespace

std::vector<NamedPole> NamePoles(const LinearizedAircraft& model, const SpecPlant& plant,
                                 const SpecClosedLoop& loop) {
  const int n = static_cast<int>(loop.A.rows()), np = loop.num_plant_states;
  // The open-loop modal matrix: block diagonal in the plant's blocks, identity on the
  // compensator's states (each is its own mode: lags and filters are diagonal, integrals 0).
  Eigen::MatrixXcd V = Eigen::MatrixXcd::Identity(n, n);
  std::vector<std::string> names(loop.states.begin(), loop.states.end());
  if (plant.longitudinal >= 0) {
    const BlockModes m = LongitudinalModes(model.longitudinal, model.reference);
    V.block(plant.longitudinal, plant.longitudinal, 4, 4) = m.eigenvectors;
    for (int k = 0; k < 4; ++k) names[plant.longitudinal + k] = ModeName(m, m.eigenvalues(k));
  }
  if (plant.lateral >= 0) {
    const BlockModes m = LateralModes(model.lateral, model.reference);
    V.block(plant.lateral, plant.lateral, 4, 4) = m.eigenvectors;
    for (int k = 0; k < 4; ++k) names[plant.lateral + k] = ModeName(m, m.eigenvalues(k));
    if (plant.lateral + 4 < np) {  // psi: the heading integrator, its own mode at 0
      V.block(plant.lateral + 4, plant.lateral, 1, 4) = m.psi;
      names[plant.lateral + 4] = "heading";
    }
  }
  const Eigen::PartialPivLU<Eigen::MatrixXcd> modal(V);
  const Eigen::EigenSolver<Eigen::MatrixXd> eigen(loop.A, true);
  std::vector<NamedPole> poles;
  for (int k = 0; k < n; ++k) {
    const Eigen::VectorXcd v = eigen.eigenvectors().col(k);
    // A pole whose eigenvector lies mostly in the compensator (its largest component there) is
    // that compensator state's; otherwise the plant mode with the largest modal share.
    Eigen::Index top = 0;
    v.cwiseAbs().maxCoeff(&top);
    if (top >= np) {
      poles.push_back({eigen.eigenvalues()(k), names[top]});
      continue;
    }
    const Eigen::VectorXcd xi = modal.solve(v);
    std::map<std::string, double> share;
    for (int i = 0; i < np; ++i) share[names[i]] += std::abs(xi(i));
    const auto best =
        std::max_element(share.begin(), share.end(),
                         [](const auto& a, const auto& b) { return a.second < b.second; });
    poles.push_back({eigen.eigenvalues()(k), best->first});
  }
  // Slowest-decaying first, then by frequency, as a table reads them.
  std::sort(poles.begin(), poles.end(), [](const NamedPole& a, const NamedPole& b) {
    if (a.pole.real() != b.pole.real()) return a.pole.real() > b.pole.real();
    return a.pole.imag() > b.pole.imag();
  });
  return poles;
}

}  // namespace flightsim
