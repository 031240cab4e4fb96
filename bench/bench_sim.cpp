// Speed of the nonlinear simulation: 600 s of the 747 after a 1 deg elevator step at
// rtol 1e-8 (Newton with the exact Jet Jacobian and with CVODE's difference quotients; the
// fixed point; BDF; with the extremes from the dense output), the same run through the
// linearized model (--linear), and the whole `flightsim step --csv` process.
#include <benchmark/benchmark.h>

#include <string>

#include "flightsim/aircraft_file.hpp"
#include "flightsim/linear_model.hpp"
#include "flightsim/linearize.hpp"
#include "flightsim/simulation.hpp"
#include "flightsim/trim.hpp"
#include "process.hpp"

namespace {

void SimulateStep(benchmark::State& state, flightsim::JacobianSource jacobian,
                  flightsim::IntegrationMethod method = flightsim::IntegrationMethod::kAuto,
                  bool extremes = false) {
  const flightsim::Aircraft ac =
      flightsim::LoadAircraft(std::string(FLIGHTSIM_DATA_DIR) + "/b747-cruise.yaml").aircraft;
  const flightsim::TrimResult trim = flightsim::Trim(ac, {});
  const flightsim::InputHistory step =
      flightsim::StepInput(flightsim::kElevator, 1.0 * flightsim::kDegToRad, 0.0);
  flightsim::SimulationOptions opt;
  opt.duration = 600.0;
  opt.integrator.rtol = 1e-8;
  opt.integrator.jacobian = jacobian;
  opt.integrator.method = method;
  opt.extremes = extremes;
  flightsim::IntegratorStats stats;
  for (auto _ : state) {
    const flightsim::SimulationResult r = flightsim::SimulateNonlinear(ac, trim, step, opt);
    stats = r.stats;
    benchmark::DoNotOptimize(r.trajectory.x.data());
  }
  state.counters["steps"] = static_cast<double>(stats.steps);
  state.counters["rhs"] = static_cast<double>(stats.rhs_evaluations);
  state.counters["rhs_jac"] = static_cast<double>(stats.rhs_evaluations_jacobian);
  state.counters["jac"] = static_cast<double>(stats.jacobian_evaluations);
  state.counters["err_fails"] = static_cast<double>(stats.error_test_failures);
  state.counters["nl_iters"] = static_cast<double>(stats.nonlinear_iterations);
}

void BM_Simulate747Step600s(benchmark::State& state) {
  SimulateStep(state, flightsim::JacobianSource::kSystem);
}
BENCHMARK(BM_Simulate747Step600s)->Unit(benchmark::kMillisecond);

// The same forced to BDF (kAuto takes Adams-Moulton for the 747: not stiff).
void BM_Simulate747Step600sBdf(benchmark::State& state) {
  SimulateStep(state, flightsim::JacobianSource::kSystem, flightsim::IntegrationMethod::kBdf);
}
BENCHMARK(BM_Simulate747Step600sBdf)->Unit(benchmark::kMillisecond);

// The default run with SimulationOptions::extremes: what finding the extremes from the dense
// output costs.
void BM_Simulate747Step600sExtremes(benchmark::State& state) {
  SimulateStep(state, flightsim::JacobianSource::kSystem, flightsim::IntegrationMethod::kAuto,
               true);
}
BENCHMARK(BM_Simulate747Step600sExtremes)->Unit(benchmark::kMillisecond);

void BM_Simulate747Step600sDifferenceQuotient(benchmark::State& state) {
  SimulateStep(state, flightsim::JacobianSource::kDifferenceQuotient);
}
BENCHMARK(BM_Simulate747Step600sDifferenceQuotient)->Unit(benchmark::kMillisecond);

// The same 600 s through the full 12-state body-axes linearization (the integration only; the
// linearization itself is bench_linearize's).
void BM_SimulateLinear747Step600s(benchmark::State& state) {
  const flightsim::Aircraft ac =
      flightsim::LoadAircraft(std::string(FLIGHTSIM_DATA_DIR) + "/b747-cruise.yaml").aircraft;
  const flightsim::TrimResult trim = flightsim::Trim(ac, {});
  const flightsim::LinearizedAircraft model =
      flightsim::Linearize(ac, trim, flightsim::Axes::kBody);
  const flightsim::InputHistory step =
      flightsim::StepInput(flightsim::kElevator, 1.0 * flightsim::kDegToRad, 0.0);
  flightsim::SimulationOptions opt;
  opt.duration = 600.0;
  opt.integrator.rtol = 1e-8;
  flightsim::IntegratorStats stats;
  for (auto _ : state) {
    const flightsim::SimulationResult r = flightsim::SimulateLinear(ac, trim, model, step, opt);
    stats = r.stats;
    benchmark::DoNotOptimize(r.trajectory.x.data());
  }
  state.counters["steps"] = static_cast<double>(stats.steps);
  state.counters["rhs"] = static_cast<double>(stats.rhs_evaluations);
  state.counters["jac"] = static_cast<double>(stats.jacobian_evaluations);
}
BENCHMARK(BM_SimulateLinear747Step600s)->Unit(benchmark::kMillisecond);

// The whole process: start-up, YAML, trim, 600 s at 10 Hz, 6001 CSV rows.
void BM_StepProcess(benchmark::State& state) {
  flightsim::bench::BenchmarkProcess(
      state,
      {FLIGHTSIM_EXE, "step", std::string(FLIGHTSIM_DATA_DIR) + "/b747-cruise.yaml", "--input",
       "elevator", "--amplitude", "1", "--duration", "600", "--rate", "10", "--csv", "-"});
}
BENCHMARK(BM_StepProcess)->UseManualTime()->Unit(benchmark::kMillisecond);

}  // namespace
