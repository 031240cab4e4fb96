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
#include "jsbsim_engine_checks.hpp"

namespace flightsim::jsbsim {
namespace {

using testing::kFt;
using testing::kLbf;
using testing::kPsf;
using testing::kSlugFt3;
using testing::TurbineAir;

namespace fs = std::filesystem;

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

const Vector3<double> kCg = Vector3<double>::Zero();

double Thrust(const Engine& e, const EngineConditions<double>& c, double throttle) {
  return EngineAt(e, c, throttle, kCg).thrust;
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
  EXPECT_EQ(e.thruster.transform_B, Matrix3<double>::Identity());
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
  // The F-4N's Engines/J79-GE-11A.xml (tables to 50000 ft: 7 altitude breakpoints) differs
  // from the root's engine/J79-GE-11A.xml (to 60000 ft: 8): JSBSim reads the aircraft's own.
  const PropulsionRead r = ReadAircraft(Aircraft("F4N"));
  ASSERT_EQ(r.sources.size(), 2u);
  EXPECT_EQ(fs::path(r.sources[0].engine_file),
            fs::path(kRoot + "/aircraft/F4N/Engines/J79-GE-11A.xml"));
  EXPECT_EQ(r.propulsion.engines[0].turbine.idle_thrust.table.axes[1].breakpoints.size(), 7u);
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
  EXPECT_NEAR(Thrust(e, TurbineAir(0.4, 10000.0), 0.5), 3353.3568 * kLbf, 1e-9);
  // Throttle 0: the idle thrust alone, 40 x 0.96 lbf.
  EXPECT_NEAR(Thrust(e, TurbineAir(0.4, 10000.0), 0.0), 38.4 * kLbf, 1e-9);
}

// J79 of the F-4N at Mach 0.9, 20000 ft, full throttle (augmented, augmethod 1): MaxThrust 15800
// lbf x AugThrust, halfway between Mach 0.8 (0.6647) and 1.0 (0.7017): 0.6832 -> 10794.56 lbf.
// At throttle 0.99 exactly it does not augment (FGTurbine: throttle > 0.99).
TEST(JsbsimPropulsion, AugmentedTurbineAtFullThrottle) {
  const PropulsionRead r = ReadAircraft(Aircraft("F4N"));
  const Engine& e = r.propulsion.engines[0];
  EXPECT_NEAR(Thrust(e, TurbineAir(0.9, 20000.0), 1.0), 10794.56 * kLbf, 1e-8);
  EXPECT_LT(Thrust(e, TurbineAir(0.9, 20000.0), 0.99), 10000.0 * kLbf);
}

TEST(JsbsimPropulsion, LoadsAboutTheCgInBodyAxes) {
  // The 737's engines at (540, +-193, -40) in, CG at (600, 0, -35) in: r_B = (60, +-193, 5) in
  // (x forward, z down); with F = (T, 0, 0) each, M = r x F = (0, r_z T, -r_y T): the yaws
  // cancel, the pitch moments add to 2 x 5 in x T.
  const PropulsionRead r = ReadAircraft(Aircraft("737"));
  const double t = Thrust(r.propulsion.engines[0], TurbineAir(0.4, 10000.0), 0.5);
  const Vector3<double> cg(600 * kIn, 0.0, -35 * kIn);
  const PropulsionLoads<double> l =
      ComputePropulsionLoads(r.propulsion, TurbineAir(0.4, 10000.0), 0.5, cg);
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
  const Vector3<double> d = r.propulsion.engines[0].thruster.transform_B.col(0);
  EXPECT_NEAR(d.x(), std::sqrt(3.0) / 2, 1e-15);
  EXPECT_NEAR(d.z(), -0.5, 1e-15);
  EXPECT_NEAR(Thrust(r.propulsion.engines[0], TurbineAir(0.5, 0.0), 1.0), 1000 * kLbf, 1e-9);
}

TEST(JsbsimPropulsion, JetDerivativeOfThrustWithThrottle) {
  // d thrust / d throttle = 2 mil throttle (1 - bleed): at the CFM56 point above,
  // 2 x 13812.32 x 0.5 x 0.96 = 13259.8272 lbf.
  using J = ceres::Jet<double, 1>;
  const PropulsionRead r = ReadAircraft(Aircraft("737"));
  const EngineConditions<J> air{J(0.4),
                                J(10000.0 * kFt),
                                J(69681.7),
                                J(268.338),
                                J(0.904637),
                                J(328.384),
                                Vector3<J>(J(131.4), J(0), J(0)),
                                Vector3<J>::Zero()};
  const J t = EngineAt(r.propulsion.engines[0], air, J(0.5, 0), Vector3<double>::Zero()).thrust;
  EXPECT_NEAR(t.v[0], 13259.8272 * kLbf, 1e-8);
}

// JSBSim 1.3.3 itself (scripts/jsbsim_propulsion_compare.py): engine[0]/thrust-lbs after 60 s
// at the condition with the state frozen and the engines running (FGTurbine::Run, spools
// settled: N2 printed 80.000000 etc.), at JSBSim's own Mach and density altitude (printed to
// 1e-9 and 1e-6 ft). Tolerance 1e-8 relative: the printed thrust has 6 decimals (2e-10 of 2500
// lbf) and the printed air data move it by under 1e-9 of itself (0.5 lbf/ft x 1e-6 ft); the
// differences seen are 1e-7 to 5e-7 lbf.
struct JsbsimPoint {
  const char* aircraft;
  double mach, density_altitude_ft, throttle, thrust_lbf;
};

TEST(JsbsimPropulsion, ThrustEqualsJsbsimsOwn) {
  const JsbsimPoint points[] = {
      {"737", 0.199999999, -0.001191, 0.3, 2495.013051},
      {"737", 0.400000000, 10000.000000, 0.5, 3353.356800},
      {"737", 0.780000000, 30000.000000, 0.85, 5978.630963},
      {"737", 0.800000000, 35000.000000, 1, 7046.273280},
      {"F4N", 0.900000000, 20000.000000, 0.9, 4993.650000},
      {"F4N", 0.900000000, 20000.000000, 1, 10794.560000},
      {"F4N", 0.500000000, 5000.000000, 0.6, 2968.297862},
  };
  for (const JsbsimPoint& p : points) {
    const PropulsionRead r = ReadAircraft(Aircraft(p.aircraft));
    const double t =
        Thrust(r.propulsion.engines[0], TurbineAir(p.mach, p.density_altitude_ft), p.throttle);
    EXPECT_NEAR(t / kLbf, p.thrust_lbf, 1e-8 * p.thrust_lbf)
        << p.aircraft << " M " << p.mach << " throttle " << p.throttle;
  }
}

// Piston engines with propellers against JSBSim 1.3.3 (the same script: mixture 1, advance 1,
// 60 s at the frozen condition; JSBSim's rpm, manifold pressure and thrust are constant to every
// printed digit from 30 s on). The conditions are JSBSim's own (printed: P psf, T R, rho
// slug/ft^3, a ft/s, u ft/s, Mach, CG in) turned to SI by the exact factors. Tolerances: 1e-8
// relative on thrust, rpm, J, C_T, induced velocity and the roll moment (the propeller's
// torque), against the 6 to 9 printed digits (differences seen: under 2e-9 relative); pitch
// and yaw moments carry the arm from the CG, printed to 1e-6 in: 2 x 5e-7 in x thrust (a few
// 1e-5 lbf ft).
struct PistonPoint {
  const char* aircraft;
  double mach, p_psf, t_r, rho_slugft3, a_fps, u_fps, throttle;
  Vector3<double> cg_in;
  double thrust_lbf, rpm, advance_ratio, thrust_coefficient, induced_fps, l_lbfft, m_lbfft, n_lbfft;
};

TEST(JsbsimPropulsion, PistonPropellerEqualsJsbsimsOwn) {
  const PistonPoint points[] = {
      {"c172p", 0.150000000, 1760.881378369, 500.843473790, 0.002048187977, 1097.094813635,
       164.564222045, 0.8, Vector3<double>(42.109982, -1.341105, 37.728378), 301.901881,
       2436.008531, 0.648526683, 0.058603132, 13.491497773, -248.776209, 279.973194, -33.740182},
      {"c172p", 0.120000000, 1967.701380373, 511.538363899, 0.002240901209, 1108.746488764,
       133.049578652, 1, Vector3<double>(42.106345, -1.341456, 37.722705), 500.811652, 2798.849909,
       0.456357431, 0.067309277, 23.296225977, -414.871736, 464.198347, -55.984746},
      {"pa28", 0.150000000, 1827.756795052, 504.408095353, 0.002110950696, 1100.992033318,
       165.148804998, 0.9, Vector3<double>(87.834773, -0.873369, 0.000000), 367.437433, 2700.000000,
       0.524281921, 0.035800420, 12.714601282, -284.477456, 0.000000, -26.742363},
  };
  const double psf = kLbf / (kFt * kFt), slugft3 = kLbf / kFt / (kFt * kFt * kFt);
  const double lbfft = kLbf * kFt;
  for (const PistonPoint& p : points) {
    const PropulsionRead r = ReadAircraft(Aircraft(p.aircraft));
    ASSERT_EQ(r.propulsion.engines[0].kind, EngineKind::kPiston);
    const EngineConditions<double> c{p.mach,
                                     0.0,  // not read by a piston engine
                                     p.p_psf * psf,
                                     p.t_r / 1.8,
                                     p.rho_slugft3 * slugft3,
                                     p.a_fps * kFt,
                                     Vector3<double>(p.u_fps * kFt, 0, 0),
                                     Vector3<double>::Zero()};
    const EngineOutput<double> o =
        EngineAt(r.propulsion.engines[0], c, p.throttle, Vector3<double>(p.cg_in * kIn));
    EXPECT_NEAR(o.thrust / kLbf, p.thrust_lbf, 1e-8 * p.thrust_lbf) << p.aircraft;
    EXPECT_NEAR(o.rpm, p.rpm, 1e-8 * p.rpm) << p.aircraft;
    EXPECT_NEAR(o.advance_ratio, p.advance_ratio, 1e-8 * p.advance_ratio) << p.aircraft;
    EXPECT_NEAR(o.thrust_coefficient, p.thrust_coefficient, 1e-8 * p.thrust_coefficient)
        << p.aircraft;
    EXPECT_NEAR(o.induced_velocity / kFt, p.induced_fps, 1e-8 * p.induced_fps) << p.aircraft;
    EXPECT_NEAR(o.moment_B.x() / lbfft, p.l_lbfft, 1e-8 * std::fabs(p.l_lbfft)) << p.aircraft;
    ASSERT_EQ(r.propulsion.engines.size(), 1u);  // JSBSim's moments are the sum over engines
    const double arm_digits = 2 * 5e-7 / 12 * p.thrust_lbf;  // lbf ft
    EXPECT_NEAR(o.moment_B.y() / lbfft, p.m_lbfft, arm_digits) << p.aircraft;
    EXPECT_NEAR(o.moment_B.z() / lbfft, p.n_lbfft, arm_digits) << p.aircraft;
  }
}

// The Jet's derivatives of the thrust are the implicit ones of the power balance
// (ExpectJetDerivativesMatch), on the fixed-pitch c172p and the governed pa28 at 1524 m.
TEST(JsbsimPropulsion, PistonJetDerivativesMatchCentralDifferences) {
  for (const char* name : {"c172p", "pa28"})
    testing::ExpectJetDerivativesMatch(ReadAircraft(Aircraft(name)).propulsion.engines[0],
                                       {0.15, 1524.0, 84307.0, 278.24, 1.0555, 334.4}, 0.7, 50.0,
                                       name);
}

// At 14764 ft (4500 m; JSBSim's air there: 1206.181096606 psf, 466.056459751 R, 0.001507702715
// slug/ft^3, 1058.308826835 ft/s; u 158.746324025 ft/s) full rich gives fuel/air
// 1.3 x 101325 / (1206.18 x 47.88) / 14.7 = 0.155, beyond the MIXTURE table's 0.125 where its
// efficiency is 0: the engine stops, in JSBSim (rpm 0) as here. Leaned to 0.6 it runs; JSBSim
// (the comparison script's method, mixture 0.6): 302.605954 lbf at 2739.593490 rpm, tolerance
// 1e-8 relative as above.
TEST(JsbsimPropulsion, FullRichPistonEngineStopsHighUpAndRunsLeaned) {
  const PropulsionRead r = ReadAircraft(Aircraft("c172p"));
  Engine e = r.propulsion.engines[0];
  const double psf = kLbf / (kFt * kFt), slugft3 = kLbf / kFt / (kFt * kFt * kFt);
  const EngineConditions<double> c{158.746324025 / 1058.308826835,
                                   4500.0,
                                   1206.181096606 * psf,
                                   466.056459751 / 1.8,
                                   0.001507702715 * slugft3,
                                   1058.308826835 * kFt,
                                   Vector3<double>(158.746324025 * kFt, 0, 0),
                                   Vector3<double>::Zero()};
  try {
    EngineAt(e, c, 1.0, kCg);
    ADD_FAILURE() << "no error";
  } catch (const NoSolutionError& err) {
    EXPECT_NE(std::string(err.what()).find("the engine stops (fuel/air ratio 0.155"),
              std::string::npos)
        << err.what();
  }
  e.piston.mixture = 0.6;
  const EngineOutput<double> o = EngineAt(e, c, 1.0, kCg);
  EXPECT_NEAR(o.thrust / kLbf, 302.605954, 1e-8 * 302.605954);
  EXPECT_NEAR(o.rpm, 2739.593490, 1e-8 * 2739.593490);
}

// Bad inputs: one line naming the file, the element and its line.
std::string ErrorOf(const std::string& propulsion, const std::string& file = "/nowhere/t.xml") {
  return testing::PropulsionErrorOf(propulsion, file);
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
  const std::string e = ErrorOf("<propulsion><engine>\n<rocket_engine name=\"p\"/>" + kDirect +
                                "</engine></propulsion>");
  EXPECT_NE(e.find("t.xml:2: rocket_engine: this engine kind is not supported"), std::string::npos)
      << e;
}

TEST(JsbsimPropulsion, PistonInputsFlightsimDoesNotModelAreErrors) {
  const std::string tables = ErrorOf(
      "<propulsion><engine><piston_engine name=\"p\"/><thruster><location><x>0</x></location>"
      "\n<propeller><diameter>6</diameter></propeller></thruster></engine></propulsion>");
  EXPECT_NE(tables.find("t.xml:2: propeller: needs C_THRUST and C_POWER tables"), std::string::npos)
      << tables;
  const std::string direct = ErrorOf(
      "<propulsion><engine><piston_engine name=\"p\"/>\n<thruster><location><x>0</x>"
      "</location><direct/></thruster></engine></propulsion>");
  EXPECT_NE(direct.find("t.xml:2: direct: a piston_engine drives a propeller"), std::string::npos)
      << direct;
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
