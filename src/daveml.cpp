// DAVE-ML 2.0 reader (include/flightsim/daveml.hpp): the file's element tree (xml_tree.hpp) is
// checked and compiled into the flat program.
#include "flightsim/daveml.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <fstream>
#include <map>
#include <memory>
#include <new>
#include <sstream>
#include <tuple>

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
    for (std::size_t i = 0; i < model_.variables.size(); ++i) Visit(static_cast<int>(i));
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

  // Comma- or blank-separated finite numbers (bpVals, dataTable), every one checked; at most
  // `keep` are kept (more cannot be used), `count` says how many there are.
  std::vector<double> NumberList(const Element& e, std::size_t keep, std::size_t& count) const {
    std::vector<double> values;
    const std::string& text = e.text;
    std::size_t i = 0;
    count = 0;
    while (true) {
      while (i < text.size() && std::strchr(" \t\r\n,", text[i]) != nullptr && text[i] != '\0') ++i;
      if (i >= text.size()) break;
      std::size_t j = i;
      while (j < text.size() && std::strchr(" \t\r\n,", text[j]) == nullptr) ++j;
      const std::string_view token(text.data() + i, j - i);
      const std::optional<double> x = ParseNumber(token);
      ++count;
      if (!x)
        Fail(e, "value " + std::to_string(count) + " '" + std::string(token) + "' is not a number");
      if (!std::isfinite(*x))
        Fail(e, "value " + std::to_string(count) + " '" + std::string(token) + "' is not finite");
      if (values.size() < keep) values.push_back(*x);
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
    const int slot = static_cast<int>(model_.variables.size());
    if (!model_.slot_of_id.emplace(v.id, slot).second)
      Fail(e, "varID '" + v.id + "' defined twice");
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

  void ReadBreakpoints(const Element& e) {
    const std::string& id = RequiredAttribute(e, "bpID");
    const Element& vals = RequiredChild(e, "bpVals");
    TableAxis axis;
    axis.name = id;
    std::size_t count = 0;
    axis.breakpoints = NumberList(vals, kMaxTablePoints, count);
    if (count > kMaxTablePoints)
      Fail(vals, "breakpointDef '" + id + "' has " + std::to_string(count) +
                     " breakpoints, more than " + std::to_string(kMaxTablePoints) +
                     " (the most grid points a table may have)");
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

  // The axes of a griddedTableDef (or inline griddedTable) over the function's inputs, its size
  // checked before any value is read.
  GriddedTable ReadTableAxes(const Element& e, const Function& f,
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
    if (GridPoints(table.axes) == 0)
      Fail(e, "table '" + table.name + "' on " + GridText(table.axes) +
                  " breakpoints has more than " + std::to_string(kMaxTablePoints) +
                  " points, the most a table may have");
    return table;
  }

  // The dataTable of `e`, one value per point of `table`'s grid.
  std::vector<double> ReadTableValues(const Element& e, const GriddedTable& table) const {
    const Element& data = RequiredChild(e, "dataTable");
    const std::size_t size = GridPoints(table.axes);
    std::size_t count = 0;
    std::vector<double> values = NumberList(data, size, count);
    if (count != size)
      Fail(data, "table '" + table.name + "' has " + std::to_string(count) +
                     " values, its breakpoints need " + std::to_string(size));
    return values;
  }

  // Counts `n` more numbers into the compiled model's tables and look-ups, refused at
  // kMaxModelNumbers.
  void Hold(const Element& e, std::size_t n) {
    numbers_ += n;
    if (numbers_ > kMaxModelNumbers)
      Fail(e, "the model's tables and breakpoints would hold more than " +
                  std::to_string(kMaxModelNumbers) +
                  " numbers (a table its functions use on different inputs counts once per use)");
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
    const Element* def = &t;
    if (t.name == "griddedTableRef") {
      const std::string& id = RequiredAttribute(t, "gtID");
      const auto it = table_defs_.find(id);
      if (it == table_defs_.end()) Fail(t, "gtID '" + id + "' names no griddedTableDef");
      def = it->second;
    } else if (t.name != "griddedTableDef" && t.name != "griddedTable") {
      Fail(t, "DAVE-ML element not supported inside functionDefn");
    }
    std::vector<std::string> bp_ids;
    GriddedTable table = ReadTableAxes(*def, f, bp_ids);
    std::array<int, kMaxTableDimensions> lookups{};
    for (std::size_t k = 0; k < table.axes.size(); ++k) {
      table.axes[k].name = model_.variables[f.inputs[k]].id;
      table.axes[k].below = rules[k].first;
      table.axes[k].above = rules[k].second;
      lookups[k] = LookupOf(e, f.inputs[k], f.min[k], f.max[k], table.axes[k], bp_ids[k]);
    }
    if (function_of_[f.output] >= 0 || pending_math_.count(f.output))
      Fail(e, "variable '" + model_.variables[f.output].id + "' defined twice");
    if (model_.variables[f.output].is_input)
      Fail(e, "input '" + model_.variables[f.output].id + "' is a function's output");
    // One table per definition and look-ups: functions of the same table on the same inputs
    // share it (one 1,000 x 1,000 table used by 3,000 functions is held once).
    const auto [shared, added] =
        table_of_use_.emplace(std::make_pair(def, lookups), static_cast<int>(model_.tables.size()));
    f.table = shared->second;
    if (added) {
      const auto [first, read] = first_table_of_.emplace(def, f.table);
      table.values = read ? ReadTableValues(*def, table) : model_.tables[first->second].values;
      std::size_t numbers = table.values.size();
      for (const TableAxis& a : table.axes) numbers += a.breakpoints.size();
      Hold(e, numbers);
      model_.table_lookups.push_back(lookups);
      model_.tables.push_back(std::move(table));
    }
    function_of_[f.output] = static_cast<int>(functions_.size());
    functions_.push_back(f);
  }

  // The shared location of a variable on a breakpoint set with these limits and rules.
  int LookupOf(const Element& function, int slot, double min, double max, const TableAxis& axis,
               const std::string& bp_id) {
    const auto [it, added] =
        lookup_of_.emplace(std::make_tuple(slot, bp_id, min, max, axis.below, axis.above),
                           static_cast<int>(model_.lookups.size()));
    if (added) {
      Hold(function, axis.breakpoints.size());
      model_.lookups.push_back({slot, min, max, axis, bp_id});
      lookup_emitted_.push_back(false);
    }
    return it->second;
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

  // The variables `slot`'s definition uses, in its order, each with the element that uses it.
  std::vector<std::pair<int, const Element*>> UsesOf(int slot) const {
    std::vector<std::pair<int, const Element*>> uses;
    if (const auto math = pending_math_.find(slot); math != pending_math_.end()) {
      std::vector<const Element*> walk = {math->second};  // preorder, without recursion
      while (!walk.empty()) {
        const Element& e = *walk.back();
        walk.pop_back();
        if (e.name == "ci") {
          uses.emplace_back(SlotOf(e, Trim(e.text)), &e);
          continue;
        }
        for (auto c = e.children.rbegin(); c != e.children.rend(); ++c) walk.push_back(c->get());
      }
    } else if (function_of_[slot] >= 0) {
      const Function& f = functions_[function_of_[slot]];
      for (int in : f.inputs) uses.emplace_back(in, f.element);
    }
    return uses;
  }

  // Depth-first from `root`, so every variable's code follows the code of what it uses. The
  // chain of variables being defined is a work stack, not a recursion: 2,000 variables each
  // 100 applies deep overflowed a thread's stack.
  void Visit(int root) {
    struct Pending {
      int slot;
      std::vector<std::pair<int, const Element*>> uses;
      std::size_t next = 0;
    };
    std::vector<Pending> chain;
    const auto enter = [&](int slot, const Element* user) {
      const Variable& v = model_.variables[slot];
      const bool defined = pending_math_.count(slot) != 0 || function_of_[slot] >= 0;
      if (!defined && !v.is_input && std::isnan(v.initial) && user != nullptr)
        Fail(*user, "variable '" + v.id + "' (line " + std::to_string(v.line) +
                        ") used before it is defined: it has no calculation, function, "
                        "initialValue or isInput");
      if (state_[slot] == kDone) return;
      const Element& where = user ? *user : *variable_elements_[slot];
      if (state_[slot] == kVisiting) Fail(where, "variable '" + v.id + "' is defined in a cycle");
      if (chain.size() >= static_cast<std::size_t>(kMaxDependencyChain))
        Fail(where, "dependency chain longer than " + std::to_string(kMaxDependencyChain));
      state_[slot] = kVisiting;
      chain.push_back({slot, UsesOf(slot)});
    };
    enter(root, nullptr);
    while (!chain.empty()) {
      Pending& p = chain.back();
      if (p.next < p.uses.size()) {
        const auto [slot, user] = p.uses[p.next++];
        enter(slot, user);
        continue;
      }
      const int slot = p.slot;
      chain.pop_back();
      EmitVariable(slot);
      state_[slot] = kDone;
    }
  }

  // The code of one variable, once the code of what it uses is emitted.
  void EmitVariable(int slot) {
    const Variable& v = model_.variables[slot];
    depth_ = 0;
    if (const auto math = pending_math_.find(slot); math != pending_math_.end()) {
      CompileExpression(*math->second->children.front());
      EmitLimitsAndStore(slot);
    } else if (function_of_[slot] >= 0) {
      const Function& f = functions_[function_of_[slot]];
      for (std::size_t k = 0; k < f.inputs.size(); ++k) {
        const int id = model_.table_lookups[f.table][k];
        if (!lookup_emitted_[id]) Emit(Op::kLocate, id);
        lookup_emitted_[id] = true;
      }
      Push(Op::kTable, f.table);
      EmitLimitsAndStore(slot);
    } else if (!v.is_input && !std::isnan(v.initial)) {
      Push(Op::kConst, 0, v.initial);
      Emit(Op::kStore, slot);
    }
  }

  void EmitLimitsAndStore(int slot) {
    const auto [lo, hi] = limits_[slot];
    if (!std::isinf(lo) || !std::isinf(hi)) Emit(Op::kClamp, 0, lo, hi);
    Emit(Op::kStore, slot);
  }

  // An apply or a piecewise being compiled: which, and how far (CompileExpression's work
  // stack).
  struct Node {
    enum Kind { kPlus, kTimes, kMinus, kDivide, kLt, kGt, kPower, kAbs, kPiecewise };
    Kind kind;
    const Element* e;  // the apply; the piecewise
    int done = 0;      // apply: arguments compiled so far
    // piecewise: the child at hand and its step (1 its condition compiled, 2 its value, 3 the
    // otherwise value), the stack depth before it, the jump over a false piece's value and the
    // jumps to the end
    std::size_t child = 0;
    int step = 0;
    int base = 0;
    std::size_t jump = 0;
    std::vector<std::size_t> to_end;
    bool otherwise = false;
  };

  // Postfix code of a MathML expression, with an explicit work stack (an expression may nest
  // kMaxElementDepth deep, on a thread's small stack).
  void CompileExpression(const Element& top) {
    std::vector<Node> work;
    Start(top, work);
    while (!work.empty()) {
      const Element* next = Advance(work.back());
      if (next != nullptr)
        Start(*next, work);
      else
        work.pop_back();
    }
  }

  // A leaf's code; a node is pushed for Advance.
  void Start(const Element& e, std::vector<Node>& work) {
    const std::string& n = e.name;
    if (n == "ci") {
      Push(Op::kLoad, SlotOf(e, Trim(e.text)));
    } else if (n == "cn") {
      Push(Op::kConst, 0, Constant(e));
    } else if (n == "piecewise") {
      work.push_back({Node::kPiecewise, &e, 0, 0, 0, depth_});
    } else if (n == "apply") {
      if (e.children.empty()) Fail(e, "empty apply");
      const Element& op = *e.children.front();
      const int args = static_cast<int>(e.children.size()) - 1;
      if (!op.children.empty() && op.name != "piecewise") Fail(op, "operator with content");
      struct Operator {
        const char* name;
        Node::Kind kind;
        int min_args, max_args;
      };
      constexpr int kMany = std::numeric_limits<int>::max();
      static constexpr Operator kOperators[] = {{"piecewise", Node::kPiecewise, 0, 0},
                                                {"plus", Node::kPlus, 1, kMany},
                                                {"times", Node::kTimes, 1, kMany},
                                                {"minus", Node::kMinus, 1, 2},
                                                {"divide", Node::kDivide, 2, 2},
                                                {"lt", Node::kLt, 2, 2},
                                                {"gt", Node::kGt, 2, 2},
                                                {"power", Node::kPower, 2, 2},
                                                {"abs", Node::kAbs, 1, 1}};
      const Operator* o = std::find_if(std::begin(kOperators), std::end(kOperators),
                                       [&](const Operator& x) { return op.name == x.name; });
      if (o == std::end(kOperators)) Fail(op, "MathML element not supported");
      if (args < o->min_args || args > o->max_args)
        Fail(op, "takes " +
                     (o->min_args == o->max_args ? std::to_string(o->min_args)
                                                 : std::to_string(o->min_args) + " or more") +
                     " arguments, has " + std::to_string(args));
      if (o->kind == Node::kPiecewise)
        work.push_back({Node::kPiecewise, &op, 0, 0, 0, depth_});
      else
        work.push_back({o->kind, &e});
    } else {
      Fail(e, "MathML element not supported");
    }
  }

  // The next child of `node` to compile, after the code that follows the one just compiled;
  // nothing when the node's code is complete.
  const Element* Advance(Node& node) {
    if (node.kind == Node::kPiecewise) return AdvancePiecewise(node);
    const Element& e = *node.e;
    const int args = static_cast<int>(e.children.size()) - 1;
    const auto arg = [&](int i) { return e.children[i + 1].get(); };
    const int k = node.done++;
    switch (node.kind) {
      case Node::kPlus:
      case Node::kTimes:
        if (k >= 2) Binary(node.kind == Node::kPlus ? Op::kAdd : Op::kMul);
        return k < args ? arg(k) : nullptr;
      case Node::kMinus:
        if (k < args) return arg(k);
        if (args == 1)
          Emit(Op::kNeg);
        else
          Binary(Op::kSub);
        return nullptr;
      case Node::kDivide:
      case Node::kLt:
      case Node::kGt:
        if (k < 2) return arg(k);
        Binary(node.kind == Node::kDivide ? Op::kDiv : node.kind == Node::kLt ? Op::kLt : Op::kGt);
        return nullptr;
      case Node::kPower:
        if (k == 0 || (k == 1 && arg(1)->name != "cn")) return arg(k);
        if (k == 1)
          Emit(Op::kPowConst, 0, Constant(*arg(1)));
        else
          Binary(Op::kPow);
        return nullptr;
      case Node::kAbs:
        if (k == 0) return arg(0);
        Emit(Op::kAbs);
        return nullptr;
      case Node::kPiecewise:
        break;
    }
    return nullptr;
  }

  const Element* AdvancePiecewise(Node& node) {
    const Element& e = *node.e;
    if (node.step == 1) {  // a piece's condition: jump over its value when false
      node.jump = model_.code.size();
      Emit(Op::kJumpIfFalse);
      Grow(-1);
      node.step = 2;
      return e.children[node.child]->children[0].get();
    }
    if (node.step == 2) {  // its value: jump to the end
      node.to_end.push_back(model_.code.size());
      Emit(Op::kJump);
      depth_ = node.base;
      model_.code[node.jump].index = static_cast<int>(model_.code.size());
    }
    if (node.step != 0) ++node.child;
    node.otherwise = node.otherwise || node.step == 3;
    node.step = 0;
    if (node.child < e.children.size()) {
      const Element& c = *e.children[node.child];
      if (node.otherwise) Fail(c, "element after otherwise");
      if (c.name == "piece") {
        if (c.children.size() != 2) Fail(c, "needs a value and a condition");
        node.step = 1;
        return c.children[1].get();
      }
      if (c.name == "otherwise") {
        if (c.children.size() != 1) Fail(c, "needs exactly one value");
        node.step = 3;
        return c.children[0].get();
      }
      Fail(c, "MathML element not supported inside piecewise");
    }
    if (node.to_end.empty()) Fail(e, "needs at least one piece");
    if (!node.otherwise) Push(Op::kConst, 0, std::numeric_limits<double>::quiet_NaN());
    for (std::size_t j : node.to_end) model_.code[j].index = static_cast<int>(model_.code.size());
    depth_ = node.base + 1;
    return nullptr;
  }

  void Binary(Op op) {
    Emit(op);
    Grow(-1);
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
  // (variable, bpID, min, max, rules) -> its look-up
  std::map<std::tuple<int, std::string, double, double, Extrapolation, Extrapolation>, int>
      lookup_of_;
  // (table definition, look-ups) -> its table; definition -> its first table (values read once)
  std::map<std::pair<const Element*, std::array<int, kMaxTableDimensions>>, int> table_of_use_;
  std::map<const Element*, int> first_table_of_;
  std::size_t numbers_ = 0;  // held by the tables and look-ups so far
  int depth_ = 0;            // of the evaluation stack, while compiling an expression
};

}  // namespace

Model ParseModel(std::string_view xml, const std::string& file_name) {
  try {
    const std::unique_ptr<Element> root = ReadTree(xml, file_name);
    return Compiler(*root, file_name).Run();
  } catch (const std::bad_alloc&) {
    throw InputError(file_name + ": the model (" + std::to_string(xml.size()) +
                     " bytes of XML) does not fit in the memory left to this process");
  }
}

Model LoadModel(const std::string& path) {
  struct stat st {};
  if (stat(path.c_str(), &st) != 0)
    throw InputError(path + ": cannot read the DAVE-ML file: " + std::strerror(errno));
  if (S_ISDIR(st.st_mode)) throw InputError(path + ": is a directory, expected a DAVE-ML file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot read the DAVE-ML file: " + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(path + ": cannot read the DAVE-ML file");
  return ParseModel(text.str(), path);
}

}  // namespace flightsim::daveml
