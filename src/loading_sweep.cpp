// Sweep (include/flightsim/analysis.hpp): trim and modes over a grid, in batches on a few
// threads, handed out in grid order. It lives with the loading (loading.hpp's component): each
// point is the aircraft at its loading, AircraftAtLoading, and loading.hpp builds on
// analysis.hpp (ReferenceConditionError), so the facade's own files cannot include it.
#include <algorithm>
#include <atomic>
#include <exception>
#include <optional>
#include <system_error>
#include <thread>
#include <variant>

#include "analysis_model.hpp"
#include "flightsim/analysis.hpp"
#include "flightsim/dynamics.hpp"
#include "flightsim/linearize.hpp"
#include "flightsim/loading.hpp"

namespace flightsim {

namespace {

// Points solved per thread before the batch is handed to the sink: large enough that thread
// start-up (~50 us) is noise beside ~1 ms per point, small enough to hold (a point is ~3 kB).
constexpr std::size_t kPointsPerThreadInBatch = 64;

struct Slot {
  SweepPoint point;
  std::exception_ptr coupled;  // CoupledFlightError: refuses the whole sweep
};

// The condition of one point: the base at the point's ISA altitude (a density override does not
// apply) and speed or Mach (each replaces the other).
Condition PointCondition(const Condition& base, const SweepPoint& p) {
  Condition c = base;
  c.altitude = p.altitude;
  c.density.reset();
  if (p.speed) {
    c.speed = p.speed;
    c.mach.reset();
  }
  if (p.mach) {
    c.mach = p.mach;
    c.speed.reset();
  }
  return c;
}

// Static margin -Cm_alpha / CL_alpha, CL_alpha = -Cza - CD0 (Cza = -(CL_alpha + CD0)).
double StaticMargin(const StabilityDerivatives& d) { return d.Cma / (d.Cza + d.CD0); }

void Solve(const Aircraft& file_aircraft, const SweepRequest& request, Slot& slot) {
  SweepPoint& p = slot.point;
  try {
    TrimRequest trim = request.trim;
    trim.condition = PointCondition(request.base, p);
    p.condition = ResolveCondition(*trim.condition, MachLimitOf(file_aircraft));
    Loading loading;
    loading.mass = p.mass;
    loading.cg = p.cg;
    loading.cg_mac = p.cg_mac;
    std::optional<Aircraft> moved;
    if (p.mass || p.cg || p.cg_mac) moved = AircraftAtLoading(file_aircraft, loading);
    const Aircraft& aircraft = moved ? *moved : file_aircraft;
    const OperatingPoint op = TrimAt(aircraft, trim);
    p.condition = op.condition;  // a glide's flight-path angle is the trim's
    ModesAnalysis a = AnalyzeModes(aircraft, op, Axes::kStability);
    if (a.derivatives) p.static_margin = StaticMargin(*a.derivatives);
    if (aircraft.flying_qualities)
      p.levels = HandlingQualities(a.modes, *aircraft.flying_qualities, a.n_alpha);
    p.modes = std::move(a.modes);
    p.trim = op.trim;
  } catch (const CoupledFlightError&) {
    slot.coupled = std::current_exception();
  } catch (const InputError& e) {
    p.error = e.what();
  } catch (const NoSolutionError& e) {
    p.error = e.what();
  }
}

// Solves slots[0..n) on up to `threads` threads (the calling one included). Every thread is
// joined before this returns or throws; a thread that cannot be started leaves its share to the
// others; the first exception a worker throws is rethrown after the joins.
void SolveBatch(const Aircraft& aircraft, const SweepRequest& request, std::vector<Slot>& slots,
                unsigned threads) {
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  std::atomic<bool> failed{false};
  auto work = [&] {
    try {
      for (std::size_t i = next++; i < slots.size(); i = next++) Solve(aircraft, request, slots[i]);
    } catch (...) {
      if (!failed.exchange(true)) failure = std::current_exception();
      next = slots.size();  // the others stop at their next point
    }
  };
  std::vector<std::thread> pool;
  struct JoinAll {
    std::vector<std::thread>& pool;
    ~JoinAll() {
      for (std::thread& t : pool)
        if (t.joinable()) t.join();
    }
  } join_all{pool};
  for (unsigned t = 1; t < threads; ++t) {
    try {
      pool.emplace_back(work);
    } catch (const std::system_error&) {
      break;  // no more threads: the ones started, and this one, do the work
    }
  }
  work();
  for (std::thread& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
}

unsigned WorkerCount(unsigned requested) {
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  return requested == 0 ? cores : std::min(requested, cores);
}

}  // namespace

void Sweep(const Aircraft& aircraft, const SweepRequest& request,
           const std::function<void(const SweepPoint&)>& sink) {
  std::visit(
      [](const auto& model) {
        model.RequireNonlinearModel("sweep trims at every point and needs `aerodynamics`");
      },
      detail::ModelOf(aircraft));
  if (!request.speeds.empty() && !request.machs.empty())
    throw InputError("SweepRequest::speeds and ::machs: give one of them, not both");
  if (request.trim.given.gamma && IsGlide(aircraft, request.trim))
    throw InputError(
        "Sweep: every point is a glide (TrimRequest::glide, TrimRequest::throttle, or no "
        "engines), which solves the flight-path angle; Condition::gamma cannot also be given");
  if (!request.cgs.empty() && !request.cg_macs.empty())
    throw InputError("SweepRequest::cgs and ::cg_macs: give one of them, not both");
  const std::vector<double> base_altitude{request.base.altitude};
  const std::vector<double>& altitudes =
      request.altitudes.empty() ? base_altitude : request.altitudes;
  const bool by_mach = !request.machs.empty();
  const std::vector<double>& values = by_mach ? request.machs : request.speeds;
  const bool by_mac = !request.cg_macs.empty();
  const std::vector<double>& cgs = by_mac ? request.cg_macs : request.cgs;
  // Each axis's count (an empty one: one point), and the grid's in double: no overflow.
  const std::size_t n_values = std::max<std::size_t>(1, values.size());
  const std::size_t n_masses = std::max<std::size_t>(1, request.masses.size());
  const std::size_t n_cgs = std::max<std::size_t>(1, cgs.size());
  const double grid = static_cast<double>(altitudes.size()) * static_cast<double>(n_values) *
                      static_cast<double>(n_masses) * static_cast<double>(n_cgs);
  if (grid > static_cast<double>(kMaxSweepPoints))
    throw InputError(
        "SweepRequest::altitudes x speeds/machs x masses x cgs/cg_macs: " + FormatNumber(grid) +
        " points, more than " + FormatNumber(static_cast<double>(kMaxSweepPoints)));
  const std::size_t per_altitude = n_values * n_masses * n_cgs;
  const std::size_t total = altitudes.size() * per_altitude;
  const unsigned threads = WorkerCount(request.threads);
  const std::size_t batch = kPointsPerThreadInBatch * threads;
  std::vector<Slot> slots;
  for (std::size_t first = 0; first < total; first += batch) {
    const std::size_t n = std::min(batch, total - first);
    slots.assign(n, Slot{});
    for (std::size_t k = 0; k < n; ++k) {
      SweepPoint& p = slots[k].point;
      const std::size_t i = first + k;
      p.altitude = altitudes[i / per_altitude];
      const std::size_t value = i / (n_masses * n_cgs) % n_values;
      if (values.empty()) {
        p.speed = request.base.speed;
        p.mach = request.base.mach;
      } else if (by_mach) {
        p.mach = values[value];
      } else {
        p.speed = values[value];
      }
      if (!request.masses.empty()) p.mass = request.masses[i / n_cgs % n_masses];
      if (!cgs.empty()) (by_mac ? p.cg_mac : p.cg) = cgs[i % n_cgs];
    }
    SolveBatch(aircraft, request, slots, threads);
    for (const Slot& s : slots)
      if (s.coupled) std::rethrow_exception(s.coupled);
    for (const Slot& s : slots) sink(s.point);
  }
}

}  // namespace flightsim
