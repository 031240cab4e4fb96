#include "loading_flags.hpp"

#include <CLI/CLI.hpp>

#include "flightsim/errors.hpp"
#include "flightsim/number_text.hpp"
#include "range.hpp"
#include "units.hpp"

namespace flightsim::cli {

void AddLoadingOptions(CLI::App* cmd, LoadingOptions& o) {
  cmd->add_option("--mass", o.mass,
                  "Mass, kg (inertia about the file's centre of mass kept, moved to the new one)");
  cmd->add_option("--cg", o.cg,
                  "Centre of mass aft of the file's: X m, or P% (P%MAC) of the mean aerodynamic "
                  "chord aft of its leading edge");
}

CgText SplitCgPercent(const std::string& text) {
  for (const char* suffix : {"%MAC", "%mac", "%"}) {
    const std::string s(suffix);
    if (text.size() > s.size() && text.compare(text.size() - s.size(), s.size(), s) == 0)
      return {text.substr(0, text.size() - s.size()), true};
  }
  return {text, false};
}

CgValues ParseCgRange(const std::string& text, double max_values) {
  if (!SplitCgPercent(text).percent) return {ParseRange("--cg", text, max_values), false};
  // Percent: every piece a plain decimal percentage, its own % suffix optional.
  std::string numbers;
  for (std::size_t begin = 0;;) {
    const std::size_t colon = text.find(':', begin);
    const std::string piece = SplitCgPercent(text.substr(begin, colon - begin)).number;
    if (!IsDecimalNumber(piece))
      throw InputError("--cg: '" + text +
                       "' in %MAC must be P or START:STOP:STEP of plain percentages of the mean "
                       "aerodynamic chord (20:35:5%MAC)");
    numbers += (numbers.empty() ? "" : ":") + piece;
    if (colon == std::string::npos) break;
    begin = colon + 1;
  }
  CgValues cg{ParseRange("--cg", numbers, max_values), true};
  for (double& v : cg.values) v /= 100.0;
  return cg;
}

Loading LoadingOf(const LoadingOptions& o) {
  Loading loading;
  loading.mass = o.mass;
  if (!o.cg) return loading;
  const CgText split = SplitCgPercent(*o.cg);
  const std::string& text = split.number;
  const bool percent = split.percent;
  auto fail = [&] {
    throw InputError("--cg: '" + *o.cg +
                     "' must be a decimal number of metres (or ft) aft of the file's centre of "
                     "mass, or a percentage of the mean aerodynamic chord (25% or 25%MAC)");
  };
  if (percent) {
    // Read as a decimal exponent where it can be, correctly rounded: 21.26% is 0.2126 exactly.
    const bool exponent = text.find_first_of("eE") != std::string::npos;
    const Decimal percentage = ReadDecimal(text);
    if (percentage.fit == DecimalFit::kNotDecimal) fail();
    const Decimal fraction =
        exponent ? Decimal{FitOf(percentage.value / 100.0), percentage.value / 100.0}
                 : ReadDecimal(text + "e-2");
    if (percentage.fit != DecimalFit::kFits || fraction.fit != DecimalFit::kFits)
      throw InputError(
          "--cg: '" + *o.cg + "' " +
          DecimalFitText(percentage.fit != DecimalFit::kFits ? percentage.fit : fraction.fit));
    loading.cg_mac = fraction.value;
    return loading;
  }
  std::optional<double> metres;
  try {
    metres = ValueInFlagUnit("--cg", text);
  } catch (const InputError& e) {
    throw InputError(std::string("--cg: ") + e.what());
  }
  if (!metres) fail();
  loading.cg = metres;
  return loading;
}

}  // namespace flightsim::cli
