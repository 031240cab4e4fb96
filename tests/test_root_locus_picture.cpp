// The root-locus picture (loop --locus --plot): its title reads the loop the right way round,
// and the damping-ratio labels of its grid do not crowd each other where the lines of small ζ
// leave a tall frame close together near the origin.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <cstdlib>

#include "cli_runner.hpp"
#include "plot.hpp"
#include "plot_charts.hpp"

namespace flightsim::testing {
namespace {

bool Has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// The 747 pitch hold's locus of docs/cli/loop.md in outline: a derivative filter at -110, the
// short period rising to +-32i near the imaginary axis, so the frame is about 130 wide by 70
// tall and the lines of ζ 0.1, 0.2 and 0.3 leave its top edge within 10 of each other.
TEST(RootLocusPicture, DampingLabelsDoNotCrowd) {
  const std::vector<std::complex<double>> points = {{-110.0, 0.0}, {-100.0, 0.0}, {-0.5, 32.0},
                                                    {-0.5, -32.0}, {0.0, 0.0},    {-10.0, 0.0}};
  cli::PlotPanel panel;
  cli::FrameComplexPlane(panel, points, {});
  const cli::PlotRange &xr = panel.x_range, &yr = panel.y_range;
  std::vector<cli::PlotLabel> zeta;
  for (const cli::PlotLabel& l : panel.labels)
    if (l.text.rfind("ζ ", 0) == 0) zeta.push_back(l);
  // A label "ζ 0.3" is about 7 % of the frame's width wide, 5 % of its height tall (the
  // separation plot_charts.cpp keeps): no two closer than that in both directions.
  for (std::size_t i = 0; i < zeta.size(); ++i)
    for (std::size_t j = i + 1; j < zeta.size(); ++j)
      EXPECT_FALSE(std::abs(zeta[i].x - zeta[j].x) < 0.07 * (xr.max - xr.min) &&
                   std::abs(zeta[i].y - zeta[j].y) < 0.05 * (yr.max - yr.min))
          << zeta[i].text << " and " << zeta[j].text;
  // Still labelled: the lightly damped line (ζ 0.1) and at least four of the six; each label
  // inside the frame, on its own line (the ratio -x / |s| of its position is its ζ).
  EXPECT_GE(zeta.size(), 4u);
  bool light = false;
  for (const cli::PlotLabel& l : zeta) {
    light |= l.text == "ζ 0.1";
    EXPECT_TRUE(l.x > xr.min && l.x < xr.max && l.y > yr.min && l.y < yr.max) << l.text;
    EXPECT_NEAR(-l.x / std::hypot(l.x, l.y), std::stod(l.text.substr(l.text.find(' ') + 1)), 1e-12)
        << l.text;
  }
  EXPECT_TRUE(light);
}

// The page's title: the loop runs from the elevator through the aircraft to theta, and theta is
// fed back to the elevator (it used to read "theta -> elevator", the wrong way round).
TEST(RootLocusPicture, TitleReadsTheLoopTheRightWayRound) {
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) GTEST_SKIP() << "no gnuplot";
  const std::string svg = ::testing::TempDir() + "root_locus_picture.svg";
  std::remove(svg.c_str());
  const CliResult r = RunCli("loop " + Data("b747-cruise.yaml") +
                             " --input elevator --output theta --pid -2,-0.5,-1 --actuator-lag "
                             "0.1 --locus 0:100:21 --plot " +
                             svg);
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string picture = ReadAll(svg);
  EXPECT_TRUE(Has(picture, "Boeing 747-100 cruise: theta fed back to elevator")) << picture;
  EXPECT_FALSE(Has(picture, "theta -&gt; elevator"));
  EXPECT_FALSE(Has(picture, "theta -> elevator"));
  std::remove(svg.c_str());
}

}  // namespace
}  // namespace flightsim::testing
