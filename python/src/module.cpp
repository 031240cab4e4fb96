// flightsim._flightsim: the compiled half of the Python module. Here the module: its exceptions
// and its parts (bindings.hpp) in order. It converts pipeline.hpp's values to Python
// (convert.hpp: dicts with the keys of the CLI's JSON, NumPy arrays, complex numbers; the modes
// as flightsim.Mode objects that read the analysis lazily, bind_mode.cpp); the other classes a
// user sees are in flightsim/__init__.py. Heavy calls release the GIL.
//
// No argument is an Eigen type: Debian 12's pybind11 (2.10) loads one through NumPy's
// PyArray_CopyInto, a slot of NumPy's C-API table that NumPy 2 removed (it is null there), so
// the call jumps to address 0 before the function runs. Arguments are Python lists
// (std::vector, std::array); results may be Eigen (that direction uses slots NumPy 2 kept).
#include <exception>

#include "bindings.hpp"
#include "flightsim/errors.hpp"

namespace py = pybind11;

PYBIND11_MODULE(_flightsim, m) {
  using namespace flightsim;
  using namespace flightsim::python;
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
  BindAircraft(m);
  BindOperatingPoint(m);
  BindAnalyses(m);
  BindBench(m);
}
