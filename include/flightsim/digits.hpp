// Numbers with a fixed count of significant digits, as the CSV and JSON outputs write them
// (and FormatNumber's messages, format.hpp).
#pragma once

#include <string>

namespace flightsim {

// The most characters WriteDigits writes at `digits`: the digits, a sign, a point and an
// exponent "e-308" ("-1.234567891e-308" at 10 digits; a fixed form, "-0.0001234567891", is
// shorter).
constexpr int MaxDigitsChars(int digits) { return digits + 7; }

// The room WriteDigits needs at `first`, at any `digits`: it stores whole words, so it may
// change up to this many bytes from `first` though it returns an end within MaxDigitsChars.
constexpr int kDigitsRoom = 40;

// Writes `v` with `digits` (1 to 17) significant digits exactly as printf's "%.<digits>g" writes
// it in the C locale ("inf", "-inf", "nan", "-nan" included) at `first`, which has room for
// kDigitsRoom characters, and returns the end (at most MaxDigitsChars(digits) on). No locale, no
// format string, no stream: every finite value is rounded here from its bits and a 128-bit power of
// ten (src/digits.cpp says how and why it is exact); only a value whose rounding lies within that
// product's error of a half, and infinities and NaNs, go to std::to_chars (docs/performance.md,
// BM_FormatDigits; tests/test_digits.cpp compares it with snprintf over millions of values).
// A `digits` outside 1..17 is taken as the nearest of them (0 as printf's "%.0g" does).
char* WriteDigits(char* first, double v, int digits);

// The same appended to `out`.
inline void AppendDigits(std::string& out, double v, int digits) {
  char buf[kDigitsRoom];
  out.append(buf, WriteDigits(buf, v, digits));
}

}  // namespace flightsim
