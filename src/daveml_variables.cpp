// DAVE-ML variableDefs read into the model's variables, limits and pending calculations.
#include <limits>
#include <utility>

#include "daveml_compiler.hpp"

namespace flightsim::daveml::compile {

void Compiler::ReadVariable(const Element& e) {
  Variable v;
  v.id = RequiredAttribute(e, "varID");
  v.name = RequiredAttribute(e, "name");
  v.units = RequiredAttribute(e, "units");
  v.si_scale = Units(e, v.units);
  v.line = e.line;
  v.initial = NumberAttribute(e, "initialValue", v.initial);
  v.is_input = e.Child("isInput") != nullptr;
  v.is_output = e.Child("isOutput") != nullptr;
  const int slot = static_cast<int>(model_.variables.size());
  if (!model_.slot_of_id.emplace(v.id, slot).second) Fail(e, "varID '" + v.id + "' defined twice");
  model_.slot_of_name.emplace(v.name, slot);
  const double inf = std::numeric_limits<double>::infinity();
  limits_.emplace_back(NumberAttribute(e, "minValue", -inf), NumberAttribute(e, "maxValue", inf));
  if (limits_.back().first > limits_.back().second) Fail(e, "minValue above maxValue");
  for (const auto& c : e.children) {
    const std::string& n = c->name;
    if (n == "description" || n == "isInput" || n == "isOutput" || n == "isStdAIAA" ||
        n == "isState" || n == "isStateDeriv" || n == "provenance" || n == "provenanceRef" ||
        n == "uncertainty")
      continue;
    if (n != "calculation") Fail(*c, "element not supported inside variableDef");
    if (v.is_input) Fail(*c, "input '" + v.id + "' has a calculation");
    const Element& math = RequiredChild(*c, "math");
    if (math.children.size() != 1) Fail(math, "needs exactly one expression");
    if (!pending_math_.emplace(model_.variables.size(), &math).second)
      Fail(*c, "second calculation");
  }
  variable_elements_.push_back(&e);
  model_.variables.push_back(std::move(v));
}
}  // namespace flightsim::daveml::compile
