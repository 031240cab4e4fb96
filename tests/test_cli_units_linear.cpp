// `--units imperial` on the linear commands (linearize, tf, freq, loop): each imperial number is
// the SI one converted by hand with the exact factors (0.3048 m/ft, 0.3048 m/s per ft/s) to the
// printed digits; the JSON and CSV are byte-identical with and without the flag.
#include <gtest/gtest.h>

#include <cmath>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.hpp"
#include "table_units_check.hpp"

namespace flightsim::testing {
namespace {

// SI per unit of a linear model's table unit: ft and ft/s (u, v, w in ft/s, not kt); ft/s^2;
// the rest (rad, rad/s, g, 1) are the same in both systems.
double SiPerUnit(const std::string& unit) {
  if (unit == "ft" || unit == "ft/s" || unit == "ft/s^2") return kFt;
  return 1.0;
}

// The SI unit an imperial table unit stands for.
std::string SiUnit(const std::string& unit) {
  if (unit == "ft") return "m";
  if (unit == "ft/s") return "m/s";
  if (unit == "ft/s^2") return "m/s^2";
  return unit;
}

// One printed matrix of linearize: its row and column units and its entries as printed.
struct PrintedMatrix {
  std::string title;
  std::vector<std::string> row_units, col_units;
  std::vector<std::vector<std::string>> entries;
};

std::vector<std::string> LabelUnits(const std::string& text) {
  static const std::regex label("\\w+ \\[([^\\]]+)\\]");
  std::vector<std::string> units;
  for (std::sregex_iterator it(text.begin(), text.end(), label), end; it != end; ++it)
    units.push_back((*it)[1]);
  return units;
}

std::vector<PrintedMatrix> Matrices(const std::string& out) {
  std::vector<PrintedMatrix> matrices;
  std::istringstream in(out);
  std::string previous;
  for (std::string line; std::getline(in, line); previous = line) {
    if (line.rfind("  d/dt of", 0) == 0) {
      matrices.push_back({previous, {}, LabelUnits(line), {}});
      continue;
    }
    if (matrices.empty() || line.rfind("  ", 0) != 0 || line.find('[') == std::string::npos)
      continue;
    PrintedMatrix& m = matrices.back();
    const std::size_t close = line.find(']');
    m.row_units.push_back(LabelUnits(line.substr(0, close + 1)).at(0));
    std::istringstream numbers(line.substr(close + 1));
    m.entries.emplace_back();
    for (std::string v; numbers >> v;) m.entries.back().push_back(v);
  }
  return matrices;
}

// linearize: every entry of A and B (full, longitudinal, lateral) is the SI one times its row's
// unit over its column's (x, y, z in ft; u, v, w in ft/s; the rest the same).
TEST(TableUnitsLinear, LinearizeMatrices) {
  const std::string args = "linearize " + Data("navion.yaml");
  const CliResult si = Ok(args), imperial = Ok(args + " --units imperial");
  EXPECT_NE(imperial.out.find("units      imperial: x, y, z in ft, u, v, w in ft/s"),
            std::string::npos)
      << imperial.out;
  EXPECT_EQ(si.out.find("units      imperial"), std::string::npos);
  const std::vector<PrintedMatrix> a = Matrices(si.out), b = Matrices(imperial.out);
  ASSERT_EQ(a.size(), 6u);  // A and B: full, longitudinal, lateral
  ASSERT_EQ(b.size(), a.size());
  int converted = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].title, b[k].title);
    ASSERT_EQ(a[k].entries.size(), b[k].entries.size()) << a[k].title;
    ASSERT_EQ(a[k].col_units.size(), b[k].col_units.size()) << a[k].title;
    for (std::size_t j = 0; j < a[k].col_units.size(); ++j)
      EXPECT_EQ(a[k].col_units[j], SiUnit(b[k].col_units[j])) << a[k].title;
    for (std::size_t i = 0; i < a[k].entries.size(); ++i) {
      EXPECT_EQ(a[k].row_units[i], SiUnit(b[k].row_units[i])) << a[k].title;
      ASSERT_EQ(a[k].entries[i].size(), a[k].col_units.size()) << a[k].title;
      ASSERT_EQ(b[k].entries[i].size(), a[k].col_units.size()) << a[k].title;
      for (std::size_t j = 0; j < a[k].col_units.size(); ++j) {
        const double factor = SiPerUnit(b[k].row_units[i]) / SiPerUnit(b[k].col_units[j]);
        ExpectConverted(a[k].entries[i][j], b[k].entries[i][j], factor,
                        a[k].title + " row " + std::to_string(i) + " column " + std::to_string(j));
        converted += factor != 1.0 && std::stod(a[k].entries[i][j]) != 0.0;
      }
    }
  }
  // The lon A alone has u, w rows against q and theta columns (and the reverse) in ft.
  EXPECT_GE(converted, 20);
  // A's u row, theta column is -g: -9.80665 m/s^2 per rad is -32.1740 ft/s^2 per rad.
  const PrintedMatrix& lon = b[2];
  EXPECT_EQ(lon.title, "A longitudinal (stability axes)");
  EXPECT_EQ(lon.row_units[0], "ft/s");
  EXPECT_EQ(lon.entries[0][3], "-3.21740e+01");
}

TEST(TableUnitsLinear, LinearizeJsonAndCsvStaySi) {
  const std::string args = "linearize " + Data("navion.yaml");
  EXPECT_EQ(Ok(args + " --json").out, Ok(args + " --json --units imperial").out);
  const std::string si_dir = ::testing::TempDir() + "units_lin_si",
                    im_dir = ::testing::TempDir() + "units_lin_imperial";
  ASSERT_EQ(std::system(("mkdir -p " + si_dir + " " + im_dir).c_str()), 0);
  Ok(args + " --csv-dir " + si_dir);
  Ok(args + " --csv-dir " + im_dir + " --units imperial");
  for (const char* name : {"A_full", "B_full", "A_lon", "B_lon", "A_lat", "B_lat"}) {
    const std::string file = std::string("/") + name + ".csv";
    EXPECT_FALSE(ReadAll(si_dir + file).empty()) << name;
    EXPECT_EQ(ReadAll(si_dir + file), ReadAll(im_dir + file)) << name;
  }
}

// The number after `key` on the line starting with `start` ("  DC gain      377.405").
std::string NumberAfter(const std::string& text, const std::string& start) {
  std::istringstream line(Line(text, start).substr(start.size()));
  std::string number;
  line >> number;
  return number;
}

// tf of a speed: u / elevator in ft/s per rad; the numerator, gain, DC gain, step final value
// and peak are the SI ones over 0.3048; poles, zeros and times the same.
TEST(TableUnitsLinear, TransferFunctionOfASpeed) {
  const std::string args = "tf " + Data("navion.yaml") + " --output u --residues";
  const CliResult si = Ok(args), imperial = Ok(args + " --units imperial");
  EXPECT_NE(imperial.out.find("transfer function u / elevator (ft/s per rad)"), std::string::npos)
      << imperial.out;
  for (const char* start : {"  gain", "  DC gain", "    final value", "    peak"})
    ExpectConverted(NumberAfter(si.out, start), NumberAfter(imperial.out, start), kFt, start);
  // The numerator's coefficients, term by term (the s^3 one, 1.8e-11 m/s per rad, is the
  // model's X_de rounded to about 0: scaled like the rest).
  std::istringstream a(Line(si.out, "  numerator").substr(13)),
      b(Line(imperial.out, "  numerator").substr(13));
  std::vector<std::string> p, q;
  for (std::string t; a >> t;) p.push_back(t);
  for (std::string t; b >> t;) q.push_back(t);
  ASSERT_EQ(p.size(), q.size()) << Line(imperial.out, "  numerator");
  // A coefficient token starts with a digit, or a '-' then a digit (the first term's sign);
  // "s^3", "+" and "-" are the same in both prints.
  auto number = [](const std::string& t) {
    const std::size_t d = t.size() > 1 && t[0] == '-' ? 1 : 0;
    return std::isdigit(static_cast<unsigned char>(t[d])) != 0;
  };
  for (std::size_t k = 0; k < p.size(); ++k) {
    if (number(p[k]))
      ExpectConverted(p[k], q[k], kFt, "numerator term " + std::to_string(k));
    else
      EXPECT_EQ(p[k], q[k]);
  }
  for (const char* same : {"  denominator", "    rise time", "    settling time", "    overshoot"})
    EXPECT_EQ(Line(si.out, same), Line(imperial.out, same));
  // Poles and zeros: the SI ones (a transfer function's roots do not depend on its units).
  auto roots = [](const std::string& out) {
    const std::size_t begin = out.find("  poles"), end = out.find("  partial fractions");
    return out.substr(begin, end - begin);
  };
  EXPECT_EQ(roots(si.out), roots(imperial.out));
  EXPECT_EQ(Ok(args + " --json").out, Ok(args + " --json --units imperial").out);
}

// tf of a length: altitude / elevator in ft per rad.
TEST(TableUnitsLinear, TransferFunctionOfALength) {
  const std::string args = "tf " + Data("navion.yaml") + " --output altitude";
  const CliResult si = Ok(args), imperial = Ok(args + " --units imperial");
  EXPECT_NE(imperial.out.find("altitude / elevator (ft per rad)"), std::string::npos)
      << imperial.out;
  ExpectConverted(NumberAfter(si.out, "  gain"), NumberAfter(imperial.out, "  gain"), kFt, "gain");
  // Not dimensional: q / elevator is the same table after the condition line.
  const std::string q = "tf " + Data("navion.yaml") + " --output q";
  const std::string si_q = Ok(q).out, imperial_q = Ok(q + " --units imperial").out;
  EXPECT_EQ(si_q.substr(si_q.find("transfer function")),
            imperial_q.substr(imperial_q.find("transfer function")));
}

// freq of a length: the magnitudes in dB are 20 log10 of the gain in ft per rad, the SI ones
// plus 20 log10(1/0.3048) = 10.3203 dB; phases the same; the CSV and JSON stay SI.
TEST(TableUnitsLinear, FrequencyResponseOfALength) {
  const std::string args = "freq " + Data("navion.yaml") + " --output altitude --points 50";
  const CliResult si = Ok(args), imperial = Ok(args + " --units imperial");
  EXPECT_NE(imperial.out.find("frequency response altitude / elevator (ft per rad)"),
            std::string::npos)
      << imperial.out;
  const double shift = -20 * std::log10(kFt);
  const std::string header = "  frequency rad/s   magnitude dB   phase deg\n";
  const std::size_t at_si = si.out.find(header), at_im = imperial.out.find(header);
  ASSERT_NE(at_si, std::string::npos);
  ASSERT_NE(at_im, std::string::npos);
  std::istringstream a(si.out.substr(at_si + header.size())),
      b(imperial.out.substr(at_im + header.size()));
  int rows = 0;
  for (std::string x, y; std::getline(a, x) && std::getline(b, y); ++rows) {
    std::istringstream p(x), q(y);
    std::string w1, m1, ph1, w2, m2, ph2;
    p >> w1 >> m1 >> ph1;
    q >> w2 >> m2 >> ph2;
    EXPECT_EQ(w1, w2);
    EXPECT_EQ(ph1, ph2) << x << "\n" << y;
    // Both magnitudes printed to 0.001 dB: half a last digit each.
    EXPECT_NEAR(std::stod(m2), std::stod(m1) + shift, HalfLastDigit(m1) + HalfLastDigit(m2))
        << x << "\n"
        << y;
  }
  EXPECT_EQ(rows, 11);
  // The resonance's peak, printed to 0.01 dB.
  const std::regex peak("peak (\\S+) dB");
  const std::vector<std::string> r1 = Groups(si.out, "  resonances", peak),
                                 r2 = Groups(imperial.out, "  resonances", peak);
  EXPECT_NEAR(std::stod(r2[1]), std::stod(r1[1]) + shift, HalfLastDigit(r1[1]) * 2);
  EXPECT_EQ(Ok(args + " --json").out, Ok(args + " --json --units imperial").out);
  EXPECT_EQ(Ok(args + " --csv -").out, Ok(args + " --csv - --units imperial").out);
}

// freq of a speed: the DC gain in ft/s per rad and its dB.
TEST(TableUnitsLinear, FrequencyResponseOfASpeed) {
  const std::string args = "freq " + Data("navion.yaml") + " --output u --points 50";
  const CliResult si = Ok(args), imperial = Ok(args + " --units imperial");
  EXPECT_NE(imperial.out.find("u / elevator (ft/s per rad)"), std::string::npos) << imperial.out;
  ExpectConverted(NumberAfter(si.out, "  DC gain"), NumberAfter(imperial.out, "  DC gain"), kFt,
                  "DC gain");
}

// loop on a speed: the reference, the step's final value, the gust's amplitude and the
// regulator's peak and residual in ft/s; the margins and poles the same; JSON and CSV SI.
TEST(TableUnitsLinear, LoopOnASpeed) {
  const std::string args =
      "loop " + Data("b747-cruise.yaml") + " --input elevator --output u --pid 0.005,0,0";
  const CliResult si = Ok(args), imperial = Ok(args + " --units imperial");
  const std::regex reference("reference (\\S+) (\\S+)"), final("final (\\S+) (\\S+),");
  std::vector<std::string> p = Groups(si.out, "step", reference),
                           q = Groups(imperial.out, "step", reference);
  EXPECT_EQ(p[2], "m/s");
  EXPECT_EQ(q[2], "ft/s");
  ExpectConverted(p[1], q[1], kFt, "reference");
  p = Groups(si.out, "  final", final), q = Groups(imperial.out, "  final", final);
  EXPECT_EQ(q[2], "ft/s");
  ExpectConverted(p[1], q[1], kFt, "final");
  for (const char* same : {"  gain margin", "  phase margin", "closed loop"})
    EXPECT_EQ(Line(si.out, same), Line(imperial.out, same));
  EXPECT_EQ(Ok(args + " --json").out, Ok(args + " --json --units imperial").out);
  EXPECT_EQ(Ok(args + " --csv -").out, Ok(args + " --csv - --units imperial").out);

  const std::string gust = args + " --disturbance gust --disturbance-amplitude 2";
  const CliResult g1 = Ok(gust), g2 = Ok(gust + " --units imperial");
  const std::regex amplitude("w_g (\\S+) (\\S+) step"),
      figures("peak u (\\S+) (\\S+) at (\\S+) s, .* residual (\\S+) (\\S+)$");
  p = Groups(g1.out, "disturbance", amplitude), q = Groups(g2.out, "disturbance", amplitude);
  EXPECT_EQ(q[2], "ft/s");
  ExpectConverted(p[1], q[1], kFt, "gust amplitude");
  p = Groups(g1.out, "  open loop ", figures), q = Groups(g2.out, "  open loop ", figures);
  EXPECT_EQ(q[2], "ft/s");
  EXPECT_EQ(q[5], "ft/s");
  ExpectConverted(p[1], q[1], kFt, "peak");
  EXPECT_EQ(p[3], q[3]);  // the peak's time
  ExpectConverted(p[4], q[4], kFt, "residual");
}

// loop --nonlinear on a speed: the reference and the final measured value in ft/s.
TEST(TableUnitsLinear, NonlinearLoopOnASpeed) {
  const std::string args = "loop " + Data("b747-cruise.yaml") +
                           " --input elevator --output u --pid 0.005,0,0 --nonlinear --duration 5";
  const CliResult si = Ok(args), imperial = Ok(args + " --units imperial");
  const std::regex line("reference (\\S+) (\\S+): final y (\\S+) (\\S+),");
  const std::vector<std::string> p = Groups(si.out, "nonlinear", line),
                                 q = Groups(imperial.out, "nonlinear", line);
  EXPECT_EQ(q[2], "ft/s");
  EXPECT_EQ(q[4], "ft/s");
  ExpectConverted(p[1], q[1], kFt, "reference");
  ExpectConverted(p[3], q[3], kFt, "final y");
  EXPECT_EQ(Ok(args + " --json").out, Ok(args + " --json --units imperial").out);
}

// The root locus and the spec loop print no value in a unit --units would change: refused.
TEST(TableUnitsLinear, LoopTablesWithoutUnitsRefuseTheFlag) {
  const std::string file = Data("b747-cruise.yaml");
  ExpectCliError("loop " + file +
                     " --input elevator --output theta --pid -2,-0.5,-1 --locus 0:10:3 "
                     "--units imperial",
                 1, "--units");
  ExpectCliError(
      "loop " + file + " --spec " + Data("loops/b747-pitch-attitude.yaml") + " --units imperial", 1,
      "--units");
}

}  // namespace
}  // namespace flightsim::testing
