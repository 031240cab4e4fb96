// JSBSim's function language compiled to the flat program: each operation as JSBSim 1.3's
// FGFunction::Load defines it (src/math/FGFunction.cpp; v1.3.1 and master agree), with its
// argument counts (aFunc<f, Nmin>(..., Nmax), VarArgsFn, CheckOddOrEvenArguments).
#include <cmath>
#include <utility>

#include "jsbsim_program_emit.hpp"

namespace flightsim::jsbsim::detail {

using daveml::Op;

void Emitter::Emit(Op op, int effect, int index, double a, double b) {
  fragment_.code.push_back(daveml::Instruction{op, index, a, b});
  depth_ += effect;
  fragment_.stack_depth = std::max(fragment_.stack_depth, depth_);
}

int Emitter::AddLookup(const Element& at, std::string_view text, TableAxis axis) {
  daveml::Lookup l;
  l.slot = SignedSlot(at, text);
  l.axis = std::move(axis);
  l.bp_id = Where(file_, at);
  fragment_.lookups.push_back(std::move(l));
  return static_cast<int>(fragment_.lookups.size()) - 1;
}

int Emitter::AddTable(GriddedTable table, const std::vector<int>& lookups) {
  std::array<int, kMaxTableDimensions> ids{};
  for (std::size_t k = 0; k < lookups.size(); ++k) ids[k] = lookups[k];
  fragment_.tables.push_back(std::move(table));
  fragment_.table_lookups.push_back(ids);
  return static_cast<int>(fragment_.tables.size()) - 1;
}

Fragment Emitter::Finish(int slot) {
  Emit(Op::kStore, -1, slot);
  return std::move(fragment_);
}

int Emitter::SignedSlot(const Element& at, std::string_view text) {
  std::string_view t = text;
  while (!t.empty() && std::isspace(static_cast<unsigned char>(t.front()))) t.remove_prefix(1);
  const bool negated = !t.empty() && t.front() == '-';
  if (negated) t.remove_prefix(1);
  const std::string name = PropertyName(file_, at, t);
  const int slot = registry_.SlotOf(name);
  fragment_.reads.push_back(Read{slot, Where(file_, at)});
  if (!negated) return slot;
  // FGPropertyValue's Sign: "-NAME" is NAME negated, one definition however many read it.
  const int negative = registry_.SlotOf("-" + name);
  if (registry_.slots[negative].definition < 0) {
    Emitter negation(registry_, file_);
    negation.Emit(Op::kLoad, +1, slot);
    negation.Emit(Op::kNeg, 0);
    negation.fragment_.reads.push_back(Read{slot, Where(file_, at)});
    registry_.Define(negative, negation.Finish(negative), Where(file_, at));
  }
  fragment_.reads.back().slot = negative;
  return negative;
}

void Emitter::Property(const Element& at, std::string_view text) {
  Emit(Op::kLoad, +1, SignedSlot(at, text));
}

void Emitter::Parameter(const Element& at, std::string_view text) {
  const std::string t = xml::Trim(text);
  if (t.empty()) Fail(at, "needs a number or a property name");
  // FGParameterValue: a number when the text reads as one, else a property.
  if (const std::optional<double> x = xml::ParseNumber(t)) {
    if (!std::isfinite(*x)) Fail(at, "'" + t + "' is not a finite number");
    Push(*x);
  } else {
    Property(at, t);
  }
}

void Emitter::Arguments(const Element& e, std::vector<const Element*>& args) const {
  for (const auto& c : e.children)
    if (c->name != "description") args.push_back(c.get());
}

void Emitter::FunctionBody(const Element& function) {
  std::vector<const Element*> args;
  Arguments(function, args);
  // FGFunction::FGFunction: CheckMinArguments(el, 1), CheckMaxArguments(el, 1).
  if (args.size() != 1)
    Fail(function, "holds " + std::to_string(args.size()) + " operations, JSBSim takes exactly 1");
  Expression(*args.front());
}

void Emitter::Expression(const Element& e) {
  const std::string* name = e.Attribute("name");
  const bool is_data =
      e.name == "property" || e.name == "p" || e.name == "value" || e.name == "v" || e.name == "pi";
  if (name == nullptr || is_data) {
    Operation(e);
    return;
  }
  // A named operation or table binds its value to a property (FGFunction::CreateOutputNode,
  // FGTable::bind): a definition of its own, which this one reads.
  const int slot = registry_.SlotOf(BoundName(file_, e, *name));
  Emitter named(registry_, file_);
  named.Operation(e);
  registry_.Define(slot, named.Finish(slot), Where(file_, e));
  fragment_.reads.push_back(Read{slot, Where(file_, e)});
  Emit(Op::kLoad, +1, slot);
}

namespace {

// Operations of one argument, the op that computes each.
struct Unary {
  const char* name;
  Op op;
};
constexpr Unary kUnary[] = {
    {"sqrt", Op::kSqrt},       {"log2", Op::kLog2},         {"ln", Op::kLn},
    {"log10", Op::kLog10},     {"sign", Op::kSign},         {"exp", Op::kExp},
    {"abs", Op::kAbs},         {"sin", Op::kSin},           {"cos", Op::kCos},
    {"tan", Op::kTan},         {"asin", Op::kAsin},         {"acos", Op::kAcos},
    {"atan", Op::kAtan},       {"floor", Op::kFloor},       {"ceil", Op::kCeil},
    {"integer", Op::kInteger}, {"fraction", Op::kFraction},
};

// Operations of exactly two arguments.
struct Binary {
  const char* name;
  Op op;
};
constexpr Binary kBinary[] = {
    {"quotient", Op::kQuotient},
    {"atan2", Op::kAtan2},
    {"fmod", Op::kFmod},
    {"mod", Op::kMod},
    {"lt", Op::kLt},
    {"le", Op::kLe},
    {"gt", Op::kGt},
    {"ge", Op::kGe},
    {"eq", Op::kEq},
    {"nq", Op::kNe},
};

// JSBSim operations flightsim does not compile, and why.
struct Refused {
  const char* name;
  const char* why;
};
constexpr Refused kRefused[] = {
    {"random", "a random number has no steady state"},
    {"urandom", "a random number has no steady state"},
    {"roundmultiple", "not supported by flightsim"},
    {"rotation_alpha_local", "not supported by flightsim"},
    {"rotation_beta_local", "not supported by flightsim"},
    {"rotation_gamma_local", "not supported by flightsim"},
    {"rotation_bf_to_wf", "not supported by flightsim"},
    {"rotation_wf_to_bf", "not supported by flightsim"},
};

std::string Count(std::size_t n) {
  return std::to_string(n) + (n == 1 ? " argument" : " arguments");
}

}  // namespace

void Emitter::Operation(const Element& e) {
  const std::string& op = e.name;
  if (op == "property" || op == "p") {
    if (e.Attribute("apply") != nullptr)
      Fail(e, "template functions (apply=) are not supported by flightsim");
    Property(e, e.text);
    return;
  }
  if (op == "value" || op == "v") {
    Push(NumberOf(file_, e));
    return;
  }
  if (op == "table" || op == "t") {
    Table(e);
    return;
  }
  std::vector<const Element*> args;
  Arguments(e, args);
  const std::size_t n = args.size();
  const int line = e.line;
  auto need = [&](std::size_t lo, std::size_t hi) {
    if (n < lo || n > hi)
      Fail(e, "has " + Count(n) + ", JSBSim takes " +
                  (lo == hi                ? std::to_string(lo)
                   : hi == std::size_t(-1) ? "at least " + std::to_string(lo)
                                           : std::to_string(lo) + " to " + std::to_string(hi)));
  };
  const std::size_t kMany = std::size_t(-1);
  if (op == "pi") {
    need(0, 0);  // aFunc<f, 0>: no arguments
    Push(M_PI);
    return;
  }
  for (const Unary& u : kUnary) {
    if (op != u.name) continue;
    need(1, 1);
    Expression(*args[0]);
    Emit(u.op, 0);
    return;
  }
  for (const Binary& b : kBinary) {
    if (op != b.name) continue;
    need(2, 2);
    Expression(*args[0]);
    Expression(*args[1]);
    Emit(b.op, -1, 0, line);
    return;
  }
  if (op == "product" || op == "sum" || op == "difference" || op == "avg") {
    // VarArgsFn: at least 2, except that one argument is that argument (JSBSim warns).
    need(1, kMany);
    Expression(*args[0]);
    const Op combine = op == "product" ? Op::kMul : op == "difference" ? Op::kSub : Op::kAdd;
    for (std::size_t i = 1; i < n; ++i) {
      Expression(*args[i]);
      Emit(combine, -1);
    }
    if (op == "avg" && n > 1) {
      Push(static_cast<double>(n));
      Emit(Op::kDiv, -1);
    }
    return;
  }
  if (op == "min" || op == "max") {
    need(1, kMany);
    if (n == 1) {
      Expression(*args[0]);
      return;
    }
    // The running extreme starts at +-HUGE_VAL and takes x when x < min (x > max).
    Push(op == "min" ? HUGE_VAL : -HUGE_VAL);
    for (const Element* a : args) {
      Expression(*a);
      Emit(op == "min" ? Op::kMin : Op::kMax, -1);
    }
    return;
  }
  if (op == "toradians" || op == "todegrees") {
    need(1, 1);
    Expression(*args[0]);  // x*M_PI/180. and x*180./M_PI, in that order
    Push(op == "toradians" ? M_PI : 180.0);
    Emit(Op::kMul, -1);
    Push(op == "toradians" ? 180.0 : M_PI);
    Emit(Op::kDiv, -1);
    return;
  }
  if (op == "pow") {
    need(2, 2);
    Expression(*args[0]);
    if (args[1]->name == "value" || args[1]->name == "v") {
      Emit(Op::kPowConst, 0, 0, NumberOf(file_, *args[1]));
    } else {
      Expression(*args[1]);
      Emit(Op::kPow, -1);
    }
    return;
  }
  if (op == "not") {
    need(1, 1);
    Expression(*args[0]);
    Emit(Op::kTruth, 0, 0, line);
    Emit(Op::kNeg, 0);  // 1 - b
    Push(1.0);
    Emit(Op::kAdd, -1);
    return;
  }
  if (op == "and" || op == "or") {
    // aFunc<f, 2>(..., MaxArgs); each argument through GetBinary, stopping at the first that
    // decides (false for and, true for or).
    need(2, kMany);
    const int base = depth_;
    std::vector<int> exits;
    for (const Element* a : args) {
      Expression(*a);
      Emit(Op::kTruth, 0, 0, a->line);
      const int test = Here();
      Emit(Op::kJumpIfFalse, -1);
      if (op == "and") {
        exits.push_back(test);  // false: the result is 0
      } else {
        Push(1.0);
        exits.push_back(Here());
        Emit(Op::kJump, 0);
        set_depth(base);
        Patch(test, Here());
      }
    }
    Push(op == "and" ? 1.0 : 0.0);
    if (op == "and") {
      const int done = Here();
      Emit(Op::kJump, 0);
      set_depth(base);
      for (const int x : exits) Patch(x, Here());
      Push(0.0);
      Patch(done, Here());
    } else {
      for (const int x : exits) Patch(x, Here());
    }
    return;
  }
  if (op == "ifthen") {
    need(3, 3);
    Expression(*args[0]);
    Emit(Op::kTruth, 0, 0, line);
    const int test = Here();
    Emit(Op::kJumpIfFalse, -1);
    const int base = depth_;
    Expression(*args[1]);
    const int done = Here();
    Emit(Op::kJump, 0);
    set_depth(base);
    Patch(test, Here());
    Expression(*args[2]);
    Patch(done, Here());
    return;
  }
  if (op == "switch") {
    // The index rounded (size_t(x + 0.5)) picks one of the n - 1 values after it.
    need(2, kMany);
    Expression(*args[0]);
    const int branches = static_cast<int>(n) - 1;
    Emit(Op::kSwitch, -1, branches, line);
    const int table = Here();
    for (int i = 0; i < branches; ++i) Emit(Op::kJump, 0);
    const int base = depth_;
    std::vector<int> exits;
    for (int i = 0; i < branches; ++i) {
      set_depth(base);
      Patch(table + i, Here());
      Expression(*args[i + 1]);
      if (i + 1 < branches) {
        exits.push_back(Here());
        Emit(Op::kJump, 0);
      }
    }
    for (const int x : exits) Patch(x, Here());
    return;
  }
  if (op == "interpolate1d") {
    // aFunc<f, 5>(..., MaxArgs, OddEven::Odd): x, then (x_i, y_i) pairs.
    need(5, kMany);
    if (n % 2 == 0) Fail(e, "has " + Count(n) + ", JSBSim takes an odd number (x, then pairs)");
    for (const Element* a : args) Expression(*a);
    Emit(Op::kInterpolate1d, -static_cast<int>(n - 1), static_cast<int>(n - 1) / 2);
    return;
  }
  for (const Refused& r : kRefused)
    if (op == r.name) Fail(e, std::string("operation ") + r.why);
  if (op == "ne") Fail(e, "not an operation of JSBSim (its not-equal is <nq>)");
  Fail(e, "not an operation of JSBSim's function language");
}

}  // namespace flightsim::jsbsim::detail
