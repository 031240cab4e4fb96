// DAVE-ML 2.0 reader (include/flightsim/daveml.hpp): the file's element tree (xml_tree.hpp) is
// checked and compiled into the flat program.
#include "flightsim/daveml.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cstring>
#include <map>
#include <memory>

#include "input_file.hpp"
#include "xml_tree.hpp"

namespace flightsim::daveml {
namespace {

constexpr int kMaxDependencyChain = 2000;  // variables each using the next

using xml::Element;
using xml::ParseNumber;
using xml::ReadTree;
using xml::Trim;

struct Function {
  const Element* element = nullptr;
  std::vector<int> inputs;  // slots
  std::vector<double> min, max;
  int output = -1;
  int table = -1;
};

class Compiler {
 public:
  Compiler(const Element& root, std::string file) : root_(root) { model_.file = std::move(file); }

  Model Run() {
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
        Fail(*variable_elements_[i], "output '" + model_.variables[i].id +
                                         "' has no calculation, function or initialValue");
    EmitInputLimits();
    state_.assign(model_.variables.size(), kUnvisited);
    for (std::size_t i = 0; i < model_.variables.size(); ++i) Visit(static_cast<int>(i), nullptr);
    for (const auto& c : root_.children)
      if (c->name == "checkData") ReadCheckData(*c);
    return std::move(model_);
  }

 private:
  enum VisitState { kUnvisited, kVisiting, kDone };

  [[noreturn]] void Fail(const Element& e, const std::string& what) const {
    throw InputError(model_.file + ":" + std::to_string(e.line) + ": " + e.name + ": " + what);
  }

  const std::string& RequiredAttribute(const Element& e, std::string_view key) const {
    const std::string* v = e.Attribute(key);
    if (v == nullptr) Fail(e, "attribute '" + std::string(key) + "' missing");
    return *v;
  }

  const Element& RequiredChild(const Element& e, std::string_view name) const {
    const Element* c = e.Child(name);
    if (c == nullptr) Fail(e, "element '" + std::string(name) + "' missing");
    return *c;
  }

  double NumberAttribute(const Element& e, std::string_view key, double fallback) const {
    const std::string* v = e.Attribute(key);
    if (v == nullptr) return fallback;
    const std::optional<double> x = ParseNumber(Trim(*v));
    if (!x || !std::isfinite(*x))
      Fail(e, "attribute " + std::string(key) + "='" + *v + "' is not a finite number");
    return *x;
  }

  double Units(const Element& e, const std::string& units) const {
    const std::optional<double> si = UnitsToSi(units);
    if (!si) Fail(e, "units '" + units + "' not known to flightsim");
    return *si;
  }

  int SlotOf(const Element& e, const std::string& id) const {
    const int slot = model_.Slot(id);
    if (slot < 0) Fail(e, "varID '" + id + "' names no variableDef");
    return slot;
  }

  // Comma- or blank-separated finite numbers (bpVals, dataTable).
  std::vector<double> NumberList(const Element& e) const {
    std::vector<double> values;
    const std::string& text = e.text;
    std::size_t i = 0;
    while (true) {
      while (i < text.size() && std::strchr(" \t\r\n,", text[i]) != nullptr && text[i] != '\0') ++i;
      if (i >= text.size()) break;
      std::size_t j = i;
      while (j < text.size() && std::strchr(" \t\r\n,", text[j]) == nullptr) ++j;
      const std::string_view token(text.data() + i, j - i);
      const std::optional<double> x = ParseNumber(token);
      if (!x)
        Fail(e, "value " + std::to_string(values.size() + 1) + " '" + std::string(token) +
                    "' is not a number");
      if (!std::isfinite(*x))
        Fail(e, "value " + std::to_string(values.size() + 1) + " '" + std::string(token) +
                    "' is not finite");
      values.push_back(*x);
      i = j;
    }
    return values;
  }

  void ReadVariable(const Element& e) {
    Variable v;
    v.id = RequiredAttribute(e, "varID");
    v.name = RequiredAttribute(e, "name");
    v.units = RequiredAttribute(e, "units");
    v.si_scale = Units(e, v.units);
    v.line = e.line;
    v.initial = NumberAttribute(e, "initialValue", v.initial);
    v.is_input = e.Child("isInput") != nullptr;
    v.is_output = e.Child("isOutput") != nullptr;
    if (model_.Slot(v.id) >= 0) Fail(e, "varID '" + v.id + "' defined twice");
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

  void ReadBreakpoints(const Element& e) {
    const std::string& id = RequiredAttribute(e, "bpID");
    const Element& vals = RequiredChild(e, "bpVals");
    TableAxis axis;
    axis.name = id;
    axis.breakpoints = NumberList(vals);
    if (axis.breakpoints.size() < 2)
      Fail(vals, "breakpointDef '" + id + "' has " + std::to_string(axis.breakpoints.size()) +
                     " breakpoints, needs at least 2");
    for (std::size_t i = 1; i < axis.breakpoints.size(); ++i)
      if (!(axis.breakpoints[i] > axis.breakpoints[i - 1]))
        Fail(vals, "breakpointDef '" + id + "' breakpoints not strictly increasing (" +
                       FormatNumber(axis.breakpoints[i]) + " after " +
                       FormatNumber(axis.breakpoints[i - 1]) + ")");
    if (!breakpoints_.emplace(id, axis).second) Fail(e, "bpID '" + id + "' defined twice");
  }

  // A griddedTableDef (or inline griddedTable) into a table over the function's inputs.
  GriddedTable ReadTable(const Element& e, const Function& f,
                         std::vector<std::string>& bp_ids) const {
    GriddedTable table;
    table.name = e.Attribute("name") ? *e.Attribute("name") : RequiredAttribute(*f.element, "name");
    const Element& refs = RequiredChild(e, "breakpointRefs");
    for (const auto& r : refs.children) {
      if (r->name != "bpRef") Fail(*r, "element not supported inside breakpointRefs");
      const std::string& id = RequiredAttribute(*r, "bpID");
      const auto it = breakpoints_.find(id);
      if (it == breakpoints_.end()) Fail(*r, "bpID '" + id + "' names no breakpointDef");
      table.axes.push_back(it->second);
      bp_ids.push_back(id);
    }
    if (table.axes.size() != f.inputs.size())
      Fail(e, "table '" + table.name + "' has " + std::to_string(table.axes.size()) +
                  " breakpoint sets, its function " + std::to_string(f.inputs.size()) +
                  " independentVarRefs");
    if (table.axes.empty() || table.axes.size() > kMaxTableDimensions)
      Fail(e, "table '" + table.name + "' has " + std::to_string(table.axes.size()) +
                  " dimensions, legal 1 to " + std::to_string(kMaxTableDimensions));
    const Element& data = RequiredChild(e, "dataTable");
    table.values = NumberList(data);
    std::size_t size = 1;
    for (const TableAxis& a : table.axes) size *= a.breakpoints.size();
    if (table.values.size() != size)
      Fail(data, "table '" + table.name + "' has " + std::to_string(table.values.size()) +
                     " values, its breakpoints need " + std::to_string(size));
    return table;
  }

  void ReadFunction(const Element& e) {
    Function f;
    f.element = &e;
    std::vector<std::pair<Extrapolation, Extrapolation>> rules;
    const Element* defn = nullptr;
    for (const auto& c : e.children) {
      const std::string& n = c->name;
      if (n == "description" || n == "provenance" || n == "provenanceRef") continue;
      if (n == "independentVarRef") {
        f.inputs.push_back(SlotOf(*c, RequiredAttribute(*c, "varID")));
        const double inf = std::numeric_limits<double>::infinity();
        f.min.push_back(NumberAttribute(*c, "min", -inf));
        f.max.push_back(NumberAttribute(*c, "max", inf));
        if (f.min.back() > f.max.back()) Fail(*c, "min above max");
        const std::string* x = c->Attribute("extrapolate");
        const std::string rule = x ? *x : "neither";
        const bool low = rule == "min" || rule == "both";
        const bool high = rule == "max" || rule == "both";
        if (!low && !high && rule != "neither")
          Fail(*c, "extrapolate='" + rule + "' not supported (neither, min, max, both)");
        if (const std::string* interp = c->Attribute("interpolate"); interp && *interp != "linear")
          Fail(*c, "interpolate='" + *interp + "' not supported (linear)");
        rules.emplace_back(low ? Extrapolation::kLinear : Extrapolation::kHold,
                           high ? Extrapolation::kLinear : Extrapolation::kHold);
      } else if (n == "dependentVarRef") {
        if (f.output >= 0) Fail(*c, "second dependentVarRef");
        f.output = SlotOf(*c, RequiredAttribute(*c, "varID"));
      } else if (n == "functionDefn") {
        defn = c.get();
      } else {
        Fail(*c, "DAVE-ML element not supported inside function");
      }
    }
    if (f.output < 0) Fail(e, "dependentVarRef missing");
    if (defn == nullptr) Fail(e, "functionDefn missing (simple point tables not supported)");
    if (defn->children.size() != 1) Fail(*defn, "needs exactly one table");
    const Element& t = *defn->children.front();
    GriddedTable table;
    std::vector<std::string> bp_ids;
    if (t.name == "griddedTableRef") {
      const std::string& id = RequiredAttribute(t, "gtID");
      const auto it = table_defs_.find(id);
      if (it == table_defs_.end()) Fail(t, "gtID '" + id + "' names no griddedTableDef");
      table = ReadTable(*it->second, f, bp_ids);
    } else if (t.name == "griddedTableDef" || t.name == "griddedTable") {
      table = ReadTable(t, f, bp_ids);
    } else {
      Fail(t, "DAVE-ML element not supported inside functionDefn");
    }
    std::array<int, kMaxTableDimensions> lookups{};
    for (std::size_t k = 0; k < table.axes.size(); ++k) {
      table.axes[k].name = model_.variables[f.inputs[k]].id;
      table.axes[k].below = rules[k].first;
      table.axes[k].above = rules[k].second;
      lookups[k] = LookupOf(f.inputs[k], f.min[k], f.max[k], table.axes[k], bp_ids[k]);
    }
    model_.table_lookups.push_back(lookups);
    if (function_of_[f.output] >= 0 || pending_math_.count(f.output))
      Fail(e, "variable '" + model_.variables[f.output].id + "' defined twice");
    if (model_.variables[f.output].is_input)
      Fail(e, "input '" + model_.variables[f.output].id + "' is a function's output");
    f.table = static_cast<int>(model_.tables.size());
    model_.tables.push_back(std::move(table));
    function_of_[f.output] = static_cast<int>(functions_.size());
    functions_.push_back(f);
  }

  // The shared location of a variable on a breakpoint set with these limits and rules.
  int LookupOf(int slot, double min, double max, const TableAxis& axis, const std::string& bp_id) {
    for (std::size_t i = 0; i < model_.lookups.size(); ++i) {
      const Lookup& l = model_.lookups[i];
      if (l.slot == slot && l.bp_id == bp_id && l.min == min && l.max == max &&
          l.axis.below == axis.below && l.axis.above == axis.above)
        return static_cast<int>(i);
    }
    model_.lookups.push_back({slot, min, max, axis, bp_id});
    lookup_emitted_.push_back(false);
    return static_cast<int>(model_.lookups.size()) - 1;
  }

  void Emit(Op op, int index = 0, double a = 0.0, double b = 0.0) {
    model_.code.push_back({op, index, a, b});
  }
  void Push(Op op, int index = 0, double a = 0.0) {
    Emit(op, index, a);
    Grow(1);
  }
  void Grow(int by) {
    depth_ += by;
    model_.stack_depth = std::max(model_.stack_depth, depth_);
  }

  void EmitInputLimits() {
    for (std::size_t i = 0; i < model_.variables.size(); ++i) {
      if (!model_.variables[i].is_input) continue;
      const auto [lo, hi] = limits_[i];
      if (std::isinf(lo) && std::isinf(hi)) continue;
      const int slot = static_cast<int>(i);
      depth_ = 0;
      Push(Op::kLoad, slot);
      Emit(Op::kClamp, 0, lo, hi);
      Emit(Op::kStore, slot);
    }
  }

  // Depth-first, so every variable's code follows the code of what it uses.
  void Visit(int slot, const Element* user) {
    const Variable& v = model_.variables[slot];
    const auto math = pending_math_.find(slot);
    const bool defined = math != pending_math_.end() || function_of_[slot] >= 0;
    if (!defined && !v.is_input && std::isnan(v.initial) && user != nullptr)
      Fail(*user, "variable '" + v.id + "' (line " + std::to_string(v.line) +
                      ") used before it is defined: it has no calculation, function, "
                      "initialValue or isInput");
    if (state_[slot] == kDone) return;
    const Element& where = user ? *user : *variable_elements_[slot];
    if (state_[slot] == kVisiting) Fail(where, "variable '" + v.id + "' is defined in a cycle");
    if (++visit_depth_ > kMaxDependencyChain)
      Fail(where, "dependency chain longer than " + std::to_string(kMaxDependencyChain));
    state_[slot] = kVisiting;
    if (math != pending_math_.end()) {
      CollectDependencies(*math->second);
      current_ = math->second;
      depth_ = 0;
      CompileExpression(*math->second->children.front());
      EmitLimitsAndStore(slot);
    } else if (function_of_[slot] >= 0) {
      const Function& f = functions_[function_of_[slot]];
      for (int in : f.inputs) Visit(in, f.element);
      current_ = f.element;
      depth_ = 0;
      for (std::size_t k = 0; k < f.inputs.size(); ++k) {
        const int id = model_.table_lookups[f.table][k];
        if (!lookup_emitted_[id]) Emit(Op::kLocate, id);
        lookup_emitted_[id] = true;
      }
      Push(Op::kTable, f.table);
      EmitLimitsAndStore(slot);
    } else if (!v.is_input && !std::isnan(v.initial)) {
      depth_ = 0;
      Push(Op::kConst, 0, v.initial);
      Emit(Op::kStore, slot);
    }
    state_[slot] = kDone;
    --visit_depth_;
  }

  void EmitLimitsAndStore(int slot) {
    const auto [lo, hi] = limits_[slot];
    if (!std::isinf(lo) || !std::isinf(hi)) Emit(Op::kClamp, 0, lo, hi);
    Emit(Op::kStore, slot);
  }

  void CollectDependencies(const Element& e) {
    if (e.name == "ci") {
      Visit(SlotOf(e, Trim(e.text)), &e);
      return;
    }
    for (const auto& c : e.children) CollectDependencies(*c);
  }

  void CompileExpression(const Element& e) {
    const std::string& n = e.name;
    if (n == "ci") {
      Push(Op::kLoad, SlotOf(e, Trim(e.text)));
    } else if (n == "cn") {
      Push(Op::kConst, 0, Constant(e));
    } else if (n == "piecewise") {
      CompilePiecewise(e);
    } else if (n == "apply") {
      CompileApply(e);
    } else {
      Fail(e, "MathML element not supported");
    }
  }

  double Constant(const Element& cn) const {
    if (const std::string* type = cn.Attribute("type");
        type && *type != "real" && *type != "integer")
      Fail(cn, "type='" + *type + "' not supported (real, integer)");
    if (!cn.children.empty()) Fail(*cn.children.front(), "MathML element not supported inside cn");
    const std::string text = Trim(cn.text);
    const std::optional<double> x = ParseNumber(text);
    if (!x || !std::isfinite(*x)) Fail(cn, "'" + text + "' is not a finite number");
    return *x;
  }

  void CompileApply(const Element& e) {
    if (e.children.empty()) Fail(e, "empty apply");
    const Element& op = *e.children.front();
    const int args = static_cast<int>(e.children.size()) - 1;
    auto arg = [&](int i) -> const Element& { return *e.children[i + 1]; };
    auto need = [&](int lo, int hi) {
      if (args < lo || args > hi)
        Fail(op, "takes " + (lo == hi ? std::to_string(lo) : std::to_string(lo) + " or more") +
                     " arguments, has " + std::to_string(args));
    };
    const std::string& n = op.name;
    if (!op.children.empty() && n != "piecewise") Fail(op, "operator with content");
    if (n == "piecewise") {
      need(0, 0);
      CompilePiecewise(op);
      return;
    }
    const int many = std::numeric_limits<int>::max();
    if (n == "plus" || n == "times") {
      need(1, many);
      CompileExpression(arg(0));
      for (int i = 1; i < args; ++i) {
        CompileExpression(arg(i));
        Emit(n == "plus" ? Op::kAdd : Op::kMul);
        Grow(-1);
      }
    } else if (n == "minus") {
      need(1, 2);
      CompileExpression(arg(0));
      if (args == 1) {
        Emit(Op::kNeg);
      } else {
        CompileExpression(arg(1));
        Emit(Op::kSub);
        Grow(-1);
      }
    } else if (n == "divide" || n == "lt" || n == "gt") {
      need(2, 2);
      CompileExpression(arg(0));
      CompileExpression(arg(1));
      Emit(n == "divide" ? Op::kDiv : n == "lt" ? Op::kLt : Op::kGt);
      Grow(-1);
    } else if (n == "power") {
      need(2, 2);
      CompileExpression(arg(0));
      if (arg(1).name == "cn") {
        Emit(Op::kPowConst, 0, Constant(arg(1)));
      } else {
        CompileExpression(arg(1));
        Emit(Op::kPow);
        Grow(-1);
      }
    } else if (n == "abs") {
      need(1, 1);
      CompileExpression(arg(0));
      Emit(Op::kAbs);
    } else {
      Fail(op, "MathML element not supported");
    }
  }

  void CompilePiecewise(const Element& e) {
    const int base = depth_;
    std::vector<std::size_t> to_end;
    bool otherwise = false;
    for (const auto& c : e.children) {
      if (otherwise) Fail(*c, "element after otherwise");
      if (c->name == "piece") {
        if (c->children.size() != 2) Fail(*c, "needs a value and a condition");
        CompileExpression(*c->children[1]);
        const std::size_t jump = model_.code.size();
        Emit(Op::kJumpIfFalse);
        Grow(-1);
        CompileExpression(*c->children[0]);
        to_end.push_back(model_.code.size());
        Emit(Op::kJump);
        depth_ = base;
        model_.code[jump].index = static_cast<int>(model_.code.size());
      } else if (c->name == "otherwise") {
        if (c->children.size() != 1) Fail(*c, "needs exactly one value");
        CompileExpression(*c->children[0]);
        otherwise = true;
      } else {
        Fail(*c, "MathML element not supported inside piecewise");
      }
    }
    if (to_end.empty()) Fail(e, "needs at least one piece");
    if (!otherwise) Push(Op::kConst, 0, std::numeric_limits<double>::quiet_NaN());
    for (std::size_t j : to_end) model_.code[j].index = static_cast<int>(model_.code.size());
    depth_ = base + 1;
  }

  // A signal's variable: by signalName (the variable's name) or varID.
  int SignalSlot(const Element& signal) const {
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

  double SignalNumber(const Element& signal, std::string_view child) const {
    const Element& c = RequiredChild(signal, child);
    const std::string text = Trim(c.text);
    const std::optional<double> x = ParseNumber(text);
    if (!x || !std::isfinite(*x)) Fail(c, "'" + text + "' is not a finite number");
    return *x;
  }

  void ReadSignals(const Element& list, bool outputs, std::vector<CheckSignal>& into) const {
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

  void ReadCheckData(const Element& e) {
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

  const Element& root_;
  Model model_;
  std::vector<const Element*> variable_elements_;
  std::vector<std::pair<double, double>> limits_;       // minValue, maxValue per slot
  std::map<std::size_t, const Element*> pending_math_;  // slot -> its <math>
  std::map<std::string, TableAxis> breakpoints_;
  std::map<std::string, const Element*> table_defs_;
  std::vector<int> function_of_;  // slot -> index in functions_, or -1
  std::vector<Function> functions_;
  std::vector<VisitState> state_;
  std::vector<bool> lookup_emitted_;  // per lookup: its kLocate is in the code
  const Element* current_ = nullptr;
  int depth_ = 0;        // of the evaluation stack, while compiling an expression
  int visit_depth_ = 0;  // of Visit's recursion
};

}  // namespace

Model ParseModel(std::string_view xml, const std::string& file_name) {
  const std::unique_ptr<Element> root = ReadTree(xml, file_name);
  return Compiler(*root, file_name).Run();
}

Model LoadModel(const std::string& path) {
  return ParseModel(detail::ReadInputFile(path, {"DAVE-ML file", "a", xml::kMaxFileBytes,
                                                 "the F-16's largest model is 0.2 MB"}),
                    path);
}

}  // namespace flightsim::daveml
