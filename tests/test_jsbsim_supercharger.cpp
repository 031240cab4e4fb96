// A JSBSim piston engine's supercharger (include/flightsim/jsbsim_supercharger.hpp, ReadPiston's
// ReadSupercharger in src/jsbsim_propulsion_read.cpp): the boosted manifold pressure and the
// boost's power loss by hand, FGPiston's checks on the file's values, the Boeing 314's and the
// Short S.23's engines against JSBSim 1.3.3's own (scripts/jsbsim_propulsion_compare.py), the
// Jet derivatives, and the bad inputs. The engine files are copied verbatim from JSBSim 1.3.3
// (tests/data/jsbsim_propulsion/engine/).
#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "../src/jsbsim_propulsion_read.hpp"
#include "../src/xml_tree.hpp"
#include "flightsim/errors.hpp"
#include "flightsim/jsbsim_propulsion.hpp"
#include "flightsim/jsbsim_supercharger.hpp"
#include "jsbsim_engine_checks.hpp"

namespace flightsim::jsbsim {
namespace {

using testing::kFt;
using testing::kLbf;
using testing::kPsf;
using testing::kSlugFt3;

const std::string kRoot = std::string(FLIGHTSIM_TEST_DATA_DIR) + "/jsbsim_propulsion";

// One engine and propeller of the root's engine/ folder, placed and oriented as the aircraft
// file places its engine 0 (the Short S.23's thruster pitched 1.13 deg up, sense -1).
Engine ReadEngine(const std::string& engine, const std::string& propeller,
                  const std::string& orient = "", const std::string& sense = "") {
  const std::string text = "<propulsion><engine file=\"" + engine + "\"><thruster file=\"" +
                           propeller + "\"><location><x>0</x></location>" + orient + sense +
                           "</thruster></engine></propulsion>";
  const std::string file = kRoot + "/aircraft/none/none.xml";  // its ../../engine is the root's
  const PropulsionRead r = ReadPropulsion(*xml::ReadTree(text, file), file);
  EXPECT_EQ(r.propulsion.engines.size(), 1u);
  return r.propulsion.engines.at(0);
}

Engine Pegasus() {
  return ReadEngine("eng_PegasusXc", "prop_deHavilland5000",
                    "<orient unit=\"DEG\"><pitch>1.13</pitch></orient>", "<sense>-1</sense>");
}

// By hand (FGPiston's constructor and doMAP written out): the Pegasus XC's one speed, ratedboost1
// 4.25 psi at ratedaltitude1 0 and ratedrpm1 2475: RatedMAP = 101320.73 + 4.25 x 6895 =
// 130624.48 Pa; BoostMul = RatedMAP / (GetStdPressure100K(0) x 47.88) = 130624.48 /
// (2116.217 x 47.88) = 1.28917012891. At TMAP 90000 Pa and 2000 rpm, MAP = 90000 (0.28917012891 /
// 2475 x 2000 + 1) = 111030.554830 Pa, below RatedMAP; at TMAP 110000 and 2400 rpm it would be
// 140844.8 Pa, clipped to RatedMAP. The loss at v_dot_air 0.5 m^3/s (boost-loss-factor 1.2):
// 90000 x 0.5 x 1.414 / 0.414 ((MAP/TMAP)^(0.414/1.414) - 1) x 1.2 / 745.7 = 15.6841003234 hp.
// Tolerance 1e-9 relative: the hand values are printed to 12 digits.
TEST(JsbsimSupercharger, BoostedManifoldPressureAndLossByHand) {
  const Engine e = Pegasus();
  const Supercharger& s = e.piston.boost;
  ASSERT_EQ(s.speeds, 1);
  EXPECT_FALSE(s.takeoff);  // takeoffboost is commented out in the file
  EXPECT_TRUE(s.clipped);   // the first <boostoverride> (0) is the one FGPiston reads
  EXPECT_NEAR(s.rated_map[0], 130624.48, 1e-9 * 130624.48);
  EXPECT_NEAR(s.boost_mul[0], 1.28917012891, 1e-9);
  const double map = BoostedManifoldPressure(s, 90000.0, 2000.0, 1.0, 90000.0);
  EXPECT_NEAR(map, 111030.554830, 1e-9 * map);
  EXPECT_EQ(BoostedManifoldPressure(s, 110000.0, 2400.0, 1.0, 90000.0), s.rated_map[0]);
  EXPECT_NEAR(BoostLossHp(s, 90000.0, map, 0.5), 15.6841003234, 1e-9 * 15.68);
}

// The Boeing 314's WrightGR-2600 names ratedboost1 twice and no ratedboost2 although
// numboostspeeds is 2: FGPiston drops the second speed (RatedBoost[1] = 0), leaving one at
// 7 psi with a takeoff boost of 10 psi at a throttle above 0.98 (by hand: RatedMAP =
// 101320.73 + 7 x 6895 = 149585.73 Pa, TakeoffMAP = RatedMAP + 3 x 6895 = 170270.73 Pa).
TEST(JsbsimSupercharger, DroppedSpeedAndTakeoffBoostAsFgpistonReadsThem) {
  const Engine e = ReadEngine("WrightGR-2600", "HamiltonStd6243A-3");
  const Supercharger& s = e.piston.boost;
  EXPECT_EQ(s.speeds, 1);
  EXPECT_TRUE(s.takeoff);
  EXPECT_NEAR(s.rated_map[0], 149585.73, 1e-9 * 149585.73);
  EXPECT_NEAR(s.takeoff_map[0], 170270.73, 1e-9 * 170270.73);
  EXPECT_EQ(BoostedManifoldPressure(s, 150000.0, 2400.0, 0.98, 50000.0), s.rated_map[0]);
  EXPECT_EQ(BoostedManifoldPressure(s, 150000.0, 2400.0, 0.99, 50000.0), s.takeoff_map[0]);
}

// doBoostControl at steady state, from speed 0: two speeds switching at ratedaltitude1 + 1000 ft
// (5000 + 1000: GetStdPressure100K(6000 ft) x 47.88 = 81161.337 Pa by hand), 1000 Pa of
// hysteresis: speed 1 below 80161.337 Pa only.
TEST(JsbsimSupercharger, AutomaticSpeedSwitchesBelowTheSwitchPressureLessHysteresis) {
  Supercharger s;
  s.speeds = 2;
  s.switch_pressure[0] = StdPressure100K(6000.0) * 47.88;
  EXPECT_NEAR(s.switch_pressure[0], 81161.337, 1e-3);  // the hand value's digits
  EXPECT_EQ(BoostSpeedAt(s, 80200.0), 0);
  EXPECT_EQ(BoostSpeedAt(s, 80100.0), 1);
  s.manual = true;  // the property boost-speed, 0 by default
  EXPECT_EQ(BoostSpeedAt(s, 80100.0), 0);
}

// JSBSim 1.3.3's own steady state (scripts/jsbsim_propulsion_compare.py: engines started after
// run_ic, mixture 1, magnetos 3, the state frozen, 60 s; JSBSim's thrust, rpm and power constant
// to every printed digit by then), engine 0, at JSBSim's own air data (printed) turned to SI by
// exact factors. Tolerance 1e-8 relative on thrust, rpm and power against their 7 to 10 printed
// digits. The S.23 at 6000 ft runs at the mixture its FCS set (printed 0.997504604706). The
// S.23's two-position propeller is in manual pitch (no governor), which its FCS sets to coarse,
// 28 deg (JSBSim's blade-angle, printed); flightsim's manual pitch is FGPropeller's initial one,
// minpitch, so the test moves minpitch to 28.
struct BoostedPoint {
  const char* engine;
  double mach, p_psf, t_r, rho_slugft3, a_fps, u_fps, throttle, mixture;
  double thrust_lbf, rpm, power_hp;
};

TEST(JsbsimSupercharger, SuperchargedEnginesEqualJsbsimsOwn) {
  const BoostedPoint points[] = {
      {"WrightGR-2600", 0.2, 1967.701380373, 511.538363899, 0.002240901209, 1108.746488764,
       221.749297753, 0.7, 1.0, 1896.767937, 1350.000000, 704.872454},
      {"WrightGR-2600", 0.25, 1572.078642722, 490.151659351, 0.001868467384, 1085.321461711,
       271.330365428, 1.0, 1.0, 2074.526829, 1350.000000, 799.626790},
      {"eng_PegasusXc", 0.2, 2040.867264438, 515.104010981, 0.002308136872, 1112.604003308,
       222.520800662, 1.0, 1.0, 1620.077687, 1126.396316, 836.462264},
      {"eng_PegasusXc", 0.22, 1696.007367530, 497.279193968, 0.001986868738, 1093.184076011,
       240.500496723, 1.0, 0.997504604706, 1239.620389, 1153.422157, 678.898606},
  };
  for (const BoostedPoint& p : points) {
    Engine e = std::string(p.engine) == "eng_PegasusXc"
                   ? Pegasus()
                   : ReadEngine("WrightGR-2600", "HamiltonStd6243A-3");
    e.piston.mixture = p.mixture;
    if (e.propeller.max_pitch == 28.0) e.propeller.min_pitch = 28.0;  // the S.23's coarse pitch
    const EngineConditions<double> c =
        testing::ConditionsFromJsbsim(p.mach, p.p_psf, p.t_r, p.rho_slugft3, p.a_fps, p.u_fps);
    const EngineOutput<double> o = EngineAt(e, c, p.throttle, Vector3<double>::Zero());
    EXPECT_NEAR(o.thrust / kLbf, p.thrust_lbf, 1e-8 * p.thrust_lbf) << p.engine << " " << p.mach;
    EXPECT_NEAR(o.rpm, p.rpm, 1e-8 * p.rpm) << p.engine << " " << p.mach;
    // The shaft power at JSBSim's engine rpm, in JSBSim's air (FGPiston::Calculate's inputs).
    propulsion_detail::EngineAir<double> a{};
    a.p_amb_pa = p.p_psf * 47.88;  // FGJSBBase::psftopa
    const double p_total = a.p_amb_pa * std::pow(1.0 + 0.2 * p.mach * p.mach, 3.5);
    a.p_ram_pa = (p_total - a.p_amb_pa) * e.piston.ram_air_factor + a.p_amb_pa;
    a.t_amb_k = p.t_r / 1.8;
    bool running = false;
    const double power_hp = propulsion_detail::PistonPower(e.piston, p.rpm * e.propeller.gear_ratio,
                                                           p.throttle, a, &running) /
                            550.0;
    EXPECT_TRUE(running);
    EXPECT_NEAR(power_hp, p.power_hp, 1e-8 * p.power_hp) << p.engine << " " << p.mach;
  }
}

// The boost and its loss carried by the Jet (ExpectJetDerivativesMatch): the Pegasus (boost
// loss, governed propeller at its pitch stop) and the Wright (takeoff boost off at 0.9), 304.8 m.
TEST(JsbsimSupercharger, JetDerivativesMatchCentralDifferences) {
  for (const Engine& e : {Pegasus(), ReadEngine("WrightGR-2600", "HamiltonStd6243A-3")})
    testing::ExpectJetDerivativesMatch(e, {0.2, 304.8, 97717.0, 286.17, 1.1895, 339.1}, 0.9, 68.0,
                                       e.name);
}

std::string ErrorOf(const std::string& piston_children) {
  return testing::PropulsionErrorOf(
      "<propulsion><engine><piston_engine name=\"p\">\n" + piston_children +
      "</piston_engine><thruster><location><x>0</x></location><propeller/></thruster></engine>"
      "</propulsion>");
}

TEST(JsbsimSupercharger, MalformedValuesNameFileElementAndLine) {
  const std::string count = ErrorOf("<numboostspeeds>4</numboostspeeds>");
  EXPECT_NE(count.find("t.xml:2: numboostspeeds: '4': legal 0, 1, 2, 3"), std::string::npos)
      << count;
  const std::string boost =
      ErrorOf("<numboostspeeds>1</numboostspeeds><ratedboost1>seven</ratedboost1>");
  EXPECT_NE(boost.find("t.xml:2: ratedboost1: "), std::string::npos) << boost;
  const std::string rpm = ErrorOf(
      "<numboostspeeds>1</numboostspeeds><ratedboost1>7</ratedboost1><ratedpower1>900"
      "</ratedpower1><ratedrpm1>0</ratedrpm1>");
  EXPECT_NE(rpm.find("t.xml:2: ratedrpm1: must be > 0"), std::string::npos) << rpm;
}

// An electric engine driving a direct thruster (FGElectric::Calculate, FGThruster::Calculate):
// the thrust in lbf is the power in ft lbf/s, by hand 147000 W x 0.6 / 745.7 x 550 =
// 65052.9703634 lbf for JSBSim's electric147kW at throttle 0.6, along the thruster pitched 90 deg
// up (-z body), 1 m behind the CG: r x F = (-1, 0, 0) x (0, 0, -F) = (0, -F, 0), nose down. The
// Pterosaur's dummy engine (0 W) gives no thrust. Tolerances 1e-12 relative (a few products in
// double), 1e-9 of F for the components through cos/sin of 90 deg.
TEST(JsbsimElectric, DirectThrustIsThePowerByHand) {
  const Engine e =
      ReadEngine("electric147kW", "direct", "<orient unit=\"DEG\"><pitch>90</pitch></orient>");
  ASSERT_EQ(e.kind, EngineKind::kElectric);
  const Vector3<double> cg_S(-1.0, 0.0, 0.0);  // the thruster 1 m aft of the CG
  const EngineOutput<double> o = EngineAt(e, EngineConditions<double>{}, 0.6, cg_S);
  const double f = 65052.9703634 * kLbf;
  EXPECT_NEAR(o.thrust, f, 1e-12 * f);
  EXPECT_NEAR(o.force_B.z(), -f, 1e-9 * f);
  EXPECT_NEAR(o.force_B.x(), 0.0, 1e-9 * f);  // cos(90 deg) in double
  EXPECT_NEAR(o.moment_B.y(), -f, 1e-9 * f);
  using J = ceres::Jet<double, 1>;
  const J t = EngineAt(e, EngineConditions<J>{}, J(0.6, 0), cg_S).thrust;
  EXPECT_NEAR(t.v[0], f / 0.6, 1e-12 * f);  // linear in throttle
  EXPECT_EQ(EngineAt(ReadEngine("dummy", "direct"), EngineConditions<double>{}, 1.0, cg_S).thrust,
            0.0);
}

TEST(JsbsimElectric, MalformedPowerAndAPropellerAreErrors) {
  const auto error = [](const std::string& engine, const std::string& thruster) {
    const std::string text = "<propulsion><engine>\n" + engine +
                             "<thruster><location><x>0</x>"
                             "</location>" +
                             thruster + "</thruster></engine></propulsion>";
    try {
      ReadPropulsion(*xml::ReadTree(text, "/nowhere/t.xml"), "/nowhere/t.xml");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string power =
      error("<electric_engine><power unit=\"WATTS\">lots</power></electric_engine>", "<direct/>");
  EXPECT_NE(power.find("t.xml:2: power: "), std::string::npos) << power;
  const std::string unit =
      error("<electric_engine><power unit=\"FT\">5</power></electric_engine>", "<direct/>");
  EXPECT_NE(unit.find("t.xml:2: power: "), std::string::npos) << unit;
  const std::string prop = error("<electric_engine/>", "\n\n<propeller/>");
  EXPECT_NE(prop.find("t.xml:4: propeller: an electric_engine drives a direct thruster"),
            std::string::npos)
      << prop;
}

}  // namespace
}  // namespace flightsim::jsbsim
