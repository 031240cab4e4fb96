// Modal analysis of the small-perturbation models (notes ch. 5): eigenvalues and eigenvectors
// of the longitudinal and lateral blocks, the figures of each mode in dimensional and in the
// notes' nondimensional time, named modes, the characteristic polynomials, and the free
// response by modal superposition. Eigen::EigenSolver lives in src/modes.cpp only.
#pragma once

#include <Eigen/Core>
#include <complex>
#include <optional>
#include <string>
#include <vector>

#include "flightsim/linear_model.hpp"

namespace flightsim {

enum class Block { kLongitudinal, kLateral };

// The figures of one root lambda = n + i omega in one time scale (s, or the notes' t̂), notes
// eqs. (5.4)-(5.8). Oscillatory figures (period, cycles, log decrement) are empty for a real
// root; time/cycles to half exist for n < 0, to double for n > 0. A neutral root (lambda = 0;
// the modes of a block take a root within round-off of 0 as exactly 0) has omega_n 0, zeta 0
// and none of the optional figures. Every figure is finite (one that would overflow is empty).
struct ModeFigures {
  std::complex<double> eigenvalue;
  double omega_n = 0;                  // |lambda|, eq. (5.5)
  double zeta = 0;                     // -n / omega_n, eq. (5.5); 0 for a neutral root
  std::optional<double> period;        // 2 pi / omega
  std::optional<double> time_to_half;  // ln 2 / |n|, eq. (5.6)
  std::optional<double> time_to_double;
  std::optional<double> cycles_to_half;  // t2 / T, eq. (5.7)
  std::optional<double> cycles_to_double;
  std::optional<double> log_decrement;  // -n T, eq. (5.8)
};
ModeFigures Figures(std::complex<double> lambda);

// One component of an eigenvector in the notes' nondimensional variables.
struct EigenvectorComponent {
  const char* state;  // u_hat, alpha, q_hat, theta | beta, p_hat, r_hat, phi, psi, y_E_hat
  std::complex<double> value;
  double magnitude() const { return std::abs(value); }
  double phase_deg() const;  // in (-180, 180]
};

struct Mode {
  std::string name;  // short_period, phugoid, roll, spiral, dutch_roll, or a descriptive name
  ModeFigures dimensional;     // time in s
  ModeFigures nondimensional;  // time in t̂ = 2 u0 t / c (longitudinal) or 2 u0 t / b (lateral)
  // Normalized as the notes' Tables 5.1-5.5: theta (longitudinal) or phi (lateral) has
  // magnitude 1 and phase 0 (if that component vanishes, the largest one does instead).
  // Longitudinal: u_hat = u/u0, alpha = w/u0, q_hat = q c/(2u0), theta. Lateral: beta = v/u0,
  // p_hat = p b/(2u0), r_hat = r b/(2u0), phi, psi, y_E_hat = (psi + beta)/lambda_hat (5.26).
  std::vector<EigenvectorComponent> eigenvector;
  // Where the trim couples the blocks a little (PairWithCoupledModel): the root of the coupled
  // model that this mode of its block becomes, 1/s. Empty where the blocks are decoupled.
  std::optional<std::complex<double>> coupled_eigenvalue;
};

// The modes of one block.
struct BlockModes {
  Block block = Block::kLongitudinal;
  // det(s I - A) of [u, w, q, theta] or [v, p, r, phi] (psi, the heading integrator, adds only
  // a root at 0 and is left out as in the notes' eq. 5.23): monic, highest power first, s in
  // 1/s; and the same in the nondimensional time of the block (eqs. 5.3, 5.23).
  Eigen::Matrix<double, 5, 1> characteristic_polynomial;
  Eigen::Matrix<double, 5, 1> characteristic_polynomial_nondimensional;
  // Complex pairs listed once (positive imaginary part), fastest mode first.
  std::vector<Mode> modes;
  // All four roots (1/s) and the right eigenvectors of the dimensional states (columns), and
  // the psi component of each (lateral), for the free response.
  Eigen::Vector4cd eigenvalues;
  Eigen::Matrix4cd eigenvectors;
  Eigen::RowVector4cd psi;
  double time_scale = 1;  // s per unit of nondimensional time: c/(2u0) or b/(2u0)
};

BlockModes LongitudinalModes(const LongitudinalModel& model, const ReferenceFlight& reference);
BlockModes LateralModes(const LateralModel& model, const ReferenceFlight& reference);

struct AircraftModes {
  BlockModes longitudinal;
  BlockModes lateral;
};
AircraftModes Modes(const LinearizedAircraft& linear);

// An aircraft that is not symmetric (a propeller's torque, P-factor and slipstream, a twin's
// one-sided engine-out, masses off the plane of symmetry) couples the blocks even in straight
// flight (LongitudinalLateralCoupling > 0). The blocks then stand for the aircraft as the
// notes' symmetric analysis does, and this says how well: each block root is paired with the
// nearest root of the coupled model [u, w, q, theta, v, p, r, phi] (the full A without the
// positions and psi, which the blocks leave out too) and each mode gets that root as its
// coupled_eigenvalue. Throws CoupledFlightError where the pairing is not one to one (two of
// the coupled roots nearest the same block root): the blocks' modes have merged or split, and
// are not the aircraft's. Needs linear.A_full.
void PairWithCoupledModel(const LinearizedAircraft& linear, AircraftModes& modes);

// Names `modes` of one block by their roots and eigenvector content, as the blocks' own modes
// are named (Tables 5.1-5.5): each mode's eigenvector lists the block's components by the names
// above (u_hat, alpha, theta | beta, p_hat, phi, psi; absent ones count as 0) and is normalized
// here as the tables are. A mode the rules leave unnamed keeps its name (e.g. empty). Used for
// the poles of a closed loop, whose plant part is a block's motion (loop.hpp).
void NameModes(Block block, std::vector<Mode>& modes);

// The mode named `name` in a block, or nullptr.
const Mode* FindMode(const BlockModes& modes, const std::string& name);

// Free response to an initial perturbation by modal superposition, notes eqs. (5.38)-(5.42):
// x(t) = sum_i k_i v_i exp(lambda_i t) with [v] k = x0 (5.40). States are perturbations in SI
// units and radians: longitudinal [u, w, q, theta], lateral [v, p, r, phi, psi].
struct FreeResponse {
  std::vector<double> t;                             // s
  std::vector<Eigen::Vector4d> longitudinal;         // [u, w, q, theta]
  std::vector<Eigen::Matrix<double, 5, 1>> lateral;  // [v, p, r, phi, psi]
};
// Throws InputError past kMaxFreeResponseSamples samples (duration x rate).
inline constexpr double kMaxFreeResponseSamples = 1e6;
FreeResponse ModalFreeResponse(const AircraftModes& modes, const Eigen::Vector4d& x0_longitudinal,
                               const Eigen::Matrix<double, 5, 1>& x0_lateral, double duration,
                               double rate);

}  // namespace flightsim
