// Bad `aerodynamics.tables`: each a one-line InputError naming the file, the line, the key and
// the legal values.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "flightsim/aircraft_file.hpp"
#include "flightsim/errors.hpp"
#include "tables_fixtures.hpp"

namespace flightsim {
namespace {

using testing::NavionWithAerodynamics;

const std::string kGood = testing::SmallTables("linear");

// kGood with `from` replaced by `to`: the file must fail at the line holding `at` (in the
// result) with `message` after "tables.yaml:LINE: ".
void ExpectError(const std::string& from, const std::string& to, const std::string& at,
                 const std::string& message) {
  std::string aero = kGood;
  const std::size_t p = aero.find(from);
  ASSERT_NE(p, std::string::npos) << from;
  aero.replace(p, from.size(), to);
  const std::string text = NavionWithAerodynamics(aero);
  const std::size_t where = text.find(at);
  ASSERT_NE(where, std::string::npos) << at;
  const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + where, '\n'));
  try {
    ParseAircraft(text, "tables.yaml");
    ADD_FAILURE() << "loaded; expected: " << message;
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "tables.yaml:" + std::to_string(line) + ": " + message);
  }
}

TEST(TablesAeroErrors, TheGoodFileLoads) {
  EXPECT_TRUE(testing::ParseTables(NavionWithAerodynamics(kGood)).aerodynamics->tables);
}

TEST(TablesAeroErrors, BreakpointsNotStrictlyIncreasing) {
  ExpectError("[0.0, 0.1, 0.3]", "[0.0, 0.3, 0.3]", "alpha: [0.0, 0.3, 0.3]",
              "aerodynamics.tables.CL[0].breakpoints.alpha[2]: breakpoints must be strictly "
              "increasing, got 0.3 after 0.3");
  ExpectError("[0.0, 0.1, 0.3]", "[0.0]", "alpha: [0.0]",
              "aerodynamics.tables.CL[0].breakpoints.alpha: needs at least 2 breakpoints, got 1");
}

TEST(TablesAeroErrors, SizeNotMatchingTheBreakpoints) {
  ExpectError("[1, 2, 3, 5, 7, 9]", "[1, 2, 3, 5, 7]", "values: [1, 2, 3, 5, 7]",
              "aerodynamics.tables.Cm[0].values: has 5 values, its breakpoints need 6 (2 alpha x "
              "3 elevator)");
}

TEST(TablesAeroErrors, NanOrNotANumber) {
  ExpectError("[1.0, 3.0, 4.0]", "[1.0, .nan, 4.0]", "values: [1.0, .nan",
              "aerodynamics.tables.CL[0].values[1]: must be a finite number, got .nan");
  ExpectError("[1.0, 3.0, 4.0]", "[1.0, high, 4.0]", "values: [1.0, high",
              "aerodynamics.tables.CL[0].values[1]: expected a number, got 'high'");
  ExpectError("[0.0, 0.1, 0.3]", "[0.0, 0.1, .inf]", "alpha: [0.0, 0.1, .inf]",
              "aerodynamics.tables.CL[0].breakpoints.alpha[2]: must be a finite number, got .inf");
  ExpectError("[1.0, 3.0, 4.0]", "[1.0, 3.0, 4.0e5]", "values: [1.0, 3.0, 4.0e5]",
              "aerodynamics.tables.CL[0].values[2]: must be in [-1000, 1000] (coefficients of "
              "real aircraft are below 100), got 4.0e5");
}

TEST(TablesAeroErrors, UnknownVariable) {
  ExpectError(
      "{ alpha: [0.0, 0.1, 0.3] }", "{ angle: [0.0, 0.1, 0.3] }", "{ angle:",
      "aerodynamics.tables.CL[0].breakpoints.angle: unknown key; allowed here: alpha, beta, "
      "mach, elevator, aileron, rudder, p_hat, q_hat, r_hat");
  ExpectError("        extrapolate: linear\n", "        extrapolate: linear\n        times: v\n",
              "times: v",
              "aerodynamics.tables.CL[0].times: must be one of p_hat, q_hat, r_hat, "
              "alphadot_hat, got v");
}

TEST(TablesAeroErrors, UnknownExtrapolationRule) {
  ExpectError("extrapolate: linear", "extrapolate: clamp", "extrapolate: clamp",
              "aerodynamics.tables.CL[0].extrapolate: must be one of hold, linear, refuse, got "
              "clamp");
}

TEST(TablesAeroErrors, MissingOrForeignCoefficient) {
  ExpectError("    Cn: [{ breakpoints: { beta: [0, 1] }, values: [0, 0] }]\n", "", "  tables:",
              "aerodynamics.tables.Cn: required key is missing (axes: stability takes CL, CD, "
              "CY, Cl, Cm, Cn)");
  ExpectError("    CD: [", "    CX: [", "CX:",
              "aerodynamics.tables.CX: not in this set (axes: stability takes CL, CD, CY, Cl, "
              "Cm, Cn)");
  ExpectError("axes: stability", "axes: wind", "axes: wind",
              "aerodynamics.tables.axes: must be one of body, stability, got wind");
  ExpectError("    Cl: [{ breakpoints: { beta: [0, 1] }, values: [0, 0] }]\n", "    Cl: []\n",
              "Cl: []",
              "aerodynamics.tables.Cl: expected a list of at least one table {breakpoints, "
              "values}, got an empty list");
}

TEST(TablesAeroErrors, BuildUpTermsBesideTables) {
  ExpectError("  tables:\n", "  lift: { CLa: 5.0 }\n  tables:\n", "lift:",
              "aerodynamics.lift: not allowed with aerodynamics.tables (the model gives it)");
}

TEST(TablesAeroErrors, TooManyVariables) {
  ExpectError("{ alpha: [0.0, 0.2], elevator: [-0.2, 0.0, 0.2] }",
              "{ alpha: [0, 1], elevator: [0, 1], beta: [0, 1], mach: [0, 1], rudder: [0, 1] }",
              "alpha: [0, 1], elevator",
              "aerodynamics.tables.Cm[0].breakpoints: needs 1 to 4 independent variables, got 5");
}

}  // namespace
}  // namespace flightsim
