// The inside of the JSBSim program compiler (jsbsim_program.hpp): the registry of properties
// and definitions (jsbsim_program.cpp), the emitter of one definition's code for the function
// language and tables (jsbsim_program_function.cpp, jsbsim_program_table.cpp) and for the
// flight-control components (jsbsim_program_fcs.cpp).
#pragma once

#include <array>
#include <functional>
#include <limits>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "flightsim/daveml_program.hpp"
#include "jsbsim_program.hpp"
#include "xml_tree.hpp"

namespace flightsim::jsbsim::detail {

using xml::Element;

// "FILE:LINE: ELEMENT", the head of every message about an element.
std::string Where(const std::string& file, const Element& e);
[[noreturn]] void Fail(const std::string& file, const Element& e, const std::string& what);

// A property a definition reads, and where (for messages).
struct Read {
  int slot = 0;
  std::string where;
};

// The code of one definition: it leaves the stack as it found it and ends with the kStore of
// its slot. Its tables and look-ups are numbered from 0; Compile relocates them, and the
// jumps, into the model.
struct Fragment {
  std::vector<daveml::Instruction> code;
  std::vector<GriddedTable> tables;
  std::vector<std::array<int, kMaxTableDimensions>> table_lookups;
  std::vector<daveml::Lookup> lookups;
  int stack_depth = 0;
  std::vector<Read> reads;
};

struct Definition {
  int slot = 0;
  std::string where;  // the defining element
  Fragment fragment;
  bool component = false;  // an FCS component's output (written, not tied, by JSBSim)
};

struct Slot {
  std::string id;  // the canonical property
  bool input = false;
  bool constant = false;
  double value = std::numeric_limits<double>::quiet_NaN();  // a constant's
  bool root = false;                                        // a Term or Require
  int definition = -1;
  std::string second_writer{};  // a second component writing it, where (see Registry::Define)
};

// The compiler's state: the slots, keyed by canonical property, and the definitions.
struct Registry {
  std::string file;
  std::vector<Slot> slots;
  std::map<std::string, int, std::less<>> index;
  std::vector<Definition> definitions;

  // The slot of a canonical property, added when new.
  int SlotOf(const std::string& property);
  // Registers the definition of `slot`; InputError at `where` when it has one already, unless
  // both are components' outputs: JSBSim ties a function's or table's property (a second
  // binding is its error too) but components only write theirs, so two may write one; that
  // property is then refused only where something reads it (second_writer).
  void Define(int slot, Fragment fragment, const std::string& where, bool component = false);
};

// A property name as written after a '-' sign is taken off, checked (InputError at `e`) and
// made canonical.
std::string PropertyName(const std::string& file, const Element& e, std::string_view text);
// The property a name attribute binds (a <function>'s, a <table>'s): white space becomes '-'
// (FGPropertyManager::mkPropertyName), then canonical.
std::string BoundName(const std::string& file, const Element& e, std::string_view name);
// The number an element holds (<value>, <bias>, <position>); InputError naming it otherwise.
double NumberOf(const std::string& file, const Element& e);

// Emits one definition's code.
class Emitter {
 public:
  Emitter(Registry& registry, const std::string& file) : registry_(registry), file_(file) {}

  // Pushes the value of the one operation of a <function> (JSBSim takes exactly one, besides
  // <description>).
  void FunctionBody(const Element& function);
  // Pushes the value of an element of the function language (an operation, <property>,
  // <value>, <table>, ...). One with a name attribute is a definition of its own, read here.
  void Expression(const Element& e);
  // Pushes a property's value; `text` may start with '-' (FGPropertyValue).
  void Property(const Element& at, std::string_view text);
  // Pushes a number, or else a property (FGParameterValue).
  void Parameter(const Element& at, std::string_view text);
  // Pushes a <table>'s value (jsbsim_program_table.cpp).
  void Table(const Element& table);

  // One instruction and its effect on the stack's depth.
  void Emit(daveml::Op op, int effect, int index = 0, double a = 0.0, double b = 0.0);
  void Push(double constant) { Emit(daveml::Op::kConst, +1, 0, constant); }
  int Here() const { return static_cast<int>(fragment_.code.size()); }
  // The jump at `at` goes to `target`.
  void Patch(int at, int target) { fragment_.code[at].index = target; }
  int depth() const { return depth_; }
  void set_depth(int depth) { depth_ = depth; }
  // A look-up of a property on breakpoints (kLocate's), its number in this fragment.
  int AddLookup(const Element& at, std::string_view text, TableAxis axis);
  // A table (kTable's) over look-ups, its number in this fragment.
  int AddTable(GriddedTable table, const std::vector<int>& lookups);

  // The fragment, ending with the kStore of `slot`.
  Fragment Finish(int slot);

  Registry& registry() { return registry_; }
  const std::string& file() const { return file_; }
  [[noreturn]] void Fail(const Element& e, const std::string& what) const {
    detail::Fail(file_, e, what);
  }

 private:
  void Operation(const Element& e);
  // The slot holding a property's value with its sign (a negated property is a definition of
  // its own, "-NAME").
  int SignedSlot(const Element& at, std::string_view text);
  void Arguments(const Element& e, std::vector<const Element*>& args) const;

  Registry& registry_;
  const std::string& file_;
  Fragment fragment_;
  int depth_ = 0;
};

// Registers a flight-control component's definitions (jsbsim_program_fcs.cpp).
void DefineComponent(Registry& registry, const Element& component, const std::string& file);

}  // namespace flightsim::jsbsim::detail
