// JSBSim's function language compiled to the flat program (src/jsbsim_program.hpp): every
// operator against values worked by hand from JSBSim's own definitions (src/math/FGFunction.cpp,
// FGTable.cpp, cited per test), table look-ups inside, at and beyond their breakpoints, the order
// of definitions, and the derivative through ceres::Jet.
#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "jsbsim_program_cases.hpp"

namespace flightsim {
namespace {

using testing::CompileError;
using testing::F;
using testing::Inputs;
using testing::kFile;
using testing::Op;
using testing::P;
using testing::V;
using testing::Value;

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
}  // namespace
}  // namespace flightsim
