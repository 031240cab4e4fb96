// The caps of a loop spec (loop_spec.hpp; issue 27 item 4): a spec of 200 feedback rows and 200
// elements, which ran past 120 s, and time constants of 1e-300 s, which ran past 300 s, are
// refused by the reader in one line; a spec at the caps (16 rows, 4 x 16 elements, time
// constants of 1e-4 s) is read, and one of 4 rows at the floor analysed, its poles finite.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include "cli_runner.hpp"
#include "fixtures.hpp"
#include "flightsim/aircraft_file.hpp"
#include "flightsim/analysis.hpp"
#include "flightsim/errors.hpp"
#include "flightsim/format.hpp"
#include "flightsim/loop_spec.hpp"

namespace flightsim::testing {
namespace {

const char* const kControls[] = {"elevator", "throttle", "aileron", "rudder"};
const char* const kOutputs[] = {"q", "theta", "p", "phi", "r"};

// `rows` feedback rows, each a gyro or an attitude through a lag (and a washout on every third),
// and an element from each row to each of the four controls.
std::string Spec(int rows, double lag = 0.02, double washout = 1.0, double filter = 0.01) {
  std::string text =
      "controls: [elevator, throttle, aileron, rudder]\n"
      "outputs: [q, theta, p, phi, r]\nfeedback:\n";
  for (int i = 0; i < rows; ++i)
    text += "  - {name: z" + std::to_string(i) + ", gains: {" + kOutputs[i % 5] +
            ": 1}, lag: " + FormatNumber(lag) +
            (i % 3 == 2 ? ", washout: " + FormatNumber(washout) : std::string()) + "}\n";
  text += "controller:\n";
  for (int i = 0; i < rows; ++i)
    for (const char* c : kControls)
      text += "  - {control: " + std::string(c) + ", feedback: z" + std::to_string(i) +
              ", kp: -0.01, kd: -0.001, derivative_filter: " + FormatNumber(filter) + "}\n";
  return text;
}

std::string MessageOf(const std::string& text) {
  try {
    ParseLoopSpec(text, "spec.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(LoopSpecCaps, MoreRowsThanTheCapAreRefused) {
  // The spec: 200 rows and 800 elements here (its 200 elements, four controls each).
  for (const int rows : {kMaxSpecFeedback + 1, 200})
    EXPECT_EQ(MessageOf(Spec(rows)),
              "spec.yaml:3: feedback: " + std::to_string(rows) +
                  " rows, more than 16, the cap of a spec (a flight-control loop has a handful)");
}

TEST(LoopSpecCaps, TimeConstantsShorterThanTheFloorAreRefused) {
  const std::string why = " (a shorter time constant is no dynamics, and makes the loop stiff)";
  EXPECT_EQ(MessageOf(Spec(3, 1e-300)),
            "spec.yaml:4: feedback[0].lag: must be 0 (none) or in "
            "[0.0001, 10000] s, got 1e-300" +
                why);
  EXPECT_EQ(MessageOf(Spec(3, 0.02, 1e-300)),
            "spec.yaml:6: feedback[2].washout: must be 0 (none) or in [0.0001, 10000] s, got "
            "1e-300" +
                why);
  EXPECT_NE(MessageOf(Spec(3, 0.02, 1.0, 1e-300))
                .find("controller[0].derivative_filter: must be in [0.0001, 10000] s"),
            std::string::npos)
      << MessageOf(Spec(3, 0.02, 1.0, 1e-300));
  // 0 is "none" for a lag and a washout, as before.
  EXPECT_EQ(ParseLoopSpec(Spec(3, 0.0, 0.0), "spec.yaml").feedback[2].washout, 0.0);
}

// At the caps the spec is read: 16 rows, 4 x 16 elements, every time constant at the floor; a
// smaller spec at the floor is analysed to the end, every pole finite, one per state, and each
// of its rows and controls broken at its own point.
TEST(LoopSpecCaps, ASpecAtTheCapsIsReadAndOneAtTheFloorAnalysed) {
  const auto floor = kMinSpecTimeConstant;
  const LoopSpec at_caps = ParseLoopSpec(Spec(kMaxSpecFeedback, floor, floor, floor), "spec.yaml");
  EXPECT_EQ(at_caps.feedback.size(), static_cast<std::size_t>(kMaxSpecFeedback));
  EXPECT_EQ(at_caps.controller.size(), 4u * kMaxSpecFeedback);
  const Aircraft ac = LoadAircraft(DataFile("b747-cruise.yaml")).aircraft;
  const LoopSpec spec = ParseLoopSpec(Spec(4, floor, floor, floor), "spec.yaml");
  const SpecAnalysis a = LoopSpecAt(ac, TrimAt(ac, {}), spec);
  EXPECT_EQ(a.poles.size(), static_cast<std::size_t>(a.closed_loop.A.rows()));
  for (const NamedPole& p : a.poles) EXPECT_TRUE(std::isfinite(std::abs(p.pole))) << p.name;
  EXPECT_EQ(a.loops.size(), 4u + 4u);
}

// Through the command line: one line, exit 1, at once (the 60 s limit only keeps a regression
// from hanging the suite).
TEST(LoopSpecCaps, TheCommandLineRefusesInOneLine) {
  const std::string path = ::testing::TempDir() + "flightsim_spec_washout.yaml";
  std::ofstream(path) << Spec(3, 0.02, 1e-300);
  const CliResult r = RunCli("loop " + Data("b747-cruise.yaml") + " --spec " + path, 60);
  std::remove(path.c_str());
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_EQ(r.err, "flightsim: " + path +
                       ":6: feedback[2].washout: must be 0 (none) or in [0.0001, 10000] s, got "
                       "1e-300 (a shorter time constant is no dynamics, and makes the loop "
                       "stiff)\n");
  EXPECT_TRUE(r.out.empty());
}

}  // namespace
}  // namespace flightsim::testing
