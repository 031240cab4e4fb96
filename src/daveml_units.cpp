// S-119 units strings to SI factors (include/flightsim/daveml.hpp).
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <string_view>

#include "flightsim/daveml.hpp"

namespace flightsim::daveml {
namespace {

struct BaseUnit {
  std::string_view symbol;
  double si;
};

constexpr double kPi = 3.14159265358979323846;
constexpr double kFoot = 0.3048;                 // m, exact
constexpr double kPoundForce = 4.4482216152605;  // N, exact
constexpr double kPoundMass = 0.45359237;        // kg, exact
constexpr double kGravity = 9.80665;             // m/s^2, standard
// Longest symbols first, so "lbf" is not read as "lb" + "f" nor "min" as "m" + "in".
constexpr std::array<BaseUnit, 21> kBaseUnits = {{
    {"slug", kPoundForce / kFoot},  // lbf s^2 / ft
    {"frac", 1.0},
    {"lbf", kPoundForce},
    {"lbm", kPoundMass},
    {"deg", kPi / 180.0},
    {"rad", 1.0},
    {"pct", 0.01},
    {"nmi", 1852.0},
    {"min", 60.0},
    {"kts", 1852.0 / 3600.0},
    {"kgf", kGravity},
    {"kg", 1.0},
    {"ft", kFoot},
    {"in", 0.0254},
    {"lb", kPoundForce},  // S-119 files write thrust in "lb": pound-force
    {"nd", 1.0},
    {"km", 1000.0},
    {"Pa", 1.0},
    {"m", 1.0},
    {"s", 1.0},
    {"h", 3600.0},
}};

// A factor a unit can have: finite and a normal double (h99h99, 3600^198, is no unit).
bool IsUnitFactor(double si) {
  return std::isfinite(si) && si >= std::numeric_limits<double>::min();
}

// A product of base units with optional integer powers ("slugft2", "ftlbf", "s2").
std::optional<double> ProductToSi(std::string_view text) {
  double scale = 1.0;
  std::size_t i = 0;
  while (i < text.size()) {
    const BaseUnit* match = nullptr;
    for (const BaseUnit& u : kBaseUnits)
      if (text.compare(i, u.symbol.size(), u.symbol) == 0) {
        match = &u;
        break;
      }
    if (match == nullptr) return std::nullopt;
    i += match->symbol.size();
    int power = 0;
    while (i < text.size() && text[i] >= '0' && text[i] <= '9' && power < 10)
      power = power * 10 + (text[i++] - '0');
    if (i < text.size() && text[i] >= '0' && text[i] <= '9') return std::nullopt;
    scale *= std::pow(match->si, power == 0 ? 1 : power);
    if (!IsUnitFactor(scale)) return std::nullopt;
  }
  return scale;
}

}  // namespace

std::optional<double> UnitsToSi(std::string_view units) {
  const std::size_t bar = units.find('_');
  const std::string_view numerator = units.substr(0, bar);
  const std::string_view denominator =
      bar == std::string_view::npos ? std::string_view{} : units.substr(bar + 1);
  if (units.empty() || denominator.find('_') != std::string_view::npos) return std::nullopt;
  if (bar != std::string_view::npos && denominator.empty()) return std::nullopt;
  const std::optional<double> top = numerator.empty() ? 1.0 : ProductToSi(numerator);
  const std::optional<double> bottom = denominator.empty() ? 1.0 : ProductToSi(denominator);
  if (!top || !bottom || !IsUnitFactor(*top / *bottom)) return std::nullopt;
  return *top / *bottom;
}

}  // namespace flightsim::daveml
