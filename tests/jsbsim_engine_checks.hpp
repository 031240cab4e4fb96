// What the JSBSim engine tests share (propulsion, supercharger, turboprop): JSBSim's English
// units, its printed air data as EngineConditions, the one-line error of a propulsion block,
// and an engine's thrust through a ceres::Jet against central differences.
#pragma once

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "../src/jsbsim_propulsion_read.hpp"
#include "../src/xml_tree.hpp"
#include "flightsim/errors.hpp"
#include "flightsim/jsbsim_propulsion.hpp"

namespace flightsim::jsbsim::testing {

inline constexpr double kLbf = 4.4482216152605;  // N, exact (NIST SP 811 B.8)
inline constexpr double kFt = 0.3048;            // m, exact
inline constexpr double kPsf = kLbf / (kFt * kFt);
inline constexpr double kSlugFt3 = kLbf / kFt / (kFt * kFt * kFt);

// The conditions of a state JSBSim printed in its units (psf, R, slug/ft^3, ft/s), still air
// along body x at u; the density altitude 0 (a turbine's tables read it: set it where needed).
inline EngineConditions<double> ConditionsFromJsbsim(double mach, double p_psf, double t_r,
                                                     double rho_slugft3, double a_fps,
                                                     double u_fps) {
  return {mach,
          0.0,
          p_psf * kPsf,
          t_r / 1.8,
          rho_slugft3 * kSlugFt3,
          a_fps * kFt,
          Vector3<double>(u_fps * kFt, 0, 0),
          Vector3<double>::Zero()};
}

// A turbine's thrust reads Mach and the density altitude only; the rest are placeholders (the
// ISA's sea level).
inline EngineConditions<double> TurbineAir(double mach, double density_altitude_ft) {
  return {mach,
          density_altitude_ft * kFt,
          101325.0,
          288.15,
          1.225,
          340.3,
          Vector3<double>(mach * 340.3, 0, 0),
          Vector3<double>::Zero()};
}

// The error ReadPropulsion gives for the <propulsion> text (of the made-up `file`), checked to be
// one line; a failure of the test where it reads without one.
inline std::string PropulsionErrorOf(const std::string& propulsion,
                                     const std::string& file = "/nowhere/t.xml") {
  try {
    ReadPropulsion(*xml::ReadTree(propulsion, file), file);
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    return what;
  }
  ADD_FAILURE() << "no error for " << propulsion;
  return "";
}

// The still air an engine is checked in (SI): Mach, altitude, pressure, temperature, density
// and speed of sound, as EngineConditions takes them.
struct EngineAirPoint {
  double mach, altitude, pressure, temperature, density, speed_of_sound;
};

// The balance of a propeller is solved in double and carried to the Jet by one Newton step (a
// turbine's thrust is a formula): the Jet's derivatives of the thrust with the throttle and the
// forward speed u must be the implicit ones. Against central differences of the double thrust,
// steps 1e-6 in throttle and 1e-4 m/s in speed (their truncation and rounding are well below the
// 1e-6 relative tolerance); the Jet's value is the double's to 1e-9. The throttle must move the
// thrust (a zero derivative would pass against a flat difference: the check could not fail).
inline void ExpectJetDerivativesMatch(const Engine& e, const EngineAirPoint& air, double throttle,
                                      double u, const std::string& label) {
  using J = ceres::Jet<double, 2>;
  const auto conditions = [&air](auto speed) {
    using S = decltype(speed);
    return EngineConditions<S>{S(air.mach),
                               S(air.altitude),
                               S(air.pressure),
                               S(air.temperature),
                               S(air.density),
                               S(air.speed_of_sound),
                               Vector3<S>(speed, S(0), S(0)),
                               Vector3<S>::Zero()};
  };
  const Vector3<double> cg = Vector3<double>::Zero();
  const J t = EngineAt(e, conditions(J(u, 1)), J(throttle, 0), cg).thrust;
  const auto f = [&](double th, double uu) { return EngineAt(e, conditions(uu), th, cg).thrust; };
  const double d_throttle = (f(throttle + 1e-6, u) - f(throttle - 1e-6, u)) / 2e-6;
  const double d_u = (f(throttle, u + 1e-4) - f(throttle, u - 1e-4)) / 2e-4;
  EXPECT_NEAR(t.a, f(throttle, u), 1e-9 * std::fabs(t.a)) << label;
  EXPECT_NEAR(t.v[0], d_throttle, 1e-6 * std::fabs(d_throttle)) << label;
  EXPECT_NEAR(t.v[1], d_u, 1e-6 * std::fabs(d_u)) << label;
  EXPECT_NE(t.v[0], 0.0) << label;
}

}  // namespace flightsim::jsbsim::testing
