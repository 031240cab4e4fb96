// The model's validity region (validity.hpp): ClearlyValid, ModelValidity's shortcut without the
// inverse trigonometric functions, never says a state is valid that a margin puts outside, and
// says so for the ordinary states of flight.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>
#include <random>
#include <string>

#include "flightsim/validity.hpp"

namespace flightsim {
namespace {

StateVector<double> Cruise() {
  StateVector<double> x = StateVector<double>::Zero();
  x[kU] = 235.9;
  x[kW] = 3.4;
  x[kTheta] = 0.0144;
  return x;
}

TEST(Validity, ClearlyValidIsTheMarginsWithADegreeToSpare) {
  Environment env;
  env.reference_altitude = 12192.0;
  EXPECT_TRUE(ClearlyValid(Cruise(), env));
  // States spread over every limit and past it: 200 m around the ground and the ceiling,
  // airspeeds 0-3 m/s and 50-300 m/s, every direction of the velocity, theta to +-95 deg.
  std::mt19937_64 rng(14);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const double kDegree = kDegToRad;
  int clearly = 0, inside = 0;
  for (int n = 0; n < 200000; ++n) {
    StateVector<double> x = StateVector<double>::Zero();
    env.reference_altitude = n % 2 == 0 ? 100.0 : kIsaCeiling - 100.0;
    x[kZ] = 200.0 * unit(rng);
    const double speed = n % 3 == 0 ? 1.5 * (1.0 + unit(rng)) : 175.0 + 125.0 * unit(rng);
    Eigen::Vector3d direction(unit(rng), unit(rng), unit(rng));
    if (n % 5 == 0) direction = Eigen::Vector3d(std::cos(89.0 * kDegree), 0.0, 1.0);
    x.segment<3>(kU) = speed * direction.normalized();
    x[kTheta] = 95.0 * kDegree * unit(rng);
    const std::array<double, kNumValidityLimits> m = ValidityMargins(x, env);
    const bool valid = ModelValidity(x, env) == std::nullopt;
    inside += valid;
    if (!ClearlyValid(x, env)) continue;
    ++clearly;
    EXPECT_TRUE(valid);
    EXPECT_GT(m[kGround], 0.0);
    EXPECT_GT(m[kCeiling], 0.0);
    EXPECT_GT(m[kAirspeed], 0.0);
    // A degree less the roundings of tan 88 deg, sin 88 deg and the products (~1e-16 rad).
    EXPECT_GE(m[kAlphaLimit], 0.999 * kDegree);
    EXPECT_GE(m[kBetaLimit], 0.999 * kDegree);
    EXPECT_GT(m[kThetaLimit], 0.0);
  }
  // Both sides were drawn: the shortcut takes most valid states, not all of them.
  EXPECT_GT(clearly, 1000);
  EXPECT_GT(inside, clearly);
  EXPECT_LT(inside, 200000);
}

TEST(Validity, ANonFiniteStateIsNeverValid) {
  StateVector<double> x = Cruise();
  x[kQ] = std::numeric_limits<double>::quiet_NaN();
  Environment env;
  env.reference_altitude = 12192.0;
  EXPECT_FALSE(ClearlyValid(x, env));
  EXPECT_EQ(ModelValidity(x, env), std::optional<std::string>("the state is not finite"));
}

}  // namespace
}  // namespace flightsim
