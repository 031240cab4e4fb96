// Numbers at the edges of a loop (issue 27 item 6): time constants inside the old documented
// ranges but absurd (1e-300 s, 1e-9 s, 1e300 s) refused by the one range of loop.hpp
// (kMinTimeConstant, kMaxTimeConstant) from the library, a loop spec and the command line; the
// verdict, the poles and the Nyquist count of a loop one answer (AxisBand); and the frequency
// response finite at every finite frequency (freq --wmax 1e308 printed -inf).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <string>

#include "cli_runner.hpp"
#include "fixtures.hpp"
#include "flightsim/aircraft_file.hpp"
#include "flightsim/analysis.hpp"
#include "flightsim/errors.hpp"
#include "flightsim/loop.hpp"
#include "flightsim/loop_spec.hpp"
#include "flightsim/transfer.hpp"
#include "loop_fixtures.hpp"

namespace flightsim::testing {
namespace {

using Complex = std::complex<double>;

// docs/cli/loop.md's yaw damper: r -> rudder, kp -2, a 3 s washout, a 0.1 s actuator.
LoopDesign YawDamper(double sensor_lag) {
  LoopDesign d;
  d.kp = -2;
  d.washout = 3;
  d.actuator_lag = 0.1;
  d.sensor_lag = sensor_lag;
  return d;
}

std::string InputErrorOf(const LoopDesign& d) {
  try {
    AnalyzeLoop(MakeLoopPlant(B747CruiseBodyModel(), "rudder", {{"r", 1.0}}), d);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

// Every time constant of a LoopDesign: refused outside {0} U [1e-6, 1e4] s (the derivative
// filter: without 0), the message naming the field and the range. Before: 1e-300 s was "the QR
// iteration did not converge" (NoSolutionError), 1e-9 s a loop called UNSTABLE with every pole
// stable, 1e300 s accepted.
TEST(LoopEdges, TimeConstantsOutsideTheRangeAreRefusedNamingTheField) {
  struct Field {
    const char* name;
    double LoopDesign::*member;
    bool zero_is_none;
  };
  for (const Field& f : {Field{"sensor_lag", &LoopDesign::sensor_lag, true},
                         Field{"washout", &LoopDesign::washout, true},
                         Field{"actuator_lag", &LoopDesign::actuator_lag, true},
                         Field{"derivative_filter", &LoopDesign::derivative_filter, false}}) {
    for (double tau : {1e-300, 5e-324, 1e-30, 1e-9, 9.99e-7, 1.0001e4, 1e300, -1.0, -0.0,
                       std::nan(""), HUGE_VAL}) {
      if (tau == 0 && f.zero_is_none) continue;  // -0.0 is 0: none
      LoopDesign d = YawDamper(0);
      d.kd = -0.1;  // so that the derivative filter is used
      d.*f.member = tau;
      const std::string m = InputErrorOf(d);
      EXPECT_NE(m.find(std::string("LoopDesign::") + f.name + ": must be "), std::string::npos)
          << f.name << " = " << tau << ": " << m;
      EXPECT_NE(m.find("[1e-06, 10000] s"), std::string::npos) << m;
    }
    // The ends of the range are accepted.
    for (double tau : {kMinTimeConstant, kMaxTimeConstant}) {
      LoopDesign d = YawDamper(0);
      d.kd = -0.1;
      d.*f.member = tau;
      EXPECT_EQ(InputErrorOf(d), "(no InputError)") << f.name << " = " << tau;
    }
  }
  // 0 is none for the lags and the washout, and refused for the filter of a derivative term.
  LoopDesign d = YawDamper(0);
  d.kd = -0.1;
  d.derivative_filter = 0;
  EXPECT_NE(InputErrorOf(d).find("LoopDesign::derivative_filter: must be in [1e-06, 10000] s"),
            std::string::npos)
      << InputErrorOf(d);
}

// The same range for a loop spec's feedback lags, washouts and derivative filters, named by the
// LoopSpec field (before: a washout of 1e-300 s ran past 300 s, issue 27 item 4).
TEST(LoopEdges, ASpecsTimeConstantsHaveTheSameRange) {
  LoopSpec spec;
  spec.controls = {"rudder"};
  spec.outputs = {"r"};
  spec.feedback = {{"r", {{"r", 1.0}}, 0.02, 2.0}};
  spec.controller = {{"rudder", "r", -1.5, 0, 0, 0.01}};
  EXPECT_NO_THROW(AnalyzeLoopSpec(B747CruiseBodyModel(), spec));
  auto message = [&](const LoopSpec& s) {
    try {
      AnalyzeLoopSpec(B747CruiseBodyModel(), s);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("(no InputError)");
  };
  LoopSpec bad = spec;
  bad.feedback[0].lag = 1e-300;
  EXPECT_NE(message(bad).find("LoopSpec::feedback[0].lag: must be 0 (none) or in [1e-06, 10000]"),
            std::string::npos)
      << message(bad);
  bad = spec;
  bad.feedback[0].washout = 1e-300;
  EXPECT_NE(message(bad).find("LoopSpec::feedback[0].washout: must be 0 (none) or in"),
            std::string::npos)
      << message(bad);
  bad = spec;
  bad.controller[0].kd = -0.1;
  bad.controller[0].derivative_filter = 1e-300;
  EXPECT_NE(message(bad).find("LoopSpec::controller[0].derivative_filter: must be in"),
            std::string::npos)
      << message(bad);
}

// At the floor the lag is what it should be, a pole at -1/tau that leaves the aircraft's alone:
// the poles, the verdict, the Nyquist count and the headline margins of the yaw damper without a
// sensor lag: each pole to 10 tau max(1, |lambda|)^2 (1/(tau s + 1) = 1 - tau s + ... changes
// the loop gain at lambda by tau |lambda| relative, which moves a pole by about that times
// |k dlambda/dk|, of order max(1, |lambda|); the factor 10 for that order: measured 1.2e-5 for
// the actuator at -8.85, 9.8e-7 for the roll pair at 0.94 rad/s), the margins to 1e-4 (the lag's
// phase at 1.5 rad/s is 8.6e-5 deg).
TEST(LoopEdges, AtTheFloorTheLagLeavesTheAircraftsPoles) {
  const LoopPlant plant = MakeLoopPlant(B747CruiseBodyModel(), "rudder", {{"r", 1.0}});
  const LoopAnalysis none = AnalyzeLoop(plant, YawDamper(0));
  const LoopAnalysis floor = AnalyzeLoop(plant, YawDamper(kMinTimeConstant));
  ASSERT_TRUE(none.stable);
  EXPECT_TRUE(floor.stable);
  EXPECT_EQ(floor.nyquist.closed_loop_unstable, 0);
  ASSERT_EQ(floor.closed_loop_poles.size(), none.closed_loop_poles.size() + 1);
  EXPECT_NEAR(floor.closed_loop_poles.front().real(), -1.0 / kMinTimeConstant, 1.0);  // the lag
  for (std::size_t i = 0; i < none.closed_loop_poles.size(); ++i)
    EXPECT_LT(std::abs(floor.closed_loop_poles[i + 1] - none.closed_loop_poles[i]),
              10 * kMinTimeConstant * std::max(1.0, std::norm(none.closed_loop_poles[i])))
        << none.closed_loop_poles[i] << " vs " << floor.closed_loop_poles[i + 1];
  ASSERT_TRUE(floor.margins.gain_margin && floor.margins.phase_margin);
  EXPECT_NEAR(floor.margins.gain_margin->gain_margin_db, none.margins.gain_margin->gain_margin_db,
              1e-4);
  EXPECT_NEAR(floor.margins.phase_margin->phase_margin_deg,
              none.margins.phase_margin->phase_margin_deg, 1e-4);
}

// The verdict, the poles and the Nyquist count are one answer: stable exactly where every pole
// listed has Re < 0, and Z the number of poles listed with Re > 0. A plant 1/(s - a) under a
// small proportional gain and a sensor lag at the floor (spectral scale 1e6): with a = 5e-4 the
// closed-loop pole is +4.99e-4; before, the Nyquist contour was at 1e-9 of the scale, 1e-3,
// left of no pole: Z = 0 beside UNSTABLE. With a = -5e-4 the loop is stable.
TEST(LoopEdges, TheVerdictThePolesAndTheNyquistCountAgree) {
  for (double a : {5e-4, -5e-4, 0.3, -0.3}) {
    StateSpace g;
    g.A = Eigen::MatrixXd::Constant(1, 1, a);
    g.B = Eigen::VectorXd::Constant(1, 1.0);
    g.C = Eigen::RowVectorXd::Constant(1, 1.0);
    LoopDesign d;
    d.kp = 1e-6;
    d.sensor_lag = kMinTimeConstant;
    const LoopAnalysis loop = AnalyzeLoop(LoopPlantOf(g), d);
    int right = 0;
    bool all_left = true;
    for (const Complex& p : loop.closed_loop_poles) {
      right += p.real() > 0;
      all_left = all_left && p.real() < 0;
    }
    EXPECT_EQ(loop.stable, all_left) << a;
    EXPECT_EQ(loop.nyquist.closed_loop_unstable, right) << a;
    EXPECT_EQ(right, a > 0 ? 1 : 0) << a;  // the plant's pole, moved by 1e-6: still on its side
  }
}

// An integrator the loop does not close (theta -> elevator with kp = 0: the open loop is 0) is
// on the axis: listed with real part 0, the loop not stable, and not counted in Z.
TEST(LoopEdges, APoleOnTheAxisIsListedAsZeroAndIsNotStable) {
  StateSpace g;
  g.A = Eigen::MatrixXd::Zero(1, 1);
  g.B = Eigen::VectorXd::Constant(1, 1.0);
  g.C = Eigen::RowVectorXd::Constant(1, 1.0);
  LoopDesign d;
  d.ki = 1e-12;  // an integral state whose loop gain is negligible
  const LoopAnalysis loop = AnalyzeLoop(LoopPlantOf(g), d);
  EXPECT_FALSE(loop.stable);
  for (const Complex& p : loop.closed_loop_poles) EXPECT_EQ(p.real(), 0.0) << p;
  EXPECT_EQ(loop.nyquist.closed_loop_unstable, 0);
}

// The frequency response at every finite frequency: far above the roots, gain / (i w)^r
// (theta/elevator of the 747: relative degree 2, so -40 dB a decade and -180 deg more than the
// gain's phase); before, 1e308 rad/s was -inf dB and the decades before it rounding.
TEST(LoopEdges, TheFrequencyResponseIsFiniteUpToTheLargestDouble) {
  const Aircraft& ac = BundledAircraft("b747-cruise.yaml");
  const StateSpace block =
      MakeStateSpace(LinearModelAt(ac, TrimAt(ac, {}), Axes::kStability, AxesRule::kModelsOwn),
                     "elevator", "theta");
  const TransferFunction tf = ComputeTransferFunction(block);
  const HessenbergRealization h = MakeHessenbergRealization(block);
  ASSERT_EQ(tf.relative_degree, 2);
  const std::vector<double> w = {1e2, 9.9e2, 1.01e3, 1e4, 1e74, 1e152, 1e230, 1e308};
  const BodeData bode = Bode(h, tf, w);
  for (std::size_t k = 0; k < w.size(); ++k) {
    ASSERT_TRUE(std::isfinite(bode.magnitude_db[k])) << w[k];
    // |gain| / w^2 from 1e4 rad/s on (|roots| <= 1 here): to 1e-3 dB (the roots' share is
    // second order in |root| / w, ~1e-7 dB at 1e4 rad/s for the conjugate pairs and the real
    // zeros alike; the rounding of -12000 dB is 1e-12 dB).
    if (w[k] >= 1e4) {
      EXPECT_NEAR(bode.magnitude_db[k], 20 * std::log10(std::abs(tf.gain)) - 40 * std::log10(w[k]),
                  1e-3)
          << w[k];
    }
  }
  // The two ways agree where they meet (990 rad/s from the Hessenberg solve, 1010 from the
  // factors): 40 dB a decade over log10(1010 / 990) = 0.0087 decade is 0.35 dB; to 0.01 dB.
  EXPECT_NEAR(bode.magnitude_db[1] - bode.magnitude_db[2], 40 * std::log10(1.01e3 / 9.9e2), 0.01);
  EXPECT_NEAR(bode.phase_deg[7], bode.phase_deg[5], 1e-9);  // the asymptote's constant phase
}

// The same through the executable: one line naming the flag, exit 1, nothing on stdout.
TEST(LoopEdgesCli, AbsurdTimeConstantsAreRangeErrorsNamingTheFlag) {
  const std::string loop = "loop " + Data("b747-cruise.yaml") + " --input elevator --output theta";
  for (const auto& [flags, message] : std::initializer_list<std::pair<const char*, const char*>>{
           {" --pid -2,-0.5,-1 --sensor-lag 1e-300",
            "--sensor-lag: must be 0 (none) or in [1e-06, 10000] s"},
           {" --pid -2,-0.5,-1 --sensor-lag 1e-9", "--sensor-lag: must be 0 (none) or in"},
           {" --pid -2,-0.5,-1 --washout 1e-300", "--washout: must be 0 (none) or in"},
           {" --pid -2,-0.5,-1 --actuator-lag 1e300", "--actuator-lag: must be 0 (none) or in"},
           {" --pid -2,-0.5,-1 --derivative-filter 1e-300",
            "--derivative-filter: must be in [1e-06, 10000] s"}})
    ExpectCliError(loop + flags, 1, message);
}

TEST(LoopEdgesCli, FreqPrintsNoInfinityAtTheLargestDouble) {
  const CliResult r = RunCli("freq " + Data("b747-cruise.yaml") +
                             " --input elevator --output theta --wmax 1e308 --points 5 --csv -");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out.find("inf"), std::string::npos) << r.out;
  const auto rows = ParseCsv(r.out);
  ASSERT_EQ(rows.size(), 5u);
  for (const auto& row : rows) EXPECT_TRUE(std::isfinite(row[1]) && std::isfinite(row[2]));
  // -40 dB a decade from 1.77828e230 to 1e308 rad/s (77.75 decades), to 1e-4 dB (the CSV's 10
  // significant digits of values near -1e4 dB, and of the frequency).
  EXPECT_NEAR(rows[3][1] - rows[4][1], 40 * (308 - std::log10(rows[3][0])), 1e-4);
}

}  // namespace
}  // namespace flightsim::testing
