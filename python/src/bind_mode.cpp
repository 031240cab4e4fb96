// flightsim.Mode: one mode of a modal analysis, read lazily from the analysis it shares.
#include <algorithm>
#include <memory>
#include <string>
#include <tuple>
#include <utility>

#include "bindings.hpp"
#include "convert.hpp"

namespace flightsim::python {

namespace {

// A modal analysis shared by the Python objects of its modes, which read it lazily.
using SharedAnalysis = std::shared_ptr<const ModalAnalysis>;

// One mode as Python sees it (flightsim.Mode): its block and the analysis it belongs to; the
// dicts and lists a user may not ask for are built on access (the eigenvector once).
struct ModeView {
  SharedAnalysis analysis;
  const BlockModes* block;
  const std::vector<ApproximateMode>* approximations;  // the block's
  const Mode* mode;
  py::object eigenvector;  // state -> complex, built on first access
};

const char* BlockName(const BlockModes& b) {
  return b.block == Block::kLongitudinal ? "longitudinal" : "lateral";
}

// The mode a MIL-F-8785C criterion judges: its name's prefix ("short_period_damping"); the
// control anticipation parameter is the short period's.
bool Judges(const std::string& criterion, const std::string& mode) {
  if (criterion == "control_anticipation_parameter") return mode == "short_period";
  for (const char* name : {"short_period", "phugoid", "dutch_roll", "roll", "spiral"})
    if (criterion.rfind(std::string(name) + "_", 0) == 0) return mode == name;
  return false;
}

// The mode's object of `modes --json` (complex numbers as {"re", "im"}).
py::dict ModeJson(const Mode& m) {
  py::dict d = FiguresDict(m, ReIm);
  d["nondimensional"] = NondimensionalDict(m.nondimensional);
  py::list eigenvector;
  for (const EigenvectorComponent& c : m.eigenvector)
    eigenvector.append(py::dict("state"_a = c.state, "magnitude"_a = c.magnitude(),
                                "phase_deg"_a = c.phase_deg()));
  d["eigenvector"] = eigenvector;
  return d;
}

// The notes' approximations of the mode with their errors against it (ErrorOf).
py::list ApproximationsOf(const ModeView& v) {
  py::list out;
  for (const ApproximateMode& a : *v.approximations) {
    if (v.mode->name != a.mode) continue;
    py::object error = py::none();
    if (const std::optional<ApproximationError> e = ErrorOf(a, *v.block))
      error = py::dict("omega_n_relative"_a = e->omega_n_relative,
                       "zeta_absolute"_a = e->zeta_absolute);
    out.append(py::dict("name"_a = a.name, "equation"_a = a.equation, "mode"_a = a.mode,
                        "omega_n"_a = Number(a.omega_n), "zeta"_a = Number(a.zeta),
                        "eigenvalue"_a = a.eigenvalue, "error"_a = error));
  }
  return out;
}

// The file's MIL-F-8785C verdicts on the mode, as `modes --json`'s handling_qualities has them.
py::list VerdictsOf(const ModeView& v) {
  py::list out;
  for (const Verdict& e : v.analysis->verdicts)
    if (Judges(e.criterion, v.mode->name)) out.append(VerdictDict(e));
  return out;
}

// The worst Level of the verdicts on the mode; None without one.
py::object LevelOf(const ModeView& v) {
  std::optional<int> worst;
  for (const Verdict& e : v.analysis->verdicts)
    if (e.level && Judges(e.criterion, v.mode->name)) worst = std::max(worst.value_or(0), *e.level);
  return worst ? py::object(py::int_(*worst)) : py::none();
}

}  // namespace

py::list ModeList(ModalAnalysis&& analysis) {
  const SharedAnalysis shared = std::make_shared<const ModalAnalysis>(std::move(analysis));
  const ModesAnalysis& a = shared->analysis;
  py::list out;
  for (const auto& [block, approximations] :
       {std::pair{&a.modes.longitudinal, &a.longitudinal_approximations},
        std::pair{&a.modes.lateral, &a.lateral_approximations}})
    for (const Mode& m : block->modes)
      out.append(py::cast(ModeView{shared, block, approximations, &m, py::none()}));
  return out;
}

// Binds flightsim.Mode (ModeView) with its docstring and read-only properties.
void BindMode(py::module_& m) {
  using Figure = std::optional<double> ModeFigures::*;
  py::class_<ModeView> mode(m, "Mode",
                            R"(One mode of op.modes(), as `flightsim modes --json` has it.

A real root, or a complex pair listed once with its positive imaginary part. SI and
radians; None where a figure does not apply (no period for a real root ...).

Attributes (read-only):
  name: short_period, phugoid, roll, spiral, dutch_roll, or a descriptive name.
  block: "longitudinal" or "lateral".
  eigenvalue, eigenvalue_nondimensional: complex, 1/s and in the notes' time 2 u0 t / c
    (longitudinal) or 2 u0 t / b (lateral).
  coupled_eigenvalue: complex, 1/s: where the aircraft is not symmetric (a propeller) and
    its trim couples the blocks a little, the coupled model's root this mode becomes; else
    None.
  omega_n (rad/s), zeta, period (s), time_to_half, time_to_double (s), cycles_to_half,
    cycles_to_double, log_decrement: notes eqs. (5.5)-(5.8).
  nondimensional: dict of omega_n, period, time_to_half, time_to_double in that time.
  eigenvector: dict state -> complex in the notes' nondimensional variables, theta or phi
    normalised to 1.
  approximations: the notes' approximate forms of this mode (dicts: name, equation, mode,
    omega_n, zeta, eigenvalue as complex, error).
  verdicts: the MIL-F-8785C verdicts on it (dicts as the JSON's handling_qualities), and
  level: their worst Level (None without the file's flying_qualities).)");
  mode.def_property_readonly(
          "name", [](const ModeView& v) { return v.mode->name; },
          "short_period, phugoid, roll, spiral, dutch_roll, or a descriptive name.")
      .def_property_readonly(
          "block", [](const ModeView& v) { return BlockName(*v.block); },
          "\"longitudinal\" or \"lateral\".")
      .def_property_readonly(
          "eigenvalue", [](const ModeView& v) { return v.mode->dimensional.eigenvalue; },
          "The root, 1/s (complex; of a pair the one with positive imaginary part).")
      .def_property_readonly(
          "coupled_eigenvalue", [](const ModeView& v) { return v.mode->coupled_eigenvalue; },
          "The coupled model's root this mode becomes (1/s, complex), where the trim couples "
          "the blocks; else None.")
      .def_property_readonly(
          "eigenvalue_nondimensional",
          [](const ModeView& v) { return v.mode->nondimensional.eigenvalue; },
          "The root in the notes' nondimensional time (2 u0 t / c or 2 u0 t / b).")
      .def_property_readonly(
          "omega_n", [](const ModeView& v) { return Number(v.mode->dimensional.omega_n); },
          "Natural frequency |eigenvalue|, rad/s (notes eq. 5.5).")
      .def_property_readonly(
          "zeta", [](const ModeView& v) { return Number(v.mode->dimensional.zeta); },
          "Damping ratio -Re(eigenvalue) / omega_n (notes eq. 5.5); 0 for a neutral root.");
  for (const auto& [name, figure, doc] :
       {std::tuple<const char*, Figure, const char*>{
            "period", &ModeFigures::period, "2 pi / Im(eigenvalue), s; None for a real root."},
        {"time_to_half", &ModeFigures::time_to_half,
         "ln 2 / |Re(eigenvalue)|, s, of a decaying mode (notes eq. 5.6); else None."},
        {"time_to_double", &ModeFigures::time_to_double,
         "ln 2 / Re(eigenvalue), s, of a growing mode (notes eq. 5.6); else None."},
        {"cycles_to_half", &ModeFigures::cycles_to_half,
         "time_to_half / period (notes eq. 5.7); None where either is."},
        {"cycles_to_double", &ModeFigures::cycles_to_double,
         "time_to_double / period (notes eq. 5.7); None where either is."},
        {"log_decrement", &ModeFigures::log_decrement,
         "-Re(eigenvalue) period (notes eq. 5.8); None for a real root."}})
    mode.def_property_readonly(
        name, [figure = figure](const ModeView& v) { return Number(v.mode->dimensional.*figure); },
        doc);
  mode.def_property_readonly(
          "nondimensional",
          [](const ModeView& v) { return NondimensionalDict(v.mode->nondimensional); },
          "omega_n, period, time_to_half, time_to_double in the nondimensional time (a dict).")
      .def_property_readonly(
          "eigenvector",
          [](ModeView& v) {
            if (v.eigenvector.is_none()) {
              py::dict d;
              for (const EigenvectorComponent& c : v.mode->eigenvector) d[c.state] = c.value;
              v.eigenvector = d;
            }
            return v.eigenvector;
          },
          "State -> complex component in the notes' nondimensional variables (u_hat, alpha, "
          "q_hat, theta | beta, p_hat, r_hat, phi, psi, y_E_hat), theta or phi normalised to "
          "1; built on first access.")
      .def_property_readonly("approximations", &ApproximationsOf,
                             "The notes' approximate forms of this mode: dicts of name, "
                             "equation, mode, omega_n, zeta, eigenvalue (complex) and error "
                             "(omega_n_relative, zeta_absolute; None without the exact mode).")
      .def_property_readonly("verdicts", &VerdictsOf,
                             "The file's MIL-F-8785C verdicts on this mode: dicts as "
                             "`modes --json`'s handling_qualities.verdicts.")
      .def_property_readonly("level", &LevelOf,
                             "The worst Level (1..4) of the verdicts; None without one.")
      .def(
          "as_dict", [](const ModeView& v) { return ModeJson(*v.mode); },
          "The mode's object of `modes --json` (complex numbers as {\"re\", \"im\"}).")
      .def("__repr__", [](const ModeView& v) {
        const ModeFigures& f = v.mode->dimensional;
        return py::str("<flightsim.Mode {} eigenvalue={:.6g} omega_n={:.6g} zeta={:.6g}>")
            .format(v.mode->name, f.eigenvalue, f.omega_n, f.zeta);
      });
}
}  // namespace flightsim::python
