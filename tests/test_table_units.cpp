// `--units imperial` (units.hpp's InTableUnits): each command's table is its SI table converted
// by the exact definitions, 1 ft = 0.3048 m, 1 kt = 1852/3600 m/s, 1 lbf = 0.45359237 kg x
// 9.80665 m/s^2, 1 slug = 1 lbf s^2/ft; JSON and CSV stay SI.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.hpp"
#include "fixtures.hpp"
#include "table_units_check.hpp"
#include "units.hpp"

namespace flightsim::testing {
namespace {

using cli::InTableUnits;
using cli::SetTableUnits;
using cli::UnitSystem;

// SI per imperial unit, by the imperial unit the table prints.
const std::map<std::string, double>& Factors() {
  static const std::map<std::string, double> f = {
      {"ft", kFt},
      {"kt", kKt},
      {"lbf", kLbf},
      {"slug", kSlug},
      {"slug/ft^3", kSlug / (kFt * kFt * kFt)},
      {"slug/s", kSlug},
      {"slug ft/s", kSlug * kFt},
      {"slug ft^2/s", kSlug * kFt * kFt},
      {"slug ft", kSlug * kFt},
      {"lbf/rad", kLbf},
      {"lbf ft/rad", kLbf * kFt},
      {"lbf ft", kLbf * kFt},
  };
  return f;
}

TEST(TableUnits, ConvertsCompoundUnitsByTheExactDefinitions) {
  SetTableUnits(UnitSystem::kImperial);
  const cli::Shown inertia = InTableUnits(1.0, "kg m^2");
  const cli::Shown density = InTableUnits(1.225, "kg/m^3");
  const cli::Shown speed = InTableUnits(100.0, "m/s");
  const cli::Shown angle = InTableUnits(3.0, "deg");
  SetTableUnits(UnitSystem::kSi);
  EXPECT_EQ(inertia.unit, "slug ft^2");
  // 1 slug ft^2 = 1.3558179483314004 kg m^2 (lbf ft s^2); 1e-15: round-off of the products.
  EXPECT_NEAR(inertia.value, 1 / 1.3558179483314004, 1e-15);
  EXPECT_EQ(density.unit, "slug/ft^3");
  EXPECT_NEAR(density.value, 1.225 / 515.3788183931961, 1e-15);  // ISA sea level, 0.0023769
  EXPECT_EQ(density.extra_decimals, 3);  // a unit 515 times the SI one: three more decimals
  EXPECT_EQ(speed.unit, "kt");
  EXPECT_NEAR(speed.value, 194.38444924406048, 1e-12);
  EXPECT_EQ(angle.unit, "deg");
  EXPECT_EQ(angle.value, 3.0);
  EXPECT_EQ(InTableUnits(5.0, "m").unit, "m");  // back to SI
}

// trim (and every command printing the condition and the trim: modes, derivs): altitude,
// speed, density and thrust.
TEST(TableUnitsCli, TrimTable) {
  const std::string args = "trim " + DataFile("cessna172.yaml") + " --altitude 2000";
  const CliResult si = Ok(args), imperial = Ok(args + " --units imperial");
  const std::regex condition(
      "altitude (\\S+) (\\S+), speed (\\S+) (\\S+), Mach \\S+, density (\\S+) (\\S+),");
  std::smatch a, b;
  const std::string si_line = Line(si.out, "condition"), im_line = Line(imperial.out, "condition");
  ASSERT_TRUE(std::regex_search(si_line, a, condition)) << si_line;
  ASSERT_TRUE(std::regex_search(im_line, b, condition)) << im_line;
  for (int i : {1, 3, 5}) {
    EXPECT_EQ(a[i + 1].str(), std::vector<std::string>({"m", "m/s", "kg/m^3"})[i / 2]);
    ExpectConverted(a[i], b[i], Factors().at(b[i + 1]), b[i + 1]);
  }
  std::istringstream s(Line(si.out, "  thrust")), m(Line(imperial.out, "  thrust"));
  std::string word, si_number, si_unit, im_number, im_unit;
  s >> word >> si_number >> si_unit;
  m >> word >> im_number >> im_unit;
  EXPECT_EQ(si_unit, "N");
  ASSERT_EQ(im_unit, "lbf");
  ExpectConverted(si_number, im_number, kLbf, "thrust");
  // Angles stay in degrees: the alpha line is the same.
  EXPECT_EQ(Line(si.out, "  alpha"), Line(imperial.out, "  alpha"));
  // JSON stays SI.
  EXPECT_EQ(Ok(args + " --json").out, Ok(args + " --json --units imperial").out);
}

// derivs: every dimensional derivative in its imperial unit.
TEST(TableUnitsCli, DerivativesTable) {
  const std::string args = "derivs " + DataFile("navion.yaml");
  const CliResult si = Ok(args), imperial = Ok(args + " --units imperial");
  std::istringstream a(si.out), b(imperial.out);
  const std::regex row("^  (\\w+) +(\\S+) +(\\w+) +(\\S+) (.+)$");
  int rows = 0;
  for (std::string x, y; std::getline(a, x) && std::getline(b, y);) {
    std::smatch p, q;
    if (!std::regex_match(x, p, row)) continue;
    ASSERT_TRUE(std::regex_match(y, q, row)) << y;
    EXPECT_EQ(p[2].str(), q[2].str()) << x;  // nondimensional: the same
    ExpectConverted(p[4], q[4], Factors().at(q[5]), q[5].str() + " " + x);
    ++rows;
  }
  EXPECT_GE(rows, 30);
}

// sweep: altitude, speed, mass and cg columns.
TEST(TableUnitsCli, SweepTable) {
  const std::string args = "sweep " + DataFile("cessna172.yaml") +
                           " --altitude 0:2000:2000 --mass 900:1000:100 --cg 0.05";
  const CliResult si = Ok(args), imperial = Ok(args + " --units imperial");
  EXPECT_NE(imperial.out.find("altitude ft   speed kt"), std::string::npos) << imperial.out;
  EXPECT_NE(imperial.out.find("mass slug    cg ft"), std::string::npos) << imperial.out;
  std::istringstream a(si.out), b(imperial.out);
  std::string x, y;
  std::getline(a, x), std::getline(b, y);  // name
  std::getline(a, x), std::getline(b, y);  // header
  int rows = 0;
  const double factors[] = {kFt, kKt, 1, kSlug, kFt};  // altitude, speed, Mach, mass, cg
  while (std::getline(a, x) && std::getline(b, y)) {
    std::istringstream p(x), q(y);
    for (double f : factors) {
      std::string u, v;
      p >> u, q >> v;
      if (u == "|") p >> u, q >> v;
      ExpectConverted(u, v, f, x + "\n" + y);
    }
    ++rows;
  }
  EXPECT_EQ(rows, 4);
  EXPECT_EQ(Ok(args + " --csv -").out, Ok(args + " --csv - --units imperial").out);
}

// modes: the free response's u, w and v in kt.
TEST(TableUnitsCli, ModesFreeResponse) {
  const std::string args =
      "modes " + DataFile("navion.yaml") + " --perturb u=5,beta=2 --duration 2 --rate 2";
  const CliResult si = Ok(args), imperial = Ok(args + " --units imperial");
  EXPECT_NE(imperial.out.find("    u kt     w kt  q deg/s  theta deg     v kt"), std::string::npos)
      << imperial.out;
  const std::string header = "       t s";
  const std::size_t at_si = si.out.find(header), at_im = imperial.out.find(header);
  ASSERT_NE(at_si, std::string::npos);
  ASSERT_NE(at_im, std::string::npos);
  std::istringstream a(si.out.substr(at_si)), b(imperial.out.substr(at_im));
  std::string x, y;
  std::getline(a, x), std::getline(b, y);
  int rows = 0;
  while (std::getline(a, x) && std::getline(b, y)) {
    std::istringstream p(x), q(y);
    for (int column = 0; column < 10; ++column) {
      std::string u, v;
      p >> u, q >> v;
      const bool speed = column == 1 || column == 2 || column == 5;
      ExpectConverted(u, v, speed ? kKt : 1.0, x + "\n" + y);
    }
    ++rows;
  }
  EXPECT_EQ(rows, 5);
}

TEST(TableUnitsCli, OnlyWhereEveryTableConverts) {
  ExpectCliError("trim " + DataFile("navion.yaml") + " --units metric", 1, "--units");
  // check's table is in the DAVE-ML file's own units: the flag is not its.
  ExpectCliError("check " + DataFile("F16_aero.dml") + " --units imperial", 1, "--units");
}

}  // namespace
}  // namespace flightsim::testing
