// Transfer functions, partial fractions and frequency responses (Eigen's eigenvalue and
// Hessenberg solvers live here, away from the headers).
#include "flightsim/transfer.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "flightsim/errors.hpp"
#include "flightsim/types.hpp"

namespace flightsim {
namespace {

using Complex = std::complex<double>;

std::vector<Complex> Eigenvalues(const Eigen::MatrixXd& M) {
  if (M.rows() == 0) return {};
  Eigen::EigenSolver<Eigen::MatrixXd> solver(M, /*computeEigenvectors=*/false);
  if (solver.info() != Eigen::Success)
    throw NoSolutionError("eigenvalues: the QR iteration did not converge");
  std::vector<Complex> v(solver.eigenvalues().data(),
                         solver.eigenvalues().data() + solver.eigenvalues().size());
  // Deterministic order: by real part, then imaginary part (conjugates adjacent, + first).
  std::sort(v.begin(), v.end(), [](Complex a, Complex b) {
    return a.real() != b.real() ? a.real() < b.real() : a.imag() > b.imag();
  });
  return v;
}

// Monic polynomial with the given roots, highest power first (conjugate pairs give real
// coefficients; the rounding residue of the imaginary parts is dropped).
std::vector<double> PolynomialFromRoots(const std::vector<Complex>& roots, double leading) {
  std::vector<Complex> p{Complex(1.0)};
  for (const Complex& r : roots) {
    p.push_back(0.0);
    for (size_t k = p.size() - 1; k > 0; --k) p[k] -= r * p[k - 1];
  }
  std::vector<double> out(p.size());
  for (size_t k = 0; k < p.size(); ++k) out[k] = leading * p[k].real();
  return out;
}

// Magnitude below which a computed Markov parameter C A^k B is rounding of an exact zero: the
// rounding error of the product is at most about (k + 2) n eps |C| |A|^k |B| (elementwise
// absolute values); allow a factor 100 over that bound.
bool IsRoundingZero(double value, double bound, int n, int k) {
  return std::abs(value) <= 100.0 * (k + 2) * n * std::numeric_limits<double>::epsilon() * bound;
}

int CountAtOrigin(const std::vector<Complex>& roots) {
  return static_cast<int>(std::count(roots.begin(), roots.end(), Complex(0.0)));
}

// arg z to within 0.0015 rad, several times cheaper than std::arg: it only has to pick the
// branch of an exact phase (an error far below pi per factor).
double CoarseArg(Complex z) {
  const double x = z.real(), y = z.imag(), ax = std::abs(x), ay = std::abs(y);
  if (ax == 0.0 && ay == 0.0) return 0.0;
  const double r = std::min(ax, ay) / std::max(ax, ay);
  // atan r for 0 <= r <= 1 (Rajan, Wang, Inkol 2006), max error 0.0015 rad
  double a = kPi / 4 * r - r * (r - 1) * (0.2447 + 0.0663 * r);
  if (ay > ax) a = kPi / 2 - a;
  if (x < 0) a = kPi - a;
  return y < 0 ? -a : a;
}

// Truncated power series in h (coefficients of h^0 .. h^(m-1)).
using Series = std::vector<Complex>;
Series Multiply(const Series& a, const Series& b) {
  Series c(a.size(), 0.0);
  for (size_t i = 0; i < a.size(); ++i)
    for (size_t j = 0; i + j < a.size(); ++j) c[i + j] += a[i] * b[j];
  return c;
}

// Elimination of (sI - H) z = b with H upper Hessenberg: at step k only rows k and k+1 have a
// nonzero in column k, so partial pivoting swaps adjacent rows and each step costs O(n). Plain
// loops over a row-major workspace (n^2 complex), reused across frequencies.
Complex SolveHessenberg(const HessenbergRealization& h, Complex s, std::vector<Complex>& work) {
  const int n = static_cast<int>(h.H.rows());
  work.resize(static_cast<size_t>(n) * n + n);
  Complex* M = work.data();
  Complex* z = M + static_cast<size_t>(n) * n;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) M[i * n + j] = -h.H(i, j);
    M[i * n + i] += s;
    z[i] = h.b(i);
  }
  for (int k = 0; k + 1 < n; ++k) {
    Complex* pivot = M + k * n;
    Complex* below = pivot + n;
    if (std::norm(below[k]) > std::norm(pivot[k])) {
      for (int j = k; j < n; ++j) std::swap(pivot[j], below[j]);
      std::swap(z[k], z[k + 1]);
    }
    if (below[k] == 0.0) continue;
    const Complex f = below[k] / pivot[k];
    for (int j = k + 1; j < n; ++j) below[j] -= f * pivot[j];
    z[k + 1] -= f * z[k];
  }
  Complex y = h.d;
  for (int k = n - 1; k >= 0; --k) {
    Complex t = z[k];
    for (int j = k + 1; j < n; ++j) t -= M[k * n + j] * z[j];
    z[k] = t / M[k * n + k];
    y += h.c(k) * z[k];
  }
  return y;
}

}  // namespace

TransferFunction ComputeTransferFunction(const StateSpace& ss) {
  const int n = static_cast<int>(ss.A.rows());
  TransferFunction tf;
  tf.poles = Eigenvalues(ss.A);

  if (ss.D != 0.0) {
    tf.relative_degree = 0;
    tf.gain = ss.D;
    tf.zeros = Eigenvalues(ss.A - ss.B * ss.C / ss.D);
  } else {
    // Markov parameters C A^k B, k = 0..n-1: the first not zero is the high-frequency gain and
    // fixes the relative degree r = k + 1.
    Eigen::MatrixXd O(n, n);  // rows C A^k
    Eigen::RowVectorXd CAk = ss.C;
    Eigen::RowVectorXd bound_row = ss.C.cwiseAbs();
    const Eigen::MatrixXd A_abs = ss.A.cwiseAbs();
    const Eigen::VectorXd B_abs = ss.B.cwiseAbs();
    tf.relative_degree = -1;
    for (int k = 0; k < n; ++k) {
      O.row(k) = CAk;
      const double markov = CAk.dot(ss.B);
      if (!IsRoundingZero(markov, bound_row.dot(B_abs), n, k)) {
        tf.relative_degree = k + 1;
        tf.gain = markov;
        break;
      }
      CAk = CAk * ss.A;
      bound_row = bound_row * A_abs;
    }
    if (tf.relative_degree < 0) {  // G(s) = 0 identically: output not controllable
      tf.denominator = PolynomialFromRoots(tf.poles, 1.0);
      tf.relative_degree = n;
      tf.gain = 0.0;
      tf.numerator = {0.0};
      tf.dc_gain = 0.0;
      return tf;
    }
    const int r = tf.relative_degree;
    if (r < n) {
      // Zero dynamics: u = -(C A^(r-1) B)^-1 C A^r x keeps y = 0 on ker [C; ...; C A^(r-1)].
      const Eigen::MatrixXd A_z = ss.A - ss.B * (O.row(r - 1) * ss.A) / tf.gain;
      const Eigen::HouseholderQR<Eigen::MatrixXd> qr(O.topRows(r).transpose());
      const Eigen::MatrixXd Q = qr.householderQ();
      const Eigen::MatrixXd N = Q.rightCols(n - r);
      tf.zeros = Eigenvalues(N.transpose() * A_z * N);
    }
  }
  // A root within 1e-10 of the spectral scale of the origin is rounding of an exact zero
  // eigenvalue (a free integrator such as psi, or q = s theta): it is set to 0, and G(0) =
  // gain prod(-z) / prod(-p) cancels such roots pairwise.
  double scale = 1.0;
  for (const Complex& p : tf.poles) scale = std::max(scale, std::abs(p));
  const double tol = 1e-10 * scale;
  for (std::vector<Complex>* roots : {&tf.poles, &tf.zeros})
    for (Complex& r : *roots)
      if (std::abs(r) <= tol) r = 0.0;
  tf.denominator = PolynomialFromRoots(tf.poles, 1.0);
  tf.numerator = PolynomialFromRoots(tf.zeros, tf.gain);
  const int poles0 = CountAtOrigin(tf.poles), zeros0 = CountAtOrigin(tf.zeros);
  if (poles0 > zeros0) return tf;  // infinite
  if (zeros0 > poles0) {
    tf.dc_gain = 0.0;
    return tf;
  }
  Complex g = tf.gain;
  for (const Complex& z : tf.zeros)
    if (z != 0.0) g *= -z;
  for (const Complex& p : tf.poles)
    if (p != 0.0) g /= -p;
  tf.dc_gain = g.real();
  return tf;
}

std::complex<double> EvaluatePolynomial(const std::vector<double>& coefficients,
                                        std::complex<double> s) {
  Complex v = 0.0;
  for (double c : coefficients) v = v * s + c;
  return v;
}

PartialFractions PartialFractionExpansion(const TransferFunction& tf) {
  PartialFractions pf;
  if (tf.relative_degree == 0) pf.direct = tf.gain;
  if (tf.gain == 0.0) return pf;
  std::vector<bool> used(tf.poles.size(), false);
  for (size_t i = 0; i < tf.poles.size(); ++i) {
    if (used[i]) continue;
    // The cluster of poles equal to this one within the tolerance: one pole of multiplicity m.
    std::vector<size_t> cluster;
    Complex center = 0.0;
    for (size_t j = i; j < tf.poles.size(); ++j) {
      if (!used[j] && std::abs(tf.poles[j] - tf.poles[i]) <=
                          kRepeatedPoleTolerance * std::max(1.0, std::abs(tf.poles[i]))) {
        used[j] = true;
        cluster.push_back(j);
        center += tf.poles[j];
      }
    }
    const int m = static_cast<int>(cluster.size());
    const Complex p = center / static_cast<double>(m);
    // (s - p)^m G(s) = gain prod(s - z) / prod over other poles (s - p_j), as a series in
    // h = s - p: each zero gives (p - z) + h, each other pole 1/((p - p_j) + h) =
    // sum (-h)^k / (p - p_j)^(k+1). Its h^k coefficient is that of 1/(s - p)^(m - k).
    Series series(m, 0.0);
    series[0] = tf.gain;
    for (const Complex& z : tf.zeros) {
      Series factor(m, 0.0);
      factor[0] = p - z;
      if (m > 1) factor[1] = 1.0;
      series = Multiply(series, factor);
    }
    for (size_t j = 0; j < tf.poles.size(); ++j) {
      if (std::find(cluster.begin(), cluster.end(), j) != cluster.end()) continue;
      const Complex d = p - tf.poles[j];
      Series factor(m);
      Complex term = 1.0 / d;
      for (int k = 0; k < m; ++k, term *= -1.0 / d) factor[k] = term;
      series = Multiply(series, factor);
    }
    for (int k = 0; k < m; ++k) pf.terms.push_back({p, m - k, series[k]});
  }
  return pf;
}

HessenbergRealization MakeHessenbergRealization(const StateSpace& ss) {
  HessenbergRealization h;
  h.d = ss.D;
  if (ss.A.rows() == 0) return h;
  const Eigen::HessenbergDecomposition<Eigen::MatrixXd> hess(ss.A);
  const Eigen::MatrixXd Q = hess.matrixQ();
  h.H = hess.matrixH();
  h.b = Q.transpose() * ss.B;
  h.c = ss.C * Q;
  return h;
}

std::complex<double> EvaluateTransferFunction(const HessenbergRealization& h,
                                              std::complex<double> s) {
  std::vector<Complex> work;
  return SolveHessenberg(h, s, work);
}

std::vector<double> LogSpace(double w_min, double w_max, int points) {
  if (!(w_min > 0) || !std::isfinite(w_min))
    throw InputError("LogSpace(w_min): must be > 0 rad/s, got " + FormatNumber(w_min));
  if (!(w_max > w_min) || !std::isfinite(w_max))
    throw InputError("LogSpace(w_max): must be > LogSpace(w_min) (" + FormatNumber(w_min) +
                     " rad/s), got " + FormatNumber(w_max));
  if (points < 2 || points > kMaxFrequencyPoints)
    throw InputError("LogSpace(points): must be in [2, " + std::to_string(kMaxFrequencyPoints) +
                     "] (1e4 points a decade over ten decades; more only costs memory and time), "
                     "got " +
                     std::to_string(points));
  std::vector<double> w(points);
  const double a = std::log10(w_min), step = (std::log10(w_max) - a) / (points - 1);
  for (int k = 0; k < points; ++k) w[k] = std::pow(10.0, a + step * k);
  w.back() = w_max;
  return w;
}

BodeData Bode(const HessenbergRealization& h, const TransferFunction& tf,
              const std::vector<double>& frequency) {
  BodeData bode;
  bode.frequency = frequency;
  bode.magnitude_db.resize(frequency.size());
  bode.phase_deg.resize(frequency.size());
  std::vector<Complex> work;
  const double gain_phase = tf.gain < 0 ? kPi : 0.0;
  double roots = 1.0;  // the largest |root|
  for (const std::vector<Complex>* r : {&tf.poles, &tf.zeros})
    for (const Complex& root : *r) roots = std::max(roots, std::abs(root));
  double shift = 0.0;
  for (size_t k = 0; k < frequency.size(); ++k) {
    const Complex s(0.0, frequency[k]);
    const Complex g = SolveHessenberg(h, s, work);
    // The continuous phase from the factors: each arg(i w - root) is continuous in w > 0.
    double reference = gain_phase;
    for (const Complex& zero : tf.zeros) reference += CoarseArg(s - zero);
    for (const Complex& pole : tf.poles) reference -= CoarseArg(s - pole);
    double phase = std::arg(g);
    double log_magnitude = std::log10(std::abs(g));
    // Far above every root (1e3 times the largest), G(i w) is gain / (i w)^r to within 1e-3 of
    // a root's size, and the Hessenberg solve loses it: its leading term is the rounding of the
    // Markov parameters that are exactly 0 (eps |C| |B| / w against |gain| / w^r), and at
    // w ~ 1e308 the value underflows to 0 (-inf dB). There G(i w) comes from its factors, in
    // logarithms (gain prod(i w - z) / prod(i w - p): each factor is a finite double for every
    // finite w), also wherever the solve under- or overflows.
    if (tf.gain != 0.0 &&
        (frequency[k] > 1e3 * roots || !(std::abs(g) > 0.0) || !std::isfinite(std::abs(g)))) {
      log_magnitude = std::log10(std::abs(tf.gain));
      phase = gain_phase;
      for (const Complex& zero : tf.zeros) {
        log_magnitude += std::log10(std::abs(s - zero));
        phase += std::arg(s - zero);
      }
      for (const Complex& pole : tf.poles) {
        log_magnitude -= std::log10(std::abs(s - pole));
        phase -= std::arg(s - pole);
      }
    }
    phase += 2.0 * kPi * std::round((reference - phase) / (2.0 * kPi));
    if (k == 0) shift = -2.0 * kPi * std::ceil((phase - kPi) / (2.0 * kPi));
    bode.magnitude_db[k] = 20.0 * log_magnitude;
    bode.phase_deg[k] = (phase + shift) / kDegToRad;
  }
  return bode;
}

BodeFigures ComputeBodeFigures(const HessenbergRealization& h, const TransferFunction& tf,
                               const BodeData& bode) {
  BodeFigures fig;
  std::vector<Complex> work;
  auto magnitude = [&](double log_w) {
    return std::abs(SolveHessenberg(h, Complex(0.0, std::pow(10.0, log_w)), work));
  };
  // Root of magnitude(log w) = level between two grid points that bracket it (bisection in
  // log w to 1e-10 relative in w: ~40 halvings of a grid interval).
  auto bisect = [&](double a, double b, double level) {
    const bool rising = magnitude(a) < level;
    while (b - a > 4e-11) {
      const double m = 0.5 * (a + b);
      ((magnitude(m) < level) == rising ? a : b) = m;
    }
    return std::pow(10.0, 0.5 * (a + b));
  };
  const std::vector<double>& w = bode.frequency;
  const std::vector<double>& db = bode.magnitude_db;
  for (size_t k = 0; k + 1 < w.size(); ++k) {
    if ((db[k] < 0.0) != (db[k + 1] < 0.0))
      fig.gain_crossovers.push_back(bisect(std::log10(w[k]), std::log10(w[k + 1]), 1.0));
  }
  for (size_t k = 1; k + 1 < w.size(); ++k) {
    if (!(db[k] > db[k - 1] && db[k] >= db[k + 1])) continue;
    // Golden-section search for the maximum on [w_(k-1), w_(k+1)] (log scale).
    const double g = 0.5 * (std::sqrt(5.0) - 1.0);
    double a = std::log10(w[k - 1]), b = std::log10(w[k + 1]);
    double c = b - g * (b - a), d = a + g * (b - a);
    double fc = magnitude(c), fd = magnitude(d);
    while (b - a > 1e-10) {
      if (fc > fd) {
        b = d, d = c, fd = fc;
        c = b - g * (b - a), fc = magnitude(c);
      } else {
        a = c, c = d, fc = fd;
        d = a + g * (b - a), fd = magnitude(d);
      }
    }
    const double log_w = 0.5 * (a + b);
    fig.resonances.push_back({std::pow(10.0, log_w), 20.0 * std::log10(magnitude(log_w))});
  }
  std::sort(fig.resonances.begin(), fig.resonances.end(),
            [](const Resonance& a, const Resonance& b) { return a.magnitude_db > b.magnitude_db; });
  if (tf.dc_gain && *tf.dc_gain != 0.0) {
    const double level = std::abs(*tf.dc_gain) / std::sqrt(2.0);
    const double level_db = 20.0 * std::log10(level);
    for (size_t k = 0; k + 1 < w.size() && db[0] >= level_db; ++k) {
      if (db[k + 1] < level_db) {
        fig.bandwidth = bisect(std::log10(w[k]), std::log10(w[k + 1]), level);
        break;
      }
    }
  }
  return fig;
}

}  // namespace flightsim
