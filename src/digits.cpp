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
//
// Each precision is one instantiation of the same template, WriteDigitsOf<D>, chosen once a
// call: its powers of ten, its digit count and its layout's bounds are constants there.
#include "flightsim/digits.hpp"

#include <array>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <utility>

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

// The rounding where the first product leaves it within its error of the half (rare, so out of
// line): the whole 192-bit product f P, below f P* by less than 2^65 units of w0. `rest` and
// `half` are in units of w2's last bit (RoundDigits); `w1` the product's second word; `low` P's
// second word; `odd` the parity of the digits. 1 rounds up, 0 down, -1 undecided (within 2^65
// below the half).
inline int RoundNearHalf(std::uint64_t f, const PowerOfTen& p, std::uint64_t rest,
                         std::uint64_t half, std::uint64_t w1, bool odd) {
  std::uint64_t w0;
  const std::uint64_t carry = MultiplyHigh(f, p.lo, w0);
  w1 += carry;
  rest += w1 < carry;  // no carry out of `rest`: it is at most the half, below its range's top
  if (rest > half || (rest == half && (w1 | w0) != 0)) return 1;
  if (rest == half) return !p.exact || odd;  // inexact: the exact product is above the half
  if (rest == half - 1 && w1 >= ~std::uint64_t{1}) return -1;
  return 0;
}

// The width of the fraction in the product's top word (RoundDigits) at D digits for |v| = f 2^q,
// f's top bit set.
template <int D>
constexpr int FractionWidth(int q) {
  return -(q + kPowers[D - 1 - FloorLog10Pow2(q + 63) - kMinPower].exponent) - 128;
}

// Whether FractionWidth is 2 to 63 (the shifts defined, the half a bit of the word) at every q a
// double has: 2^-1074 = 2^63 2^-1137 up to the largest binade, 2^1023 = 2^63 2^960.
template <int D>
constexpr bool FractionWidthsFit() {
  for (int q = -1137; q <= 960; ++q)
    if (FractionWidth<D>(q) < 2 || FractionWidth<D>(q) > 63) return false;
  return true;
}

// The D significant digits of f 2^q (2^63 <= f < 2^64), rounded to nearest (a tie to even), as an
// integer m of exactly D digits and the decimal exponent e of the first; false where the
// product's error leaves the rounding undecided (the file's comment). The exponent's estimate
// may be one low, so the product's integer part N has D or D + 1 digits; at D + 1 the digits
// are N / 10 and the last digit of N joins the fraction (the rest below the digits, compared
// with a half of 5 units of that digit), so the product is never made twice. Whether to round
// up (for about half the values, at random) and whether the rest lies near the half are
// decided without a branch: as branches they were mispredicted about half the time, a fifth
// of the time of a CSV's number (docs/performance.md).
template <int D, bool kWhole>
inline bool RoundDigits(std::uint64_t f, int q, std::uint64_t& m, int& e) {
  static_assert(FractionWidthsFit<D>());
  constexpr std::uint64_t kLow = kTen[D - 1], kHigh = kTen[D];
  const int e0 = FloorLog10Pow2(q + 63);  // floor(log10 |v|), or one less
  const PowerOfTen& p = kPowers[D - 1 - e0 - kMinPower];
  // The product's top 128 bits w2 w1 first, from f hi alone: below the whole f P* by less than
  // 2^64 + 2 units of w1 (f lo < 2^128, f (P* - P) < 2^65), so less than 2 of w2's.
  std::uint64_t w1;
  const std::uint64_t w2 = MultiplyHigh(f, p.hi, w1);
  // |v| 10^k = (w2 w1 w0) 2^(q + exponent): the fraction is the low `t` bits of w2, w1, w0;
  // t is 2 to 63 at every exponent (FractionWidthsFit, at compile time; in fact 6 to 62), and
  // at most 60 where the integer part has D + 1 digits (at least 10, and w2 < 2^64).
  const int t = FractionWidth<D>(q);
  const std::uint64_t n = w2 >> t, fraction = w2 & ((std::uint64_t{1} << t) - 1);
  const bool longer = n >= kHigh;  // the estimate was one low
  const std::uint64_t tenth = n / 10;
  const std::uint64_t digits = longer ? tenth : n;
  const std::uint64_t rest = longer ? (n - 10 * tenth) << t | fraction : fraction;
  const std::uint64_t half = longer ? std::uint64_t{5} << t : std::uint64_t{1} << (t - 1);
  // Up where rest w1 is above half 0; undecided within the first product's error (2 units of
  // rest) below the half, or on it with w1 = 0.
  int up = (static_cast<u128>(rest) << 64 | w1) > static_cast<u128>(half) << 64;
  if (__builtin_expect(half - rest <= 2 && !up, 0)) {
    if (!kWhole) return false;  // WriteDigitsOf<D, true> decides
    up = RoundNearHalf(f, p, rest, half, w1, digits % 2 == 1);
    if (up < 0) return false;
  }
  m = digits + static_cast<std::uint64_t>(up);
  const bool carry = m == kHigh;  // 9.99..5 -> 10.0
  m = carry ? kLow : m;
  e = e0 + longer + carry;
  return __builtin_expect(m >= kLow && m < kHigh, 1);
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

// The N digits of m < 10^N (1 <= N <= 16; leading zeros included) as values 0..9, the first in
// the lowest byte: beyond 8, the first N - 8 (m / 10^8) and the last 8 made at once, the first
// one or two without the word's lanes.
template <int N>
u128 DigitBytes(std::uint64_t m) {
  if constexpr (N <= 8) {
    return EightDigits(static_cast<std::uint32_t>(m)) >> (8 * (8 - N));
  } else {
    const std::uint64_t head = m / 100000000;
    const std::uint64_t tail = EightDigits(static_cast<std::uint32_t>(m % 100000000));
    std::uint64_t head_bytes;
    if constexpr (N == 9) {
      head_bytes = head;
    } else if constexpr (N == 10) {
      const std::uint64_t tens = (head * 103) >> 10;  // head / 10 for head < 100
      head_bytes = tens | (head - 10 * tens) << 8;
    } else {
      head_bytes = EightDigits(static_cast<std::uint32_t>(head)) >> (8 * (16 - N));
    }
    return head_bytes | static_cast<u128>(tail) << (8 * (N - 8));
  }
}

// The digits of DigitBytes's word up to its last nonzero one (0 for none).
int SignificantBytes(u128 raw) {
  const auto high = static_cast<std::uint64_t>(raw >> 64), low = static_cast<std::uint64_t>(raw);
  if (high != 0) return 16 - static_cast<int>(static_cast<unsigned>(__builtin_clzll(high)) / 8);
  return low != 0 ? 8 - static_cast<int>(static_cast<unsigned>(__builtin_clzll(low)) / 8) : 0;
}

// Stores the bytes of a word at p (lowest byte first).
template <typename Word>
void Store(char* p, Word w) {
  std::memcpy(p, &w, sizeof w);
}

// The 16 characters of `text` at p with a point after the first `before` (0 to 16): the text
// whole, then over it from p + before + 1 the text from its character `before` on, and the
// point between; stores to p + before + 17. (At 16 the second store is the text again, past
// the point, where no caller reads.)
void StoreWithPoint(char* p, u128 text, int before) {
  Store(p, text);
  Store(p + before + 1, text >> (8 * (before & 15)));
  p[before] = '.';
}

// The two characters of n < 100.
std::uint64_t DigitPair(int n) {
  std::uint16_t pair;
  std::memcpy(&pair, kDigitPairs + 2 * n, sizeof pair);
  return pair;
}

// Infinities, NaNs and an undecided rounding: std::to_chars, whose general format at a
// precision is printf's %g.
[[gnu::noinline]] char* WriteByToChars(char* first, double v, int digits) {
  return std::to_chars(first, first + MaxDigitsChars(digits), v, std::chars_format::general, digits)
      .ptr;
}

template <int D, bool kWhole = false>
char* WriteDigitsOf(char* first, double v);

template <int D>
[[gnu::noinline]] char* NearHalf(char* first, double v) {
  return WriteDigitsOf<D, true>(first, v);
}

// WriteDigits at D digits; kWhole: the rounding decided by the whole 192-bit product where the
// first 128 bits leave it near a half (RoundDigits).
template <int D, bool kWhole>
char* WriteDigitsOf(char* first, double v) {
  std::uint64_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  *first = '-';  // kept only for a negative value: the digits start after it, else over it
  char* p = first + (bits >> 63);
  const int biased = static_cast<int>((bits >> 52) & 0x7ff);
  // |v| = f 2^q, f's top bit set.
  std::uint64_t f = bits << 11 | std::uint64_t{1} << 63;
  int q = biased - 1075 - 11;
  if (__builtin_expect(biased == 0x7ff, 0)) return WriteByToChars(first, v, D);  // inf, nan
  if (__builtin_expect(biased == 0, 0)) {                                        // 0, subnormal
    f = bits << 12;
    if (f == 0) {
      *p = '0';
      return p + 1;
    }
    const int shift = __builtin_clzll(f);
    f <<= shift;
    q = -1074 - 12 - shift;
  }
  std::uint64_t m = 0;
  int e = 0;
  if (__builtin_expect(!RoundDigits<D, kWhole>(f, q, m, e), 0)) {
    // Within the first product's error of a half: again with the whole product, out of line
    // (so that nothing is kept across a call on the common path); within its error too (not
    // reached by any CSV number), std::to_chars.
    if constexpr (kWhole) return WriteByToChars(first, v, D);
    return NearHalf<D>(first, v);
  }
  // The digits as text, first digit in the lowest byte: at 17 digits the first in `lead`, then
  // 16 in `text`, else all D (the bytes after them '0'); `significant` digits in all without the
  // trailing zeros. Then %g's layout: d.ddde+XX outside 1e-4 <= |v| < 10^D,
  // else fixed. Every part is stored from registers, whole words (past the end: kDigitsRoom),
  // and never read back.
  constexpr bool kLead = D == 17;
  char lead = 0;
  if (kLead) {
    lead = static_cast<char>('0' + m / kTen[16]);
    m %= kTen[16];
  }
  constexpr int kText = kLead ? 16 : D;
  const u128 raw = DigitBytes<kText>(m);
  const int significant = kLead + SignificantBytes(raw);
  constexpr std::uint64_t kZeros = 0x3030303030303030ULL;
  const u128 text = raw + (static_cast<u128>(kZeros) << 64 | kZeros);
  if (e < 0 && e >= -4) {  // 0.000ddd
    Store(p, 0x303030303030ULL << 16 | std::uint64_t{'.'} << 8 | '0');
    p += 1 - e;
    if (kLead) *p++ = lead;
    Store(p, text);
    return p + significant - kLead;
  }
  if (kLead) *p++ = lead;
  if (e < 0 || e >= D) {
    if (kLead) {
      *p = '.';
      Store(p + 1, text);
    } else {
      StoreWithPoint(p, text, 1);
    }
    p += significant > 1 ? significant + 1 - kLead : 1 - kLead;
    const int x = e < 0 ? -e : e;
    std::uint64_t exponent = 'e' | (e < 0 ? '-' : '+') << 8;
    if (x >= 100) {
      exponent |= static_cast<std::uint64_t>('0' + x / 100) << 16 | DigitPair(x % 100) << 24;
      Store(p, exponent);
      return p + 5;
    }
    Store(p, exponent | DigitPair(x) << 16);
    return p + 4;
  }
  // ddd.ddd: the first e + 1 digits (zeros where the digits end), the point, the rest.
  const int whole = e + 1;
  StoreWithPoint(p, text, whole - kLead);
  return p + (significant <= whole ? whole : significant + 1) - kLead;
}

template <int... D>
constexpr std::array<char* (*)(char*, double), sizeof...(D)> Writers(
    std::integer_sequence<int, D...>) {
  return {&WriteDigitsOf<D + 1>...};
}

// WriteDigitsOf<digits> for digits 1..17, chosen once a call.
constexpr std::array<char* (*)(char*, double), 17> kWriters =
    Writers(std::make_integer_sequence<int, 17>{});

}  // namespace

char* WriteDigits(char* first, double v, int digits) {
  constexpr int kMost = static_cast<int>(kWriters.size());
  if (__builtin_expect(digits < 1 || digits > kMost, 0)) digits = digits < 1 ? 1 : kMost;
  return kWriters[digits - 1](first, v);
}

}  // namespace flightsim
