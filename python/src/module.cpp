// flightsim._flightsim: the compiled half of the Python module. It converts pipeline.hpp's
// values to Python (dicts with the keys of the CLI's JSON, NumPy arrays, complex numbers; the
// modes as flightsim.Mode objects that read the analysis lazily); the other classes a user
// sees are in flightsim/__init__.py. Heavy calls release the GIL.
//
// No argument is an Eigen type: Debian 12's pybind11 (2.10) loads one through NumPy's
// PyArray_CopyInto, a slot of NumPy's C-API table that NumPy 2 removed (it is null there), so
// the call jumps to address 0 before the function runs. Arguments are Python lists
// (std::vector, std::array); results may be Eigen (that direction uses slots NumPy 2 kept).
#include <pybind11/complex.h>
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <ctime>
#include <memory>
#include <string>
#include <tuple>
#include <utility>

#include "flightsim/errors.hpp"
#include "pipeline.hpp"

namespace py = pybind11;
using namespace py::literals;

namespace flightsim::python {
namespace {

// A number as the JSON has it: None where it does not exist (the JSON's null).
py::object Number(double v) { return std::isfinite(v) ? py::object(py::float_(v)) : py::none(); }
py::object Number(const std::optional<double>& v) { return v ? Number(*v) : py::none(); }

py::dict ConditionDict(const FlightCondition& c) {
  return py::dict("altitude"_a = c.altitude, "speed"_a = c.speed, "mach"_a = c.mach,
                  "density"_a = c.density, "gamma"_a = c.gamma);
}

py::dict TrimDict(const TrimResult& t) {
  return py::dict("alpha"_a = t.alpha, "beta"_a = t.beta, "theta"_a = t.theta, "phi"_a = t.phi,
                  "elevator"_a = t.elevator, "aileron"_a = t.aileron, "rudder"_a = t.rudder,
                  "throttle"_a = t.throttle, "thrust"_a = t.thrust, "residual"_a = t.residual,
                  "turn_rate"_a = t.turn_rate, "load_factor"_a = t.load_factor);
}

py::list Names(const char* const* names, const int* indices, int n) {
  py::list out;
  for (int i = 0; i < n; ++i) out.append(names[indices ? indices[i] : i]);
  return out;
}

py::dict SystemDict(py::list states, py::list inputs, const Eigen::MatrixXd& A,
                    const Eigen::MatrixXd& B) {
  return py::dict("states"_a = states, "inputs"_a = inputs, "A"_a = A, "B"_a = B);
}

py::dict LinearDict(const LinearizedAircraft& m) {
  py::dict d;
  d["axes"] = m.axes == Axes::kStability ? "stability" : "body";
  d["full"] = m.A_full ? py::object(SystemDict(Names(kStateNames, nullptr, kNumStates),
                                               Names(kControlNames, nullptr, kNumControls),
                                               *m.A_full, *m.B_full))
                       : py::none();
  d["longitudinal"] = SystemDict(Names(kStateNames, kLongitudinalStateIndices, 4),
                                 Names(kControlNames, kLongitudinalInputIndices, 2),
                                 m.longitudinal.A, m.longitudinal.B);
  d["lateral"] =
      SystemDict(Names(kStateNames, kLateralStateIndices, 5),
                 Names(kControlNames, kLateralInputIndices, 2), m.lateral.A, m.lateral.B);
  return d;
}

// `linearize --json`'s "outputs" (C and D over the body-axes states), and C_model, C over the
// states of the linear model it goes with (its axes).
py::dict OutputsDict(const Outputs& o) {
  return py::dict("axes"_a = "body", "sensor_x"_a = o.body.sensor_x,
                  "signals"_a = Names(kOutputSignalNames, nullptr, kNumOutputSignals),
                  "units"_a = Names(kOutputSignalUnits, nullptr, kNumOutputSignals),
                  "states"_a = Names(kStateNames, nullptr, kNumStates),
                  "inputs"_a = Names(kControlNames, nullptr, kNumControls), "C"_a = o.body.C,
                  "D"_a = o.body.D, "C_model"_a = o.C_model);
}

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

py::dict NondimensionalDict(const ModeFigures& n) {
  return py::dict("omega_n"_a = Number(n.omega_n), "period"_a = Number(n.period),
                  "time_to_half"_a = Number(n.time_to_half),
                  "time_to_double"_a = Number(n.time_to_double));
}

py::dict ReIm(std::complex<double> z) { return py::dict("re"_a = z.real(), "im"_a = z.imag()); }

// The figures of a mode as `modes --json` and `sweep --json` have them, after name and the
// eigenvalues (complex numbers as `complex`: a Python complex, or ReIm's {"re", "im"}).
template <typename Complex>
py::dict FiguresDict(const Mode& m, Complex complex) {
  const ModeFigures& f = m.dimensional;
  return py::dict("name"_a = m.name, "eigenvalue"_a = complex(f.eigenvalue),
                  "eigenvalue_nondimensional"_a = complex(m.nondimensional.eigenvalue),
                  "omega_n"_a = Number(f.omega_n), "zeta"_a = Number(f.zeta),
                  "period"_a = Number(f.period), "time_to_half"_a = Number(f.time_to_half),
                  "time_to_double"_a = Number(f.time_to_double),
                  "cycles_to_half"_a = Number(f.cycles_to_half),
                  "cycles_to_double"_a = Number(f.cycles_to_double),
                  "log_decrement"_a = Number(f.log_decrement));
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

// One MIL-F-8785C verdict as the JSON's handling_qualities.verdicts have it.
py::dict VerdictDict(const Verdict& e) {
  return py::dict("criterion"_a = e.criterion, "paragraph"_a = e.paragraph,
                  "value"_a = Number(e.value), "unit"_a = e.unit,
                  "level"_a = e.level ? py::object(py::int_(*e.level)) : py::none(),
                  "verdict"_a = LevelName(e.level), "limits"_a = e.limits);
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

// The Mode objects of an analysis: longitudinal first, fastest first within a block.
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

// One sweep point as an object of `flightsim sweep --json`'s points: condition, the loading
// where one was asked (mass, cg, cg_mac), then either error or trim, modes (the brief figures,
// complex numbers as {"re", "im"}), static_margin and, where the file has flying_qualities,
// handling_qualities.
py::dict SweepPointDict(const SweepPoint& p, const std::optional<FlyingQualities>& fq) {
  py::dict d;
  d["condition"] = p.condition ? ConditionDict(*p.condition)
                               : py::dict("altitude"_a = p.altitude, "speed"_a = Number(p.speed),
                                          "mach"_a = Number(p.mach));
  if (p.mass) d["mass"] = *p.mass;
  if (p.cg) d["cg"] = *p.cg;
  if (p.cg_mac) d["cg_mac"] = *p.cg_mac;
  if (!p.modes) {
    d["error"] = p.error;
    return d;
  }
  d["trim"] = TrimDict(*p.trim);
  py::list modes;
  for (const BlockModes* b : {&p.modes->longitudinal, &p.modes->lateral})
    for (const Mode& m : b->modes) modes.append(FiguresDict(m, ReIm));
  d["modes"] = modes;
  d["static_margin"] = Number(p.static_margin);
  if (fq) {
    py::list verdicts;
    for (const Verdict& v : p.levels) verdicts.append(VerdictDict(v));
    d["handling_qualities"] =
        py::dict("class"_a = ClassName(fq->aircraft_class),
                 "category"_a = std::string(1, fq->category), "verdicts"_a = verdicts);
  }
  return d;
}

// One run's samples: `t`, then the interface's CSV columns (with `prefix` and without the
// controls for the linear run beside a nonlinear one: its lin_* columns).
void AddRunColumns(const SimulationResult& r, const std::string& prefix, bool controls,
                   py::dict& columns) {
  const Eigen::MatrixXd signals = ResponseSignals(r);
  const int n = controls ? kNumResponseSignals : kNumResponseSignals - kNumControls;
  for (int i = 0; i < n; ++i)
    columns[py::str(prefix + kResponseSignalNames[i])] = Eigen::VectorXd(signals.col(i));
}

// The output-signal columns of a run (nz, nz_sensor, gamma, ay; none where not asked for).
void AddOutputColumns(const std::vector<ResponseOutputVector>& outputs, const std::string& prefix,
                      py::dict& columns) {
  if (outputs.empty()) return;
  for (int i = 0; i < kNumResponseOutputs; ++i) {
    Eigen::VectorXd column(static_cast<Eigen::Index>(outputs.size()));
    for (std::size_t k = 0; k < outputs.size(); ++k)
      column(static_cast<Eigen::Index>(k)) = outputs[k][i];
    columns[py::str(prefix + kResponseOutputNames[i])] = column;
  }
}

py::dict StatsDict(const IntegratorStats& s) {
  return py::dict("steps"_a = s.steps, "rhs_evaluations"_a = s.rhs_evaluations,
                  "jacobian_evaluations"_a = s.jacobian_evaluations,
                  "error_test_failures"_a = s.error_test_failures, "restarts"_a = s.restarts,
                  "method"_a = IntegrationMethodName(s.method),
                  "stiffness_ratio"_a = s.stiffness_ratio);
}

py::object Stop(const std::optional<SimulationResult>& r) {
  if (!r || !r->stop_reason) return py::none();
  return py::dict("t"_a = r->t_end, "reason"_a = *r->stop_reason);
}

// The runs as the CSV has them: t, the main run's columns (the nonlinear one where it ran),
// the linear run's lin_* beside a nonlinear one; and each run's stop and CVODE counters.
py::dict RunsDict(const Response& response) {
  const ResponseRuns& runs = response.runs;
  const SimulationResult& main = runs.nonlinear ? *runs.nonlinear : *runs.linear;
  const bool both = runs.nonlinear && runs.linear;
  py::dict columns;
  columns["t"] = main.trajectory.t;
  AddRunColumns(main, "", true, columns);
  if (both) AddRunColumns(*runs.linear, "lin_", false, columns);
  // The output signals (ResponseOutputsOf) after them, as --outputs: the main run's,
  // then the linear run's lin_* beside a nonlinear one.
  AddOutputColumns(response.outputs.nonlinear, "", columns);
  AddOutputColumns(response.outputs.linear, both ? "lin_" : "", columns);
  py::dict stats, stops;
  if (runs.nonlinear) stats["nonlinear"] = StatsDict(runs.nonlinear->stats);
  if (runs.linear) stats["linear"] = StatsDict(runs.linear->stats);
  return py::dict("columns"_a = columns, "stats"_a = stats, "start"_a = TrimDict(runs.start),
                  "stop_nonlinear"_a = Stop(runs.nonlinear), "stop_linear"_a = Stop(runs.linear));
}

py::dict DerivativesDict(const StabilityDerivativeSet& set) {
  const ReferenceFlight& ref = set.reference;
  py::dict nondimensional("CL0"_a = set.nondimensional.CL0, "CD0"_a = set.nondimensional.CD0),
      dimensional;
  for (const DerivativeRow& r : DerivativeRows(set)) {
    nondimensional[py::str(r.nondimensional)] = r.nondimensional_value;
    dimensional[py::str(r.dimensional)] = r.dimensional_value;
  }
  return py::dict("reference"_a = py::dict("u0"_a = ref.u0, "theta0"_a = ref.theta0,
                                           "density"_a = ref.rho, "Cw0"_a = ref.Cw0),
                  "nondimensional"_a = nondimensional, "dimensional"_a = dimensional);
}

// `tf --json`'s content, and with a grid `freq --json`'s.
py::dict TransferDict(const Transfer& t) {
  py::dict d("input"_a = t.block.input, "output"_a = t.block.output, "numerator"_a = t.tf.numerator,
             "denominator"_a = t.tf.denominator, "poles"_a = t.tf.poles, "zeros"_a = t.tf.zeros,
             "gain"_a = t.tf.gain, "dc_gain"_a = Number(t.tf.dc_gain));
  if (!t.bode.frequency.empty()) {
    py::list resonances;
    for (const Resonance& r : t.figures.resonances)
      resonances.append(py::dict("frequency"_a = r.frequency, "magnitude_db"_a = r.magnitude_db));
    d["frequency"] = t.bode.frequency;
    d["magnitude_db"] = t.bode.magnitude_db;
    d["phase_deg"] = t.bode.phase_deg;
    d["gain_crossovers"] = t.figures.gain_crossovers;
    d["resonances"] = resonances;
    d["bandwidth"] = Number(t.figures.bandwidth);
  }
  return d;
}

// `loop --json`'s open_loop, closed_loop and step objects (the poles as complex numbers), and
// the open loop L(s) as a state space for python-control.
// The signal of a PID term, LoopDesign::derivative_on or ::proportional_on, by its name.
LoopAction LoopActionNamed(const char* field, const std::string& name) {
  if (name == "error") return LoopAction::kError;
  if (name == "measurement") return LoopAction::kMeasurement;
  throw InputError(std::string(field) + ": must be \"error\" or \"measurement\", got \"" + name +
                   "\"");
}

// The LoopDesign of the keywords of loop and root_locus.
LoopDesign Design(double kp, double ki, double kd, double derivative_filter, double sensor_gain,
                  double sensor_lag, double washout, double actuator_lag, int sign,
                  const std::string& proportional_on, const std::string& derivative_on) {
  return {kp,
          ki,
          kd,
          derivative_filter,
          sensor_gain,
          sensor_lag,
          washout,
          actuator_lag,
          sign,
          LoopActionNamed("derivative_on", derivative_on),
          LoopActionNamed("proportional_on", proportional_on)};
}

// The regulator figures as `loop --json`'s closed_loop.disturbance has them (peak, peak_time,
// recovery_time, residual; all None without figures).
py::dict RegulatorDict(const std::optional<RegulatorFigures>& f) {
  return py::dict("peak"_a = f ? Number(f->peak) : py::none(),
                  "peak_time"_a = f ? Number(f->peak_time) : py::none(),
                  "recovery_time"_a = f ? Number(f->recovery_time) : py::none(),
                  "residual"_a = f ? Number(f->residual) : py::none());
}

py::dict LoopDict(const Loop& loop) {
  const LoopAnalysis& a = loop.analysis;
  const StabilityMargins& m = a.margins;
  py::list phase_crossovers, gain_crossovers;
  for (const PhaseCrossover& p : m.phase_crossovers)
    phase_crossovers.append(
        py::dict("frequency"_a = p.frequency, "gain_margin_db"_a = p.gain_margin_db));
  for (const GainCrossover& g : m.gain_crossovers)
    gain_crossovers.append(
        py::dict("frequency"_a = g.frequency, "phase_margin_deg"_a = g.phase_margin_deg));
  auto maybe = [](bool has, double v) { return has ? py::object(py::float_(v)) : py::none(); };
  const std::optional<StepFigures>& f = loop.step ? loop.step->figures : std::nullopt;
  auto figure = [&](auto member) { return f ? Number(member(*f)) : py::none(); };
  py::dict d(
      "disturbance"_a =
          loop.regulator
              ? py::object(py::dict(
                    "closed_loop"_a = RegulatorDict(loop.regulator->closed.figures),
                    "open_loop"_a = RegulatorDict(
                        loop.regulator->open ? loop.regulator->open->figures : std::nullopt)))
              : py::none(),
      "output"_a = loop.plant.block.output, "gust"_a = loop.plant.gust,
      "open_loop"_a = py::dict(
          "gain_margin_db"_a =
              maybe(m.gain_margin.has_value(), m.gain_margin ? m.gain_margin->gain_margin_db : 0),
          "phase_crossover"_a =
              maybe(m.gain_margin.has_value(), m.gain_margin ? m.gain_margin->frequency : 0),
          "phase_margin_deg"_a = maybe(m.phase_margin.has_value(),
                                       m.phase_margin ? m.phase_margin->phase_margin_deg : 0),
          "gain_crossover"_a =
              maybe(m.phase_margin.has_value(), m.phase_margin ? m.phase_margin->frequency : 0),
          "phase_crossovers"_a = phase_crossovers, "gain_crossovers"_a = gain_crossovers,
          "unstable_poles"_a = a.nyquist.open_loop_unstable,
          "encirclements"_a = a.nyquist.encirclements, "poles"_a = a.open_loop_tf.poles),
      "closed_loop"_a = py::dict("poles"_a = a.closed_loop_poles, "modes"_a = a.closed_loop_modes,
                                 "stable"_a = a.stable,
                                 "nyquist_unstable_poles"_a = a.nyquist.closed_loop_unstable,
                                 "states"_a = a.closed_loop.states),
      "step"_a = py::dict(
          "final_value"_a = figure([](const StepFigures& s) { return s.final_value; }),
          "rise_time"_a = figure([](const StepFigures& s) { return s.rise_time; }),
          "overshoot_percent"_a = figure([](const StepFigures& s) { return s.overshoot_percent; }),
          "settling_time"_a = figure([](const StepFigures& s) { return s.settling_time; })),
      "open_loop_system"_a =
          py::dict("A"_a = a.open_loop.A, "B"_a = a.open_loop.B, "C"_a = a.open_loop.C,
                   "D"_a = a.open_loop.D, "states"_a = a.open_loop.states));
  if (!loop.step) d["step"] = py::none();
  return d;
}

// `loop --locus --json`'s "locus": the gains and, per branch, the mode, the poles (complex) and
// the crossings of the imaginary axis.
py::dict LocusDict(const Locus& l) {
  py::list branches;
  for (const RootLocusBranch& b : l.locus.branches) {
    py::list crossings;
    for (const RootLocusCrossing& c : b.crossings)
      crossings.append(py::dict("gain"_a = c.gain, "frequency"_a = c.frequency,
                                "into_right_half_plane"_a = c.into_right_half_plane));
    branches.append(py::dict("mode"_a = b.mode, "poles"_a = b.poles, "crossings"_a = crossings));
  }
  return py::dict("output"_a = l.plant.block.output, "gains"_a = l.locus.gains,
                  "branches"_a = branches);
}

// The disturbance input by its name, as `loop --disturbance` names it.
LoopInput DisturbanceNamed(const std::string& name) {
  if (name == "gust") return kGustInput;
  if (name == "noise") return kNoiseInput;
  if (name == "input") return kInputDisturbance;
  throw InputError("disturbance: must be \"gust\", \"noise\" or \"input\", got \"" + name + "\"");
}

// A library call with the GIL released: it touches no Python object.
template <typename F>
auto WithoutGil(F&& call) -> decltype(call()) {
  py::gil_scoped_release release;
  return call();
}

// The CPU time of the calling thread, s (what Python's time.thread_time() reads).
double ThreadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

Axes ParseAxes(const std::string& axes) {
  if (axes == "stability") return Axes::kStability;
  if (axes == "body") return Axes::kBody;
  throw InputError("axes: must be 'stability' or 'body', got '" + axes + "'");
}

}  // namespace
}  // namespace flightsim::python

PYBIND11_MODULE(_flightsim, m) {
  using namespace flightsim;
  using namespace flightsim::python;
  using flightsim::python::OperatingPoint;  // not the facade's, which it holds
  m.doc() = "flightsim's C++ library (use the `flightsim` package, not this module)";

  // InputError is a ValueError (bad input: exit status 1 on the command line), NoSolutionError
  // a RuntimeError (no solution: exit status 2). CoupledFlightError is an InputError.
  static py::exception<InputError> input_error(m, "InputError", PyExc_ValueError);
  static py::exception<NoSolutionError> no_solution_error(m, "NoSolutionError", PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      input_error(e.what());
    } catch (const NoSolutionError& e) {
      no_solution_error(e.what());
    }
  });

  BindMode(m);

  py::class_<Aircraft, std::shared_ptr<Aircraft>>(m, "Aircraft")
      .def_readonly("name", &Aircraft::name)
      .def_property_readonly("has_aerodynamics",
                             [](const Aircraft& a) { return a.aerodynamics.has_value(); })
      .def_property_readonly("has_stability_derivatives",
                             [](const Aircraft& a) { return a.stability_derivatives.has_value(); });

  py::class_<OperatingPoint>(m, "OperatingPoint")
      .def_property_readonly(
          "condition", [](const OperatingPoint& p) { return ConditionDict(p.point.condition); })
      .def_property_readonly("trim",
                             [](const OperatingPoint& p) {
                               return p.point.trim ? py::object(TrimDict(*p.point.trim))
                                                   : py::none();
                             })
      .def_property_readonly(
          "glide", [](const OperatingPoint& p) { return p.point.trim && p.point.trim->glide; })
      .def(
          "linearize",
          [](const OperatingPoint& p, const std::string& axes, double sensor_x) {
            const Axes a = ParseAxes(axes);
            auto [model, outputs] = WithoutGil([&] {
              LinearizedAircraft model = LinearModel(p, a);
              std::optional<Outputs> outputs = OutputsAt(p, model, sensor_x);
              return std::pair(std::move(model), std::move(outputs));
            });
            py::dict d = LinearDict(model);
            d["outputs"] = outputs ? py::object(OutputsDict(*outputs)) : py::none();
            return d;
          },
          "axes"_a = "stability", "sensor_x"_a = 0.0)
      .def(
          "modes",
          [](const OperatingPoint& p, const std::string& axes) {
            const Axes a = ParseAxes(axes);
            return ModeList(WithoutGil([&] { return Analyse(p, a); }));
          },
          "axes"_a = "stability");

  m.def(
      "derivatives",
      [](const OperatingPoint& p) {
        return DerivativesDict(WithoutGil([&] { return Derivatives(p); }));
      },
      "point"_a);
  m.def(
      "transfer",
      [](const OperatingPoint& p, const std::string& input, const std::string& output,
         const std::vector<double>& frequencies) {
        return TransferDict(WithoutGil([&] { return TransferAt(p, input, output, frequencies); }));
      },
      "point"_a, "input"_a, "output"_a, "frequencies"_a = std::vector<double>{});
  m.def("log_space", &FrequencyGrid, "w_min"_a, "w_max"_a, "points"_a);
  m.def(
      "loop",
      [](const OperatingPoint& p, const std::string& input,
         const std::vector<std::pair<std::string, double>>& measure, double kp, double ki,
         double kd, double derivative_filter, double sensor_gain, double sensor_lag, double washout,
         double actuator_lag, int sign, double reference, const std::string& proportional_on,
         const std::string& derivative_on, std::optional<double> sensor_x,
         std::optional<std::string> disturbance, double disturbance_amplitude) {
        const LoopDesign design =
            Design(kp, ki, kd, derivative_filter, sensor_gain, sensor_lag, washout, actuator_lag,
                   sign, proportional_on, derivative_on);
        std::optional<Disturbance> d;
        if (disturbance) d = Disturbance{DisturbanceNamed(*disturbance), disturbance_amplitude};
        return LoopDict(
            WithoutGil([&] { return LoopAt(p, input, measure, design, reference, sensor_x, d); }));
      },
      "point"_a, "input"_a, "measure"_a, "kp"_a, "ki"_a, "kd"_a, "derivative_filter"_a,
      "sensor_gain"_a, "sensor_lag"_a, "washout"_a, "actuator_lag"_a, "sign"_a, "reference"_a,
      "proportional_on"_a = "error", "derivative_on"_a = "error", "sensor_x"_a = py::none(),
      "disturbance"_a = py::none(), "disturbance_amplitude"_a = 1.0);
  m.def(
      "root_locus",
      [](const OperatingPoint& p, const std::string& input,
         const std::vector<std::pair<std::string, double>>& measure, double kp, double ki,
         double kd, double derivative_filter, double sensor_gain, double sensor_lag, double washout,
         double actuator_lag, int sign, double min_gain, double max_gain, int points,
         const std::string& proportional_on, const std::string& derivative_on,
         std::optional<double> sensor_x) {
        const LoopDesign design =
            Design(kp, ki, kd, derivative_filter, sensor_gain, sensor_lag, washout, actuator_lag,
                   sign, proportional_on, derivative_on);
        return LocusDict(WithoutGil([&] {
          return LocusAt(p, input, measure, design, sensor_x, min_gain, max_gain, points);
        }));
      },
      "point"_a, "input"_a, "measure"_a, "kp"_a, "ki"_a, "kd"_a, "derivative_filter"_a,
      "sensor_gain"_a, "sensor_lag"_a, "washout"_a, "actuator_lag"_a, "sign"_a, "min_gain"_a,
      "max_gain"_a, "points"_a, "proportional_on"_a = "error", "derivative_on"_a = "error",
      "sensor_x"_a = py::none());
  // A time response: the inputs from a pulse (`shape` step, impulse or doublet of `input`) or
  // from a history in the CSV form of `sim --inputs` (`history`: its text, named `source` in
  // messages; or `history_path`, a file).
  m.def(
      "respond",
      [](const OperatingPoint& p, const std::string& shape, const std::string& input,
         double amplitude, double width, double start, const std::string& history,
         const std::string& history_path, const std::string& source, std::optional<double> duration,
         std::optional<double> rate, double rtol, double atol, const std::string& method,
         std::optional<std::array<double, 3>> wind, bool nonlinear, bool linear, bool outputs,
         double sensor_x) {
        const Response response = WithoutGil([&] {
          ResponseArguments a;
          if (!history_path.empty())
            a.inputs = LoadInputHistory(history_path);
          else if (shape == "history")
            a.inputs = ParseInputHistory(history, source);
          else
            try {
              a.inputs = PulseHistory(shape, input, amplitude, width, start);
            } catch (const InputError& e) {
              throw InputError(KeywordsForFields(e.what()));
            }
          // Unless given, the history's last time (sim), else 60 s, as the command line.
          const double last = shape == "history" ? a.inputs.rows().back().t : 0.0;
          a.options.duration = duration.value_or(last > 0.0 ? last : 60.0);
          // Unless given, the rate that shows the fastest mode, as the command line.
          a.options.rate = rate ? *rate : ResponseRateAt(*p.aircraft, p.point).rate;
          a.options.integrator.rtol = rtol;
          a.options.integrator.atol = atol;
          a.options.integrator.method = IntegrationMethodNamed(method);
          if (wind) a.wind = Eigen::Vector3d((*wind)[0], (*wind)[1], (*wind)[2]);
          a.nonlinear = nonlinear;
          a.linear = linear;
          a.outputs = outputs;
          a.sensor_x = sensor_x;
          return Respond(p, a);
        });
        return RunsDict(response);
      },
      "point"_a, "shape"_a, "input"_a = "", "amplitude"_a = 0.0, "width"_a = 0.0, "start"_a = 0.0,
      "history"_a = "", "history_path"_a = "", "source"_a = "inputs", "duration"_a = py::none(),
      "rate"_a = py::none(), "rtol"_a = 1e-8, "atol"_a = 1e-8, "method"_a = "auto",
      "wind"_a = py::none(), "nonlinear"_a = true, "linear"_a = false, "outputs"_a = false,
      "sensor_x"_a = 0.0);
  // For bench/python_overhead.py: the seconds `repeat` calls of TrimAircraft ("trim") or of
  // Analyse at its trim ("modes") take inside C++, the baseline of the Python call overhead:
  // (wall clock, this thread's CPU time), the second not counting the time other processes
  // of a loaded machine hold the core.
  m.def(
      "facade_seconds",
      [](const std::shared_ptr<Aircraft>& aircraft, const std::string& call, int repeat) {
        return WithoutGil([&] {
          const OperatingPoint point = TrimAircraft(aircraft, {});
          const auto start = std::chrono::steady_clock::now();
          const double cpu_start = ThreadCpuSeconds();
          for (int i = 0; i < repeat; ++i)
            if (call == "trim")
              TrimAircraft(aircraft, {});
            else
              Analyse(point, Axes::kStability);
          const double cpu = ThreadCpuSeconds() - cpu_start;
          return std::pair(
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), cpu);
        });
      },
      "aircraft"_a, "call"_a, "repeat"_a);
  m.def("max_sweep_points", [] { return kMaxSweepPoints; });
  m.def(
      "sweep",
      [](const std::shared_ptr<Aircraft>& aircraft, const std::vector<double>& altitudes,
         const std::vector<double>& speeds, const std::vector<double>& machs, unsigned threads,
         bool glide, std::optional<double> throttle, std::optional<double> mass,
         std::optional<double> cg, std::optional<double> cg_mac, const std::vector<double>& masses,
         const std::vector<double>& cgs, const std::vector<double>& cg_macs) {
        const SweepArguments arguments{altitudes,          speeds, machs, threads, glide, throttle,
                                       {mass, cg, cg_mac}, masses, cgs,   cg_macs};
        std::vector<SweepPoint> points;
        WithoutGil([&] {
          SweepAircraft(aircraft, arguments, [&](const SweepPoint& p) { points.push_back(p); });
        });
        py::list out;
        for (const SweepPoint& p : points)
          out.append(SweepPointDict(p, aircraft->flying_qualities));
        return out;
      },
      "aircraft"_a, "altitudes"_a, "speeds"_a, "machs"_a, "threads"_a = 0, "glide"_a = false,
      "throttle"_a = py::none(), "mass"_a = py::none(), "cg"_a = py::none(),
      "cg_mac"_a = py::none(), "masses"_a = std::vector<double>{}, "cgs"_a = std::vector<double>{},
      "cg_macs"_a = std::vector<double>{});
  m.def(
      "load",
      [](const std::string& path) {
        const LoadedFile file = WithoutGil([&] { return Load(path); });
        return py::make_tuple(std::const_pointer_cast<Aircraft>(file.aircraft), file.warnings);
      },
      "path"_a);
  m.def(
      "trim",
      [](const std::shared_ptr<Aircraft>& aircraft, std::optional<double> altitude,
         std::optional<double> speed, std::optional<double> mach, std::optional<double> gamma,
         std::optional<double> turn_rate, std::optional<double> bank,
         std::optional<double> sideslip, std::optional<double> load_factor, bool glide,
         std::optional<double> throttle, std::optional<double> mass, std::optional<double> cg,
         std::optional<double> cg_mac) {
        const TrimArguments args{altitude, speed,       mach,  gamma,    turn_rate,         bank,
                                 sideslip, load_factor, glide, throttle, {mass, cg, cg_mac}};
        return WithoutGil([&] { return TrimAircraft(aircraft, args); });
      },
      "aircraft"_a, "altitude"_a, "speed"_a, "mach"_a, "gamma"_a, "turn_rate"_a, "bank"_a,
      "sideslip"_a, "load_factor"_a, "glide"_a = false, "throttle"_a = py::none(),
      "mass"_a = py::none(), "cg"_a = py::none(), "cg_mac"_a = py::none());
  m.def(
      "reference", [](const std::shared_ptr<Aircraft>& aircraft) { return Reference(aircraft); },
      "aircraft"_a);
}
