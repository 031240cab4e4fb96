// The outputs of the mode analysis, shared by `modes` and `sweep`.
#include "modes_report.hpp"

#include <fmt/format.h>

#include <cmath>

#include "flightsim/errors.hpp"
#include "flightsim/linearize.hpp"

namespace flightsim::cli {

// ---------------------------------------------------------------------------------------
// JSON

namespace {

void WriteComplex(JsonWriter& json, std::complex<double> z) {
  json.BeginObject().Field("re", z.real()).Field("im", z.imag()).EndObject();
}

void WriteApproximations(JsonWriter& json, const std::vector<ApproximateMode>& list,
                         const BlockModes& block) {
  json.BeginArray();
  for (const ApproximateMode& a : list) {
    json.BeginObject()
        .Field("name", a.name)
        .Field("equation", a.equation)
        .Field("mode", a.mode)
        .Field("omega_n", a.omega_n)
        .Field("zeta", a.zeta)
        .Key("eigenvalue");
    WriteComplex(json, a.eigenvalue);
    json.Key("error");
    if (const std::optional<ApproximationError> e = ErrorOf(a, block)) {
      json.BeginObject()
          .Field("omega_n_relative", e->omega_n_relative)
          .Field("zeta_absolute", e->zeta_absolute)
          .EndObject();
    } else {
      json.Null();
    }
    json.EndObject();
  }
  json.EndArray();
}

template <typename Model>
void WriteBlock(JsonWriter& json, const char* const* states, const Model& model,
                const BlockModes& block, const std::vector<ApproximateMode>& approximations) {
  json.BeginObject().Key("states").BeginArray();
  for (int i = 0; i < 4; ++i) json.Value(states[i]);
  // The eigenvectors are in the notes' nondimensional variables (Tables 5.1-5.5), not `states`.
  json.EndArray().Key("eigenvector_states").BeginArray();
  if (!block.modes.empty())
    for (const EigenvectorComponent& c : block.modes.front().eigenvector) json.Value(c.state);
  json.EndArray().Key("A");
  WriteMatrixJson(json, model.A.template topLeftCorner<4, 4>());
  json.Key("B");
  WriteMatrixJson(json, model.B.template topRows<4>());
  json.Key("characteristic_polynomial").BeginArray();
  for (int k = 0; k < 5; ++k) json.Value(block.characteristic_polynomial[k]);
  json.EndArray().Key("characteristic_polynomial_nondimensional").BeginArray();
  for (int k = 0; k < 5; ++k) json.Value(block.characteristic_polynomial_nondimensional[k]);
  json.EndArray().Field("nondimensional_time_unit", block.time_scale).Key("modes").BeginArray();
  for (const Mode& m : block.modes) WriteModeJson(json, m, false);
  json.EndArray().Key("approximations");
  WriteApproximations(json, approximations, block);
  json.EndObject();
}

}  // namespace

void WriteModeJson(JsonWriter& json, const Mode& m, bool brief) {
  const ModeFigures& f = m.dimensional;
  json.BeginObject().Field("name", m.name).Key("eigenvalue");
  WriteComplex(json, f.eigenvalue);
  json.Key("eigenvalue_nondimensional");
  WriteComplex(json, m.nondimensional.eigenvalue);
  if (m.coupled_eigenvalue) {
    json.Key("coupled_eigenvalue");
    WriteComplex(json, *m.coupled_eigenvalue);
  }
  json.Field("omega_n", f.omega_n)
      .Field("zeta", f.zeta)
      .Field("period", f.period)
      .Field("time_to_half", f.time_to_half)
      .Field("time_to_double", f.time_to_double)
      .Field("cycles_to_half", f.cycles_to_half)
      .Field("cycles_to_double", f.cycles_to_double)
      .Field("log_decrement", f.log_decrement);
  if (!brief) {
    const ModeFigures& n = m.nondimensional;
    json.Key("nondimensional")
        .BeginObject()
        .Field("omega_n", n.omega_n)
        .Field("period", n.period)
        .Field("time_to_half", n.time_to_half)
        .Field("time_to_double", n.time_to_double)
        .EndObject()
        .Key("eigenvector")
        .BeginArray();
    for (const EigenvectorComponent& c : m.eigenvector)
      json.BeginObject()
          .Field("state", c.state)
          .Field("magnitude", c.magnitude())
          .Field("phase_deg", c.phase_deg())
          .EndObject();
    json.EndArray();
  }
  json.EndObject();
}

void WriteModesJson(JsonWriter& json, const ModesAnalysis& a) {
  json.Field("axes", a.linear.axes == Axes::kStability ? "stability" : "body");
  if (a.coupling > kDecoupledBlocksTolerance) json.Field("coupling", a.coupling);
  json.Key("longitudinal");
  WriteBlock(json, kLongitudinalStates, a.linear.longitudinal, a.modes.longitudinal,
             a.longitudinal_approximations);
  json.Key("lateral");
  WriteBlock(json, kLateralStates, a.linear.lateral, a.modes.lateral, a.lateral_approximations);
}

void WriteHandlingQualitiesJson(JsonWriter& json, const FlyingQualities& fq,
                                const std::vector<Verdict>& verdicts) {
  json.BeginObject()
      .Field("class", ClassName(fq.aircraft_class))
      .Field("category", std::string(1, fq.category))
      .Key("verdicts")
      .BeginArray();
  for (const Verdict& v : verdicts) {
    json.BeginObject()
        .Field("criterion", v.criterion)
        .Field("paragraph", v.paragraph)
        .Field("value", v.value)
        .Field("unit", v.unit)
        .Key("level");
    if (v.level)
      json.Value(*v.level);
    else
      json.Null();
    json.Field("verdict", LevelName(v.level)).Field("limits", v.limits).EndObject();
  }
  json.EndArray().EndObject();
}

// ---------------------------------------------------------------------------------------
// Text

namespace {

std::string Opt(const std::optional<double>& v, const char* format) {
  return v ? fmt::format(fmt::runtime(format), *v) : std::string("-");
}

std::string Root(std::complex<double> z) {
  if (z.imag() == 0.0) return fmt::format("{:.6g}", z.real());
  return fmt::format("{:.6g} +/- {:.6g}i", z.real(), z.imag());
}

std::string Polynomial(const Eigen::Matrix<double, 5, 1>& c, const char* var) {
  std::string s = fmt::format("{}^4", var);
  for (int k = 1; k < 5; ++k) {
    s += fmt::format(" {} {:.6g}", c[k] < 0 ? '-' : '+', std::abs(c[k]));
    if (k < 4) s += k == 3 ? fmt::format(" {}", var) : fmt::format(" {}^{}", var, 4 - k);
  }
  return s;
}

// The dimensional figures of one root, one line; a neutral root has none but omega_n.
std::string FiguresText(const ModeFigures& f) {
  if (f.omega_n == 0.0)
    return "    neutral (eigenvalue 0): omega_n 0 rad/s; no zeta, period, time to half or "
           "double\n";
  std::string s = fmt::format("    omega_n {:.5g} rad/s, zeta {:.4g}, period {} s, ", f.omega_n,
                              f.zeta, Opt(f.period, "{:.4g}"));
  if (f.time_to_half)
    s += fmt::format("time to half {:.4g} s, cycles to half {}", *f.time_to_half,
                     Opt(f.cycles_to_half, "{:.4g}"));
  else
    s += fmt::format("time to double {} s, cycles to double {}", Opt(f.time_to_double, "{:.4g}"),
                     Opt(f.cycles_to_double, "{:.4g}"));
  return s + fmt::format(", log decrement {}\n", Opt(f.log_decrement, "{:.4g}"));
}

std::string ModesBlockText(const char* title, const char* time_hat, const BlockModes& b,
                           const std::vector<ApproximateMode>& approximations) {
  std::string s = fmt::format("\n{}\n", title);
  s += fmt::format("  characteristic polynomial   {}   (s in 1/s)\n",
                   Polynomial(b.characteristic_polynomial, "s"));
  s += fmt::format("  nondimensional ({})  {}\n", time_hat,
                   Polynomial(b.characteristic_polynomial_nondimensional, "l"));
  for (const Mode& m : b.modes) {
    const ModeFigures& f = m.dimensional;
    const ModeFigures& n = m.nondimensional;
    s += fmt::format("\n  {}\n", m.name);
    s += fmt::format("    eigenvalue       {} 1/s   (nondimensional {})\n", Root(f.eigenvalue),
                     Root(n.eigenvalue));
    if (m.coupled_eigenvalue)
      s += fmt::format("    coupled model    {} 1/s   (the root this mode becomes)\n",
                       Root(*m.coupled_eigenvalue));
    s += FiguresText(f);
    s += fmt::format("    nondimensional: omega_n {:.5g}, period {}, time to {} {}\n", n.omega_n,
                     Opt(n.period, "{:.5g}"), n.time_to_half ? "half" : "double",
                     Opt(n.time_to_half ? n.time_to_half : n.time_to_double, "{:.5g}"));
    s += "    eigenvector   magnitude   phase (deg)\n";
    for (const EigenvectorComponent& c : m.eigenvector) {
      const double phase = std::abs(c.phase_deg()) < 0.05 ? 0.0 : c.phase_deg();  // no "-0.0"
      s += fmt::format("      {:<9} {:11.6g} {:9.1f}\n", c.state, c.magnitude(), phase);
    }
    for (const ApproximateMode& a : approximations) {
      if (m.name != a.mode) continue;
      const std::optional<ApproximationError> e = ErrorOf(a, b);
      s += fmt::format("    approximation ({}) {}: omega_n {:.5g} rad/s", a.equation, a.name,
                       a.omega_n);
      s += e ? fmt::format(" ({:+.1f}%), zeta {:.4g} ({:+.3g})\n", 100.0 * e->omega_n_relative,
                           a.zeta, e->zeta_absolute)
             : fmt::format(", zeta {:.4g} (the exact root is neutral)\n", a.zeta);
    }
  }
  return s;
}

}  // namespace

std::string ModesText(const ModesAnalysis& a) {
  std::string s = a.trim ? TrimText(*a.trim)
                         : "trim       none: the stability-derivative model at its reference\n";
  s += fmt::format("axes       {}\n", a.linear.axes == Axes::kStability ? "stability" : "body");
  if (a.coupling > kDecoupledBlocksTolerance)
    s += fmt::format(
        "coupling   the aircraft is not symmetric: cross terms {:.3g} of the blocks' in the "
        "full model; the modes are the blocks', each with the coupled model's root\n",
        a.coupling);
  s += ModesBlockText("longitudinal  [u_hat = u/u0, alpha = w/u0, q_hat = q c/2u0, theta]",
                      "t_hat = 2 u0 t / c", a.modes.longitudinal, a.longitudinal_approximations);
  s += ModesBlockText("lateral  [beta = v/u0, p_hat = p b/2u0, r_hat = r b/2u0, phi, psi; y_E_hat]",
                      "t_hat = 2 u0 t / b", a.modes.lateral, a.lateral_approximations);
  return s;
}

std::string HandlingQualitiesText(const FlyingQualities& fq, const std::vector<Verdict>& verdicts) {
  std::string s = fmt::format("\nhandling qualities  MIL-F-8785C class {}, category {}\n",
                              ClassName(fq.aircraft_class), fq.category);
  for (const Verdict& v : verdicts) {
    const std::string value =
        std::isnan(v.value) ? "-"
                            : fmt::format("{:.4g}{}{}", v.value, v.unit.empty() ? "" : " ", v.unit);
    s += fmt::format("  {:<32} {:>14}  {:<19} ({}; par. {})\n", v.criterion, value,
                     LevelName(v.level), v.limits, v.paragraph);
  }
  return s;
}

}  // namespace flightsim::cli
