// Numbers with a fixed count of significant digits, as the CSV and JSON outputs write them
// (and FormatNumber's messages, format.hpp).
#pragma once

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>

namespace flightsim {

// The most characters WriteDigits writes at `digits`: the digits, a sign, a point and an
// exponent "e-308" ("-1.234567891e-308" at 10 digits; a fixed form, "-0.0001234567891", is
// shorter).
constexpr int MaxDigitsChars(int digits) { return digits + 7; }

namespace detail {

inline constexpr double kPowersOfTen[23] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                            1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                            1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
inline constexpr char kDigitPairs[] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

// The first `digits` (<= 14) significant digits of |v| (finite, nonzero), rounded to nearest as
// printf rounds the exact binary value, as an integer `m` of exactly `digits` digits and the
// decimal exponent `e` of the first (|v| ~ m 10^(e - digits + 1)). False where the answer is not
// certain: a power of ten outside the exact 1e0..1e22 is needed, or the scaled value lies within
// its rounding error of a half (then std::to_chars decides).
inline bool SignificantDigits(double v, int digits, std::uint64_t& m, int& e) {
  const double a = std::fabs(v);
  std::uint64_t bits;
  std::memcpy(&bits, &a, sizeof bits);
  const int e2 = static_cast<int>(bits >> 52) - 1023;  // 2^e2 <= a < 2^(e2 + 1) (normal a)
  if (e2 == -1023) return false;                       // subnormal
  // floor(e2 log10 2) (78913 / 2^18 = log10 2 to 3e-7: exact for |e2| < 1000; >> of a negative
  // number floors): floor(log10 a) is this or one more.
  e = (e2 * 78913) >> 18;
  for (int attempt = 0; attempt < 2; ++attempt) {
    const int k = digits - 1 - e;
    if (k < -22 || k > 22) return false;
    // One correctly rounded operation with an exact power of ten: relative error <= 2^-53.
    const double scaled = k >= 0 ? a * kPowersOfTen[k] : a / kPowersOfTen[-k];
    if (scaled >= kPowersOfTen[digits]) {
      ++e;
      continue;
    }
    m = static_cast<std::uint64_t>(scaled);
    const double fraction = scaled - static_cast<double>(m);  // exact: scaled < 2^53
    // The error of `scaled`, at most 2^-53 10^digits, must not reach across the half.
    if (std::fabs(fraction - 0.5) <= 2.3e-16 * kPowersOfTen[digits]) return false;
    if (fraction > 0.5) ++m;
    if (m == static_cast<std::uint64_t>(kPowersOfTen[digits])) m /= 10, ++e;  // 9.99.. -> 10.0
    return true;
  }
  return false;
}

// The 4 decimal digits of m < 10^4 at p.
inline void WriteFourDigits(char* p, std::uint32_t m) {
  std::memcpy(p, kDigitPairs + 2 * (m / 100), 2);
  std::memcpy(p + 2, kDigitPairs + 2 * (m % 100), 2);
}

// The `count` decimal digits of m (with leading zeros) at p: blocks of 8 from the end, each as
// two independent halves of 4 (shorter chains of divisions than a pair at a time).
inline void WriteDigitString(char* p, std::uint64_t m, int count) {
  while (count >= 8) {
    count -= 8;
    const auto block = static_cast<std::uint32_t>(m % 100000000);
    m /= 100000000;
    WriteFourDigits(p + count, block / 10000);
    WriteFourDigits(p + count + 4, block % 10000);
  }
  auto rest = static_cast<std::uint32_t>(m);
  while (count >= 2) {
    count -= 2;
    std::memcpy(p + count, kDigitPairs + 2 * (rest % 100), 2);
    rest /= 100;
  }
  if (count == 1) p[0] = static_cast<char>('0' + rest);
}

}  // namespace detail

// Writes `v` with `digits` (1 to 17) significant digits exactly as printf's "%.<digits>g" writes
// it in the C locale ("inf", "-inf", "nan", "-nan" included) at `first`, which has room for
// MaxDigitsChars(digits) characters, and returns the end. Up to 14 digits, finite and nonzero
// values whose decimal exponent is within about +-22 of the digits are rounded here (one
// multiplication or division by an exact power of ten, checked against its rounding error) and
// laid out by %g's rules; the rest, and the rare value whose rounding is too close to a half to
// be sure, go to std::to_chars. No locale, no format string, no stream (docs/performance.md,
// BM_FormatDigits; tests/test_digits.cpp compares it with snprintf over millions of values).
inline char* WriteDigits(char* first, double v, int digits) {
  std::uint64_t m = 0;
  int e = 0;
  if (digits > 14 || v == 0.0 || !std::isfinite(v) || !detail::SignificantDigits(v, digits, m, e))
    return std::to_chars(first, first + MaxDigitsChars(digits), v, std::chars_format::general,
                         digits)
        .ptr;
  char* p = first;
  if (v < 0) *p++ = '-';
  int significant = digits;  // without the trailing zeros, which %g drops
  while (significant > 2 && m % 100 == 0) m /= 100, significant -= 2;
  if (significant > 1 && m % 10 == 0) m /= 10, --significant;
  if (e < -4 || e >= digits) {  // d.ddde+XX
    detail::WriteDigitString(p + 1, m, significant);
    p[0] = p[1];
    if (significant > 1) {
      p[1] = '.';
      p += significant + 1;
    } else {
      p += 1;
    }
    *p++ = 'e';
    *p++ = e < 0 ? '-' : '+';
    const int x = e < 0 ? -e : e;
    if (x >= 100) {
      *p++ = static_cast<char>('0' + x / 100);
      detail::WriteDigitString(p, static_cast<std::uint64_t>(x % 100), 2);
    } else {
      detail::WriteDigitString(p, static_cast<std::uint64_t>(x), 2);
    }
    return p + 2;
  }
  if (e < 0) {  // 0.000ddd
    *p++ = '0';
    *p++ = '.';
    for (int i = 0; i < -e - 1; ++i) *p++ = '0';
    detail::WriteDigitString(p, m, significant);
    return p + significant;
  }
  // ddd.ddd: e + 1 digits before the point, as many as are left after it.
  if (significant <= e + 1) {
    detail::WriteDigitString(p, m, significant);
    for (int i = significant; i < e + 1; ++i) p[i] = '0';
    return p + e + 1;
  }
  detail::WriteDigitString(p + 1, m, significant);
  for (int i = 0; i <= e; ++i) p[i] = p[i + 1];
  p[e + 1] = '.';
  return p + significant + 1;
}

// The same appended to `out`.
inline void AppendDigits(std::string& out, double v, int digits) {
  char buf[MaxDigitsChars(17)];
  out.append(buf, WriteDigits(buf, v, digits));
}

}  // namespace flightsim
