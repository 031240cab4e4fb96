// The JSBSim program compiler (jsbsim_program.hpp): property names, the registry of
// definitions, and the compile that orders them (iteratively) and links their code.
#include "jsbsim_program.hpp"

#include <algorithm>
#include <cctype>
#include <stdexcept>
#include <utility>

#include "jsbsim_program_emit.hpp"

namespace flightsim::jsbsim {

std::string CanonicalProperty(std::string_view name) {
  std::string s = xml::Trim(name);
  constexpr std::string_view kFdmRoot = "/fdm/jsbsim/";  // FGFDMExec's instance root
  if (s.compare(0, kFdmRoot.size(), kFdmRoot) == 0) s.erase(0, kFdmRoot.size());
  // "node[0]" and "node" are one node of JSBSim's (SimGear's) property tree.
  for (std::size_t at = s.find("[0]"); at != std::string::npos; at = s.find("[0]", at)) {
    if (at + 3 == s.size() || s[at + 3] == '/')
      s.erase(at, 3);
    else
      at += 3;
  }
  return s;
}

std::string ComponentProperty(std::string_view name) {
  std::string s = xml::Trim(name);
  if (s.find('/') != std::string::npos) return CanonicalProperty(s);
  for (char& c : s)
    c = std::isspace(static_cast<unsigned char>(c))
            ? '-'
            : static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s.empty() ? "fcs" : "fcs/" + s;
}

namespace detail {

std::string Where(const std::string& file, const Element& e) {
  return file + ":" + std::to_string(e.line) + ": " + e.name;
}

void Fail(const std::string& file, const Element& e, const std::string& what) {
  throw InputError(Where(file, e) + ": " + what);
}

std::string PropertyName(const std::string& file, const Element& e, std::string_view text) {
  const std::string name = CanonicalProperty(text);
  if (name.empty()) Fail(file, e, "property name missing");
  if (name.find('#') != std::string::npos)
    Fail(file, e,
         "property '" + name + "': '#' (an engine's number) is only legal in an engine's file");
  for (const char c : name)
    if (std::isspace(static_cast<unsigned char>(c)))
      Fail(file, e, "property '" + name + "' holds white space");
  return name;
}

std::string BoundName(const std::string& file, const Element& e, std::string_view name) {
  std::string s = xml::Trim(name);
  for (char& c : s)
    if (std::isspace(static_cast<unsigned char>(c))) c = '-';
  return PropertyName(file, e, s);
}

double NumberOf(const std::string& file, const Element& e) {
  const std::string text = xml::Trim(e.text);
  const std::optional<double> x = xml::ParseNumber(text);
  if (!x || !std::isfinite(*x)) Fail(file, e, "'" + text + "' is not a finite number");
  return *x;
}

int Registry::SlotOf(const std::string& property) {
  const auto it = index.find(property);
  if (it != index.end()) return it->second;
  const int slot = static_cast<int>(slots.size());
  slots.push_back(Slot{property});
  index.emplace(property, slot);
  return slot;
}

void Registry::Define(int slot, Fragment fragment, const std::string& where, bool component) {
  Slot& s = slots[slot];
  if (s.definition >= 0 && component && definitions[s.definition].component) {
    if (s.second_writer.empty()) s.second_writer = where;
    return;
  }
  if (s.definition >= 0)
    throw InputError(where + ": property '" + s.id + "' defined twice (first at " +
                     definitions[s.definition].where + ")");
  s.definition = static_cast<int>(definitions.size());
  definitions.push_back(Definition{slot, where, std::move(fragment), component});
}

}  // namespace detail

using detail::Element;

struct ProgramCompiler::Impl {
  detail::Registry registry;

  // The definitions the roots reach, dependencies first, found without recursion along the
  // chain of properties. A property read and never supplied is an InputError at the element
  // reading it, or, when `unresolved` is given, listed there (first read first) and skipped.
  std::vector<int> Order(std::vector<std::string>* unresolved) const {
    enum State : unsigned char { kUnvisited, kVisiting, kDone };
    const std::vector<detail::Slot>& slots = registry.slots;
    std::vector<State> state(slots.size(), kUnvisited);
    std::vector<int> order;
    struct Frame {
      int slot;
      std::size_t next;  // the next read of its definition to visit
      const std::string* where;
    };
    std::vector<Frame> stack;
    for (std::size_t root = 0; root < slots.size(); ++root) {
      if (!slots[root].root || state[root] != kUnvisited) continue;
      state[root] = kVisiting;
      stack.push_back(Frame{static_cast<int>(root), 0, nullptr});
      while (!stack.empty()) {
        Frame& top = stack.back();
        const detail::Slot& s = slots[top.slot];
        if (s.input || s.constant || s.definition < 0) {
          if (!s.input && !s.constant) {
            if (unresolved == nullptr) {
              if (top.where == nullptr)
                throw InputError(registry.file + ": property '" + s.id +
                                 "' is read and neither defined nor supplied");
              throw InputError(*top.where + ": property '" + s.id +
                               "' is neither defined in the model nor supplied by flightsim");
            }
            unresolved->push_back(s.id);
          }
          state[top.slot] = kDone;
          stack.pop_back();
          continue;
        }
        const detail::Definition& d = registry.definitions[s.definition];
        if (!s.second_writer.empty()) {
          if (unresolved == nullptr)
            throw InputError(d.where + ": property '" + s.id + "' is written by two components (" +
                             s.second_writer +
                             " too): which value JSBSim's order of running leaves is not a "
                             "steady state flightsim evaluates");
          state[top.slot] = kDone;
          stack.pop_back();
          continue;
        }
        if (top.next == d.fragment.reads.size()) {
          state[top.slot] = kDone;
          order.push_back(s.definition);
          stack.pop_back();
          continue;
        }
        const detail::Read& r = d.fragment.reads[top.next++];
        if (state[r.slot] == kDone) continue;
        if (state[r.slot] == kVisiting) {
          if (unresolved != nullptr) continue;
          std::string cycle = slots[r.slot].id;
          std::size_t from = stack.size();
          while (stack[from - 1].slot != r.slot) --from;
          for (std::size_t k = from; k < stack.size(); ++k)
            cycle += " -> " + slots[stack[k].slot].id;
          cycle += " -> " + slots[r.slot].id;
          throw InputError(r.where + ": property cycle " + cycle);
        }
        state[r.slot] = kVisiting;
        stack.push_back(Frame{r.slot, 0, &r.where});
      }
    }
    return order;
  }
};

ProgramCompiler::ProgramCompiler(std::string file) : impl_(std::make_unique<Impl>()) {
  impl_->registry.file = std::move(file);
}
ProgramCompiler::~ProgramCompiler() = default;
ProgramCompiler::ProgramCompiler(ProgramCompiler&&) noexcept = default;
ProgramCompiler& ProgramCompiler::operator=(ProgramCompiler&&) noexcept = default;

int ProgramCompiler::Input(std::string_view property) {
  const int slot = impl_->registry.SlotOf(CanonicalProperty(property));
  detail::Slot& s = impl_->registry.slots[slot];
  if (s.constant) throw std::logic_error("property '" + s.id + "' is a Constant already");
  s.input = true;
  return slot;
}

int ProgramCompiler::Constant(std::string_view property, double value) {
  const int slot = impl_->registry.SlotOf(CanonicalProperty(property));
  detail::Slot& s = impl_->registry.slots[slot];
  if (s.input) throw std::logic_error("property '" + s.id + "' is an Input already");
  s.constant = true;
  s.value = value;
  return slot;
}

void ProgramCompiler::Define(std::string_view property, const xml::Element& function,
                             const std::string& file) {
  detail::Registry& registry = impl_->registry;
  const int slot = registry.SlotOf(detail::PropertyName(file, function, property));
  detail::Emitter emitter(registry, file);
  emitter.FunctionBody(function);
  registry.Define(slot, emitter.Finish(slot), detail::Where(file, function));
}

void ProgramCompiler::DefineComponent(const xml::Element& component, const std::string& file) {
  detail::DefineComponent(impl_->registry, component, file);
}

int ProgramCompiler::Term(const xml::Element& function, const std::string& file) {
  detail::Registry& registry = impl_->registry;
  const std::string* name = function.Attribute("name");
  const std::string property = name != nullptr
                                   ? detail::BoundName(file, function, *name)
                                   : "function@" + file + ":" + std::to_string(function.line);
  const int slot = registry.SlotOf(property);
  detail::Emitter emitter(registry, file);
  emitter.FunctionBody(function);
  registry.Define(slot, emitter.Finish(slot), detail::Where(file, function));
  registry.slots[slot].root = true;
  return slot;
}

int ProgramCompiler::Require(std::string_view property) {
  const int slot = impl_->registry.SlotOf(CanonicalProperty(property));
  impl_->registry.slots[slot].root = true;
  return slot;
}

bool ProgramCompiler::Defines(std::string_view property) const {
  const auto it = impl_->registry.index.find(CanonicalProperty(property));
  return it != impl_->registry.index.end() && impl_->registry.slots[it->second].definition >= 0;
}

std::vector<std::string> ProgramCompiler::Unresolved() const {
  std::vector<std::string> unresolved;
  impl_->Order(&unresolved);
  return unresolved;
}

daveml::Model ProgramCompiler::Compile() {
  detail::Registry& registry = impl_->registry;
  const std::vector<int> order = impl_->Order(nullptr);
  daveml::Model model;
  model.file = registry.file;
  for (const detail::Slot& s : registry.slots) {
    daveml::Variable v;
    v.id = s.id;
    v.name = s.id;
    v.is_input = s.input;
    v.is_output = s.root;
    v.initial = s.value;
    model.variables.push_back(std::move(v));
  }
  model.IndexVariables();
  for (const int d : order) {
    detail::Fragment& f = registry.definitions[d].fragment;
    const int code_base = static_cast<int>(model.code.size());
    const int table_base = static_cast<int>(model.tables.size());
    const int lookup_base = static_cast<int>(model.lookups.size());
    for (daveml::Instruction in : f.code) {
      if (in.op == daveml::Op::kJump || in.op == daveml::Op::kJumpIfFalse) in.index += code_base;
      if (in.op == daveml::Op::kLocate) in.index += lookup_base;
      if (in.op == daveml::Op::kTable) in.index += table_base;
      model.code.push_back(in);
    }
    for (std::size_t t = 0; t < f.tables.size(); ++t) {
      std::array<int, kMaxTableDimensions> ids = f.table_lookups[t];
      for (std::size_t k = 0; k < f.tables[t].axes.size(); ++k) ids[k] += lookup_base;
      model.table_lookups.push_back(ids);
      model.tables.push_back(std::move(f.tables[t]));
    }
    for (daveml::Lookup& l : f.lookups) model.lookups.push_back(std::move(l));
    model.stack_depth = std::max(model.stack_depth, f.stack_depth);
  }
  registry = detail::Registry{};
  return model;
}

}  // namespace flightsim::jsbsim
