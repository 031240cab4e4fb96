// Step 3 of the loader (aircraft_read.hpp): the rules that relate two keys or two blocks, after
// each key has passed its own range.
#include <cmath>
#include <optional>

#include "aircraft_read.hpp"
#include "flightsim/atmosphere.hpp"
#include "flightsim/configuration.hpp"
#include "flightsim/errors.hpp"

namespace flightsim::detail {
namespace {

// Published inertias are rounded (Roskam's Learjet 24: Ixx 28,000, Iyy 18,800, Izz 47,000
// slug ft^2 breaks Ixx + Iyy >= Izz by 0.4 %). A violation up to this fraction of the larger
// side is such rounding and only warned about; beyond it the mass distribution is impossible.
constexpr double kInertiaRoundingTolerance = 0.01;

// A real mass distribution has principal moments obeying the triangle inequalities, and a
// positive-definite tensor (Ixz^2 < Ixx Izz).
void ResolveInertia(const FileReader& reader, const MapReader& root, const Inertia& inertia,
                    std::vector<std::string>& warnings) {
  const MapReader map = root.SubMap("inertia");
  const struct {
    double a, b, c;
    const char* text;
  } triangles[] = {{inertia.Ixx, inertia.Iyy, inertia.Izz, "Ixx + Iyy >= Izz"},
                   {inertia.Iyy, inertia.Izz, inertia.Ixx, "Iyy + Izz >= Ixx"},
                   {inertia.Izz, inertia.Ixx, inertia.Iyy, "Izz + Ixx >= Iyy"}};
  for (const auto& t : triangles) {
    if (t.a + t.b >= t.c) continue;
    const double margin = (t.c - (t.a + t.b)) / t.c;
    // Past 1 % six digits show the violation; within it, only the exact values may.
    if (margin > kInertiaRoundingTolerance) {
      reader.Fail(map.line(), "inertia",
                  std::string("not a physical mass distribution, needs ") + t.text + ", got " +
                      FormatNumber(t.a) + " + " + FormatNumber(t.b) + " < " + FormatNumber(t.c));
    }
    const std::string got = ExactNumber(t.a) + " + " + ExactNumber(t.b) + " < " + ExactNumber(t.c);
    warnings.push_back(reader.Where(map.line()) + ": inertia: " + t.text + " is broken by " +
                       FormatNumber(100.0 * margin) + "% (" + got +
                       "), accepted as rounding of the published values (up to 1%)");
  }
  if (inertia.Ixz * inertia.Ixz >= inertia.Ixx * inertia.Izz) {
    reader.Fail(map.KeyLine("Ixz"), "inertia.Ixz",
                "tensor not positive definite, needs Ixz^2 < Ixx*Izz = " +
                    FormatNumber(inertia.Ixx * inertia.Izz) +
                    ", got Ixz = " + ExactNumber(inertia.Ixz));
  }
}

void ResolvePropulsion(const FileReader& reader, const MapReader& root) {
  const MapReader map = root.SubMap("propulsion");
  const std::optional<Number> speed_exponent = map.OptionalNumber("speed_exponent");
  if (speed_exponent && speed_exponent->value != 0 && !map.Has("reference_speed")) {
    reader.Fail(map.line(), "propulsion.reference_speed",
                "required (> 0 m/s) where speed_exponent is not 0, got speed_exponent " +
                    speed_exponent->text + " and no reference_speed");
  }
}

// from_configuration: every term the file does not give is the configuration's estimate.
void ResolveAerodynamics(const FileReader& reader, const MapReader& root, Aircraft& ac) {
  const MapReader map = root.SubMap("aerodynamics");
  if (const YamlNode* flag = map.Find("from_configuration")) {
    ac.aerodynamics_from_configuration =
        reader.ReadBool(*flag, map.Child("from_configuration"), map.KeyLine("from_configuration"));
  }
  if (ac.aerodynamics_from_configuration) {
    if (!ac.configuration) {
      root.FailMissing("configuration", " (needed by aerodynamics.from_configuration: true)");
    }
    Aerodynamics filled = ConfigurationAerodynamics(*ac.configuration, ac.geometry);
    ReadAerodynamicTerms(map, filled);
    map.ReadNumbers(filled);
    ac.aerodynamics = filled;
  }
  const Aerodynamics& aero = *ac.aerodynamics;
  if (!map.Has("reference_mach") && (aero.CLM != 0 || aero.CDM != 0 || aero.CmM != 0)) {
    map.FailMissing("reference_mach", " (needed where CLM, CDM or CmM is not 0)");
  }
}

void ResolveControls(const FileReader& reader, const MapReader& root, const ControlLimits& c) {
  const MapReader map = root.SubMap("controls");
  const struct {
    const char* name;
    const ControlLimit* limit;
  } controls[] = {{"elevator", &c.elevator},
                  {"aileron", &c.aileron},
                  {"rudder", &c.rudder},
                  {"throttle", &c.throttle}};
  for (const auto& k : controls) {
    if (!map.Has(k.name) || k.limit->min < k.limit->max) continue;
    const MapReader m = map.SubMap(k.name);
    reader.Fail(m.line(), m.path(),
                "min must be < max, got min " + ExactNumber(k.limit->min) + ", max " +
                    ExactNumber(k.limit->max));
  }
}

void ResolveCondition(const FileReader& reader, const MapReader& root, const Condition& cond) {
  const MapReader map = root.SubMap("condition");
  const std::optional<Number> speed = map.OptionalNumber("speed");
  const std::optional<Number> mach = map.OptionalNumber("mach");
  if (speed && mach) {
    reader.Fail(map.KeyLine("mach"), "condition.mach",
                "give either speed or mach, not both, got speed " + speed->text + " and mach " +
                    mach->text);
  }
  if (!cond.speed && !cond.mach) map.FailMissing("speed", " (give speed in m/s or mach)");
}

// Weight coefficient Cw0 = m g / (qbar S) (notes eq. 3.7); in level flight CL0 = Cw0.
void WarnOnWeightCoefficient(const FileReader& reader, const MapReader& root, const Aircraft& ac,
                             std::vector<std::string>& warnings) {
  const StabilityDerivatives& sd = *ac.stability_derivatives;
  const Number cl0 = root.SubMap("stability_derivatives").RequiredNumber("CL0");
  const double rho = sd.density ? *sd.density : Isa(sd.altitude).density;
  const double cw0 = ac.mass * kGravity / (0.5 * rho * sd.speed * sd.speed * ac.geometry.S);
  if (std::abs(sd.CL0 - cw0) > 0.01 * cw0) {
    warnings.push_back(reader.Where(cl0.line) + ": stability_derivatives.CL0: " + cl0.text +
                       " differs by more than 1% from Cw0 = m g/(qbar S) = " + FormatNumber(cw0) +
                       " at the derivatives' condition (rho " + FormatNumber(rho) + " kg/m^3)");
  }
}

}  // namespace

std::vector<std::string> ResolveAircraft(const FileReader& reader, const MapReader& root,
                                         Aircraft& ac) {
  std::vector<std::string> warnings;
  if (root.Has("inertia")) ResolveInertia(reader, root, ac.inertia, warnings);
  const bool has_aero = ac.aerodynamics.has_value();
  if (!has_aero && !ac.stability_derivatives) {
    root.FailMissing("aerodynamics",
                     " (a file needs aerodynamics, stability_derivatives, or both)");
  }
  if (root.Has("propulsion")) ResolvePropulsion(reader, root);
  if (ac.configuration && !has_aero && !ac.configuration->CD0) {
    root.SubMap("configuration")
        .FailMissing("drag", " (CD0, CDa, K: the file has no aerodynamics to take them from)");
  }
  if (has_aero && !root.Has("jsbsim")) ResolveAerodynamics(reader, root, ac);
  if (root.Has("controls")) ResolveControls(reader, root, ac.controls);
  if (ac.stability_derivatives) WarnOnWeightCoefficient(reader, root, ac, warnings);
  if (root.Has("condition")) {
    ResolveCondition(reader, root, ac.condition);
  } else if (has_aero) {
    root.FailMissing("condition", " (needed with aerodynamics)");
  } else {
    // Only stability derivatives: their reference condition is the default condition. In the
    // stability axes of that condition alpha0 = 0, so gamma0 = theta0.
    const StabilityDerivatives& sd = *ac.stability_derivatives;
    ac.condition.altitude = sd.altitude;
    ac.condition.speed = sd.speed;
    ac.condition.gamma = sd.theta0;
    ac.condition.density = sd.density;
  }
  return warnings;
}

}  // namespace flightsim::detail
