// Aircraft built in code for model tests: every term of the model is switched on, so a test of
// the equations exercises all of them (values of a generic business jet, not a published one).
#pragma once

#include <map>
#include <string>

#include "flightsim/aircraft.hpp"
#include "flightsim/aircraft_file.hpp"

namespace flightsim::testing {

inline Aircraft BusinessJet() {
  Aircraft ac;
  ac.name = "test business jet";
  ac.mass = 9000.0;
  ac.inertia = {2.9e4, 8.0e4, 1.05e5, 1.5e3};
  ac.geometry = {34.0, 2.3, 16.0};
  ac.propulsion.engines = {{16000.0, {-3.0, -2.0, -0.5}, 0.03}, {16000.0, {-3.0, 2.0, -0.5}, 0.03}};
  ac.propulsion.density_exponent = 0.75;
  ac.propulsion.speed_exponent = -0.3;
  ac.propulsion.reference_speed = 150.0;
  ac.propulsion.angular_momentum = {250.0, 0.0, 10.0};
  Aerodynamics a;
  a.reference_mach = 0.5;
  a.CL0 = 0.2, a.CLa = 5.0, a.CLadot = 1.5, a.CLq = 4.0, a.CLde = 0.4, a.CLM = 0.1;
  a.CD0 = 0.02, a.CDa = 0.05, a.K = 0.045, a.CDde = 0.01, a.CDM = 0.02;
  a.Cm0 = 0.03, a.Cma = -0.8, a.Cmadot = -4.0, a.Cmq = -15.0, a.Cmde = -1.2, a.CmM = -0.05;
  a.CYb = -0.7, a.CYp = 0.05, a.CYr = 0.3, a.CYda = 0.01, a.CYdr = 0.15;
  a.Clb = -0.1, a.Clp = -0.45, a.Clr = 0.12, a.Clda = -0.15, a.Cldr = 0.01;
  a.Cnb = 0.12, a.Cnp = -0.03, a.Cnr = -0.16, a.Cnda = -0.005, a.Cndr = -0.08;
  ac.aerodynamics = a;
  ac.condition.altitude = 6000.0;
  ac.condition.speed = 180.0;
  return ac;
}

// A body with no aerodynamics and no thrust: rigid-body invariants hold exactly.
inline Aircraft InertBody() {
  Aircraft ac = BusinessJet();
  ac.aerodynamics = Aerodynamics{};
  for (Engine& e : ac.propulsion.engines) e.max_thrust = 0.0;
  return ac;
}

inline std::string DataFile(const std::string& name) {
  return std::string(FLIGHTSIM_DATA_DIR) + "/" + name;
}

// A bundled aircraft file of data/, loaded once per test program and kept (the tests of one
// program run on one thread; a std::map's elements never move).
inline const Aircraft& BundledAircraft(const std::string& name) {
  static std::map<std::string, Aircraft> loaded;
  auto it = loaded.find(name);
  if (it == loaded.end()) it = loaded.emplace(name, LoadAircraft(DataFile(name)).aircraft).first;
  return it->second;
}

}  // namespace flightsim::testing
