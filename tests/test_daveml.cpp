// DAVE-ML reader (include/flightsim/daveml.hpp): the F-16's static check-cases, the compiled
// program on ceres::Jet against central differences, units, every bad-input class, and the
// `flightsim check` command.
#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "cli_runner.hpp"
#include "flightsim/daveml.hpp"

namespace flightsim {
namespace {

using testing::Data;
using testing::ExpectCliError;
using testing::RunCli;

std::string Fixture(const std::string& name) {
  return std::string(FLIGHTSIM_TEST_DATA_DIR) + "/daveml/" + name;
}

void ExpectEveryShotPasses(const std::string& file, std::size_t shots) {
  const std::vector<daveml::ShotResult> results = daveml::RunCheckCases(daveml::LoadModel(file));
  ASSERT_EQ(results.size(), shots) << file;
  for (const daveml::ShotResult& r : results)
    EXPECT_TRUE(r.pass) << r.name << ": " << r.worst_output << " off by " << r.worst_error
                        << ", tolerance " << r.tolerance;
}

TEST(Daveml, F16AerodynamicsPassesAll16StaticShots) {
  ExpectEveryShotPasses(Data("F16_aero.dml"), 16);
}

TEST(Daveml, F16PropulsionPassesAll9StaticShots) { ExpectEveryShotPasses(Data("F16_prop.dml"), 9); }

// Every intermediate variable the files list (internalValues, no tolerance given): the files
// print them with up to 16 significant digits from the same arithmetic, so only rounding of a
// few operations may differ (seen: 4e-15 in the aero file, 2e-12 lbf on thrusts of 1e4 lbf);
// 1e-12 relative to max(1, |value|) keeps a margin while a wrong cell, operator or order of
// evaluation would be off by far more.
void ExpectInternalValues(const std::string& file, std::size_t count) {
  const daveml::Model m = daveml::LoadModel(file);
  std::size_t checked = 0;
  for (const daveml::StaticShot& shot : m.shots) {
    daveml::Workspace<double> w(m);
    for (const daveml::CheckSignal& in : shot.inputs) w.slots[in.slot] = in.value;
    daveml::Evaluate(m, w);
    for (const daveml::CheckSignal& v : shot.internals) {
      EXPECT_NEAR(w.slots[v.slot], v.value, 1e-12 * std::max(1.0, std::abs(v.value)))
          << shot.name << ": " << m.variables[v.slot].id;
      ++checked;
    }
  }
  EXPECT_EQ(checked, count) << file;
}

TEST(Daveml, F16IntermediateVariablesMatchTheFilesInternalValues) {
  ExpectInternalValues(Data("F16_aero.dml"), 800);  // 16 shots x 50 variables
  ExpectInternalValues(Data("F16_prop.dml"), 39);
}

TEST(Daveml, F16InertiaInFileUnitsAndSi) {
  const daveml::Model m = daveml::LoadModel(Data("F16_inertia.dml"));
  daveml::Workspace<double> w(m);
  w.slots[m.Slot("CG_PCT_MAC")] = 25.0;  // as the NESC check-cases fly it
  daveml::Evaluate(m, w);
  const std::vector<double>& slots = w.slots;
  const daveml::Variable& mass = m.variables[m.Slot("XMASS")];
  EXPECT_EQ(slots[m.Slot("XMASS")], 637.1595);
  // 20,500 lbm; slug = lbf s^2/ft, exact conversion factors: within a part in 1e9 of the file's
  // rounding of 637.1595 slug.
  EXPECT_NEAR(slots[m.Slot("XMASS")] * mass.si_scale, 20500 * 0.45359237, 20500 * 0.4536 * 1e-6);
  // (35 - 25) % of the 11.32 ft chord, forward of the moment reference centre
  EXPECT_NEAR(slots[m.Slot("DXCG")], 1.132, 1e-12);
  EXPECT_NEAR(slots[m.Slot("DXCG")] * m.variables[m.Slot("DXCG")].si_scale, 1.132 * 0.3048, 1e-12);
}

TEST(Daveml, UnitsToSi) {
  const double ft = 0.3048, lbf = 4.4482216152605, deg = M_PI / 180.0;
  const std::vector<std::pair<std::string, double>> rows = {
      {"nd", 1.0},         {"ft", ft},           {"ft_s", ft},
      {"ft2", ft * ft},    {"deg", deg},         {"_deg", 1.0 / deg},
      {"rad_s", 1.0},      {"s_rad", 1.0},       {"lbf", lbf},
      {"ftlbf", ft * lbf}, {"slug", lbf / ft},   {"slugft2", lbf * ft},
      {"pct", 0.01},       {"deg_ft", deg / ft}, {"nmi_h", 1852.0 / 3600.0}};
  for (const auto& [units, si] : rows) {
    const std::optional<double> got = daveml::UnitsToSi(units);
    ASSERT_TRUE(got.has_value()) << units;
    EXPECT_NEAR(*got, si, 1e-12 * si) << units;  // products of exact factors: rounding only
  }
  // The last four overflow or underflow a double (3600^198, 0.0254^396): no unit (#27).
  for (const char* bad : {"", "furlong", "ft_", "ft_s_s", "nim_h", "ft999", "h99h99", "h99_h99",
                          "_h99h99", "in99in99in99in99"})
    EXPECT_FALSE(daveml::UnitsToSi(bad).has_value()) << bad;
}

// The F-16 aerodynamic program's Jacobian in ceres::Jet against central differences, at a
// point inside every table cell (no breakpoint, beta != 0, away from the abs/piecewise kinks).
TEST(Daveml, F16AeroJetDerivativesEqualCentralDifferences) {
  const daveml::Model aero = daveml::LoadModel(Data("F16_aero.dml"));
  const std::vector<std::string> inputs = {"vt", "alpha", "beta", "p",  "q",
                                           "r",  "el",    "ail",  "rdr"};
  const std::vector<double> point = {412.0, 7.3, 3.1, 0.11, 0.053, -0.071, -3.7, 2.9, -4.3};
  const std::vector<std::string> outputs = {"cx", "cy", "cz", "cl", "cm", "cn"};
  constexpr int kN = 9;
  using Jet = ceres::Jet<double, kN>;
  daveml::Workspace<Jet> jw(aero);
  for (int i = 0; i < kN; ++i) jw.slots[aero.Slot(inputs[i])] = Jet(point[i], i);
  daveml::Evaluate(aero, jw);
  const std::vector<Jet>& jets = jw.slots;

  auto evaluate = [&](const std::vector<double>& x) {
    daveml::Workspace<double> w(aero);
    for (int i = 0; i < kN; ++i) w.slots[aero.Slot(inputs[i])] = x[i];
    daveml::Evaluate(aero, w);
    return w.slots;
  };
  // Step 1e-4 in the file's units (ft/s, deg, rad/s) stays inside each table cell (the nearest
  // breakpoint is 0.7 deg away). Within a cell every output is a polynomial of degree <= 2 in
  // each table input (so the central difference has no truncation error there), and 1/vt's
  // third-derivative term is ~h^2/vt^3 ~ 1e-16. What is left is rounding: ~1e-16 * |output| <=
  // 3 divided by 2h, ~2e-12; 1e-8 holds it with margin while being far below any derivative
  // (the smallest nonzero here is ~1e-4).
  constexpr double kStep = 1e-4, kTolerance = 1e-8;
  for (int i = 0; i < kN; ++i) {
    std::vector<double> up = point, down = point;
    up[i] += kStep;
    down[i] -= kStep;
    const std::vector<double> fu = evaluate(up), fd = evaluate(down);
    for (const std::string& out : outputs) {
      const int s = aero.Slot(out);
      const double numeric = (fu[s] - fd[s]) / (2 * kStep);
      EXPECT_NEAR(jets[s].v[i], numeric, kTolerance) << "d " << out << " / d " << inputs[i];
    }
  }
  const std::vector<double> f = evaluate(point);
  // The same operations on the values; the compiler may contract them differently (fused
  // multiply-add) in the Jet code, so a few ulps of outputs below 3 may differ.
  for (const std::string& out : outputs)
    EXPECT_NEAR(jets[aero.Slot(out)].a, f[aero.Slot(out)], 1e-14) << out;
}

TEST(Daveml, ProgramHoldsAndLimitsAsTheFileSays) {
  // vt has minValue 0.1 (no division by zero); alpha's tables do not extrapolate (neither).
  const daveml::Model aero = daveml::LoadModel(Data("F16_aero.dml"));
  daveml::Workspace<double> w(aero);
  for (const char* id : {"vt", "alpha", "beta", "p", "q", "r", "el", "ail", "rdr"})
    w.slots[aero.Slot(id)] = 0.0;
  w.slots[aero.Slot("q")] = 1.0;
  daveml::Evaluate(aero, w);
  EXPECT_EQ(w.slots[aero.Slot("vt")], 0.1);
  EXPECT_TRUE(std::isfinite(w.slots[aero.Slot("cm")]));
  daveml::Workspace<double> high = w, top = w;
  high.slots[aero.Slot("alpha")] = 60.0;
  top.slots[aero.Slot("alpha")] = 45.0;
  daveml::Evaluate(aero, high);
  daveml::Evaluate(aero, top);
  EXPECT_EQ(high.slots[aero.Slot("czt")], top.slots[aero.Slot("czt")]);
  EXPECT_EQ(top.slots[aero.Slot("czt")], -2.229);  // the last alpha breakpoint's value
}

TEST(Daveml, OperatorAndExtrapolationFixturesPassTheirHandShots) {
  ExpectEveryShotPasses(Fixture("operators.dml"), 3);
  ExpectEveryShotPasses(Fixture("extrapolate.dml"), 3);
  // A piecewise with no true piece and no otherwise is NaN, never a silent zero.
  const daveml::Model m = daveml::LoadModel(Fixture("operators.dml"));
  daveml::Workspace<double> w(m);
  w.slots[m.Slot("x")] = 2.0;
  w.slots[m.Slot("z")] = 3.0;
  daveml::Evaluate(m, w);
  EXPECT_TRUE(std::isnan(w.slots[m.Slot("o5")]));
}

TEST(Daveml, TablesOnTheSameBreakpointsShareOneLookup) {
  // 18 tables over alpha, beta, |beta| and elevator: each variable is located on its
  // breakpoints once per evaluation (alpha on ALPHA1, |beta| on BETA1, beta on BETA2, el on DE1).
  const daveml::Model aero = daveml::LoadModel(Data("F16_aero.dml"));
  EXPECT_EQ(aero.tables.size(), 18u);
  EXPECT_EQ(aero.lookups.size(), 4u);
}

// Mutations of a good file, each one wrong in one place.
TEST(Daveml, MutatedFileErrorsNameTheElementAndLine) {
  const std::string good = testing::ReadAll(Fixture("good.dml"));
  struct Row {
    const char* from;
    const char* to;
    const char* message;
  };
  const std::vector<Row> rows = {
      {"<bpRef bpID=\"X\"/>", "<bpRef bpID=\"Y\"/>",
       "m.dml:13: bpRef: bpID 'Y' names no breakpointDef"},
      {"<bpRef bpID=\"X\"/>", "<bpRef bpID=\"X\"/><bpRef bpID=\"X\"/>",
       "m.dml:12: griddedTableDef: table 'f' has 2 breakpoint sets, its function 1 "
       "independentVarRefs"},
      {"extrapolate=\"neither\"", "extrapolate=\"sideways\"",
       "m.dml:9: independentVarRef: extrapolate='sideways' not supported"},
      {"units=\"deg\"", "units=\"deg_\"", "m.dml:5: variableDef: units 'deg_' not known"},
      {"<dependentVarRef varID=\"y\"/>", "<dependentVarRef varID=\"x\"/>",
       "m.dml:8: function: input 'x' is a function's output"},
      {"<signalValue>2</signalValue>", "<signalValue>2 m</signalValue>",
       "m.dml:24: signalValue: '2 m' is not a finite number"},
      {"<signalUnits>deg</signalUnits>", "<signalUnits>rad</signalUnits>",
       "m.dml:21: signalUnits: units 'rad' of signal 'x' differ from its variableDef's 'deg'"},
  };
  for (const Row& r : rows) {
    try {
      daveml::ParseModel(testing::Replace(good, r.from, r.to), "m.dml");
      ADD_FAILURE() << r.to << " loaded";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(r.message), std::string::npos) << e.what();
    }
  }
}

// Every bad-input class: one line naming the file, the line and the element.
TEST(Daveml, BadInputsAreOneLineWithFileLineAndElement) {
  struct Row {
    const char* file;
    const char* message;
  };
  const std::vector<Row> rows = {
      {"cycle.dml", "cycle.dml:16: ci: variable 'a' is defined in a cycle"},
      {"unknown_variable.dml", "unknown_variable.dml:9: ci: varID 'nosuch' names no variableDef"},
      {"used_before_defined.dml",
       "used_before_defined.dml:10: ci: variable 'u' (line 6) used before it is defined"},
      {"unknown_units.dml", "unknown_units.dml:6: variableDef: units 'furlong' not known"},
      // 3600^198 is past a double: no unit (#27 item 6).
      {"unit_past_double.dml", "unit_past_double.dml:6: variableDef: units 'h99h99' not known"},
      // Numbers past a double, or below its smallest normal, say so (#27 item 6).
      {"breakpoint_past_double.dml",
       "breakpoint_past_double.dml:7: bpVals: value 3 '1e400' is past the largest double "
       "(1.8e308)"},
      {"breakpoint_below_double.dml",
       "breakpoint_below_double.dml:7: bpVals: value 2 '1e-400' is below the smallest normal "
       "double (2.2e-308) and not 0"},
      {"table_size.dml",
       "table_size.dml:14: dataTable: table 'f' has 2 values, its breakpoints need 3"},
      {"breakpoints_not_increasing.dml",
       "breakpoints_not_increasing.dml:7: bpVals: breakpointDef 'X' breakpoints not strictly "
       "increasing (1 after 2)"},
      {"table_nan.dml", "table_nan.dml:14: dataTable: value 2 'nan' is not finite"},
      {"table_not_number.dml",
       "table_not_number.dml:14: dataTable: value 3 'four' is not a number"},
      {"unsupported_mathml.dml", "unsupported_mathml.dml:9: sin: MathML element not supported"},
      {"unsupported_daveml.dml",
       "unsupported_daveml.dml:7: ungriddedTableDef: DAVE-ML element not supported"},
      {"not_well_formed.dml", "not_well_formed.dml:7: not well-formed XML: mismatched tag"},
      {"missing.dml", "missing.dml: cannot read the DAVE-ML file: No such file or directory"},
      {"", "daveml/: is a directory, expected a DAVE-ML file"},
  };
  for (const Row& r : rows) {
    try {
      daveml::LoadModel(Fixture(r.file));
      ADD_FAILURE() << r.file << " loaded";
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(r.message), std::string::npos) << what;
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    }
    ExpectCliError("check " + Fixture(r.file), 1, r.message);
  }
}

TEST(Daveml, CheckCommandPassesTheF16AndFailsAWrongShot) {
  for (const char* file : {"F16_aero.dml", "F16_prop.dml"}) {
    const testing::CliResult r = RunCli("check " + Data(file));
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out.find("FAIL"), std::string::npos) << r.out;
    EXPECT_TRUE(r.err.empty()) << r.err;
  }
  const testing::CliResult good = RunCli("check " + Fixture("good.dml") + " --json");
  EXPECT_EQ(good.status, 0) << good.err;
  EXPECT_NE(good.out.find("\"name\": \"x = -1\""), std::string::npos) << good.out;
  EXPECT_NE(good.out.find("\"failed\": 0"), std::string::npos) << good.out;

  const testing::CliResult bad = RunCli("check " + Fixture("failing_shot.dml"));
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.out.find("x = 1.5"), std::string::npos) << bad.out;
  EXPECT_NE(bad.out.find("FAIL"), std::string::npos) << bad.out;
  EXPECT_NE(bad.err.find("failing_shot.dml: 1 of 2 static check-cases fail"), std::string::npos)
      << bad.err;
  ExpectCliError("check " + Data("F16_inertia.dml"), 1, "no checkData staticShot to run");
}

// A fuzz finding: a model of constants and input limits only compiled to a program that pushed
// values on an evaluation stack sized zero.
TEST(Daveml, AModelOfConstantsAndLimitsOnlyEvaluates) {
  const daveml::Model m = daveml::LoadModel(Fixture("constants_only.dml"));
  ASSERT_GE(m.stack_depth, 1);
  daveml::Workspace<double> w(m);
  w.slots[0] = 5.0;  // x, limited to [-1, 1]
  daveml::Evaluate(m, w);
  EXPECT_EQ(w.slots[0], 1.0);
  EXPECT_EQ(w.slots[1], 637.1595);  // the program computes in the file's units
}

// A fuzz finding: a check-case whose look-up variable is 0/0 threw out of RunCheckCases. The
// refusal is now that shot's failure, and the shot before it is still judged.
TEST(Daveml, AShotTheModelRefusesFailsWithTheRefusal) {
  const std::vector<daveml::ShotResult> results =
      daveml::RunCheckCases(daveml::LoadModel(Fixture("shot_refused.dml")));
  ASSERT_EQ(results.size(), 2u);
  EXPECT_TRUE(results[0].pass) << results[0].worst_error;
  EXPECT_TRUE(results[0].refusal.empty());
  EXPECT_FALSE(results[1].pass);
  EXPECT_NE(results[1].refusal.find("table 'X': r = nan outside its breakpoints [0, 2]"),
            std::string::npos)
      << results[1].refusal;

  const testing::CliResult r = RunCli("check " + Fixture("shot_refused.dml"));
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("FAIL: table 'X'"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("1 of 2 static check-cases fail"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace flightsim
