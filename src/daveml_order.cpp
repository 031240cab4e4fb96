// The DAVE-ML variables' code emitted in dependency order (cycles, undefined uses refused).
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "daveml_compiler.hpp"

namespace flightsim::daveml::compile {
namespace {

constexpr int kMaxDependencyChain = 2000;  // variables each using the next

}  // namespace

void Compiler::EmitInputLimits() {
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
std::vector<std::pair<int, const Element*>> Compiler::UsesOf(int slot) const {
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
void Compiler::Visit(int root) {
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
void Compiler::EmitVariable(int slot) {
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

void Compiler::EmitLimitsAndStore(int slot) {
  const auto [lo, hi] = limits_[slot];
  if (!std::isinf(lo) || !std::isinf(hi)) Emit(Op::kClamp, 0, lo, hi);
  Emit(Op::kStore, slot);
}
}  // namespace flightsim::daveml::compile
