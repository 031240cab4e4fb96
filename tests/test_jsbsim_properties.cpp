// The JSBSim properties flightsim supplies to an aircraft's aerodynamics beyond the state
// (src/jsbsim_aircraft_properties.cpp, include/flightsim/jsbsim_aircraft.hpp): the propulsion's
// (FGPropeller's thrust-coefficient, advance-ratio and prop-induced-velocity_fps, FGThruster's
// reverser-angle-rad, FGPropulsion's moments/l|m|n-prop-lbsft) and a pilot's command read
// through the file's aerosurface_scale. Each on a probe aircraft whose axes are the property
// itself (so the loads are its value), against JSBSim 1.3.3's own values or a hand value, and the
// reads JSBSim would not have either as one-line errors.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <tuple>
#include <utility>

#include "flightsim/aircraft_file.hpp"
#include "flightsim/airspeed.hpp"
#include "flightsim/analysis.hpp"
#include "flightsim/atmosphere.hpp"
#include "flightsim/dynamics.hpp"
#include "flightsim/errors.hpp"
#include "flightsim/jsbsim_aircraft.hpp"
#include "flightsim/types.hpp"
#include "jacobian_check.hpp"
#include "level_trim.hpp"

namespace flightsim {
namespace {

namespace fs = std::filesystem;

constexpr double kLbf = 4.4482216152605;  // N, exact
constexpr double kFt = 0.3048;            // m, exact
constexpr double kLbfFt = kLbf * kFt;

const std::string kEngines = std::string(FLIGHTSIM_TEST_DATA_DIR) + "/jsbsim_propulsion/engine";

// A JSBSim root in a temporary folder: ROOT/aircraft/NAME/NAME.xml holding `body` inside
// <fdm_config>, and ROOT/engine/ with the c172p's and 737's engine files (verbatim JSBSim 1.3.3,
// tests/data/jsbsim_propulsion/engine). Its metrics put AERORP at the CG, so the aerodynamic
// moments are the ROLL/PITCH/YAW sums themselves.
std::string ProbeAircraft(const std::string& name, const std::string& body,
                          const std::string& more_metrics = "") {
  const fs::path root = fs::temp_directory_path() / ("flightsim_jsbsim_properties_" + name);
  fs::create_directories(root / "aircraft" / name);
  fs::create_directories(root / "engine");
  for (const char* f : {"eng_io320.xml", "prop_75in2f.xml", "CFM56.xml", "direct.xml"})
    fs::copy_file(fs::path(kEngines) / f, root / "engine" / f,
                  fs::copy_options::overwrite_existing);
  const fs::path file = root / "aircraft" / name / (name + ".xml");
  std::ofstream(file) << R"(<?xml version="1.0"?>
<fdm_config name=")" << name
                      << R"(" version="2.0" release="ALPHA">
  <metrics>
    <wingarea unit="FT2"> 174 </wingarea>
    <wingspan unit="FT"> 35.8 </wingspan>
    <chord unit="FT"> 4.9 </chord>)"
                      << more_metrics << R"(
    <location name="AERORP" unit="IN"> <x> 42.109982 </x> <y> -1.341105 </y> <z> 37.728378 </z>
    </location>
  </metrics>
  <mass_balance>
    <ixx unit="SLUG*FT2"> 948 </ixx> <iyy unit="SLUG*FT2"> 1346 </iyy>
    <izz unit="SLUG*FT2"> 1967 </izz>
    <emptywt unit="LBS"> 1700 </emptywt>
    <location name="CG" unit="IN"> <x> 42.109982 </x> <y> -1.341105 </y> <z> 37.728378 </z>
    </location>
  </mass_balance>
)" << body << "</fdm_config>\n";
  return file.string();
}

// The c172p's engine and propeller as its file places them (c172p.xml).
const std::string kC172pPropulsion = R"(
  <propulsion>
    <engine file="eng_io320">
      <thruster file="prop_75in2f">
        <location unit="IN"> <x> -37.7 </x> <y> 0 </y> <z> 26.6 </z> </location>
        <orient unit="DEG"> <roll> 0 </roll> <pitch> 0 </pitch> <yaw> 0 </yaw> </orient>
        <sense> 1 </sense>
        <p_factor> 5 </p_factor>
      </thruster>
    </engine>
  </propulsion>
)";

std::string Axis(const std::string& name, const std::string& property) {
  return "    <axis name=\"" + name + "\"><function name=\"aero/probe/" + name + "\"><property>" +
         property + "</property></function></axis>\n";
}

std::string ErrorOf(const std::string& file) {
  try {
    LoadAircraft(file);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// The c172p's propeller at JSBSim 1.3.3's own state of tests/test_jsbsim_propulsion.cpp
// (PistonPropellerEqualsJsbsimsOwn, first point: scripts/jsbsim_propulsion_compare.py, the
// c172p frozen at Mach 0.15, 5,000 ft, throttle 0.8, mixture 1, for 60 s; JSBSim's printed
// propulsion/engine[0]/advance-ratio, thrust-coefficient, prop-induced-velocity_fps and
// moments/l|m|n-prop-lbsft, with the CG it printed, which the probe's CG is): the aerodynamics
// read the very numbers JSBSim's propeller gives. Tolerances as there: 1e-8 relative against
// the 6 to 9 printed digits; the pitch and yaw moments carry the arm from the CG, printed to
// 1e-6 in (2 x 5e-7 in x 301.9 lbf = 2.5e-5 lbf ft).
TEST(JsbsimProperties, PropellerPropertiesAreJsbsimsOwn) {
  const std::string file = ProbeAircraft(
      "propeller",
      kC172pPropulsion + "  <aerodynamics>\n" + Axis("DRAG", "propulsion/engine/advance-ratio") +
          Axis("SIDE", "propulsion/engine[0]/thrust-coefficient") +
          Axis("LIFT", "propulsion/engine/prop-induced-velocity_fps") +
          Axis("ROLL", "moments/l-prop-lbsft") + Axis("PITCH", "moments/m-prop-lbsft") +
          Axis("YAW", "moments/n-prop-lbsft") + "  </aerodynamics>\n");
  const Aircraft ac = LoadAircraft(file).aircraft;
  const double psf = kLbf / (kFt * kFt), slugft3 = kLbf / kFt / (kFt * kFt * kFt);
  LoadsState s;
  s.ambient = {1524.0,
               0.0,
               500.843473790 / 1.8,
               1760.881378369 * psf,
               0.002048187977 * slugft3,
               1097.094813635 * kFt};
  s.v_B = Eigen::Vector3d(164.564222045 * kFt, 0, 0);
  s.u[kThrottle] = 0.8;
  const BodyLoads l = LoadsAt(ac, s);
  // Wind axes at alpha = beta = 0: body x = -DRAG, y = SIDE, z = -LIFT.
  EXPECT_NEAR(-l.aero_force.x() / kLbf, 0.648526683, 1e-8 * 0.648526683);
  EXPECT_NEAR(l.aero_force.y() / kLbf, 0.058603132, 1e-8 * 0.058603132);
  EXPECT_NEAR(-l.aero_force.z() / kLbf, 13.491497773, 1e-8 * 13.491497773);
  EXPECT_NEAR(l.aero_moment.x() / kLbfFt, -248.776209, 1e-8 * 248.776209);
  EXPECT_NEAR(l.aero_moment.y() / kLbfFt, 279.973194, 2.5e-5);
  EXPECT_NEAR(l.aero_moment.z() / kLbfFt, -33.740182, 2.5e-5);
  // And the propulsion's own moment is the one the aerodynamics read (same evaluation).
  EXPECT_NEAR(l.thrust_moment.x(), l.aero_moment.x(), 1e-12 * std::fabs(l.thrust_moment.x()));
}

// The dynamics evaluate the propulsion first and hand it to the aerodynamics of the same state
// (EvaluateLoads, as EvaluateModel): an aerodynamics whose roll moment is the propulsion's makes
// the airplane's total roll moment twice the propeller's torque.
TEST(JsbsimProperties, PropulsionIsEvaluatedBeforeTheAerodynamics) {
  const std::string file =
      ProbeAircraft("order", kC172pPropulsion + "  <aerodynamics>\n" +
                                 Axis("ROLL", "moments/l-prop-lbsft") + "  </aerodynamics>\n");
  const Aircraft ac = LoadAircraft(file).aircraft;
  StateVector<double> x = StateVector<double>::Zero();
  x[kU] = 50.0;
  ControlVector<double> u = ControlVector<double>::Zero();
  u[kThrottle] = 0.7;
  const AeroLoads<double> loads = EvaluateLoads(ac, x, u, Environment{}, 0.0);
  const BodyLoads parts =
      LoadsAt(ac, 0.0, Eigen::Vector3d(50.0, 0, 0), Eigen::Vector3d::Zero(), u, 0.0);
  // Both sums of the same two numbers: round-off only.
  EXPECT_NEAR(loads.moment_B.x(), 2 * parts.thrust_moment.x(),
              1e-12 * std::fabs(parts.thrust_moment.x()));
  EXPECT_LT(parts.thrust_moment.x(), -100.0);  // the engine's torque, -Sense P / omega: sizeable
}

// A turbine's direct thruster has a reverser angle (FGThruster binds reverser-angle-rad for a
// direct thruster only), 0 until commanded: the reverser stowed. The probe's roll sum is
// 2 cos(angle) = 2 lbf ft, exactly.
TEST(JsbsimProperties, DirectThrustersReverserIsStowed) {
  const std::string file = ProbeAircraft("reverser", R"(
  <propulsion>
    <engine file="CFM56"> <thruster file="direct">
      <location unit="IN"> <x> 540 </x> <y> -193 </y> <z> -40 </z> </location>
    </thruster> </engine>
  </propulsion>
  <aerodynamics>
    <axis name="ROLL"><function name="aero/probe/roll"><product><value>2</value>
      <cos><property>propulsion/engine[0]/reverser-angle-rad</property></cos>
    </product></function></axis>
  </aerodynamics>
)");
  const Aircraft ac = LoadAircraft(file).aircraft;
  const BodyLoads l = LoadsAt(ac, 1524.0, Eigen::Vector3d(100.0, 0, 0), Eigen::Vector3d::Zero(),
                              ControlVector<double>::Zero(), 0.0);
  EXPECT_NEAR(l.aero_moment.x() / kLbfFt, 2.0, 1e-14);  // a unit conversion there and back
}

// aero/alpha-wing-rad is alpha plus the wing's incidence (FGAerodynamics::Run: alphaw = Alpha +
// Wingincidence), here 0.05 rad + 2 deg; the weight on any wheel (gear/unit[i]/WOW, gear/wow)
// is 0: flightsim flies in the air. The probe's roll sum is alphaw, its yaw sum 1 + the WOWs.
// Exact but for the unit conversions there and back (1e-14).
TEST(JsbsimProperties, WingAlphaAddsTheIncidenceAndNoWheelCarriesWeight) {
  const std::string file = ProbeAircraft("alphaw", R"(
  <aerodynamics>
    <axis name="ROLL"><function name="aero/probe/roll">
      <property>aero/alpha-wing-rad</property></function></axis>
    <axis name="YAW"><function name="aero/probe/yaw"><sum><value>1</value>
      <property>gear/unit[2]/WOW</property><property>gear/wow</property>
    </sum></function></axis>
  </aerodynamics>
)",
                                         R"(<wing_incidence unit="DEG"> 2 </wing_incidence>)");
  const Aircraft ac = LoadAircraft(file).aircraft;
  const double alpha = 0.05;
  const BodyLoads l = LoadsAt(ac, 1524.0, Eigen::Vector3d(100.0, 0, 100.0 * std::tan(alpha)),
                              Eigen::Vector3d::Zero(), ControlVector<double>::Zero(), 0.0);
  EXPECT_NEAR(l.aero_moment.x() / kLbfFt, alpha + 2.0 * kDegToRad, 1e-14);
  EXPECT_NEAR(l.aero_moment.z() / kLbfFt, 1.0, 1e-14);
}

// What JSBSim would not have either stays the reader's one-line error naming the property: a
// reverser on a propeller (not a direct thruster), a second engine's property with one engine,
// a propeller's property of a turbine.
TEST(JsbsimProperties, PropertiesJsbsimWouldNotHaveAreErrors) {
  const auto error = [](const std::string& name, const std::string& propulsion,
                        const std::string& property) {
    return ErrorOf(ProbeAircraft(
        name, propulsion + "  <aerodynamics>\n" + Axis("ROLL", property) + "  </aerodynamics>\n"));
  };
  const std::string turbine = R"(
  <propulsion>
    <engine file="CFM56"> <thruster file="direct">
      <location unit="IN"> <x> 540 </x> <y> 0 </y> <z> -40 </z> </location>
    </thruster> </engine>
  </propulsion>
)";
  for (const auto& [name, propulsion, property] :
       {std::tuple{"bad1", kC172pPropulsion, std::string("propulsion/engine/reverser-angle-rad")},
        std::tuple{"bad2", kC172pPropulsion,
                   std::string("propulsion/engine[1]/prop-induced-velocity_fps")},
        std::tuple{"bad3", turbine, std::string("propulsion/engine/thrust-coefficient")}}) {
    const std::string m = error(name, propulsion, property);
    EXPECT_NE(m.find("'" + property + "' is neither defined in the model nor supplied"),
              std::string::npos)
        << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  }
}

// A pilot's command read by the aerodynamics (wrightFlyer1903's fcs/elevator-cmd-norm) is the
// command that gives flightsim's surface position through the file's aerosurface_scale: with
// range [-0.2, 0.4] rad, zero-centred, a position of 0.2 rad is the command 0.2 / 0.4 = 0.5 and
// -0.1 rad is -0.1 / 0.2 = -0.5 (FGAerosurfaceScale::Run inverted). The probe's pitch sum is the
// command itself: exact to round-off (a division, 1e-15).
TEST(JsbsimProperties, PilotCommandIsTheInverseOfItsAerosurfaceScale) {
  const auto fcs = [](const std::string& extra) {
    return R"(
  <flight_control name="probe">
    <channel name="Pitch">
      <aerosurface_scale name="Elevator Control">
        <input>fcs/elevator-cmd-norm</input>
        <range> <min> -0.2 </min> <max> 0.4 </max> </range>)" +
           extra + R"(
        <output>fcs/elevator-pos-rad</output>
      </aerosurface_scale>
    </channel>
  </flight_control>
  <aerodynamics>
)" + Axis("PITCH", "fcs/elevator-cmd-norm") +
           "  </aerodynamics>\n";
  };
  const Aircraft ac = LoadAircraft(ProbeAircraft("command", fcs(""))).aircraft;
  for (const auto& [elevator, command] : {std::pair{0.2, 0.5}, std::pair{-0.1, -0.5}}) {
    ControlVector<double> u = ControlVector<double>::Zero();
    u[kElevator] = elevator;
    const BodyLoads l =
        LoadsAt(ac, 1524.0, Eigen::Vector3d(50.0, 0, 0), Eigen::Vector3d::Zero(), u, 0.0);
    EXPECT_NEAR(l.aero_moment.y() / kLbfFt, command, 1e-15) << elevator;
  }
  // A scale the command does not invert to one value (clipped) is not inverted: the error.
  const std::string m = ErrorOf(
      ProbeAircraft("command_clipped", fcs("<clipto><min>-0.1</min><max>0.1</max></clipto>")));
  EXPECT_NE(m.find("'fcs/elevator-cmd-norm' is neither defined in the model nor supplied"),
            std::string::npos)
      << m;
}

// FGAuxiliary's calibrated airspeed and Reynolds number at JSBSim 1.3.3's own states: the
// c172p (c-bar 4.9 ft) set by ic/h-sl-ft and ic/u-fps and run_ic, its printed atmosphere/P-psf,
// T-R, rho-slugs_ft3, a-fps and velocities/vc-kts, aero/Re (15 digits; /tmp script, JSBSim's
// Python module). Three states: subsonic low and high, and Mach 1.51, where the pitot sees a
// normal shock (Rayleigh) and the impact pressure's Mach is iterated (FGAuxiliary::
// MachFromImpactPressure). The probe's axes are the properties themselves. Tolerance 1e-11
// relative: the same formulas in another order, the air data converted to SI and back.
TEST(JsbsimProperties, CalibratedAirspeedAndReynoldsNumberAreJsbsimsOwn) {
  const std::string file =
      ProbeAircraft("auxiliary", "  <aerodynamics>\n" + Axis("ROLL", "velocities/vc-kts") +
                                     Axis("PITCH", "aero/Re") + "  </aerodynamics>\n");
  const Aircraft ac = LoadAircraft(file).aircraft;
  struct Point {
    double p_psf, t_r, rho, a_fps, u_fps, vc_kts, re;
  };
  const Point points[] = {
      {1760.88137836953, 500.843473790188, 0.00204818797678841, 1097.09481363475, 160,
       88.0374956754466, 4415637.65198204},
      {973.277627054223, 447.415131775867, 0.00126726605794065, 1036.92772457599, 600,
       265.206986823217, 11207427.6098652},
      {629.668773034877, 411.838872948641, 0.000890689945985194, 994.848205276325, 1500,
       607.910165814749, 21070938.8568806},
  };
  const double psf = kLbf / (kFt * kFt), slugft3 = kLbf / kFt / (kFt * kFt * kFt);
  for (const Point& p : points) {
    LoadsState s;
    s.ambient = {1524.0, 1524.0, p.t_r / 1.8, p.p_psf * psf, p.rho * slugft3, p.a_fps * kFt};
    s.v_B = Eigen::Vector3d(p.u_fps * kFt, 0, 0);
    const BodyLoads l = LoadsAt(ac, s);
    EXPECT_NEAR(l.aero_moment.x() / kLbfFt, p.vc_kts, 1e-11 * p.vc_kts) << p.u_fps;
    EXPECT_NEAR(l.aero_moment.y() / kLbfFt, p.re, 1e-11 * p.re) << p.u_fps;
  }
}

// forces/load-factor is the aerodynamic lift over the weight (FGAuxiliary::GetNlf): a probe
// whose LIFT is 850 lbf and whose ROLL is the load factor, at 1700 lbs, reads 0.5 (the weight
// through kg and back: 1e-14).
TEST(JsbsimProperties, LoadFactorIsTheLiftOverTheWeight) {
  const std::string file = ProbeAircraft("load_factor", R"(  <aerodynamics>
    <axis name="LIFT"><function name="aero/probe/lift"><value>850</value></function></axis>
)" + Axis("ROLL", "forces/load-factor") + "  </aerodynamics>\n");
  const Aircraft ac = LoadAircraft(file).aircraft;
  const BodyLoads l = LoadsAt(ac, 1524.0, Eigen::Vector3d(50.0, 0, 0), Eigen::Vector3d::Zero(),
                              ControlVector<double>::Zero(), 0.0);
  EXPECT_NEAR(l.aero_moment.x() / kLbfFt, 0.5, 1e-14);
}

// A <system file> of the aircraft's Systems/ folder (the F-4N's and f104's BLC.xml): its switch
// is compiled because the aerodynamics reads its output, and it reads the flaps (over the
// kinematic's 40 deg travel) and the turbine's settled N2 = 60 + throttle (100 - 60) % (the
// CFM56's idlen2, maxn2): at flaps 20 deg (0.5 > 0.31) the BLC is on at throttle 0.9 (N2 96 >
// 75) and off at 0.3 (N2 72). The probe's ROLL is systems/BLC/active, its PITCH the N2:
// exact (a product and a sum of exact numbers; 1e-12 for the unit conversion).
TEST(JsbsimProperties, SystemFileSwitchReadsFlapsAndN2) {
  const std::string file = ProbeAircraft("blc", R"(
  <propulsion>
    <engine file="CFM56"> <thruster file="direct">
      <location unit="IN"> <x> 42.109982 </x> <y> -1.341105 </y> <z> 37.728378 </z> </location>
    </thruster> </engine>
  </propulsion>
  <system file="BLC"/>
  <flight_control name="probe">
    <channel name="Flaps">
      <kinematic name="Flaps Control">
        <input>fcs/flap-cmd-norm</input>
        <traverse>
          <setting> <position> 0 </position> <time> 0 </time> </setting>
          <setting> <position> 40 </position> <time> 4 </time> </setting>
        </traverse>
        <output>fcs/flap-pos-deg</output>
      </kinematic>
    </channel>
  </flight_control>
  <aerodynamics>
)" + Axis("ROLL", "systems/BLC/active") + Axis("PITCH", "propulsion/engine/n2") +
                                                    "  </aerodynamics>\n");
  const fs::path systems = fs::path(file).parent_path() / "Systems";
  fs::create_directories(systems);
  std::ofstream(systems / "BLC.xml") << R"(<?xml version="1.0"?>
<system name="BLC">
  <property>systems/BLC/active</property>
  <channel name="Boundary Layer Control">
    <switch name="systems/BLC/switch">
      <default value="0"/>
      <test logic="AND" value="1">
        fcs/flap-pos-norm gt 0.31
        propulsion/engine[0]/n2 gt 75.0
      </test>
      <output>systems/BLC/active</output>
    </switch>
  </channel>
</system>
)";
  JsbsimOptions options;
  options.flaps_deg = 20;
  const LoadedAircraft loaded = LoadAircraft(file, options);
  EXPECT_NE(std::find(loaded.aircraft.files_read.begin(), loaded.aircraft.files_read.end(),
                      (systems / "BLC.xml").string()),
            loaded.aircraft.files_read.end());
  for (const auto& [throttle, active, n2] :
       {std::tuple{0.9, 1.0, 96.0}, std::tuple{0.3, 0.0, 72.0}}) {
    ControlVector<double> u = ControlVector<double>::Zero();
    u[kThrottle] = throttle;
    const BodyLoads l = LoadsAt(loaded.aircraft, 1524.0, Eigen::Vector3d(100.0, 0, 0),
                                Eigen::Vector3d::Zero(), u, 0.0);
    EXPECT_NEAR(l.aero_moment.x() / kLbfFt, active, 1e-12) << throttle;
    EXPECT_NEAR(l.aero_moment.y() / kLbfFt, n2, 1e-12 * n2) << throttle;
  }
  // The same file without the system file: the property is the reader's error naming it.
  fs::remove(systems / "BLC.xml");
  const std::string m = ErrorOf(file);
  EXPECT_NE(m.find("'systems/BLC/active' is neither defined in the model nor supplied"),
            std::string::npos)
      << m;
}

// An <aerodynamics file="NAME"/> (the Short S.23's Systems/datcom_aero.xml), found as
// FGModel::FindFullPathName finds it: in the aircraft's folder, ".xml" appended. As
// FGModel::Upload, the file's elements come after the aircraft's element's own: PITCH is the
// sum of the element's 3 and the file's 2 lbf ft, ROLL the file's function of 4 (exact); a
// function the file defines is read by the file's axis. A name found nowhere, a file whose
// root is not <aerodynamics>, and an error inside the file are one line naming their file (the
// probe's <aerodynamics> is on line 17 of ProbeAircraft's file).
TEST(JsbsimProperties, AerodynamicsFileIsReadFromTheAircraftsFolder) {
  const std::string file = ProbeAircraft("aero_file", R"(  <aerodynamics file="Systems/probe_aero">
    <axis name="PITCH"><function name="aero/probe/own"><value>3</value></function></axis>
  </aerodynamics>
)");
  const fs::path systems = fs::path(file).parent_path() / "Systems";
  fs::create_directories(systems);
  const fs::path aero = systems / "probe_aero.xml";
  const auto write = [&](const std::string& text) { std::ofstream(aero) << text; };
  write(R"(<?xml version="1.0"?>
<aerodynamics>
  <function name="aero/probe/four"><product><value>2</value><value>2</value></product></function>
  <axis name="ROLL"><function name="aero/probe/roll"><property>aero/probe/four</property>
  </function></axis>
  <axis name="PITCH"><function name="aero/probe/pitch"><value>2</value></function></axis>
</aerodynamics>
)");
  const Aircraft ac = LoadAircraft(file).aircraft;
  EXPECT_NE(std::find(ac.files_read.begin(), ac.files_read.end(), aero.string()),
            ac.files_read.end());
  const BodyLoads l = LoadsAt(ac, 1524.0, Eigen::Vector3d(50.0, 0, 0), Eigen::Vector3d::Zero(),
                              ControlVector<double>::Zero(), 0.0);
  EXPECT_NEAR(l.aero_moment.x() / kLbfFt, 4.0, 1e-14);  // through N m and back
  EXPECT_NEAR(l.aero_moment.y() / kLbfFt, 5.0, 1e-14);
  write("<aerodynamics>\n  <axis name=\"SPIN\"/>\n</aerodynamics>\n");
  EXPECT_EQ(ErrorOf(file), aero.string() +
                               ":2: <axis>: axis name 'SPIN' is not one of LIFT, DRAG, SIDE, X, "
                               "Y, Z, AXIAL, NORMAL, ROLL, PITCH, YAW");
  write("<system name=\"x\"/>\n");
  EXPECT_EQ(
      ErrorOf(file),
      aero.string() + ":1: <system>: not a JSBSim <aerodynamics> file (named by " + file + ":17)");
  fs::remove(aero);
  EXPECT_EQ(ErrorOf(file), file +
                               ":17: <aerodynamics>: aerodynamics file 'Systems/probe_aero' "
                               "not found (looked in " +
                               fs::path(file).parent_path().string() + ")");
}

// The Pterosaur's unnamed summer (Systems/Wing Motion.xml) in an aircraft's flight controls:
// JSBSim runs it and writes its <output>, which the aerodynamics reads (ROLL = 2 + 0.5, exact).
TEST(JsbsimProperties, UnnamedComponentsOutputIsRead) {
  const std::string file = ProbeAircraft("unnamed", R"(  <flight_control name="probe">
    <channel name="probe">
      <summer><input>aero/probe/two</input><bias>0.5</bias><output>fcs/probe-sum</output></summer>
    </channel>
  </flight_control>
  <aerodynamics>
    <function name="aero/probe/two"><value>2</value></function>
)" + Axis("ROLL", "fcs/probe-sum") + "  </aerodynamics>\n");
  const Aircraft ac = LoadAircraft(file).aircraft;
  const BodyLoads l = LoadsAt(ac, 1524.0, Eigen::Vector3d(50.0, 0, 0), Eigen::Vector3d::Zero(),
                              ControlVector<double>::Zero(), 0.0);
  EXPECT_NEAR(l.aero_moment.x() / kLbfFt, 2.5, 1e-14);  // through N m and back
}

// The c172p (tests/data/jsbsim_propulsion, verbatim JSBSim 1.3.3), whose lift and pitching
// moment read the propeller's induced velocity (its propwash over the wing and tail), trims
// level at 5,000 ft and 90 KCAS through those properties (the trim's Jets carry their
// derivatives) as JSBSim 1.3.3's own FGTrim does (docs/jsbsim-fleet.md, "Trims side by side":
// alpha 1.286 deg, elevator 2.991 deg, throttle 0.6940). Tolerances as for the c172x
// (tests/test_jsbsim_aircraft.cpp, C172xTrimsAsJsbsimDoes): 0.05 deg and 0.01, the gravity
// models' difference (JSBSim's WGS-84 with J2, flightsim's standard g) moving them by about a
// third of that (measured 0.015 deg, 0.019 deg, 0.0017).
TEST(JsbsimProperties, C172pTrimsThroughItsPropwashAsJsbsimDoes) {
  const Aircraft ac = LoadAircraft(std::string(FLIGHTSIM_TEST_DATA_DIR) +
                                   "/jsbsim_propulsion/aircraft/c172p/c172p.xml")
                          .aircraft;
  ASSERT_TRUE(ac.aerodynamics->jsbsim->reads_propulsion);
  TrimRequest r = testing::LevelAtKcas(1524.0, 90);
  const OperatingPoint op = TrimAt(ac, r);
  ASSERT_TRUE(op.trim);
  EXPECT_NEAR(op.trim->alpha / kDegToRad, 1.286, 0.05);
  EXPECT_NEAR(op.trim->elevator / kDegToRad, 2.991, 0.05);
  EXPECT_NEAR(op.trim->throttle, 0.6940, 0.01);
  EXPECT_LT(op.trim->residual, 1e-6);
}

// The aerodynamics' dependence on the propulsion reaches the trim's and linearization's exact
// Jacobian: the c172p's state derivative in ceres::Jet against central differences
// (jacobian_check.hpp) at a state off every table breakpoint (V 52 m/s, alpha 0.061, beta
// 0.023 rad, 1524 m, elevator 0.031 rad, throttle 0.73), where the propwash terms read the
// induced velocity of the propeller's power balance (its derivative is the balance's implicit
// one, tests/test_jsbsim_propulsion.cpp). Tolerance 1e-6 of max(1, |derivative|): the central
// differences' truncation and the balance's 1e-13 root tolerance are far below it.
TEST(JsbsimProperties, C172pJacobianThroughItsPropwashIsExact) {
  const Aircraft ac = LoadAircraft(std::string(FLIGHTSIM_TEST_DATA_DIR) +
                                   "/jsbsim_propulsion/aircraft/c172p/c172p.xml")
                          .aircraft;
  Environment env;
  env.reference_altitude = 1524.0;
  ControlVector<double> u = ControlVector<double>::Zero();
  u[kElevator] = 0.031;
  u[kThrottle] = 0.73;
  testing::ExpectJetJacobianMatchesCentralDifferences(
      ac, testing::JacobianCheckState(52.0, 0.061, 0.023, 0.0), u, env);
}

// The attitude and the Earth-relative velocity (FGPropagate's attitude/ and velocities/v-*-fps,
// FGAuxiliary's flight-path/gamma) on a probe whose body axes are those properties (X, Y, Z
// forces in lbf; ROLL, PITCH, YAW moments in lbf ft about AERORP = CG). The hand values: v_E =
// Rz(psi) Ry(theta) Rx(phi) v_B from Eigen's AngleAxis (not flightsim's RotationEarthFromBody),
// gamma = atan2(-v_down, |(v_north, v_east)|) as FGAuxiliary::Run. Tolerance 1e-12: the same
// numbers through m/s -> ft/s and lbf -> N and back.
TEST(JsbsimProperties, AttitudeAndEarthVelocityAreTheState) {
  const std::string file = ProbeAircraft(
      "attitude", "  <aerodynamics>\n" + Axis("X", "attitude/roll-rad") +
                      Axis("Y", "attitude/theta-deg") + Axis("Z", "flight-path/gamma-rad") +
                      Axis("ROLL", "velocities/v-north-fps") +
                      Axis("PITCH", "velocities/v-down-fps") +
                      Axis("YAW", "attitude/heading-true-rad") + "  </aerodynamics>\n");
  const Aircraft ac = LoadAircraft(file).aircraft;
  LoadsState s;
  s.ambient = IsaAmbientAir(1524.0, Environment{});
  s.v_B = Eigen::Vector3d(60.0, 3.0, 8.0);
  s.euler = Eigen::Vector3d(0.3, -0.2, 1.1);
  const BodyLoads l = LoadsAt(ac, s);
  const Eigen::Matrix3d R_EB = (Eigen::AngleAxisd(1.1, Eigen::Vector3d::UnitZ()) *
                                Eigen::AngleAxisd(-0.2, Eigen::Vector3d::UnitY()) *
                                Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()))
                                   .toRotationMatrix();
  const Eigen::Vector3d v_E = R_EB * s.v_B;
  const double gamma = std::atan2(-v_E.z(), std::hypot(v_E.x(), v_E.y()));
  EXPECT_NEAR(l.aero_force.x() / kLbf, 0.3, 1e-12);
  EXPECT_NEAR(l.aero_force.y() / kLbf, -0.2 * 180 / std::acos(-1.0), 1e-12);
  EXPECT_NEAR(l.aero_force.z() / kLbf, gamma, 1e-12);
  EXPECT_NEAR(l.aero_moment.x() / kLbfFt, v_E.x() / kFt, 1e-12 * 200);
  EXPECT_NEAR(l.aero_moment.y() / kLbfFt, v_E.z() / kFt, 1e-12 * 200);
  EXPECT_NEAR(l.aero_moment.z() / kLbfFt, 1.1, 1e-12);
  // In the dynamics the same properties come from the state (phi, theta, psi and the
  // kinematics' r_dot_E): a roll moment of the bank angle, the L410's Clroll = -0.005 qbar S b
  // phi, gives the trim's linearization a p_dot of phi. Its exact Jacobian against central
  // differences (jacobian_check.hpp, the state with phi 0.2, theta 0.1), tolerance there.
  const std::string roll = ProbeAircraft("bank", R"(  <aerodynamics>
    <axis name="ROLL"><function name="aero/coefficient/Clroll"><product>
      <property>aero/qbar-psf</property><property>metrics/Sw-sqft</property>
      <property>metrics/bw-ft</property><property>attitude/roll-rad</property>
      <value>-0.005</value></product></function></axis>
    <axis name="LIFT"><function name="aero/probe/CLgamma"><product>
      <property>aero/qbar-psf</property><property>metrics/Sw-sqft</property>
      <property>flight-path/gamma-rad</property><value>0.3</value></product></function></axis>
  </aerodynamics>
)");
  const Aircraft bank = LoadAircraft(roll).aircraft;
  Environment env;
  env.reference_altitude = 1524.0;
  testing::ExpectJetJacobianMatchesCentralDifferences(
      bank, testing::JacobianCheckState(52.0, 0.061, 0.023, 0.0), ControlVector<double>::Zero(),
      env);
  const StateVector<double> x = testing::JacobianCheckState(52.0, 0.061, 0.023, 0.0);
  const ControlVector<double> zero = ControlVector<double>::Zero();
  StateVector<double> banked = x;
  banked[kPhi] += 0.1;
  const double dp_dot =
      StateDerivative(bank, banked, zero, env)[kP] - StateDerivative(bank, x, zero, env)[kP];
  // Delta p_dot = Delta L / Ixx (the probe has no Ixz): -0.005 qbar S b (0.1 rad) / 948 slug ft^2,
  // qbar of the state's airspeed (52 m/s) in the ISA at 1524 m. 1e-9 relative: the units' round
  // trip and the difference of two evaluations.
  const double qbar_psf = 0.5 * Isa(1524.0).density * 52.0 * 52.0 / (kLbf / (kFt * kFt));
  const double expected = -0.005 * qbar_psf * 174 * 35.8 * 0.1 / 948;
  EXPECT_NEAR(dp_dot, expected, 1e-9 * std::fabs(expected));
}

// <aero_ref_pt_shift_x> moves the aerodynamic reference point aft by its function times the
// chord (FGAerodynamics::Run: vDXYZcg(eX) = RPBody(eX) - shift cbarw). The probe's AERORP is at
// the CG; a lift of 100 lbf at alpha = 0 with the point 0.5 chord (2.45 ft) aft pitches by
// r x F = -2.45 ft x 100 lbf = -245 lbf ft, nose down (exact up to the units' round trip,
// 1e-12). Another child of <aerodynamics> flightsim does not read is an error, not left out.
TEST(JsbsimProperties, ReferencePointShiftMovesTheLiftAft) {
  const std::string lift =
      R"(    <axis name="LIFT"><function name="aero/probe/lift"><value>100</value></function></axis>
)";
  const std::string file = ProbeAircraft("rp_shift", R"(  <aerodynamics>
    <aero_ref_pt_shift_x><function name="aero/probe/shift"><value>0.5</value></function>
    </aero_ref_pt_shift_x>
)" + lift + "  </aerodynamics>\n");
  const Aircraft ac = LoadAircraft(file).aircraft;
  const BodyLoads l = LoadsAt(ac, 1524.0, Eigen::Vector3d(50.0, 0, 0), Eigen::Vector3d::Zero(),
                              ControlVector<double>::Zero(), 0.0);
  EXPECT_NEAR(l.aero_moment.y() / kLbfFt, -245.0, 1e-12 * 245);
  EXPECT_NEAR(-l.aero_force.z() / kLbf, 100.0, 1e-12 * 100);
  const std::string unread = ProbeAircraft(
      "unread", "  <aerodynamics>\n    <ground_effect/>\n" + lift + "  </aerodynamics>\n");
  EXPECT_EQ(ErrorOf(unread), unread +
                                 ":18: <ground_effect>: not an element of <aerodynamics> flightsim "
                                 "reads (axis, function, aero_ref_pt_shift_x, alphalimits, "
                                 "hysteresis_limits, documentation)");
}

// A surface behind a controller with no steady state (the F-16's roll channel: a PID of the
// stick less the roll rate, plus the stick, scaled to fcs/aileron-pos-rad, and a mix of the same
// command the aerodynamics reads too). At a steady state the PID's output is whatever holds the
// airplane, so flightsim flies the position (fcs/aileron-pos-rad = -aileron, the left aileron's
// sign) and the command is the scale inverted there (CommandsBehindControllers): command =
// position / 0.375 above 0, / 0.25 below; the mix = 2 command. Hand values, exact up to the
// units' round trip (1e-12). And FGFCS's tie of a speedbrake's -rad to the -deg the flight
// controls write: a kinematic of 0-60 deg at flightsim's speedbrake 0.5 reads 30 deg, 0.5236 rad.
TEST(JsbsimProperties, SurfaceBehindAControllerIsFlownAndItsCommandInverted) {
  const std::string file = ProbeAircraft("controller", R"(  <flight_control name="probe">
    <channel name="Roll">
      <summer name="fcs/roll-trim-error">
        <input>fcs/aileron-cmd-norm</input> <input>-velocities/p-aero-rad_sec</input>
      </summer>
      <pid name="fcs/roll-rate-pid">
        <input>fcs/roll-trim-error</input> <kp>3</kp> <ki>0.0005</ki> <kd>0</kd>
      </pid>
      <summer name="fcs/roll-rate-command">
        <input>fcs/roll-rate-pid</input> <input>fcs/aileron-cmd-norm</input>
        <clipto> <min>-1</min> <max>1</max> </clipto>
      </summer>
      <aerosurface_scale name="fcs/aileron-control">
        <input>fcs/roll-rate-command</input>
        <range> <min>-0.25</min> <max>0.375</max> </range>
        <output>fcs/aileron-pos-rad</output>
      </aerosurface_scale>
      <pure_gain name="fcs/mix"> <input>fcs/roll-rate-command</input> <gain>2</gain> </pure_gain>
      <aerosurface_scale name="fcs/left-aileron-control">
        <input>fcs/roll-rate-command</input>
        <range> <min>-0.25</min> <max>0.375</max> </range>
        <output>fcs/left-aileron-pos-rad</output>
      </aerosurface_scale>
    </channel>
    <channel name="Speedbrake">
      <kinematic name="fcs/speedbrake-control">
        <input>fcs/speedbrake-cmd-norm</input>
        <traverse>
          <setting> <position>0</position> <time>0</time> </setting>
          <setting> <position>60</position> <time>1</time> </setting>
        </traverse>
        <output>fcs/speedbrake-pos-deg</output>
      </kinematic>
    </channel>
  </flight_control>
  <aerodynamics>
)" + Axis("ROLL", "fcs/aileron-pos-rad") + Axis("PITCH", "fcs/mix") +
                                                           Axis("YAW", "fcs/speedbrake-pos-rad") +
                                                           "  </aerodynamics>\n");
  JsbsimOptions options;
  options.speedbrake = 0.5;
  const Aircraft ac = LoadAircraft(file, options).aircraft;
  for (const auto& [aileron, position, mix] :
       {std::tuple{-0.1, 0.1, 2 * 0.1 / 0.375}, std::tuple{0.1, -0.1, 2 * -0.1 / 0.25}}) {
    ControlVector<double> u = ControlVector<double>::Zero();
    u[kAileron] = aileron;
    const BodyLoads l =
        LoadsAt(ac, 1524.0, Eigen::Vector3d(50.0, 0, 0), Eigen::Vector3d::Zero(), u, 0.0);
    EXPECT_NEAR(l.aero_moment.x() / kLbfFt, position, 1e-12) << aileron;
    EXPECT_NEAR(l.aero_moment.y() / kLbfFt, mix, 1e-12) << aileron;
    EXPECT_NEAR(l.aero_moment.z() / kLbfFt, 30 * std::acos(-1.0) / 180, 1e-12) << aileron;
  }
}

}  // namespace
}  // namespace flightsim
