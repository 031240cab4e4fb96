// Stability margins of one loop (notes §7.2) without a frequency scan: every crossover of
// L(i w) from the polynomials of L = N / D, each solved on the exact L(i w).
//
// With x = w^2 and N(s) = sum n_k s^k, N(i w) = N_e(x) + i w N_o(x), where
// N_e(x) = sum (-1)^j n_2j x^j and N_o(x) = sum (-1)^j n_(2j+1) x^j (the same for D). Then
//   |L| = 1           where  P(x) = N_e^2 + x N_o^2 - D_e^2 - x D_o^2 = 0     (gain crossovers)
//   Im L = 0          where  Q(x) = N_o D_e - N_e D_o = 0                     (Im N conj D / w)
// and a root of Q is a phase crossover where Re L < 0. The roots of P and Q (eigenvalues of the
// balanced companion matrix, Eigen's PolynomialSolver) are only approximations: products of
// polynomials of degree n lose digits where the coefficients spread over many decades. They
// serve to cut the span into brackets, one approximate root in each; every bracket where the
// exact function (log |L| or sin arg L, from the Hessenberg realization) changes sign holds
// one crossover, which Brent's method finds on that exact function to rounding.
#include <algorithm>
#include <cmath>
#include <functional>
#include <unsupported/Eigen/Polynomials>
#include <vector>

#include "flightsim/loop.hpp"
#include "flightsim/root_finding.hpp"
#include "flightsim/types.hpp"

namespace flightsim {
namespace {

using Complex = std::complex<double>;
using Poly = std::vector<double>;  // lowest power first, in x = w^2

// The span the crossovers are looked for in: from 1/100 of the smallest nonzero |pole| or
// |zero| to 100 times the largest, and at least 1e-4 to 1e3 rad/s.
struct Span {
  double lo, hi;
};
Span MarginSpan(const TransferFunction& tf) {
  Span s{1e-4, 1e3};
  double scale = 1.0;
  for (const Complex& p : tf.poles) scale = std::max(scale, std::abs(p));
  for (const std::vector<Complex>* roots : {&tf.poles, &tf.zeros}) {
    for (const Complex& p : *roots) {
      const double a = std::abs(p);
      if (a <= 1e-10 * scale) continue;  // at the origin (an integrator) to rounding
      s.lo = std::min(s.lo, 0.01 * a);
      s.hi = std::max(s.hi, 100.0 * a);
    }
  }
  return s;
}

// The even (odd = false) or odd part of a polynomial in s (highest power first) as a
// polynomial in x = w^2: N(i w) = even(x) + i w odd(x).
Poly Part(const std::vector<double>& highest_first, bool odd) {
  Poly p;
  const int n = static_cast<int>(highest_first.size()) - 1;
  for (int k = odd ? 1 : 0; k <= n; k += 2) {
    const int j = k / 2;
    p.push_back((j % 2 == 0 ? 1.0 : -1.0) * highest_first[n - k]);
  }
  return p;
}

// a * b, with the sum of |terms| of every coefficient in `scale` (the size of the rounding
// error the coefficient carries).
void AddProduct(const Poly& a, const Poly& b, double sign, int shift, Poly& out, Poly& scale) {
  const size_t size = a.size() + b.size() - 1 + shift;
  if (a.empty() || b.empty()) return;
  if (out.size() < size) out.resize(size, 0.0), scale.resize(size, 0.0);
  for (size_t i = 0; i < a.size(); ++i)
    for (size_t j = 0; j < b.size(); ++j) {
      out[i + j + shift] += sign * a[i] * b[j];
      scale[i + j + shift] += std::abs(a[i] * b[j]);
    }
}

// Frequencies w > 0 near the real positive roots x of p (w = sqrt x). A complex root x + i y
// with Re x > 0 (perhaps two real roots that rounding made a pair) gives sqrt(Re x), sqrt |x|,
// sqrt(Re x +- |y|): extra cuts cost two evaluations each, a missing one could merge brackets.
void AddCandidates(Poly p, const Poly& scale, std::vector<double>& w) {
  // A highest coefficient that cancelled to rounding (|L(i inf)| = 1 exactly, say) is zero.
  while (!p.empty() && std::abs(p.back()) <= 1e-13 * scale[p.size() - 1]) p.pop_back();
  // Roots at x = 0 are no crossovers (w = 0 is handled on its own).
  size_t zeros = 0;
  while (zeros < p.size() && p[zeros] == 0.0) ++zeros;
  p.erase(p.begin(), p.begin() + static_cast<long>(zeros));
  if (p.size() < 2) return;
  const Eigen::Map<const Eigen::VectorXd> coefficients(p.data(), static_cast<long>(p.size()));
  Eigen::PolynomialSolver<double, Eigen::Dynamic> solver(coefficients);
  for (const Complex& x : solver.roots()) {
    if (!(x.real() > 0.0)) continue;
    w.push_back(std::sqrt(x.real()));
    if (x.imag() != 0.0) {
      w.push_back(std::sqrt(std::abs(x)));
      if (std::abs(x.imag()) < x.real()) w.push_back(std::sqrt(x.real() - std::abs(x.imag())));
      w.push_back(std::sqrt(x.real() + std::abs(x.imag())));
    }
  }
}

// Every sign change of f(ln w) over the span, with the candidates cutting the span into
// brackets (at the geometric means of neighbouring candidates); the roots, increasing.
std::vector<double> Crossings(std::vector<double> candidates, Span span,
                              const std::function<double(double)>& f) {
  const double a = std::log(span.lo), b = std::log(span.hi);
  std::vector<double> cuts{a};
  std::vector<double> logs;
  for (double w : candidates)
    if (w > span.lo && w < span.hi) logs.push_back(std::log(w));
  std::sort(logs.begin(), logs.end());
  for (size_t i = 0; i + 1 < logs.size(); ++i)
    if (logs[i + 1] - logs[i] > 1e-12) cuts.push_back(0.5 * (logs[i] + logs[i + 1]));
  cuts.push_back(b);
  std::vector<double> roots;
  double f0 = f(cuts[0]);
  for (size_t i = 0; i + 1 < cuts.size(); ++i) {
    const double f1 = f(cuts[i + 1]);
    // An end exactly at 0 counts as positive: a root on a cut is found once.
    if ((f0 < 0) != (f1 < 0))
      roots.push_back(std::exp(BrentRoot(f, cuts[i], cuts[i + 1], f0, f1, 0.0, 1e-14)));
    f0 = f1;
  }
  return roots;
}

}  // namespace

std::vector<double> MarginGrid(const TransferFunction& tf) {
  const Span s = MarginSpan(tf);
  const int points = static_cast<int>(std::ceil(40.0 * std::log10(s.hi / s.lo))) + 1;
  return LogSpace(s.lo, s.hi, points);
}

StabilityMargins ComputeMargins(const HessenbergRealization& h, const TransferFunction& tf) {
  StabilityMargins m;
  if (tf.gain == 0.0) return m;
  const Span span = MarginSpan(tf);
  auto at = [&](double w) { return EvaluateTransferFunction(h, Complex(0.0, w)); };
  const Poly ne = Part(tf.numerator, false), no = Part(tf.numerator, true);
  const Poly de = Part(tf.denominator, false), dd = Part(tf.denominator, true);

  // Gain crossovers: log |L| = 0.
  Poly p, p_scale;
  AddProduct(ne, ne, 1.0, 0, p, p_scale);
  AddProduct(no, no, 1.0, 1, p, p_scale);
  AddProduct(de, de, -1.0, 0, p, p_scale);
  AddProduct(dd, dd, -1.0, 1, p, p_scale);
  std::vector<double> candidates;
  AddCandidates(p, p_scale, candidates);
  for (double w : Crossings(candidates, span,
                            [&](double ln_w) { return std::log(std::abs(at(std::exp(ln_w)))); })) {
    // 180 + arg L, wrapped into (-180, 180].
    const double pm = -std::remainder(kPi - std::arg(at(w)), 2.0 * kPi);
    m.gain_crossovers.push_back({w, pm / kDegToRad});
  }

  // The DC end: where L(0) is finite, real and negative, arg L = -180 deg at w = 0 (an
  // open-loop-unstable plant stabilised by feedback, e.g. K / (s - 1)) -- a phase crossover no
  // bracket holds. A |L(0)| 200 dB below the peak of |L| over the span is a zero at the origin
  // computed off it by rounding (a washout), not a crossover. The peak is at an end of the
  // span or where d|L|^2/dx = 0: (|N|^2)' |D|^2 - |N|^2 (|D|^2)' = 0.
  if (tf.dc_gain && *tf.dc_gain < 0.0) {
    Poly n2, n2_scale, d2, d2_scale;
    AddProduct(ne, ne, 1.0, 0, n2, n2_scale);
    AddProduct(no, no, 1.0, 1, n2, n2_scale);
    AddProduct(de, de, 1.0, 0, d2, d2_scale);
    AddProduct(dd, dd, 1.0, 1, d2, d2_scale);
    auto derivative = [](const Poly& q) {
      Poly r;
      for (size_t k = 1; k < q.size(); ++k) r.push_back(static_cast<double>(k) * q[k]);
      return r;
    };
    Poly c, c_scale;
    AddProduct(derivative(n2), d2, 1.0, 0, c, c_scale);
    AddProduct(n2, derivative(d2), -1.0, 0, c, c_scale);
    std::vector<double> peaks{span.lo, span.hi};
    AddCandidates(c, c_scale, peaks);
    double peak = 0.0;
    for (double w : peaks)
      if (w >= span.lo && w <= span.hi) peak = std::max(peak, std::abs(at(w)));
    if (-*tf.dc_gain > 1e-10 * peak)
      m.phase_crossovers.push_back({0.0, -20.0 * std::log10(-*tf.dc_gain)});
  }

  // Phase crossovers: sin arg L = 0 where Re L < 0 (the roots of Q where Re L > 0 cut the span
  // too, so that no bracket holds two sign changes).
  Poly q, q_scale;
  AddProduct(no, de, 1.0, 0, q, q_scale);
  AddProduct(ne, dd, -1.0, 0, q, q_scale);
  candidates.clear();
  AddCandidates(q, q_scale, candidates);
  for (double w : Crossings(candidates, span, [&](double ln_w) {
         const Complex l = at(std::exp(ln_w));
         return l.imag() / std::abs(l);
       })) {
    const Complex l = at(w);
    if (l.real() < 0.0) m.phase_crossovers.push_back({w, -20.0 * std::log10(std::abs(l))});
  }

  for (const PhaseCrossover& c : m.phase_crossovers)
    if (!m.gain_margin || std::abs(c.gain_margin_db) < std::abs(m.gain_margin->gain_margin_db))
      m.gain_margin = c;
  for (const GainCrossover& g : m.gain_crossovers)
    if (!m.phase_margin ||
        std::abs(g.phase_margin_deg) < std::abs(m.phase_margin->phase_margin_deg))
      m.phase_margin = g;
  return m;
}

}  // namespace flightsim
