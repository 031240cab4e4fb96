// Aircraft files: every kind of bad input gives one line naming the file, the line and the key
// path; a file that cannot be read names its path.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "aircraft_file_fixtures.hpp"
#include "cli_runner.hpp"
#include "fixtures.hpp"
#include "flightsim/aircraft.hpp"
#include "flightsim/aircraft_file.hpp"
#include "flightsim/errors.hpp"

#ifndef FLIGHTSIM_DATA_DIR
#define FLIGHTSIM_DATA_DIR "data"
#endif

namespace flightsim {
namespace {

using testing::DataFile;
using testing::kAero;
using testing::kBuildUp;
using testing::kConfigured;
using testing::kDerivs;
using testing::kHead;
using testing::kProp;
using testing::Replace;

TEST(AircraftFile, MissingFile) {
  try {
    LoadAircraft("/nonexistent/dir/x.yaml");
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(
        std::string(e.what()).find("/nonexistent/dir/x.yaml: cannot read the aircraft file: "),
        std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("No such file"), std::string::npos) << e.what();
  }
}

TEST(AircraftFile, DirectoryIsNotAFile) {
  try {
    LoadAircraft(FLIGHTSIM_DATA_DIR);
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              std::string(FLIGHTSIM_DATA_DIR) + ": is a directory, expected an aircraft file");
  }
}

TEST(AircraftFile, LoadReportsThePathInMessages) {
  try {
    LoadAircraft(DataFile("does-not-exist.yaml"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("does-not-exist.yaml"), std::string::npos);
  }
}

struct BadCase {
  std::string yaml;
  std::string expected;  // substring of the message, starting with "t.yaml:LINE: PATH: "
};

const std::vector<BadCase>& BadCases() {
  static const std::vector<BadCase> cases = {
      // YAML itself
      {"name: t\nmass: [1, 2\n", "t.yaml:3:1: malformed YAML: "},
      {"name: t\n  mass: 1\n", "t.yaml:2:7: malformed YAML: "},
      {"- a\n- b\n", "t.yaml:1: (top level): expected a map"},
      {"", "t.yaml:1: (top level): the file is empty"},
      {kHead + kDerivs + "---\nname: u\n", "t.yaml:10: (top level): expected one YAML document"},
      // unknown, duplicate and missing keys
      {kHead + kDerivs + "mas: 3\n", "t.yaml:9: mas: unknown key (did you mean 'mass'?)"},
      {Replace(kHead, "mass: 1000\n", "mass: 1000\nmass: 2000\n") + kDerivs,
       "t.yaml:3: mass: duplicate key (first given at line 2)"},
      {Replace(kHead, "name: t\n", "") + kDerivs, "t.yaml:1: name: required key is missing"},
      {Replace(kHead, "mass: 1000\n", "") + kDerivs, "t.yaml:1: mass: required key is missing"},
      {Replace(kHead, "geometry: {S: 10, c: 1.5, b: 10}\n", "") + kDerivs,
       "t.yaml:1: geometry: required key is missing"},
      {kHead,
       "t.yaml:1: aerodynamics: required key is missing (a file needs aerodynamics, "
       "stability_derivatives, or both)"},
      {kHead + kProp + kAero, "t.yaml:1: condition: required key is missing"},
      // wrong types and non-finite numbers
      {Replace(kHead, "mass: 1000", "mass: heavy") + kDerivs,
       "t.yaml:2: mass: expected a number, got 'heavy'"},
      {Replace(kHead, "mass: 1000", "mass: \"1000\"") + kDerivs,
       "t.yaml:2: mass: expected a number, got string \"1000\""},
      {Replace(kHead, "mass: 1000", "mass:") + kDerivs,
       "t.yaml:2: mass: expected a number, got nothing (null)"},
      {Replace(kHead, "mass: 1000", "mass: 0x10") + kDerivs,
       "t.yaml:2: mass: expected a number, got '0x10'"},
      {Replace(kHead, "name: t", "name:") + kDerivs,
       "t.yaml:1: name: expected a string, got nothing"},
      {Replace(kHead, "mass: 1000", "mass: [1000]") + kDerivs,
       "t.yaml:2: mass: expected a number, got a list"},
      {Replace(kHead, "mass: 1000", "mass: .nan") + kDerivs,
       "t.yaml:2: mass: must be a finite number, got .nan"},
      {Replace(kHead, "mass: 1000", "mass: -.inf") + kDerivs,
       "t.yaml:2: mass: must be a finite number, got -.inf"},
      {Replace(kHead, "name: t", "name: {first: t}") + kDerivs,
       "t.yaml:1: name: expected a string, got a map"},
      {kHead + "source: [a, b]\n" + kDerivs, "t.yaml:5: source: expected a string, got a list"},
      // mass, inertia, geometry
      {Replace(kHead, "mass: 1000", "mass: -3") + kDerivs,
       "t.yaml:2: mass: must be > 0 kg, got -3"},
      {Replace(kHead, "Izz: 2500}", "}") + kDerivs,
       "t.yaml:3: inertia.Izz: required key is missing"},
      {Replace(kHead, "Ixx: 1000", "Ixx: 0") + kDerivs,
       "t.yaml:3: inertia.Ixx: must be > 0 kg m^2, got 0"},
      {Replace(kHead, "Izz: 2500", "Izz: 3500") + kDerivs,
       "t.yaml:3: inertia: not a physical mass distribution, needs Ixx + Iyy >= Izz"},
      {Replace(kHead, "Iyy: 2000", "Iyy: 4000") + kDerivs,
       "t.yaml:3: inertia: not a physical mass distribution, needs Izz + Ixx >= Iyy"},
      {Replace(kHead, "Ixx: 1000", "Ixx: 4600") + kDerivs,
       "t.yaml:3: inertia: not a physical mass distribution, needs Iyy + Izz >= Ixx"},
      {Replace(kHead, "Izz: 2500", "Izz: 2500, Ixz: 1600") + kDerivs,
       "t.yaml:3: inertia.Ixz: tensor not positive definite, needs Ixz^2 < Ixx*Izz"},
      {Replace(kHead, "Izz: 2500", "Izz: 2500, Ixy: 10") + kDerivs,
       "t.yaml:3: inertia.Ixy: unknown key (did you mean 'Ixx'?); allowed here: Ixx, Iyy, Izz, "
       "Ixz"},
      {Replace(kHead, "inertia: {Ixx: 1000, Iyy: 2000, Izz: 2500}", "inertia: [1000, 2000, 2500]") +
           kDerivs,
       "t.yaml:3: inertia: expected a map of {Ixx, Iyy, Izz, Ixz}, got a list"},
      {Replace(kHead, "S: 10", "S: 0") + kDerivs, "t.yaml:4: geometry.S: must be > 0 m^2, got 0"},
      {Replace(kHead, "c: 1.5", "c: -1.5") + kDerivs,
       "t.yaml:4: geometry.c: must be > 0 m, got -1.5"},
      {Replace(kHead, ", b: 10", "") + kDerivs, "t.yaml:4: geometry.b: required key is missing"},
      // propulsion
      {Replace(kBuildUp, "    - {max_thrust", "    {max_thrust"),
       "t.yaml:7: propulsion.engines: expected a list of engines"},
      {Replace(kBuildUp, "max_thrust: 3000", "max_thrust: -1"),
       "t.yaml:7: propulsion.engines[0].max_thrust: must be >= 0 N, got -1"},
      {Replace(kBuildUp, "position: [0, 0, 0]", "position: [0, 0]"),
       "t.yaml:7: propulsion.engines[0].position: expected a list of 3 numbers [x, y, z], got a "
       "list of 2"},
      {Replace(kBuildUp, "position: [0, 0, 0]", "position: 0"),
       "t.yaml:7: propulsion.engines[0].position: expected a list of 3 numbers"},
      {Replace(kBuildUp, "position: [0, 0, 0]", "position: [0, left, 0]"),
       "t.yaml:7: propulsion.engines[0].position[1]: expected a number, got 'left'"},
      {Replace(kBuildUp, ", position: [0, 0, 0]", ""),
       "t.yaml:7: propulsion.engines[0].position: required key is missing"},
      {Replace(kBuildUp, "position: [0, 0, 0]}", "position: [0, 0, 0], angle: 3}"),
       "t.yaml:7: propulsion.engines[0].angle: must be in (-pi/2, pi/2) rad, got 3"},
      {Replace(kBuildUp, "  engines:\n", "  speed_exponent: -1\n  engines:\n"),
       "t.yaml:5: propulsion.reference_speed: required (> 0 m/s) where speed_exponent is not 0"},
      {Replace(kBuildUp, "  engines:\n", "  reference_speed: 0\n  engines:\n"),
       "t.yaml:6: propulsion.reference_speed: must be > 0 m/s, got 0"},
      {Replace(kBuildUp, "  engines:\n", "  angular_momentum: [1, 2]\n  engines:\n"),
       "t.yaml:6: propulsion.angular_momentum: expected a list of 3 numbers"},
      {Replace(kBuildUp, "  engines:\n", "  thrust_exponent: 1\n  engines:\n"),
       "t.yaml:6: propulsion.thrust_exponent: unknown key"},
      // aerodynamics
      {Replace(kBuildUp, "CLa: 5", "CLalpha: 5"),
       "t.yaml:9: aerodynamics.lift.CLalpha: unknown key (did you mean 'CLa'?)"},
      {Replace(kBuildUp, "CLa: 5", "CLa: 5, CLa: 6"),
       "t.yaml:9: aerodynamics.lift.CLa: duplicate key (first given at line 9)"},
      {Replace(kBuildUp, "  lift:", "  lift: {CL0: 0.3}\n  lift:"),
       "t.yaml:10: aerodynamics.lift: duplicate key (first given at line 9)"},
      {Replace(kBuildUp, "  lift: {CL0: 0.3, CLa: 5}", "  lift: [0.3, 5]"),
       "t.yaml:9: aerodynamics.lift: expected a map of {CL0, CLa, CLadot, CLq, CLde, CLM}"},
      {Replace(kBuildUp, "CLa: 5", "CLa: five"),
       "t.yaml:9: aerodynamics.lift.CLa: expected a number, got 'five'"},
      {Replace(kBuildUp, "  lift:", "  alpha_max: 2\n  lift:"),
       "t.yaml:9: aerodynamics.alpha_max: must be in (0, pi/2) rad, got 2"},
      {Replace(kBuildUp, "  lift:", "  alpha_max: 0\n  lift:"),
       "t.yaml:9: aerodynamics.alpha_max: must be in (0, pi/2) rad, got 0"},
      {Replace(kBuildUp, "  lift:", "  drag: {CD0: 0.02, K: -0.04}\n  lift:"),
       "t.yaml:9: aerodynamics.drag.K: must be >= 0"},
      {Replace(kBuildUp, "CLa: 5", "CLa: 5, CLM: 0.1"),
       "t.yaml:8: aerodynamics.reference_mach: required key is missing (needed where CLM"},
      {Replace(kBuildUp, "  lift:", "  lfit: {}\n  lift:"),
       "t.yaml:9: aerodynamics.lfit: unknown key (did you mean 'lift'?)"},
      // controls
      {kBuildUp + "controls:\n  elevator: {min: 0.3, max: -0.3}\n",
       "t.yaml:12: controls.elevator: min must be < max, got min 0.3, max -0.3"},
      {kBuildUp + "controls:\n  rudder: {min: 0.5}\n",
       "t.yaml:12: controls.rudder: min must be < max, got min 0.5, max 0.5"},
      {kBuildUp + "controls:\n  throttle: {min: 0, max: 1.5}\n",
       "t.yaml:12: controls.throttle.max: must be in [0, 1], got 1.5"},
      {kBuildUp + "controls:\n  throttle: {min: -0.1}\n",
       "t.yaml:12: controls.throttle.min: must be in [0, 1], got -0.1"},
      {kBuildUp + "controls:\n  aileron: {min: -2, max: 0.3}\n",
       "t.yaml:12: controls.aileron.min: must be in (-pi/2, pi/2) rad, got -2"},
      {kBuildUp + "controls:\n  flap: {min: 0, max: 0.5}\n",
       "t.yaml:12: controls.flap: unknown key; allowed here: elevator, aileron, rudder, throttle"},
      {kBuildUp + "controls:\n  elevator: 0.3\n",
       "t.yaml:12: controls.elevator: expected a map of {min, max}, got '0.3'"},
      // flying qualities
      {kBuildUp + "flying_qualities: {class: V, category: B}\n",
       "t.yaml:11: flying_qualities.class: must be one of I, II, III, IV (MIL-F-8785C), got V"},
      {kBuildUp + "flying_qualities: {class: II, category: D}\n",
       "t.yaml:11: flying_qualities.category: must be one of A, B, C"},
      {kBuildUp + "flying_qualities: {category: B}\n",
       "t.yaml:11: flying_qualities.class: required key is missing"},
      // condition
      {Replace(kBuildUp, "speed: 50}", "speed: 50, mach: 0.2}"),
       "t.yaml:10: condition.mach: give either speed or mach, not both"},
      {Replace(kBuildUp, ", speed: 50}", "}"),
       "t.yaml:10: condition.speed: required key is missing (give speed in m/s or mach)"},
      {Replace(kBuildUp, "altitude: 1000", "altitude: 25000"),
       "t.yaml:10: condition.altitude: must be in [0, 20000] m (ISA model range), got 25000"},
      {Replace(kBuildUp, "altitude: 1000", "altitude: -10"),
       "t.yaml:10: condition.altitude: must be in [0, 20000] m"},
      {Replace(kBuildUp, "speed: 50", "speed: 0"),
       "t.yaml:10: condition.speed: must be > 0 m/s, got 0"},
      {Replace(kBuildUp, "speed: 50", "mach: -0.5"),
       "t.yaml:10: condition.mach: must be > 0, got -0.5"},
      {Replace(kBuildUp, "speed: 50", "speed: 50, density: -1"),
       "t.yaml:10: condition.density: must be > 0 kg/m^3, got -1"},
      {Replace(kBuildUp, "speed: 50", "speed: 50, gamma: 2"),
       "t.yaml:10: condition.gamma: must be in (-pi/2, pi/2) rad, got 2"},
      {Replace(kBuildUp, "speed: 50", "speed: 50, heading: 0"),
       "t.yaml:10: condition.heading: unknown key"},
      // stability derivatives
      {Replace(kHead + kDerivs, ", speed: 40", ""),
       "t.yaml:6: stability_derivatives.condition.speed: required key is missing"},
      {Replace(kHead + kDerivs, "altitude: 0", "altitude: 30000"),
       "t.yaml:6: stability_derivatives.condition.altitude: must be in [0, 20000] m"},
      {Replace(kHead + kDerivs, "speed: 40", "speed: -40"),
       "t.yaml:6: stability_derivatives.condition.speed: must be > 0 m/s, got -40"},
      {Replace(kHead + kDerivs, "speed: 40", "speed: 40, density: 0"),
       "t.yaml:6: stability_derivatives.condition.density: must be > 0 kg/m^3, got 0"},
      {Replace(kHead + kDerivs, "  CL0: 1.0\n", ""),
       "t.yaml:5: stability_derivatives.CL0: required key is missing"},
      {kHead + kDerivs + "  longitudinal: {Cxalpha: 0.2}\n",
       "t.yaml:9: stability_derivatives.longitudinal.Cxalpha: unknown key"},
      {kHead + kDerivs + "  lateral: [1, 2]\n",
       "t.yaml:9: stability_derivatives.lateral: expected a map of {Cyb,"},
      {kHead + kDerivs + "  control: {Cmde: .inf}\n",
       "t.yaml:9: stability_derivatives.control.Cmde: must be a finite number, got .inf"},
      {kHead + kDerivs + "  CD0: 0.04\n",
       "t.yaml:9: stability_derivatives.CD0: duplicate key (first given at line 8)"},
      // YAML that is not plain data (issue 15 items 16, 18): tags, control bytes, not UTF-8
      {Replace(kHead, "mass: 1000", "mass: !!str 1247.379") + kDerivs,
       "t.yaml:2: mass: explicit YAML tag '!!str' is not accepted (the format has no tags"},
      {Replace(kHead, "mass: 1000", "mass: !!float 1000") + kDerivs,
       "t.yaml:2: mass: explicit YAML tag '!!float' is not accepted"},
      {Replace(kHead, "mass: 1000", "mass: !!python/object/apply:os.system [ls]") + kDerivs,
       "t.yaml:2: mass: explicit YAML tag '!!python/object/apply:os.system' is not accepted"},
      {Replace(kHead, "name: t", "name: !local t") + kDerivs,
       "t.yaml:1: name: explicit YAML tag '!local' is not accepted"},
      {Replace(kHead, "name: t", "name: ! t") + kDerivs,
       "t.yaml:1: name: explicit YAML tag '!' is not accepted"},
      {Replace(kHead, "Ixx: 1000", "Ixx: !!int 1000") + kDerivs,
       "t.yaml:3: inertia.Ixx: explicit YAML tag '!!int' is not accepted"},
      {Replace(kHead, "name: t", std::string("name: t\0g", 9)) + kDerivs,
       "t.yaml:1:8: malformed YAML: control character \\x00 is not allowed in YAML"},
      {Replace(kHead, "name: t", "name: t\x1b[2J") + kDerivs,
       "t.yaml:1:8: malformed YAML: control character \\x1b is not allowed in YAML"},
      {Replace(kHead, "name: t", "name: \xff\xfe\x01") + kDerivs,
       "t.yaml:1:7: malformed YAML: byte \\xff is not UTF-8 text (an aircraft file is UTF-8)"},
      {Replace(kHead, "name: t", "name: \"a\\nflightsim: b\"") + kDerivs,
       "t.yaml:1: name: must be one line of printable text, got string \"a\\x0aflightsim: b\""},
      {Replace(kHead, "name: t", "name: \"a\\x9b31m\"") + kDerivs,
       "t.yaml:1: name: must be one line of printable text, got string \"a\\xc2\\x9b31m\""},
      {Replace(kHead, "mass: 1000", "mass: \"\\e[31m\"") + kDerivs,
       "t.yaml:2: mass: expected a number, got string \"\\x1b[31m\""},
      {kBuildUp + "controls:\n  elevator: {min: 0.3000000001, max: 0.3}\n",
       "t.yaml:12: controls.elevator: min must be < max, got min 0.3000000001, max 0.3"},
      {Replace(kBuildUp, "altitude: 1000", "altitude: 20000.0000001"),
       "t.yaml:10: condition.altitude: must be in [0, 20000] m (ISA model range), got "
       "20000.0000001"},
      // physical bounds (issue 15 item 2): one row per bound, the legal range in the message
      {Replace(kHead, "mass: 1000", "mass: 4e-320") + kDerivs,
       "t.yaml:2: mass: must be in [0.01, 1e+07] kg (10 g to 15x the An-225), got 4e-320"},
      {Replace(kHead, "mass: 1000", "mass: 1e300") + kDerivs,
       "t.yaml:2: mass: must be in [0.01, 1e+07] kg (10 g to 15x the An-225), got 1e300"},
      {Replace(kHead, "Iyy: 2000", "Iyy: 1e300") + kDerivs,
       "t.yaml:3: inertia.Iyy: must be in [1e-07, 1e+10] kg m^2 (10 g micro air vehicle to 100x "
       "a 747), got 1e300"},
      {Replace(kHead, "S: 10", "S: 1e300") + kDerivs,
       "t.yaml:4: geometry.S: must be in [0.001, 10000] m^2 (10 g MAV to 10x the An-225), got "
       "1e300"},
      {Replace(kHead, "c: 1.5", "c: 1e300") + kDerivs,
       "t.yaml:4: geometry.c: must be in [0.001, 100] m (the 747's is 8.3 m), got 1e300"},
      {Replace(kHead, "b: 10", "b: 1e-300") + kDerivs,
       "t.yaml:4: geometry.b: must be in [0.01, 1000] m (the An-225's is 88 m), got 1e-300"},
      {Replace(kBuildUp, "  engines:\n", "  density_exponent: 1e300\n  engines:\n"),
       "t.yaml:6: propulsion.density_exponent: must be in [0, 2] (about 0.7 for a jet, 1 for a "
       "piston engine), got 1e300"},
      {Replace(kBuildUp, "  engines:\n", "  speed_exponent: 5\n  engines:\n"),
       "t.yaml:6: propulsion.speed_exponent: must be in [-2, 2] (0 constant thrust, -1 constant "
       "power), got 5"},
      {Replace(kBuildUp, "  engines:\n", "  reference_speed: 1e6\n  engines:\n"),
       "t.yaml:6: propulsion.reference_speed: must be in [0.5, 1000] m/s (from a hovering micro "
       "air vehicle to Mach 3), got 1e6"},
      {Replace(kBuildUp, "  engines:\n", "  angular_momentum: [1e300, 0, 0]\n  engines:\n"),
       "t.yaml:6: propulsion.angular_momentum[0]: must be in [-1e+07, 1e+07] kg m^2/s (a 747's "
       "four rotors hold about 1e5), got 1e300"},
      {Replace(kBuildUp, "max_thrust: 3000", "max_thrust: 1e300"),
       "t.yaml:7: propulsion.engines[0].max_thrust: must be in [0, 1e+07] N (the largest engine "
       "gives 5e5 N), got 1e300"},
      {Replace(kBuildUp, "position: [0, 0, 0]", "position: [0, 0, 1e300]"),
       "t.yaml:7: propulsion.engines[0].position[2]: must be in [-1000, 1000] m (on the "
       "airframe), got 1e300"},
      {Replace(kBuildUp, "  lift:", "  reference_mach: 50\n  lift:"),
       "t.yaml:9: aerodynamics.reference_mach: must be in [0, 5] (the Mach terms are linear), got "
       "50"},
      {Replace(kBuildUp, "CLa: 5", "CLa: 1e300"),
       "t.yaml:9: aerodynamics.lift.CLa: must be in [-1000, 1000] (coefficients of real aircraft "
       "are below 100), got 1e300"},
      {Replace(kBuildUp, "speed: 50", "speed: 1e300"),
       "t.yaml:10: condition.speed: must be in [0.5, 1000] m/s (from a hovering micro air vehicle "
       "to Mach 3), got 1e300"},
      {Replace(kBuildUp, "speed: 50", "mach: 50"),
       "t.yaml:10: condition.mach: must be in [0.001, 3] (0.3 m/s to Mach 3), got 50"},
      {Replace(kBuildUp, "speed: 50", "speed: 50, density: 1e300"),
       "t.yaml:10: condition.density: must be in [0.01, 2] kg/m^3 (ISA: 0.089 at 20 km, 1.225 at "
       "sea level), got 1e300"},
      {Replace(kHead + kDerivs, "speed: 40", "speed: 40, density: 1e-5"),
       "t.yaml:6: stability_derivatives.condition.density: must be in [0.01, 2] kg/m^3"},
      {Replace(kHead + kDerivs, "speed: 40", "speed: 4000"),
       "t.yaml:6: stability_derivatives.condition.speed: must be in [0.5, 1000] m/s"},
      {Replace(kHead + kDerivs, "CL0: 1.0", "CL0: 1e300"),
       "t.yaml:7: stability_derivatives.CL0: must be in [-1000, 1000]"},
      {Replace(kConfigured, "a_wb: 4.5", "a_wb: 1e300"),
       "t.yaml:13: configuration.wing_body.a_wb: must be in [0.001, 20] 1/rad (thin-aerofoil "
       "theory gives 2 pi = 6.28), got 1e300"},
      {Replace(kConfigured, "S_t: 2", "S_t: 1e300"),
       "t.yaml:14: configuration.horizontal_tail.S_t: must be in [0.0001, 10000] m^2 (from a "
       "micro air vehicle to 10x the An-225), got 1e300"},
      {Replace(kConfigured, "l_t: 4", "l_t: 1e300"),
       "t.yaml:14: configuration.horizontal_tail.l_t: must be in [0.001, 1000] m (on the "
       "airframe), got 1e300"},
      {Replace(kConfigured, "a_t: 3.5", "a_t: 1e-300"),
       "t.yaml:14: configuration.horizontal_tail.a_t: must be in [0.001, 20] 1/rad"},
      {Replace(kConfigured, "S_f: 1.5", "S_f: 1e300"),
       "t.yaml:15: configuration.vertical_tail.S_f: must be in [0.0001, 10000] m^2"},
      {Replace(kConfigured, "l_f: 4", "l_f: 1e300"),
       "t.yaml:15: configuration.vertical_tail.l_f: must be in [0.001, 1000] m"},
      {Replace(kConfigured, "z_f: 1", "z_f: -1e300"),
       "t.yaml:15: configuration.vertical_tail.z_f: must be in [-1000, 1000] m (on the airframe), "
       "got -1e300"},
      {Replace(kConfigured, "a_f: 3", "a_f: 1e300"),
       "t.yaml:15: configuration.vertical_tail.a_f: must be in [0.001, 20] 1/rad"},
      {Replace(kConfigured, "a_f: 3}", "a_f: 3, dsigma_dbeta: -1e300}"),
       "t.yaml:15: configuration.vertical_tail.dsigma_dbeta: must be in [-1000, 1000]"},
      {Replace(kConfigured, "CTu: -0.1", "CTu: 1e300"),
       "t.yaml:16: configuration.propulsion.CTu: must be in [-1000, 1000] (coefficients of real "
       "aircraft are below 100), got 1e300"},
  };
  return cases;
}

class BadAircraftFile : public ::testing::TestWithParam<BadCase> {};

TEST_P(BadAircraftFile, OneLineNamingFileLineAndKey) {
  const BadCase& c = GetParam();
  try {
    ParseAircraft(c.yaml, "t.yaml");
    FAIL() << "accepted:\n" << c.yaml;
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(c.expected), std::string::npos)
        << "message:  " << message << "\nexpected: " << c.expected << "\nfile:\n"
        << c.yaml;
    EXPECT_EQ(message.rfind("t.yaml:", 0), 0u) << message;  // starts with the file
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

INSTANTIATE_TEST_SUITE_P(Table, BadAircraftFile, ::testing::ValuesIn(BadCases()));

// Roskam's Learjet 24 (Airplane Flight Dynamics, Appendix B: Ixx 28,000, Iyy 18,800, Izz
// 47,000 slug ft^2, converted with 1.355818 kg m^2 per slug ft^2) breaks Ixx + Iyy >= Izz by
// (47000 - 46800)/47000 = 0.43 % (0.4254 % after the rounding of the conversion), rounding of the
// published values: accepted with a warning that names the inequality and the margin (issue 12 item
// 2).
TEST(AircraftFile, LearjetInertiaRoundedPastTheTriangleInequalityIsAWarning) {
  const std::string learjet = "inertia: {Ixx: 37962.9, Iyy: 25489.4, Izz: 63723.4}";
  const LoadedAircraft loaded = ParseAircraft(
      Replace(kHead, "inertia: {Ixx: 1000, Iyy: 2000, Izz: 2500}", learjet) + kDerivs, "t.yaml");
  EXPECT_DOUBLE_EQ(loaded.aircraft.inertia.Izz, 63723.4);
  ASSERT_EQ(loaded.warnings.size(), 1u);
  const std::string& w = loaded.warnings[0];
  EXPECT_EQ(w.rfind("t.yaml:3: inertia: Ixx + Iyy >= Izz is broken by 0.4254", 0), 0u) << w;
  EXPECT_NE(w.find("37962.9 + 25489.4 < 63723.4"), std::string::npos) << w;
  EXPECT_EQ(w.find('\n'), std::string::npos) << w;
}

// Beyond 1 % it is the error as before: Izz 64,400 breaks it by 1.4 %.
TEST(AircraftFile, InertiaPastOnePercentIsStillAnError) {
  const std::string text = Replace(kHead, "inertia: {Ixx: 1000, Iyy: 2000, Izz: 2500}",
                                   "inertia: {Ixx: 37962.9, Iyy: 25489.4, Izz: 64400}") +
                           kDerivs;
  try {
    ParseAircraft(text, "t.yaml");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("t.yaml:3: inertia: not a physical mass distribution, "
                                         "needs Ixx + Iyy >= Izz, got 37962.9 + 25489.4 < 64400"),
              std::string::npos)
        << e.what();
  }
}
}  // namespace
}  // namespace flightsim
