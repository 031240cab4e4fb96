#include "units.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <utility>

#include "flightsim/errors.hpp"
#include "flightsim/number_text.hpp"
#include "flightsim/types.hpp"

namespace flightsim::cli {
namespace {

// Exact definitions: the international foot (0.3048 m), knot (1852 m/h), pound (0.45359237 kg).
constexpr double kFoot = 0.3048, kKnot = 1852.0 / 3600.0, kPound = 0.45359237;

const Quantity kLength{"a length", {{"m", 1.0}, {"km", 1000.0}, {"ft", kFoot}}};
const Quantity kSpeed{
    "a speed",
    {{"m/s", 1.0}, {"kt", kKnot}, {"km/h", 1.0 / 3.6}, {"ft/s", kFoot}, {"mph", 0.44704}}};
const Quantity kAngle{"an angle", {{"deg", kDegToRad}, {"rad", 1.0}}};
const Quantity kAngularRate{"an angular rate", {{"deg/s", kDegToRad}, {"rad/s", 1.0}}};
const Quantity kMass{"a mass", {{"kg", 1.0}, {"lb", kPound}}};
const Quantity kTime{"a time", {{"s", 1.0}, {"min", 60.0}}};

// Every flag that takes a dimensional value, with its quantity (its own unit first).
const std::array<std::pair<std::string_view, const Quantity*>, 14> kFlags = {{
    {"--altitude", &kLength},
    {"--speed", &kSpeed},
    {"--eas", &kSpeed},
    {"--cas", &kSpeed},
    {"--gamma", &kAngle},
    {"--bank", &kAngle},
    {"--sideslip", &kAngle},
    {"--turn-rate", &kAngularRate},
    {"--mass", &kMass},
    {"--cg", &kLength},
    {"--duration", &kTime},
    {"--start", &kTime},
    {"--width", &kTime},
    {"--actuator-lag", &kTime},
}};

UnitSystem table_units = UnitSystem::kSi;

// An SI base of the tables' units and its imperial counterpart (value in SI per unit).
struct Imperial {
  std::string_view si, unit;
  double factor;
};
constexpr double kPoundForce = kPound * 9.80665;  // N per lbf
constexpr std::array<Imperial, 3> kImperial = {{
    {"m", "ft", kFoot},
    {"kg", "slug", kPoundForce / kFoot},
    {"N", "lbf", kPoundForce},
}};

// One factor of a unit, "m^2": its imperial name and SI value per imperial unit, powered.
std::pair<std::string, double> ImperialFactor(const std::string& factor) {
  const std::size_t caret = factor.find('^');
  const std::string base = factor.substr(0, caret);
  const int power = caret == std::string::npos ? 1 : std::stoi(factor.substr(caret + 1));
  for (const Imperial& u : kImperial)
    if (u.si == base) {
      double f = 1;
      for (int i = 0; i < power; ++i) f *= u.factor;
      return {std::string(u.unit) + factor.substr(base.size()), f};
    }
  return {factor, 1.0};  // s, rad, deg, 1: the same in both systems
}

// The factors of "kg m^2" converted: their imperial names and the SI value per imperial unit.
std::pair<std::string, double> ImperialProduct(const std::string& product) {
  std::string unit;
  double factor = 1;
  for (std::size_t begin = 0; begin < product.size();) {
    std::size_t end = product.find(' ', begin);
    if (end == std::string::npos) end = product.size();
    const auto [name, f] = ImperialFactor(product.substr(begin, end - begin));
    unit += (unit.empty() ? "" : " ") + name;
    factor *= f;
    begin = end + 1;
  }
  return {unit, factor};
}

}  // namespace

void SetTableUnits(UnitSystem system) { table_units = system; }
UnitSystem TableUnits() { return table_units; }

Shown InTableUnits(double si, const std::string& si_unit, ImperialSpeed speed) {
  if (table_units == UnitSystem::kSi) return {si, si_unit};
  if (si_unit == "m/s" && speed == ImperialSpeed::kKnot) return {si / kKnot, "kt"};
  const std::size_t slash = si_unit.find('/');
  const auto [top, top_factor] = ImperialProduct(si_unit.substr(0, slash));
  std::string unit = top;
  double factor = top_factor;
  if (slash != std::string::npos) {
    const auto [bottom, bottom_factor] = ImperialProduct(si_unit.substr(slash + 1));
    unit += "/" + bottom;
    factor /= bottom_factor;
  }
  const int extra = static_cast<int>(std::lround(std::log10(factor)));
  return {si / factor, unit, std::max(0, extra)};
}

std::string TableValue(double si, const std::string& si_unit, int decimals, int width) {
  const Shown shown = InTableUnits(si, si_unit);
  return fmt::format("{:{}.{}f} {}", shown.value, width, decimals + shown.extra_decimals,
                     shown.unit);
}

const Quantity* QuantityOfFlag(std::string_view flag) {
  for (const auto& [name, quantity] : kFlags)
    if (name == flag) return quantity;
  return nullptr;
}

std::string UnitList(const Quantity& q) {
  std::string s;
  for (const Unit& u : q.units) {
    if (!s.empty()) s += ", ";
    s += std::string(u.suffix);
    if (&u == &q.units.front()) s += " (no suffix)";
  }
  return s;
}

std::optional<double> ValueInFlagUnit(std::string_view flag, const std::string& text) {
  const Quantity* q = QuantityOfFlag(flag);
  const auto refuse = [&](DecimalFit fit) {
    throw InputError("'" + text + "' " + DecimalFitText(fit));
  };
  const Decimal plain = ReadDecimal(text);
  if (plain.fit == DecimalFit::kFits) return plain.value;
  if (plain.fit != DecimalFit::kNotDecimal) refuse(plain.fit);
  // The longest decimal number the text starts with, and what follows it.
  std::size_t length = text.size();
  while (length > 0 && !IsDecimalNumber(std::string_view(text).substr(0, length))) --length;
  if (length == 0) return std::nullopt;
  const std::string suffix = text.substr(length);
  for (char c : suffix)
    if (!std::isalpha(static_cast<unsigned char>(c)) && c != '/') return std::nullopt;
  if (!q)
    throw InputError("'" + text + "' has unit '" + suffix + "'; " + std::string(flag) +
                     " takes a plain number");
  for (const Unit& u : q->units)
    if (u.suffix == suffix) {
      const Decimal number = ReadDecimal(std::string_view(text).substr(0, length));
      if (number.fit != DecimalFit::kFits) refuse(number.fit);
      const double value = number.value * u.factor / q->units[0].factor;
      if (FitOf(value) != DecimalFit::kFits) refuse(FitOf(value));
      return value;
    }
  throw InputError("'" + text + "' has unit '" + suffix + "'; " + std::string(flag) + " takes " +
                   std::string(q->name) + " in " + UnitList(*q));
}

}  // namespace flightsim::cli
