// `aerodynamics.tables` (aircraft_tables.hpp): each coefficient's list of tables read with its
// positions checked, then compiled into the flat program of daveml_program.hpp: one kLocate per
// distinct (variable, breakpoints, rule), one kTable per table, times its rate, summed into the
// coefficient's slot.
#include "aircraft_tables.hpp"

#include <algorithm>
#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "aircraft_read.hpp"
#include "flightsim/daveml_aircraft.hpp"
#include "flightsim/errors.hpp"

namespace flightsim::detail {
namespace {

using A = TablesAerodynamics;

// The model's input slots, in TablesAerodynamics::Input order.
const std::vector<std::string> kInputNames = {"alpha",   "beta",        "mach",  "elevator",
                                              "aileron", "rudder",      "p_hat", "q_hat",
                                              "r_hat",   "alphadot_hat"};
const std::vector<std::string> kRates = {"p_hat", "q_hat", "r_hat", "alphadot_hat"};
const std::vector<std::string> kRules = {"hold", "linear", "refuse"};
constexpr std::array<Extrapolation, 3> kRuleValues = {Extrapolation::kHold, Extrapolation::kLinear,
                                                      Extrapolation::kRefuse};
const std::array<std::string, A::kNumCoefficients> kBodySet = {"CX", "CY", "CZ", "Cl", "Cm", "Cn"};
const std::array<std::string, A::kNumCoefficients> kStabilitySet = {"CL", "CD", "CY",
                                                                    "Cl", "Cm", "Cn"};

std::string JoinNames(const std::array<std::string, A::kNumCoefficients>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

// One table of a coefficient's sum, with the inputs of its axes and the rate it multiplies.
struct Term {
  GriddedTable table;
  std::array<int, kMaxTableDimensions> inputs{};
  int times = -1;  // an Input slot, or -1
};

// A list of numbers at `path`: `what` says what it holds for the message.
std::vector<Number> ReadNumberList(const FileReader& reader, const YamlNode& node,
                                   const std::string& path, int key_line, const char* what) {
  if (node.kind != YamlNode::Kind::kSequence)
    reader.Fail(node.kind == YamlNode::Kind::kNull ? key_line : node.line, path,
                std::string("expected a list of ") + what + ", got " + Describe(node));
  std::vector<Number> out;
  out.reserve(node.items.size());
  for (std::size_t i = 0; i < node.items.size(); ++i)
    out.push_back(
        reader.ReadNumber(*node.items[i], path + "[" + std::to_string(i) + "]", node.line));
  return out;
}

std::vector<double> ReadBreakpoints(const FileReader& reader, const YamlNode& node,
                                    const std::string& path, int key_line) {
  const std::vector<Number> b = ReadNumberList(reader, node, path, key_line, "breakpoints");
  if (b.size() < 2)
    reader.Fail(node.line, path, "needs at least 2 breakpoints, got " + std::to_string(b.size()));
  std::vector<double> out;
  for (std::size_t i = 0; i < b.size(); ++i) {
    if (i > 0 && !(b[i].value > b[i - 1].value))
      reader.Fail(
          b[i].line, b[i].path,
          "breakpoints must be strictly increasing, got " + b[i].text + " after " + b[i - 1].text);
    out.push_back(b[i].value);
  }
  return out;
}

Term ReadTerm(const FileReader& reader, const YamlNode& node, const std::string& path) {
  const MapReader m(reader, node, path, 0, SchemaBlock("aerodynamics.tables.*[]"));
  Term term;
  term.table.name = path;
  Extrapolation rule = Extrapolation::kHold;
  if (m.Has("extrapolate"))
    rule = kRuleValues[ReadChoice(reader, m, "extrapolate", kRules, "hold, linear, refuse")];
  if (m.Has("times"))
    term.times = A::kPHat + static_cast<int>(ReadChoice(reader, m, "times", kRates,
                                                        "p_hat, q_hat, r_hat, alphadot_hat"));
  const MapReader bp = m.SubMap("breakpoints", "aerodynamics.tables.*[].breakpoints");
  const YamlNode& bp_node = m.Required("breakpoints");
  const std::size_t d = bp_node.pairs.size();
  if (d < 1 || d > static_cast<std::size_t>(kMaxTableDimensions))
    reader.Fail(bp.line(), bp.path(),
                "needs 1 to " + std::to_string(kMaxTableDimensions) +
                    " independent variables, got " + std::to_string(d));
  std::string grid;
  for (std::size_t k = 0; k < d; ++k) {
    const YamlNode::Pair& p = bp_node.pairs[k];
    const std::string& name = p.key->text;  // a schema key: MapReader refused any other
    TableAxis axis;
    axis.name = name;
    axis.breakpoints = ReadBreakpoints(reader, *p.value, bp.Child(name), p.key->line);
    axis.below = axis.above = rule;
    term.inputs[k] = static_cast<int>(std::find(kInputNames.begin(), kInputNames.end(), name) -
                                      kInputNames.begin());
    grid += (grid.empty() ? "" : " x ") + std::to_string(axis.breakpoints.size()) + " " + name;
    term.table.axes.push_back(std::move(axis));
  }
  const std::size_t size = GridPoints(term.table.axes);
  if (size == 0)
    reader.Fail(bp.line(), bp.path(),
                "the breakpoints (" + grid + ") make more than " + std::to_string(kMaxTablePoints) +
                    " grid points, the most a table may have");
  const KeyRule& values_rule = m.block().Rule("values");
  const std::vector<Number> values =
      ReadNumberList(reader, m.Required("values"), m.Child("values"), m.KeyLine("values"),
                     "numbers, one per grid point");
  if (values.size() != size)
    reader.Fail(m.KeyLine("values"), m.Child("values"),
                "has " + std::to_string(values.size()) + " values, its breakpoints need " +
                    std::to_string(size) + " (" + grid + ")");
  for (const Number& v : values) {
    reader.Check(v, values_rule);
    term.table.values.push_back(v.value);
  }
  return term;
}

// The program of one set: its inputs' slots first, then one slot per coefficient sum.
class Compiler {
 public:
  explicit Compiler(const std::string& file) {
    model_.file = file;
    for (const std::string& name : kInputNames) {
      daveml::Variable v;
      v.id = v.name = name;
      v.is_input = true;
      v.initial = 0.0;
      model_.variables.push_back(v);
    }
  }

  // The sum of `terms` into a new output slot named `name`; the alphadot terms multiply
  // nothing here (their sum is the coefficient of alphadot_hat).
  int Sum(const std::string& name, const std::vector<const Term*>& terms) {
    for (std::size_t i = 0; i < terms.size(); ++i) {
      const Term& t = *terms[i];
      const int table = static_cast<int>(model_.tables.size());
      std::array<int, kMaxTableDimensions> ids{};
      for (std::size_t k = 0; k < t.table.axes.size(); ++k)
        ids[k] = Locate(t.inputs[k], t.table.axes[k], t.table.name);
      model_.tables.push_back(t.table);
      model_.table_lookups.push_back(ids);
      Emit(daveml::Op::kTable, table, +1);
      if (t.times >= 0 && t.times != A::kAlphadotHat) {
        Emit(daveml::Op::kLoad, t.times, +1);
        Emit(daveml::Op::kMul, 0, -1);
      }
      if (i > 0) Emit(daveml::Op::kAdd, 0, -1);
    }
    const int slot = static_cast<int>(model_.variables.size());
    daveml::Variable v;
    v.id = v.name = name;
    v.is_output = true;
    model_.variables.push_back(v);
    Emit(daveml::Op::kStore, slot, -1);
    return slot;
  }

  daveml::Model& model() { return model_; }

 private:
  // The look-up of `input` on `axis` (shared with every earlier table on the same breakpoints
  // and rule), located once, before its first use.
  int Locate(int input, const TableAxis& axis, const std::string& table) {
    for (std::size_t i = 0; i < model_.lookups.size(); ++i) {
      const daveml::Lookup& l = model_.lookups[i];
      if (l.slot == input && l.axis.breakpoints == axis.breakpoints && l.axis.below == axis.below &&
          l.axis.above == axis.above)
        return static_cast<int>(i);
    }
    const int id = static_cast<int>(model_.lookups.size());
    daveml::Lookup l;
    l.slot = input;
    l.axis = axis;
    l.bp_id = table;
    model_.lookups.push_back(l);
    Emit(daveml::Op::kLocate, id, 0);
    return id;
  }

  void Emit(daveml::Op op, int index, int stack_change) {
    model_.code.push_back({op, index});
    depth_ += stack_change;
    model_.stack_depth = std::max(model_.stack_depth, depth_);
  }

  daveml::Model model_;
  int depth_ = 0;
};

}  // namespace

std::shared_ptr<const TablesAerodynamics> ReadAerodynamicTables(const FileReader& reader,
                                                                const MapReader& aerodynamics) {
  const MapReader t = aerodynamics.SubMap("tables");
  auto out = std::make_shared<TablesAerodynamics>();
  const bool body = ReadChoice(reader, t, "axes", {"body", "stability"}, "body, stability") == 0;
  out->axes = body ? A::Axes::kBody : A::Axes::kStability;
  const std::array<std::string, A::kNumCoefficients>& set = body ? kBodySet : kStabilitySet;
  const std::string set_text =
      std::string("axes: ") + (body ? "body" : "stability") + " takes " + JoinNames(set);
  for (const char* other : {"CX", "CZ", "CL", "CD"})
    if (std::find(set.begin(), set.end(), other) == set.end() && t.Has(other))
      reader.Fail(t.KeyLine(other), t.Child(other), "not in this set (" + set_text + ")");
  if (const YamlNode* cg = t.Find("cg_from_mrc"))
    out->cg_from_mrc = reader.ReadVector3(*cg, t.Child("cg_from_mrc"), t.KeyLine("cg_from_mrc"),
                                          t.block().Rule("cg_from_mrc"));

  // Every table read (and checked) before any is compiled.
  std::array<std::vector<Term>, A::kNumCoefficients> terms;
  for (int k = 0; k < A::kNumCoefficients; ++k) {
    const std::string& name = set[k];
    if (!t.Has(name)) t.FailMissing(name, " (" + set_text + ")");
    const YamlNode& list = t.Required(name);
    if (list.kind != YamlNode::Kind::kSequence || list.items.empty())
      reader.Fail(list.kind == YamlNode::Kind::kSequence ? list.line : t.KeyLine(name),
                  t.Child(name),
                  "expected a list of at least one table {breakpoints, values}, got " +
                      (list.kind == YamlNode::Kind::kSequence ? std::string("an empty list")
                                                              : Describe(list)));
    for (std::size_t i = 0; i < list.items.size(); ++i)
      terms[k].push_back(
          ReadTerm(reader, *list.items[i], t.Child(name) + "[" + std::to_string(i) + "]"));
  }

  Compiler compiler(reader.file());
  for (int k = 0; k < A::kNumCoefficients; ++k) {
    std::vector<const Term*> plain, alphadot;
    for (const Term& term : terms[k])
      (term.times == A::kAlphadotHat ? alphadot : plain).push_back(&term);
    // A sum of only alphadot tables still has a slot (of value 0 without them).
    out->outputs[k] = plain.empty() ? -1 : compiler.Sum(set[k], plain);
    out->alphadot_outputs[k] = alphadot.empty() ? -1 : compiler.Sum(set[k] + "_alphadot", alphadot);
    out->has_alphadot = out->has_alphadot || !alphadot.empty();
  }
  const daveml::Model& model = compiler.model();
  if (model.variables.size() > static_cast<std::size_t>(kMaxModelSlots) ||
      model.stack_depth > kMaxModelStack ||
      model.lookups.size() > static_cast<std::size_t>(kMaxModelLookups))
    reader.Fail(t.line(), t.path(),
                "needs " + std::to_string(model.lookups.size()) +
                    " distinct breakpoint sets; an aircraft evaluates at most " +
                    std::to_string(kMaxModelLookups));
  compiler.model().IndexVariables();
  out->model = std::make_shared<const daveml::Model>(std::move(compiler.model()));
  return out;
}

}  // namespace flightsim::detail
