// The sweep over mass and centre of mass (SweepRequest::masses, ::cgs, ::cg_macs; `flightsim
// sweep --mass/--cg`): each point is the aircraft at its loading (AircraftAtLoading) trimmed and
// analysed, with its static margin and handling-quality Levels.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "cli_runner.hpp"
#include "fixtures.hpp"
#include "flightsim/analysis.hpp"
#include "flightsim/cg_sweep.hpp"
#include "flightsim/flightsim.hpp"
#include "flightsim/loading.hpp"

namespace flightsim::testing {
namespace {

const Aircraft& Cessna() {
  static const Aircraft ac = LoadAircraft(DataFile("cessna172.yaml")).aircraft;
  return ac;
}

std::vector<SweepPoint> Points(const SweepRequest& r) {
  std::vector<SweepPoint> points;
  Sweep(Cessna(), r, [&](const SweepPoint& p) { points.push_back(p); });
  return points;
}

SweepRequest AtStart() {
  SweepRequest r;
  r.base = StartCondition(Cessna());
  return r;
}

double ShortPeriodOmegaN(const SweepPoint& p) {
  const Mode* m = FindMode(p.modes->longitudinal, "short_period");
  EXPECT_TRUE(m);
  return m ? m->dimensional.omega_n : 0;
}

// Moving the cg aft takes static margin and pitch stiffness away: the short period slows at each
// step, and the static margin falls by the cg's move, K_n = h_n - h (notes eq. 4.11).
TEST(SweepLoading, CgAftSlowsTheShortPeriodAndTakesTheStaticMargin) {
  SweepRequest r = AtStart();
  // Up to 30 % of c: at 35 % the short period has split into two real roots.
  r.cg_macs = {0.15, 0.20, 0.25, 0.30};
  const std::vector<SweepPoint> points = Points(r);
  ASSERT_EQ(points.size(), 4u);
  for (std::size_t i = 0; i < points.size(); ++i) {
    ASSERT_TRUE(points[i].modes) << points[i].error;
    ASSERT_TRUE(points[i].static_margin);
    EXPECT_EQ(*points[i].cg_mac, r.cg_macs[i]);
    EXPECT_FALSE(points[i].levels.empty());  // the file has flying_qualities
    if (i == 0) continue;
    EXPECT_LT(ShortPeriodOmegaN(points[i]), ShortPeriodOmegaN(points[i - 1])) << i;
    // The moment transfer is linear in the move: the neutral point h + K_n stays put.
    // Tolerance 1e-9 of c: the derivatives are the build-up's, moved to the cg, and the
    // difference is round-off of numbers of order 1.
    EXPECT_NEAR(points[i].cg_mac.value() + *points[i].static_margin,
                points[0].cg_mac.value() + *points[0].static_margin, 1e-9);
  }
  // By hand: the file's Cma -0.89 and CLa 5.143 at h = 0.2126 put the neutral point at
  // 0.2126 + 0.89 / 5.143 = 0.38565 (the trim's CL_alpha = -Cza - CD0 is the file's CLa;
  // tolerance 1e-4 of c, the five digits of the hand value).
  const double by_hand = 0.2126 + 0.89 / 5.143;
  EXPECT_NEAR(points[0].cg_mac.value() + *points[0].static_margin, by_hand, 1e-4);
  // cg-sweep's neutral point comes from the configuration's estimates (wing-body and tail,
  // notes ch. 4), not from the file's flight-test Cma: 0.4129 against 0.3857. They agree to
  // 0.03 of c, the estimate's error on this aircraft (the cg-sweep command prints both).
  const CgSweep cg = SweepCg(Cessna(), ResolveCondition(r.base), 0.2, 0.3, 0.05);
  EXPECT_NEAR(cg.neutral_point, by_hand, 0.03);
}

// A cg in metres is the same loading as its %MAC: the same trim, bit for bit.
TEST(SweepLoading, CgInMetresEqualsItsPercentOfTheChord) {
  SweepRequest metres = AtStart(), mac = AtStart();
  const double c = Cessna().geometry.c, h = Cessna().configuration->h;
  metres.cgs = {0.1 * c};
  mac.cg_macs = {h + 0.1};
  const SweepPoint a = Points(metres).at(0), b = Points(mac).at(0);
  ASSERT_TRUE(a.trim && b.trim) << a.error << b.error;
  // Tolerance: (h + 0.1 - h) c differs from 0.1 c by an ulp of h, 1e-16 m of cg, and the trim by
  // as little: 1e-12 rad of alpha.
  EXPECT_NEAR(a.trim->alpha, b.trim->alpha, 1e-12);
}

// Each point of a mass sweep is TrimAt at AircraftAtLoading of its mass: the same numbers,
// exactly (the same arithmetic in the same order).
TEST(SweepLoading, MassSweepIsTheTrimOfEachMass) {
  SweepRequest r = AtStart();
  r.masses = {900, 1000, 1100};
  const std::vector<SweepPoint> points = Points(r);
  ASSERT_EQ(points.size(), 3u);
  for (std::size_t i = 0; i < points.size(); ++i) {
    ASSERT_TRUE(points[i].trim) << points[i].error;
    Loading loading;
    loading.mass = r.masses[i];
    TrimRequest at;
    at.condition = r.base;
    at.condition->density.reset();
    const OperatingPoint op = TrimAt(AircraftAtLoading(Cessna(), loading), at);
    EXPECT_EQ(points[i].trim->alpha, op.trim->alpha) << i;
    EXPECT_EQ(points[i].trim->x, op.trim->x) << i;
    if (i > 0) {
      EXPECT_GT(points[i].trim->alpha, points[i - 1].trim->alpha);  // heavier: more CL
    }
  }
}

// The grid nests the loading inside the speeds: altitude, speed, mass, cg.
TEST(SweepLoading, GridOrder) {
  SweepRequest r = AtStart();
  r.speeds = {55, 60};
  r.masses = {950, 1050};
  r.cgs = {-0.05, 0.0, 0.05};
  const std::vector<SweepPoint> points = Points(r);
  ASSERT_EQ(points.size(), 12u);
  EXPECT_EQ(*points[0].speed, 55);
  EXPECT_EQ(*points[5].speed, 55);
  EXPECT_EQ(*points[6].speed, 60);
  EXPECT_EQ(*points[2].mass, 950);
  EXPECT_EQ(*points[3].mass, 1050);
  EXPECT_EQ(*points[4].cg, 0.0);
  EXPECT_EQ(*points[11].cg, 0.05);
  r.cg_macs = {0.25};
  EXPECT_THROW(Points(r), InputError);  // cgs and cg_macs
}

// A loading AircraftAtLoading refuses (a cg past one chord) is that point's error; the others
// go on.
TEST(SweepLoading, ARefusedLoadingIsThePointsError) {
  SweepRequest r = AtStart();
  r.cgs = {0.0, 10.0};
  const std::vector<SweepPoint> points = Points(r);
  ASSERT_EQ(points.size(), 2u);
  EXPECT_TRUE(points[0].modes);
  EXPECT_FALSE(points[1].modes);
  EXPECT_NE(points[1].error.find("Loading::cg"), std::string::npos) << points[1].error;
}

// The numbers of `key` in a JSON text, in order, as written.
std::vector<std::string> Values(const std::string& json, const std::string& key) {
  std::vector<std::string> out;
  const std::string k = "\"" + key + "\": ";
  for (std::size_t i = json.find(k); i != std::string::npos; i = json.find(k, i + 1)) {
    const std::size_t begin = i + k.size();
    out.push_back(json.substr(begin, json.find_first_of(",}", begin) - begin));
  }
  return out;
}

// `sweep --mass` against `trim --mass` one by one: the same alpha, digit for digit.
TEST(SweepLoadingCli, MassSweepAgainstTrimsOneByOne) {
  const std::string file = DataFile("cessna172.yaml");
  const CliResult sweep = RunCli("sweep " + file + " --mass 900:1100:100 --json");
  ASSERT_EQ(sweep.status, 0) << sweep.err;
  const std::vector<std::string> alphas = Values(sweep.out, "alpha");
  ASSERT_EQ(alphas.size(), 3u) << sweep.out.substr(0, 400);
  for (int i = 0; i < 3; ++i) {
    const CliResult trim =
        RunCli("trim " + file + " --mass " + std::to_string(900 + 100 * i) + " --json");
    ASSERT_EQ(trim.status, 0) << trim.err;
    EXPECT_EQ(Values(trim.out, "alpha").at(0), alphas[i]) << i;
  }
  EXPECT_EQ(Values(sweep.out, "mass").size(), 3u);
  EXPECT_EQ(Values(sweep.out, "static_margin").size(), 3u);
  EXPECT_EQ(Values(sweep.out, "verdict").size(), Values(sweep.out, "criterion").size());
}

TEST(SweepLoadingCli, CgRangeInPercentOfTheChordWithLevels) {
  const std::string file = DataFile("cessna172.yaml");
  const CliResult r = RunCli("sweep " + file + " --cg 20:30:5%MAC");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("cg %MAC     K_n |"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("MIL-F-8785C Level"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("    25.00  0.1357 |"), std::string::npos) << r.out;  // 0.3857 - 0.25
  EXPECT_EQ(r.out, RunCli("sweep " + file + " --cg 20%:30%:5%").out);
  const CliResult csv = RunCli("sweep " + file + " --cg 20:30:5%MAC --mass 2000lb --csv -");
  ASSERT_EQ(csv.status, 0) << csv.err;
  EXPECT_EQ(csv.out.rfind("altitude,speed,mach,mass,cg_mac,mode,", 0), 0u) << csv.out;
  EXPECT_NE(csv.out.find(",907.18474,0.25,short_period,"), std::string::npos) << csv.out;
  // A point's error in flag words: the cg past one chord names --cg, not Loading::cg.
  const CliResult far = RunCli("sweep " + file + " --cg 0:10:10");
  ASSERT_EQ(far.status, 0) << far.err;
  EXPECT_NE(far.out.find("| --cg must be within one mean aerodynamic chord"), std::string::npos)
      << far.out;
  EXPECT_EQ(far.out.find("Loading::"), std::string::npos) << far.out;
  // A glide solves gamma at every point: a given --gamma is the command's error, not each
  // point's.
  ExpectCliError("sweep " + file + " --glide --gamma -3", 1, "--gamma cannot also be given");
  ExpectCliError("sweep " + file + " --cg 20ft:30:5%MAC", 1, "--cg");
  ExpectCliError("sweep " + file + " --mass 900:800:10", 1, "--mass");
  ExpectCliError("sweep " + file + " --cg 0:1:1e-6", 1, "--cg");
}

}  // namespace
}  // namespace flightsim::testing
