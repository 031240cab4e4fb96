// The gnuplot script text (plot_script.cpp) and the marks of the charts (plot_charts.cpp): what is
// drawn and over which ranges, checked on the script and the panels, never on picture bytes;
// and that gnuplot renders each chart without error where it is installed.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <cstdlib>

#include "cli_runner.hpp"
#include "plot.hpp"
#include "plot_charts.hpp"
#include "plot_free_response.hpp"

namespace flightsim::testing {
namespace {

using cli::PlotPanel;
using cli::PlotSeries;

bool Has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(PlotScript, WritesRangesMarksAndSegments) {
  PlotPanel panel{"t", "x", "y", false, {}};
  panel.series.push_back({"", {0, 1, NAN, 2, 3}, {0, 1, NAN, 2, 3}, false});
  panel.series.back().color = 10;
  panel.series.back().thin = true;
  panel.series.push_back({"curve", {0, 1}, {1, 0}, false});
  panel.x_range = {-2.5, 1.5};
  panel.equal_axes = true;
  panel.labels.push_back({"−1 'q'", -1, 0.1, false, 2, "center"});
  panel.arrows.push_back({0, 0, 1, 1, 1});
  const std::string s = cli::PlotScript(cli::Plot{"page", {panel}, 1, ""}, "dumb", "out");
  EXPECT_TRUE(Has(s, "set xrange [-2.5:1.5]\nset autoscale y\nset size ratio -1\n")) << s;
  EXPECT_TRUE(Has(s, "set label '−1 ''q''' at first -1, 0.1 center front textcolor rgb '#d55e00'"))
      << s;
  EXPECT_TRUE(Has(s, "set arrow from first 0, 0 to first 1, 1 head filled")) << s;
  EXPECT_TRUE(Has(s, "0 0\n1 1\n\n2 2\n3 3\nEOD\n")) << s;  // a NaN breaks the line
  // The grey, thin grid line first; the curve still takes the palette's first colour.
  EXPECT_TRUE(Has(s,
                  "with lines lw 1 lc rgb '#999999' notitle, $d1 using 1:2 with lines lw 2 "
                  "lc rgb '#0072b2'"))
      << s;
  // A panel without marks clears the previous panel's.
  const std::string two = cli::PlotScript(
      cli::Plot{"page", {panel, PlotPanel{"u", "x", "y", false, {}}}, 1, ""}, "dumb", "out");
  const std::string second = two.substr(two.find("set title 'u'"));
  EXPECT_TRUE(Has(second,
                  "set autoscale x\nset autoscale y\nset size noratio\nunset label\n"
                  "unset arrow\n"))
      << second;
}

// G with a phase margin of 45 deg at 2 rad/s (arg G = -135 deg there) and a gain margin of 6 dB at
// 5 rad/s: the margins drawn as segments from the reference lines, their values written.
TEST(PlotCharts, BodeMarginsAreDrawnFromTheReferenceLines) {
  BodeData bode{{1, 2, 4, 8}, {6, 0, -4, -10}, {-120, -135, -170, -200}};
  StabilityMargins m;
  m.gain_margin = PhaseCrossover{5, 6};
  m.phase_margin = GainCrossover{2, 45};
  PlotPanel magnitude, phase;
  cli::MarkBodeMargins(bode, m, magnitude, phase);
  ASSERT_EQ(magnitude.series.size(), 2u);
  EXPECT_EQ(magnitude.series[0].y, (std::vector<double>{0, 0}));   // the 0 dB line
  EXPECT_EQ(magnitude.series[1].x, (std::vector<double>{5, 5}));   // at the phase crossover
  EXPECT_EQ(magnitude.series[1].y, (std::vector<double>{-6, 0}));  // |G| = -GM up to 0 dB
  ASSERT_EQ(phase.series.size(), 2u);
  EXPECT_EQ(phase.series[0].y, (std::vector<double>{-180, -180}));  // the -180 deg line
  EXPECT_EQ(phase.series[1].y, (std::vector<double>{-180, -135}));  // up to arg G at 2 rad/s
  ASSERT_EQ(magnitude.labels.size(), 1u);
  EXPECT_EQ(magnitude.labels[0].text, "gain margin 6.00 dB at ω 5 rad/s");
  ASSERT_EQ(phase.labels.size(), 1u);
  EXPECT_EQ(phase.labels[0].text, "phase margin 45.0° at ω 2 rad/s");
  // The unwrapped phase one turn down: the reference is -540 deg, the odd multiple next to it.
  for (double& p : bode.phase_deg) p -= 360;
  PlotPanel magnitude2, phase2;
  cli::MarkBodeMargins(bode, m, magnitude2, phase2);
  EXPECT_EQ(phase2.series[0].y, (std::vector<double>{-540, -540}));
  // A margin at DC (or outside the grid) is written but not drawn.
  m.gain_margin = PhaseCrossover{0, 1.5};
  PlotPanel magnitude3, phase3;
  cli::MarkBodeMargins(bode, m, magnitude3, phase3);
  EXPECT_EQ(magnitude3.series.size(), 1u);
  EXPECT_EQ(magnitude3.labels[0].text, "gain margin 1.50 dB at ω = 0 (DC)");
}

// Every point of an M contour has closed-loop gain |L/(1+L)| = M to 1e-9 dB, and every point of
// a phase contour closed-loop phase psi to 1e-7 deg: the points are computed from T exactly and
// the error is rounding through L = T/(1-T), the dB and back; a phase contour's end (rho = 1e4)
// lies 1e-4 from L = -1, where going back through 1 + L magnifies that rounding 1e4 times.
TEST(PlotCharts, NicholsContoursAreClosedLoopGainAndPhase) {
  PlotPanel nichols;
  nichols.series.push_back({"L", {-250, -90}, {30, -30}, false});
  cli::AddNicholsGrid(nichols);
  EXPECT_EQ(nichols.x_range.min, -270);  // widened to multiples of 45 deg
  EXPECT_EQ(nichols.x_range.max, -90);
  EXPECT_EQ(nichols.y_range.min, -30);
  EXPECT_EQ(nichols.y_range.max, 30);
  ASSERT_EQ(nichols.series.size(), 11u + 16u + 1u);  // 11 M, 16 phase contours, then L
  EXPECT_EQ(nichols.series.back().label, "L");
  auto closed_loop = [](double phase_deg, double db) {
    const std::complex<double> l = std::polar(std::pow(10.0, db / 20), phase_deg * M_PI / 180);
    return l / (1.0 + l);
  };
  int checked = 0;
  for (std::size_t i = 0; i < nichols.series[0].x.size(); ++i)
    if (std::isfinite(nichols.series[0].x[i]) && std::isfinite(nichols.series[0].y[i])) {
      const std::complex<double> t = closed_loop(nichols.series[0].x[i], nichols.series[0].y[i]);
      EXPECT_NEAR(20 * std::log10(std::abs(t)), 6.0, 1e-9);  // the first contour: M = 6 dB
      ++checked;
    }
  EXPECT_GT(checked, 700);  // 721 points for each 360 deg shift that meets the window
  const PlotSeries& phase = nichols.series[11 + 4];  // the fifth phase contour: -30 deg
  for (std::size_t i = 0; i < phase.x.size(); ++i) {
    if (std::isfinite(phase.x[i])) {
      EXPECT_NEAR(
          std::remainder(std::arg(closed_loop(phase.x[i], phase.y[i])) * 180 / M_PI + 30, 360.0),
          0.0, 1e-7);
    }
  }
}

// An integrator's curve L = 1/(s (s + 1)) runs to -1000i at 1e-3 rad/s: the frame stays around
// -1 and the unit circle, and three arrows point along increasing ω.
TEST(PlotCharts, NyquistIsFramedAroundMinusOne) {
  PlotSeries curve{"L(iω)", {}, {}, false};
  for (int k = 0; k <= 200; ++k) {
    const double w = std::pow(10.0, -3.0 + 5.0 * k / 200);
    const std::complex<double> s(0, w), l = 1.0 / (s * (s + 1.0));
    curve.x.push_back(l.real()), curve.y.push_back(l.imag());
  }
  PlotPanel nyquist;
  nyquist.series.push_back(curve);
  cli::FrameNyquist(nyquist);
  EXPECT_TRUE(nyquist.equal_axes);
  EXPECT_LT(nyquist.x_range.min, -1.25);  // the unit circle and -1 inside, with a margin
  EXPECT_GT(nyquist.x_range.max, 1.25);
  EXPECT_GT(nyquist.y_range.min, -3.5);  // the part of the curve within |L| <= 3, plus 5%
  EXPECT_LT(nyquist.y_range.max, 1.6);
  ASSERT_EQ(nyquist.arrows.size(), 3u);
  for (const cli::PlotArrow& a : nyquist.arrows) {
    // Along the curve toward the origin: |L| falls as ω grows.
    EXPECT_LT(std::hypot(a.x1, a.y1), std::hypot(a.x0, a.y0));
    EXPECT_GE(a.y0, nyquist.y_range.min);
  }
  EXPECT_EQ(nyquist.series.front().x.size(), 361u);  // the unit circle behind the curve
  EXPECT_EQ(nyquist.series.back().x, (std::vector<double>{-1.0}));  // the -1 point on top
}

// A pole-zero map framed on the poles: a zero at -67 (20 times the poles' extent) is pinned to the
// frame's left edge with its value; a zero at -0.3 stays where it is; the grid labels ζ and ωn.
TEST(PlotCharts, ComplexPlaneIsFramedOnTheModes) {
  const std::vector<std::complex<double>> poles = {
      {-0.37, 0.89}, {-0.37, -0.89}, {-0.003, 0.07}, {-0.003, -0.07}, {-3.0, 0.0}};
  const std::vector<std::complex<double>> zeros = {{-67.0, 0.0}, {-0.3, 0.0}};
  PlotPanel panel;
  PlotSeries zero_series{"zeros", {-67.0, -0.3}, {0.0, 0.0}, false, 6};
  cli::FrameComplexPlane(panel, poles, zeros);
  // The poles' extent (-3..0 by -0.89..0.89) with the origin, padded by 10 %.
  EXPECT_NEAR(panel.x_range.min, -3.3, 1e-12);
  EXPECT_NEAR(panel.x_range.max, 0.3, 1e-12);
  EXPECT_NEAR(panel.y_range.min, -0.89 - 0.178, 1e-12);
  EXPECT_NEAR(panel.y_range.max, 0.89 + 0.178, 1e-12);
  cli::PinFarPoints(panel, zero_series, "zero");
  EXPECT_NEAR(zero_series.x[0], -3.3 + 0.03 * 3.6, 1e-12);  // at the edge, inset 3 %
  EXPECT_EQ(zero_series.x[1], -0.3);
  bool far_label = false, zeta_label = false, omega_label = false;
  for (const cli::PlotLabel& l : panel.labels) {
    far_label |= l.text == "zero -67 ←";
    zeta_label |= l.text == "ζ 0.5";
    omega_label |= l.text == "ωn 1";  // the round step of the frame's 3.4 rad/s reach
  }
  EXPECT_TRUE(far_label && zeta_label && omega_label);
  // Behind the data: the ζ lines, then the ωn circles, each a thin grey series.
  ASSERT_EQ(panel.series.size(), 2u);
  EXPECT_TRUE(panel.series[0].thin && panel.series[1].thin);
  // Each ζ line runs from the origin at angle acos(ζ) from the negative real axis.
  const PlotSeries& lines = panel.series[0];
  EXPECT_NEAR(-lines.x[1] / std::hypot(lines.x[1], lines.y[1]), 0.1, 1e-12);
}

// The free response's page: one panel per state of the perturbed block, in the table's units.
TEST(PlotCharts, FreeResponseDrawsThePerturbedBlock) {
  FreeResponse r;
  r.t = {0, 1};
  r.longitudinal = {Eigen::Vector4d(1, 2, 0.1, 0.2), Eigen::Vector4d(0, 0, 0, 0)};
  r.lateral = {Eigen::Matrix<double, 5, 1>::Zero(), Eigen::Matrix<double, 5, 1>::Zero()};
  const cli::Plot plot =
      cli::FreeResponsePlot("A: free response", "c", r, true, false, "stability");
  ASSERT_EQ(plot.panels.size(), 4u);
  EXPECT_EQ(plot.panels[3].title, "pitch angle θ (deg), stability axes");
  EXPECT_NEAR(plot.panels[3].series[0].y[0], 0.2 * 180 / M_PI, 1e-12);  // rad to deg
  EXPECT_EQ(plot.panels[0].series[0].y[0], 1.0);                        // u in m/s
  EXPECT_EQ(cli::FreeResponsePlot("A", "c", r, true, true, "body").panels.size(), 9u);
}

// modes --perturb ... --plot FILE draws the free response; --plot needs --perturb.
TEST(PlotCharts, ModesPlotsTheFreeResponse) {
  const std::string b747 = Data("b747-cruise.yaml");
  ExpectCliError("modes " + b747 + " --plot x.svg", 1,
                 "--plot: needs --perturb (it draws the free response)");
  ExpectCliError("modes " + b747 + " --perturb alpha=2 --plot - --json", 1,
                 "--plot -: draws on stdout, which --json needs alone");
  ExpectCliError("modes " + b747 + " --perturb alpha=2 --plot - --csv -", 1,
                 "--csv - and --plot - both write on stdout: choose one");
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) GTEST_SKIP() << "no gnuplot";
  const std::string svg = ::testing::TempDir() + "free_response.svg";
  std::remove(svg.c_str());
  const CliResult r = RunCli("modes " + b747 + " --perturb alpha=2,phi=5 --plot " + svg);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(Has(r.out, "free response (modal superposition"));  // the table as before
  const std::string picture = ReadAll(svg);
  // Nine panels in five rows: a page taller than 900, 225 per row.
  for (const char* text :
       {"width=\"1200\" height=\"1125\"", "free response to alpha = 2 deg, phi = 5 deg",
        ">pitch angle θ (deg), "
        "stability axes<",
        ">bank angle φ (deg), stability axes<"})
    EXPECT_TRUE(Has(picture, text)) << text;
  std::remove(svg.c_str());
  const CliResult dumb = RunCli("modes " + b747 + " --perturb beta=2 --plot -");
  ASSERT_EQ(dumb.status, 0) << dumb.err;
  EXPECT_TRUE(Has(dumb.out, "sideslip") || Has(dumb.out, "side velocity")) << dumb.out;
  EXPECT_FALSE(Has(dumb.out, "free response (modal superposition"));  // only the picture
}

// The sweep's locus: its grid, and the first and last speeds at the ends of a mode's locus.
TEST(PlotCharts, SweepLocusNamesItsEnds) {
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) GTEST_SKIP() << "no gnuplot";
  const std::string svg = ::testing::TempDir() + "locus.svg";
  std::remove(svg.c_str());
  const CliResult r = RunCli("sweep " + Data("b747-cruise.yaml") +
                             " --altitude 6000:12000:6000 --speed 180:260:40 --plot " + svg);
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string picture = ReadAll(svg);
  for (const char* text : {"> 180 m/s<", "> 260 m/s<", ">ζ 0.5<"})
    EXPECT_TRUE(Has(picture, text)) << text;
  EXPECT_FALSE(Has(picture, "> 220 m/s<"));  // only the ends are written
  std::remove(svg.c_str());
}

// The terminal draws no grid: a Nichols chart's contours and labels are left out, its curve and
// margins kept.
TEST(PlotCharts, TheTerminalDrawsNoGrid) {
  PlotPanel nichols;
  nichols.series.push_back({"L", {-250, -90}, {30, -30}, false});
  cli::AddNicholsGrid(nichols);
  const cli::Plot bare = cli::WithoutGrids(cli::Plot{"p", {nichols}, 1, ""});
  ASSERT_EQ(bare.panels[0].series.size(), 1u);
  EXPECT_EQ(bare.panels[0].series[0].label, "L");
  EXPECT_TRUE(bare.panels[0].labels.empty());
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) GTEST_SKIP() << "no gnuplot";
  const CliResult r =
      RunCli("loop " + Data("b747-cruise.yaml") +
             " --input elevator --output theta --pid -2,-0.5,-1 --actuator-lag 0.1 --plot -");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(Has(r.out, "GM 37.79 dB")) << r.out;
  EXPECT_FALSE(Has(r.out, "0.25 dB")) << r.out;
}

// gnuplot draws each chart (PNG and SVG) without error, where it is installed.
TEST(PlotCharts, GnuplotRendersEveryChart) {
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) GTEST_SKIP() << "no gnuplot";
  const std::string b747 = Data("b747-cruise.yaml");
  const std::string base = ::testing::TempDir() + "charts";
  for (const std::string& args :
       {"freq " + b747, "tf " + b747,
        "sweep " + b747 + " --altitude 6000:12000:6000 --speed 180:260:40",
        "loop " + b747 + " --input elevator --output theta --pid -2,-0.5,-1 --actuator-lag 0.1"})
    for (const char* extension : {".png", ".svg"}) {
      const std::string file = base + extension;
      std::remove(file.c_str());
      const CliResult r = RunCli(args + " --plot " + file);
      EXPECT_EQ(r.status, 0) << args << ": " << r.err;
      EXPECT_FALSE(ReadAll(file).empty()) << args;
      std::remove(file.c_str());
    }
}

}  // namespace
}  // namespace flightsim::testing
