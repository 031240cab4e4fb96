// The pieces of a JSBSim engine or propeller file that every engine reader reads
// (src/jsbsim_engine_elements.hpp).
#include "jsbsim_engine_elements.hpp"

#include <algorithm>
#include <optional>
#include <sstream>
#include <utility>

#include "flightsim/errors.hpp"
#include "jsbsim_program.hpp"

namespace flightsim::jsbsim {
namespace {

std::vector<double> Numbers(const std::string& text, const std::string& file,
                            const xml::Element& e) {
  std::vector<double> out;
  std::istringstream in(text);
  std::string token;
  while (in >> token) {
    const std::optional<double> v = xml::ParseNumber(token);
    if (!v) Fail(file, e, "'" + token + "' " + xml::NotANumber(token));
    out.push_back(*v);
  }
  return out;
}

// The rows of numbers of a <tableData>.
std::vector<std::vector<double>> DataRows(const xml::Element& data, const std::string& file) {
  std::istringstream lines(data.text);
  std::string line;
  std::vector<std::vector<double>> rows;
  while (std::getline(lines, line)) {
    std::vector<double> numbers = Numbers(line, file, data);
    if (!numbers.empty()) rows.push_back(std::move(numbers));
  }
  if (rows.empty()) Fail(file, data, "is empty");
  return rows;
}

}  // namespace

void Fail(const std::string& file, const xml::Element& e, const std::string& what) {
  throw InputError(file + ":" + std::to_string(e.line) + ": " + e.name + ": " + what);
}

namespace {

// A leaf <tableData> as FGTable reads it: 1-D lines "x y", 2-D a first line of column
// breakpoints, then lines "row v1 v2 ...".
GriddedTable Leaf(const xml::Element& data, const std::vector<std::vector<double>>& rows,
                  const std::string& file, const std::string& name, bool two_d) {
  GriddedTable t;
  t.name = name;
  for (std::size_t k = 0; k < (two_d ? 2u : 1u); ++k)
    t.axes.push_back({k == 0 ? "row" : "column", {}, Extrapolation::kHold, Extrapolation::kHold});
  std::size_t first = 0;
  if (two_d) {
    t.axes[1].breakpoints = rows[0];
    first = 1;
  }
  const std::size_t width = two_d ? t.axes[1].breakpoints.size() + 1 : 2;
  for (std::size_t r = first; r < rows.size(); ++r) {
    if (rows[r].size() != width)
      Fail(file, data,
           "row " + std::to_string(r + 1) + " has " + std::to_string(rows[r].size()) +
               " numbers, its breakpoints need " + std::to_string(width));
    t.axes[0].breakpoints.push_back(rows[r][0]);
    t.values.insert(t.values.end(), rows[r].begin() + 1, rows[r].end());
  }
  const std::string problem = TableProblem(t);
  if (!problem.empty()) Fail(file, data, problem);
  return t;
}

// The sorted union of the axis `k`'s breakpoints of `tables`.
std::vector<double> UnionOfBreakpoints(const std::vector<GriddedTable>& tables, std::size_t k) {
  std::vector<double> b;
  for (const GriddedTable& t : tables)
    b.insert(b.end(), t.axes[k].breakpoints.begin(), t.axes[k].breakpoints.end());
  std::sort(b.begin(), b.end());
  b.erase(std::unique(b.begin(), b.end()), b.end());
  return b;
}

// A 3-D FGTable: 2-D sub-tables at the breakPoints of the third key, blended linearly between
// the two that bracket it and held beyond the first and last (FGTable::GetValue(double, double,
// double), src/math/FGTable.cpp), each sub-table held at its own ends. As one grid: rows and
// columns the union of the sub-tables' (each sub-table is bilinear within every cell of the
// union, so its values there reproduce it exactly, its held ends included), the breakPoints the
// third axis, so the trilinear InterpolateTable is FGTable's blend.
GriddedTable Nested(const std::vector<const xml::Element*>& data, const std::string& file,
                    const std::string& name, const xml::Element& table) {
  std::vector<GriddedTable> subs;
  TableAxis breakpoints{"table", {}, Extrapolation::kHold, Extrapolation::kHold};
  for (const xml::Element* d : data) {
    const std::string* b = d->Attribute("breakPoint");
    const std::optional<double> x = b ? xml::ParseNumber(xml::Trim(*b)) : std::nullopt;
    if (!x) Fail(file, *d, "a 3-D table's tableData needs a numeric breakPoint attribute");
    if (!breakpoints.breakpoints.empty() && !(*x > breakpoints.breakpoints.back()))
      Fail(file, *d, "breakPoint " + *b + " not above the one before (FGTable: increasing)");
    breakpoints.breakpoints.push_back(*x);
    subs.push_back(Leaf(*d, DataRows(*d, file), file, name, true));
  }
  if (subs.size() < 2) Fail(file, table, "a 3-D table needs 2 tableData breakPoints or more");
  GriddedTable t;
  t.name = name;
  for (std::size_t k = 0; k < 2; ++k)
    t.axes.push_back({subs[0].axes[k].name, UnionOfBreakpoints(subs, k), Extrapolation::kHold,
                      Extrapolation::kHold});
  t.axes.push_back(std::move(breakpoints));
  for (const double r : t.axes[0].breakpoints)
    for (const double c : t.axes[1].breakpoints)
      for (const GriddedTable& sub : subs) {
        const double x[2] = {r, c};
        t.values.push_back(InterpolateTable(sub, x));
      }
  const std::string bad = TableProblem(t);
  if (!bad.empty()) Fail(file, table, bad);
  return t;
}

// `t` with its axis `k` fixed at `x`: the table of the other axes, at their breakpoints the
// interpolation at x (exact: the table is linear along each axis within a cell).
GriddedTable Slice(const GriddedTable& t, std::size_t k, double x) {
  GriddedTable out;
  out.name = t.name;
  for (std::size_t a = 0; a < t.axes.size(); ++a)
    if (a != k) out.axes.push_back(t.axes[a]);
  std::vector<std::size_t> index(out.axes.size(), 0);
  const std::size_t points = GridPoints(out.axes);
  for (std::size_t p = 0; p < points; ++p) {
    double at[kMaxTableDimensions];
    for (std::size_t a = 0; a < t.axes.size(); ++a) {
      const std::size_t o = a < k ? a : a - 1;  // the axis's place in `out`
      at[a] = a == k ? x : out.axes[o].breakpoints[index[o]];
    }
    out.values.push_back(InterpolateTable(t, at));
    for (std::size_t o = out.axes.size(); o-- > 0;) {  // the last axis fastest
      if (++index[o] < out.axes[o].breakpoints.size()) break;
      index[o] = 0;
    }
  }
  return out;
}

}  // namespace

EngineTable ReadTable(const xml::Element& table, const std::string& file, const std::string& name,
                      const std::vector<EngineTableInput>& positional,
                      const DeclaredProperties& declared) {
  EngineTable t;
  const std::string where = file + ":" + std::to_string(table.line) + " " + name;
  const xml::Element* keys[3] = {nullptr, nullptr, nullptr};  // row, column, table
  std::vector<const xml::Element*> data;
  for (const auto& c : table.children) {
    if (c->name == "independentVar") {
      const std::string* lookup = c->Attribute("lookup");
      const std::string l = lookup ? *lookup : "row";
      const int k = l == "row" ? 0 : l == "column" ? 1 : l == "table" ? 2 : -1;
      if (k < 0 || keys[k] != nullptr)
        Fail(file, *c,
             "lookup '" + l +
                 "': flightsim reads engine tables of one to three variables (row, column, "
                 "table), one each");
      keys[k] = c.get();
    } else if (c->name == "tableData") {
      data.push_back(c.get());
    }
  }
  if (data.empty()) Fail(file, table, "has no tableData");
  if (positional.empty()) {
    if (keys[0] == nullptr) Fail(file, table, "needs an independentVar");
    if (keys[2] != nullptr && keys[1] == nullptr)
      Fail(file, *keys[2], "a table lookup needs a column lookup too");
    if (keys[2] == nullptr && data.size() > 1)
      Fail(file, *data[1], "a second tableData in a table of no table lookup");
    t.table = keys[2] != nullptr
                  ? Nested(data, file, where, table)
                  : Leaf(*data[0], DataRows(*data[0], file), file, where, keys[1] != nullptr);
    // Each key's property: one the engine runs in, or one the <propulsion> declares, fixed at
    // its value (its axis sliced away).
    std::vector<std::pair<std::size_t, double>> fixed;
    for (std::size_t k = 0; k < 3; ++k) {
      if (keys[k] == nullptr) continue;
      const std::string property = xml::Trim(keys[k]->text);
      const auto d = declared.find(CanonicalProperty(property));
      if (property == "velocities/mach") {
        t.inputs.push_back(EngineTableInput::kMach);
      } else if (property == "atmosphere/density-altitude") {
        t.inputs.push_back(EngineTableInput::kDensityAltitudeFt);
      } else if (d != declared.end()) {
        fixed.emplace_back(k, d->second);
      } else {
        Fail(file, *keys[k],
             "property '" + property +
                 "': flightsim's engine tables read velocities/mach, "
                 "atmosphere/density-altitude and the properties the <propulsion> declares");
      }
    }
    if (t.inputs.empty())
      Fail(file, table, "reads neither velocities/mach nor atmosphere/density-altitude");
    for (std::size_t i = fixed.size(); i-- > 0;)  // the last axis first: the others keep place
      t.table = Slice(t.table, fixed[i].first, fixed[i].second);
    return t;
  }
  if (data.size() > 1) Fail(file, *data[1], "a second tableData (3-D tables not read here)");
  t.inputs = positional;
  const std::vector<std::vector<double>> rows = DataRows(*data[0], file);
  const bool two_d = rows.size() > 1 && rows[0].size() + 1 == rows[1].size() && rows[1].size() > 2;
  if ((two_d ? 2u : 1u) != positional.size())
    Fail(file, table,
         "is a " + std::string(two_d ? "2" : "1") + "-D table, JSBSim looks it up with " +
             std::to_string(positional.size()) + " argument(s) here");
  t.table = Leaf(*data[0], rows, file, where, two_d);
  return t;
}

EngineTable ReadEngineTable(const xml::Element& function, const std::string& file,
                            const DeclaredProperties& declared) {
  const xml::Element* table = nullptr;
  for (const auto& c : function.children) {
    if (c->name == "description") continue;
    if (c->name != "table" || table != nullptr)
      Fail(file, *c,
           "flightsim reads an engine function that is one <table> of velocities/mach and "
           "atmosphere/density-altitude, not <" +
               c->name + ">");
    table = c.get();
  }
  if (table == nullptr) Fail(file, function, "holds no <table>");
  const std::string* name = function.Attribute("name");
  return ReadTable(*table, file, name ? *name : "table", {}, declared);
}

const xml::Element* NamedTable(const xml::Element& e, const char* name) {
  for (const auto& c : e.children)
    if (c->name == "table" && c->Attribute("name") && *c->Attribute("name") == name) return c.get();
  return nullptr;
}

double Plain(const xml::Element& parent, const char* child, double fallback,
             const std::string& file) {
  const xml::Element* c = parent.Child(child);
  if (c == nullptr) return fallback;
  const std::optional<double> v = xml::ParseNumber(xml::Trim(c->text));
  if (!v) Fail(file, *c, "expected one number, got '" + xml::Trim(c->text) + "'");
  return *v;
}

GriddedTable ReadGrid(const xml::Element& table, const std::string& file, const std::string& name,
                      std::size_t dimensions) {
  // the positional inputs only count the axes here
  return ReadTable(table, file, name,
                   std::vector<EngineTableInput>(dimensions, EngineTableInput::kMach))
      .table;
}

}  // namespace flightsim::jsbsim
