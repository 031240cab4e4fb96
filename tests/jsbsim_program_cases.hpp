// The JSBSim program tests' helpers: one <function> or component compiled and evaluated, the
// XML of an expression, and the message of the InputError a call throws.
#pragma once

#include <cctype>
#include <cstdio>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "../src/jsbsim_program.hpp"
#include "flightsim/errors.hpp"

namespace flightsim::testing {

using Inputs = std::vector<std::pair<std::string, double>>;

inline constexpr char kFile[] = "test.xml";

// The value of the <function> (or component, when `component`) in `xml` with `inputs` set.
inline double Value(const std::string& xml, const Inputs& inputs = {}, bool component = false) {
  const std::unique_ptr<xml::Element> tree = xml::ReadTree(xml, kFile);
  jsbsim::ProgramCompiler compiler(kFile);
  std::vector<int> slots;
  for (const auto& [property, value] : inputs) slots.push_back(compiler.Input(property));
  int out = 0;
  if (component) {
    compiler.DefineComponent(*tree, kFile);
    std::string name = *tree->Attribute("name");
    for (char& c : name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    out = compiler.Require(name.find('/') == std::string::npos ? "fcs/" + name : name);
  } else {
    out = compiler.Term(*tree, kFile);
  }
  const daveml::Model model = compiler.Compile();
  daveml::Workspace<double> w(model);
  for (std::size_t i = 0; i < slots.size(); ++i) w.slots[slots[i]] = inputs[i].second;
  daveml::Evaluate(model, w);
  return w.slots[out];
}

// <function> around one expression.
inline std::string F(const std::string& body) {
  return "<function name=\"aero/f\">" + body + "</function>";
}
inline std::string V(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", x);  // round trip
  return std::string("<value>") + text + "</value>";
}
inline std::string P(const std::string& p) { return "<property>" + p + "</property>"; }
inline std::string Op(const std::string& op, const std::string& args) {
  return "<" + op + ">" + args + "</" + op + ">";
}

// The message of the InputError `call` throws ("" when none).
template <typename Call>
std::string ErrorOf(Call&& call) {
  try {
    call();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// The message of the InputError compiling `xml` throws ("" when none).
inline std::string CompileError(const std::string& xml, const Inputs& inputs = {},
                                bool component = false) {
  return ErrorOf([&] { Value(xml, inputs, component); });
}

}  // namespace flightsim::testing
