// Aircraft files: the bundled aircraft load with the published numbers in the right fields.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "aircraft_file_fixtures.hpp"
#include "fixtures.hpp"
#include "flightsim/aircraft.hpp"
#include "flightsim/aircraft_file.hpp"
#include "flightsim/errors.hpp"

namespace flightsim {
namespace {

using testing::DataFile;

TEST(AircraftFile, EveryBundledFileLoads) {
  for (const char* name :
       {"b747-derivatives.yaml", "b747-cruise.yaml", "navion.yaml", "cessna172.yaml"}) {
    SCOPED_TRACE(name);
    LoadedAircraft loaded;
    ASSERT_NO_THROW(loaded = LoadAircraft(DataFile(name)));
    const Aircraft& ac = loaded.aircraft;
    EXPECT_FALSE(ac.name.empty());
    EXPECT_FALSE(ac.source.empty());
    EXPECT_TRUE(loaded.warnings.empty())
        << (loaded.warnings.empty() ? "" : loaded.warnings.front());
    EXPECT_TRUE(ac.condition.speed.has_value() || ac.condition.mach.has_value());
    EXPECT_TRUE(ac.flying_qualities.has_value());
  }
}

TEST(AircraftFile, B747DerivativesValues) {
  const Aircraft ac = LoadAircraft(DataFile("b747-derivatives.yaml")).aircraft;
  // mass = W/g, Etkin's W = 2.83176e6 N.
  EXPECT_NEAR(ac.mass, 2.83176e6 / 9.80665, 0.01);
  EXPECT_DOUBLE_EQ(ac.inertia.Ixx, 0.247e8);
  EXPECT_DOUBLE_EQ(ac.inertia.Iyy, 0.449e8);
  EXPECT_DOUBLE_EQ(ac.inertia.Izz, 0.673e8);
  EXPECT_DOUBLE_EQ(ac.inertia.Ixz, -0.212e7);
  EXPECT_DOUBLE_EQ(ac.inertia.Tensor()(0, 2), 0.212e7);  // I_B(0,2) = -Ixz
  EXPECT_DOUBLE_EQ(ac.geometry.S, 511.0);
  EXPECT_DOUBLE_EQ(ac.geometry.c, 8.324);
  EXPECT_DOUBLE_EQ(ac.geometry.b, 59.64);
  EXPECT_FALSE(ac.aerodynamics.has_value());
  ASSERT_TRUE(ac.stability_derivatives.has_value());
  const StabilityDerivatives& sd = *ac.stability_derivatives;
  EXPECT_DOUBLE_EQ(sd.altitude, 12192.0);
  EXPECT_DOUBLE_EQ(sd.speed, 235.9);
  ASSERT_TRUE(sd.density.has_value());
  EXPECT_DOUBLE_EQ(*sd.density, 0.3045);
  EXPECT_DOUBLE_EQ(sd.CL0, 0.654);
  EXPECT_DOUBLE_EQ(sd.CD0, 0.043);
  EXPECT_DOUBLE_EQ(sd.Cxu, -0.108);
  EXPECT_DOUBLE_EQ(sd.Cza, -4.920);
  EXPECT_DOUBLE_EQ(sd.Czadot, 5.896);
  EXPECT_DOUBLE_EQ(sd.Cmq, -23.92);
  EXPECT_DOUBLE_EQ(sd.Cnp, -0.04073);
  EXPECT_DOUBLE_EQ(sd.Cxde, -3.818e-6);
  EXPECT_DOUBLE_EQ(sd.Clda, -1.368e-2);
  EXPECT_DOUBLE_EQ(sd.Cndr, -0.1257);
  // The default condition comes from the derivatives' reference condition.
  EXPECT_DOUBLE_EQ(ac.condition.altitude, 12192.0);
  ASSERT_TRUE(ac.condition.speed.has_value());
  EXPECT_DOUBLE_EQ(*ac.condition.speed, 235.9);
  EXPECT_FALSE(ac.condition.mach.has_value());
  ASSERT_TRUE(ac.condition.density.has_value());
  EXPECT_DOUBLE_EQ(*ac.condition.density, 0.3045);
  ASSERT_TRUE(ac.flying_qualities.has_value());
  EXPECT_EQ(ac.flying_qualities->aircraft_class, 3);
  EXPECT_EQ(ac.flying_qualities->category, 'B');
}

TEST(AircraftFile, B747CruiseIsTheSameAircraftAsTheDerivatives) {
  const Aircraft build = LoadAircraft(DataFile("b747-cruise.yaml")).aircraft;
  const Aircraft deriv = LoadAircraft(DataFile("b747-derivatives.yaml")).aircraft;
  ASSERT_TRUE(build.aerodynamics.has_value());
  const Aerodynamics& a = *build.aerodynamics;
  const StabilityDerivatives& d = *deriv.stability_derivatives;
  EXPECT_DOUBLE_EQ(build.mass, deriv.mass);
  EXPECT_DOUBLE_EQ(build.inertia.Ixz, deriv.inertia.Ixz);
  // Conversions of shared/reference/aircraft-data.md, to the digits written in the file.
  const double mach = 235.9 / std::sqrt(1.4 * 287.05287 * 216.65);
  EXPECT_NEAR(a.reference_mach, mach, 1e-6);
  EXPECT_NEAR(a.CLa, -d.Cza - d.CD0, 1e-12);
  EXPECT_NEAR(a.CDa, d.CL0 - d.Cxa, 1e-12);
  EXPECT_NEAR(a.CLq, -d.Czq, 1e-12);
  EXPECT_NEAR(a.CLadot, -d.Czadot, 1e-12);
  EXPECT_NEAR(a.CLde, -d.Czde, 1e-12);
  EXPECT_NEAR(a.CDde, -d.Cxde, 1e-12);
  EXPECT_NEAR(a.CLM, -d.Czu / mach, 1e-5);
  EXPECT_NEAR(a.CDM, (-d.Cxu - 2 * d.CD0) / mach, 1e-5);
  EXPECT_NEAR(a.CmM, d.Cmu / mach, 1e-5);
  EXPECT_DOUBLE_EQ(a.Cma, d.Cma);
  EXPECT_DOUBLE_EQ(a.Cmadot, d.Cmadot);
  EXPECT_DOUBLE_EQ(a.Cmq, d.Cmq);
  EXPECT_DOUBLE_EQ(a.Cmde, d.Cmde);
  EXPECT_DOUBLE_EQ(a.Clb, d.Clb);
  EXPECT_DOUBLE_EQ(a.Cnr, d.Cnr);
  EXPECT_DOUBLE_EQ(a.Cnda, d.Cnda);
  EXPECT_DOUBLE_EQ(a.CYdr, d.Cydr);
  ASSERT_TRUE(a.alpha_max.has_value());
  EXPECT_DOUBLE_EQ(*a.alpha_max, 0.3);
  ASSERT_EQ(build.propulsion.engines.size(), 4u);
  double sum_y = 0;
  for (const Engine& e : build.propulsion.engines) {
    EXPECT_DOUBLE_EQ(e.max_thrust, 200000.0);
    EXPECT_DOUBLE_EQ(e.position.z(), 0.0);  // thrust through the CG height: Cmdp = 0
    sum_y += e.position.y();
  }
  EXPECT_DOUBLE_EQ(sum_y, 0.0);  // symmetric
  EXPECT_DOUBLE_EQ(build.propulsion.density_exponent, 0.75);
  EXPECT_DOUBLE_EQ(build.propulsion.speed_exponent, 0.0);
  ASSERT_TRUE(build.condition.speed.has_value());
  EXPECT_DOUBLE_EQ(*build.condition.speed, 235.9);
  EXPECT_DOUBLE_EQ(*build.condition.density, 0.3045);
}

TEST(AircraftFile, NavionInSiUnits) {
  const Aircraft ac = LoadAircraft(DataFile("navion.yaml")).aircraft;
  EXPECT_NEAR(ac.mass * 9.80665, 2750 * 4.448222, 0.01);  // N
  EXPECT_NEAR(ac.inertia.Ixx, 1048 * 1.355818, 1e-3);     // kg m^2
  EXPECT_NEAR(ac.inertia.Iyy, 3000 * 1.355818, 1e-3);
  EXPECT_NEAR(ac.inertia.Izz, 3530 * 1.355818, 1e-3);
  EXPECT_DOUBLE_EQ(ac.inertia.Ixz, 0.0);
  EXPECT_NEAR(ac.geometry.S, 184 * 0.3048 * 0.3048, 1e-5);  // m^2
  EXPECT_NEAR(ac.geometry.c, 5.7 * 0.3048, 1e-6);           // m
  EXPECT_NEAR(ac.geometry.b, 33.4 * 0.3048, 1e-6);
  EXPECT_NEAR(*ac.condition.density, 0.002378 * 515.379, 1e-6);  // kg/m^3
  EXPECT_DOUBLE_EQ(*ac.condition.speed, 53.64);
  const Aerodynamics& a = *ac.aerodynamics;
  EXPECT_DOUBLE_EQ(a.CL0, 0.41);
  EXPECT_DOUBLE_EQ(a.CLa, 4.44);
  EXPECT_DOUBLE_EQ(a.CDa, 0.33);
  EXPECT_DOUBLE_EQ(a.Cmadot, -4.36);
  EXPECT_DOUBLE_EQ(a.Clda, -0.134);  // notes' aileron convention
  EXPECT_DOUBLE_EQ(a.Cnda, 0.0035);  // adverse yaw
  EXPECT_DOUBLE_EQ(a.CLM, 0.0);      // absent derivative defaults to zero
  EXPECT_DOUBLE_EQ(ac.propulsion.speed_exponent, -1.0);
  EXPECT_DOUBLE_EQ(ac.propulsion.reference_speed, 53.64);
  EXPECT_DOUBLE_EQ(ac.propulsion.density_exponent, 1.0);
  ASSERT_EQ(ac.propulsion.engines.size(), 1u);
  // Trim throttle about 0.65: drag ~ CD0 qbar S, thrust = dp Tmax rho/rho0 at V = V_ref.
  const double rho = *ac.condition.density;
  const double drag = a.CD0 * 0.5 * rho * 53.64 * 53.64 * ac.geometry.S;
  const double dp = drag / (ac.propulsion.engines[0].max_thrust * rho / 1.225);
  EXPECT_NEAR(dp, 0.65, 0.01);
  EXPECT_EQ(ac.flying_qualities->aircraft_class, 1);
  EXPECT_EQ(ac.flying_qualities->category, 'B');
}

TEST(AircraftFile, Cessna172Loads) {
  const Aircraft ac = LoadAircraft(DataFile("cessna172.yaml")).aircraft;
  ASSERT_TRUE(ac.aerodynamics.has_value());
  EXPECT_GT(ac.aerodynamics->CLa, 0);
  EXPECT_LT(ac.aerodynamics->Cma, 0);
  EXPECT_EQ(ac.flying_qualities->aircraft_class, 1);
}
}  // namespace
}  // namespace flightsim
