// Every bad input of docs/bad-inputs.md, end to end through the real executable: the one line
// the user reads on stderr, the exit status of the interface (1 bad input, 2 no solution) and
// nothing on stdout. Library-level loader cases are in test_aircraft_file.cpp and the first
// trim ones in test_cli_trim.cpp; this table proves the messages reach the user and covers the
// command-line and file-system cases. Fixtures: tests/data/bad/ (variants of data/navion.yaml).
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "cli_runner.hpp"

namespace flightsim::testing {
namespace {

std::string Bad(const std::string& name) {
  return std::string(FLIGHTSIM_TEST_DATA_DIR) + "/bad/" + name;
}

std::vector<CliErrorCase> Cases() {
  const std::string navion = " " + Data("navion.yaml");
  const std::string b747 = " " + Data("b747-cruise.yaml");
  return {
      // The aircraft file (each also has library-level cases in test_aircraft_file.cpp).
      {"trim " + Bad("malformed.yaml"), 1,
       "malformed.yaml:6:11: malformed YAML: end of map flow not found"},
      {"trim " + Bad("empty.yaml"), 1,
       "empty.yaml:1: (top level): the file is empty, expected an aircraft map"},
      {"trim " + std::string(FLIGHTSIM_TEST_DATA_DIR) + "/fuzz-regressions/lone-comma.yaml", 1,
       "lone-comma.yaml:1:1: malformed YAML: unexpected ',' where a value should start"},
      {"trim " + Bad("wrong-type.yaml"), 1,
       "wrong-type.yaml:3: mass: expected a number, got 'heavy'"},
      {"trim " + Bad("missing-key.yaml"), 1, "missing-key.yaml:2: mass: required key is missing"},
      {"trim " + Bad("unknown-key.yaml"), 1,
       "unknown-key.yaml:15: aerodynamics.lift.CLalpha: unknown key (did you mean 'CLa'?); allowed "
       "here: CL0, CLa, CLadot, CLq, CLde, CLM"},
      {"trim " + Bad("duplicate-key.yaml"), 1,
       "duplicate-key.yaml:4: mass: duplicate key (first given at line 3)"},
      {"trim " + Bad("nan.yaml"), 1,
       "nan.yaml:17: aerodynamics.pitch.Cma: must be a finite number, got .nan"},
      {"trim " + Bad("inf.yaml"), 1, "inf.yaml:3: mass: must be a finite number, got .inf"},
      {"trim " + Bad("negative-mass.yaml"), 1,
       "negative-mass.yaml:3: mass: must be > 0 kg, got -3"},
      {"trim " + Bad("inertia.yaml"), 1,
       "inertia.yaml:4: inertia: not a physical mass distribution, needs Ixx + Iyy >= Izz, got "
       "1420.9 + 4067.45 < 6000"},
      {"trim " + Bad("geometry.yaml"), 1, "geometry.yaml:5: geometry.S: must be > 0 m^2, got 0"},
      {"trim " + Bad("limits.yaml"), 1,
       "limits.yaml:22: controls.elevator: min must be < max, got min 0.35, max -0.35"},
      {"trim " + Bad("altitude.yaml"), 1,
       "altitude.yaml:24: condition.altitude: must be in [0, 20000] m (ISA model range), got "
       "25000.0"},
      {"trim " + Bad("speed.yaml"), 1, "speed.yaml:25: condition.speed: must be > 0 m/s, got 0"},
      {"trim " + Bad("mach.yaml"), 1,
       "condition: Mach 0.98 is past 0.95: aircraft 'Navion variant''s build-up aerodynamics are "
       "linear in Mach (CLM, CDM, CmM): subsonic flight only"},
      // The file system.
      {"trim " + Data(""), 1, Data("") + ": is a directory, expected an aircraft file"},
      {"trim /nonexistent/dir/plane.yaml", 1,
       "/nonexistent/dir/plane.yaml: cannot read the aircraft file: No such file or directory"},
      {"trim /proc/self/mem", 1,
       "/proc/self/mem: cannot read the aircraft file: Input/output error"},
      {"trim /dev/zero", 1,
       "/dev/zero: is not a regular file (a character device), expected an aircraft file"},
      // Condition flags: non-finite, outside the atmosphere, non-positive or too slow, too fast.
      {"trim" + navion + " --speed nan", 1, "condition: speed must be > 0 m/s, got nan"},
      {"trim" + navion + " --speed -inf", 1, "condition: speed must be > 0 m/s, got -inf"},
      {"trim" + navion + " --speed 0", 1, "condition: speed must be > 0 m/s, got 0"},
      {"trim" + navion + " --speed 0.5", 1,
       "condition: speed 0.5 m/s is below 1 m/s, where the model's validity starts"},
      {"trim" + navion + " --mach 1e-300", 1,
       "e-298 m/s is below 1 m/s, where the model's validity starts"},
      {"trim" + navion + " --speed 1e308", 1,
       "e+305 is past 0.95: aircraft 'North American Navion''s build-up aerodynamics are linear "
       "in Mach"},
      {"trim" + navion + " --mach 0.96", 1, "condition: Mach 0.96 is past 0.95"},
      // The limit names the aircraft's own model (#22).
      {"trim " + Data("f16.yaml") + " --mach 0.96", 1,
       "condition: Mach 0.96 is past 0.95: aircraft 'NASA F-16 (NESC check-case model)''s DAVE-ML "
       "aerodynamics (F16_aero.dml) are flown subsonic only"},
      {"trim " + Data("navion-tables.yaml") + " --mach 0.96", 1,
       "aerodynamics.tables are flown subsonic only"},
      {"trim" + navion + " --mach nan", 1, "condition: mach must be > 0, got nan"},
      {"trim" + navion + " --altitude inf", 1,
       "condition: altitude must be in [0, 20000] m (ISA model), got inf"},
      {"trim" + navion + " --altitude -1", 1,
       "condition: altitude must be in [0, 20000] m (ISA model), got -1"},
      {"trim" + navion + " --altitude 1e300", 1,
       "condition: altitude must be in [0, 20000] m (ISA model), got 1e+300"},
      {"trim" + navion + " --gamma 90", 1, "condition: gamma must be in (-90, 90) deg, got 90 deg"},
      {"trim" + navion + " --gamma nan", 1,
       "condition: gamma must be in (-90, 90) deg, got nan deg"},
      // Trim flags.
      {"trim" + navion + " --bank 89.9", 1, "trim: --bank must be within (-80, 80) deg"},
      {"trim" + navion + " --bank nan", 1, "trim: --bank must be within (-80, 80) deg"},
      {"trim" + navion + " --turn-rate 1e308", 1,
       "trim: --turn-rate must be within [-57.3, 57.3] deg/s"},
      {"trim" + navion + " --sideslip 45", 1, "trim: --sideslip must be within (-30, 30) deg"},
      {"trim" + navion + " --load-factor 0", 1, "trim: --load-factor must be in (0, 10]"},
      {"trim" + navion + " --load-factor inf", 1, "trim: --load-factor must be in (0, 10]"},
      // Usage: unknown or inconsistent flags, missing values.
      {"trim" + navion + " --speed 50 --mach 0.2", 1, "--speed excludes --mach"},
      {"trim" + navion + " --turn-rate 3 --load-factor 2", 1, "--turn-rate excludes --load-factor"},
      {"trim" + navion + " --speed", 1, "--speed: 1 required FLOAT missing"},
      {"trim" + navion + " --speed fast", 1, "Could not convert: --speed = fast"},
      {"trim" + navion + " --thrust 3", 1, "The following arguments were not expected: 3 --thrust"},
      {"trim" + navion + " extra.yaml", 1, "The following argument was not expected: extra.yaml"},
      // Output paths (cg-sweep --plot): nothing written, the path named.
      {"cg-sweep " + Data("cessna172.yaml") + " --plot /nonexistent/dir/x.svg", 1,
       "cannot write '/nonexistent/dir/x.svg': No such file or directory"},
      {"cg-sweep " + Data("cessna172.yaml") + " --cg 0.5:0.1:0.1", 1,
       "--cg: needs FIRST <= LAST and a STEP > 0"},
      {"cg-sweep " + Data("cessna172.yaml") + " --cg nan:0.4:0.1", 1,
       "--cg: expected FIRST:LAST:STEP (fractions of c, e.g. 0.15:0.45:0.01), got 'nan:0.4:0.1'"},
      // Responses and simulation: unknown inputs and columns, bad spans, unwritable CSV.
      {"step" + navion + " --input flaps --amplitude 1", 1,
       "--input: unknown control 'flaps' (elevator, aileron, rudder, throttle)"},
      {"step" + navion + " --input elevator --amplitude 1 --csv /nonexistent/dir/x.csv", 1,
       "cannot write '/nonexistent/dir/x.csv': No such file or directory"},
      {"step" + navion + " --input elevator --amplitude inf", 1, "--amplitude must be finite"},
      {"step" + navion + " --input elevator --amplitude 1 --duration nan", 1,
       "--duration must be > 0 s"},
      {"step" + navion + " --input elevator --amplitude 1 --duration 1e300 --rate 10", 1,
       "integration span: duration x output rate = 1e+301 samples, more than 1e+06"},
      {"sim" + navion + " --inputs /nonexistent/in.csv", 1,
       "/nonexistent/in.csv: cannot read the inputs CSV file"},
      {"sim" + navion + " --inputs " + Bad("inputs-not-a-number.csv"), 1,
       "inputs-not-a-number.csv:2: elevator: 'abc' is not a finite number"},
      {"sim" + navion + " --inputs " + Bad("inputs-unknown-column.csv"), 1,
       "inputs-unknown-column.csv:1: unknown column 'flaps'"},
      {"sim" + navion + " --inputs " + Bad("inputs-time-decreases.csv"), 1,
       "inputs-time-decreases.csv:3: t must increase from row to row"},
      {"modes" + navion + " --perturb gamma=1", 1, "--perturb: unknown state 'gamma'"},
      {"linearize" + navion + " --axes wind", 1, "--axes: wind not in {stability,body}"},
      {"sweep" + b747 + " --altitude 0:12000:0", 1,
       "--altitude: '0:12000:0' must be VALUE or START:STOP:STEP with STEP > 0"},
      {"derivs" + navion + " --speed 0.5", 1, "condition: speed 0.5 m/s is below 1 m/s"},
      {"modes" + navion + " --load-factor 3", 2, "no trim: throttle"},
      // Closed loop: unknown signals and inputs, bad gains.
      {"loop" + b747 + " --input elevator --output chi --pid -2,-0.5,-1", 1,
       "--output: unknown signal 'chi'; legal: outputs u, w, q, theta, alpha, V, v, p, r, phi, "
       "psi, beta, nz, nz_sensor, altitude, gamma, ay"},
      {"loop" + b747 + " --input flaps --output theta --pid -2,0,0", 1,
       "--input: unknown control 'flaps'; legal: elevator, throttle, aileron, rudder"},
      {"loop" + b747 + " --input elevator --output theta --pid nan,0,0", 1,
       "--pid: gains must be finite numbers"},
      {"loop" + b747 + " --input elevator --output theta --pid -2,x", 1,
       "--pid: At least 3 required but received 2"},
      {"loop" + b747 + " --input elevator --output theta --pid -2,0,0 --actuator-lag -1", 1,
       "--actuator-lag: must be 0 (none) or in [1e-06, 10000] s"},
      // The decoupled analyses refuse a coupled trim (bank, turn, sideslip).
      {"modes" + navion + " --bank 45", 1,
       "the decoupled longitudinal/lateral analysis needs symmetric wings-level flight "
       "(straight, climb or pull-up)"},
      {"tf" + navion + " --bank 30 --input aileron --output u", 1,
       "`flightsim linearize` gives the coupled full model"},
      {"freq" + navion + " --turn-rate 3", 1, "needs symmetric wings-level flight"},
      {"loop" + navion + " --input elevator --output theta --pid 1,0,0 --sideslip 2", 1,
       "needs symmetric wings-level flight"},
      {"sweep" + b747 + " --speed 200:260:60 --bank 20", 1, "needs symmetric wings-level flight"},
      // Sizes past their bounds, counted before any cast or allocation.
      {"modes" + b747 + " --perturb alpha=2 --duration 1e9 --rate 1e3 --csv /tmp/fixa_never.csv", 1,
       "--duration/--rate: duration x rate = 1e+12 samples of the free response, more than 1e+06"},
      {"sweep" + b747 + " --speed 100:1e300:1e-300 --json", 1,
       "--speed: '100:1e300:1e-300' gives inf values, more than 250000"},
      {"sweep" + b747 + " --altitude 0:10000:5 --speed 200:260:0.1", 1,
       "--altitude x --speed/--mach: 1.2026e+06 points, more than 250000"},
      // --perturb: once per state, within a small perturbation.
      {"modes" + navion + " --perturb alpha=2,alpha=3", 1, "--perturb: 'alpha' given twice"},
      {"modes" + navion + " --perturb alpha=2 --perturb alpha=1", 1, "'alpha' given twice"},
      {"modes" + navion + " --perturb alpha=1e300", 1,
       "--perturb: alpha=1e+300 must be within +-90 deg"},
      {"modes" + navion + " --perturb q=-400", 1, "--perturb: q=-400 must be within +-360 deg/s"},
      {"modes" + navion + " --perturb u=1e6", 1, "--perturb: u=1e+06 must be within +-"},
      {"modes" + navion + " --perturb phi=inf", 1, "'phi=inf' must be NAME=NUMBER"},
      {"freq" + navion + " --wmin -1e300", 1, "--wmin: must be > 0 rad/s, got -1e+300"},
      // No solution (exit 2): a control or alpha past its limit, no convergence.
      {"trim" + navion + " --load-factor 3", 2, "no trim: throttle"},
      {"trim" + navion + " --speed 25", 2,
       "no trim: alpha 19.2347 deg is beyond aerodynamics.alpha_max 14.3239 deg"},
      {"trim" + b747 + " --bank 79", 2, "no trim: elevator"},
      {"trim " + Bad("no-pitch-control.yaml"), 2,
       "no trim: did not converge; largest scaled residual"},
  };
}

class BadInputs : public ::testing::TestWithParam<CliErrorCase> {};

TEST_P(BadInputs, OneLineOnStderrTheStatusAndNothingOnStdout) {
  const CliErrorCase& c = GetParam();
  const CliResult r = ExpectCliError(c.args, c.status, c.message);
  EXPECT_EQ(r.err.rfind("flightsim: ", 0), 0u) << r.err;
}

INSTANTIATE_TEST_SUITE_P(Table, BadInputs, ::testing::ValuesIn(Cases()));

// An aircraft file the user may not read (root reads everything: skipped there, where the
// /proc/self/mem case above covers a read that fails).
TEST(BadInputsFileSystem, UnreadableFile) {
  if (::geteuid() == 0) GTEST_SKIP() << "root can read a mode-000 file";
  const std::string path =
      ::testing::TempDir() + "flightsim_unreadable_" + std::to_string(::getpid()) + ".yaml";
  { std::ofstream(path) << "name: x\n"; }
  ASSERT_EQ(::chmod(path.c_str(), 0), 0);
  const CliResult r = RunCli("trim " + path);
  std::remove(path.c_str());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find(path + ": cannot read the aircraft file: Permission denied"),
            std::string::npos)
      << r.err;
  EXPECT_TRUE(r.out.empty());
}

// A simulation that leaves the model's validity says so (exit 2) and, being no answer, leaves
// nothing: no summary on stdout, no CSV (outputs are installed only on success; the crossing
// itself is checked at library level, Simulation.StopsWhereTheAircraftLeavesTheModelsValidity).
TEST(BadInputsSimulation, LeavingTheValidityLeavesNoOutput) {
  const std::string csv =
      ::testing::TempDir() + "flightsim_stop_" + std::to_string(::getpid()) + ".csv";
  std::remove(csv.c_str());
  const CliResult r = ExpectCliError(
      "step " + Data("navion.yaml") + " --altitude 100 --input elevator --amplitude 3 --csv " + csv,
      2, "flightsim: left the model's validity at t = ");
  EXPECT_NE(r.err.find("altitude below 0 m (ground)"), std::string::npos) << r.err;
  EXPECT_FALSE(std::ifstream(csv).good());
}

}  // namespace
}  // namespace flightsim::testing
