// The pieces of a JSBSim engine or propeller file that every engine reader reads
// (src/jsbsim_engine_elements.hpp).
#include "jsbsim_engine_elements.hpp"

#include <sstream>
#include <utility>

#include "flightsim/errors.hpp"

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

EngineTable ReadTable(const xml::Element& table, const std::string& file, const std::string& name,
                      const std::vector<EngineTableInput>& positional) {
  EngineTable t;
  t.table.name = file + ":" + std::to_string(table.line) + " " + name;
  const xml::Element* row = nullptr;
  const xml::Element* column = nullptr;
  const xml::Element* data = nullptr;
  for (const auto& c : table.children) {
    if (c->name == "independentVar") {
      const std::string* lookup = c->Attribute("lookup");
      const std::string l = lookup ? *lookup : "row";
      if (l == "row" && row == nullptr) {
        row = c.get();
      } else if (l == "column" && column == nullptr) {
        column = c.get();
      } else {
        Fail(file, *c,
             "lookup '" + l +
                 "': flightsim reads engine tables of one or two variables (row, "
                 "column)");
      }
    } else if (c->name == "tableData") {
      if (data != nullptr) Fail(file, *c, "a second tableData (3-D engine tables not read)");
      data = c.get();
    }
  }
  if (data == nullptr) Fail(file, table, "has no tableData");
  const std::vector<std::vector<double>> rows = DataRows(*data, file);
  bool two_d = column != nullptr;
  if (positional.empty()) {
    if (row == nullptr) Fail(file, table, "needs an independentVar");
    for (const xml::Element* v : {row, column}) {
      if (v == nullptr) continue;
      const std::string property = xml::Trim(v->text);
      if (property == "velocities/mach") {
        t.inputs.push_back(EngineTableInput::kMach);
      } else if (property == "atmosphere/density-altitude") {
        t.inputs.push_back(EngineTableInput::kDensityAltitudeFt);
      } else {
        Fail(file, *v,
             "property '" + property +
                 "': flightsim's engine tables read velocities/mach and "
                 "atmosphere/density-altitude only");
      }
    }
  } else {
    t.inputs = positional;
    two_d = rows.size() > 1 && rows[0].size() + 1 == rows[1].size() && rows[1].size() > 2;
    if ((two_d ? 2u : 1u) != positional.size())
      Fail(file, table,
           "is a " + std::string(two_d ? "2" : "1") + "-D table, JSBSim looks it up with " +
               std::to_string(positional.size()) + " argument(s) here");
  }
  for (std::size_t k = 0; k < (two_d ? 2u : 1u); ++k)
    t.table.axes.push_back(
        {k == 0 ? "row" : "column", {}, Extrapolation::kHold, Extrapolation::kHold});
  std::size_t first = 0;
  if (two_d) {
    t.table.axes[1].breakpoints = rows[0];
    first = 1;
  }
  const std::size_t width = two_d ? t.table.axes[1].breakpoints.size() + 1 : 2;
  for (std::size_t r = first; r < rows.size(); ++r) {
    if (rows[r].size() != width)
      Fail(file, *data,
           "row " + std::to_string(r + 1) + " has " + std::to_string(rows[r].size()) +
               " numbers, its breakpoints need " + std::to_string(width));
    t.table.axes[0].breakpoints.push_back(rows[r][0]);
    t.table.values.insert(t.table.values.end(), rows[r].begin() + 1, rows[r].end());
  }
  const std::string problem = TableProblem(t.table);
  if (!problem.empty()) Fail(file, *data, problem);
  return t;
}

EngineTable ReadEngineTable(const xml::Element& function, const std::string& file) {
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
  return ReadTable(*table, file, name ? *name : "table", {});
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
