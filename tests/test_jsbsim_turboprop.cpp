// JSBSim's turboprop (include/flightsim/jsbsim_turboprop.hpp, src/jsbsim_turboprop_read.cpp)
// and the turbine driving a propeller (include/flightsim/jsbsim_propulsion.hpp): the power at a
// settled spool by hand from the DHC-6's PT6A-27 tables, JSBSim's own steady states
// (scripts/jsbsim_propulsion_compare.py) on the pc7, DHC6 and C130 copied verbatim from JSBSim
// 1.3.3 (tests/data/jsbsim_propulsion/), the Jet derivatives and the bad inputs.
#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <memory>
#include <optional>
#include <string>

#include "../src/jsbsim_propulsion_read.hpp"
#include "../src/xml_tree.hpp"
#include "flightsim/errors.hpp"
#include "flightsim/jsbsim_propulsion.hpp"
#include "flightsim/jsbsim_turboprop.hpp"
#include "jsbsim_engine_checks.hpp"

namespace flightsim::jsbsim {
namespace {

using testing::kFt;
using testing::kLbf;
using testing::kPsf;
using testing::kSlugFt3;

constexpr double kIn = 0.0254;
constexpr double kLbfFt = kLbf * kFt;

const std::string kRoot = std::string(FLIGHTSIM_TEST_DATA_DIR) + "/jsbsim_propulsion";

PropulsionRead ReadAircraft(const std::string& name) {
  const std::string file = kRoot + "/aircraft/" + name + "/" + name + ".xml";
  std::ifstream in(file);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::unique_ptr<xml::Element> root = xml::ReadTree(text, file);
  const xml::Element* p = root->Child("propulsion");
  EXPECT_NE(p, nullptr) << file;
  return ReadPropulsion(*p, file);
}

TEST(JsbsimTurboprop, ReadsTheDhc6sPt6a27) {
  const PropulsionRead r = ReadAircraft("DHC6");
  ASSERT_EQ(r.propulsion.engines.size(), 2u);
  const Engine& e = r.propulsion.engines[0];
  EXPECT_EQ(e.kind, EngineKind::kTurboprop);
  EXPECT_EQ(e.turboprop.idle_n1, 60.0);
  EXPECT_EQ(e.turboprop.max_n1, 100.0);
  EXPECT_EQ(e.turboprop.max_power_hp, 680.0);
  EXPECT_EQ(e.turboprop.ielu_max_torque_ftlbf, 1629.3);
  ASSERT_EQ(e.turboprop.power_vc_inputs.size(), 2u);  // row P-psf, column ve-kts
  EXPECT_EQ(e.turboprop.power_vc_inputs[0], TurbopropPowerInput::kPressurePsf);
  EXPECT_EQ(e.turboprop.power_vc_inputs[1], TurbopropPowerInput::kVeKts);
  EXPECT_EQ(e.propeller.gear_ratio, 15.9889);
  EXPECT_TRUE(e.propeller.constant_speed);
}

// The PT6A-27's tables (DHC6/Engines/PT6A-27.xml) by hand, with the spool settled at
// N1 = IdleN1 + throttle (MaxN1 - IdleN1) = 60 + 40 throttle:
// - throttle 0.85 (N1 94), 1278.2 engine rpm (a row), P 1496 psf, ve 150 kt (a VC grid point):
//   EnginePowerRPM_N1 366.1 hp x EnginePowerVC 0.821 = 300.5681 hp;
// - throttle 0.925 (N1 97), 1065.95 rpm (midway between the rows 853.7 and 1278.2), P 1328 psf,
//   ve 100 kt: (421.0 + 462.2) / 2 = 441.6 hp x 0.731 = 322.8096 hp;
// - throttle 1 (N1 100), 2131.9 rpm, P 2213 psf, ve 350 kt: 640.6 x 1.294 = 828.9 hp, above
//   <maxpower> 680: 680 hp.
// Exact decimal arithmetic: tolerance 1e-12 relative (rounding only).
TEST(JsbsimTurboprop, PowerAtASettledSpoolByHand) {
  const PropulsionRead r = ReadAircraft("DHC6");
  const TurbopropEngine& t = r.propulsion.engines[0].turboprop;
  EXPECT_NEAR(TurbopropPowerHp(t, 1278.2, 0.85, 1496.0, 150.0), 300.5681, 1e-12 * 300.5681);
  EXPECT_NEAR(TurbopropPowerHp(t, 1065.95, 0.925, 1328.0, 100.0), 322.8096, 1e-12 * 322.8096);
  EXPECT_EQ(TurbopropPowerHp(t, 2131.9, 1.0, 2213.0, 350.0), 680.0);
  EXPECT_DOUBLE_EQ(TurbopropN1(t, 0.85), 94.0);
}

// A steady state of the pc7's governed propeller by hand: at its governed 2200 rpm (advance 1:
// MaxRPM) the engine turns at 2200 x 18.75 = 41250 rpm, past the table's last row (2370.1),
// held there: the power is that row's at N1 and the shaft power equals the power the propeller
// absorbs at the pitch found (ExcessTorque 0), to the root's 1e-13.
TEST(JsbsimTurboprop, GovernedPc7BalancesItsPowerAtTheGovernedRpm) {
  const PropulsionRead r = ReadAircraft("pc7");
  const Engine& e = r.propulsion.engines[0];
  const EngineConditions<double> c{0.2,
                                   5000.0 * kFt,
                                   1760.881378369 * kPsf,
                                   500.843473790 / 1.8,
                                   0.002048187977 * kSlugFt3,
                                   1097.094813635 * kFt,
                                   Vector3<double>(219.418962727 * kFt, 0, 0),
                                   Vector3<double>::Zero()};
  const EngineOutput<double> o = EngineAt(e, c, 0.8, Vector3<double>::Zero());
  EXPECT_NEAR(o.rpm, 2200.0, 1e-9);
  const double n1 = 60.0 + 0.8 * 40.0;  // 92
  const double vt = 219.418962727;      // ft/s
  const double ve = EquivalentAirspeedKts(vt * kFt * vt * kFt, 0.002048187977);
  const double hp = TurbopropPowerHp(e.turboprop, 2200.0 * 18.75, 0.8, 1760.881378369, ve);
  EXPECT_DOUBLE_EQ(hp, TurbopropPowerHp(e.turboprop, 2370.1, 0.8, 1760.881378369, ve));
  EXPECT_DOUBLE_EQ(TurbopropN1(e.turboprop, 0.8), n1);
  // the torque on the airframe is -Sense P / omega (FGPropeller::Calculate), sense +1
  const double omega = 2200.0 / 60.0 * 2.0 * 3.14159265358979323846;
  EXPECT_NEAR(o.moment_B.x() / kLbfFt, -hp * 550.0 / omega, 1e-9 * hp * 550.0 / omega);
}

// JSBSim 1.3.3's own steady states (scripts/jsbsim_propulsion_compare.py: engines started,
// mixture 1, advance 1, the state frozen and run 60 s at 120 Hz; rpm and thrust constant to the
// printed digits long before), the conditions JSBSim's own (P psf, T R, rho slug/ft^3, a ft/s,
// u ft/s, Mach, CG in) turned to SI by the exact factors. Engine 0's thrust, propeller rpm, J,
// C_T, induced velocity; the pc7's roll moment (its only engine's torque). Tolerance 1e-8
// relative, as the piston engine's test (PistonPropellerEqualsJsbsimsOwn), or half the last
// printed digit where that is larger (J and C_T, printed to 1e-9: 5e-10); differences seen:
// under 1e-9 relative on thrust, rpm and torque, C_T within its printed digit.
struct JsbsimPoint {
  const char* aircraft;
  double mach, p_psf, t_r, rho_slugft3, a_fps, u_fps, throttle;
  Vector3<double> cg_in;
  double thrust_lbf, rpm, advance_ratio, thrust_coefficient, induced_fps, l_lbfft;
};

TEST(JsbsimTurboprop, SteadyStatesEqualJsbsimsOwn) {
  const double nan = std::nan("");
  const JsbsimPoint points[] = {
      {"pc7", 0.2, 1760.881378369, 500.843473790, 0.002048187977, 1097.094813635, 219.418962727,
       0.8, Vector3<double>(154.02, 0, -9.63), 520.451733, 2200.0, 0.755893077, 0.048116979,
       11.192452261, -613.387152},
      {"pc7", 0.3, 1455.608351500, 483.025491109, 0.001755562190, 1077.402993360, 323.220898008,
       1.0, Vector3<double>(154.02, 0, -9.63), 488.609921, 2200.0, 1.113488261, 0.052702809,
       8.521967523, -1001.418478},
      {"pc7", 0.15, 1967.701380373, 511.538363899, 0.002240901209, 1108.746488764, 166.311973315,
       0.5, Vector3<double>(154.02, 0, -9.63), 278.381158, 2200.0, 0.572940769, 0.023523656,
       7.269574215, -270.112407},
      // two engines: the moments are their sum, only engine 0's thrust and propeller compared
      {"DHC6", 0.18, 1760.881378369, 500.843473790, 0.002048187977, 1097.094813635, 197.477066454,
       0.9, Vector3<double>(209.109324, -0.4143, -11.753817), 917.749989, 1417.039718, 1.067429711,
       0.213356854, 21.253568971, nan},
      // a turbine driving a propeller: its 32 lbf of thrust are 32 ft lbf/s to the propeller,
      // governed at MinRPM 700 (FGTurbine never sets the pitch lever)
      {"C130", 0.3, 1760.881378369, 500.843473790, 0.002048187977, 1097.094813635, 329.128444090,
       0.9, Vector3<double>(586.5, 0, -29.30106), 32.070587, 700.0, 2.051709781, 0.003218346,
       0.160116164, nan},
  };
  for (const JsbsimPoint& p : points) {
    const PropulsionRead r = ReadAircraft(p.aircraft);
    const EngineConditions<double> c =
        testing::ConditionsFromJsbsim(p.mach, p.p_psf, p.t_r, p.rho_slugft3, p.a_fps, p.u_fps);
    EngineConditions<double> turbine = c;
    turbine.density_altitude = 5000.0 * kFt;  // JSBSim's (printed 5000.000000 ft)
    const Engine& e = r.propulsion.engines[0];
    const EngineOutput<double> o =
        EngineAt(e, e.kind == EngineKind::kTurbine ? turbine : c, p.throttle, p.cg_in * kIn);
    EXPECT_NEAR(o.thrust / kLbf, p.thrust_lbf, 1e-8 * p.thrust_lbf) << p.aircraft;
    EXPECT_NEAR(o.rpm, p.rpm, 1e-8 * p.rpm) << p.aircraft;
    const auto tol = [](double v) { return std::max(1e-8 * std::fabs(v), 5e-10); };
    EXPECT_NEAR(o.advance_ratio, p.advance_ratio, tol(p.advance_ratio)) << p.aircraft;
    EXPECT_NEAR(o.thrust_coefficient, p.thrust_coefficient, tol(p.thrust_coefficient))
        << p.aircraft;
    EXPECT_NEAR(o.induced_velocity / kFt, p.induced_fps, tol(p.induced_fps)) << p.aircraft;
    if (!std::isnan(p.l_lbfft)) {
      EXPECT_NEAR(o.moment_B.x() / kLbfFt, p.l_lbfft, 1e-8 * std::fabs(p.l_lbfft)) << p.aircraft;
    }
  }
}

// The Jet's derivatives of the thrust are the implicit ones of the power balance
// (ExpectJetDerivativesMatch), on the governed pc7 (pitch solved) and the DHC6 (at its
// fine-pitch stop: rpm solved), 1524 m.
TEST(JsbsimTurboprop, JetDerivativesMatchCentralDifferences) {
  for (const char* name : {"pc7", "DHC6"})
    testing::ExpectJetDerivativesMatch(ReadAircraft(name).propulsion.engines[0],
                                       {0.18, 1524.0, 84307.0, 278.24, 1.0555, 334.4}, 0.7, 60.0,
                                       name);
}

std::string ErrorOf(const std::string& engine) {
  const std::string propulsion =
      "<propulsion><engine>\n<turboprop_engine name=\"tp\">" + engine +
      "</turboprop_engine><thruster><location><x>0</x></location><propeller>"
      "<table name=\"C_THRUST\"><tableData>0 0.1\n1 0.0</tableData></table>"
      "<table name=\"C_POWER\"><tableData>0 0.05\n1 0.01</tableData></table>"
      "</propeller></thruster></engine></propulsion>";
  return testing::PropulsionErrorOf(propulsion);
}

const std::string kRpmN1 =
    "<table name=\"EnginePowerRPM_N1\"><tableData>\n 60 100\n0 0 1\n1000 10 500\n"
    "</tableData></table>";
const std::string kVc =
    "<function name=\"EnginePowerVC\"><table><independentVar lookup=\"row\">atmosphere/P-psf"
    "</independentVar><tableData>0 0.5\n2200 1</tableData></table></function>";

TEST(JsbsimTurboprop, MalformedFilesAreOneLineErrorsNamingFileElementAndLine) {
  const std::string no_power = ErrorOf(kVc + kRpmN1);
  EXPECT_NE(no_power.find("t.xml:2: turboprop_engine: no <maxpower>"), std::string::npos)
      << no_power;
  const std::string max = "\n<maxpower>500</maxpower>";
  const std::string bad_power = ErrorOf("\n\n<maxpower>lots</maxpower>" + kVc + kRpmN1);
  EXPECT_NE(bad_power.find("t.xml:4: maxpower: expected one number, got 'lots'"), std::string::npos)
      << bad_power;
  const std::string no_table = ErrorOf(max + kVc);
  EXPECT_NE(no_table.find("t.xml:2: turboprop_engine: no <table name=\"EnginePowerRPM_N1\">"),
            std::string::npos)
      << no_table;
  const std::string no_vc = ErrorOf(max + kRpmN1);
  EXPECT_NE(no_vc.find("t.xml:2: turboprop_engine: no EnginePowerVC"), std::string::npos) << no_vc;
  const std::string property =
      ErrorOf(max +
              "\n<table name=\"EnginePowerVC\"><independentVar>velocities/mach</independentVar>"
              "<tableData>0 1\n1 1</tableData></table>" +
              kRpmN1);
  EXPECT_NE(property.find("t.xml:4: independentVar: property 'velocities/mach': flightsim's "
                          "EnginePowerVC reads atmosphere/P-psf and velocities/ve-kts only"),
            std::string::npos)
      << property;
  const std::string ragged =
      ErrorOf(max + kVc +
              "\n<table name=\"EnginePowerRPM_N1\"><tableData>\n 60 100\n0 0 1\n1000 10</tableData>"
              "</table>");
  EXPECT_NE(ragged.find("t.xml:5: tableData: row 3 has 2 numbers"), std::string::npos) << ragged;
}

TEST(JsbsimTurboprop, ATurbopropDrivesAPropellerOnly) {
  const std::string file = "/nowhere/t.xml";
  const std::string propulsion =
      "<propulsion><engine><turboprop_engine name=\"tp\"><maxpower>500</maxpower>" + kVc + kRpmN1 +
      "</turboprop_engine>\n<thruster><location><x>0</x></location><direct/>"
      "</thruster></engine></propulsion>";
  try {
    ReadPropulsion(*xml::ReadTree(propulsion, file), file);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "t.xml:7: direct: a turboprop_engine drives a propeller in flightsim"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace flightsim::jsbsim
