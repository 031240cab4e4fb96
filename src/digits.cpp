// WriteDigits: printf's "%.<d>g" from the bits of the double and a 128-bit power of ten.
//
// |v| = f 2^q with f in [2^63, 2^64) (the significand shifted up); 10^k = P 2^b with P in
// [2^127, 2^128) taken from the table below, truncated (P <= the exact P* < P + 2). The product
// f P, 192 bits, is |v| 10^k scaled by 2^-(q + b): with k = d - 1 - floor(log10 |v|) its integer
// part is the d significant digits and the bits below the fraction, and it is below the exact
// f P* by less than f 2 < 2^65 units of its last bit. So the digits are rounded exactly (to
// nearest, a tie to even as printf in the default rounding mode) unless the fraction lies within
// 2^65 units below a half; only then, and for infinities and NaNs, std::to_chars decides. A half
// computed exactly is a tie only where P is exact (10^0..10^55: 5^k fits in 128 bits); otherwise
// f P* lies above it.
#include "flightsim/digits.hpp"

#include <array>
#include <charconv>
#include <cstdint>
#include <cstring>

namespace flightsim {
namespace {

using u128 = unsigned __int128;

// 10^k = (hi 2^64 + lo) 2^exponent, hi's top bit set; `exact` where no bit was dropped.
struct PowerOfTen {
  std::uint64_t hi = 0, lo = 0;
  int exponent = 0;
  bool exact = false;
};

// k from the largest double (1.8e308, k = 1 - 1 - 308, less one for a low estimate of the
// exponent) to the smallest subnormal at 17 digits (4.9e-324, k = 17 - 1 + 324, plus one).
constexpr int kMinPower = -309, kMaxPower = 341;

// An unsigned integer of 20 limbs (1280 bits), least significant first: 10^341 < 2^1133.
struct Big {
  std::uint64_t limb[20] = {};
};
constexpr int kBigBits = 64 * 20;

constexpr void MultiplySmall(Big& x, std::uint64_t factor) {
  std::uint64_t carry = 0;
  for (std::uint64_t& limb : x.limb) {
    const u128 product = static_cast<u128>(limb) * factor + carry;
    limb = static_cast<std::uint64_t>(product);
    carry = static_cast<std::uint64_t>(product >> 64);
  }
}

constexpr void DivideSmall(Big& x, std::uint64_t divisor) {  // floor
  std::uint64_t remainder = 0;
  for (int i = 19; i >= 0; --i) {
    const u128 dividend = (static_cast<u128>(remainder) << 64) | x.limb[i];
    x.limb[i] = static_cast<std::uint64_t>(dividend / divisor);
    remainder = static_cast<std::uint64_t>(dividend % divisor);
  }
}

// The 64 bits of x from bit `start` up (bits below 0 read as 0), word by word: the table is
// built at compile time, within the compiler's constexpr operation budget also under the
// sanitizers' instrumentation.
constexpr std::uint64_t BitsFrom(const Big& x, int start) {
  if (start <= -64) return 0;
  if (start < 0) return x.limb[0] << -start;
  const int word = start / 64, shift = start % 64;
  std::uint64_t v = x.limb[word] >> shift;
  if (shift != 0 && word + 1 < 20) v |= x.limb[word + 1] << (64 - shift);
  return v;
}

// The top 128 bits of x (nonzero) as a power of ten x 2^scale.
constexpr PowerOfTen Top(const Big& x, int scale) {
  int top = 19;
  while (x.limb[top] == 0) --top;
  const int length = 64 * top + 64 - __builtin_clzll(x.limb[top]);
  PowerOfTen p;
  p.lo = BitsFrom(x, length - 128);
  p.hi = BitsFrom(x, length - 64);
  p.exponent = length - 128 + scale;
  // Exact: no bit below the 128 kept ones.
  const int dropped = length - 128;
  p.exact = true;
  for (int w = 0; w < dropped / 64; ++w) p.exact = p.exact && x.limb[w] == 0;
  if (dropped > 0 && dropped % 64 != 0)
    p.exact = p.exact && (x.limb[dropped / 64] & ((std::uint64_t{1} << (dropped % 64)) - 1)) == 0;
  return p;
}

constexpr std::array<PowerOfTen, kMaxPower - kMinPower + 1> MakePowers() {
  std::array<PowerOfTen, kMaxPower - kMinPower + 1> table{};
  Big x;
  x.limb[0] = 1;
  for (int k = 0; k <= kMaxPower; ++k, MultiplySmall(x, 10)) table[k - kMinPower] = Top(x, 0);
  // 10^-n = 2^-n 2^-M (2^M / 5^n), M = 1279; floor(floor(y / 5) / 5) = floor(y / 25), so the
  // repeated floors are floor(2^M / 5^n), which keeps more than 500 bits at n = 309. Never exact.
  constexpr int kM = kBigBits - 1;
  Big y;
  y.limb[19] = std::uint64_t{1} << 63;
  for (int n = 1; n <= -kMinPower; ++n) {
    DivideSmall(y, 5);
    PowerOfTen p = Top(y, -n - kM);
    p.exact = false;
    table[-n - kMinPower] = p;
  }
  return table;
}

constexpr std::array<PowerOfTen, kMaxPower - kMinPower + 1> kPowers = MakePowers();
static_assert(kPowers[0 - kMinPower].hi == std::uint64_t{1} << 63 &&
              kPowers[0 - kMinPower].lo == 0 && kPowers[0 - kMinPower].exponent == -127 &&
              kPowers[55 - kMinPower].exact && !kPowers[56 - kMinPower].exact);

constexpr std::uint64_t kTen[19] = {1,
                                    10,
                                    100,
                                    1000,
                                    10000,
                                    100000,
                                    1000000,
                                    10000000,
                                    100000000,
                                    1000000000,
                                    10000000000,
                                    100000000000,
                                    1000000000000,
                                    10000000000000,
                                    100000000000000,
                                    1000000000000000,
                                    10000000000000000,
                                    100000000000000000,
                                    1000000000000000000};

// floor(e log10 2) for |e| <= 2620 (315653 / 2^20 = log10 2 to 2e-8; >> floors a negative).
constexpr int FloorLog10Pow2(int e) { return (e * 315653) >> 20; }

// The high and low 64 bits of a b.
inline std::uint64_t MultiplyHigh(std::uint64_t a, std::uint64_t b, std::uint64_t& low) {
  const u128 product = static_cast<u128>(a) * b;
  low = static_cast<std::uint64_t>(product);
  return static_cast<std::uint64_t>(product >> 64);
}

// The `digits` significant digits of f 2^q (f nonzero), rounded to nearest (a tie to even), as
// an integer m of exactly `digits` digits and the decimal exponent e of the first; false where
// the product's error leaves the rounding undecided (the file's comment).
bool RoundDigits(std::uint64_t f, int q, int digits, std::uint64_t& m, int& e) {
  const int shift = __builtin_clzll(f);
  f <<= shift;
  q -= shift;                  // 2^(q + 63) <= |v| < 2^(q + 64)
  e = FloorLog10Pow2(q + 63);  // floor(log10 |v|), or one less
  for (int attempt = 0; attempt < 2; ++attempt) {
    const PowerOfTen& p = kPowers[digits - 1 - e - kMinPower];
    // The product's top 128 bits w2 w1 first, from f hi alone: below the whole f P* by less
    // than 2^64 + 2 units of w1 (f lo < 2^128, f (P* - P) < 2^65), so less than 2 of w2's.
    std::uint64_t w1;
    std::uint64_t w2 = MultiplyHigh(f, p.hi, w1);
    // |v| 10^k = (w2 w1 w0) 2^(q + exponent): the fraction is the low `t` bits of w2, w1, w0.
    const int t = -(q + p.exponent) - 128;
    if (t < 2 || t > 63) return false;  // not reached: the value is 10^(d-1)..10^(d+1)
    if ((w2 >> t) >= kTen[digits]) {    // the estimate was one low
      ++e;
      continue;
    }
    const std::uint64_t mask = (std::uint64_t{1} << t) - 1, half = std::uint64_t{1} << (t - 1);
    std::uint64_t fraction = w2 & mask;
    bool up = fraction > half || (fraction == half && w1 != 0);
    if (fraction + 2 >= half && fraction <= half && !up) {
      // Within the error of the half: the whole 192-bit product f P, below f P* by less than
      // 2^65 units of w0.
      std::uint64_t w0;
      const std::uint64_t carry = MultiplyHigh(f, p.lo, w0);
      w1 += carry;
      w2 += w1 < carry;
      fraction = w2 & mask;
      if (fraction > half || (fraction == half && (w1 | w0) != 0)) {
        up = true;
      } else if (fraction == half) {
        up = !p.exact || (w2 >> t) % 2 == 1;  // inexact: the exact product is above the half
      } else if (fraction == half - 1 && w1 >= ~std::uint64_t{1}) {
        return false;  // within 2^65 below the half
      }
    }
    m = (w2 >> t) + up;
    if (m == kTen[digits]) m = kTen[digits - 1], ++e;  // 9.99..5 -> 10.0
    return m >= kTen[digits - 1] && m < kTen[digits];
  }
  return false;
}

constexpr char kDigitPairs[] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

// The 8 decimal digits of n < 10^8 (leading zeros included), first digit in the lowest byte, as
// values 0..9: the halves of 4, of 2 and of 1 digit split in every lane at once (x / 10^4 as
// x * 109951163 >> 40, n / 100 as n * 5243 >> 19 for n < 10^4, n / 10 as n * 103 >> 10 for
// n < 100).
std::uint64_t EightDigits(std::uint32_t n) {
  const std::uint64_t x = n;
  const std::uint64_t fours = (x << 32) - ((x * 109951163) >> 40) * ((10000ULL << 32) - 1);
  const std::uint64_t twos =
      (fours << 16) - (((fours * 5243) >> 19) & 0x7F0000007FULL) * ((100ULL << 16) - 1);
  return (twos << 8) - (((twos * 103) >> 10) & 0xF000F000F000FULL) * ((10ULL << 8) - 1);
}

// Trailing zeros of the 8 digits of EightDigits's word (nonzero).
int TrailingZeroDigits(std::uint64_t word) { return __builtin_clzll(word) / 8; }

// Stores the bytes of a word at p (lowest byte first).
template <typename Word>
void Store(char* p, Word w) {
  std::memcpy(p, &w, sizeof w);
}

// The 16 characters of `text` at p with a point after the first `before` (0 to 16): 17 bytes.
void StoreWithPoint(char* p, u128 text, int before) {
  if (before >= 16) {
    Store(p, text);
    p[16] = '.';
    return;
  }
  const u128 head = text & ((static_cast<u128>(1) << (8 * before)) - 1);
  Store(p, head | static_cast<u128>('.') << (8 * before) | (text - head) << 8);
  p[16] = static_cast<char>(text >> 120);
}

}  // namespace

char* WriteDigits(char* first, double v, int digits) {
  std::uint64_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  char* p = first;
  if (bits >> 63) *p++ = '-';
  const int biased = static_cast<int>((bits >> 52) & 0x7ff);
  std::uint64_t f = bits & ((std::uint64_t{1} << 52) - 1);
  if (biased == 0x7ff)  // inf, nan
    return std::to_chars(first, first + MaxDigitsChars(digits), v, std::chars_format::general,
                         digits)
        .ptr;
  if (biased == 0 && f == 0) {
    *p = '0';
    return p + 1;
  }
  if (biased != 0) f |= std::uint64_t{1} << 52;
  std::uint64_t m = 0;
  int e = 0;
  if (!RoundDigits(f, biased == 0 ? -1074 : biased - 1075, digits, m, e))
    return std::to_chars(first, first + MaxDigitsChars(digits), v, std::chars_format::general,
                         digits)
        .ptr;
  // The digits as text, first digit in the lowest byte: at 17 digits the first in `lead`, then
  // 16 in `text` (the rest of m 10^(16 - digits) at fewer, so left-aligned); `significant`
  // digits in all without the trailing zeros. Then %g's layout: d.ddde+XX outside
  // 1e-4 <= |v| < 10^digits, else fixed. Every part is stored from registers, whole words (past
  // the end: kDigitsRoom), and never read back.
  char lead = 0;
  if (digits == 17) {
    lead = static_cast<char>('0' + m / kTen[16]);
    m %= kTen[16];
  } else {
    m *= kTen[16 - digits];
  }
  const std::uint64_t upper = EightDigits(static_cast<std::uint32_t>(m / 100000000)),
                      lower = EightDigits(static_cast<std::uint32_t>(m % 100000000));
  const int significant = (lead != 0) + (lower != 0   ? 16 - TrailingZeroDigits(lower)
                                         : upper != 0 ? 8 - TrailingZeroDigits(upper)
                                                      : 0);
  constexpr std::uint64_t kZeros = 0x3030303030303030ULL;
  const u128 text = (upper + kZeros) | static_cast<u128>(lower + kZeros) << 64;
  if (e < 0 && e >= -4) {  // 0.000ddd
    Store(p, 0x303030303030ULL << 16 | std::uint64_t{'.'} << 8 | '0');
    p += 1 - e;
    if (lead != 0) *p++ = lead;
    Store(p, text);
    return p + significant - (lead != 0);
  }
  if (lead != 0) *p++ = lead;
  if (e < 0 || e >= digits) {
    if (lead != 0) {
      *p = '.';
      Store(p + 1, text);
    } else {
      StoreWithPoint(p, text, 1);
    }
    p += significant > 1 ? significant + 1 - (lead != 0) : 1 - (lead != 0);
    const int x = e < 0 ? -e : e;
    std::uint64_t exponent = 'e' | (e < 0 ? '-' : '+') << 8;
    if (x >= 100) {
      exponent |= static_cast<std::uint64_t>('0' + x / 100) << 16;
      exponent |= static_cast<std::uint64_t>(kDigitPairs[2 * (x % 100)]) << 24;
      exponent |= static_cast<std::uint64_t>(kDigitPairs[2 * (x % 100) + 1]) << 32;
      Store(p, exponent);
      return p + 5;
    }
    exponent |= static_cast<std::uint64_t>(kDigitPairs[2 * x]) << 16;
    exponent |= static_cast<std::uint64_t>(kDigitPairs[2 * x + 1]) << 24;
    Store(p, exponent);
    return p + 4;
  }
  // ddd.ddd: the first e + 1 digits (zeros where the digits end), the point, the rest.
  const int whole = e + 1;
  StoreWithPoint(p, text, whole - (lead != 0));
  return p + (significant <= whole ? whole : significant + 1) - (lead != 0);
}

}  // namespace flightsim
