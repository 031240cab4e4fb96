// The NASA F-16 flown from its DAVE-ML files (data/f16.yaml): the trims at the NESC condition,
// the published trim of the same model, exact Jacobians through the tables against central
// differences, a trim on a breakpoint, and the bad-input rows of a DAVE-ML reference.
#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <string>

#include "cli_runner.hpp"
#include "fixtures.hpp"
#include "flightsim/aircraft_file.hpp"
#include "flightsim/daveml_aircraft.hpp"
#include "flightsim/dynamics.hpp"
#include "flightsim/errors.hpp"
#include "flightsim/loading.hpp"
#include "flightsim/trim.hpp"
#include "jacobian_check.hpp"
#include "trim_residual.hpp"

namespace flightsim {
namespace {

using testing::DataFile;
using testing::ScaledResidual;

const Aircraft& F16() { return testing::BundledAircraft("f16.yaml"); }

TEST(F16, MassPropertiesComeFromTheInertiaModel) {
  // F16_inertia.dml: 637.1595 slug, Ixx 9496, Iyy 55814, Izz 63100, Ixz 982 slug ft^2; at 25 %
  // MAC the cg is 0.1 x 11.32 ft ahead of the 35 % MAC reference (x 0.3048 to m).
  const double slug = 14.59390293720636, slugft2 = slug * 0.3048 * 0.3048;
  EXPECT_NEAR(F16().mass, 637.1595 * slug, 1e-9);
  EXPECT_NEAR(F16().inertia.Ixx, 9496.0 * slugft2, 1e-8);
  EXPECT_NEAR(F16().inertia.Iyy, 55814.0 * slugft2, 1e-8);
  EXPECT_NEAR(F16().inertia.Izz, 63100.0 * slugft2, 1e-8);
  EXPECT_NEAR(F16().inertia.Ixz, 982.0 * slugft2, 1e-9);
  EXPECT_NEAR(F16().aerodynamics->daveml->cg_from_mrc.x(), 1.132 * 0.3048, 1e-12);
}

// Every trim kind at the condition (3,052 m, 172.42 m/s): the solver's own residual
// below 1e-9 (scaled as the solver scales it), as the build-up aircraft's trims are.
TEST(F16, TrimsAtEveryKind) {
  const auto check = [](const TrimRequest& req, const char* what) {
    const TrimResult t = Trim(F16(), req);
    EXPECT_LT(ScaledResidual(F16(), t), 1e-9) << what;
    return t;
  };
  const TrimResult level = check({}, "level");
  EXPECT_NEAR(level.theta, level.alpha, 1e-12);
  TrimRequest climb;
  climb.condition = F16().condition;
  climb.condition->gamma = 3.0 * kDegToRad;
  const TrimResult c = check(climb, "climb");
  EXPECT_NEAR(c.theta, c.alpha + 3.0 * kDegToRad, 1e-9);
  TrimRequest turn;
  turn.turn_rate = 3.0 * kDegToRad;
  check(turn, "turn rate");
  TrimRequest bank;
  bank.bank = 30.0 * kDegToRad;
  EXPECT_NEAR(check(bank, "bank").phi, 30.0 * kDegToRad, 1e-9);
  TrimRequest pull;
  pull.load_factor = 2.0;
  EXPECT_NEAR(check(pull, "pull-up").load_factor, 2.0, 1e-9);
  TrimRequest slip;
  slip.sideslip = 3.0 * kDegToRad;
  EXPECT_NEAR(check(slip, "sideslip").beta, 3.0 * kDegToRad, 1e-12);
}

// Published trim of this model: F16_control.dml (NASA/TM-2015-218675 check-case files, shipped
// in data/) gives the NESC trim at 10,013 ft and 565.7 ft/s, cg 25 % MAC: designAngleOfAttack
// 2.653813535191715 deg, trimmedPilotControl_throttle 0.1390191130965607 and
// trimmedPilotControl_long 0.1296382327486013 (elevator = -25 deg x stick, the file's
// F16_control mixing: -3.2410 deg). NESC trims on a rotating WGS-84 earth with J2 gravity
// (9.7977 m/s^2 there, against flightsim's 9.80665: 0.09 % less weight), the 1976 atmosphere and
// the curved path's centripetal relief (V^2 / R = 0.0047 m/s^2, 0.05 %); flightsim flies a flat
// earth at standard g. The lift to trim thus differs by about 0.14 %, and dalpha/dCL of this
// F-16 is about 12 deg per unit CL at CL 0.2: 0.14 % of 0.2 x 12 deg = 0.004 deg of alpha;
// the elevator moves about as much; the drag to balance by up to 0.3 % (the induced part goes
// with the lift squared): 0.0004 of throttle. The tolerances are over twice those shifts:
// alpha 0.01 deg, elevator 0.01 deg, throttle 0.001. (Seen: 2.65464 deg, -3.24140 deg,
// 0.139010.)
TEST(F16, ReproducesThePublishedNescTrim) {
  const TrimResult t = Trim(F16(), {});
  EXPECT_NEAR(t.alpha / kDegToRad, 2.653813535191715, 0.01);
  EXPECT_NEAR(t.elevator / kDegToRad, -25.0 * 0.1296382327486013, 0.01);
  EXPECT_NEAR(t.throttle, 0.1390191130965607, 0.001);
}

// Moving the centre of mass with Loading::cg (the offset from the moment reference centre moves)
// against the inertia model moving it (vrsPositionOfCM 30 % MAC instead of 25 %: DYCG/DXCG
// computed by F16_inertia.dml). 5 % of the 11.32 ft MAC is 0.172516 m. Straight-flight trim
// does not depend on the inertia (q = 0), which the two ways change differently (the parallel
// axis against the model's constant inertia), so alpha, elevator and throttle must agree to the
// solver's tolerance: 1e-9 rad / 1e-9 on throttle leaves a factor 100 over its 1e-11 residuals.
TEST(F16, CgFlagMovesTheMomentsAsTheInertiaModelDoes) {
  std::ifstream in(DataFile("f16.yaml"));
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string at25 = "vrsPositionOfCM: 25.0";
  const std::size_t at = text.find(at25);
  ASSERT_NE(at, std::string::npos);
  const std::string moved_file = ::testing::TempDir() + "f16_cg30.yaml";
  std::string moved_text = text;
  moved_text.replace(at, at25.size(), "vrsPositionOfCM: 30.0");
  // The .dml paths are relative to the aircraft file: make them absolute, into data/.
  const std::string relative = "daveml: F16_", absolute = "daveml: " + DataFile("F16_");
  for (std::size_t p = moved_text.find(relative); p != std::string::npos;
       p = moved_text.find(relative, p + absolute.size()))
    moved_text.replace(p, relative.size(), absolute);
  std::ofstream(moved_file) << moved_text;

  Loading loading;
  loading.cg = 0.05 * 11.32 * 0.3048;  // aft of the file's centre of mass, m
  const TrimResult by_flag = Trim(AircraftAtLoading(F16(), loading), {});
  const TrimResult by_model = Trim(LoadAircraft(moved_file).aircraft, {});
  EXPECT_NEAR(by_flag.alpha, by_model.alpha, 1e-9);
  EXPECT_NEAR(by_flag.elevator, by_model.elevator, 1e-9);
  EXPECT_NEAR(by_flag.throttle, by_model.throttle, 1e-9);
  // And the cg did move the trim: aft means less nose-down elevator.
  EXPECT_GT(by_flag.elevator - Trim(F16(), {}).elevator, 1e-3);
}

// beta = 5 deg is a breakpoint of the F-16's |beta| set (0, 5, ..., 30 deg): the residual has
// a kink there and its Jet derivative is one-sided; the trim must still converge to the
// solver's tolerance. (The straight trim itself sits on the beta = 0 breakpoint of both sets.)
TEST(F16, TrimExactlyOnABreakpointConverges) {
  TrimRequest slip;
  slip.sideslip = 5.0 * kDegToRad;
  const TrimResult t = Trim(F16(), slip);
  EXPECT_LT(ScaledResidual(F16(), t), 1e-9);
  EXPECT_EQ(t.beta, 5.0 * kDegToRad);
}

// The Jacobian of the DAVE-ML-backed state derivative by ceres::Jet against central
// differences, at a state inside a cell of every table (alpha 7.3 deg, beta 2.1 deg, elevator
// -3.7 deg, aileron 1.9 deg, rudder -2.3 deg, Mach 0.52, 3,200 m; none on a breakpoint).
// Step h = 1e-6 max(1, |x_j|): inside a cell the tables are bilinear, so the truncation error
// is h^2 times the curvature of the trigonometry and the drag polar (< 1e-9), and rounding is
// eps |f| / h < 2e-16 x 200 / 1e-6 = 4e-8. Tolerance 1e-6 max(1, |J|) covers both with margin
// while a wrong cell or a lost chain-rule term is off by the table's slopes (> 1e-3).
TEST(F16, JetJacobianMatchesCentralDifferences) {
  const Aircraft& ac = F16();
  Environment env;
  env.reference_altitude = 0.0;
  const StateVector<double> x =
      testing::JacobianCheckState(175.0, 7.3 * kDegToRad, 2.1 * kDegToRad, 3200.0);
  ControlVector<double> u;
  u << -3.7 * kDegToRad, 1.9 * kDegToRad, -2.3 * kDegToRad, 0.37;
  testing::ExpectJetJacobianMatchesCentralDifferences(ac, x, u, env);
}

// An aircraft file next to the F-16's model files (its DAVE-ML paths resolve against data/).
LoadedAircraft ParseNextToData(const std::string& text) {
  return ParseAircraft(text, DataFile("bad-f16.yaml"));
}

using testing::Replace;

int LineOf(const std::string& text, const std::string& what) {
  const std::size_t at = text.find(what);
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
}

void ExpectLoadError(const std::string& text, const std::string& message) {
  try {
    ParseNextToData(text);
    ADD_FAILURE() << "loaded; expected: " << message;
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), message);
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
  }
}

// Each row edits data/f16.yaml (`from` -> `to`) and expects the one-line error at the line of
// `line_of`, after "FILE:LINE: ".
struct BadReference {
  const char* what;
  std::string from, to, line_of, message;
};

TEST(F16, BadDavemlReferencesAreOneLineErrors) {
  const std::string ok = testing::ReadAll(DataFile("f16.yaml"));
  const std::string file = DataFile("bad-f16.yaml");
  const BadReference rows[] = {
      {"a referenced file missing", "daveml: F16_prop.dml", "daveml: F16_nosuch.dml", "F16_nosuch",
       "propulsion.daveml: " + DataFile("F16_nosuch.dml") +
           ": cannot read the DAVE-ML file: No such file or directory"},
      {"an input of the model left unmapped", "    angleOfSideslip: beta\n", "", "    trueAirspeed",
       "aerodynamics.inputs: input 'angleOfSideslip' of F16_aero.dml (line 304) is not mapped"},
      {"an output the aircraft needs that the model does not give",
       "    aeroBodyMomentCoefficient_Pitch: Cm\n", "", "    aeroBodyForceCoefficient_X",
       "aerodynamics.outputs: the aircraft needs Cm, which no output of F16_aero.dml is mapped "
       "to (needs CX, CY, CZ, Cl, Cm, Cn)"},
      {"build-up terms beside a DAVE-ML model", "  alpha_max: 0.7853982", "  lift: { CL0: 0.1 }",
       "  lift:", "aerodynamics.lift: not allowed with aerodynamics.daveml (the model gives it)"},
      {"a name the model does not have", "rudderDeflection: rudder", "rudderAngle: rudder",
       "rudderAngle",
       "aerodynamics.inputs.rudderAngle: F16_aero.dml has no variable named 'rudderAngle'"},
      {"a flight quantity flightsim does not have", "rudderDeflection: rudder",
       "rudderDeflection: pedal", "pedal",
       "aerodynamics.inputs.rudderDeflection: expected a number in F16_aero.dml's units or one "
       "of airspeed, alpha, beta, mach, altitude, p, q, r, elevator, aileron, rudder, throttle "
       "(optionally with a leading '-'), got 'pedal'"},
  };
  for (const BadReference& row : rows) {
    SCOPED_TRACE(row.what);
    const std::string t = Replace(ok, row.from, row.to);
    ExpectLoadError(t, file + ":" + std::to_string(LineOf(t, row.line_of)) + ": " + row.message);
  }
}

// `flightsim check AIRCRAFT.yaml`: the shots of every model the F-16 uses (16 aerodynamic, 9
// propulsion; F16_inertia.dml has none), each passing.
TEST(F16, CheckRunsEveryShotOfTheModelsTheAircraftUses) {
  const testing::CliResult r = testing::RunCli("check " + DataFile("f16.yaml"));
  EXPECT_EQ(r.status, 0) << r.err;
  std::size_t passes = 0;
  for (std::size_t at = r.out.find("  pass\n"); at != std::string::npos;
       at = r.out.find("  pass\n", at + 1))
    ++passes;
  EXPECT_EQ(passes, 25u) << r.out;
  EXPECT_NE(r.out.find("F16_aero.dml: 16 static check-cases"), std::string::npos);
  EXPECT_NE(r.out.find("F16_prop.dml: 9 static check-cases"), std::string::npos);
}

}  // namespace
}  // namespace flightsim
