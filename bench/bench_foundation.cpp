// Speed of the foundation: state derivative in double, one trim solve, sweep points with and
// without trim, the whole trim process.
#include <benchmark/benchmark.h>

#include <string>

#include "flightsim/aircraft_file.hpp"
#include "flightsim/analysis.hpp"
#include "flightsim/dynamics.hpp"
#include "flightsim/trim.hpp"
#include "process.hpp"

namespace {

const flightsim::Aircraft& Boeing747() {
  static const flightsim::Aircraft ac =
      flightsim::LoadAircraft(std::string(FLIGHTSIM_DATA_DIR) + "/b747-cruise.yaml").aircraft;
  return ac;
}

void BM_StateDerivative(benchmark::State& state) {
  const flightsim::Aircraft& ac = Boeing747();
  const flightsim::TrimResult trim = flightsim::Trim(ac, {});
  flightsim::StateVector<double> x = trim.x;
  x[flightsim::kQ] += 0.01;
  for (auto _ : state) {
    benchmark::DoNotOptimize(x);
    flightsim::StateVector<double> f = flightsim::StateDerivative(ac, x, trim.u, trim.environment);
    benchmark::DoNotOptimize(f);
  }
}
BENCHMARK(BM_StateDerivative);

void BM_TrimLevel(benchmark::State& state) {
  const flightsim::Aircraft& ac = Boeing747();
  for (auto _ : state) benchmark::DoNotOptimize(flightsim::Trim(ac, {}));
}
BENCHMARK(BM_TrimLevel)->Unit(benchmark::kMicrosecond);

void BM_TrimTurn(benchmark::State& state) {
  const flightsim::Aircraft& ac = Boeing747();
  flightsim::TrimRequest req;
  req.bank = 30.0 * flightsim::kDegToRad;
  for (auto _ : state) benchmark::DoNotOptimize(flightsim::Trim(ac, req));
}
BENCHMARK(BM_TrimTurn)->Unit(benchmark::kMicrosecond);

// Sweep points the limits make impossible against points they allow (#22: at most twice as
// long): the Navion on one thread, 100 points at 46 to 64 m/s and 19 to 20 km (each elevator
// past its limit, the message saying by how much) or 0 to 1 km (trim, modes and Levels).
void SweepNavionAt(benchmark::State& state, double lowest_altitude) {
  static const flightsim::Aircraft ac =
      flightsim::LoadAircraft(std::string(FLIGHTSIM_DATA_DIR) + "/navion.yaml").aircraft;
  flightsim::SweepRequest request;
  for (int i = 0; i < 10; ++i) {
    request.altitudes.push_back(lowest_altitude + 100.0 * i);
    request.speeds.push_back(46.0 + 2.0 * i);
  }
  request.threads = 1;
  int failed = 0;
  for (auto _ : state) {
    failed = 0;
    flightsim::Sweep(ac, request,
                     [&](const flightsim::SweepPoint& p) { failed += !p.error.empty(); });
  }
  state.counters["failed"] = failed;
}
void BM_SweepNavionTrimmed(benchmark::State& state) { SweepNavionAt(state, 0.0); }
BENCHMARK(BM_SweepNavionTrimmed)->Unit(benchmark::kMillisecond);
void BM_SweepNavionPastLimit(benchmark::State& state) { SweepNavionAt(state, 19000.0); }
BENCHMARK(BM_SweepNavionPastLimit)->Unit(benchmark::kMillisecond);

// The whole `flightsim trim` process: start-up, YAML, trim, output.
void BM_TrimProcess(benchmark::State& state) {
  flightsim::bench::BenchmarkProcess(
      state,
      {FLIGHTSIM_EXE, "trim", std::string(FLIGHTSIM_DATA_DIR) + "/b747-cruise.yaml", "--json"});
}
BENCHMARK(BM_TrimProcess)->UseManualTime()->Unit(benchmark::kMillisecond);

// A process that does no work: the start-up alone (loading, static initialisers, the CLI's
// construction) and the exit.
void BM_HelpProcess(benchmark::State& state) {
  flightsim::bench::BenchmarkProcess(state, {FLIGHTSIM_EXE, "--help"});
}
BENCHMARK(BM_HelpProcess)->UseManualTime()->Unit(benchmark::kMillisecond);

}  // namespace
