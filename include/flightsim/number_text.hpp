// The one legal spelling of a number in flightsim's inputs (CSV cells, command-line values):
// plain decimal. strtod and strtoll alone would also take hex (0x10), octal (010), inf, nan
// and leading blanks.
#pragma once

#include <cerrno>
#include <cfloat>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <string>
#include <string_view>

namespace flightsim {

// [+-]? (digits [. digits?] | . digits) ([eE] [+-]? digits)?: at least one mantissa digit.
inline bool IsDecimalNumber(std::string_view s) {
  const char* c = s.data();
  const char* const end = c + s.size();
  const auto digits = [&] {
    const char* from = c;
    while (c != end && *c >= '0' && *c <= '9') ++c;
    return c - from;
  };
  if (c != end && (*c == '+' || *c == '-')) ++c;
  auto mantissa = digits();
  if (c != end && *c == '.') {
    ++c;
    mantissa += digits();
  }
  if (mantissa == 0) return false;
  if (c != end && (*c == 'e' || *c == 'E')) {
    ++c;
    if (c != end && (*c == '+' || *c == '-')) ++c;
    if (digits() == 0) return false;
  }
  return c == end;
}

// [+-]? digits, without a leading zero (which strtoll reads as octal) unless it is the only one.
inline bool IsDecimalInteger(std::string_view s) {
  std::size_t i = (!s.empty() && (s[0] == '+' || s[0] == '-')) ? 1 : 0;
  const std::size_t first = i;
  while (i < s.size() && s[i] >= '0' && s[i] <= '9') ++i;
  return i > first && i == s.size() && (i - first == 1 || s[first] != '0');
}

// Whether a decimal number's value is one a double holds.
enum class DecimalFit {
  kFits,
  kNotDecimal,  // not IsDecimalNumber
  kTooLarge,    // magnitude past DBL_MAX (1e999)
  kTooSmall,    // nonzero, below DBL_MIN (1e-320: a subnormal, or 0 after rounding)
};

struct Decimal {
  DecimalFit fit = DecimalFit::kNotDecimal;
  double value = 0.0;  // when it fits
};

// `fit` of a value already in hand (a number times a unit's factor): kTooLarge when not finite,
// kTooSmall when nonzero and below DBL_MIN. No quantity flightsim reads is a subnormal, and
// dividing by one overflows, so both are refused where a number is read.
inline DecimalFit FitOf(double value) {
  if (!std::isfinite(value)) return DecimalFit::kTooLarge;
  if (value != 0.0 && std::fabs(value) < DBL_MIN) return DecimalFit::kTooSmall;
  return DecimalFit::kFits;
}

// `s` read as every input reads a number: plain decimal (IsDecimalNumber), correctly rounded
// (strtod, in the C locale the program runs in), held by a double (FitOf).
inline Decimal ReadDecimal(std::string_view s) {
  if (!IsDecimalNumber(s)) return {};
  const std::string text(s);
  errno = 0;
  const double value = std::strtod(text.c_str(), nullptr);
  // ERANGE on a result of 0 is a nonzero number that underflowed (1e-400); 0e-400 is just 0.
  const DecimalFit fit = errno == ERANGE && value == 0.0 ? DecimalFit::kTooSmall : FitOf(value);
  return {fit, fit == DecimalFit::kFits ? value : 0.0};
}

// Why a number that does not fit is refused, for a message: "is past the largest double
// (1.8e308)", "is below the smallest normal double (2.2e-308) and not 0", "is not a decimal
// number"; empty when it fits.
inline std::string DecimalFitText(DecimalFit fit) {
  switch (fit) {
    case DecimalFit::kFits:
      return "";
    case DecimalFit::kNotDecimal:
      return "is not a decimal number";
    case DecimalFit::kTooLarge:
      return "is past the largest double (1.8e308)";
    case DecimalFit::kTooSmall:
      return "is below the smallest normal double (2.2e-308) and not 0";
  }
  return "";
}

}  // namespace flightsim
