// JSBSim's <table> compiled to gridded tables: read and checked as FGTable's constructor does
// (src/math/FGTable.cpp: InferLeafDimension, ParseLookupAxis, the monotonic and missing-data
// checks), evaluated as FGTable::GetValue does — linear within the breakpoints, the end value
// beyond them (no extrapolation: each axis held, Extrapolation::kHold).
#include <cctype>
#include <cstring>
#include <optional>

#include "jsbsim_program_emit.hpp"

namespace flightsim::jsbsim::detail {

using daveml::Op;

namespace {

// The lines of a <tableData> with something on them, and the numbers on each.
std::vector<std::vector<double>> DataLines(const std::string& file, const Element& data) {
  std::vector<std::vector<double>> lines;
  std::size_t start = 0;
  int line = data.line;
  while (start <= data.text.size()) {
    std::size_t end = data.text.find('\n', start);
    if (end == std::string::npos) end = data.text.size();
    const std::string_view text(data.text.data() + start, end - start);
    // AppendNumericData: only these characters.
    for (const char c : text)
      if (std::strchr("0123456789.-+eE \t\r", c) == nullptr)
        Fail(file, data,
             "illegal character '" + std::string(1, c) + "' on line " + std::to_string(line));
    std::vector<double> numbers;
    std::size_t i = 0;
    while (i < text.size()) {
      while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
      std::size_t j = i;
      while (j < text.size() && !std::isspace(static_cast<unsigned char>(text[j]))) ++j;
      if (j > i) {
        const std::string token(text.substr(i, j - i));
        const std::optional<double> x = xml::ParseNumber(token);
        if (!x || !std::isfinite(*x))
          Fail(file, data,
               "'" + token + "' on line " + std::to_string(line) + " " + xml::NotANumber(token));
        numbers.push_back(*x);
      }
      i = j;
    }
    if (!numbers.empty()) lines.push_back(std::move(numbers));
    start = end + 1;
    ++line;
  }
  return lines;
}

// FGTable's breakpoint check: strictly increasing.
void CheckIncreasing(const std::string& file, const Element& at, const std::vector<double>& b,
                     const char* what) {
  for (std::size_t i = 1; i < b.size(); ++i)
    if (!(b[i] > b[i - 1]))
      Fail(file, at,
           std::string(what) + " breakpoints not strictly increasing (" + FormatNumber(b[i]) +
               " after " + FormatNumber(b[i - 1]) + ", breakpoint " + std::to_string(i + 1) + ")");
}

// ParseLookupAxis: row|axis1, column|axis2, table|axis3, axisN; nothing when not understood.
std::optional<std::size_t> LookupAxis(const std::string& lookup) {
  if (lookup.empty() || lookup == "row" || lookup == "axis1") return 0;
  if (lookup == "column" || lookup == "axis2") return 1;
  if (lookup == "table" || lookup == "axis3") return 2;
  if (lookup.size() > 4 && lookup.compare(0, 4, "axis") == 0 &&
      lookup.find_first_not_of("0123456789", 4) == std::string::npos) {
    const std::size_t axis = std::stoul(lookup.substr(4));
    if (axis >= 1 && axis <= static_cast<std::size_t>(xml::kMaxElementDepth)) return axis - 1;
  }
  return std::nullopt;
}

const char* AxisName(std::size_t axis) {
  return axis == 0 ? "row" : axis == 1 ? "column" : axis == 2 ? "table" : "axisN";
}

std::size_t TableDataChildren(const Element& e) {
  std::size_t n = 0;
  for (const auto& c : e.children) n += c->name == "tableData";
  return n;
}

// Whether a leaf <tableData> is 2-D: its second line has one number more than its first.
std::size_t LeafDimension(const std::vector<std::vector<double>>& lines) {
  return lines.size() > 1 && lines[1].size() == lines[0].size() + 1 ? 2 : 1;
}

// The leaf <tableData> of a table or sub-table, or nullptr when it holds sub-tables.
const Element* LeafOf(const std::string& file, const Element& e) {
  const std::size_t children = TableDataChildren(e);
  if (e.name == "tableData" && children == 0) return &e;
  if (e.name != "tableData" && children == 1) return e.Child("tableData");
  if (children < 2) Fail(file, e, "<tableData> elements are missing");
  return nullptr;
}

// The number of keys of a table or sub-table, from its <tableData> nesting (FGTable's nDims).
std::size_t Dimension(const std::string& file, const Element& e) {
  std::size_t nested = 0;
  const Element* leaf = LeafOf(file, e);
  for (const Element* at = &e; leaf == nullptr; leaf = LeafOf(file, *at)) {
    ++nested;
    at = at->Child("tableData");
  }
  return nested + LeafDimension(DataLines(file, *leaf));
}

using Keys = std::vector<std::pair<const Element*, std::string>>;  // per axis: where, property

// Emits the value of a table or sub-table of `dimension` keys.
class TableCompiler {
 public:
  TableCompiler(Emitter& emitter, const Keys& keys) : emitter_(emitter), keys_(keys) {}

  void Value(const Element& e, std::size_t dimension) {
    if (const Element* leaf = LeafOf(emitter_.file(), e))
      Leaf(e, *leaf);
    else
      Nested(e, dimension);
  }

 private:
  // Sub-tables at breakPoints of the last key, blended linearly between the two that bracket
  // it and held beyond the ends (FGTable::GetValue(const double*)): <interpolate1d> of the
  // sub-tables' values on the breakPoints.
  void Nested(const Element& e, std::size_t dimension) {
    emitter_.Property(*keys_[dimension - 1].first, keys_[dimension - 1].second);
    std::vector<double> breakpoints;
    for (const auto& c : e.children) {
      if (c->name != "tableData") continue;
      const std::string* b = c->Attribute("breakPoint");
      if (b == nullptr) emitter_.Fail(*c, "breakPoint missing");
      const std::optional<double> x = xml::ParseNumber(xml::Trim(*b));
      if (!x || !std::isfinite(*x)) emitter_.Fail(*c, "breakPoint '" + *b + "' is not a number");
      const std::size_t d = Dimension(emitter_.file(), *c);
      if (d < 2) emitter_.Fail(*c, "a sub-table needs 2 keys or more, its data make 1");
      if (d + 1 != dimension)
        emitter_.Fail(*c, "a sub-table of " + std::to_string(d) + " keys in a table of " +
                              std::to_string(dimension));
      breakpoints.push_back(*x);
      emitter_.Push(*x);
      Value(*c, d);
    }
    CheckIncreasing(emitter_.file(), e, breakpoints, "breakPoint");
    const int n = static_cast<int>(breakpoints.size());
    emitter_.Emit(Op::kInterpolate1d, -2 * n, n);
  }

  // A 1-D or 2-D <tableData>: lines of (row breakpoint, value), or a first line of column
  // breakpoints and lines of (row breakpoint, values) (InferLeafDimension).
  void Leaf(const Element& table, const Element& data) {
    const std::string& file = emitter_.file();
    const std::vector<std::vector<double>> lines = DataLines(file, data);
    if (lines.empty()) emitter_.Fail(data, "is empty");
    const bool two_d = LeafDimension(lines) == 2;
    const std::size_t want = two_d ? lines[0].size() + 1 : 2;
    std::vector<double> rows, columns, values;
    for (std::size_t i = two_d ? 1 : 0; i < lines.size(); ++i) {
      if (lines[i].size() != want)
        emitter_.Fail(data, "data line " + std::to_string(i + 1) + " has " +
                                std::to_string(lines[i].size()) + " numbers, " +
                                (two_d ? "its " + std::to_string(want - 1) +
                                             " column breakpoints need " + std::to_string(want)
                                       : std::string("a 1-D table needs 2")));
      rows.push_back(lines[i][0]);
      values.insert(values.end(), lines[i].begin() + 1, lines[i].end());
    }
    if (two_d) columns = lines[0];
    CheckIncreasing(file, data, rows, "row");
    CheckIncreasing(file, data, columns, "column");
    // A table of one row or one column is a table of the other key (FGTable::GetValue(r, c)
    // with nCols == 1 or nRows == 1), of neither a constant.
    GriddedTable grid;
    grid.name = Where(file, table);
    std::vector<int> lookups;
    auto axis = [&](std::size_t key, const std::vector<double>& breakpoints) {
      TableAxis a;
      a.name = CanonicalProperty(keys_[key].second);
      a.breakpoints = breakpoints;
      a.below = a.above = Extrapolation::kHold;  // FGTable: "do not extrapolate"
      lookups.push_back(emitter_.AddLookup(*keys_[key].first, keys_[key].second, a));
      grid.axes.push_back(std::move(a));
    };
    if (rows.size() > 1) axis(0, rows);
    if (columns.size() > 1) axis(1, columns);
    if (grid.axes.empty()) {
      emitter_.Push(values[0]);
      return;
    }
    grid.values = std::move(values);
    const std::string problem = TableProblem(grid);
    if (!problem.empty()) emitter_.Fail(data, problem);
    for (const int l : lookups) emitter_.Emit(Op::kLocate, 0, l);
    emitter_.Emit(Op::kTable, +1, emitter_.AddTable(std::move(grid), lookups));
  }

  Emitter& emitter_;
  const Keys& keys_;
};

}  // namespace

void Emitter::Table(const Element& table) {
  const std::string* type = table.Attribute("type");
  if (type != nullptr && *type == "internal")
    Fail(table, "an internal table cannot be inside a function");
  if (type != nullptr && !type->empty()) Fail(table, "table type '" + *type + "' not known");
  Keys keys;
  for (const auto& c : table.children) {
    if (c->name != "independentVar") continue;
    const std::string* lookup = c->Attribute("lookup");
    const std::optional<std::size_t> axis = LookupAxis(lookup ? *lookup : "");
    if (!axis) Fail(*c, "lookup '" + *lookup + "' is not row, column, table or axisN");
    if (*axis >= keys.size()) keys.resize(*axis + 1);
    if (keys[*axis].first != nullptr)
      Fail(*c, std::string("second independentVar for the ") + AxisName(*axis));
    keys[*axis] = {c.get(), c->text};
  }
  if (keys.empty()) Fail(table, "independentVar missing");
  for (std::size_t k = 0; k < keys.size(); ++k)
    if (keys[k].first == nullptr)
      Fail(table, std::string("independentVar missing for the ") + AxisName(k));
  for (const auto& c : table.children)
    if (c->name != "independentVar" && c->name != "tableData" && c->name != "description")
      Fail(*c, "not an element of a table");
  const std::size_t dimension = Dimension(file_, table);
  if (dimension != keys.size())
    Fail(table, std::to_string(keys.size()) +
                    " independentVar declared, its data make a table of " +
                    std::to_string(dimension) + (dimension == 1 ? " key" : " keys"));
  TableCompiler(*this, keys).Value(table, dimension);
}

}  // namespace flightsim::jsbsim::detail
