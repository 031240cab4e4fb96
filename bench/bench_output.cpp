// Speed of the CSV's numbers: the 6001 rows of the 600 s 747 elevator step at 10 Hz (time, the 12
// states and the 4 controls, 17 columns at 10 significant digits), by the formatter the CSV and
// JSON use (WriteDigits, in place as ResponseCsv writes) and by fmt's "{:.10g}", which the CSV
// used before.
#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <iterator>
#include <string>
#include <vector>

#include "flightsim/aircraft_file.hpp"
#include "flightsim/digits.hpp"
#include "flightsim/simulation.hpp"
#include "flightsim/trim.hpp"

namespace {

// The numbers of the rows, row by row.
std::vector<double> StepRows() {
  const flightsim::Aircraft ac =
      flightsim::LoadAircraft(std::string(FLIGHTSIM_DATA_DIR) + "/b747-cruise.yaml").aircraft;
  const flightsim::TrimResult trim = flightsim::Trim(ac, {});
  flightsim::SimulationOptions opt;
  opt.duration = 600.0;
  const flightsim::SimulationResult r = flightsim::SimulateNonlinear(
      ac, trim, flightsim::StepInput(flightsim::kElevator, 1.0 * flightsim::kDegToRad, 0.0), opt);
  std::vector<double> rows;
  for (std::size_t k = 0; k < r.trajectory.t.size(); ++k) {
    rows.push_back(r.trajectory.t[k]);
    for (int i = 0; i < flightsim::kNumStates; ++i) rows.push_back(r.trajectory.State(k)[i]);
    for (int c = 0; c < flightsim::kNumControls; ++c) rows.push_back(r.controls[k][c]);
  }
  return rows;
}

constexpr int kColumns = 1 + flightsim::kNumStates + flightsim::kNumControls;

void BM_FormatDigits(benchmark::State& state) {
  const std::vector<double> rows = StepRows();
  // As ResponseCsv writes them: in place into room for the longest numbers.
  std::string out(rows.size() * (flightsim::MaxDigitsChars(10) + 1) + flightsim::kDigitsRoom, ' ');
  for (auto _ : state) {
    char* p = out.data();
    for (std::size_t i = 0; i < rows.size(); ++i) {
      p = flightsim::WriteDigits(p, rows[i], 10);
      *p++ = (i + 1) % kColumns == 0 ? '\n' : ',';
    }
    benchmark::DoNotOptimize(p);
    benchmark::ClobberMemory();
  }
  state.counters["numbers"] = static_cast<double>(rows.size());
  state.counters["ns_per_number"] = benchmark::Counter(
      static_cast<double>(rows.size()),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_FormatDigits)->Unit(benchmark::kMillisecond);

void BM_FormatDigitsFmt(benchmark::State& state) {
  const std::vector<double> rows = StepRows();
  for (auto _ : state) {
    fmt::memory_buffer out;
    for (std::size_t i = 0; i < rows.size(); ++i)
      fmt::format_to(std::back_inserter(out), (i + 1) % kColumns == 0 ? "{:.10g}\n" : "{:.10g},",
                     rows[i]);
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["numbers"] = static_cast<double>(rows.size());
}
BENCHMARK(BM_FormatDigitsFmt)->Unit(benchmark::kMillisecond);

}  // namespace
