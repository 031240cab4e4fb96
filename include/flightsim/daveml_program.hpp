// A compiled DAVE-ML (AIAA S-119) model as plain data, and its evaluation: a flat program over
// numbered variable slots, run on any scalar (double, ceres::Jet) with no XML, no string
// look-up and no allocation. The reader that builds a Model from a .dml file is daveml.hpp
// (loader layer); this part is physics, so the dynamics can run a model an aircraft uses.
// Values are in the file's units; Variable::si_scale converts to SI.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "flightsim/tables.hpp"

namespace flightsim::daveml {

struct Variable {
  std::string id;         // varID
  std::string name;       // name (the check-cases' signalName)
  std::string units;      // as the file writes them (S-119 encoding: ft_s, slugft2, _rad, ...)
  double si_scale = 1.0;  // SI value = file value * si_scale
  bool is_input = false;
  bool is_output = false;
  double initial = std::numeric_limits<double>::quiet_NaN();  // initialValue, NaN when none
  int line = 0;
};

enum class Op : std::uint8_t {
  kConst,  // push a
  kLoad,   // push slot[index]
  kStore,  // slot[index] = pop
  kAdd,    // binary, on the top two
  kSub,
  kMul,
  kDiv,
  kPow,       // x ^ y
  kPowConst,  // x ^ a (a constant exponent: right for a negative base)
  kNeg,
  kAbs,
  kLt,  // 1 when x < y, else 0
  kGt,
  kJumpIfFalse,  // pop; go to index when it is 0
  kJump,         // go to index
  kClamp,        // top limited to [a, b]
  kLocate,       // lookups[index]: its variable's cell and fraction on its breakpoints
  kTable,        // push tables[index] at the cells its lookups found
};

struct Instruction {
  Op op;
  int index = 0;
  double a = 0.0;
  double b = 0.0;
};

// One independent variable on one set of breakpoints (a function's independentVarRef on a
// breakpointDef), located once per evaluation and shared by every table that uses it.
struct Lookup {
  int slot = 0;
  double min = -std::numeric_limits<double>::infinity();  // the input limited to [min, max]
  double max = std::numeric_limits<double>::infinity();
  TableAxis axis;     // breakpoints and extrapolation; name: the variable's varID
  std::string bp_id;  // the breakpointDef, for messages
};

struct CheckSignal {
  int slot = 0;
  double value = 0.0;
  double tolerance = 0.0;  // outputs only
};

struct StaticShot {
  std::string name;
  int line = 0;
  std::vector<CheckSignal> inputs;
  std::vector<CheckSignal> outputs;
  std::vector<CheckSignal> internals;  // internalValues: a debugging aid, no tolerance
};

struct Model {
  std::string file;
  std::vector<Variable> variables;  // one slot each, in the file's order
  std::vector<GriddedTable> tables;
  std::vector<std::array<int, kMaxTableDimensions>> table_lookups;  // per table, per axis
  std::vector<Lookup> lookups;
  std::vector<Instruction> code;  // inputs' limits, then every variable in dependency order
  int stack_depth = 0;            // the most values the program holds at once
  std::vector<StaticShot> shots;

  // varID -> slot and name -> slot (the first variable of that name), built once the variables
  // are final (IndexVariables; the reader does it), so that Slot and SlotNamed are hash look-ups
  // on a model of 200,000 variables. A Model whose index does not cover its variables (built by
  // hand) is searched in order.
  std::unordered_map<std::string, int> slot_of_id;
  std::unordered_map<std::string, int> slot_of_name;

  void IndexVariables() {
    slot_of_id.clear();
    slot_of_name.clear();
    for (std::size_t i = 0; i < variables.size(); ++i) {
      slot_of_id.emplace(variables[i].id, static_cast<int>(i));
      slot_of_name.emplace(variables[i].name, static_cast<int>(i));
    }
  }

  // The slot of the variable with this varID, or -1.
  int Slot(std::string_view var_id) const { return Find(var_id, slot_of_id, &Variable::id); }
  // The slot of the variable with this name (the AIAA standard name, e.g. "angleOfAttack", as
  // check-cases' signalName use), or -1.
  int SlotNamed(std::string_view name) const { return Find(name, slot_of_name, &Variable::name); }

 private:
  int Find(std::string_view key, const std::unordered_map<std::string, int>& index,
           std::string Variable::*field) const {
    if (!variables.empty() && slot_of_id.size() == variables.size()) {
      const auto it = index.find(std::string(key));
      return it == index.end() ? -1 : it->second;
    }
    for (std::size_t i = 0; i < variables.size(); ++i)
      if (variables[i].*field == key) return static_cast<int>(i);
    return -1;
  }
};

// What one evaluation needs, allocated once: the slots (initial values, NaN when none, until the
// inputs are set) and the program's scratch.
template <typename T>
struct Workspace {
  explicit Workspace(const Model& model)
      : stack(model.stack_depth), fracs(model.lookups.size()), cells(model.lookups.size()) {
    slots.reserve(model.variables.size());
    for (const Variable& v : model.variables) slots.push_back(T(v.initial));
  }
  std::vector<T> slots;
  std::vector<T> stack;
  std::vector<T> fracs;
  std::vector<int> cells;
};

// Runs the program on `slots` (model.variables.size() values, the inputs set, the others
// overwritten) with scratch `stack` (model.stack_depth), `fracs` and `cells` (one per look-up).
template <typename T>
void EvaluateProgram(const Model& model, T* slots, T* stack, T* fracs, int* cells) {
  using std::abs;
  using std::pow;
  int sp = 0;
  const Instruction* code = model.code.data();
  const int n = static_cast<int>(model.code.size());
  for (int pc = 0; pc < n; ++pc) {
    const Instruction& in = code[pc];
    switch (in.op) {
      case Op::kConst:
        stack[sp++] = T(in.a);
        break;
      case Op::kLoad:
        stack[sp++] = slots[in.index];
        break;
      case Op::kStore:
        slots[in.index] = stack[--sp];
        break;
      case Op::kAdd:
        --sp;
        stack[sp - 1] = stack[sp - 1] + stack[sp];
        break;
      case Op::kSub:
        --sp;
        stack[sp - 1] = stack[sp - 1] - stack[sp];
        break;
      case Op::kMul:
        --sp;
        stack[sp - 1] = stack[sp - 1] * stack[sp];
        break;
      case Op::kDiv:
        --sp;
        stack[sp - 1] = stack[sp - 1] / stack[sp];
        break;
      case Op::kPow:
        --sp;
        stack[sp - 1] = pow(stack[sp - 1], stack[sp]);
        break;
      case Op::kPowConst:
        stack[sp - 1] = pow(stack[sp - 1], in.a);
        break;
      case Op::kNeg:
        stack[sp - 1] = -stack[sp - 1];
        break;
      case Op::kAbs:
        stack[sp - 1] = abs(stack[sp - 1]);
        break;
      case Op::kLt:
        --sp;
        stack[sp - 1] = stack[sp - 1] < stack[sp] ? T(1.0) : T(0.0);
        break;
      case Op::kGt:
        --sp;
        stack[sp - 1] = stack[sp - 1] > stack[sp] ? T(1.0) : T(0.0);
        break;
      case Op::kJumpIfFalse:
        if (stack[--sp] == T(0.0)) pc = in.index - 1;
        break;
      case Op::kJump:
        pc = in.index - 1;
        break;
      case Op::kClamp:
        if (stack[sp - 1] < in.a)
          stack[sp - 1] = T(in.a);
        else if (stack[sp - 1] > in.b)
          stack[sp - 1] = T(in.b);
        break;
      case Op::kLocate: {
        const Lookup& l = model.lookups[in.index];
        T x = slots[l.slot];
        if (x < l.min)
          x = T(l.min);
        else if (x > l.max)
          x = T(l.max);
        LocateOnAxis(l.axis, x, l.bp_id, cells[in.index], fracs[in.index]);
        break;
      }
      case Op::kTable: {
        const GriddedTable& table = model.tables[in.index];
        const std::array<int, kMaxTableDimensions>& ids = model.table_lookups[in.index];
        std::array<int, kMaxTableDimensions> cell{};
        std::array<T, kMaxTableDimensions> frac;
        for (std::size_t k = 0; k < table.axes.size(); ++k) {
          cell[k] = cells[ids[k]];
          frac[k] = fracs[ids[k]];
        }
        stack[sp++] = InterpolateAt(table, cell.data(), frac.data());
        break;
      }
    }
  }
}

// Runs the program on w.slots, whose inputs are set (the others are overwritten).
template <typename T>
void Evaluate(const Model& model, Workspace<T>& w) {
  EvaluateProgram(model, w.slots.data(), w.stack.data(), w.fracs.data(), w.cells.data());
}

}  // namespace flightsim::daveml
