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
#include <type_traits>
#include <unordered_map>
#include <vector>

#include "flightsim/errors.hpp"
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
  // JSBSim's function language and flight-control components (src/jsbsim_program*.cpp), each as
  // JSBSim 1.3 computes it (src/math/FGFunction.cpp, src/models/flight_control/*.cpp).
  kSin,
  kCos,
  kTan,
  kAsin,
  kAcos,
  kAtan,
  kAtan2,  // atan2(x, y) of the top two (y on top)
  kExp,
  kSqrt,      // sqrt(x); -inf for x < 0 (<sqrt>)
  kLn,        // log(x); -inf for x <= 0 (<ln>)
  kLog10,     // log10(x); -inf for x <= 0 (<log10>)
  kLog2,      // log10(x) / log10(2); -inf for x <= 0 (<log2>)
  kQuotient,  // x / y; +inf for y = 0 (<quotient>)
  kFmod,      // fmod(x, y); +inf for y = 0 (<fmod>)
  kMod,       // int(x) % int(y), truncated to int as C++ does; NoSolutionError for int(y) = 0
  kMin,       // x < m ? x : m, m below x (a <min> starts from m = +inf)
  kMax,       // x > m ? x : m (a <max> starts from m = -inf)
  kLe,        // 1 when x <= y, else 0
  kGe,
  kEq,
  kNe,
  kTruth,     // JSBSim's GetBinary: 0 for |x| < 1e-9, 1 for |x| - 1 < 1e-9, else NoSolutionError
              // naming line a
  kInteger,   // the integer part (modf), zero derivative
  kFraction,  // x minus its integer part (modf)
  kFloor,     // zero derivative
  kCeil,      // zero derivative
  kSign,      // -1 for x < 0, else 1
  kSwitch,    // pop i; go to pc + 1 + round(i), one of the index kJumps after it;
              // NoSolutionError naming line a when i < 0 or round(i) >= index
  kInterpolate1d,  // pop x, x1, y1, ..., x_index, y_index (index pairs): JSBSim's <interpolate1d>
  kClip,           // pop max, min; the top limited to [min, max] (FGFCSComponent::Clip), left
                   // alone when max < min
  kClipCyclic,     // pop max, min; the top wrapped into [min, max) (a cyclic <clipto>)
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

// The slots and scratch of one evaluation on the caller's stack (no allocation), for a program
// of at most Slots variables, Stack values at once and Lookups look-ups: whoever loads a model
// to run in one checks once that it fits.
template <typename T, int Slots, int Stack, int Lookups>
struct FixedWorkspace {
  std::array<T, Slots> slots;
  std::array<T, Stack> stack;
  std::array<T, Lookups> fracs;
  std::array<int, Lookups> cells;
};

// fmod(x, y) on T (Ceres' Jet has none): the value std::fmod's, the derivative that of
// x - n y with n the integer quotient held.
template <typename T>
T Fmod(const T& x, const T& y) {
  if constexpr (std::is_arithmetic_v<T>) {
    return std::fmod(x, y);
  } else {
    const double r = std::fmod(x.a, y.a);
    T result = x - y * std::round((x.a - r) / y.a);
    result.a = r;
    return result;
  }
}

// Runs the program on `slots` (model.variables.size() values, the inputs set, the others
// overwritten) with scratch `stack` (model.stack_depth), `fracs` and `cells` (one per look-up).
template <typename T>
void EvaluateProgram(const Model& model, T* slots, T* stack, T* fracs, int* cells) {
  using std::abs;
  using std::acos;
  using std::asin;
  using std::atan;
  using std::atan2;
  using std::cos;
  using std::exp;
  using std::log;
  using std::log10;
  using std::pow;
  using std::sin;
  using std::sqrt;
  using std::tan;
  constexpr double kHuge = HUGE_VAL;                  // JSBSim's HUGE_VAL results
  const double kInvLog10Of2 = 1.0 / std::log10(2.0);  // FGFunction.cpp's invlog2val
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
      case Op::kSin:
        stack[sp - 1] = sin(stack[sp - 1]);
        break;
      case Op::kCos:
        stack[sp - 1] = cos(stack[sp - 1]);
        break;
      case Op::kTan:
        stack[sp - 1] = tan(stack[sp - 1]);
        break;
      case Op::kAsin:
        stack[sp - 1] = asin(stack[sp - 1]);
        break;
      case Op::kAcos:
        stack[sp - 1] = acos(stack[sp - 1]);
        break;
      case Op::kAtan:
        stack[sp - 1] = atan(stack[sp - 1]);
        break;
      case Op::kAtan2:
        --sp;
        stack[sp - 1] = atan2(stack[sp - 1], stack[sp]);
        break;
      case Op::kExp:
        stack[sp - 1] = exp(stack[sp - 1]);
        break;
      // The domain tests of kSqrt ... kFmod are branches on T: the value outside is a constant.
      case Op::kSqrt:
        stack[sp - 1] = stack[sp - 1] >= 0.0 ? sqrt(stack[sp - 1]) : T(-kHuge);
        break;
      case Op::kLn:
        stack[sp - 1] = stack[sp - 1] > 0.0 ? log(stack[sp - 1]) : T(-kHuge);
        break;
      case Op::kLog10:
        stack[sp - 1] = stack[sp - 1] > 0.0 ? log10(stack[sp - 1]) : T(-kHuge);
        break;
      case Op::kLog2:
        stack[sp - 1] = stack[sp - 1] > 0.0 ? log10(stack[sp - 1]) * kInvLog10Of2 : T(-kHuge);
        break;
      case Op::kQuotient:
        --sp;
        stack[sp - 1] = stack[sp] != 0.0 ? stack[sp - 1] / stack[sp] : T(kHuge);
        break;
      case Op::kFmod:
        --sp;
        stack[sp - 1] = stack[sp] != 0.0 ? Fmod(stack[sp - 1], stack[sp]) : T(kHuge);
        break;
      case Op::kMod: {
        --sp;
        const int y = static_cast<int>(table_detail::PartValue(stack[sp]));
        if (y == 0)
          throw NoSolutionError(
              model.file + ":" + std::to_string(static_cast<int>(in.a)) + ": mod: divisor " +
              FormatNumber(table_detail::PartValue(stack[sp])) + " truncates to 0");
        stack[sp - 1] =
            T(static_cast<double>(static_cast<int>(table_detail::PartValue(stack[sp - 1])) % y));
        break;
      }
      // kMin ... kNe, kTruth, kSign, kSwitch and the clips branch on T values: the derivative
      // is one-sided where they switch.
      case Op::kMin:
        --sp;
        if (stack[sp] < stack[sp - 1]) stack[sp - 1] = stack[sp];
        break;
      case Op::kMax:
        --sp;
        if (stack[sp] > stack[sp - 1]) stack[sp - 1] = stack[sp];
        break;
      case Op::kLe:
        --sp;
        stack[sp - 1] = stack[sp - 1] <= stack[sp] ? T(1.0) : T(0.0);
        break;
      case Op::kGe:
        --sp;
        stack[sp - 1] = stack[sp - 1] >= stack[sp] ? T(1.0) : T(0.0);
        break;
      case Op::kEq:
        --sp;
        stack[sp - 1] = stack[sp - 1] == stack[sp] ? T(1.0) : T(0.0);
        break;
      case Op::kNe:
        --sp;
        stack[sp - 1] = stack[sp - 1] != stack[sp] ? T(1.0) : T(0.0);
        break;
      case Op::kTruth: {
        const double x = std::fabs(table_detail::PartValue(stack[sp - 1]));
        if (!(x < 1e-9) && !(x - 1.0 < 1e-9))
          throw NoSolutionError(
              model.file + ":" + std::to_string(static_cast<int>(in.a)) + ": condition is " +
              FormatNumber(table_detail::PartValue(stack[sp - 1])) + ", neither 0 nor 1");
        stack[sp - 1] = T(x < 1e-9 ? 0.0 : 1.0);
        break;
      }
      case Op::kInteger:
        stack[sp - 1] = T(std::trunc(table_detail::PartValue(stack[sp - 1])));
        break;
      case Op::kFraction:
        stack[sp - 1] = stack[sp - 1] - std::trunc(table_detail::PartValue(stack[sp - 1]));
        break;
      case Op::kFloor:
        stack[sp - 1] = T(std::floor(table_detail::PartValue(stack[sp - 1])));
        break;
      case Op::kCeil:
        stack[sp - 1] = T(std::ceil(table_detail::PartValue(stack[sp - 1])));
        break;
      case Op::kSign:
        stack[sp - 1] = T(stack[sp - 1] < 0.0 ? -1.0 : 1.0);
        break;
      case Op::kSwitch: {
        const double i = table_detail::PartValue(stack[--sp]);
        if (!(i >= 0.0) || static_cast<std::size_t>(i + 0.5) >= static_cast<std::size_t>(in.index))
          throw NoSolutionError(model.file + ":" + std::to_string(static_cast<int>(in.a)) +
                                ": switch: index " + FormatNumber(i) + " outside [0, " +
                                std::to_string(in.index - 1) + "]");
        pc += static_cast<int>(static_cast<std::size_t>(i + 0.5));
        break;
      }
      case Op::kInterpolate1d: {
        // FGFunction.cpp's <interpolate1d>: the end values outside [x1, xn], else a bisection
        // on the pairs and the straight line between the two that bracket x.
        sp -= 2 * in.index;
        const T* p = stack + sp - 1;  // p[0] = x, then x1, y1, x2, y2, ...
        const T& x = p[0];
        std::size_t lo = 0, hi = static_cast<std::size_t>(in.index) - 1;
        if (!(x > p[1])) {
          stack[sp - 1] = p[2];
          break;
        }
        if (!(x < p[2 * hi + 1])) {
          stack[sp - 1] = p[2 * hi + 2];
          break;
        }
        bool exact = false;
        while (hi - lo > 1) {
          const std::size_t m = (hi - lo) / 2 + lo;
          if (x < p[2 * m + 1]) {
            hi = m;
          } else if (x > p[2 * m + 1]) {
            lo = m;
          } else {
            stack[sp - 1] = p[2 * m + 2];
            exact = true;
            break;
          }
        }
        if (!exact)
          stack[sp - 1] = p[2 * lo + 2] + (x - p[2 * lo + 1]) * (p[2 * hi + 2] - p[2 * lo + 2]) /
                                              (p[2 * hi + 1] - p[2 * lo + 1]);
        break;
      }
      case Op::kClip: {  // FGJSBBase::Constrain, unless max < min
        sp -= 2;
        const T& lo = stack[sp];
        const T& hi = stack[sp + 1];
        if (!(hi - lo < 0.0)) {
          if (stack[sp - 1] < lo)
            stack[sp - 1] = lo;
          else if (stack[sp - 1] > hi)
            stack[sp - 1] = hi;
        }
        break;
      }
      case Op::kClipCyclic: {  // a range of 0 constrains to it, a negative one is ignored
        sp -= 2;
        const T& lo = stack[sp];
        const T range = stack[sp + 1] - lo;
        if (range > 0.0) {
          stack[sp - 1] = Fmod(stack[sp - 1] - lo, range) + lo;
          if (stack[sp - 1] < lo) stack[sp - 1] = stack[sp - 1] + range;
        } else if (range == 0.0) {
          stack[sp - 1] = lo;
        }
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
