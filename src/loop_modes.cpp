// The closed-loop poles named as modes (loop.hpp, ClosedLoopModeNames): participation factors
// from the left and right eigenvectors split each pole between plant and compensator, and the
// plant's part is named by the modal naming of modes.hpp.
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <string>

#include "flightsim/loop.hpp"
#include "flightsim/modes.hpp"

namespace flightsim {
namespace {

using Complex = std::complex<double>;

// An eigenvector of M for its eigenvalue lambda by inverse iteration: three solves with
// M - mu I, mu = lambda shifted by 1e-10 of the spectrum's scale (off the eigenvalue, so the
// matrix is not exactly singular; each solve multiplies the wanted component against the next
// eigenvalue's by |lambda_j - mu| / |lambda - mu|, about 1e10 for poles apart).
Eigen::VectorXcd EigenvectorOf(const Eigen::MatrixXd& M, Complex lambda, double scale) {
  const int n = static_cast<int>(M.rows());
  const Complex mu = lambda + Complex(1e-10, 0.7e-10) * scale;
  const Eigen::PartialPivLU<Eigen::MatrixXcd> lu(M.cast<Complex>() -
                                                 mu * Eigen::MatrixXcd::Identity(n, n));
  Eigen::VectorXcd v = Eigen::VectorXcd::Ones(n);
  for (int k = 0; k < 3; ++k) {
    v = lu.solve(v);
    const double norm = v.norm();
    if (!(norm > 0.0) || !std::isfinite(norm)) break;
    v /= norm;
  }
  return v;
}

bool IsIn(const std::string& name, std::initializer_list<const char*> names) {
  return std::any_of(names.begin(), names.end(), [&](const char* n) { return name == n; });
}

// The plant part of an eigenvector as a mode of the block `block`, in the component names of
// modes.hpp. Only the ratios of one component across modes and u_hat : alpha enter the naming,
// so the states' common scalings (1/u0, b/(2u0)) are left out.
Mode PlantMode(Block block, const std::vector<std::string>& states, const Eigen::VectorXcd& v,
               Complex lambda) {
  auto component = [&](const char* name) {
    const auto it = std::find(states.begin(), states.end(), name);
    return it == states.end() ? Complex(0.0) : v(it - states.begin());
  };
  Mode m;
  m.dimensional.eigenvalue = lambda;
  if (block == Block::kLongitudinal) {
    m.eigenvector = {{"u_hat", component("u")},
                     {"alpha", component("w")},
                     {"q_hat", component("q")},
                     {"theta", component("theta")}};
  } else {
    const bool has_psi = std::find(states.begin(), states.end(), "psi") != states.end();
    const Complex psi = has_psi                ? component("psi")
                        : std::abs(lambda) > 0 ? component("r") / lambda
                                               : Complex(0.0);
    m.eigenvector = {{"beta", component("v")},
                     {"p_hat", component("p")},
                     {"r_hat", component("r")},
                     {"phi", component("phi")},
                     {"psi", psi}};
  }
  return m;
}

}  // namespace

std::vector<std::string> ClosedLoopModeNames(const ClosedLoop& loop,
                                             const std::vector<Complex>& poles) {
  const int n = static_cast<int>(loop.A.rows()), np = loop.plant_states;
  const std::vector<std::string> plant(loop.states.begin(), loop.states.begin() + np);
  const bool longitudinal = std::any_of(plant.begin(), plant.end(), [](const std::string& s) {
    return IsIn(s, {"u", "w", "q", "theta"});
  });
  const bool lateral = std::any_of(plant.begin(), plant.end(), [](const std::string& s) {
    return IsIn(s, {"v", "p", "r", "phi", "psi"});
  });
  const Block block = longitudinal ? Block::kLongitudinal : Block::kLateral;
  double scale = 1.0;
  for (const Complex& p : poles) scale = std::max(scale, std::abs(p));

  std::vector<std::string> names(poles.size());
  std::vector<Mode> plant_modes;
  std::vector<std::size_t> plant_pole;  // the index in `poles` of each of plant_modes
  for (std::size_t i = 0; i < poles.size(); ++i) {
    if (poles[i].imag() < 0.0) continue;  // named after its upper partner below
    const Eigen::VectorXcd v = EigenvectorOf(loop.A, poles[i], scale);
    const Eigen::VectorXcd w = EigenvectorOf(loop.A.transpose(), poles[i], scale);
    const Eigen::VectorXd participation = v.cwiseProduct(w).cwiseAbs();
    const double total = participation.sum();
    if (np == n || (np > 0 && participation.head(np).sum() > 0.5 * total)) {
      if (longitudinal != lateral) {
        plant_modes.push_back(PlantMode(block, plant, v, poles[i]));
        plant_pole.push_back(i);
      } else {
        names[i] = "plant";
      }
    } else {
      Eigen::Index k = 0;
      participation.tail(n - np).maxCoeff(&k);
      names[i] = loop.states[static_cast<std::size_t>(np + k)];
    }
  }
  NameModes(block, plant_modes);
  const std::string prefix = longitudinal ? "longitudinal_" : "lateral_";
  for (std::size_t j = 0; j < plant_modes.size(); ++j) {
    const std::string& name = plant_modes[j].name;
    const bool pair = poles[plant_pole[j]].imag() > 0.0;
    names[plant_pole[j]] = !name.empty() ? name : prefix + (pair ? "oscillation" : "real");
  }
  for (std::size_t i = 0; i < poles.size(); ++i) {
    if (poles[i].imag() >= 0.0) continue;
    std::size_t best = i;
    for (std::size_t j = 0; j < poles.size(); ++j)
      if (poles[j].imag() >= 0.0 && (best == i || std::abs(poles[j] - std::conj(poles[i])) <
                                                      std::abs(poles[best] - std::conj(poles[i]))))
        best = j;
    names[i] = names[best];
  }
  return names;
}

}  // namespace flightsim
