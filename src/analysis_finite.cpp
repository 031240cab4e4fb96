// RequireFinite (analysis_finite.hpp): every printed number of a ModesAnalysis checked once.
#include "analysis_finite.hpp"

#include <cmath>
#include <complex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "flightsim/errors.hpp"

namespace flightsim::detail {

namespace {

class Checker {
 public:
  void operator()(const std::string& field, double v) const {
    if (!std::isfinite(v))
      throw NoSolutionError("modes: ModesAnalysis::" + field + " is not finite (" +
                            FormatNumber(v) + "); the model has no modal analysis here");
  }
  void operator()(const std::string& field, std::complex<double> z) const {
    (*this)(field + ".real", z.real());
    (*this)(field + ".imag", z.imag());
  }
  void operator()(const std::string& field, const std::optional<double>& v) const {
    if (v) (*this)(field, *v);
  }
  template <typename Derived>
  void operator()(const std::string& field, const Eigen::DenseBase<Derived>& m) const {
    for (Eigen::Index i = 0; i < m.rows(); ++i)
      for (Eigen::Index j = 0; j < m.cols(); ++j)
        (*this)(field + "(" + std::to_string(i) + "," + std::to_string(j) + ")", m(i, j));
  }
};

void CheckFigures(const Checker& check, const std::string& f, const ModeFigures& m) {
  check(f + ".eigenvalue", m.eigenvalue);
  check(f + ".omega_n", m.omega_n);
  check(f + ".zeta", m.zeta);
  check(f + ".period", m.period);
  check(f + ".time_to_half", m.time_to_half);
  check(f + ".time_to_double", m.time_to_double);
  check(f + ".cycles_to_half", m.cycles_to_half);
  check(f + ".cycles_to_double", m.cycles_to_double);
  check(f + ".log_decrement", m.log_decrement);
}

void CheckBlock(const Checker& check, const std::string& f, const BlockModes& b) {
  check(f + ".characteristic_polynomial", b.characteristic_polynomial);
  check(f + ".characteristic_polynomial_nondimensional",
        b.characteristic_polynomial_nondimensional);
  check(f + ".eigenvalues", b.eigenvalues);
  check(f + ".eigenvectors", b.eigenvectors);
  check(f + ".psi", b.psi);
  check(f + ".time_scale", b.time_scale);
  for (std::size_t i = 0; i < b.modes.size(); ++i) {
    const std::string m = f + ".modes[" + std::to_string(i) + "]";
    CheckFigures(check, m + ".dimensional", b.modes[i].dimensional);
    CheckFigures(check, m + ".nondimensional", b.modes[i].nondimensional);
    for (const EigenvectorComponent& c : b.modes[i].eigenvector)
      check(m + ".eigenvector." + c.state, c.value);
    if (b.modes[i].coupled_eigenvalue)
      check(m + ".coupled_eigenvalue", *b.modes[i].coupled_eigenvalue);
  }
}

void CheckApproximations(const Checker& check, const std::string& f,
                         const std::vector<ApproximateMode>& list) {
  for (const ApproximateMode& a : list) {
    check(f + "." + a.name + ".eigenvalue", a.eigenvalue);
    check(f + "." + a.name + ".omega_n", a.omega_n);
    check(f + "." + a.name + ".zeta", a.zeta);
  }
}

}  // namespace

void RequireFinite(const ModesAnalysis& a) {
  const Checker check;
  const FlightCondition& c = a.condition;
  for (const auto& [name, v] : {std::pair<const char*, double>{"altitude", c.altitude},
                                {"speed", c.speed},
                                {"mach", c.mach},
                                {"density", c.density},
                                {"gamma", c.gamma}})
    check(std::string("condition.") + name, v);
  if (a.trim)
    for (const auto& [name, v] : {std::pair<const char*, double>{"alpha", a.trim->alpha},
                                  {"beta", a.trim->beta},
                                  {"theta", a.trim->theta},
                                  {"phi", a.trim->phi},
                                  {"elevator", a.trim->elevator},
                                  {"aileron", a.trim->aileron},
                                  {"rudder", a.trim->rudder},
                                  {"throttle", a.trim->throttle},
                                  {"thrust", a.trim->thrust},
                                  {"residual", a.trim->residual},
                                  {"turn_rate", a.trim->turn_rate},
                                  {"load_factor", a.trim->load_factor}})
      check(std::string("trim.") + name, v);
  check("linear.longitudinal.A", a.linear.longitudinal.A);
  check("linear.longitudinal.B", a.linear.longitudinal.B);
  check("linear.lateral.A", a.linear.lateral.A);
  check("linear.lateral.B", a.linear.lateral.B);
  CheckBlock(check, "modes.longitudinal", a.modes.longitudinal);
  CheckBlock(check, "modes.lateral", a.modes.lateral);
  CheckApproximations(check, "longitudinal_approximations", a.longitudinal_approximations);
  CheckApproximations(check, "lateral_approximations", a.lateral_approximations);
  check("n_alpha", a.n_alpha);
}

}  // namespace flightsim::detail
