// Gliders and power-off flight: the glide trim (throttle fixed, flight-path angle solved), the
// bundled ASK 21 against its published polar, and aircraft without engines in the loader.
#include <gtest/gtest.h>

#include <cmath>

#include "fixtures.hpp"
#include "flightsim/aircraft_file.hpp"
#include "flightsim/errors.hpp"
#include "flightsim/trim.hpp"

namespace flightsim {
namespace {

using testing::DataFile;

const Aircraft& Ask21() { return testing::BundledAircraft("ask21.yaml"); }

const Aircraft& Cessna() { return testing::BundledAircraft("cessna172.yaml"); }

TrimRequest AtSpeed(const Aircraft& ac, double speed) {
  TrimRequest r;
  r.condition = ac.condition;
  r.condition->altitude = 0;  // the published polar's sea level
  r.condition->speed = speed;
  r.given.speed = r.given.altitude = true;
  return r;
}

double GlideRatio(const TrimResult& t) { return -1 / std::tan(t.condition.gamma); }

TEST(GlideFile, Ask21LoadsWithoutEngines) {
  const LoadedAircraft loaded = LoadAircraft(DataFile("ask21.yaml"));
  EXPECT_TRUE(loaded.warnings.empty()) << (loaded.warnings.empty() ? "" : loaded.warnings[0]);
  EXPECT_TRUE(loaded.aircraft.propulsion.engines.empty());
  EXPECT_FALSE(loaded.aircraft.source.empty());
  // The derived numbers of the file's header: mass = 24 kg/m^2 x S, c = S / b.
  EXPECT_NEAR(loaded.aircraft.mass, 24 * loaded.aircraft.geometry.S, 1e-9);
  EXPECT_NEAR(loaded.aircraft.geometry.c, 17.95 / 17.0, 5e-5);  // the file's 5 digits
}

TEST(GlideFile, PropulsionAbsentOrWithoutEnginesLoads) {
  const std::string head =
      "name: t\nmass: 1000\ninertia: {Ixx: 1000, Iyy: 2000, Izz: 2500}\n"
      "geometry: {S: 10, c: 1.5, b: 10}\n";
  const std::string rest =
      "aerodynamics:\n  lift: {CL0: 0.3, CLa: 5}\ncondition: {altitude: 1000, speed: 50}\n";
  EXPECT_TRUE(ParseAircraft(head + rest, "t.yaml").aircraft.propulsion.engines.empty());
  EXPECT_TRUE(ParseAircraft(head + "propulsion:\n  engines: []\n" + rest, "t.yaml")
                  .aircraft.propulsion.engines.empty());
}

// At the published best-glide speed (85 km/h, as the file's condition gives it: an equivalent
// airspeed at 1000 m) the trim's glide ratio is the
// published 34. Tolerance 0.5: the two published figures (33.5 and 34) differ by that much;
// the file's polar was fitted to 34 exactly, so the trim lands within 0.05 of it (cos gamma
// and the elevator's lift, both below 0.1 %).
TEST(GlideTrim, Ask21BestGlideIsThePublishedRatio) {
  const TrimResult t = Trim(Ask21(), {});
  EXPECT_TRUE(t.glide);
  EXPECT_EQ(t.throttle, 0.0);
  EXPECT_EQ(t.thrust, 0.0);
  EXPECT_LT(t.condition.gamma, 0.0);
  EXPECT_NEAR(GlideRatio(t), 34.0, 0.5);
  EXPECT_NEAR(GlideRatio(t), 34.0, 0.05);
  EXPECT_LT(t.residual, 1e-8);
}

// A second computation, by hand from the drag polar at the trim's alpha and elevator: with no
// thrust and no rates the lift and the drag balance the weight, so tan(-gamma) = D/L = CD/CL.
// Tolerance 1e-9 rad: the trim converges its residuals to ~1e-10 g.
TEST(GlideTrim, FlightPathAngleIsTheDragPolarsLiftOverDrag) {
  for (double speed : {18.0, 23.6111, 30.0, 40.0}) {
    SCOPED_TRACE(speed);
    const TrimResult t = Trim(Ask21(), AtSpeed(Ask21(), speed));
    const Aerodynamics& a = *Ask21().aerodynamics;
    const double CL = a.CL0 + a.CLa * t.alpha + a.CLde * t.elevator;
    const double CD = a.CD0 + a.CDa * t.alpha + a.K * CL * CL + a.CDde * t.elevator;
    EXPECT_NEAR(t.condition.gamma, -std::atan(CD / CL), 1e-9);
    // and the lift carries the weight's component normal to the path
    const double qS = 0.5 * t.condition.density * speed * speed * Ask21().geometry.S;
    EXPECT_NEAR(CL * qS, Ask21().mass * kGravity * std::cos(t.condition.gamma),
                1e-6 * Ask21().mass * kGravity);
  }
}

// The polar found by trimming over speed (as `sweep` does): the best glide lies at 85 km/h and
// the minimum sink near the published 0.65 m/s. A parabolic polar puts the minimum sink at
// V* / 3^(1/4) (64.6 km/h) and 0.609 m/s (hand: CL = sqrt(3) CL*, CD = 4 CD0); the grid of
// 0.1 m/s finds each speed to half a step and the sink to the parabola's flatness there
// (< 0.1 %). Against the published 0.65 m/s the tolerance is 10 %: the fitted parabola has no
// way to follow the real polar's drag rise at high lift (the file says so).
TEST(GlideTrim, Ask21PolarBestGlideAndMinimumSink) {
  double best_ratio = 0, best_ratio_speed = 0, min_sink = 1e9, min_sink_speed = 0;
  for (int i = 0; i <= 125; ++i) {  // 17.5 m/s, just above the stall (alpha_max), to 30 m/s
    const double speed = 17.5 + 0.1 * i;
    const TrimResult t = Trim(Ask21(), AtSpeed(Ask21(), speed));
    const double sink = -speed * std::sin(t.condition.gamma);
    if (GlideRatio(t) > best_ratio) best_ratio = GlideRatio(t), best_ratio_speed = speed;
    if (sink < min_sink) min_sink = sink, min_sink_speed = speed;
  }
  EXPECT_NEAR(best_ratio_speed, 85 / 3.6, 0.05 + 0.1);  // half a step + the fit's cos gamma
  EXPECT_NEAR(best_ratio, 34.0, 0.05);
  EXPECT_NEAR(min_sink_speed, 85 / 3.6 / std::pow(3.0, 0.25), 0.05 + 0.1);
  EXPECT_NEAR(min_sink, 0.609, 0.609 * 0.005);
  EXPECT_NEAR(min_sink, 0.65, 0.065);
}

// With engines: the straight trim at gamma gives a throttle; the glide at that throttle gives
// gamma back. Tolerance 1e-7 rad: both trims converge to ~1e-10 g, and the throttle's
// sensitivity dgamma/ddp is ~ max thrust / weight ~ 0.16 rad per unit.
TEST(GlideTrim, GlideAtTheTrimThrottleReturnsTheFlightPathAngle) {
  for (double gamma_deg : {0.0, 1.0, -2.0}) {  // 1 deg: near full throttle
    SCOPED_TRACE(gamma_deg);
    TrimRequest straight;
    straight.condition = Cessna().condition;
    straight.condition->gamma = gamma_deg * kDegToRad;
    const TrimResult powered = Trim(Cessna(), straight);
    TrimRequest glide;
    glide.throttle = powered.throttle;
    const TrimResult t = Trim(Cessna(), glide);
    EXPECT_TRUE(t.glide);
    EXPECT_NEAR(t.condition.gamma, gamma_deg * kDegToRad, 1e-7);
    EXPECT_NEAR(t.alpha, powered.alpha, 1e-7);
    EXPECT_EQ(t.throttle, powered.throttle);
  }
}

// Power off (`glide` alone: throttle 0) the Cessna descends, and an engine of 0 N, which a
// straight trim cannot use (the throttle has no effect), glides the same.
TEST(GlideTrim, PowerOffAndZeroThrustEngine) {
  TrimRequest glide;
  glide.glide = true;
  const TrimResult off = Trim(Cessna(), glide);
  EXPECT_EQ(off.throttle, 0.0);
  EXPECT_LT(off.condition.gamma, -2 * kDegToRad);
  Aircraft dead = Cessna();
  for (Engine& e : dead.propulsion.engines) e.max_thrust = 0;
  const TrimResult t = Trim(dead, glide);
  EXPECT_NEAR(t.condition.gamma, off.condition.gamma, 1e-9);
}

// A gliding turn keeps beta = 0 at its bank and sinks faster; a gliding pull-up's pitch rate is
// g (n - cos gamma) / V at the solved gamma (tolerance: the trim's 1e-10 g residual).
TEST(GlideTrim, TurnAndPullUpGlide) {
  TrimRequest turn;
  turn.bank = 30 * kDegToRad;
  const TrimResult t = Trim(Ask21(), turn);
  EXPECT_NEAR(t.phi, 30 * kDegToRad, 1e-12);
  EXPECT_NEAR(t.beta, 0.0, 1e-9);
  // n = cos gamma / cos(bank of the velocity), which differs from phi by terms in alpha and
  // gamma (here 0.05 rad and 0.03 rad): 1 % covers their product's effect (0.35 % measured).
  EXPECT_NEAR(t.load_factor, std::cos(t.condition.gamma) / std::cos(30 * kDegToRad), 0.0115);
  const TrimResult level = Trim(Ask21(), {});
  EXPECT_LT(t.condition.gamma, level.condition.gamma);  // turning costs height
  TrimRequest pull;
  pull.load_factor = 1.5;
  const TrimResult p = Trim(Ask21(), pull);
  const double V = p.condition.speed;
  EXPECT_NEAR(p.x[kQ], kGravity * (1.5 - std::cos(p.condition.gamma)) / V, 1e-9);
  EXPECT_NEAR(p.load_factor, 1.5, 1e-6);
}

TEST(GlideTrim, RefusesAGivenFlightPathAngleAndABadThrottle) {
  TrimRequest r;
  r.condition = Ask21().condition;
  r.condition->gamma = -0.05;
  r.given.gamma = true;
  try {
    Trim(Ask21(), r);
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("has no engines"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("Condition::gamma"), std::string::npos) << e.what();
  }
  TrimRequest t;
  t.throttle = 1.5;
  try {
    Trim(Cessna(), t);
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("TrimRequest::throttle must be within [0, 1]"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace flightsim
