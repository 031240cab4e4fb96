// Checks of `--units imperial` tables (tests/test_table_units.cpp, test_cli_units_*.cpp): a
// printed imperial number against the SI one converted by the exact definitions, 1 ft =
// 0.3048 m, 1 kt = 1852/3600 m/s, 1 lbf = 0.45359237 kg x 9.80665 m/s^2 = 4.4482216152605 N,
// 1 slug = 1 lbf s^2/ft, within the rounding of both prints.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.hpp"

namespace flightsim::testing {

constexpr double kFt = 0.3048, kKt = 1852.0 / 3600.0, kLbf = 0.45359237 * 9.80665;
constexpr double kSlug = kLbf / kFt;

// Half a unit of the last digit of a number as printed ("12.50": 0.005; "1.5e+03": 50).
inline double HalfLastDigit(const std::string& printed) {
  const std::size_t e = printed.find_first_of("eE");
  const std::string mantissa = printed.substr(0, e);
  const std::size_t dot = mantissa.find('.');
  const int decimals = dot == std::string::npos ? 0 : static_cast<int>(mantissa.size() - dot - 1);
  const int exponent = e == std::string::npos ? 0 : std::stoi(printed.substr(e + 1));
  return 0.5 * std::pow(10.0, exponent - decimals);
}

// The imperial print `imperial` is the SI print `si` divided by `factor`, within the rounding
// of both prints (half a last digit each, the SI one carried through the factor).
inline void ExpectConverted(const std::string& si, const std::string& imperial, double factor,
                            const std::string& what) {
  const double tolerance = HalfLastDigit(imperial) + HalfLastDigit(si) / factor;
  EXPECT_NEAR(std::stod(imperial), std::stod(si) / factor, tolerance * (1 + 1e-9)) << what;
}

// The first line of `text` starting with `start`.
inline std::string Line(const std::string& text, const std::string& start) {
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (line.rfind(start, 0) == 0) return line;
  ADD_FAILURE() << "no line starting '" << start << "' in\n" << text;
  return "";
}

// The sub-matches of `pattern` in the first line of `text` starting with `start`, the whole
// match first; where the line does not match, a failure and "nan" for each (the checks of the
// numbers fail too, nothing reads past the end).
inline std::vector<std::string> Groups(const std::string& text, const std::string& start,
                                       const std::regex& pattern) {
  const std::string line = Line(text, start);
  std::smatch m;
  if (!std::regex_search(line, m, pattern)) {
    ADD_FAILURE() << "no match in '" << line << "'";
    return std::vector<std::string>(pattern.mark_count() + 1, "nan");
  }
  return std::vector<std::string>(m.begin(), m.end());
}

// A run that must succeed.
inline CliResult Ok(const std::string& args) {
  const CliResult r = RunCli(args);
  EXPECT_EQ(r.status, 0) << args << "\n" << r.err;
  return r;
}

}  // namespace flightsim::testing
