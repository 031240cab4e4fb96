// DAVE-ML breakpointDefs, griddedTableDefs and functions read into tables and look-ups.
#include <array>
#include <cstring>
#include <limits>
#include <optional>
#include <tuple>
#include <utility>

#include "daveml_compiler.hpp"

namespace flightsim::daveml::compile {

// Comma- or blank-separated finite numbers (bpVals, dataTable), every one checked; at most
// `keep` are kept (more cannot be used), `count` says how many there are.
std::vector<double> Compiler::NumberList(const Element& e, std::size_t keep,
                                         std::size_t& count) const {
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
      Fail(e, "value " + std::to_string(count) + " '" + std::string(token) + "' " +
                  xml::NotANumber(token));
    if (!std::isfinite(*x))
      Fail(e, "value " + std::to_string(count) + " '" + std::string(token) + "' is not finite");
    if (values.size() < keep) values.push_back(*x);
    i = j;
  }
  return values;
}

void Compiler::ReadBreakpoints(const Element& e) {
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
GriddedTable Compiler::ReadTableAxes(const Element& e, const Function& f,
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
std::vector<double> Compiler::ReadTableValues(const Element& e, const GriddedTable& table) const {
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
void Compiler::Hold(const Element& e, std::size_t n) {
  numbers_ += n;
  if (numbers_ > kMaxModelNumbers)
    Fail(e, "the model's tables and breakpoints would hold more than " +
                std::to_string(kMaxModelNumbers) +
                " numbers (a table its functions use on different inputs counts once per use)");
}

void Compiler::ReadFunction(const Element& e) {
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
int Compiler::LookupOf(const Element& function, int slot, double min, double max,
                       const TableAxis& axis, const std::string& bp_id) {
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
}  // namespace flightsim::daveml::compile
