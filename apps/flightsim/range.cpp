#include "range.hpp"

#include <cmath>

#include "flightsim/errors.hpp"
#include "flightsim/number_text.hpp"
#include "units.hpp"

namespace flightsim::cli {

std::optional<std::vector<double>> SplitRange(const std::string& text, const std::string& flag) {
  std::vector<double> parts;
  size_t begin = 0;
  while (true) {
    const size_t colon = text.find(':', begin);
    const std::string piece = text.substr(begin, colon - begin);
    const Decimal plain = ReadDecimal(piece);
    if (plain.fit == DecimalFit::kFits) {
      parts.push_back(plain.value);
    } else if (plain.fit != DecimalFit::kNotDecimal) {
      if (flag.empty()) return std::nullopt;
      throw InputError("'" + piece + "' in '" + text + "' " + DecimalFitText(plain.fit));
    } else {
      const std::optional<double> with_unit =
          flag.empty() ? std::nullopt : ValueInFlagUnit(flag, piece);
      if (!with_unit) return std::nullopt;
      parts.push_back(*with_unit);
    }
    if (colon == std::string::npos) return parts;
    begin = colon + 1;
  }
}

std::vector<double> ParseRange(const std::string& flag, const std::string& text,
                               double max_values) {
  auto fail = [&] {
    throw InputError(flag + ": '" + text + "' must be VALUE or START:STOP:STEP with STEP > 0");
  };
  std::optional<std::vector<double>> split;
  try {
    split = SplitRange(text, flag);
  } catch (const InputError& e) {
    throw InputError(flag + ": " + e.what());
  }
  if (!split) fail();
  const std::vector<double>& parts = *split;
  for (double v : parts)
    if (!std::isfinite(v)) fail();
  if (parts.size() == 1) return parts;
  if (parts.size() != 3 || !(parts[2] > 0) || parts[1] < parts[0]) fail();
  // Counted in double: the cast to long is undefined past its range (1e300 / 1e-300).
  const double count = std::floor((parts[1] - parts[0]) / parts[2] + 1e-9) + 1;
  if (!(count <= max_values))
    throw InputError(flag + ": '" + text + "' gives " + FormatNumber(count) +
                     " values, more than " + FormatNumber(max_values) + "; use a larger STEP");
  const long n = static_cast<long>(count);
  std::vector<double> values;
  for (long i = 0; i < n; ++i) values.push_back(parts[0] + i * parts[2]);
  return values;
}

}  // namespace flightsim::cli
