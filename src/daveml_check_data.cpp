// DAVE-ML checkData read into the model's static shots (run by src/daveml_check.cpp).
#include <cmath>
#include <optional>
#include <string>
#include <utility>

#include "daveml_compiler.hpp"

namespace flightsim::daveml::compile {

// A signal's variable: by signalName (the variable's name) or varID.
int Compiler::SignalSlot(const Element& signal) const {
  if (const Element* n = signal.Child("signalName")) {
    const std::string name = Trim(n->text);
    const int slot = model_.SlotNamed(name);
    if (slot < 0) Fail(*n, "signal '" + name + "' names no variableDef");
    const std::string& units = model_.variables[slot].units;
    if (const Element* u = signal.Child("signalUnits"); u && Trim(u->text) != units)
      Fail(*u, "units '" + Trim(u->text) + "' of signal '" + name +
                   "' differ from its variableDef's '" + units + "'");
    return slot;
  }
  return SlotOf(signal, Trim(RequiredChild(signal, "varID").text));
}

double Compiler::SignalNumber(const Element& signal, std::string_view child) const {
  const Element& c = RequiredChild(signal, child);
  const std::string text = Trim(c.text);
  const std::optional<double> x = ParseNumber(text);
  if (!x || !std::isfinite(*x)) Fail(c, "'" + text + "' is not a finite number");
  return *x;
}

void Compiler::ReadSignals(const Element& list, bool outputs,
                           std::vector<CheckSignal>& into) const {
  for (const auto& s : list.children) {
    if (s->name != "signal") Fail(*s, "element not supported inside " + list.name);
    CheckSignal c;
    c.slot = SignalSlot(*s);
    c.value = SignalNumber(*s, "signalValue");
    if (outputs) {
      c.tolerance = s->Child("tol") ? SignalNumber(*s, "tol") : 0.0;
      if (c.tolerance < 0.0) Fail(*s->Child("tol"), "negative tolerance");
    }
    into.push_back(c);
  }
}

void Compiler::ReadCheckData(const Element& e) {
  for (const auto& c : e.children) {
    if (c->name != "staticShot") Fail(*c, "DAVE-ML element not supported inside checkData");
    StaticShot shot;
    shot.name = RequiredAttribute(*c, "name");
    shot.line = c->line;
    for (const auto& part : c->children) {
      if (part->name == "checkInputs")
        ReadSignals(*part, false, shot.inputs);
      else if (part->name == "checkOutputs")
        ReadSignals(*part, true, shot.outputs);
      else if (part->name == "internalValues")
        ReadSignals(*part, false, shot.internals);
      else if (part->name != "description")
        Fail(*part, "DAVE-ML element not supported inside staticShot");
    }
    if (shot.outputs.empty()) Fail(*c, "no checkOutputs signal");
    model_.shots.push_back(std::move(shot));
  }
}
}  // namespace flightsim::daveml::compile
