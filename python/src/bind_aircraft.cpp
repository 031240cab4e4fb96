// The Aircraft class and load, trim, reference: the aircraft and the operating points from it.
#include <memory>
#include <optional>
#include <string>

#include "bindings.hpp"
#include "convert.hpp"

namespace flightsim::python {

void BindAircraft(py::module_& m) {
  py::class_<Aircraft, std::shared_ptr<Aircraft>>(m, "Aircraft")
      .def_readonly("name", &Aircraft::name)
      .def_property_readonly("has_aerodynamics",
                             [](const Aircraft& a) { return a.aerodynamics.has_value(); })
      .def_property_readonly("has_stability_derivatives",
                             [](const Aircraft& a) { return a.stability_derivatives.has_value(); });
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

}  // namespace flightsim::python
