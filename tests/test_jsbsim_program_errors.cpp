// The JSBSim program's bad input: every class gives one line naming the file, the line and the
// element (src/jsbsim_program.hpp).
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "jsbsim_program_cases.hpp"

namespace flightsim {
namespace {

using testing::CompileError;
using testing::ErrorOf;
using testing::F;
using testing::kFile;
using testing::Op;
using testing::P;
using testing::V;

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
    expect(ErrorOf([&] { compiler.Compile(); }), "test.xml:3: p", "property cycle a -> b -> a");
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
    expect(ErrorOf([&] { read.Compile(); }), "test.xml:1: summer",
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
    expect(ErrorOf([&] { compiler.Term(*tree->children[1], kFile); }), "test.xml:2: function",
           "property 'a' defined twice (first at test.xml:1");
  }
}
}  // namespace
}  // namespace flightsim
