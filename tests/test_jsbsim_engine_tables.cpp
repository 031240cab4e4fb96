// JSBSim engine tables of three variables (src/jsbsim_engine_elements.cpp ReadTable: FGTable's
// 3-D lookup, its third key a property the <propulsion> declares): a made-up turbine's value by
// hand, the errors, and the Concorde's Olympus 593 against JSBSim 1.3.3's own thrust
// (scripts/jsbsim_propulsion_compare.py; files in tests/data/jsbsim_propulsion/).
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <memory>
#include <string>

#include "../src/jsbsim_propulsion_read.hpp"
#include "../src/xml_tree.hpp"
#include "flightsim/jsbsim_propulsion.hpp"
#include "jsbsim_engine_checks.hpp"

namespace flightsim::jsbsim {
namespace {

using testing::kLbf;
using testing::TurbineAir;

const std::string kRoot = std::string(FLIGHTSIM_TEST_DATA_DIR) + "/jsbsim_propulsion";
const std::string kDirect = "<thruster><location><x>0</x></location><direct/></thruster>";

double ThrustLbf(const Engine& e, double mach, double density_altitude_ft, double throttle) {
  return EngineAt(e, TurbineAir(mach, density_altitude_ft), throttle, Vector3<double>::Zero())
             .thrust /
         kLbf;
}

// A turbine of milthrust 1000 lbf whose MilThrust table is 0: its thrust is 1000 lbf x
// IdleThrust(M, h, fcs/x) at any throttle. The IdleThrust sub-tables are on different grids:
// at fcs/x = 0 columns 0 and 10000 ft, rows M 0 and 1; at fcs/x = 1 columns 0 and 20000 ft, rows
// M 0, 0.5 and 1. `declare`: the <propulsion>'s <property> element(s) for fcs/x.
std::string Turbine(const std::string& declare, const std::string& key = "fcs/x") {
  return "<propulsion>" + declare +
         "<engine><turbine_engine><milthrust>1000</milthrust>\n"
         "<function name=\"IdleThrust\"><table>"
         "<independentVar lookup=\"row\">velocities/mach</independentVar>"
         "<independentVar lookup=\"column\">atmosphere/density-altitude</independentVar>\n"
         "<independentVar lookup=\"table\">" +
         key +
         "</independentVar>"
         "<tableData breakPoint=\"0\">0 10000\n0 0.1 0.2\n1 0.3 0.4</tableData>"
         "<tableData breakPoint=\"1\">0 20000\n0 0.5 0.6\n0.5 0.7 0.8\n1 0.9 1.0</tableData>"
         "</table></function><function name=\"MilThrust\"><table>"
         "<independentVar>velocities/mach</independentVar><tableData>0 0\n1 0</tableData>"
         "</table></function></turbine_engine>" +
         kDirect + "</engine></propulsion>";
}

// Turbine(declare)'s engine.
Engine ReadTurbine(const std::string& declare) {
  return ReadPropulsion(*xml::ReadTree(Turbine(declare), "t.xml"), "/nowhere/t.xml")
      .propulsion.engines.at(0);
}

// FGTable::GetValue(r, c, t) by hand. At fcs/x = 0.25, M 0.5, 10000 ft: the first sub-table
// (0.2 + 0.4) / 2 = 0.3 (between its rows at its last column), the second 0.75 (its row 0.5,
// halfway to 20000 ft), blended 0.3 + 0.25 (0.75 - 0.3) = 0.4125. At M 1, 20000 ft the first
// holds its last column: 0.4, the second 1.0: 0.55. Beyond the breakPoints the end sub-table
// alone: fcs/x = 2 gives the second's 0.75, -1 and the undeclared value 0 the first's 0.3.
// Tolerance 1e-12 lbf: a few roundings of numbers of order 1000.
TEST(JsbsimEngineTables, ThreeDTableBlendsItsSubTablesAsFgTable) {
  const Engine quarter = ReadTurbine("<property value=\"0.25\">fcs/x</property>");
  EXPECT_NEAR(ThrustLbf(quarter, 0.5, 10000.0, 0.7), 412.5, 1e-12);
  EXPECT_NEAR(ThrustLbf(quarter, 1.0, 20000.0, 0.7), 550.0, 1e-12);
  // Off both grids, M 0.25 and 5000 ft: the first 0.1 + 0.2 M + 0.1 h / 10000 ft = 0.2, the
  // second between its rows M 0 (0.525 at a quarter of 20000 ft) and M 0.5 (0.725): 0.625;
  // blended 0.2 + 0.25 (0.625 - 0.2) = 0.30625.
  EXPECT_NEAR(ThrustLbf(quarter, 0.25, 5000.0, 0.7), 306.25, 1e-12);
  EXPECT_NEAR(ThrustLbf(ReadTurbine("<property value=\"2\">fcs/x</property>"), 0.5, 10000.0, 0.7),
              750.0, 1e-12);
  EXPECT_NEAR(ThrustLbf(ReadTurbine("<property value=\"-1\">fcs/x</property>"), 0.5, 10000.0, 0.7),
              300.0, 1e-12);
  EXPECT_NEAR(ThrustLbf(ReadTurbine("<property>fcs/x</property>"), 0.5, 10000.0, 0.7), 300.0,
              1e-12);
  // An index [0] names the same property (JSBSim's tree): declared as fcs/x[0].
  EXPECT_NEAR(
      ThrustLbf(ReadTurbine("<property value=\"0.25\">fcs/x[0]</property>"), 0.5, 10000.0, 0.7),
      412.5, 1e-12);
}

TEST(JsbsimEngineTables, ThreeDTableErrorsNameTheElement) {
  // the third key a property nobody declares
  const std::string undeclared = testing::PropulsionErrorOf(Turbine(""));
  EXPECT_NE(undeclared.find("t.xml:3: independentVar: property 'fcs/x'"), std::string::npos)
      << undeclared;
  // a breakPoint missing, and not increasing
  std::string text = Turbine("<property>fcs/x</property>");
  const std::string no_breakpoint =
      testing::PropulsionErrorOf(std::string(text).replace(text.find(" breakPoint=\"1\""), 15, ""));
  EXPECT_NE(no_breakpoint.find("tableData: a 3-D table's tableData needs a numeric breakPoint"),
            std::string::npos)
      << no_breakpoint;
  const std::string decreasing = testing::PropulsionErrorOf(
      std::string(text).replace(text.find("breakPoint=\"1\""), 14, "breakPoint=\"0\""));
  EXPECT_NE(decreasing.find("breakPoint 0 not above the one before"), std::string::npos)
      << decreasing;
  // a lookup flightsim does not read, and a table key without a column key
  const std::string axis9 = testing::PropulsionErrorOf(
      std::string(text).replace(text.find("lookup=\"column\""), 15, "lookup=\"axis9\""));
  EXPECT_NE(axis9.find("lookup 'axis9'"), std::string::npos) << axis9;
  const std::string column =
      "<independentVar lookup=\"column\">atmosphere/density-altitude</independentVar>";
  const std::string no_column =
      testing::PropulsionErrorOf(std::string(text).replace(text.find(column), column.size(), ""));
  EXPECT_NE(no_column.find("a table lookup needs a column lookup too"), std::string::npos)
      << no_column;
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// The Concorde's Olympus 593 (augmethod 0: no afterburner at flightsim's throttles), its three
// tables 3-D of fcs/ground-idle or fcs/intake-subsonic-pos, both declared by its <propulsion>
// and 0 in JSBSim (printed after load): JSBSim's thrust-lbs after 60 s at the frozen state
// (scripts/jsbsim_propulsion_compare.py, fuel frozen), its density altitude and Mach those
// printed. M 0.1 at sea level reads the IdleThrust's Mach 0 row, where fcs/ground-idle's two
// sub-tables differ (0.0488 at 0, 0.0439 at 1); M 1.35 at 40000 ft reads the MilThrust's Mach
// 1.3 row, which only its fcs/intake-subsonic-pos = 0 sub-table has (0.4514 there, 0.409 at
// 1). Tolerance 1e-8 relative: JSBSim's 6 printed decimals are 1e-10 of these; the tables'
// arithmetic rounds far below.
TEST(JsbsimEngineTables, ConcordeThrustEqualsJsbsimsOwn) {
  const std::string file = kRoot + "/aircraft/Concorde/Concorde.xml";
  const std::unique_ptr<xml::Element> root = xml::ReadTree(ReadText(file), file);
  const PropulsionRead r = ReadPropulsion(*root->Child("propulsion"), file);
  ASSERT_EQ(r.propulsion.engines.size(), 4u);
  struct Point {
    double mach, density_altitude_ft, throttle, thrust_lbf;
  };
  for (const Point& p : {Point{0.1, 0.0, 0.3, 4143.729090}, Point{0.4, 5000.0, 0.6, 9176.689267},
                         Point{1.35, 40000.0, 1.0, 15048.727477}})
    EXPECT_NEAR(ThrustLbf(r.propulsion.engines[0], p.mach, p.density_altitude_ft, p.throttle),
                p.thrust_lbf, 1e-8 * p.thrust_lbf)
        << "M " << p.mach << " throttle " << p.throttle;
}

}  // namespace
}  // namespace flightsim::jsbsim
