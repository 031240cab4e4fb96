// Unit suffixes on command-line values (`35000ft`, `250kt`, `450km/h`, `3deg`, `0.05rad`): the
// one table of the quantities the flags take and the units each accepts.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace flightsim::cli {

struct Unit {
  std::string_view suffix;
  double factor;  // value in the quantity's SI unit per unit
};

// A quantity: its units, the first being the flag's own (a value without a suffix).
struct Quantity {
  std::string_view name;  // with its article: "a length", "an angle"
  std::vector<Unit> units;
};

// The quantity a flag takes, or none for a flag without units (a ratio, a gain, a count).
const Quantity* QuantityOfFlag(std::string_view flag);

// `text` as a number in `flag`'s own unit: a decimal number as it is, a decimal number followed
// by one of the flag's unit suffixes converted; nullopt for anything else that is not a decimal
// number followed by letters and '/' (0x10, 1.5.3, inf: left to the caller's number check).
// InputError "'TEXT' has unit 'U'; FLAG takes a QUANTITY in UNITS" (without the flag in front:
// CLI11 and the callers put it there) for a decimal number followed by another suffix, or by
// any suffix where the flag has no units.
std::optional<double> ValueInFlagUnit(std::string_view flag, const std::string& text);

// The units of `q` as the docs and messages list them: "m (no suffix), km, ft".
std::string UnitList(const Quantity& q);

// The units the tables print in (`--units si|imperial`); JSON and CSV are always SI.
enum class UnitSystem { kSi, kImperial };
// Set once, from the command line, before a command prints; kSi until then.
void SetTableUnits(UnitSystem system);
UnitSystem TableUnits();

// A value as a table prints it: in its unit, with `extra_decimals` more than the SI column's
// format has (a unit much larger than the SI one, slug/ft^3 against kg/m^3, needs them).
struct Shown {
  double value;
  std::string unit;
  int extra_decimals = 0;
};

// What a speed (m/s) is in imperial tables: kt for an airspeed (trim's, the responses' V), ft/s
// for a velocity perturbation of a linear model (u, w, v as in Roskam's state-space and
// transfer-function tables: linearize, tf, freq, loop).
enum class ImperialSpeed { kKnot, kFootPerSecond };

// `si`, in the SI unit `si_unit` the library gives ("m", "m/s", "N", "kg m^2/s", "kg/m^3": a
// product of kg, m, N, s, rad and deg with ^powers, at most one '/'), in the table units: as it
// is for SI; in imperial m is ft (0.3048 m), kg slug (0.45359237 kg x 9.80665 m/s^2 / 0.3048
// m/s^2), N lbf (0.45359237 kg x 9.80665 m/s^2) and a speed, m/s, kt (1852 m / 3600 s) or, with
// kFootPerSecond, ft/s: all exact definitions. Angles stay in deg and times in s; any other
// word ("g", "unit throttle") is kept as it is.
Shown InTableUnits(double si, const std::string& si_unit,
                   ImperialSpeed speed = ImperialSpeed::kKnot);

// "1524.0 m": InTableUnits' value with `decimals` (plus its extra ones), right-aligned in
// `width`, a space and its unit.
std::string TableValue(double si, const std::string& si_unit, int decimals, int width = 0);

}  // namespace flightsim::cli
