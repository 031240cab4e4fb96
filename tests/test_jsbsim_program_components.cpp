// JSBSim's flight-control components compiled to the flat program (src/jsbsim_program.hpp) at
// steady state, against values worked by hand from JSBSim's models/flight_control/*.cpp (cited
// per test).
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "flightsim/daveml_program.hpp"
#include "jsbsim_program_cases.hpp"

namespace flightsim {
namespace {

using testing::F;
using testing::Inputs;
using testing::P;
using testing::V;
using testing::Value;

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

// The property FGFCSComponent::bind gives a name: fcs/ + the name in lower case with blanks as
// '-' (FGPropertyManager::mkPropertyName), a path as it stands, and no name "fcs/", which
// SimGear's find_node_aux resolves to the node "fcs" (checked in JSBSim 1.3.3: the Pterosaur's
// unnamed summer leaves /fdm/jsbsim/fcs a node with a value).
TEST(JsbsimProgram, ComponentPropertyIsJsbsimsBinding) {
  EXPECT_EQ(jsbsim::ComponentProperty("Wing Position Updater"), "fcs/wing-position-updater");
  EXPECT_EQ(jsbsim::ComponentProperty("systems/BLC/switch"), "systems/BLC/switch");
  EXPECT_EQ(jsbsim::ComponentProperty(""), "fcs");
  EXPECT_EQ(jsbsim::ComponentProperty("  "), "fcs");
}

// The value of `property` after `components` (the children of one element) are defined with
// `inputs` set; "" and the message when the compile refuses.
std::pair<double, std::string> ValueOf(const std::string& components, const Inputs& inputs,
                                       const std::string& property) {
  const std::unique_ptr<xml::Element> tree = xml::ReadTree(components, testing::kFile);
  jsbsim::ProgramCompiler compiler(testing::kFile);
  std::vector<int> slots;
  for (const auto& [p, v] : inputs) slots.push_back(compiler.Input(p));
  for (const auto& c : tree->children) compiler.DefineComponent(*c, testing::kFile);
  const int out = compiler.Require(property);
  try {
    const daveml::Model model = compiler.Compile();
    daveml::Workspace<double> w(model);
    for (std::size_t i = 0; i < slots.size(); ++i) w.slots[slots[i]] = inputs[i].second;
    daveml::Evaluate(model, w);
    return {w.slots[out], ""};
  } catch (const InputError& e) {
    return {0.0, e.what()};
  }
}

// A component with no name (the Pterosaur's Wing Motion.xml summer) runs as any other: its
// <output> and the node "fcs" hold its value (0.25 + 0.5, exact).
TEST(JsbsimProgram, UnnamedComponentWritesItsOutputAndFcs) {
  const std::string summer =
      "<a><summer><input>a</input><input>b</input><output>out/s</output></summer></a>";
  EXPECT_EQ(ValueOf(summer, {{"a", 0.25}, {"b", 0.5}}, "out/s").first, 0.75);
  EXPECT_EQ(ValueOf(summer, {{"a", 0.25}, {"b", 0.5}}, "fcs").first, 0.75);
}

// Two components of one name, each with its own <output> (the P-51D's alpha-buffet.xml "Sine
// Wave Generator" and compressability.xml "fcs/sine-wave-generator"): FGFCSComponent::SetOutput
// writes each one's Output to its name and its outputs, so each output holds its own
// component's value (2 * 3 and 5 + 2, exact) and only the name they share is refused where read.
TEST(JsbsimProgram, OutputsOfComponentsSharingANameHoldTheirOwn) {
  const std::string two =
      "<a><pure_gain name=\"Sine Wave Generator\"><input>a</input><gain>2</gain>"
      "<output>out/first</output></pure_gain>\n"
      "<summer name=\"fcs/sine-wave-generator\"><input>b</input><bias>2</bias>"
      "<output>out/second</output></summer></a>";
  const Inputs inputs = {{"a", 3}, {"b", 5}};
  EXPECT_EQ(ValueOf(two, inputs, "out/first"), std::pair(6.0, std::string()));
  EXPECT_EQ(ValueOf(two, inputs, "out/second"), std::pair(7.0, std::string()));
  const std::string shared = ValueOf(two, inputs, "fcs/sine-wave-generator").second;
  EXPECT_NE(shared.find("test.xml:1: pure_gain: property 'fcs/sine-wave-generator' is written by "
                        "two components (test.xml:2: summer too)"),
            std::string::npos)
      << shared;
}
}  // namespace
}  // namespace flightsim
