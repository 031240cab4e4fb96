// Speed of JSBSim's own aircraft files read by flightsim (issue #28): one state derivative of the
// c172x (piston engine and propeller, its <aerodynamics> functions) at its trim, and the whole
// `flightsim modes` process on the 737. JSBSim's root as the tests find it (tests/jsbsim_root.hpp:
// FLIGHTSIM_JSBSIM_ROOT, else the source tree's .venv); without one each benchmark is skipped
// with an error saying so. JSBSim's own load + FGTrim + FGLinearization and run() beside these:
// bench/peers.py.
#include <benchmark/benchmark.h>

#include <string>

#include "../tests/jsbsim_root.hpp"
#include "flightsim/aircraft_file.hpp"
#include "flightsim/airspeed.hpp"
#include "flightsim/analysis.hpp"
#include "flightsim/atmosphere.hpp"
#include "flightsim/dynamics.hpp"
#include "process.hpp"

namespace {

constexpr const char* kNoRoot =
    "no JSBSim root: set FLIGHTSIM_JSBSIM_ROOT or install the pinned jsbsim package in .venv "
    "(python/requirements.txt)";

std::string JsbsimFile(const std::string& root, const std::string& name) {
  return root + "/aircraft/" + name + "/" + name + ".xml";
}

// The c172x at the trim of the test C172xTrimsAsJsbsimDoes: 5,000 ft, 90 KCAS, level.
void BM_JsbsimC172xStateDerivative(benchmark::State& state) {
  const std::string root = flightsim::testing::JsbsimRoot();
  if (root.empty()) {
    state.SkipWithError(kNoRoot);
    return;
  }
  const flightsim::Aircraft ac = flightsim::LoadAircraft(JsbsimFile(root, "c172x")).aircraft;
  flightsim::TrimRequest request;
  flightsim::Condition c;
  c.altitude = 1524;
  c.speed = flightsim::TrueAirspeedFromCalibrated(90 * 1852.0 / 3600.0, flightsim::Isa(1524.0));
  request.condition = c;
  const flightsim::OperatingPoint op = flightsim::TrimAt(ac, request);
  if (!op.trim) {
    state.SkipWithError("the c172x does not trim at 5,000 ft, 90 KCAS");
    return;
  }
  const flightsim::TrimResult& t = *op.trim;
  for (auto _ : state) {
    flightsim::StateVector<double> f = flightsim::StateDerivative(ac, t.x, t.u, t.environment);
    benchmark::DoNotOptimize(f.data());
  }
}
BENCHMARK(BM_JsbsimC172xStateDerivative);

// The whole process: start-up, JSBSim XML, trim at 5,000 ft and 250 KCAS, linearization, modes,
// JSON output.
void BM_JsbsimModesProcess(benchmark::State& state) {
  const std::string root = flightsim::testing::JsbsimRoot();
  if (root.empty()) {
    state.SkipWithError(kNoRoot);
    return;
  }
  flightsim::bench::BenchmarkProcess(state, {FLIGHTSIM_EXE, "modes", JsbsimFile(root, "737"),
                                             "--altitude", "1524", "--cas", "250kt", "--json"});
}
BENCHMARK(BM_JsbsimModesProcess)->UseManualTime()->Unit(benchmark::kMillisecond);

}  // namespace
