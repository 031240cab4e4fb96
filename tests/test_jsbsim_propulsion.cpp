// JSBSim propulsion (include/flightsim/jsbsim_propulsion.hpp, src/jsbsim_propulsion_read.cpp):
// the reader on fleet files copied verbatim from JSBSim 1.3.3 (tests/data/jsbsim_propulsion/),
// the turbine's thrust at table points by hand, the file-resolution order, the bad inputs, the
// Jet derivative, and JSBSim's own thrust (scripts/jsbsim_propulsion_compare.py) side by side.
#include <ceres/jet.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "../src/jsbsim_propulsion_read.hpp"
#include "../src/xml_tree.hpp"
#include "flightsim/errors.hpp"
#include "flightsim/jsbsim_propulsion.hpp"

namespace flightsim::jsbsim {
namespace {

namespace fs = std::filesystem;

constexpr double kLbf = 4.4482216152605;  // N, exact (NIST SP 811 B.8)
constexpr double kFt = 0.3048;
constexpr double kIn = 0.0254;

const std::string kRoot = std::string(FLIGHTSIM_TEST_DATA_DIR) + "/jsbsim_propulsion";

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

PropulsionRead ReadAircraft(const std::string& file, std::optional<double> fuel = std::nullopt) {
  const std::unique_ptr<xml::Element> root = xml::ReadTree(ReadText(file), file);
  const xml::Element* p = root->Child("propulsion");
  EXPECT_NE(p, nullptr) << file;
  return ReadPropulsion(*p, file, fuel);
}

std::string Aircraft(const std::string& name) {
  return kRoot + "/aircraft/" + name + "/" + name + ".xml";
}

EngineAirData<double> Air(double mach, double density_altitude_ft) {
  return {mach, density_altitude_ft * kFt};
}

TEST(JsbsimPropulsion, Reads737EnginesThrustersAndTanks) {
  const PropulsionRead r = ReadAircraft(Aircraft("737"));
  ASSERT_EQ(r.propulsion.engines.size(), 2u);
  ASSERT_EQ(r.sources.size(), 2u);
  // "CFM56" has no Engines/ folder beside the 737: the root's engine/CFM56.xml.
  EXPECT_EQ(fs::path(r.sources[0].engine_file), fs::path(kRoot + "/engine/CFM56.xml"));
  EXPECT_EQ(fs::path(r.sources[0].thruster_file), fs::path(kRoot + "/engine/direct.xml"));
  EXPECT_EQ(r.sources[0].feed, (std::vector<int>{0, 2}));
  const Engine& e = r.propulsion.engines[0];
  EXPECT_EQ(e.name, "CFM56");
  EXPECT_DOUBLE_EQ(e.turbine.mil_thrust, 20000.0 * kLbf);
  EXPECT_DOUBLE_EQ(e.turbine.bleed, 0.04);
  EXPECT_FALSE(e.turbine.augments_at_full_throttle);
  // <location unit="IN"> 540, -193, -40
  EXPECT_DOUBLE_EQ(e.thruster.location_S.x(), 540 * kIn);
  EXPECT_DOUBLE_EQ(e.thruster.location_S.y(), -193 * kIn);
  EXPECT_DOUBLE_EQ(e.thruster.location_S.z(), -40 * kIn);
  EXPECT_EQ(e.thruster.direction_B, Vector3<double>::UnitX());
  // Three tanks: 10000, 10000 LBS in the wings (capacity 10200), the centre tank.
  ASSERT_EQ(r.tanks.size(), 3u);
  EXPECT_DOUBLE_EQ(r.tanks[0].mass, 10000 * 0.45359237);
  EXPECT_DOUBLE_EQ(r.tanks[0].capacity, 10200 * 0.45359237);
  EXPECT_DOUBLE_EQ(r.tanks[1].location_S.y(), 80 * kIn);
}

TEST(JsbsimPropulsion, FuelFractionSetsEveryTanksContents) {
  const PropulsionRead r = ReadAircraft(Aircraft("737"), 0.5);
  for (const TankMass& t : r.tanks) EXPECT_DOUBLE_EQ(t.mass, 0.5 * t.capacity);
  EXPECT_THROW(ReadAircraft(Aircraft("737"), 1.5), InputError);
}

TEST(JsbsimPropulsion, AircraftsOwnEnginesFolderComesBeforeTheRoots) {
  // The F-4N's Engines/J79-GE-11A.xml (tsfc 0.98, IdleThrust 0.0420 at Mach 0, -10000 ft)
  // differs from the root's engine/J79-GE-11A.xml (0.0430): JSBSim reads the aircraft's own.
  const PropulsionRead r = ReadAircraft(Aircraft("F4N"));
  ASSERT_EQ(r.sources.size(), 2u);
  EXPECT_EQ(fs::path(r.sources[0].engine_file),
            fs::path(kRoot + "/aircraft/F4N/Engines/J79-GE-11A.xml"));
  EXPECT_DOUBLE_EQ(r.propulsion.engines[0].turbine.idle_thrust.table.values[0], 0.0420);
  EXPECT_TRUE(r.propulsion.engines[0].turbine.augments_at_full_throttle);
}

TEST(JsbsimPropulsion, SearchFoldersInJsbsimsOrder) {
  const std::vector<std::string> f = EngineSearchFolders("/r/aircraft/x/x.xml", "");
  ASSERT_EQ(f.size(), 5u);
  EXPECT_EQ(f[0], "/r/aircraft/x/Engines");
  EXPECT_EQ(f[1], "/r/aircraft/x/engines");
  EXPECT_EQ(f[2], "/r/aircraft/x/Engine");
  EXPECT_EQ(f[3], "/r/aircraft/x/engine");
  EXPECT_EQ(f[4], "/r/engine");
  EXPECT_EQ(EngineSearchFolders("/r/aircraft/x/x.xml", "/e")[4], "/e");

  const fs::path dir = fs::temp_directory_path() / ("jsbsim_prop_" + std::to_string(::getpid()));
  fs::create_directories(dir / "a" / "engine");
  fs::create_directories(dir / "b");
  std::ofstream(dir / "a" / "engine" / "e.xml") << "<direct/>";
  std::ofstream(dir / "b" / "e.xml") << "<direct/>";
  std::ofstream(dir / "b" / "f.xml") << "<direct/>";
  const std::vector<std::string> folders = {(dir / "a" / "engine").string(), (dir / "b").string()};
  EXPECT_EQ(fs::path(*FindEngineFile("e", folders)), dir / "a" / "engine" / "e.xml");
  EXPECT_EQ(fs::path(*FindEngineFile("e.xml", folders)), dir / "a" / "engine" / "e.xml");
  EXPECT_EQ(fs::path(*FindEngineFile("f", folders)), dir / "b" / "f.xml");
  EXPECT_FALSE(FindEngineFile("g", folders).has_value());
  fs::remove_all(dir);
}

// CFM56 (engine/CFM56.xml) at a table point, Mach 0.4 and 10000 ft: IdleThrust 0.0020,
// MilThrust 0.6920, milthrust 20000 lbf, bleed 0.04. At throttle 0.5 (FGTurbine::Run settled:
// N2norm = 0.5):
//   idle = 20000 x 0.0020 = 40, mil = (20000 - 40) x 0.692 = 13812.32,
//   thrust = (40 + 13812.32 x 0.25) x 0.96 = 3353.3568 lbf
// (JSBSim 1.3.3 prints 3353.356800 for engine[0]/thrust-lbs after run_ic there).
TEST(JsbsimPropulsion, TurbineThrustAtATablePointByHand) {
  const PropulsionRead r = ReadAircraft(Aircraft("737"));
  const Engine& e = r.propulsion.engines[0];
  EXPECT_NEAR(EngineThrust(e, Air(0.4, 10000.0), 0.5), 3353.3568 * kLbf, 1e-9);
  // Throttle 0: the idle thrust alone, 40 x 0.96 lbf.
  EXPECT_NEAR(EngineThrust(e, Air(0.4, 10000.0), 0.0), 38.4 * kLbf, 1e-9);
}

// J79 of the F-4N at Mach 0.9, 20000 ft, full throttle (augmented, augmethod 1): MaxThrust 15800
// lbf x AugThrust, halfway between Mach 0.8 (0.6647) and 1.0 (0.7017): 0.6832 -> 10794.56 lbf.
// At throttle 0.99 exactly it does not augment (FGTurbine: throttle > 0.99).
TEST(JsbsimPropulsion, AugmentedTurbineAtFullThrottle) {
  const PropulsionRead r = ReadAircraft(Aircraft("F4N"));
  const Engine& e = r.propulsion.engines[0];
  EXPECT_NEAR(EngineThrust(e, Air(0.9, 20000.0), 1.0), 10794.56 * kLbf, 1e-8);
  EXPECT_LT(EngineThrust(e, Air(0.9, 20000.0), 0.99), 10000.0 * kLbf);
}

TEST(JsbsimPropulsion, LoadsAboutTheCgInBodyAxes) {
  // The 737's engines at (540, +-193, -40) in, CG at (600, 0, -35) in: r_B = (60, +-193, 5) in
  // (x forward, z down); with F = (T, 0, 0) each, M = r x F = (0, r_z T, -r_y T): the yaws
  // cancel, the pitch moments add to 2 x 5 in x T.
  const PropulsionRead r = ReadAircraft(Aircraft("737"));
  const double t = EngineThrust(r.propulsion.engines[0], Air(0.4, 10000.0), 0.5);
  const Vector3<double> cg(600 * kIn, 0.0, -35 * kIn);
  const PropulsionLoads<double> l =
      ComputePropulsionLoads(r.propulsion, Air(0.4, 10000.0), 0.5, cg);
  EXPECT_NEAR(l.force_B.x(), 2 * t, 1e-9 * t);
  EXPECT_EQ(l.force_B.y(), 0.0);
  EXPECT_EQ(l.force_B.z(), 0.0);
  EXPECT_NEAR(l.moment_B.x(), 0.0, 1e-12 * t);
  EXPECT_NEAR(l.moment_B.y(), 2 * 5 * kIn * t, 1e-9 * t);
  EXPECT_NEAR(l.moment_B.z(), 0.0, 1e-9 * t);
}

TEST(JsbsimPropulsion, ThrustLinePitchedUpTiltsTheForceUp) {
  // FGForce's transform: x_thruster = (cos p cos y, cos p sin y, -sin p) in body axes.
  const std::string xml =
      "<thruster><location unit=\"IN\"><x>0</x></location>"
      "<orient unit=\"DEG\"><pitch>30</pitch><yaw>0</yaw></orient><direct/></thruster>";
  const std::string engine =
      "<propulsion><engine><turbine_engine name=\"t\"><milthrust>1000</milthrust>"
      "<function name=\"IdleThrust\"><table><independentVar>velocities/mach</independentVar>"
      "<tableData>0 0\n 1 0</tableData></table></function>"
      "<function name=\"MilThrust\"><table><independentVar>velocities/mach</independentVar>"
      "<tableData>0 1\n 1 1</tableData></table></function></turbine_engine>" +
      xml + "</engine></propulsion>";
  const PropulsionRead r = ReadPropulsion(*xml::ReadTree(engine, "t.xml"), "/nowhere/t.xml");
  ASSERT_EQ(r.propulsion.engines.size(), 1u);
  const Vector3<double> d = r.propulsion.engines[0].thruster.direction_B;
  EXPECT_NEAR(d.x(), std::sqrt(3.0) / 2, 1e-15);
  EXPECT_NEAR(d.z(), -0.5, 1e-15);
  EXPECT_NEAR(EngineThrust(r.propulsion.engines[0], Air(0.5, 0.0), 1.0), 1000 * kLbf, 1e-9);
}

TEST(JsbsimPropulsion, JetDerivativeOfThrustWithThrottle) {
  // d thrust / d throttle = 2 mil throttle (1 - bleed): at the CFM56 point above,
  // 2 x 13812.32 x 0.5 x 0.96 = 13259.8272 lbf.
  using J = ceres::Jet<double, 1>;
  const PropulsionRead r = ReadAircraft(Aircraft("737"));
  const EngineAirData<J> air{J(0.4), J(10000.0 * kFt)};
  const J t = EngineThrust(r.propulsion.engines[0], air, J(0.5, 0));
  EXPECT_NEAR(t.v[0], 13259.8272 * kLbf, 1e-8);
}

// JSBSim 1.3.3 itself (scripts/jsbsim_propulsion_compare.py): engine[0]/thrust-lbs after 60 s
// held at the condition with the engines running (FGTurbine::Run, spools settled: N2 printed
// 80.000000 etc.), at JSBSim's own Mach and density altitude at that instant (printed to 1e-9
// and 1e-6 ft). Tolerance 1e-8 relative: the printed thrust has 6 decimals (2e-10 of 3000 lbf)
// and the printed air data move the thrust by under 1e-9 of itself (0.5 lbf/ft x 1e-6 ft).
struct JsbsimPoint {
  const char* aircraft;
  double mach, density_altitude_ft, throttle, thrust_lbf;
};

TEST(JsbsimPropulsion, ThrustEqualsJsbsimsOwn) {
  const JsbsimPoint points[] = {
      {"737", 0.200002968, 4.316462, 0.3, 2494.706912},
      {"737", 0.400023715, 10016.074722, 0.5, 3352.580411},
      {"737", 0.780175391, 30052.068231, 0.85, 5971.159186},
      {"737", 0.800189098, 35052.395828, 1.0, 7035.112366},
      {"F4N", 0.900269876, 20075.352867, 0.9, 4984.890026},
      {"F4N", 0.900269927, 20075.367324, 1.0, 10778.920527},
      {"F4N", 0.500046364, 5026.055049, 0.6, 2966.143133},
  };
  for (const JsbsimPoint& p : points) {
    const PropulsionRead r = ReadAircraft(Aircraft(p.aircraft));
    const double t =
        EngineThrust(r.propulsion.engines[0], Air(p.mach, p.density_altitude_ft), p.throttle);
    EXPECT_NEAR(t / kLbf, p.thrust_lbf, 1e-8 * p.thrust_lbf)
        << p.aircraft << " M " << p.mach << " throttle " << p.throttle;
  }
}

// Bad inputs: one line naming the file, the element and its line.
std::string ErrorOf(const std::string& propulsion, const std::string& file = "/nowhere/t.xml") {
  try {
    ReadPropulsion(*xml::ReadTree(propulsion, file), file);
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    return what;
  }
  ADD_FAILURE() << "no error for " << propulsion;
  return "";
}

const std::string kDirect = "<thruster><location><x>0</x></location><direct/></thruster>";

TEST(JsbsimPropulsion, MissingEngineFileNamesFileElementAndLine) {
  const std::string e =
      ErrorOf("<propulsion>\n<engine file=\"nope\">" + kDirect + "</engine></propulsion>");
  EXPECT_EQ(e.rfind("/nowhere/t.xml:2: engine: engine file 'nope' not found (looked in ", 0), 0u)
      << e;
}

TEST(JsbsimPropulsion, MissingThrusterFileNamesFileElementAndLine) {
  // The 737's folders (its CFM56 is found), a thruster file that is nowhere.
  const std::string m = ErrorOf(
      "<propulsion><engine file=\"CFM56\">\n<thruster file=\"gone\"><location><x>0</x>"
      "</location></thruster></engine></propulsion>",
      Aircraft("737"));
  EXPECT_NE(m.find("737.xml:2: thruster: thruster file 'gone' not found"), std::string::npos) << m;
}

TEST(JsbsimPropulsion, UnsupportedEngineKindIsAnError) {
  const std::string e = ErrorOf("<propulsion><engine>\n<piston_engine name=\"p\"/>" + kDirect +
                                "</engine></propulsion>");
  EXPECT_NE(e.find("t.xml:2: piston_engine: this engine kind is not supported"), std::string::npos)
      << e;
}

TEST(JsbsimPropulsion, BadTablesAndValuesAreErrors) {
  const auto turbine = [](const std::string& idle_data) {
    return "<propulsion><engine><turbine_engine>\n<function name=\"IdleThrust\"><table>"
           "<independentVar lookup=\"row\">velocities/mach</independentVar>"
           "<independentVar lookup=\"column\">atmosphere/density-altitude</independentVar>"
           "<tableData>" +
           idle_data +
           "</tableData></table></function><function name=\"MilThrust\"><table>"
           "<independentVar>velocities/mach</independentVar><tableData>0 1\n1 1</tableData>"
           "</table></function></turbine_engine>" +
           kDirect + "</engine></propulsion>";
  };
  EXPECT_NO_THROW(ReadPropulsion(*xml::ReadTree(turbine("0 1000\n0 0.1 0.2\n1 0.1 0.2"), "t.xml"),
                                 "/nowhere/t.xml"));
  // data that do not match the breakpoints
  EXPECT_NE(ErrorOf(turbine("0 1000\n0 0.1 0.2\n1 0.1")).find("tableData: row 3 has 2 numbers"),
            std::string::npos);
  // breakpoints not increasing
  EXPECT_NE(ErrorOf(turbine("0 1000\n1 0.1 0.2\n0 0.1 0.2")).find("not strictly increasing"),
            std::string::npos);
  // a table of a property flightsim does not supply
  const std::string other = ErrorOf(
      "<propulsion><engine><turbine_engine><function name=\"IdleThrust\"><table>\n"
      "<independentVar>fcs/ground-idle</independentVar><tableData>0 0\n1 1</tableData></table>"
      "</function></turbine_engine>" +
      kDirect + "</engine></propulsion>");
  EXPECT_NE(other.find(":2: independentVar: property 'fcs/ground-idle'"), std::string::npos)
      << other;
  // a unit JSBSim does not know
  const std::string unit = ErrorOf(
      "<propulsion><tank type=\"FUEL\">\n<location unit=\"YD\"><x>1</x></location></tank>"
      "</propulsion>");
  EXPECT_EQ(unit,
            "/nowhere/t.xml:2: location: unit 'YD' is not a length unit JSBSim knows (known: IN, "
            "FT, M)");
  // contents above capacity (JSBSim refuses it too)
  const std::string tank = ErrorOf(
      "<propulsion>\n<tank type=\"FUEL\"><location><x>0</x></location>"
      "<capacity>10</capacity><contents>20</contents></tank></propulsion>");
  EXPECT_NE(tank.find("t.xml:2: tank: contents 20 LBS outside [0, capacity 10 LBS]"),
            std::string::npos)
      << tank;
}

}  // namespace
}  // namespace flightsim::jsbsim
