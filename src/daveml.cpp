// DAVE-ML 2.0 reader (include/flightsim/daveml.hpp): the file's element tree (xml_tree.hpp) is
// read and handed to the compiler (src/daveml_compiler.hpp), whose passes run here in order,
// with the checks every pass makes on an element.
#include "flightsim/daveml.hpp"

#include <cmath>
#include <memory>
#include <new>
#include <optional>

#include "daveml_compiler.hpp"
#include "input_file.hpp"
#include "xml_tree.hpp"

namespace flightsim::daveml {
namespace compile {

Model Compiler::Run() {
  if (root_.name != "DAVEfunc") Fail(root_, "root element is not DAVEfunc");
  for (const auto& c : root_.children) {
    const Element& e = *c;
    if (e.name == "fileHeader") continue;
    if (e.name == "variableDef") {
      ReadVariable(e);
    } else if (e.name == "breakpointDef") {
      ReadBreakpoints(e);
    } else if (e.name == "griddedTableDef") {
      const std::string& id = RequiredAttribute(e, "gtID");
      if (!table_defs_.emplace(id, &e).second) Fail(e, "gtID '" + id + "' defined twice");
    } else if (e.name == "function" || e.name == "checkData") {
      // read after every variableDef, breakpointDef and griddedTableDef
    } else {
      Fail(e, "DAVE-ML element not supported");
    }
  }
  function_of_.assign(model_.variables.size(), -1);
  for (const auto& c : root_.children)
    if (c->name == "function") ReadFunction(*c);
  for (std::size_t i = 0; i < model_.variables.size(); ++i)
    if (pending_math_.count(i) == 0 && function_of_[i] < 0 && !model_.variables[i].is_input &&
        std::isnan(model_.variables[i].initial) && model_.variables[i].is_output)
      Fail(*variable_elements_[i],
           "output '" + model_.variables[i].id + "' has no calculation, function or initialValue");
  EmitInputLimits();
  state_.assign(model_.variables.size(), kUnvisited);
  for (std::size_t i = 0; i < model_.variables.size(); ++i) Visit(static_cast<int>(i));
  for (const auto& c : root_.children)
    if (c->name == "checkData") ReadCheckData(*c);
  return std::move(model_);
}

void Compiler::Fail(const Element& e, const std::string& what) const {
  throw InputError(model_.file + ":" + std::to_string(e.line) + ": " + e.name + ": " + what);
}

const std::string& Compiler::RequiredAttribute(const Element& e, std::string_view key) const {
  const std::string* v = e.Attribute(key);
  if (v == nullptr) Fail(e, "attribute '" + std::string(key) + "' missing");
  return *v;
}

const Element& Compiler::RequiredChild(const Element& e, std::string_view name) const {
  const Element* c = e.Child(name);
  if (c == nullptr) Fail(e, "element '" + std::string(name) + "' missing");
  return *c;
}

double Compiler::NumberAttribute(const Element& e, std::string_view key, double fallback) const {
  const std::string* v = e.Attribute(key);
  if (v == nullptr) return fallback;
  const std::optional<double> x = ParseNumber(Trim(*v));
  if (!x || !std::isfinite(*x))
    Fail(e, "attribute " + std::string(key) + "='" + *v + "' is not a finite number");
  return *x;
}

double Compiler::Units(const Element& e, const std::string& units) const {
  const std::optional<double> si = UnitsToSi(units);
  if (!si) Fail(e, "units '" + units + "' not known to flightsim");
  return *si;
}

int Compiler::SlotOf(const Element& e, const std::string& id) const {
  const int slot = model_.Slot(id);
  if (slot < 0) Fail(e, "varID '" + id + "' names no variableDef");
  return slot;
}
}  // namespace compile

Model ParseModel(std::string_view xml, const std::string& file_name) {
  try {
    const std::unique_ptr<xml::Element> root = xml::ReadTree(xml, file_name);
    return compile::Compiler(*root, file_name).Run();
  } catch (const std::bad_alloc&) {
    throw InputError(file_name + ": the model (" + std::to_string(xml.size()) +
                     " bytes of XML) does not fit in the memory left to this process");
  }
}

Model LoadModel(const std::string& path) {
  return ParseModel(detail::ReadInputFile(path, {"DAVE-ML file", "a", xml::kMaxFileBytes,
                                                 "the F-16's largest model is 0.2 MB"}),
                    path);
}

}  // namespace flightsim::daveml
