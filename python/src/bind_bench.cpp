// facade_seconds: the seconds calls of the facade take inside C++ (bench/python_overhead.py).
#include <chrono>
#include <ctime>
#include <memory>
#include <string>
#include <utility>

#include "bindings.hpp"

namespace flightsim::python {

using namespace py::literals;

namespace {

// The CPU time of the calling thread, s (what Python's time.thread_time() reads).
double ThreadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

}  // namespace

void BindBench(py::module_& m) {
  // For bench/python_overhead.py: the seconds `repeat` calls of TrimAircraft ("trim") or of
  // Analyse at its trim ("modes") take inside C++, the baseline of the Python call overhead:
  // (wall clock, this thread's CPU time), the second not counting the time other processes
  // of a loaded machine hold the core.
  m.def(
      "facade_seconds",
      [](const std::shared_ptr<Aircraft>& aircraft, const std::string& call, int repeat) {
        return WithoutGil([&] {
          const OperatingPoint point = TrimAircraft(aircraft, {});
          const auto start = std::chrono::steady_clock::now();
          const double cpu_start = ThreadCpuSeconds();
          for (int i = 0; i < repeat; ++i)
            if (call == "trim")
              TrimAircraft(aircraft, {});
            else
              Analyse(point, Axes::kStability);
          const double cpu = ThreadCpuSeconds() - cpu_start;
          return std::pair(
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), cpu);
        });
      },
      "aircraft"_a, "call"_a, "repeat"_a);
}

}  // namespace flightsim::python
