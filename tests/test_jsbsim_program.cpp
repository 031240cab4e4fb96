// JSBSim's function language and flight-control components compiled to the flat program
// (src/jsbsim_program.hpp): every operator against values worked by hand from JSBSim's own
// definitions (src/math/FGFunction.cpp, FGTable.cpp, models/flight_control/*.cpp, cited per
// test), table look-ups inside, at and beyond their breakpoints, the components at steady
// state, the derivative through ceres::Jet, and every bad-input class.
#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "../src/jsbsim_program.hpp"
#include "jsbsim_root.hpp"

namespace flightsim {
namespace {

using Inputs = std::vector<std::pair<std::string, double>>;

constexpr char kFile[] = "test.xml";

// The value of the <function> (or component, when `component`) in `xml` with `inputs` set.
double Value(const std::string& xml, const Inputs& inputs = {}, bool component = false) {
  const std::unique_ptr<xml::Element> tree = xml::ReadTree(xml, kFile);
  jsbsim::ProgramCompiler compiler(kFile);
  std::vector<int> slots;
  for (const auto& [property, value] : inputs) slots.push_back(compiler.Input(property));
  int out = 0;
  if (component) {
    compiler.DefineComponent(*tree, kFile);
    std::string name = *tree->Attribute("name");
    for (char& c : name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    out = compiler.Require(name.find('/') == std::string::npos ? "fcs/" + name : name);
  } else {
    out = compiler.Term(*tree, kFile);
  }
  const daveml::Model model = compiler.Compile();
  daveml::Workspace<double> w(model);
  for (std::size_t i = 0; i < slots.size(); ++i) w.slots[slots[i]] = inputs[i].second;
  daveml::Evaluate(model, w);
  return w.slots[out];
}

// <function> around one expression.
std::string F(const std::string& body) {
  return "<function name=\"aero/f\">" + body + "</function>";
}
std::string V(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", x);  // round trip
  return std::string("<value>") + text + "</value>";
}
std::string P(const std::string& p) { return "<property>" + p + "</property>"; }
std::string Op(const std::string& op, const std::string& args) {
  return "<" + op + ">" + args + "</" + op + ">";
}

// The message of the InputError compiling `xml` throws ("" when none).
std::string CompileError(const std::string& xml, const Inputs& inputs = {},
                         bool component = false) {
  try {
    Value(xml, inputs, component);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// Arithmetic as FGFunction::Load's lambdas: product/sum fold from 1/0, difference subtracts
// every later argument from the first, avg divides the sum by the count, one argument is that
// argument (VarArgsFn).
TEST(JsbsimProgram, ArithmeticOperators) {
  EXPECT_EQ(Value(F(Op("product", V(2) + V(3) + V(4)))), 24.0);
  EXPECT_EQ(Value(F(Op("sum", V(2) + V(3) + V(4)))), 9.0);
  EXPECT_EQ(Value(F(Op("difference", V(10) + V(3) + V(2)))), 5.0);  // 10 - 3 - 2
  EXPECT_EQ(Value(F(Op("avg", V(1) + V(2) + V(6)))), 3.0);          // 9 / 3
  EXPECT_EQ(Value(F(Op("product", V(7)))), 7.0);                    // the single argument
  EXPECT_EQ(Value(F(Op("quotient", V(7) + V(2)))), 3.5);
  // quotient by 0 is HUGE_VAL (+inf), not NaN.
  EXPECT_EQ(Value(F(Op("quotient", V(7) + V(0)))), std::numeric_limits<double>::infinity());
  EXPECT_EQ(Value(F(Op("pow", V(2) + V(10)))), 1024.0);
  EXPECT_EQ(Value(F(Op("pow", P("a") + P("b"))), {{"a", 9}, {"b", 0.5}}), 3.0);
  EXPECT_EQ(Value(F(Op("abs", V(-2.5)))), 2.5);
  EXPECT_EQ(Value(F(Op("sqrt", V(9)))), 3.0);
  EXPECT_EQ(Value(F(Op("sqrt", V(-1)))), -std::numeric_limits<double>::infinity());
  EXPECT_DOUBLE_EQ(Value(F(Op("exp", V(1)))), M_E);
  EXPECT_DOUBLE_EQ(Value(F(Op("ln", V(M_E)))), 1.0);
  EXPECT_EQ(Value(F(Op("log10", V(1000)))), 3.0);
  // log2 = log10(x) / log10(2): 3 within a few ulps (EXPECT_DOUBLE_EQ: 4 ulps).
  EXPECT_DOUBLE_EQ(Value(F(Op("log2", V(8)))), 3.0);
  EXPECT_EQ(Value(F(Op("ln", V(0)))), -std::numeric_limits<double>::infinity());
  EXPECT_EQ(Value(F(Op("min", V(4) + V(-2) + V(7)))), -2.0);
  EXPECT_EQ(Value(F(Op("max", V(4) + V(-2) + V(7)))), 7.0);
  EXPECT_EQ(Value(F(Op("min", V(4)))), 4.0);
  EXPECT_EQ(Value(F("<pi/>")), M_PI);
  // toradians x*M_PI/180., todegrees x*180./M_PI, in that order.
  EXPECT_EQ(Value(F(Op("toradians", V(180)))), 180 * M_PI / 180.);
  EXPECT_EQ(Value(F(Op("todegrees", V(M_PI)))), M_PI * 180. / M_PI);
  // The short forms <p>, <v>, <t> and <description> skipped.
  EXPECT_EQ(Value(F("<description>d</description><sum><v>1</v><p>a</p></sum>"), {{"a", 2}}), 3.0);
}

// sin, cos, ... are <math.h>'s (make_MathFn); atan2(y, x) takes the first argument as y.
TEST(JsbsimProgram, Trigonometry) {
  // 1 ulp-level differences from the hand values: EXPECT_DOUBLE_EQ (4 ulps).
  EXPECT_DOUBLE_EQ(Value(F(Op("sin", V(M_PI / 6)))), 0.5);
  EXPECT_DOUBLE_EQ(Value(F(Op("cos", V(M_PI / 3)))), 0.5);
  EXPECT_DOUBLE_EQ(Value(F(Op("tan", V(M_PI / 4)))), 1.0);
  EXPECT_DOUBLE_EQ(Value(F(Op("asin", V(0.5)))), M_PI / 6);
  EXPECT_DOUBLE_EQ(Value(F(Op("acos", V(0.5)))), M_PI / 3);
  EXPECT_DOUBLE_EQ(Value(F(Op("atan", V(1)))), M_PI / 4);
  EXPECT_DOUBLE_EQ(Value(F(Op("atan2", V(1) + V(-1)))), 3 * M_PI / 4);
}

// integer and fraction are modf's parts (toward zero), mod is C++'s int % int, floor/ceil
// <math.h>'s, sign -1 below 0 and 1 from 0, fmod <math.h>'s.
TEST(JsbsimProgram, IntegerParts) {
  EXPECT_EQ(Value(F(Op("integer", V(-2.75)))), -2.0);
  EXPECT_EQ(Value(F(Op("fraction", V(-2.75)))), -0.75);  // exact in binary
  EXPECT_EQ(Value(F(Op("mod", V(7.9) + V(3.2)))), 1.0);  // 7 % 3
  EXPECT_EQ(Value(F(Op("mod", V(-7) + V(3)))), -1.0);    // truncation: -7 % 3 = -1
  EXPECT_EQ(Value(F(Op("floor", V(-2.5)))), -3.0);
  EXPECT_EQ(Value(F(Op("ceil", V(-2.5)))), -2.0);
  EXPECT_EQ(Value(F(Op("sign", V(0)))), 1.0);
  EXPECT_EQ(Value(F(Op("sign", V(-0.1)))), -1.0);
  EXPECT_EQ(Value(F(Op("fmod", V(7.5) + V(2)))), 1.5);
  EXPECT_EQ(Value(F(Op("fmod", V(7.5) + V(0)))), std::numeric_limits<double>::infinity());
  // mod by a divisor that truncates to 0 would divide by zero in JSBSim: refused when run.
  EXPECT_THROW(Value(F(Op("mod", V(7) + V(0.4)))), NoSolutionError);
}

// Comparisons give 1 or 0; JSBSim's not-equal is <nq>.
TEST(JsbsimProgram, Comparisons) {
  const std::string a = P("a"), b = P("b");
  const Inputs equal = {{"a", 2}, {"b", 2}}, less = {{"a", 1}, {"b", 2}};
  EXPECT_EQ(Value(F(Op("lt", a + b)), less), 1.0);
  EXPECT_EQ(Value(F(Op("lt", a + b)), equal), 0.0);
  EXPECT_EQ(Value(F(Op("le", a + b)), equal), 1.0);
  EXPECT_EQ(Value(F(Op("gt", a + b)), less), 0.0);
  EXPECT_EQ(Value(F(Op("ge", a + b)), equal), 1.0);
  EXPECT_EQ(Value(F(Op("eq", a + b)), equal), 1.0);
  EXPECT_EQ(Value(F(Op("eq", a + b)), less), 0.0);
  EXPECT_EQ(Value(F(Op("nq", a + b)), less), 1.0);
}

// and/or/not/ifthen read each argument through GetBinary: |x| < 1e-9 is false, |x| - 1 < 1e-9
// true (so 0.5 is true), anything larger is an error.
TEST(JsbsimProgram, Logic) {
  EXPECT_EQ(Value(F(Op("and", V(1) + V(1) + V(1)))), 1.0);
  EXPECT_EQ(Value(F(Op("and", V(1) + V(0) + V(1)))), 0.0);
  EXPECT_EQ(Value(F(Op("or", V(0) + V(0) + V(1)))), 1.0);
  EXPECT_EQ(Value(F(Op("or", V(0) + V(0)))), 0.0);
  EXPECT_EQ(Value(F(Op("not", V(0)))), 1.0);
  EXPECT_EQ(Value(F(Op("not", V(1)))), 0.0);
  EXPECT_EQ(Value(F(Op("not", V(0.5)))), 0.0);  // 0.5 counts as true
  EXPECT_EQ(Value(F(Op("ifthen", Op("lt", P("a") + V(0)) + V(10) + V(20))), {{"a", -1}}), 10.0);
  EXPECT_EQ(Value(F(Op("ifthen", Op("lt", P("a") + V(0)) + V(10) + V(20))), {{"a", 1}}), 20.0);
  EXPECT_THROW(Value(F(Op("not", V(2)))), NoSolutionError);
  // and stops at the first false argument, as JSBSim's loop returns: the 2 is never read.
  EXPECT_EQ(Value(F(Op("and", V(0) + V(2)))), 0.0);
  EXPECT_EQ(Value(F(Op("or", V(1) + V(2)))), 1.0);
}

// switch: the index rounded by size_t(x + 0.5) picks among the later arguments; a negative
// index or one past them is JSBSim's error.
TEST(JsbsimProgram, Switch) {
  const std::string f = F(Op("switch", P("i") + V(10) + V(20) + V(30)));
  EXPECT_EQ(Value(f, {{"i", 0}}), 10.0);
  EXPECT_EQ(Value(f, {{"i", 1.4}}), 20.0);
  EXPECT_EQ(Value(f, {{"i", 1.5}}), 30.0);  // size_t(2.0) = 2
  EXPECT_THROW(Value(f, {{"i", -0.2}}), NoSolutionError);
  EXPECT_THROW(Value(f, {{"i", 2.6}}), NoSolutionError);
}

// interpolate1d(x, x1, y1, ..., xn, yn): y1 at or below x1, yn at or above xn, a straight line
// between the pairs that bracket x.
TEST(JsbsimProgram, Interpolate1d) {
  const std::string f = F(Op("interpolate1d", P("x") + V(1) + V(10) + V(2) + V(20) + V(4) + V(0)));
  EXPECT_EQ(Value(f, {{"x", 1.5}}), 15.0);
  EXPECT_EQ(Value(f, {{"x", 3}}), 10.0);  // halfway from (2, 20) to (4, 0)
  EXPECT_EQ(Value(f, {{"x", 2}}), 20.0);
  EXPECT_EQ(Value(f, {{"x", 0}}), 10.0);
  EXPECT_EQ(Value(f, {{"x", 9}}), 0.0);
}

// A leading '-' negates the property read (FGPropertyValue's Sign); "[0]" and the FDM root
// prefix name the same node as without them.
TEST(JsbsimProgram, PropertyNames) {
  EXPECT_EQ(Value(F(P("-a")), {{"a", 2}}), -2.0);
  EXPECT_EQ(Value(F(Op("sum", P("-a") + P("a") + P("-a"))), {{"a", 2}}), -2.0);
  EXPECT_EQ(Value(F(P("propulsion/engine/x")), {{"propulsion/engine[0]/x", 3}}), 3.0);
  EXPECT_EQ(Value(F(P("/fdm/jsbsim/aero/qbar-psf")), {{"aero/qbar-psf", 4}}), 4.0);
  EXPECT_EQ(jsbsim::CanonicalProperty("propulsion/engine[1]/x"), "propulsion/engine[1]/x");
  EXPECT_EQ(jsbsim::CanonicalProperty("a[0]/b[10]/c[0]"), "a/b[10]/c");
}

std::string Table1d(const std::string& key = "x") {
  return "<table><independentVar>" + key +
         "</independentVar><tableData>\n 0 0\n 1 10\n 2 40\n</tableData></table>";
}

// FGTable::GetValue(key): the end value at and beyond the ends, else the straight line in the
// cell (no extrapolation).
TEST(JsbsimProgram, Table1d) {
  const std::string f = F(Table1d());
  EXPECT_EQ(Value(f, {{"x", 0.5}}), 5.0);
  EXPECT_EQ(Value(f, {{"x", 1}}), 10.0);
  EXPECT_EQ(Value(f, {{"x", 1.5}}), 25.0);
  EXPECT_EQ(Value(f, {{"x", -1}}), 0.0);
  EXPECT_EQ(Value(f, {{"x", 3}}), 40.0);
  EXPECT_EQ(Value(F(Table1d("-x")), {{"x", -0.5}}), 5.0);  // a signed independentVar
  // One row is a constant (GetValue returns Data[3] whatever the key).
  EXPECT_EQ(Value(F("<table><independentVar>x</independentVar><tableData>1 7</tableData>"
                    "</table>"),
                  {{"x", 5}}),
            7.0);
}

// 2-D: the first data line holds the column breakpoints, each later line a row breakpoint and
// its values; each factor constrained to [0, 1] (FGTable::GetValue(rowKey, colKey)).
TEST(JsbsimProgram, Table2d) {
  // z = 100 r + c on rows r = 0, 1 and columns c = 0, 10.
  const std::string data = "<tableData>\n   0 10\n 0 0 10\n 1 100 110\n</tableData>";
  const std::string rows_first =
      F("<table><independentVar lookup=\"row\">r</independentVar>"
        "<independentVar lookup=\"column\">c</independentVar>" +
        data + "</table>");
  const std::string columns_first =
      F("<table><independentVar lookup=\"column\">c</independentVar>"
        "<independentVar>r</independentVar>" +
        data + "</table>");
  for (const std::string& f : {rows_first, columns_first}) {
    EXPECT_EQ(Value(f, {{"r", 0.5}, {"c", 5}}), 55.0);
    EXPECT_EQ(Value(f, {{"r", 1}, {"c", 10}}), 110.0);
    EXPECT_EQ(Value(f, {{"r", 2}, {"c", 20}}), 110.0);  // both held
    EXPECT_EQ(Value(f, {{"r", -1}, {"c", 5}}), 5.0);    // the row held at 0
    EXPECT_EQ(Value(f, {{"r", 0.25}, {"c", -3}}), 25.0);
  }
  // One column: a 1-D table of the row (GetValue(rowKey) when nCols == 1).
  EXPECT_EQ(Value(F("<table><independentVar lookup=\"row\">r</independentVar>"
                    "<independentVar lookup=\"column\">c</independentVar>"
                    "<tableData>\n 5\n 0 1\n 2 3\n</tableData></table>"),
                  {{"r", 1}, {"c", 100}}),
            2.0);
}

// 3-D: 2-D sub-tables at breakPoints of the table key, each on breakpoints of its own, blended
// linearly and held beyond the first and last (FGTable::GetValue(const double*)).
TEST(JsbsimProgram, Table3d) {
  // At z = 0: f0 = 2x + y on x, y in {0, 1}; at z = 10: f1 = 10 + 2x + y on x, y in {0, 2}.
  const std::string f =
      F("<table><independentVar lookup=\"row\">x</independentVar>"
        "<independentVar lookup=\"column\">y</independentVar>"
        "<independentVar lookup=\"table\">z</independentVar>"
        "<tableData breakPoint=\"0\">\n 0 1\n 0 0 1\n 1 2 3\n</tableData>"
        "<tableData breakPoint=\"10\">\n 0 2\n 0 10 12\n 2 14 16\n</tableData></table>");
  EXPECT_EQ(Value(f, {{"x", 0.5}, {"y", 0.5}, {"z", 5}}), 6.5);    // (1.5 + 11.5) / 2
  EXPECT_EQ(Value(f, {{"x", 0.5}, {"y", 0.5}, {"z", 20}}), 11.5);  // f1, z held
  EXPECT_EQ(Value(f, {{"x", 0.5}, {"y", 0.5}, {"z", -5}}), 1.5);   // f0, z held
  EXPECT_EQ(Value(f, {{"x", 1.5}, {"y", 0.5}, {"z", 0}}), 2.5);    // f0 with x held at 1
  EXPECT_EQ(Value(f, {{"x", 1.5}, {"y", 0.5}, {"z", 7.5}}), 0.25 * 2.5 + 0.75 * 13.5);
}

// A named table or operation inside a function binds its own property, which others read.
TEST(JsbsimProgram, NamedSubexpressionIsAProperty) {
  const std::unique_ptr<xml::Element> tree = xml::ReadTree(
      "<aero><function name=\"aero/a\"><product name=\"aero/inner\"><v>2</v><p>x</p></product>"
      "</function><function name=\"aero/b\"><sum><p>aero/inner</p><v>1</v></sum></function>"
      "</aero>",
      kFile);
  jsbsim::ProgramCompiler compiler(kFile);
  const int x = compiler.Input("x");
  compiler.Define("aero/a", *tree->children[0], kFile);
  const int b = compiler.Term(*tree->children[1], kFile);
  const daveml::Model model = compiler.Compile();
  daveml::Workspace<double> w(model);
  w.slots[x] = 3;
  daveml::Evaluate(model, w);
  EXPECT_EQ(w.slots[b], 7.0);  // 2 * 3 + 1
}

// What a definition reads is compiled before it whatever the order of definition; a
// definition nobody reads may read what nobody supplies; an Input shadows a definition.
TEST(JsbsimProgram, DependencyOrderAndReach) {
  const std::unique_ptr<xml::Element> tree = xml::ReadTree(
      "<a><function name=\"c\"><product><p>b</p><v>2</v></product></function>"
      "<function name=\"b\"><sum><p>x</p><v>1</v></sum></function>"
      "<function name=\"unused\"><p>nobody/supplies</p></function>"
      "<function name=\"fcs/elevator-pos-rad\"><p>fcs/elevator-cmd-norm</p></function></a>",
      kFile);
  jsbsim::ProgramCompiler compiler(kFile);
  const int x = compiler.Input("x");
  const int elevator = compiler.Input("fcs/elevator-pos-rad");
  const int c = compiler.Term(*tree->children[0], kFile);
  compiler.Define("b", *tree->children[1], kFile);
  compiler.Define("unused", *tree->children[2], kFile);
  compiler.Define("fcs/elevator-pos-rad", *tree->children[3], kFile);
  const int e = compiler.Require("fcs/elevator-pos-rad");
  EXPECT_TRUE(compiler.Unresolved().empty());
  const daveml::Model model = compiler.Compile();
  daveml::Workspace<double> w(model);
  w.slots[x] = 4;
  w.slots[elevator] = 0.1;
  daveml::Evaluate(model, w);
  EXPECT_EQ(w.slots[c], 10.0);    // (4 + 1) * 2
  EXPECT_EQ(model.Slot("c"), c);  // the variables are indexed by property
  EXPECT_EQ(w.slots[e], 0.1);     // the input, not the definition
}

// A chain of 20,000 properties, each the next plus 1, compiles without recursing along it and
// gives 20,000; so does the error naming a cycle through all of them.
TEST(JsbsimProgram, LongChainsResolveIteratively) {
  constexpr int kN = 20000;
  std::string xml = "<a>";
  for (int i = 0; i < kN; ++i)
    xml += "<function name=\"p" + std::to_string(i) + "\"><sum><p>p" + std::to_string(i + 1) +
           "</p><v>1</v></sum></function>";
  xml += "</a>";
  const std::unique_ptr<xml::Element> tree = xml::ReadTree(xml, kFile);
  jsbsim::ProgramCompiler compiler(kFile);
  compiler.Constant("p" + std::to_string(kN), 0.0);
  for (int i = 1; i < kN; ++i) compiler.Define("p" + std::to_string(i), *tree->children[i], kFile);
  const int p0 = compiler.Term(*tree->children[0], kFile);
  const daveml::Model model = compiler.Compile();
  daveml::Workspace<double> w(model);
  daveml::Evaluate(model, w);
  EXPECT_EQ(w.slots[p0], kN);

  jsbsim::ProgramCompiler cyclic(kFile);
  cyclic.Define("p" + std::to_string(kN), *tree->children[0], kFile);  // p20000 reads p1
  for (int i = 1; i < kN; ++i) cyclic.Define("p" + std::to_string(i), *tree->children[i], kFile);
  cyclic.Require("p1");
  EXPECT_THROW(cyclic.Compile(), InputError);
}

// FGSummer: the inputs' sum plus the bias, clipped; FGGain: gain * input (a property gain
// too), gain * table * input; the component's property is fcs/ + its name, and each <output>.
TEST(JsbsimProgram, SummerAndGains) {
  const std::string summer =
      "<summer name=\"sum\"><input>a</input><input>-b</input><bias>0.5</bias>"
      "<clipto><min>-1</min><max>p/max</max></clipto></summer>";
  EXPECT_EQ(Value(summer, {{"a", 0.2}, {"b", 0.1}, {"p/max", 2}}, true), 0.6);  // 0.2-0.1+0.5
  EXPECT_EQ(Value(summer, {{"a", 3}, {"b", 0}, {"p/max", 2}}, true), 2.0);      // clipped
  EXPECT_EQ(Value(summer, {{"a", -3}, {"b", 0}, {"p/max", 2}}, true), -1.0);
  // max < min: JSBSim ignores the clip.
  EXPECT_EQ(Value(summer, {{"a", 3}, {"b", 0}, {"p/max", -2}}, true), 3.5);
  EXPECT_EQ(Value("<pure_gain name=\"G\"><input>a</input><gain>k</gain></pure_gain>",
                  {{"a", 3}, {"k", -2}}, true),
            -6.0);  // the property is fcs/g (lower case)
  EXPECT_EQ(Value("<scheduled_gain name=\"fcs/s\"><input>a</input><gain>2</gain><table>"
                  "<independentVar>q</independentVar><tableData>0 1\n10 3</tableData></table>"
                  "</scheduled_gain>",
                  {{"a", 0.5}, {"q", 5}}, true),
            2.0);  // 2 * 2 * 0.5
  EXPECT_EQ(Value("<fcs_function name=\"fcs/f\"><input>a</input><function><sum><v>1</v>"
                  "<p>b</p></sum></function></fcs_function>",
                  {{"a", 3}, {"b", 1}}, true),
            6.0);  // (1 + 1) * 3
}

// FGGain's aerosurface_scale: zero-centred (the default) scales each side by its own limit;
// otherwise a straight line from [InMin, InMax] to [OutMin, OutMax].
TEST(JsbsimProgram, AerosurfaceScale) {
  const std::string centred =
      "<aerosurface_scale name=\"fcs/e\"><input>a</input><range><min>-0.35</min>"
      "<max>0.30</max></range></aerosurface_scale>";
  EXPECT_DOUBLE_EQ(Value(centred, {{"a", 0.5}}, true), 0.15);     // 0.5 / 1 * 0.30
  EXPECT_DOUBLE_EQ(Value(centred, {{"a", -0.5}}, true), -0.175);  // -0.5 / -1 * -0.35
  EXPECT_EQ(Value(centred, {{"a", 0}}, true), 0.0);
  const std::string linear =
      "<aerosurface_scale name=\"fcs/t\"><input>a</input><zero_centered>false</zero_centered>"
      "<domain><min>0</min><max>1</max></domain><range><min>-10</min><max>30</max></range>"
      "<gain>0.5</gain></aerosurface_scale>";
  EXPECT_EQ(Value(linear, {{"a", 0.25}}, true), 0.0);  // (-10 + 0.25 * 40) * 0.5
  EXPECT_EQ(Value(linear, {{"a", 1}}, true), 15.0);
}

// FGSwitch: the first test that passes gives its value (a number or a property with its sign),
// else the default; FGCondition: AND of the lines by default, OR with logic="OR", nested
// tests.
TEST(JsbsimProgram, SwitchComponent) {
  const std::string sw =
      "<switch name=\"fcs/s\"><default value=\"-1\"/>"
      "<test logic=\"AND\" value=\"-v\">a ge 1\n b == 2</test>"
      "<test logic=\"OR\" value=\"20\">a LT 0\n<test>b gt 5\nb lt 7</test></test></switch>";
  EXPECT_EQ(Value(sw, {{"a", 1}, {"b", 2}, {"v", 3}}, true), -3.0);
  EXPECT_EQ(Value(sw, {{"a", -1}, {"b", 2}, {"v", 3}}, true), 20.0);
  EXPECT_EQ(Value(sw, {{"a", 0.5}, {"b", 6}, {"v", 3}}, true), 20.0);  // nested AND
  EXPECT_EQ(Value(sw, {{"a", 0.5}, {"b", 8}, {"v", 3}}, true), -1.0);
}

// Components at rest: kinematic (FGKinemat in trim: input * last detent, constrained to the
// detents), lag (passes), lead-lag (c2/c4), second order (c3/c6), washout (0), dead band,
// actuator (dead band, bias).
TEST(JsbsimProgram, ComponentsAtSteadyState) {
  const std::string kinematic =
      "<kinematic name=\"fcs/k\"><input>a</input><traverse><setting><position>0</position>"
      "<time>0</time></setting><setting><position>10</position><time>2</time></setting>"
      "<setting><position>30</position><time>3</time></setting></traverse>"
      "<output>fcs/k-out</output></kinematic>";
  EXPECT_EQ(Value(kinematic, {{"a", 0.5}}, true), 15.0);
  EXPECT_EQ(Value(kinematic, {{"a", 2}}, true), 30.0);
  EXPECT_EQ(Value("<lag_filter name=\"fcs/l\"><input>a</input><c1>5</c1></lag_filter>",
                  {{"a", 0.3}}, true),
            0.3);
  EXPECT_EQ(Value("<lead_lag_filter name=\"fcs/l\"><input>a</input><c1>1</c1><c2>3</c2>"
                  "<c3>1</c3><c4>2</c4></lead_lag_filter>",
                  {{"a", 2}}, true),
            3.0);
  EXPECT_EQ(Value("<second_order_filter name=\"fcs/l\"><input>a</input><c1>1</c1><c2>1</c2>"
                  "<c3>6</c3><c4>1</c4><c5>1</c5><c6>4</c6></second_order_filter>",
                  {{"a", 2}}, true),
            3.0);
  EXPECT_EQ(Value("<washout_filter name=\"fcs/w\"><input>a</input><c1>1</c1></washout_filter>",
                  {{"a", 2}}, true),
            0.0);
  const std::string deadband =
      "<deadband name=\"fcs/d\"><input>a</input><width>1</width><gain>2</gain></deadband>";
  EXPECT_EQ(Value(deadband, {{"a", 0.4}}, true), 0.0);
  EXPECT_EQ(Value(deadband, {{"a", 1.5}}, true), 2.0);    // (1.5 - 0.5) * 2
  EXPECT_EQ(Value(deadband, {{"a", -1.5}}, true), -2.0);  // (-1.5 + 0.5) * 2
  EXPECT_EQ(Value("<actuator name=\"fcs/a\"><input>a</input><lag>10</lag><bias>0.25</bias>"
                  "<deadband_width>1</deadband_width><clipto><min>-1</min><max>1</max>"
                  "</clipto></actuator>",
                  {{"a", 1}}, true),
            0.75);  // 1 - 0.5 + 0.25
}

// The program runs on ceres::Jet: f = a sin(b) + table(a), with the table's slope 10 on
// [0, 1] and 30 on [1, 2], gives df/da = sin b + 30 and df/db = a cos b at a = 1.5.
TEST(JsbsimProgram, JetDerivativesAreAnalytic) {
  const std::unique_ptr<xml::Element> tree =
      xml::ReadTree(F(Op("sum", Op("product", P("a") + Op("sin", P("b"))) + Table1d("a"))), kFile);
  jsbsim::ProgramCompiler compiler(kFile);
  const int a = compiler.Input("a");
  const int b = compiler.Input("b");
  const int f = compiler.Term(*tree, kFile);
  const daveml::Model model = compiler.Compile();
  using Jet = ceres::Jet<double, 2>;
  daveml::Workspace<Jet> w(model);
  w.slots[a] = Jet(1.5, 0);
  w.slots[b] = Jet(0.3, 1);
  daveml::Evaluate(model, w);
  // Sums of a few rounded products: 1e-14 absolute.
  EXPECT_NEAR(w.slots[f].a, 1.5 * std::sin(0.3) + 25.0, 1e-14);
  EXPECT_NEAR(w.slots[f].v[0], std::sin(0.3) + 30.0, 1e-14);
  EXPECT_NEAR(w.slots[f].v[1], 1.5 * std::cos(0.3), 1e-14);
  // Beyond the table the value is held: its slope is 0.
  w.slots[a] = Jet(3.0, 0);
  daveml::Evaluate(model, w);
  EXPECT_NEAR(w.slots[f].v[0], std::sin(0.3), 1e-14);
}

// Bad input: one line naming the file, the line and the element.
TEST(JsbsimProgram, BadInputs) {
  auto expect = [](const std::string& message, const std::string& where, const std::string& what) {
    EXPECT_NE(message.find(where), std::string::npos) << message;
    EXPECT_NE(message.find(what), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  };
  // Table data that do not match the breakpoints.
  expect(CompileError(F("<table><independentVar>x</independentVar>\n<tableData>\n0 1\n1 2\n2 3 4\n"
                        "</tableData></table>"),
                      {{"x", 0}}),
         "test.xml:2: tableData", "data line 3 has 3 numbers, a 1-D table needs 2");
  expect(
      CompileError(F("<table><independentVar>x</independentVar><independentVar lookup=\"column\">"
                     "y</independentVar><tableData>\n 0 1\n 0 1 2\n 1 3\n</tableData></table>"),
                   {{"x", 0}, {"y", 0}}),
      "tableData", "data line 3 has 2 numbers");
  expect(
      CompileError(F("<table><independentVar>x</independentVar><independentVar lookup=\"column\">"
                     "y</independentVar><tableData>0 1\n1 2</tableData></table>"),
                   {{"x", 0}, {"y", 0}}),
      "table", "2 independentVar declared, its data make a table of 1 key");
  // Breakpoints not increasing.
  expect(CompileError(F("<table><independentVar>x</independentVar><tableData>\n0 1\n0 2\n"
                        "</tableData></table>"),
                      {{"x", 0}}),
         "tableData", "row breakpoints not strictly increasing (0 after 0");
  expect(
      CompileError(F("<table><independentVar>x</independentVar><independentVar lookup=\"column\">"
                     "y</independentVar><tableData>\n 2 1\n 0 1 2\n 1 3 4\n</tableData>"
                     "</table>"),
                   {{"x", 0}, {"y", 0}}),
      "tableData", "column breakpoints not strictly increasing");
  // Operators with the wrong number of arguments.
  expect(CompileError(F(Op("quotient", V(1) + V(2) + V(3)))), "test.xml:1: quotient",
         "has 3 arguments, JSBSim takes 2");
  expect(CompileError(F(Op("ifthen", V(1) + V(2)))), "ifthen", "has 2 arguments, JSBSim takes 3");
  expect(CompileError(F(Op("sin", ""))), "sin", "has 0 arguments, JSBSim takes 1");
  expect(CompileError(F(Op("and", V(1)))), "and", "JSBSim takes at least 2");
  expect(CompileError(F(Op("interpolate1d", V(1) + V(1) + V(1) + V(2) + V(2) + V(3)))),
         "interpolate1d", "an odd number");
  expect(CompileError("<function name=\"f\">" + V(1) + V(2) + "</function>"), "function",
         "holds 2 operations, JSBSim takes exactly 1");
  // A property cycle.
  {
    const std::unique_ptr<xml::Element> tree = xml::ReadTree(
        "<a>\n<function name=\"a\"><p>b</p></function>\n<function name=\"b\"><p>a</p>"
        "</function></a>",
        kFile);
    jsbsim::ProgramCompiler compiler(kFile);
    compiler.Term(*tree->children[0], kFile);
    compiler.Define("b", *tree->children[1], kFile);
    std::string message;
    try {
      compiler.Compile();
    } catch (const InputError& e) {
      message = e.what();
    }
    expect(message, "test.xml:3: p", "property cycle a -> b -> a");
  }
  // An unsupported operator, named.
  expect(CompileError(F(Op("random", ""))), "random", "a random number has no steady state");
  expect(CompileError(F(Op("foo", V(1)))), "test.xml:1: foo",
         "not an operation of JSBSim's function language");
  expect(CompileError(F(Op("ne", V(1) + V(1)))), "ne", "its not-equal is <nq>");
  // An undefined property, named, at the element that reads it.
  expect(CompileError(F(Op("sum", "\n" + P("aero/nowhere") + V(1)))), "test.xml:2: property",
         "property 'aero/nowhere' is neither defined in the model nor supplied by flightsim");
  // Components without a steady state, and malformed ones.
  expect(CompileError("<integrator name=\"i\"><input>a</input><c1>1</c1></integrator>", {{"a", 0}},
                      true),
         "integrator", "has no steady state");
  expect(CompileError("<lead_lag_filter name=\"l\"><input>a</input><c2>1</c2><c4>0</c4>"
                      "</lead_lag_filter>",
                      {{"a", 0}}, true),
         "c4", "a pole at 0");
  expect(CompileError("<pure_gain name=\"g\"><input>a</input><input>b</input></pure_gain>",
                      {{"a", 0}, {"b", 0}}, true),
         "pure_gain", "has 2 <input>, JSBSim takes exactly 1");
  expect(CompileError("<switch name=\"s\"><test value=\"1\">a =&gt; 1</test></switch>", {{"a", 0}},
                      true),
         "test", "comparison '=>'");
  // A property two components write: refused where it is read.
  {
    const std::unique_ptr<xml::Element> tree = xml::ReadTree(
        "<a><summer name=\"fcs/x\"><input>a</input></summer>\n"
        "<pure_gain name=\"fcs/x\"><input>a</input><gain>2</gain></pure_gain></a>",
        kFile);
    jsbsim::ProgramCompiler unread(kFile);
    unread.Input("a");
    unread.DefineComponent(*tree->children[0], kFile);
    unread.DefineComponent(*tree->children[1], kFile);
    EXPECT_NO_THROW(unread.Compile());
    jsbsim::ProgramCompiler read(kFile);
    read.Input("a");
    read.DefineComponent(*tree->children[0], kFile);
    read.DefineComponent(*tree->children[1], kFile);
    read.Require("fcs/x");
    std::string message;
    try {
      read.Compile();
    } catch (const InputError& e) {
      message = e.what();
    }
    expect(message, "test.xml:1: summer",
           "property 'fcs/x' is written by two components (test.xml:2: pure_gain too)");
  }
  // A property defined twice.
  {
    const std::unique_ptr<xml::Element> tree = xml::ReadTree(
        "<a><function name=\"a\"><v>1</v></function>\n<function name=\"a\"><v>2</v>"
        "</function></a>",
        kFile);
    jsbsim::ProgramCompiler compiler(kFile);
    compiler.Term(*tree->children[0], kFile);
    std::string message;
    try {
      compiler.Term(*tree->children[1], kFile);
    } catch (const InputError& e) {
      message = e.what();
    }
    expect(message, "test.xml:2: function", "property 'a' defined twice (first at test.xml:1");
  }
}

// The fleet: JSBSim's root from jsbsim_root.hpp (FLIGHTSIM_JSBSIM_ROOT or the .venv's package).
const std::string& FleetRoot() {
  static const std::string root = flightsim::testing::JsbsimRoot();
  return root;
}

std::string ReadText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

struct AeroProgram {
  daveml::Model model;
  std::map<std::string, int> inputs;  // every property the functions read and nobody defines
  std::map<std::string, int> functions;
};

// An aircraft's <aerodynamics> compiled as the JSBSim reader does it: the top-level functions
// and every axis's terms, each one read; whatever they read that none defines, an input.
AeroProgram CompileAerodynamics(const xml::Element& aero, const std::string& file) {
  jsbsim::ProgramCompiler compiler(file);
  std::vector<std::string> names;
  for (const auto& c : aero.children) {
    if (c->name == "function") {
      compiler.Define(*c->Attribute("name"), *c, file);
      names.push_back(jsbsim::CanonicalProperty(*c->Attribute("name")));
    }
    if (c->name != "axis") continue;
    for (const auto& f : c->children)
      if (f->name == "function") compiler.Term(*f, file);
  }
  for (const std::string& name : names) compiler.Require(name);
  AeroProgram p;
  for (const std::string& property : compiler.Unresolved())
    p.inputs[property] = compiler.Input(property);
  p.model = compiler.Compile();
  for (std::size_t i = 0; i < p.model.variables.size(); ++i)
    if (!p.model.variables[i].is_input) p.functions[p.model.variables[i].id] = static_cast<int>(i);
  return p;
}

// Every inline <aerodynamics> of the fleet compiles (60 files in JSBSim 1.3.3; the one JSBSim
// itself refuses is refused for the same reason).
TEST(JsbsimProgramFleet, EveryAerodynamicsCompiles) {
  if (FleetRoot().empty()) GTEST_SKIP() << "no JSBSim root: FLIGHTSIM_JSBSIM_ROOT or .venv";
  int models = 0, compiled = 0, functions = 0;
  for (const auto& dir :
       std::filesystem::directory_iterator(std::filesystem::path(FleetRoot()) / "aircraft")) {
    if (!dir.is_directory()) continue;
    for (const auto& entry : std::filesystem::directory_iterator(dir.path())) {
      if (entry.path().extension() != ".xml") continue;
      std::unique_ptr<xml::Element> tree;
      try {
        tree = xml::ReadTree(ReadText(entry.path()), entry.path().string());
      } catch (const InputError&) {
        continue;  // not XML flightsim reads (some hold DTDs or entities)
      }
      const xml::Element* aero = tree->Child("aerodynamics");
      if (tree->name != "fdm_config" || aero == nullptr || aero->Attribute("file")) continue;
      ++models;
      try {
        const AeroProgram p = CompileAerodynamics(*aero, entry.path().string());
        ++compiled;
        functions += static_cast<int>(p.functions.size());
      } catch (const InputError& e) {
        // JSBSim 1.3.3 refuses f22/yf22.xml too: "Property aero/coefficient/Cnb has already
        // been successfully bound (late)", at its line 876.
        const bool yf22 = entry.path().filename() == "yf22.xml" &&
                          std::string(e.what()).find(
                              "yf22.xml:876: function: property "
                              "'aero/coefficient/Cnb' defined twice") != std::string::npos;
        if (!yf22) ADD_FAILURE() << e.what();
      }
    }
  }
  std::printf("fleet: %d of %d inline <aerodynamics> compile, %d functions\n", compiled, models,
              functions);
  EXPECT_GT(models, 50);
  EXPECT_EQ(compiled, models - 1);
}

// JSBSim's own function values (scripts/jsbsim_program_values.py OUT_DIR, then
// FLIGHTSIM_JSBSIM_VALUES=OUT_DIR) equal the compiled program's with JSBSim's inputs set.
// Tolerance 1e-12 relative to the largest |value| of the aircraft's state: the program and
// JSBSim sum the same products in the same order; tables interpolate with a different but
// equivalent formula (a few ulps).
TEST(JsbsimProgramFleet, FunctionValuesEqualJsbsims) {
  const char* values = std::getenv("FLIGHTSIM_JSBSIM_VALUES");
  if (FleetRoot().empty() || values == nullptr)
    GTEST_SKIP() << "FLIGHTSIM_JSBSIM_ROOT or FLIGHTSIM_JSBSIM_VALUES not set";
  int aircraft = 0, compared = 0;
  double worst = 0.0;
  for (const auto& entry : std::filesystem::directory_iterator(values)) {
    const std::string name = entry.path().stem().string();
    const std::filesystem::path file =
        std::filesystem::path(FleetRoot()) / "aircraft" / name / (name + ".xml");
    const std::unique_ptr<xml::Element> tree = xml::ReadTree(ReadText(file), file.string());
    AeroProgram p = CompileAerodynamics(*tree->Child("aerodynamics"), file.string());
    ++aircraft;
    std::ifstream in(entry.path());
    std::string kind, property;
    double value = 0.0;
    daveml::Workspace<double> w(p.model);
    std::vector<std::pair<std::string, double>> outs;
    auto check = [&] {
      if (outs.empty()) return;
      daveml::Evaluate(p.model, w);
      double scale = 1.0;
      for (const auto& [prop, v] : outs) scale = std::max(scale, std::fabs(v));
      for (const auto& [prop, v] : outs) {
        const auto it = p.functions.find(prop);
        if (it == p.functions.end()) continue;
        const double error = std::fabs(w.slots[it->second] - v) / scale;
        worst = std::max(worst, error);
        ++compared;
        EXPECT_LE(error, 1e-12) << name << " " << prop << ": flightsim " << w.slots[it->second]
                                << ", JSBSim " << v;
      }
      outs.clear();
    };
    while (in >> kind) {
      if (kind == "state") {
        check();
        in >> property;
        continue;
      }
      in >> property >> value;
      if (kind == "in") {
        const auto it = p.inputs.find(property);
        if (it != p.inputs.end()) w.slots[it->second] = value;
      } else {
        outs.emplace_back(property, value);
      }
    }
    check();
  }
  std::printf("JSBSim cross-check: %d aircraft, %d function values, worst relative error %.3g\n",
              aircraft, compared, worst);
  EXPECT_GT(compared, 0);
}

// The flight-control components of an aircraft file: its <flight_control>, <autopilot> and
// <system> channels, inline or in a system file of the aircraft's Systems/ or the root's
// systems/ folder.
void Components(const xml::Element& root, const std::filesystem::path& aircraft_dir,
                std::vector<std::pair<std::shared_ptr<xml::Element>, std::string>>& trees,
                std::vector<std::pair<const xml::Element*, std::string>>& components) {
  for (const auto& block : root.children) {
    if (block->name != "flight_control" && block->name != "autopilot" && block->name != "system")
      continue;
    const xml::Element* at = block.get();
    std::string file = (aircraft_dir / (aircraft_dir.filename().string() + ".xml")).string();
    if (const std::string* name = block->Attribute("file")) {
      for (const std::filesystem::path& dir :
           {aircraft_dir / "Systems", aircraft_dir.parent_path().parent_path() / "systems"}) {
        const std::filesystem::path path = dir / (*name + ".xml");
        if (!std::filesystem::exists(path)) continue;
        try {
          trees.emplace_back(xml::ReadTree(ReadText(path), path.string()), path.string());
        } catch (const InputError& e) {  // e.g. systems/GNCUtilities.xml's entity declarations
          std::printf("  system file not read: %s\n", e.what());
          break;
        }
        at = trees.back().first.get();
        file = path.string();
        break;
      }
    }
    for (const auto& channel : at->children)
      if (channel->name == "channel")
        for (const auto& c : channel->children)
          if (c->name != "description" && c->name != "documentation")
            components.emplace_back(c.get(), file);
  }
}

// The surface positions FGFCS binds itself, which flightsim supplies.
bool IsSurfacePosition(const std::string& p) {
  for (const char* s :
       {"left-aileron", "right-aileron", "elevator", "rudder", "flap", "speedbrake", "spoiler"})
    for (const char* prefix : {"fcs/", "fcs/mag-"})
      if (p.rfind(std::string(prefix) + s + "-pos-", 0) == 0) return true;
  return false;
}

// Where the aerodynamics reads a property the FCS computes (not a surface position), the
// components that compute it compile at steady state: printed per aircraft, with what they
// read in turn.
TEST(JsbsimProgramFleet, FcsOutputsTheAerodynamicsReads) {
  if (FleetRoot().empty()) GTEST_SKIP() << "no JSBSim root: FLIGHTSIM_JSBSIM_ROOT or .venv";
  int aircraft = 0, compiled = 0;
  for (const auto& dir :
       std::filesystem::directory_iterator(std::filesystem::path(FleetRoot()) / "aircraft")) {
    const std::filesystem::path path = dir.path() / (dir.path().filename().string() + ".xml");
    if (!std::filesystem::exists(path)) continue;
    std::unique_ptr<xml::Element> tree;
    try {
      tree = xml::ReadTree(ReadText(path), path.string());
    } catch (const InputError&) {
      continue;
    }
    const xml::Element* aero = tree->Child("aerodynamics");
    if (tree->name != "fdm_config" || aero == nullptr || aero->Attribute("file")) continue;
    std::vector<std::pair<std::shared_ptr<xml::Element>, std::string>> trees;
    std::vector<std::pair<const xml::Element*, std::string>> components;
    Components(*tree, dir.path(), trees, components);
    jsbsim::ProgramCompiler compiler(path.string());
    for (const auto& c : aero->children) {
      if (c->name == "function") compiler.Define(*c->Attribute("name"), *c, path.string());
      if (c->name == "axis")
        for (const auto& f : c->children)
          if (f->name == "function") compiler.Term(*f, path.string());
    }
    std::vector<std::string> fcs_read;
    for (const std::string& p : compiler.Unresolved())
      if (!IsSurfacePosition(p)) fcs_read.push_back(p);
    std::string refused;
    for (const auto& [c, file] : components) {
      try {
        compiler.DefineComponent(*c, file);
      } catch (const InputError& e) {
        refused += std::string(" [") + e.what() + "]";
      }
    }
    std::string computed;
    for (const std::string& p : fcs_read)
      if (compiler.Defines(p)) computed += " " + p;
    if (computed.empty()) continue;
    ++aircraft;
    std::string leaves;
    for (const std::string& p : compiler.Unresolved()) {
      compiler.Input(p);
      if (!IsSurfacePosition(p) && p.rfind("aero/", 0) != 0 && p.rfind("velocities/", 0) != 0 &&
          p.rfind("metrics/", 0) != 0)
        leaves += " " + p;
    }
    try {
      compiler.Compile();
      ++compiled;
      std::printf("%s: FCS computes%s; from%s\n", dir.path().filename().c_str(), computed.c_str(),
                  leaves.c_str());
    } catch (const InputError& e) {
      // The P-51D's buffet (systems/alpha_buffet/*) reads a sine wave of simulation time that
      // two of its system files write: no steady state; the aircraft reader sets it.
      const bool p51d =
          dir.path().filename() == "p51d" && std::string(e.what()).find(
                                                 "'fcs/sine-wave-generator' is written by two "
                                                 "components") != std::string::npos;
      if (!p51d) ADD_FAILURE() << e.what();
    }
    if (!refused.empty())
      std::printf("  components refused (not needed by the aerodynamics):%s\n", refused.c_str());
  }
  std::printf("%d of %d aircraft whose aerodynamics reads FCS outputs compile them\n", compiled,
              aircraft);
  EXPECT_EQ(compiled, aircraft - 1);
}

}  // namespace
}  // namespace flightsim
