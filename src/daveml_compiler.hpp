// Private to src/daveml*.cpp: the DAVE-ML compiler's state and passes (tree to flat program).
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <map>
#include <string>
#include <string_view>
#include <tuple>
#include <utility>
#include <vector>

#include "flightsim/daveml.hpp"
#include "xml_tree.hpp"

namespace flightsim::daveml::compile {

using xml::Element;
using xml::ParseNumber;
using xml::Trim;

// A function's element with its inputs' slots and limits, its output's slot and its table.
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

  // The passes over the root's children, in order (src/daveml.cpp).
  Model Run();

 private:
  enum VisitState { kUnvisited, kVisiting, kDone };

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
    std::vector<std::size_t> to_end{};
    bool otherwise = false;
  };

  // The checks every pass makes on an element (src/daveml.cpp).
  [[noreturn]] void Fail(const Element& e, const std::string& what) const;
  const std::string& RequiredAttribute(const Element& e, std::string_view key) const;
  const Element& RequiredChild(const Element& e, std::string_view name) const;
  double NumberAttribute(const Element& e, std::string_view key, double fallback) const;
  double Units(const Element& e, const std::string& units) const;
  int SlotOf(const Element& e, const std::string& id) const;

  // variableDefs (src/daveml_variables.cpp).
  void ReadVariable(const Element& e);

  // breakpointDefs, griddedTableDefs and functions (src/daveml_tables.cpp).
  std::vector<double> NumberList(const Element& e, std::size_t keep, std::size_t& count) const;
  void ReadBreakpoints(const Element& e);
  GriddedTable ReadTableAxes(const Element& e, const Function& f,
                             std::vector<std::string>& bp_ids) const;
  std::vector<double> ReadTableValues(const Element& e, const GriddedTable& table) const;
  void Hold(const Element& e, std::size_t n);
  void ReadFunction(const Element& e);
  int LookupOf(const Element& function, int slot, double min, double max, const TableAxis& axis,
               const std::string& bp_id);

  // The code, instruction by instruction, with the evaluation stack's depth.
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

  // The variables' code in dependency order (src/daveml_order.cpp).
  void EmitInputLimits();
  std::vector<std::pair<int, const Element*>> UsesOf(int slot) const;
  void Visit(int root);
  void EmitVariable(int slot);
  void EmitLimitsAndStore(int slot);

  // MathML expressions to postfix code (src/daveml_expressions.cpp).
  void CompileExpression(const Element& top);
  void Start(const Element& e, std::vector<Node>& work);
  const Element* Advance(Node& node);
  const Element* AdvancePiecewise(Node& node);
  void Binary(Op op);
  double Constant(const Element& cn) const;

  // checkData's static shots (src/daveml_check_data.cpp).
  int SignalSlot(const Element& signal) const;
  double SignalNumber(const Element& signal, std::string_view child) const;
  void ReadSignals(const Element& list, bool outputs, std::vector<CheckSignal>& into) const;
  void ReadCheckData(const Element& e);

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

}  // namespace flightsim::daveml::compile
