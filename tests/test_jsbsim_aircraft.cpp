// JSBSim aircraft files (<fdm_config>) read into an Aircraft and flown: the fleet of the pinned
// jsbsim package (FLIGHTSIM_JSBSIM_ROOT, else the source tree's .venv), mass, CG and inertia
// against hand sums of the files' numbers, loads against hand values of the files' terms, a
// trim, and the bad-input classes as one-line errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "cli_runner.hpp"
#include "flightsim/aircraft_file.hpp"
#include "flightsim/airspeed.hpp"
#include "flightsim/analysis.hpp"
#include "flightsim/atmosphere.hpp"
#include "flightsim/dynamics.hpp"
#include "flightsim/errors.hpp"
#include "flightsim/jsbsim_aircraft.hpp"
#include "flightsim/types.hpp"
#include "jsbsim_root.hpp"
#include "level_trim.hpp"

namespace flightsim {
namespace {

namespace fs = std::filesystem;
using testing::CliResult;
using testing::JsbsimRoot;
using testing::RunCli;

#define REQUIRE_JSBSIM(root)                                                                    \
  const std::string root = JsbsimRoot();                                                        \
  if (root.empty())                                                                             \
  GTEST_SKIP() << "no JSBSim aircraft: set FLIGHTSIM_JSBSIM_ROOT or install the pinned jsbsim " \
                  "package in .venv (python/requirements.txt)"

std::string AircraftFile(const std::string& root, const std::string& name) {
  return root + "/aircraft/" + name + "/" + name + ".xml";
}

constexpr double kLb = 0.45359237;                                 // kg per pound (mass)
constexpr double kIn = 0.0254;                                     // m per inch
constexpr double kSlugFt2 = 14.593902937206364 * 0.3048 * 0.3048;  // kg m^2 per slug ft^2
constexpr double kSlug = 14.593902937206364;                       // kg

// The 737's mass balance by hand from 737.xml: emptywt 83000 lb at CG (639, 0, -40) in, ixx
// 562000, iyy 1.473e6, izz 1.894e6, ixz 8000 slug ft^2 (negated_crossproduct_inertia), and its
// three tanks' contents 10000, 10000, 4000 lb at (520, -80, -18), (520, 80, -18), (480, 0, -18)
// in as point masses (FGPropulsion::CalculateTankInertias).
TEST(JsbsimAircraft, Boeing737MassBalanceIsTheFilesSum) {
  REQUIRE_JSBSIM(root);
  const LoadedAircraft loaded = LoadAircraft(AircraftFile(root, "737"));
  const Aircraft& ac = loaded.aircraft;
  struct Item {
    double w, x, y, z;  // lb, in (structural frame)
  };
  const Item items[] = {
      {83000, 639, 0, -40}, {10000, 520, -80, -18}, {10000, 520, 80, -18}, {4000, 480, 0, -18}};
  double w = 0, mx = 0, mz = 0;
  for (const Item& i : items) {
    w += i.w;
    mx += i.w * i.x;
    mz += i.w * i.z;
  }
  const double cgx = mx / w, cgz = mz / w;  // in
  // Parallel-axis terms in slug ft^2 about the total CG, body axes (x forward, z down):
  // FGMassBalance::GetPointmassInertia.
  double Ixx = 562000, Iyy = 1.473e6, Izz = 1.894e6, Ixz = -8000;  // JSBSim's J(1,3) = +ixz
  for (const Item& i : items) {
    const double m = i.w / 32.17404855643044;  // slug (lb over g in ft/s^2)
    const double x = (cgx - i.x) / 12, y = i.y / 12, z = (cgz - i.z) / 12;
    Ixx += m * (y * y + z * z);
    Iyy += m * (x * x + z * z);
    Izz += m * (x * x + y * y);
    Ixz += m * x * z;
  }
  // Unit conversions are exact; 1e-12 relative covers the sums' rounding.
  EXPECT_NEAR(ac.mass, w * kLb, 1e-12 * w * kLb);
  EXPECT_NEAR(ac.inertia.Ixx, Ixx * kSlugFt2, 1e-9 * Ixx * kSlugFt2);
  EXPECT_NEAR(ac.inertia.Iyy, Iyy * kSlugFt2, 1e-9 * Iyy * kSlugFt2);
  EXPECT_NEAR(ac.inertia.Izz, Izz * kSlugFt2, 1e-9 * Izz * kSlugFt2);
  EXPECT_NEAR(ac.inertia.Ixz, Ixz * kSlugFt2, 1e-9 * Izz * kSlugFt2);
  EXPECT_NEAR(ac.propulsion.jsbsim_cg.x(), cgx * kIn, 1e-12);
  EXPECT_NEAR(ac.propulsion.jsbsim_cg.z(), cgz * kIn, 1e-12);
  // Geometry: wingarea 1171 ft^2, wingspan 94.7 ft, chord 12.31 ft.
  EXPECT_NEAR(ac.geometry.S, 1171 * 0.3048 * 0.3048, 1e-9);
  EXPECT_NEAR(ac.geometry.b, 94.7 * 0.3048, 1e-12);
  EXPECT_NEAR(ac.geometry.c, 12.31 * 0.3048, 1e-12);
  ASSERT_TRUE(ac.aerodynamics && ac.aerodynamics->jsbsim);
  // AERORP (625, 0, 24) in from the CG in body axes, ft: ((cgx - 625), 0, (cgz - 24)) / 12.
  EXPECT_NEAR(ac.aerodynamics->jsbsim->rp_from_cg_ft.x(), (cgx - 625) / 12, 1e-12);
  EXPECT_NEAR(ac.aerodynamics->jsbsim->rp_from_cg_ft.z(), (cgz - 24) / 12, 1e-12);
  EXPECT_GE(ac.files_read.size(), 2u);  // the aircraft and its engine file at least
}

// c172x's point masses (PILOT 190, CO-PILOT 140, PASSENGER 1 130, PASSENGER 2 106, LUGGAGE 120,
// PesticideBomb 80 lb) on its emptywt 1454 lb, with the two tanks' 130 lb each when the
// propulsion is flown.
TEST(JsbsimAircraft, C172xMassIsEmptyPlusPointMasses) {
  REQUIRE_JSBSIM(root);
  const LoadedAircraft loaded = LoadAircraft(AircraftFile(root, "c172x"));
  const double tanks = loaded.aircraft.propulsion.jsbsim ? 260.0 : 0.0;
  const double w = 1454 + 190 + 140 + 130 + 106 + 120 + 80 + tanks;
  EXPECT_NEAR(loaded.aircraft.mass, w * kLb, 1e-12 * w);
  // The PesticideBomb at y = 144 in makes Ixy, Iyz that flightsim's tensor leaves out: a warning.
  bool warned = false;
  for (const std::string& m : loaded.warnings) warned |= m.find("Ixy") != std::string::npos;
  EXPECT_TRUE(warned);
  // Elevator travel: the actuator's clipto +-0.34 rad inside the aerosurface_scale's -28..23 deg.
  EXPECT_DOUBLE_EQ(loaded.aircraft.controls.elevator.min, -0.34);
  EXPECT_DOUBLE_EQ(loaded.aircraft.controls.elevator.max, 0.34);
  // Aileron = -left (clipto -0.35..0.26) = right (-0.35..0.26): [-0.26, 0.26].
  EXPECT_DOUBLE_EQ(loaded.aircraft.controls.aileron.min, -0.26);
  EXPECT_DOUBLE_EQ(loaded.aircraft.controls.aileron.max, 0.26);
  // Rudder: aerosurface_scale -16..16 deg times its gain 0.01745.
  EXPECT_NEAR(loaded.aircraft.controls.rudder.max, 16 * 0.01745, 1e-15);
}

// The rudder's loads by hand from c172x.xml: CYdr 0.098, Cldr 0.0147, Cndr -0.043 (per rad, on
// qbar Sw and bw), the side force in JSBSim's wind axes (beta 0: along y_B) moved from AERORP to
// the CG. The difference of two states removes every other term.
TEST(JsbsimAircraft, C172xRudderLoadsAreTheFilesTerms) {
  REQUIRE_JSBSIM(root);
  const Aircraft ac = LoadAircraft(AircraftFile(root, "c172x")).aircraft;
  const double altitude = 1524, V = 50;
  const Eigen::Vector3d v_B(V * std::cos(0.05), 0, V * std::sin(0.05));
  const Eigen::Vector3d w_B = Eigen::Vector3d::Zero();
  ControlVector<double> u0 = ControlVector<double>::Zero(), u1 = u0;
  u1[kRudder] = 0.1;
  const BodyLoads l0 = LoadsAt(ac, altitude, v_B, w_B, u0, 0);
  const BodyLoads l1 = LoadsAt(ac, altitude, v_B, w_B, u1, 0);
  // The ISA density (atmosphere.hpp, tested on its own) is not what this test checks.
  const double qS = 0.5 * Isa(altitude).density * V * V * ac.geometry.S;
  const Eigen::Vector3d r = ac.aerodynamics->jsbsim->rp_from_cg_ft * 0.3048;
  const double dY = qS * 0.098 * 0.1;
  // The same sums in another order: 1e-9 relative.
  EXPECT_NEAR(l1.aero_force.y() - l0.aero_force.y(), dY, 1e-9 * std::abs(dY));
  const double dL = qS * ac.geometry.b * 0.0147 * 0.1 - r.z() * dY;
  const double dN = qS * ac.geometry.b * -0.043 * 0.1 + r.x() * dY;
  EXPECT_NEAR(l1.aero_moment.x() - l0.aero_moment.x(), dL, 1e-9 * std::abs(dL));
  EXPECT_NEAR(l1.aero_moment.z() - l0.aero_moment.z(), dN, 1e-9 * std::abs(dN));
}

// The alphadot slope the dynamics solve with: c172x's one alphadot term, CLadot 1.7 on
// qbar Sw alphadot ci2vel, is dCL/d(alphadot c / 2V) = 1.7 (lift in wind axes is flightsim's
// stability-axis lift at beta 0); the second evaluation gives it from two runs of the program.
TEST(JsbsimAircraft, C172xAlphadotSlopeIsCLadot) {
  REQUIRE_JSBSIM(root);
  const Aircraft ac = LoadAircraft(AircraftFile(root, "c172x")).aircraft;
  ASSERT_TRUE(ac.aerodynamics->jsbsim->has_alphadot);
  const double V = 50, alpha = 0.05;
  const Eigen::Vector3d v_B(V * std::cos(alpha), 0, V * std::sin(alpha));
  const AirData<double> air = ComputeAirData<double>(v_B, 1524.0, Environment{});
  const Eigen::Vector3d w_B = Eigen::Vector3d::Zero();
  const AeroInputs<double> in =
      ComputeAeroInputs(ac.geometry, air, w_B, ControlVector<double>::Zero().eval());
  bool matters = false;
  const AeroCoefficients<double> c =
      AeroCoefficientsAt(ac, air, IsaAmbientAir(1524.0, Environment{}),
                         EarthKinematics<double>{0.0, 0.0, 0.0, v_B}, w_B, in, &matters);
  EXPECT_TRUE(matters);
  // A difference of two sums of about CL = 0.5: 1e-12.
  EXPECT_NEAR(c.CL_alphadot_hat, 1.7, 1e-12);
}

// The c172x trimmed level at 5,000 ft and 90 KCAS with its piston engine and fixed-pitch
// propeller, against JSBSim 1.3.3's own FGTrim at the same point (docs/jsbsim-fleet.md, "Trims
// side by side": alpha 1.385 deg, elevator 4.428 deg, throttle 0.7385). The issue's bar for
// alpha is 0.05 deg (measured: 0.008); the elevator and throttle within 0.05 deg and 0.01
// (measured 0.018 deg and 0.002), the gravity models' difference (JSBSim's WGS-84 J2 at the
// equator, flightsim's standard g: 0.3 % of the weight) moving them by about that much. Its
// PesticideBomb point mass (80 lb at y = 144 in) puts the CG 4.6 in right of the centre line,
// so the trim holds aileron against the roll of the offset lift.
TEST(JsbsimAircraft, C172xTrimsAsJsbsimDoes) {
  REQUIRE_JSBSIM(root);
  const Aircraft ac = LoadAircraft(AircraftFile(root, "c172x")).aircraft;
  ASSERT_TRUE(ac.propulsion.jsbsim);
  TrimRequest r = testing::LevelAtKcas(1524.0, 90);
  const OperatingPoint op = TrimAt(ac, r);
  ASSERT_TRUE(op.trim);
  EXPECT_NEAR(op.trim->alpha / kDegToRad, 1.385, 0.05);
  EXPECT_NEAR(op.trim->elevator / kDegToRad, 4.428, 0.05);
  EXPECT_NEAR(op.trim->throttle, 0.7385, 0.01);
  EXPECT_LT(op.trim->residual, 1e-6);
  // The offset CG rolls the airplane right (lift up, CG right of the lift): left-wing-down
  // aileron, positive in flightsim's sign (docs/model.md).
  EXPECT_GT(op.trim->aileron, 0.0);
}

// The minisgs glides at 50 KCAS, 5,000 ft: its bounded trim solve descends slowly enough to look
// like a stall on a limit (StallOnALimit, src/trim.cpp); the free solve finds no trim past a
// limit, so the bounded search runs again to its end and finds the glide (a regression: this
// point was "no trim: did not converge" with the stall taken as final).
TEST(JsbsimAircraft, MinisgsGlidesAt50KcasThoughItsSolveLooksStalled) {
  REQUIRE_JSBSIM(root);
  const Aircraft ac = LoadAircraft(AircraftFile(root, "minisgs")).aircraft;
  TrimRequest r = testing::LevelAtKcas(1524.0, 50);
  r.glide = true;
  const OperatingPoint op = TrimAt(ac, r);
  ASSERT_TRUE(op.trim);
  EXPECT_LT(op.trim->residual, 1e-6);  // an equilibrium (the trim's own measure)
  EXPECT_LT(op.condition.gamma, 0.0);  // a glide descends
}

// The 737 (turbines, symmetric) trims level at 5,000 ft and 250 KCAS and gives named modes.
TEST(JsbsimAircraft, Boeing737TrimsLevelAndGivesModes) {
  REQUIRE_JSBSIM(root);
  const Aircraft ac = LoadAircraft(AircraftFile(root, "737")).aircraft;
  TrimRequest r;
  Condition c;
  c.altitude = 1524;
  c.speed = 135.0;  // m/s true, about 250 KCAS at 5,000 ft
  r.condition = c;
  const OperatingPoint op = TrimAt(ac, r);
  ASSERT_TRUE(op.trim);
  EXPECT_GT(op.trim->throttle, 0.0);
  EXPECT_LT(op.trim->throttle, 1.0);
  const ModesAnalysis modes = AnalyzeModes(ac, op, Axes::kStability);
  EXPECT_EQ(modes.modes.longitudinal.modes.size(), 2u);  // short period and phugoid
}

std::string ErrorOf(const std::string& text, const std::string& name) {
  const fs::path p = fs::temp_directory_path() / name;
  std::ofstream(p) << text;
  try {
    LoadAircraft(p.string());
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(JsbsimAircraft, NotAJsbsimModelIsOneLine) {
  const std::string m = ErrorOf("<?xml version=\"1.0\"?>\n<DAVEfunc/>\n", "fs_not_jsbsim.xml");
  EXPECT_NE(m.find("fs_not_jsbsim.xml:2"), std::string::npos) << m;
  EXPECT_NE(m.find("<fdm_config>"), std::string::npos) << m;
  EXPECT_EQ(m.find('\n'), std::string::npos) << m;
}

TEST(JsbsimAircraft, AnEntityIsRefused) {
  const std::string m = ErrorOf(
      "<?xml version=\"1.0\"?>\n<!DOCTYPE fdm_config [<!ENTITY x \"1\">]>\n<fdm_config>&x;"
      "</fdm_config>\n",
      "fs_entity.xml");
  EXPECT_NE(m.find("fs_entity.xml"), std::string::npos) << m;
  EXPECT_EQ(m.find('\n'), std::string::npos) << m;
}

// The command line takes a JSBSim file directly, with the condition from the flags.
TEST(JsbsimAircraftCli, ModesOfThe737) {
  REQUIRE_JSBSIM(root);
  const std::string file = AircraftFile(root, "737");
  const CliResult r = RunCli("modes " + file + " --altitude 1524 --cas 128.6 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("phugoid"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("short"), std::string::npos) << r.out;
}

TEST(JsbsimAircraftCli, NoConditionIsOneLine) {
  REQUIRE_JSBSIM(root);
  const CliResult r = RunCli("trim " + AircraftFile(root, "c172x") + " --altitude 1524");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("--altitude and a speed"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

// A YAML aircraft file names a JSBSim one beside its condition.
TEST(JsbsimAircraft, YamlNamesAJsbsimFile) {
  REQUIRE_JSBSIM(root);
  const fs::path yaml = fs::temp_directory_path() / "fs_jsbsim_ref.yaml";
  std::ofstream(yaml) << "name: c172x from YAML\njsbsim: {file: " << AircraftFile(root, "c172x")
                      << ", flaps: 10}\ncondition: {altitude: 1524, speed: 55}\n";
  const LoadedAircraft loaded = LoadAircraft(yaml.string());
  EXPECT_EQ(loaded.aircraft.name, "c172x from YAML");
  ASSERT_TRUE(loaded.aircraft.aerodynamics && loaded.aircraft.aerodynamics->jsbsim);
  EXPECT_DOUBLE_EQ(*loaded.aircraft.condition.speed, 55);
  // Another airframe block beside it is refused.
  std::ofstream(yaml) << "name: x\nmass: 3\njsbsim: {file: " << AircraftFile(root, "c172x")
                      << "}\ncondition: {altitude: 1524, speed: 55}\n";
  try {
    LoadAircraft(yaml.string());
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("mass: not allowed with jsbsim"), std::string::npos)
        << e.what();
  }
}

// The gear: JSBSim's gear/gear-pos-norm is FGFCS's default, 1 (down), unless the file's FCS
// moves it. The pa28's fixed gear (no gear channel) is down whatever `gear_down` says, as its
// gear drag term (CDgear = 0.03 qbar S gear-pos-norm) in JSBSim at every state; the 737's
// retractable gear is up by default and down with `gear_down`.
TEST(JsbsimAircraft, FixedGearIsDownRetractableGearFollowsGearDown) {
  REQUIRE_JSBSIM(root);
  const auto loads = [&](const char* name, bool gear_down) {
    const fs::path yaml = fs::temp_directory_path() / "fs_jsbsim_gear.yaml";
    std::ofstream(yaml) << "name: gear\njsbsim: {file: " << AircraftFile(root, name)
                        << ", gear_down: " << (gear_down ? "true" : "false")
                        << "}\ncondition: {altitude: 1000, speed: 50}\n";
    return LoadsAt(LoadAircraft(yaml.string()).aircraft, 1000.0, Eigen::Vector3d(50, 0, 2),
                   Eigen::Vector3d::Zero(), ControlVector<double>::Zero().eval(), 0.0);
  };
  const BodyLoads pa28_up = loads("pa28", false), pa28_down = loads("pa28", true);
  EXPECT_EQ(pa28_up.aero_force, pa28_down.aero_force);  // the same program, the same constants
  const BodyLoads b737_up = loads("737", false), b737_down = loads("737", true);
  // The gear's drag is some 1e-3 of the 737's qbar S (1.1e5 N here): far above round-off.
  EXPECT_LT(b737_down.aero_force.x(), b737_up.aero_force.x() - 1.0);
}

// A -norm position that nothing in the file's flight controls writes is 0, as in JSBSim
// (FGFCS::SetDePos sets -norm only from a component's -norm output): the SGS's pitch table of
// fcs/elevator-pos-norm reads 0 whatever the elevator (JSBSim 1.3.3 measured: 0.0 at an
// elevator of -0.48 rad), so its loads do not depend on the elevator through it; the 787-8's
// FCS writes its -norm (an aerosurface_scale of the -rad), which its component gives (checked
// against JSBSim in tools/tests/test_jsbsim_compare.py).
TEST(JsbsimAircraft, UnwrittenNormPositionIsZero) {
  REQUIRE_JSBSIM(root);
  const LoadedAircraft sgs = LoadAircraft(AircraftFile(root, "SGS"));
  const auto warned = [](const LoadedAircraft& l) {
    return std::any_of(l.warnings.begin(), l.warnings.end(), [](const std::string& w) {
      return w.find(
                 "reads fcs/elevator-pos-norm, which nothing in the file's flight controls "
                 "writes; it is 0") != std::string::npos;
    });
  };
  EXPECT_TRUE(warned(sgs));
  EXPECT_FALSE(warned(LoadAircraft(AircraftFile(root, "787-8"))));
}

}  // namespace
}  // namespace flightsim
