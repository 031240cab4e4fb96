// The conversions of pipeline.hpp's values to Python (convert.hpp).
#include "convert.hpp"

#include <cmath>
#include <string>

namespace flightsim::python {

namespace {

py::list Names(const char* const* names, const int* indices, int n) {
  py::list out;
  for (int i = 0; i < n; ++i) out.append(names[indices ? indices[i] : i]);
  return out;
}

py::dict SystemDict(py::list states, py::list inputs, const Eigen::MatrixXd& A,
                    const Eigen::MatrixXd& B) {
  return py::dict("states"_a = states, "inputs"_a = inputs, "A"_a = A, "B"_a = B);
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

// The regulator figures as `loop --json`'s closed_loop.disturbance has them (peak, peak_time,
// recovery_time, residual; all None without figures).
py::dict RegulatorDict(const std::optional<RegulatorFigures>& f) {
  return py::dict("peak"_a = f ? Number(f->peak) : py::none(),
                  "peak_time"_a = f ? Number(f->peak_time) : py::none(),
                  "recovery_time"_a = f ? Number(f->recovery_time) : py::none(),
                  "residual"_a = f ? Number(f->residual) : py::none());
}

}  // namespace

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

py::dict NondimensionalDict(const ModeFigures& n) {
  return py::dict("omega_n"_a = Number(n.omega_n), "period"_a = Number(n.period),
                  "time_to_half"_a = Number(n.time_to_half),
                  "time_to_double"_a = Number(n.time_to_double));
}

py::dict VerdictDict(const Verdict& e) {
  return py::dict("criterion"_a = e.criterion, "paragraph"_a = e.paragraph,
                  "value"_a = Number(e.value), "unit"_a = e.unit,
                  "level"_a = e.level ? py::object(py::int_(*e.level)) : py::none(),
                  "verdict"_a = LevelName(e.level), "limits"_a = e.limits);
}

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
}  // namespace flightsim::python
