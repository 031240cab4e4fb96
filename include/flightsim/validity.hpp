// The region where the model means something; simulation and trim stop at its edge.
#pragma once

#include <array>
#include <cmath>
#include <optional>
#include <string>

#include "flightsim/atmosphere.hpp"
#include "flightsim/environment.hpp"
#include "flightsim/types.hpp"

namespace flightsim {

inline constexpr double kMinAirspeed = 1.0;               // m/s
inline constexpr double kMaxAbsAngle = 89.0 * kDegToRad;  // alpha, beta
inline constexpr double kMaxAbsTheta = 89.5 * kDegToRad;  // Euler singularity of eq. (2.19)

// The limits of the model's validity, in the order they are checked.
enum ValidityLimit : int { kGround = 0, kCeiling, kAirspeed, kAlphaLimit, kBetaLimit, kThetaLimit };
inline constexpr int kNumValidityLimits = 6;
inline constexpr const char* kValidityReasons[kNumValidityLimits] = {
    "altitude below 0 m (ground)",
    "altitude above 20000 m (ISA model ceiling)",
    "airspeed below 1 m/s",
    "|alpha| beyond 89 deg",
    "|beta| beyond 89 deg",
    "|theta| beyond 89.5 deg (Euler-angle singularity, notes eq. 2.19)"};

// Signed distance of the state to each limit (m, m/s, rad), positive inside. Continuous in the
// state, so a simulation finds the time it crosses a limit by root finding.
inline std::array<double, kNumValidityLimits> ValidityMargins(const StateVector<double>& x,
                                                              const Environment& env) {
  const double altitude = env.reference_altitude - x[kZ];
  const double V = x.segment<3>(kU).norm();
  const double alpha = std::atan2(x[kW], x[kU]);
  const double beta = V > 0.0 ? std::asin(x[kV] / V) : 0.0;
  return {altitude,
          kIsaCeiling - altitude,
          V - kMinAirspeed,
          kMaxAbsAngle - std::abs(alpha),
          kMaxAbsAngle - std::abs(beta),
          kMaxAbsTheta - std::abs(x[kTheta])};
}

// True when every margin is positive with at least a degree of angle to spare, decided without
// the inverse trigonometric functions (|w| < u tan 88 deg and |v| < V sin 88 deg bound |alpha|
// and |beta| by 88 deg): the common case of a simulation's samples, where ModelValidity is
// checked at every one. False says nothing.
inline bool ClearlyValid(const StateVector<double>& x, const Environment& env) {
  static const double kTan88 = std::tan(88.0 * kDegToRad), kSin88 = std::sin(88.0 * kDegToRad);
  const double altitude = env.reference_altitude - x[kZ];
  const double V = x.segment<3>(kU).norm();
  return x.allFinite() && altitude > 0.0 && altitude < kIsaCeiling && V > kMinAirspeed &&
         x[kU] > 0.0 && std::abs(x[kW]) < kTan88 * x[kU] && std::abs(x[kV]) < kSin88 * V &&
         std::abs(x[kTheta]) < kMaxAbsTheta;
}

// Returns why the state is outside the model's validity, or nothing when inside.
inline std::optional<std::string> ModelValidity(const StateVector<double>& x,
                                                const Environment& env) {
  if (ClearlyValid(x, env)) return std::nullopt;
  if (!x.allFinite()) return "the state is not finite";
  const std::array<double, kNumValidityLimits> margins = ValidityMargins(x, env);
  for (int i = 0; i < kNumValidityLimits; ++i)
    if (margins[i] < 0.0) return kValidityReasons[i];
  return std::nullopt;
}

}  // namespace flightsim
