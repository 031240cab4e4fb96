// WriteDigits / AppendDigits (the CSV's and JSON's numbers) write what printf's "%.<d>g" writes,
// character for character, within MaxDigitsChars(d).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>
#include <string>

#include "flightsim/digits.hpp"

namespace flightsim {
namespace {

// One value at one precision, reporting only a difference (the million-value test's speed):
// the text, its length within MaxDigitsChars, and no byte changed past kDigitsRoom.
void ExpectSameAsPrintf(double v, int digits) {
  char expected[64];
  std::snprintf(expected, sizeof expected, "%.*g", digits, v);
  char written[64];
  std::memset(written, '#', sizeof written);
  char* end = WriteDigits(written, v, digits);
  if (std::string(written, end) != expected || end - written > MaxDigitsChars(digits))
    ADD_FAILURE() << "%." << digits << "g of " << std::hexfloat << v << ": " << expected
                  << ", written " << std::string(written, end);
  for (std::size_t i = kDigitsRoom; i < sizeof written; ++i)
    if (written[i] != '#') ADD_FAILURE() << "%." << digits << "g: byte " << i << " changed";
}

void ExpectLikePrintf(double v) {
  for (int digits : {1, 6, 10, 12, 17}) {
    char expected[64];
    std::snprintf(expected, sizeof expected, "%.*g", digits, v);
    std::string appended;
    AppendDigits(appended, v, digits);
    EXPECT_EQ(appended, expected) << digits << " digits";
    EXPECT_LE(static_cast<int>(appended.size()), MaxDigitsChars(digits)) << expected;
  }
}

TEST(Digits, SpecialValuesAndTheEdgesOfTheFixedForm) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  for (double v :
       {0.0, -0.0, 1.0, -1.0, 0.1, 1e-4, 9.99999999995e-5, 1e-5, 999999999.95, 1e9, 1e10,
        123456789012.0, -1e-310, std::numeric_limits<double>::denorm_min(),
        std::numeric_limits<double>::max(), inf, -inf, std::numeric_limits<double>::quiet_NaN(),
        -std::numeric_limits<double>::quiet_NaN()})
    ExpectLikePrintf(v);
}

// A precision outside 1..17 is the nearest of them: 0 is printf's "%.0g" (one digit), 18 and
// beyond are 17 digits (a double's shortest round trip never needs more).
TEST(Digits, PrecisionsOutsideOneToSeventeenAreTheNearest) {
  for (double v : {0.0, -1.0, 1.0 / 3.0, -2.5e-300, 6.02214076e23}) {
    char expected[64], written[kDigitsRoom];
    std::snprintf(expected, sizeof expected, "%.0g", v);
    EXPECT_EQ(std::string(written, WriteDigits(written, v, 0)), expected);
    EXPECT_EQ(std::string(written, WriteDigits(written, v, -5)), expected);
    std::snprintf(expected, sizeof expected, "%.17g", v);
    EXPECT_EQ(std::string(written, WriteDigits(written, v, 18)), expected);
    EXPECT_EQ(std::string(written, WriteDigits(written, v, 1000)), expected);
  }
}

TEST(Digits, RandomDoublesOfEveryExponent) {
  std::mt19937_64 random(14);
  for (int i = 0; i < 20000; ++i) {
    const std::uint64_t bits = random();
    double v;
    std::memcpy(&v, &bits, sizeof v);  // any bit pattern: every exponent, subnormals, nan
    ExpectLikePrintf(v);
    ExpectLikePrintf(std::ldexp(static_cast<double>(random() >> 11), -60));  // order 1e-3..1e3
  }
}

TEST(Digits, MillionsOfValuesOfTheRangesOutputsHave) {
  // The CSV's and JSON's precisions (and 6) against snprintf on 3.6 million doubles: random
  // significands over 1e-14..1e16 of both signs, and near halves: a decimal of digits + 1 digits
  // ending in 5 (a tie in decimal, not in binary), parsed and stepped by 0..2 ulps either way,
  // where the rounding direction is decided by the last bits.
  std::mt19937_64 random(1414);
  std::uniform_real_distribution<double> exponent(-14.0, 16.0);
  char text[64];
  for (int digits : {6, 10, 12}) {
    for (int i = 0; i < 1000000; ++i) {
      const double v = std::pow(10.0, exponent(random)) * (random() % 2 ? 1.0 : -1.0);
      ExpectSameAsPrintf(v, digits);
    }
    for (int i = 0; i < 40000; ++i) {
      const long long digits_value =
          static_cast<long long>(random() % 9000000000000ULL) + 1000000000000LL;
      std::snprintf(text, sizeof text, "%lld5e%d",
                    digits_value / static_cast<long long>(std::pow(10.0, 13 - digits)),
                    static_cast<int>(random() % 40) - 20 - digits);
      double v = std::strtod(text, nullptr);
      for (int step = 0; step < 2; ++step) v = std::nextafter(v, 0.0);
      for (int step = 0; step < 5; ++step, v = std::nextafter(v, 1e300))
        ExpectSameAsPrintf(v, digits);
    }
  }
}

// Every precision 1..17 over the values where the rounding is hardest to get right: random bit
// patterns (every exponent; subnormals), every power of ten a double reaches and its neighbours
// 1 and 2 ulps away, exact ties (which printf rounds to even), and 9.99...95 10^k, whose
// rounding carries into the next decade.
TEST(Digits, EveryPrecisionOnPowersOfTenTiesSubnormalsAndCarries) {
  std::mt19937_64 random(1417);
  for (int i = 0; i < 100000; ++i) {
    std::uint64_t bits = random();
    if (i % 4 == 0) bits &= 0x800fffffffffffffULL;  // subnormal
    double v;
    std::memcpy(&v, &bits, sizeof v);
    for (int digits = 1; digits <= 17; ++digits) ExpectSameAsPrintf(v, digits);
  }
  char text[64];
  for (int k = -323; k <= 308; ++k) {
    std::snprintf(text, sizeof text, "1e%d", k);
    const double power = std::strtod(text, nullptr);  // the double nearest 10^k
    double below = power, above = power;
    for (int step = 0; step < 3; ++step) {
      for (int digits = 1; digits <= 17; ++digits) {
        ExpectSameAsPrintf(below, digits);
        ExpectSameAsPrintf(above, digits);
      }
      below = std::nextafter(below, 0.0);
      above = std::nextafter(above, 1e308 * 10);
    }
  }
  // Exact ties: an integer n 10 + 5 below 2^53 at one digit fewer than it has, and the same
  // scaled by 2^-j (exact: a tie at digit d of a dyadic fraction), both signs.
  for (int i = 0; i < 100000; ++i) {
    const std::uint64_t n = (random() >> 15) / 10 * 10 + 5;  // < 2^49
    const int length = std::snprintf(text, sizeof text, "%llu", static_cast<unsigned long long>(n));
    const double sign = i % 2 ? -1.0 : 1.0;
    ExpectSameAsPrintf(sign * static_cast<double>(n), length - 1);
    const int j = static_cast<int>(random() % 60);
    for (int digits = 1; digits <= 17; ++digits)
      ExpectSameAsPrintf(sign * std::ldexp(static_cast<double>(n), -j), digits);
  }
  // 9.99...95 10^k at `digits` nines: the decimal tie that carries into 10^(k+1), and the doubles
  // 0..2 ulps either side of the nearest one, over the whole exponent range.
  for (int digits = 1; digits <= 16; ++digits)
    for (int k = -320; k <= 307; ++k) {
      std::snprintf(text, sizeof text, "%.*s5e%d", digits, "9999999999999999", k - digits);
      double v = std::strtod(text, nullptr);
      for (int step = 0; step < 2; ++step) v = std::nextafter(v, 0.0);
      for (int step = 0; step < 5; ++step, v = std::nextafter(v, 1e308 * 10))
        ExpectSameAsPrintf(v, digits);
    }
}

}  // namespace
}  // namespace flightsim
