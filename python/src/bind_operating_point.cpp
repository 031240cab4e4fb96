// The OperatingPoint class: the condition, the trim, the linear model and the modes at a point.
#include <optional>
#include <string>
#include <utility>

#include "bindings.hpp"
#include "convert.hpp"
#include "flightsim/errors.hpp"

namespace flightsim::python {

namespace {

Axes ParseAxes(const std::string& axes) {
  if (axes == "stability") return Axes::kStability;
  if (axes == "body") return Axes::kBody;
  throw InputError("axes: must be 'stability' or 'body', got '" + axes + "'");
}

}  // namespace

void BindOperatingPoint(py::module_& m) {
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
}

}  // namespace flightsim::python
