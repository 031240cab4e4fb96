// The parts of the module flightsim._flightsim (module.cpp calls them in order) and what they
// share: each Bind* adds its classes and functions to the module.
#pragma once

// The same casters in every file of the module (pybind11 requires it: a type converted
// differently in two files breaks the one definition rule).
#include <pybind11/complex.h>
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "pipeline.hpp"

namespace flightsim::python {

namespace py = pybind11;

// A library call with the GIL released: it touches no Python object.
template <typename F>
auto WithoutGil(F&& call) -> decltype(call()) {
  py::gil_scoped_release release;
  return call();
}

// flightsim.Mode (bind_mode.cpp), and the Mode objects of an analysis: longitudinal first,
// fastest first within a block.
void BindMode(py::module_& m);
py::list ModeList(ModalAnalysis&& analysis);

// The Aircraft class and the functions that make it or start from it: load, trim, reference.
void BindAircraft(py::module_& m);

// The OperatingPoint class: its condition, trim, linear model and modes.
void BindOperatingPoint(py::module_& m);

// The analyses at an operating point or of an aircraft: derivatives, transfer, log_space, loop,
// root_locus, respond, max_sweep_points, sweep.
void BindAnalyses(py::module_& m);

// facade_seconds: the bench's timing of the facade inside C++ (bench/python_overhead.py).
void BindBench(py::module_& m);

}  // namespace flightsim::python
