#include "number_flags.hpp"

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <cctype>
#include <cstdlib>
#include <optional>
#include <string>

#include "flightsim/errors.hpp"
#include "flightsim/number_text.hpp"
#include "units.hpp"

namespace flightsim::cli {
namespace {

enum class Kind { kFloat, kInteger };

bool IsDecimal(const std::string& s, Kind kind) {
  return kind == Kind::kFloat ? IsDecimalNumber(s) : IsDecimalInteger(s);
}

// nan and inf (any case, signed): numbers CLI11 converts, refused by each flag's range check
// with the flag's legal range, a better message than this one.
bool IsNanOrInf(const std::string& s) {
  std::string t;
  for (char c : s) t += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (!t.empty() && (t[0] == '+' || t[0] == '-')) t.erase(0, 1);
  return t == "nan" || t == "inf" || t == "infinity";
}

// Whether CLI11 would convert `s` as a number of this kind (the conversions of CLI/TypeTools.hpp).
bool Converts(const std::string& s, Kind kind) {
  if (s.empty()) return false;
  char* end = nullptr;
  if (kind == Kind::kFloat)
    (void)std::strtold(s.c_str(), &end);
  else
    (void)std::strtoll(s.c_str(), &end, 0);
  return end == s.c_str() + s.size();
}

CLI::Validator DecimalNumber(Kind kind) {
  return CLI::Validator(
      [kind](std::string& value) -> std::string {
        if (!Converts(value, kind) || IsDecimal(value, kind) ||
            (kind == Kind::kFloat && IsNanOrInf(value)))
          return {};
        return "'" + value + "' is not a decimal number";
      },
      "");
}

// A value with a unit suffix (units.hpp) rewritten as the plain number in the flag's own unit,
// which the decimal check then sees.
CLI::Validator UnitSuffix(const std::string& flag) {
  return CLI::Validator(
      [flag](std::string& value) -> std::string {
        try {
          const std::optional<double> v = ValueInFlagUnit(flag, value);
          if (v && !IsDecimalNumber(value)) value = fmt::format("{:.17g}", *v);
        } catch (const InputError& e) {
          return e.what();
        }
        return {};
      },
      "");
}

void AddChecks(CLI::App& command) {
  for (CLI::Option* option : command.get_options()) {
    const std::string type = option->get_type_name();
    if (type.rfind("FLOAT", 0) == 0) {
      if (!option->get_lnames().empty())
        option->transform(UnitSuffix("--" + option->get_lnames().front()));
      option->check(DecimalNumber(Kind::kFloat));
    } else if (type.rfind("INT", 0) == 0 || type.rfind("UINT", 0) == 0)
      option->check(DecimalNumber(Kind::kInteger));
  }
  for (CLI::App* sub : command.get_subcommands({})) AddChecks(*sub);
}

}  // namespace

void RequireDecimalNumbers(CLI::App& app) { AddChecks(app); }

const CLI::Validator& Positive() {
  static const CLI::Validator positive(
      [](std::string& value) -> std::string {
        const Decimal d = ReadDecimal(value);
        if (d.fit == DecimalFit::kFits && d.value > 0) return {};
        return "must be > 0, got " + value;
      },
      "> 0");
  return positive;
}

}  // namespace flightsim::cli
