// Trims of JSBSim's piston airplanes where JSBSim's own FGTrim trims them, and the two causes
// they had failed for: a first guess that a model of functions and tables gave nothing to
// (GuessFromTheModel, src/trim.cpp), and FGPiston's throttle impedance mirrored past a throttle
// of 1 (include/flightsim/jsbsim_propulsion.hpp, PistonPower).
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <string>
#include <utility>

#include "flightsim/aircraft_file.hpp"
#include "flightsim/analysis.hpp"
#include "flightsim/types.hpp"
#include "jsbsim_root.hpp"
#include "level_trim.hpp"

namespace flightsim {
namespace {

using testing::JsbsimRoot;

Aircraft Fleet(const std::string& root, const std::string& name) {
  return LoadAircraft(root + "/aircraft/" + name + "/" + name + ".xml").aircraft;
}

OperatingPoint LevelAt(const Aircraft& ac, double altitude, double speed) {
  TrimRequest r;
  Condition c;
  c.altitude = altitude;
  c.speed = speed;
  r.condition = c;
  return TrimAt(ac, r);
}

// JSBSim's FGTrim of the fleet model `name` at `kcas`, 5,000 ft: flightsim's alpha and elevator
// (deg) within the 0.05 deg of JSBSim's; the trim, for the callers' further checks.
std::optional<TrimResult> ExpectTrimAsJsbsims(const std::string& root, const std::string& name,
                                              double kcas, double alpha_deg, double elevator_deg) {
  const OperatingPoint op = TrimAt(Fleet(root, name), testing::LevelAtKcas(1524.0, kcas));
  EXPECT_TRUE(op.trim) << name;
  if (!op.trim) return std::nullopt;
  EXPECT_NEAR(op.trim->alpha / kDegToRad, alpha_deg, 0.05) << name;
  EXPECT_NEAR(op.trim->elevator / kDegToRad, elevator_deg, 0.05) << name;
  return op.trim;
}

// JSBSim 1.3.3's FGTrim on the c172r at 70 KCAS, 5,000 ft (docs/jsbsim-fleet.md, "Trims side by
// side"): alpha 5.920 deg, elevator -1.969 deg, throttle 0.7521. The issue's bar for alpha is
// 0.05 deg; the difference left (0.035 deg) is the models' atmospheres and Earths (JSBSim's
// density 6.5e-4 from the ISA's, its rotating WGS-84 Earth). Elevator 0.05 deg and throttle 0.005
// follow from that alpha through the pitch and drag balances (dCm/dalpha over dCm/delevator is
// about 1 here; the throttle moves 0.003 per 0.035 deg of alpha in the drag).
TEST(JsbsimTrims, C172rTrimsWhereJsbsimDoes) {
  const std::string root = JsbsimRoot();
  if (root.empty()) GTEST_SKIP() << "no JSBSim aircraft (set FLIGHTSIM_JSBSIM_ROOT)";
  const std::optional<TrimResult> trim = ExpectTrimAsJsbsims(root, "c172r", 70, 5.920, -1.969);
  if (trim) {
    EXPECT_NEAR(trim->throttle, 0.7521, 0.005);
  }
}

// JSBSim 1.3.3's FGTrim on the Boeing314 at 120 KCAS, 5,000 ft (docs/jsbsim-fleet.md): alpha
// 3.682 deg, elevator -2.525 deg. Its aerodynamics read attitude/roll-rad and pitch-rad (the
// hull's sponson tables), which flightsim supplies from the state (EarthKinematics); bar and
// causes as the c172r's above (flightsim's alpha 0.021 deg higher). Not the throttle (JSBSim 0.696,
// flightsim 0.729): the four governed propellers' thrust differs between the two by up to 5e-2
// of qbar S at the random states compared (docs/jsbsim-fleet.md, "Forces above 1e-6": JSBSim's
// governor pitch carried over from the previous state), while the aerodynamics agree to 4e-12.
TEST(JsbsimTrims, Boeing314TrimsWhereJsbsimDoes) {
  const std::string root = JsbsimRoot();
  if (root.empty()) GTEST_SKIP() << "no JSBSim aircraft (set FLIGHTSIM_JSBSIM_ROOT)";
  ExpectTrimAsJsbsims(root, "Boeing314", 120, 3.682, -2.525);
}

// JSBSim 1.3.3's FGTrim on the Concorde at 300 KCAS, 5,000 ft (docs/jsbsim-fleet.md): alpha
// 4.719 deg, elevator -3.331 deg. Its pitching moment depends on <aero_ref_pt_shift_x> (the
// reference point 0.55-0.645 chord aft with Mach), its engines' thrust tables on a third key
// (3-D FGTable); its loads then equal JSBSim's to 4e-12 at 200 random states. Bar and causes as
// the c172r's (flightsim's alpha 0.034 deg higher). Not the throttle (JSBSim 0.703, flightsim
// 0.609): JSBSim's FGTrim state, set in JSBSim again and held (tools/jsbsim_compare.py
// accelerations), is not an equilibrium of its own model there (u_dot 0.13 m/s^2 at 200 KCAS),
// while flightsim's trim is (u_dot 0.006, w_dot -0.031 m/s^2: the two Earths' difference).
TEST(JsbsimTrims, ConcordeTrimsWhereJsbsimDoes) {
  const std::string root = JsbsimRoot();
  if (root.empty()) GTEST_SKIP() << "no JSBSim aircraft (set FLIGHTSIM_JSBSIM_ROOT)";
  ExpectTrimAsJsbsims(root, "Concorde", 300, 4.719, -3.331);
}

// JSBSim 1.3.3's FGTrim on the f16 at 300 and 350 KCAS, 5,000 ft (docs/jsbsim-fleet.md): alpha
// 1.931 and 1.001 deg. Its aerodynamics read the file's own fcs/aileron-pos-rad, behind a
// roll-rate PID that flightsim flies as the surface (CommandsBehindControllers), and
// fcs/speedbrake-pos-rad, tied to the -deg its FCS writes; its loads then equal JSBSim's to 8e-12
// at the 105 random states compared. Bar and causes as the c172r's (flightsim's alpha 0.021 and
// 0.012 deg higher; at 160 KCAS, 0.107 deg, where JSBSim's FGTrim state, set in JSBSim again and
// held, is not an equilibrium of its own model, u_dot 0.33 m/s^2, and flightsim's trim is, u_dot
// 0.006 and w_dot -0.031: tools/jsbsim_compare.py accelerations). Not the elevator (0.08 deg
// apart at every speed) nor the throttle (JSBSim's FCS doubles the command into the position).
TEST(JsbsimTrims, F16TrimsWhereJsbsimDoes) {
  const std::string root = JsbsimRoot();
  if (root.empty()) GTEST_SKIP() << "no JSBSim aircraft (set FLIGHTSIM_JSBSIM_ROOT)";
  const Aircraft ac = Fleet(root, "f16");
  for (const auto& [kcas, alpha_deg] : {std::pair{300.0, 1.931}, std::pair{350.0, 1.001}}) {
    const OperatingPoint op = TrimAt(ac, testing::LevelAtKcas(1524.0, kcas));
    ASSERT_TRUE(op.trim) << kcas;
    EXPECT_NEAR(op.trim->alpha / kDegToRad, alpha_deg, 0.05) << kcas;
  }
}

// The c172x's trims on either side of 50 m/s (1524 m) had parted: 0.737 of throttle at 49.9 m/s,
// "no trim: throttle 1.26 is beyond its limit" at 50 (the first guess, alpha and elevator 0 and
// throttle 0.5, sent the solve onto full throttle, where the engine is flat, and the free solve
// onto the mirrored twin at 2 - 0.738). A trim is continuous in speed: 0.1 m/s moves the
// throttle by about 0.001 (0.0094 per m/s between 49 and 51 m/s), so 0.005 is generous.
TEST(JsbsimTrims, C172xTrimIsContinuousInSpeed) {
  const std::string root = JsbsimRoot();
  if (root.empty()) GTEST_SKIP() << "no JSBSim aircraft (set FLIGHTSIM_JSBSIM_ROOT)";
  const Aircraft ac = Fleet(root, "c172x");
  const OperatingPoint a = LevelAt(ac, 1524.0, 49.9), b = LevelAt(ac, 1524.0, 50.0);
  ASSERT_TRUE(a.trim && b.trim);
  EXPECT_NEAR(a.trim->throttle, b.trim->throttle, 0.005);
  for (double v : {26.0, 40.0, 55.0, 65.0}) EXPECT_TRUE(LevelAt(ac, 1524.0, v).trim) << v;
}

// FGPiston's throttle impedance (1 - throttle)^2 Z_throttle: past a throttle of 1 the engine is
// held wide open, so its thrust there is full throttle's (not the thrust at 2 - throttle).
// Exact: the same numbers evaluated.
TEST(JsbsimTrims, PistonPastFullThrottleIsFullThrottle) {
  const std::string root = JsbsimRoot();
  if (root.empty()) GTEST_SKIP() << "no JSBSim aircraft (set FLIGHTSIM_JSBSIM_ROOT)";
  const Aircraft ac = Fleet(root, "c172x");
  LoadsState s;
  s.ambient = IsaAmbientAir(1524.0, Environment{});
  s.v_B = Eigen::Vector3d(50.0, 0.0, 1.2);
  const auto thrust = [&](double throttle) {
    s.u[kThrottle] = throttle;
    return LoadsAt(ac, s).thrust_force.x();
  };
  EXPECT_EQ(thrust(1.3), thrust(1.0));
  EXPECT_GT(thrust(1.0), thrust(0.7));
}

}  // namespace
}  // namespace flightsim
