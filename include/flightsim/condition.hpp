// A flight condition resolved to numbers: the airspeed, Mach and density the model will see.
#pragma once

#include <cmath>
#include <string>

#include "flightsim/aircraft.hpp"
#include "flightsim/atmosphere.hpp"
#include "flightsim/environment.hpp"
#include "flightsim/errors.hpp"
#include "flightsim/validity.hpp"

namespace flightsim {

struct FlightCondition {
  double altitude = 0;  // m
  double speed = 0;     // m/s true airspeed
  double mach = 0;
  double density = 0;         // kg/m^3, the one the model uses
  double gamma = 0;           // rad
  double density_factor = 1;  // density over ISA at this altitude
  Environment environment() const {
    Environment env;
    env.reference_altitude = altitude;
    env.density_factor = density_factor;
    return env;
  }
};

// Mach numbers past this are outside every aerodynamic model's intended use: the build-up's
// terms are linear in Mach, and the bundled table models stop well below the transonic range.
inline constexpr double kMaxMach = 0.95;

// The highest Mach number an aircraft's model is flown at and why, in the model's own words
// (MachLimitOf in dynamics.hpp, which knows the model): "Mach M is past <mach>: <why>".
struct MachLimit {
  double mach = kMaxMach;
  std::string why = "flightsim's aerodynamic models are for subsonic flight";
};

// Validates and resolves a condition; throws InputError naming the quantity and its legal range.
inline FlightCondition ResolveCondition(const Condition& c, const MachLimit& limit = {}) {
  auto fail = [](const std::string& what) { throw InputError("condition: " + what); };
  if (!std::isfinite(c.altitude) || c.altitude < 0.0 || c.altitude > kIsaCeiling)
    fail("altitude must be in [0, 20000] m (ISA model), got " +
         FormatNumber(c.altitude, c.altitude < 0.0 ? 0.0 : kIsaCeiling));
  if (c.speed && c.mach) fail("give speed or mach, not both");
  if (!c.speed && !c.mach) fail("needs a speed or a mach");
  if (!std::isfinite(c.gamma) || std::abs(c.gamma) >= kPi / 2)
    fail("gamma must be in (-90, 90) deg, got " + FormatNumber(c.gamma / kDegToRad) + " deg");
  const AtmosphereState<double> atm = Isa(c.altitude);
  FlightCondition f;
  f.altitude = c.altitude;
  f.gamma = c.gamma;
  if (c.speed) {
    if (!std::isfinite(*c.speed) || *c.speed <= 0.0)
      fail("speed must be > 0 m/s, got " + FormatNumber(*c.speed));
    f.speed = *c.speed;
    f.mach = f.speed / atm.speed_of_sound;
  } else {
    if (!std::isfinite(*c.mach) || *c.mach <= 0.0)
      fail("mach must be > 0, got " + FormatNumber(*c.mach));
    f.mach = *c.mach;
    f.speed = f.mach * atm.speed_of_sound;
  }
  if (f.mach > limit.mach)
    fail("Mach " + FormatNumber(f.mach) + " is past " + FormatNumber(limit.mach) + ": " +
         limit.why);
  if (f.speed < kMinAirspeed)
    fail("speed " + FormatNumber(f.speed) + " m/s is below " + FormatNumber(kMinAirspeed) +
         " m/s, where the model's validity starts");
  if (c.density) {
    if (!std::isfinite(*c.density) || *c.density <= 0.0)
      fail("density must be > 0 kg/m^3, got " + FormatNumber(*c.density));
    f.density_factor = *c.density / atm.density;
  }
  f.density = atm.density * f.density_factor;
  return f;
}

}  // namespace flightsim
