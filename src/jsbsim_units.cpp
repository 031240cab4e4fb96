// JSBSim's `unit` attributes to SI (src/jsbsim_units.hpp).
#include "jsbsim_units.hpp"

#include <array>
#include <optional>
#include <string_view>

#include "flightsim/errors.hpp"
#include "flightsim/jsbsim_propulsion.hpp"  // StructuralToBody

namespace flightsim::jsbsim {
namespace {

// Exact SI definitions (NIST SP 811, appendix B.8): the international foot and inch, the
// avoirdupois pound, the pound-force (0.45359237 kg x 9.80665 m/s^2).
constexpr double kFoot = 0.3048;
constexpr double kInch = 0.0254;
constexpr double kPoundMass = 0.45359237;
constexpr double kPoundForce = 4.4482216152605;
constexpr double kSlug = kPoundForce / kFoot;  // lbf s^2/ft = 14.5939029372 kg
// JSBSim's own factors inside its internal units (FGJSBBase.h): 1 HP = hptoftlbssec = 550
// ft lbf/s (the mechanical horsepower, 745.6998716 W), 1 inHg = inhgtopa = 3386.38 Pa (the
// conventional 0 degC inHg is 3386.389 Pa; JSBSim's piston engine uses 3386.38).
constexpr double kHorsepower = 550.0 * kPoundForce * kFoot;
constexpr double kInchOfMercury = 3386.38;

// JSBSim's convert table (FGXMLElement.cpp, Element::Element), the entries convert[from][to]
// for each internal unit `to` a reader below uses, with JSBSim's factors written as JSBSim
// computes them.
constexpr double kMToFt = 3.2808399;
constexpr double kCmToFt = 0.032808399;
constexpr double kRadToDeg = 180.0 / kPi;  // JSBSim: 180.0/M_PI

struct UnitFactor {
  std::string_view unit;
  double to_internal;  // value in `unit` x to_internal = value in the internal unit
};

struct QuantityUnits {
  Quantity quantity;
  std::string_view internal;  // JSBSim's target unit, the unit of a value without `unit`
  std::string_view word;      // for messages
  double internal_to_si;
  std::array<UnitFactor, 5> accepted;  // the first is `internal` itself; empty ones at the end
};

constexpr std::array<QuantityUnits, 16> kQuantities = {{
    {Quantity::kLengthFt,
     "FT",
     "length",
     kFoot,
     {{{"FT", 1.0}, {"M", kMToFt}, {"CM", kCmToFt}, {"KM", 3280.8399}, {"IN", 1.0 / 12.0}}}},
    {Quantity::kLengthIn,
     "IN",
     "length",
     kInch,
     {{{"IN", 1.0}, {"FT", 12.0}, {"M", kMToFt * 12.0}}}},
    {Quantity::kArea,
     "FT2",
     "area",
     kFoot* kFoot,
     {{{"FT2", 1.0}, {"M2", kMToFt* kMToFt}, {"CM2", kCmToFt* kCmToFt}, {"IN2", 1.0 / 144.0}}}},
    {Quantity::kVolumeIn3,
     "IN3",
     "volume",
     kInch* kInch* kInch,
     {{{"IN3", 1.0}, {"CC", 1.0 / 16.387064}, {"FT3", 1728.0}, {"LTR", 61.0237441}}}},
    {Quantity::kWeight,
     "LBS",
     "weight",
     kPoundMass,
     {{{"LBS", 1.0}, {"KG", 1.0 / 0.45359237}, {"SLUG", 14.59390 / 0.45359237}, {"N", 0.22482}}}},
    {Quantity::kMassKg,
     "KG",
     "mass",
     1.0,
     {{{"KG", 1.0}, {"LBS", 0.45359237}, {"SLUG", 14.59390}}}},
    {Quantity::kForce,
     "LBS",
     "force",
     kPoundForce,
     {{{"LBS", 1.0}, {"N", 0.22482}, {"KG", 1.0 / 0.45359237}, {"SLUG", 14.59390 / 0.45359237}}}},
    {Quantity::kInertia,
     "SLUG*FT2",
     "inertia",
     kSlug* kFoot* kFoot,
     {{{"SLUG*FT2", 1.0}, {"KG*M2", 1.0 / 1.35594}}}},
    {Quantity::kAngleRad, "RAD", "angle", 1.0, {{{"RAD", 1.0}, {"DEG", 1.0 / kRadToDeg}}}},
    {Quantity::kAngleDeg, "DEG", "angle", kPi / 180.0, {{{"DEG", 1.0}, {"RAD", kRadToDeg}}}},
    {Quantity::kSpeed,
     "FT/SEC",
     "speed",
     kFoot,
     {{{"FT/SEC", 1.0}, {"KTS", 1.6878098571}, {"M/SEC", kMToFt}, {"KM/SEC", 3280.8399}}}},
    {Quantity::kPowerHp, "HP", "power", kHorsepower, {{{"HP", 1.0}, {"WATTS", 0.001341022}}}},
    {Quantity::kPowerWatts, "WATTS", "power", 1.0, {{{"WATTS", 1.0}, {"HP", 1.0 / 0.001341022}}}},
    {Quantity::kPressureInHg,
     "INHG",
     "pressure",
     kInchOfMercury,
     {{{"INHG", 1.0},
       {"PSF", 1.0 / 70.7180803},
       {"ATM", 29.9246899},
       {"PSI", 2.03625437},
       {"PA", 1.0 / 3386.0}}}},
    {Quantity::kPressurePsi,
     "PSI",
     "pressure",
     kPoundForce / (kInch * kInch),
     {{{"PSI", 1.0}, {"INHG", 1.0 / 2.03625437}}}},
    // convert["LBS/FT2"]["N/M2"] = 14.5939/convert["FT"]["M"], convert["FT"]["M"] = 1/3.2808399
    {Quantity::kPressurePa,
     "PA",
     "pressure",
     1.0,
     {{{"PA", 1.0}, {"INHG", 3386.0}, {"LBS/FT2", 14.5939 * kMToFt}}}},
}};

const QuantityUnits& UnitsOf(Quantity q) {
  for (const QuantityUnits& u : kQuantities)
    if (u.quantity == q) return u;
  return kQuantities[0];  // unreachable: every Quantity has a row
}

[[noreturn]] void Fail(const xml::Element& e, const std::string& file, const std::string& what) {
  throw InputError(file + ":" + std::to_string(e.line) + ": " + e.name + ": " + what);
}

// The factor from the unit attribute of `e` (none: 1) to SI.
double UnitFactorToSi(const xml::Element& e, const QuantityUnits& u, const std::string& file) {
  const std::string* unit = e.Attribute("unit");
  if (unit == nullptr) return u.internal_to_si;
  std::string known;
  for (const UnitFactor& f : u.accepted) {
    if (f.unit.empty()) continue;
    if (f.unit == *unit) return f.to_internal * u.internal_to_si;
    known += (known.empty() ? "" : ", ") + std::string(f.unit);
  }
  Fail(e, file,
       "unit '" + *unit + "' is not a " + std::string(u.word) +
           " unit JSBSim knows (known: " + known + ")");
}

double NumberOf(const xml::Element& e, const std::string& file) {
  const std::string text = xml::Trim(e.text);
  const std::optional<double> number = xml::ParseNumber(text);
  if (!number) Fail(e, file, "expected one number, got '" + text + "'");
  return *number;
}

}  // namespace

double ValueInSi(const xml::Element& e, Quantity q, const std::string& file) {
  const double factor = UnitFactorToSi(e, UnitsOf(q), file);
  return NumberOf(e, file) * factor;
}

double SiPerInternalUnit(Quantity q) { return UnitsOf(q).internal_to_si; }

double ChildValueInSi(const xml::Element& parent, const char* child, Quantity q, double fallback,
                      const std::string& file) {
  const xml::Element* c = parent.Child(child);
  return c == nullptr ? fallback : ValueInSi(*c, q, file);
}

Vector3<double> TripletInSi(const xml::Element& e, Quantity q, const std::string& file) {
  const double factor = UnitFactorToSi(e, UnitsOf(q), file);
  Vector3<double> v = Vector3<double>::Zero();
  const std::array<std::array<const char*, 2>, 3> names = {
      {{"x", "roll"}, {"y", "pitch"}, {"z", "yaw"}}};
  for (int i = 0; i < 3; ++i) {
    const xml::Element* c = e.Child(names[i][0]);
    if (c == nullptr) c = e.Child(names[i][1]);
    if (c != nullptr) v[i] = NumberOf(*c, file) * factor;
  }
  return v;
}

Vector3<double> LocationInSi(const xml::Element& location, const std::string& file) {
  return TripletInSi(location, Quantity::kLengthIn, file);
}

Vector3<double> BodyFromStructural(const Vector3<double>& point_S, const Vector3<double>& cg_S) {
  return StructuralToBody(point_S, cg_S);
}

}  // namespace flightsim::jsbsim
