// The conversions of pipeline.hpp's values to Python: dicts with the keys of the CLI's JSON,
// NumPy arrays, complex numbers; shared by the bindings (module.cpp, bind_*.cpp).
#pragma once

#include <cmath>
#include <complex>
#include <optional>

#include "bindings.hpp"
#include "pipeline.hpp"

namespace flightsim::python {

namespace py = pybind11;
using namespace py::literals;

// A number as the JSON has it: None where it does not exist (the JSON's null).
inline py::object Number(double v) {
  return std::isfinite(v) ? py::object(py::float_(v)) : py::none();
}
inline py::object Number(const std::optional<double>& v) { return v ? Number(*v) : py::none(); }

py::dict ConditionDict(const FlightCondition& c);
py::dict TrimDict(const TrimResult& t);

// `linearize --json`'s models: the axes, the full system (or None) and the two blocks.
py::dict LinearDict(const LinearizedAircraft& m);

// `linearize --json`'s "outputs" (C and D over the body-axes states), and C_model, C over the
// states of the linear model it goes with (its axes).
py::dict OutputsDict(const Outputs& o);

// A mode's omega_n, period, time_to_half, time_to_double in the nondimensional time.
py::dict NondimensionalDict(const ModeFigures& n);

inline py::dict ReIm(std::complex<double> z) {
  return py::dict("re"_a = z.real(), "im"_a = z.imag());
}

// The figures of a mode as `modes --json` and `sweep --json` have them, after name and the
// eigenvalues (complex numbers as `complex`: a Python complex, or ReIm's {"re", "im"}).
template <typename Complex>
py::dict FiguresDict(const Mode& m, Complex complex) {
  const ModeFigures& f = m.dimensional;
  py::dict d("name"_a = m.name, "eigenvalue"_a = complex(f.eigenvalue),
             "eigenvalue_nondimensional"_a = complex(m.nondimensional.eigenvalue));
  if (m.coupled_eigenvalue) d["coupled_eigenvalue"] = complex(*m.coupled_eigenvalue);
  for (auto [key, value] : {std::pair<const char*, py::object>{"omega_n", Number(f.omega_n)},
                            {"zeta", Number(f.zeta)},
                            {"period", Number(f.period)},
                            {"time_to_half", Number(f.time_to_half)},
                            {"time_to_double", Number(f.time_to_double)},
                            {"cycles_to_half", Number(f.cycles_to_half)},
                            {"cycles_to_double", Number(f.cycles_to_double)},
                            {"log_decrement", Number(f.log_decrement)}})
    d[key] = value;
  return d;
}

// One MIL-F-8785C verdict as the JSON's handling_qualities.verdicts have it.
py::dict VerdictDict(const Verdict& e);

// One sweep point as an object of `flightsim sweep --json`'s points: condition, the loading
// where one was asked (mass, cg, cg_mac), then either error or trim, modes (the brief figures,
// complex numbers as {"re", "im"}), static_margin and, where the file has flying_qualities,
// handling_qualities.
py::dict SweepPointDict(const SweepPoint& p, const std::optional<FlyingQualities>& fq);

// The runs as the CSV has them: t, the main run's columns (the nonlinear one where it ran),
// the linear run's lin_* beside a nonlinear one; and each run's stop and CVODE counters.
py::dict RunsDict(const Response& response);

// `derivs --json`'s content: the reference flight, the nondimensional and dimensional sets.
py::dict DerivativesDict(const StabilityDerivativeSet& set);

// `tf --json`'s content, and with a grid `freq --json`'s.
py::dict TransferDict(const Transfer& t);

// `loop --json`'s open_loop, closed_loop and step objects (the poles as complex numbers), and
// the open loop L(s) as a state space for python-control.
py::dict LoopDict(const Loop& loop);

// `loop --locus --json`'s "locus": the gains and, per branch, the mode, the poles (complex) and
// the crossings of the imaginary axis.
py::dict LocusDict(const Locus& l);

}  // namespace flightsim::python
