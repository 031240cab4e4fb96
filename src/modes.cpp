// Eigen-analysis of the longitudinal and lateral blocks (notes ch. 5). The one translation unit
// that instantiates Eigen::EigenSolver (slow to compile; see build-notes).
#include "flightsim/modes.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "flightsim/errors.hpp"
#include "flightsim/format.hpp"
#include "flightsim/linearize.hpp"

namespace flightsim {

namespace {

constexpr double kLn2 = 0.69314718055994530942;
// Relative bound of a neutral root, |lambda| <= kNeutralRoot ||A||_inf: 64 eps (4x4 QR
// iteration, a few dozen rotations each of round-off eps).
constexpr double kNeutralRoot = 64.0 * std::numeric_limits<double>::epsilon();

// det(s I - A) by the Faddeev-LeVerrier recursion: exact in exact arithmetic, and for a 4x4
// only a few matrix products. Highest power first, monic.
Eigen::Matrix<double, 5, 1> CharacteristicPolynomial(const Eigen::Matrix4d& A) {
  Eigen::Matrix<double, 5, 1> c;
  c[0] = 1.0;
  Eigen::Matrix4d M = Eigen::Matrix4d::Zero();
  for (int k = 1; k <= 4; ++k) {
    M = A * M + c[k - 1] * Eigen::Matrix4d::Identity();
    c[k] = -(A * M).trace() / k;
  }
  return c;
}

// The same polynomial in nondimensional time: lambda = lambda_hat / tau, so a_k -> a_k tau^k.
Eigen::Matrix<double, 5, 1> Nondimensional(const Eigen::Matrix<double, 5, 1>& c, double tau) {
  Eigen::Matrix<double, 5, 1> out;
  double scale = 1.0;
  for (int k = 0; k < 5; ++k, scale *= tau) out[k] = c[k] * scale;
  return out;
}

// Normalizes as the notes print the tables: component `index` magnitude 1, phase 0; if it is
// (numerically) absent, the largest component instead.
void Normalize(std::vector<EigenvectorComponent>& v, int index) {
  double largest = 0;
  int largest_index = 0;
  for (int i = 0; i < static_cast<int>(v.size()); ++i) {
    if (v[i].magnitude() > largest) {
      largest = v[i].magnitude();
      largest_index = i;
    }
  }
  const int pivot = v[index].magnitude() > 1e-9 * largest ? index : largest_index;
  const std::complex<double> divisor = v[pivot].value;
  for (EigenvectorComponent& c : v) c.value /= divisor;
  v[pivot].value = 1.0;  // exactly
}

struct Decomposition {
  Eigen::Vector4cd lambda;
  Eigen::Matrix4cd vectors;
};

Decomposition Decompose(const Eigen::Matrix4d& A) {
  Eigen::EigenSolver<Eigen::Matrix4d> solver(A, true);
  if (solver.info() != Eigen::Success)
    throw NoSolutionError("modes: the eigenvalue iteration did not converge");
  return {solver.eigenvalues(), solver.eigenvectors()};
}

// The indices of the roots to list: one per complex pair (positive imaginary part) and every
// real root. EigenSolver returns exact conjugate pairs and exactly real roots (real Schur form).
std::vector<int> ListedRoots(const Eigen::Vector4cd& lambda) {
  std::vector<int> listed;
  for (int i = 0; i < 4; ++i)
    if (lambda[i].imag() >= 0.0) listed.push_back(i);
  std::sort(listed.begin(), listed.end(),
            [&](int a, int b) { return std::abs(lambda[a]) > std::abs(lambda[b]); });
  return listed;
}

bool IsPair(const Mode& m) { return m.dimensional.eigenvalue.imag() > 0.0; }

double Component(const Mode& m, const char* state) {
  for (const EigenvectorComponent& c : m.eigenvector)
    if (std::string(c.state) == state) return c.magnitude();
  return 0.0;
}

// Longitudinal names by content (Tables 5.1, 5.2): the short period has small u_hat and
// alpha ~ theta, the phugoid large u_hat and small alpha. Two pairs: the one with more speed
// content relative to alpha is the phugoid. A single pair or a real root is named by its own
// content; real roots get the suffix "_real" (e.g. a short period split by a far-aft CG).
void NameLongitudinal(std::vector<Mode>& modes) {
  auto speed_content = [](const Mode& m) {
    const double u = Component(m, "u_hat"), a = Component(m, "alpha");
    return u / (u + a + 1e-300);
  };
  std::vector<Mode*> pairs;
  for (Mode& m : modes) {
    if (IsPair(m)) {
      pairs.push_back(&m);
      m.name = speed_content(m) > 0.5 ? "phugoid" : "short_period";
    } else {
      m.name = speed_content(m) > 0.5 ? "phugoid_real" : "short_period_real";
    }
  }
  if (pairs.size() == 2) {
    const bool first_is_phugoid = speed_content(*pairs[0]) > speed_content(*pairs[1]);
    pairs[0]->name = first_is_phugoid ? "phugoid" : "short_period";
    pairs[1]->name = first_is_phugoid ? "short_period" : "phugoid";
  }
}

// Lateral names by roots and content (Tables 5.3-5.5, phi-normalized vectors): the Dutch roll
// is the oscillation with sideslip content, the spiral the real root with heading content
// (|psi| >> |phi|), the roll the real root dominated by p_hat/phi. Two pairs: the one with less
// sideslip is roll and spiral merged, `roll_spiral_oscillation` (the "lateral phugoid"). Four
// real roots: spiral by heading, then the two with most sideslip are a split Dutch roll
// (`dutch_roll_real`), the last is the roll. An unstable spiral is still the spiral.
void NameLateral(std::vector<Mode>& modes) {
  std::vector<Mode*> pairs, reals;
  for (Mode& m : modes) (IsPair(m) ? pairs : reals).push_back(&m);
  auto by = [](const char* state, bool descending) {
    return [state, descending](const Mode* a, const Mode* b) {
      return descending ? Component(*a, state) > Component(*b, state)
                        : Component(*a, state) < Component(*b, state);
    };
  };
  std::sort(pairs.begin(), pairs.end(), by("beta", true));
  if (!pairs.empty()) pairs[0]->name = "dutch_roll";
  if (pairs.size() == 2) pairs[1]->name = "roll_spiral_oscillation";
  std::sort(reals.begin(), reals.end(), by("psi", true));
  if (!reals.empty()) reals[0]->name = "spiral";
  if (reals.size() == 2) reals[1]->name = "roll";
  if (reals.size() == 4) {
    std::sort(reals.begin() + 1, reals.end(), by("beta", true));
    reals[1]->name = reals[2]->name = "dutch_roll_real";
    reals[3]->name = "roll";
  }
}

struct BlockSpec {
  Block block;
  const char* names[4];
  Eigen::Vector4d scale;  // dimensional state -> notes' nondimensional variable
  int normalize_index;
  double tau;  // s per unit of nondimensional time
};

BlockModes Analyse(const Eigen::Matrix4d& A, const BlockSpec& spec,
                   const Eigen::RowVector4d* psi_row) {
  BlockModes out;
  out.block = spec.block;
  out.time_scale = spec.tau;
  out.characteristic_polynomial = CharacteristicPolynomial(A);
  out.characteristic_polynomial_nondimensional =
      Nondimensional(out.characteristic_polynomial, spec.tau);
  Decomposition d = Decompose(A);
  // A root within round-off of 0 is a neutral root, exactly 0: the Hessenberg QR iteration's
  // backward error is a small multiple of eps ||A||, so a computed |lambda| below
  // kNeutralRoot ||A|| is indistinguishable from 0 (and its figures 1/|lambda| would be noise).
  const double bound = kNeutralRoot * A.cwiseAbs().rowwise().sum().maxCoeff();
  for (int i = 0; i < 4; ++i)
    if (std::abs(d.lambda[i]) <= bound) d.lambda[i] = 0.0;
  out.eigenvalues = d.lambda;
  out.eigenvectors = d.vectors;
  out.psi.setZero();
  for (int i = 0; i < 4; ++i) {
    // psi_dot = A_psi x, so along a mode psi = A_psi v / lambda (a root at 0 has none).
    if (psi_row && std::abs(d.lambda[i]) > 0.0)
      out.psi[i] = (psi_row->cast<std::complex<double>>() * d.vectors.col(i))(0) / d.lambda[i];
  }
  for (int i : ListedRoots(d.lambda)) {
    Mode m;
    m.dimensional = Figures(d.lambda[i]);
    m.nondimensional = Figures(d.lambda[i] * spec.tau);
    for (int j = 0; j < 4; ++j)
      m.eigenvector.push_back({spec.names[j], d.vectors(j, i) * spec.scale[j]});
    if (psi_row) {
      const std::complex<double> beta = m.eigenvector[0].value;
      const std::complex<double> psi = out.psi[i];
      m.eigenvector.push_back({"psi", psi});
      // Lateral displacement over b/2, notes eq. (5.26): d y_E_hat / d t_hat = psi + beta.
      const std::complex<double> lambda_hat = m.nondimensional.eigenvalue;
      m.eigenvector.push_back(
          {"y_E_hat", std::abs(lambda_hat) > 0.0 ? (psi + beta) / lambda_hat : 0.0});
    }
    Normalize(m.eigenvector, spec.normalize_index);
    out.modes.push_back(std::move(m));
  }
  if (spec.block == Block::kLongitudinal)
    NameLongitudinal(out.modes);
  else
    NameLateral(out.modes);
  return out;
}

}  // namespace

double EigenvectorComponent::phase_deg() const {
  if (value == 0.0) return 0.0;  // a zero component has no phase (arg(-0 + 0i) would be 180)
  const double deg = std::arg(value) / kDegToRad;
  return deg <= -180.0 + 1e-12 ? 180.0 : deg;
}

ModeFigures Figures(std::complex<double> lambda) {
  ModeFigures f;
  f.eigenvalue = lambda;
  const double n = lambda.real(), omega = lambda.imag();
  f.omega_n = std::abs(lambda);  // sqrt(omega^2 + n^2), eq. (5.5)
  // A neutral root (omega_n = 0) neither decays nor grows: zeta 0 and no times. A figure that
  // would overflow (a subnormal n or omega) does not exist either.
  f.zeta = f.omega_n > 0.0 ? -n / f.omega_n : 0.0;
  auto finite = [](double v) { return std::isfinite(v) ? std::optional<double>(v) : std::nullopt; };
  if (omega > 0.0) f.period = finite(2.0 * kPi / omega);
  const std::optional<double> t2 =
      n != 0.0 ? finite(kLn2 / std::abs(n)) : std::nullopt;  // eq. (5.6)
  (n < 0.0 ? f.time_to_half : f.time_to_double) = t2;
  if (f.period && t2) {
    (n < 0.0 ? f.cycles_to_half : f.cycles_to_double) = *t2 / *f.period;  // eq. (5.7)
    // eq. (5.8); its last form is ~ +0.693/N2 for a decaying mode (the notes print a minus).
    f.log_decrement = -n * *f.period;
  }
  return f;
}

BlockModes LongitudinalModes(const LongitudinalModel& model, const ReferenceFlight& ref) {
  const double u0 = ref.u0, c = ref.geometry.c;
  const BlockSpec spec{Block::kLongitudinal,
                       {"u_hat", "alpha", "q_hat", "theta"},
                       Eigen::Vector4d(1.0 / u0, 1.0 / u0, c / (2.0 * u0), 1.0),
                       3,
                       c / (2.0 * u0)};  // eq. (3.22)
  return Analyse(model.A, spec, nullptr);
}

BlockModes LateralModes(const LateralModel& model, const ReferenceFlight& ref) {
  const double u0 = ref.u0, b = ref.geometry.b;
  const BlockSpec spec{Block::kLateral,
                       {"beta", "p_hat", "r_hat", "phi"},
                       Eigen::Vector4d(1.0 / u0, b / (2.0 * u0), b / (2.0 * u0), 1.0),
                       3,
                       b / (2.0 * u0)};  // eq. (3.24)
  const Eigen::Matrix4d A = model.A.topLeftCorner<4, 4>();
  const Eigen::RowVector4d psi_row = model.A.block<1, 4>(4, 0);
  return Analyse(A, spec, &psi_row);
}

AircraftModes Modes(const LinearizedAircraft& linear) {
  return {LongitudinalModes(linear.longitudinal, linear.reference),
          LateralModes(linear.lateral, linear.reference)};
}

void PairWithCoupledModel(const LinearizedAircraft& linear, AircraftModes& modes) {
  constexpr int kStates[8] = {kU, kW, kQ, kTheta, kV, kP, kR, kPhi};
  Eigen::Matrix<double, 8, 8> A;
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j) A(i, j) = (*linear.A_full)(kStates[i], kStates[j]);
  const Eigen::Matrix<std::complex<double>, 8, 1> coupled =
      Eigen::EigenSolver<Eigen::Matrix<double, 8, 8>>(A, false).eigenvalues();
  Eigen::Matrix<std::complex<double>, 8, 1> blocks;
  blocks << modes.longitudinal.eigenvalues, modes.lateral.eigenvalues;
  const auto nearest = [](const auto& roots, std::complex<double> z) {
    int best = 0;
    for (int k = 1; k < static_cast<int>(roots.size()); ++k)
      if (std::abs(roots[k] - z) < std::abs(roots[best] - z)) best = k;
    return best;
  };
  std::array<int, 8> partner;  // the coupled root each block root becomes
  partner.fill(-1);
  for (int k = 0; k < 8; ++k) {
    const int b = nearest(blocks, coupled[k]);
    const auto root = [&](int i) {
      return FormatNumber(coupled[i].real()) + (coupled[i].imag() < 0 ? " - " : " + ") +
             FormatNumber(std::abs(coupled[i].imag())) + "i";
    };
    if (partner[b] >= 0)
      throw CoupledFlightError("modes: the coupled model's roots " + root(partner[b]) + " and " +
                               root(k) +
                               " are both nearest one root of the blocks: the trim couples the "
                               "blocks (cross terms " +
                               FormatNumber(LongitudinalLateralCoupling(linear)) +
                               " of the blocks') so that their modes are not the aircraft's; "
                               "`flightsim linearize` gives the coupled full model");
    partner[b] = k;
  }
  for (BlockModes* block : {&modes.longitudinal, &modes.lateral}) {
    const int offset = block == &modes.longitudinal ? 0 : 4;
    for (Mode& m : block->modes)
      m.coupled_eigenvalue =
          coupled[partner[offset + nearest(block->eigenvalues, m.dimensional.eigenvalue)]];
  }
}

void NameModes(Block block, std::vector<Mode>& modes) {
  const char* pivot = block == Block::kLongitudinal ? "theta" : "phi";
  for (Mode& m : modes) {
    const auto it =
        std::find_if(m.eigenvector.begin(), m.eigenvector.end(),
                     [&](const EigenvectorComponent& c) { return std::string(c.state) == pivot; });
    if (it != m.eigenvector.end())
      Normalize(m.eigenvector, static_cast<int>(it - m.eigenvector.begin()));
  }
  if (block == Block::kLongitudinal)
    NameLongitudinal(modes);
  else
    NameLateral(modes);
}

const Mode* FindMode(const BlockModes& modes, const std::string& name) {
  for (const Mode& m : modes.modes)
    if (m.name == name) return &m;
  return nullptr;
}

FreeResponse ModalFreeResponse(const AircraftModes& modes, const Eigen::Vector4d& x0_lon,
                               const Eigen::Matrix<double, 5, 1>& x0_lat, double duration,
                               double rate) {
  if (!(duration > 0.0) || !(rate > 0.0))
    throw InputError("free response: duration and rate must be > 0");
  // Bounded in double before the cast to int (undefined past its range) and the allocation.
  const double samples = std::floor(duration * rate + 1e-9);
  if (!(samples <= kMaxFreeResponseSamples))
    throw InputError(
        "ModalFreeResponse(duration, rate): duration x rate = " + FormatNumber(samples) +
        " samples of the free response, more than " + FormatNumber(kMaxFreeResponseSamples) +
        "; shorten ModalFreeResponse(duration) or lower ModalFreeResponse(rate)");
  // Amplitudes of the modes, eq. (5.40): [v] k = x0.
  auto amplitudes = [](const BlockModes& m, const Eigen::Vector4d& x0) {
    const Eigen::PartialPivLU<Eigen::Matrix4cd> lu(m.eigenvectors);
    if (!(lu.rcond() > 1e-12))
      throw NoSolutionError(
          "free response: the eigenvectors are (nearly) dependent (repeated root); modal "
          "superposition does not apply");
    return Eigen::Vector4cd(lu.solve(x0.cast<std::complex<double>>()));
  };
  const Eigen::Vector4cd k_lon = amplitudes(modes.longitudinal, x0_lon);
  const Eigen::Vector4cd k_lat = amplitudes(modes.lateral, x0_lat.head<4>());
  FreeResponse r;
  const int steps = static_cast<int>(samples);
  for (int s = 0; s <= steps; ++s) {
    const double t = s / rate;
    r.t.push_back(t);
    // eq. (5.38); the conjugate pairs make the sum real (5.41, 5.42).
    Eigen::Vector4cd e_lon, e_lat;
    for (int i = 0; i < 4; ++i) {
      e_lon[i] = k_lon[i] * std::exp(modes.longitudinal.eigenvalues[i] * t);
      e_lat[i] = k_lat[i] * std::exp(modes.lateral.eigenvalues[i] * t);
    }
    r.longitudinal.push_back((modes.longitudinal.eigenvectors * e_lon).real());
    Eigen::Matrix<double, 5, 1> lat;
    lat.head<4>() = (modes.lateral.eigenvectors * e_lat).real();
    // psi = psi0 + integral of A_psi x dt = psi0 + sum k_i psi_i (exp(lambda_i t) - 1).
    lat[4] = x0_lat[4] + (modes.lateral.psi * (e_lat - k_lat)).real()(0);
    r.lateral.push_back(lat);
  }
  return r;
}

}  // namespace flightsim
