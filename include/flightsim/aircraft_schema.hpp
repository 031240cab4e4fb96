// The schema of an aircraft file: one table per block (key, member, required or default, legal
// range, unit, meaning). The loader reads through it, and `fuzz/aircraft.dict` and the key
// tables of `docs/aircraft-format.md` are generated from it (tools/aircraft_schema_gen.cpp; the
// ctest `aircraft_schema_up_to_date` fails when they drift), so a key is spelled once.
#pragma once

#include <functional>
#include <limits>
#include <string>
#include <string_view>
#include <typeinfo>
#include <vector>

namespace flightsim {

inline constexpr double kSchemaUnbounded = std::numeric_limits<double>::infinity();

// A set of legal values: [lo, hi], either end open.
struct SchemaInterval {
  double lo = -kSchemaUnbounded, hi = kSchemaUnbounded;
  bool lo_open = true, hi_open = true;
  bool Contains(double v) const {
    return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  }
};

// One check of a number. `must` is the message ("must be > 0 kg"); empty: generated from the
// interval, the unit and `reason` ("must be in [0.01, 1e+07] kg (reason)").
struct NumberCheck {
  SchemaInterval legal;
  std::string_view must;
  std::string_view reason;
};

// The check of a number in [lo, hi] ((lo, hi] with lo_open), its message generated.
inline NumberCheck RangeCheck(double lo, double hi, bool lo_open = false) {
  return {{lo, hi, lo_open, false}, {}, {}};
}

enum class KeyKind { kNumber, kString, kBool, kVector3, kMap, kList, kChoice };

struct KeyRule {
  std::string_view key;
  KeyKind kind = KeyKind::kNumber;
  bool required = false;
  std::string_view default_text{};    // the docs' "required / default" column
  std::vector<NumberCheck> checks{};  // numbers (each component of a vector): first failing wins
  std::string_view unit{};            // of the legal range, in the docs
  std::string_view meaning{};         // docs
  // Numbers: where the value goes (the struct's type and a setter); none for the rest, which
  // the loader reads by hand.
  const std::type_info* target = nullptr;
  std::function<void(void*, double)> set{};
};

struct BlockSchema {
  std::string path;  // "inertia", "aerodynamics.lift", "propulsion.engines[]", "" (top level)
  std::vector<KeyRule> keys;
  std::vector<std::string> Allowed() const;
  const KeyRule& Rule(std::string_view key) const;  // std::logic_error for a key not in it
};

// Every block, in the order of docs/aircraft-format.md.
const std::vector<BlockSchema>& AircraftSchema();
const BlockSchema& SchemaBlock(std::string_view path);  // std::logic_error for an unknown one

// The legal values of a rule (the intersection of its checks) as the docs print them:
// "(0, 1e+07]", "(-pi/2, pi/2)", "any".
std::string LegalRange(const KeyRule& rule);
// The message of a failed check: `must` or the generated one.
std::string CheckMessage(const KeyRule& rule, const NumberCheck& check);

}  // namespace flightsim
