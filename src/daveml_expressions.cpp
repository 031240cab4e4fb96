// DAVE-ML calculations: their MathML expressions compiled to postfix code.
#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "daveml_compiler.hpp"

namespace flightsim::daveml::compile {

// Postfix code of a MathML expression, with an explicit work stack (an expression may nest
// kMaxElementDepth deep, on a thread's small stack).
void Compiler::CompileExpression(const Element& top) {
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
void Compiler::Start(const Element& e, std::vector<Node>& work) {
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
const Element* Compiler::Advance(Node& node) {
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

const Element* Compiler::AdvancePiecewise(Node& node) {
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

void Compiler::Binary(Op op) {
  Emit(op);
  Grow(-1);
}

double Compiler::Constant(const Element& cn) const {
  if (const std::string* type = cn.Attribute("type"); type && *type != "real" && *type != "integer")
    Fail(cn, "type='" + *type + "' not supported (real, integer)");
  if (!cn.children.empty()) Fail(*cn.children.front(), "MathML element not supported inside cn");
  const std::string text = Trim(cn.text);
  const std::optional<double> x = ParseNumber(text);
  if (!x || !std::isfinite(*x)) Fail(cn, "'" + text + "' is not a finite number");
  return *x;
}
}  // namespace flightsim::daveml::compile
