// Speed of the aircraft file's tables (aerodynamics.tables): one state derivative of
// data/navion-tables.yaml (the Navion's build-up as 20 tables, compiled to the DAVE-ML program)
// against the same derivative of data/navion.yaml's build-up, in double.
#include <benchmark/benchmark.h>

#include <string>

#include "flightsim/aircraft_file.hpp"
#include "flightsim/dynamics.hpp"
#include "flightsim/trim.hpp"

namespace {

void StateDerivativeOf(benchmark::State& state, const char* file) {
  const flightsim::Aircraft ac =
      flightsim::LoadAircraft(std::string(FLIGHTSIM_DATA_DIR) + "/" + file).aircraft;
  const flightsim::TrimResult t = flightsim::Trim(ac, {});
  flightsim::StateVector<double> x = t.x;
  x[flightsim::kQ] = 0.01;  // off the trim, so alphadot is not 0
  for (auto _ : state) {
    benchmark::DoNotOptimize(x.data());
    benchmark::DoNotOptimize(flightsim::StateDerivative(ac, x, t.u, t.environment));
  }
}

void BM_NavionTablesStateDerivative(benchmark::State& state) {
  StateDerivativeOf(state, "navion-tables.yaml");
}
BENCHMARK(BM_NavionTablesStateDerivative);

void BM_NavionBuildUpStateDerivative(benchmark::State& state) {
  StateDerivativeOf(state, "navion.yaml");
}
BENCHMARK(BM_NavionBuildUpStateDerivative);

}  // namespace
