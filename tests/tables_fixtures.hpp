// Aircraft files with `aerodynamics.tables` built in the tests: the Navion of data/navion.yaml
// with its aerodynamics replaced, and a way to evaluate a loaded set's coefficients directly.
#pragma once

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "fixtures.hpp"
#include "flightsim/aircraft_file.hpp"
#include "flightsim/dynamics.hpp"

namespace flightsim::testing {

inline std::string FileText(const std::string& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// data/navion-tables.yaml with its `aerodynamics` block replaced by `aerodynamics` (the text of
// the block, from its `aerodynamics:` line).
inline std::string NavionWithAerodynamics(const std::string& aerodynamics) {
  const std::string text = FileText(DataFile("navion-tables.yaml"));
  const std::size_t begin = text.find("aerodynamics:");
  const std::size_t end = text.find("flying_qualities:");
  EXPECT_NE(begin, std::string::npos);
  EXPECT_NE(end, std::string::npos);
  return text.substr(0, begin) + aerodynamics + text.substr(end);
}

// One CL table over alpha on [0, 0.1, 0.3] with values [1, 3, 4] (slopes 20, then 5) and a
// 2-D Cm table over alpha and elevator; every other coefficient 0.
inline std::string SmallTables(const std::string& rule) {
  return "aerodynamics:\n"
         "  tables:\n"
         "    axes: stability\n"
         "    CL:\n"
         "      - breakpoints: { alpha: [0.0, 0.1, 0.3] }\n"
         "        values: [1.0, 3.0, 4.0]\n"
         "        extrapolate: " +
         rule +
         "\n"
         "    CD: [{ breakpoints: { alpha: [0, 1] }, values: [0.05, 0.05] }]\n"
         "    CY: [{ breakpoints: { beta: [0, 1] }, values: [0, 0] }]\n"
         "    Cl: [{ breakpoints: { beta: [0, 1] }, values: [0, 0] }]\n"
         "    Cm:\n"
         "      - breakpoints: { alpha: [0.0, 0.2], elevator: [-0.2, 0.0, 0.2] }\n"
         "        values: [1, 2, 3, 5, 7, 9]\n"
         "    Cn: [{ breakpoints: { beta: [0, 1] }, values: [0, 0] }]\n";
}

inline Aircraft ParseTables(const std::string& text) {
  return ParseAircraft(text, "tables.yaml").aircraft;
}

// A number as YAML text that reads back as the same double.
inline std::string Exact(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

inline std::string List(const std::vector<double>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + Exact(v[i]);
  return s + "]";
}

// The aerodynamic coefficients of `ac` at alpha, beta, controls (elevator, aileron, rudder),
// body rates w_B and alphadot, at 100 m/s and 1000 m.
inline AeroCoefficients<double> CoefficientsAt(const Aircraft& ac, double alpha, double beta,
                                               const Eigen::Vector3d& controls,
                                               const Eigen::Vector3d& w_B = Eigen::Vector3d::Zero(),
                                               double alphadot = 0.0) {
  const double V = 100.0;
  const Vector3<double> v_B(V * std::cos(alpha) * std::cos(beta), V * std::sin(beta),
                            V * std::sin(alpha) * std::cos(beta));
  Environment env;
  const AirData<double> air = ComputeAirData(v_B, 1000.0, env);
  ControlVector<double> u;
  u << controls.x(), controls.y(), controls.z(), 0.5;
  AeroInputs<double> in = ComputeAeroInputs(ac.geometry, air, w_B, u);
  in.alphadot_hat = alphadot * ac.geometry.c / (2.0 * V);
  // Level, heading north (the attitude only a JSBSim model reads).
  const EarthKinematics<double> level{0.0, 0.0, 0.0, v_B};
  return AeroCoefficientsAt(ac, air, IsaAmbientAir(1000.0, env), level, w_B, in);
}

}  // namespace flightsim::testing
