// Aircraft files: the defaults of minimal files, the configured build-up, the control limits,
// and the warnings.
#include <gtest/gtest.h>

#include <string>

#include "aircraft_file_fixtures.hpp"
#include "flightsim/aircraft.hpp"
#include "flightsim/aircraft_file.hpp"
#include "flightsim/errors.hpp"

namespace flightsim {
namespace {

using testing::kAero;
using testing::kBuildUp;
using testing::kConfigured;
using testing::kDerivs;
using testing::kHead;
using testing::kProp;

TEST(AircraftFile, MinimalFilesAndDefaults) {
  const LoadedAircraft loaded = ParseAircraft(kHead + kDerivs, "t.yaml");
  EXPECT_TRUE(loaded.warnings.empty());
  const Aircraft& sd = loaded.aircraft;
  EXPECT_DOUBLE_EQ(sd.inertia.Ixz, 0.0);
  EXPECT_DOUBLE_EQ(sd.stability_derivatives->theta0, 0.0);
  EXPECT_FALSE(sd.stability_derivatives->density.has_value());
  EXPECT_DOUBLE_EQ(sd.stability_derivatives->Cma, 0.0);
  EXPECT_TRUE(sd.source.empty());
  EXPECT_FALSE(sd.flying_qualities.has_value());

  const Aircraft b = ParseAircraft(kBuildUp, "t.yaml").aircraft;
  EXPECT_DOUBLE_EQ(b.aerodynamics->CLa, 5.0);
  EXPECT_DOUBLE_EQ(b.aerodynamics->Cmq, 0.0);
  EXPECT_FALSE(b.aerodynamics->alpha_max.has_value());
  EXPECT_DOUBLE_EQ(b.propulsion.engines[0].angle, 0.0);
  EXPECT_DOUBLE_EQ(b.controls.elevator.max, 0.35);
  EXPECT_DOUBLE_EQ(b.controls.throttle.min, 0.0);
  EXPECT_DOUBLE_EQ(*b.condition.speed, 50.0);
  EXPECT_DOUBLE_EQ(b.condition.gamma, 0.0);
}

// The configuration fixture of the bound rows below loads as it is.
TEST(AircraftFile, ConfiguredFixtureLoads) {
  const Aircraft ac = ParseAircraft(kConfigured, "t.yaml").aircraft;
  ASSERT_TRUE(ac.configuration.has_value());
  EXPECT_DOUBLE_EQ(ac.configuration->horizontal_tail.a_t, 3.5);
  ASSERT_TRUE(ac.configuration->vertical_tail.has_value());
  EXPECT_DOUBLE_EQ(ac.configuration->vertical_tail->z_f, 1.0);
  EXPECT_DOUBLE_EQ(*ac.configuration->propulsion.CTu, -0.1);
}

TEST(AircraftFile, ControlLimitsAndMachAndAngularMomentum) {
  const Aircraft ac = ParseAircraft(kHead + kProp +
                                        "  angular_momentum: [120, 0, 0]\n"
                                        "  speed_exponent: -1\n"
                                        "  reference_speed: 60\n" +
                                        kAero +
                                        "controls:\n"
                                        "  elevator: {min: -0.4, max: 0.3}\n"
                                        "  throttle: {max: 0.9}\n"
                                        "condition: {altitude: 0, mach: 0.2, gamma: 0.05}\n",
                                    "t.yaml")
                          .aircraft;
  EXPECT_DOUBLE_EQ(ac.propulsion.angular_momentum.x(), 120.0);
  EXPECT_DOUBLE_EQ(ac.propulsion.reference_speed, 60.0);
  EXPECT_DOUBLE_EQ(ac.controls.elevator.min, -0.4);
  EXPECT_DOUBLE_EQ(ac.controls.elevator.max, 0.3);
  EXPECT_DOUBLE_EQ(ac.controls.throttle.min, 0.0);
  EXPECT_DOUBLE_EQ(ac.controls.throttle.max, 0.9);
  EXPECT_DOUBLE_EQ(ac.controls.rudder.max, 0.5);
  EXPECT_FALSE(ac.condition.speed.has_value());
  EXPECT_DOUBLE_EQ(*ac.condition.mach, 0.2);
  EXPECT_DOUBLE_EQ(ac.condition.gamma, 0.05);
}

TEST(AircraftFile, WarnsWhenCl0IsNotTheWeightCoefficient) {
  std::string text = kHead + kDerivs;
  text.replace(text.find("CL0: 1.0"), 8, "CL0: 0.9");
  const LoadedAircraft loaded = ParseAircraft(text, "t.yaml");
  ASSERT_EQ(loaded.warnings.size(), 1u);
  const std::string& w = loaded.warnings[0];
  EXPECT_NE(w.find("t.yaml:7:"), std::string::npos) << w;
  EXPECT_NE(w.find("stability_derivatives.CL0"), std::string::npos) << w;
  EXPECT_NE(w.find("0.9"), std::string::npos) << w;
  EXPECT_NE(w.find("1.00068"), std::string::npos) << w;  // Cw0
  EXPECT_EQ(w.find('\n'), std::string::npos);
}

TEST(AircraftFile, NoWarningWithinOnePercent) {
  std::string text = kHead + kDerivs;
  text.replace(text.find("CL0: 1.0"), 8, "CL0: 0.995");
  EXPECT_TRUE(ParseAircraft(text, "t.yaml").warnings.empty());
}
}  // namespace
}  // namespace flightsim
