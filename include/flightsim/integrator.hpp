// Integration of an ordinary differential equation x' = f(t, x) with SUNDIALS CVODE (Adams-Moulton
// or BDF, Newton, dense direct linear solver), output on a uniform grid by CVODE's own
// interpolation.
// CVODE lives in src/integrator.cpp only; this header is dependency-free.
//
// Any system of this shape integrates (the nonlinear aircraft, a linear model x' = Ax + Bu(t),
// a closed loop with controller states):
//
//   struct MySystem {
//     int Size() const;                                          // number of states
//     void Rhs(double t, const double* x, double* x_dot) const;  // f(t, x)
//     // optional: the exact Jacobian df/dx, column-major Size() x Size()
//     void Jacobian(double t, const double* x, double* J) const;
//     // optional: event functions; the run stops where one goes from > 0 to <= 0
//     int NumEvents() const;
//     void Events(double t, const double* x, double* g) const;
//   };
//
// Integrate() is a template on the system, so the system's calls inline into a captureless
// trampoline; the CVODE glue in the .cpp reaches it through one function pointer: one indirect
// call per right-hand-side evaluation, no virtual dispatch, no std::function.
// Rhs, Jacobian and Events may throw: the exception is caught in the C callback, CVODE is told
// to stop (return -1) and the exception is rethrown after CVode() returns.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "flightsim/errors.hpp"

namespace flightsim {

enum class JacobianSource {
  kSystem,              // the system's Jacobian() (CVODE's difference quotients if it has none)
  kDifferenceQuotient,  // CVODE's internal difference-quotient approximation
};

// Tolerances past these make wrong answers, not faster ones. rtol above 1e-3 lets the error
// control accept steps that change a trim response's angles by degrees (rtol 10 gave theta
// -14.7 deg where the answer is -7.97 deg); below 1e-14 it asks for less than the rounding of
// a double (CVODE: CV_TOO_MUCH_ACC). atol is absolute on every state, whose scales are about
// 0.01 to 1 rad and rad/s for the angles and rates of a response, 1 to 100 m/s for the speeds
// and 1e3 m for the positions: 1e-4 is 1 % of a 0.01-rad response; below 1e-14 it is again
// under the rounding of the states of order one.
inline constexpr double kMinRelativeTolerance = 1e-14, kMaxRelativeTolerance = 1e-3;
inline constexpr double kMinAbsoluteTolerance = 1e-14, kMaxAbsoluteTolerance = 1e-4;

// CVODE's linear multistep family. Adams-Moulton (orders 1 to 12) takes fewer, longer steps on a
// smooth non-stiff response; BDF (orders 1 to 5) stays stable with steps far longer than the
// fastest decaying time constant, which is what a stiff system needs.
enum class IntegrationMethod {
  kAuto,   // from the stiffness of the Jacobian at the start (kStiffnessRatio)
  kAdams,  // Adams-Moulton
  kBdf,    // backward differentiation formulas
};

// kAuto chooses BDF when the Jacobian at the start has a stiffness ratio above this: the largest
// |lambda| of its decaying eigenvalues (Re lambda < 0) over the smallest nonzero |lambda| of all,
// floored at 1 / (t_final - t0), the slowest rate a run of that length resolves. Eigenvalues
// under 1e-9 of the largest count as zero (the positions and the heading integrate and do not
// decay). An aircraft is rarely stiff: the trimmed 747 of data/b747-cruise.yaml has a ratio of
// 523 over a 600 s run, and Adams-Moulton (to order 6) runs its elevator step in fewer steps
// than BDF and closer to the exact answer (735 against 939 steps; in about the same time:
// docs/performance.md); a fast actuator beside a slow spiral, or a stiff test
// system (tests/test_integrator_method.cpp), is past 1000.
inline constexpr double kStiffnessRatio = 1e3;

// The methods' names, "auto", "adams", "bdf" (the command line's --method, Python's method=).
const char* IntegrationMethodName(IntegrationMethod method);
// The method of a name above; InputError naming IntegratorOptions::method otherwise.
IntegrationMethod IntegrationMethodNamed(const std::string& name);

struct IntegratorOptions {
  double rtol = 1e-8;  // relative tolerance, [kMinRelativeTolerance, kMaxRelativeTolerance]
  double atol =
      1e-8;  // absolute tolerance, every state, [kMinAbsoluteTolerance, kMaxAbsoluteTolerance]
  long max_steps_per_output = 100000;  // CVODE's mxstep, per output interval
  JacobianSource jacobian = JacobianSource::kSystem;
  IntegrationMethod method = IntegrationMethod::kAuto;
};

// Where and how densely to integrate. The output grid is t0 + k / rate, k = 0, 1, ..., up to
// t_final (and t_final itself when it is not on the grid). Breakpoints are times where f jumps
// (a step input): CVODE stops there exactly and restarts, so the error control never
// integrates across a discontinuity. A breakpoint within a few ulps of an output time (0.3
// against 3 x 0.1) is merged with it, one within a few ulps of t0 or t_final is dropped.
struct IntegrationSpan {
  double t0 = 0;
  double t_final = 0;
  double rate = 10;  // output samples per second, Hz
  std::vector<double> breakpoints;
};

// CVODE's counters over the whole run (CVodeGetIntegratorStats and friends).
struct IntegratorStats {
  long steps = 0;
  long rhs_evaluations = 0;  // by the integrator
  long jacobian_evaluations = 0;
  long rhs_evaluations_jacobian = 0;  // by CVODE's difference-quotient Jacobian, if used
  long error_test_failures = 0;
  long nonlinear_iterations = 0;
  long nonlinear_convergence_failures = 0;
  long event_evaluations = 0;
  int restarts = 0;                                    // at breakpoints
  IntegrationMethod method = IntegrationMethod::kBdf;  // the one used (never kAuto)
  double stiffness_ratio = 0;  // of the Jacobian at the start, when kAuto computed it
  int last_order = 0;
  double last_step = 0;  // s
};

// States at the output times, sample k at x[k * size], ..., x[k * size + size - 1].
struct Trajectory {
  int size = 0;
  std::vector<double> t;
  std::vector<double> x;
  Eigen::Map<const Eigen::VectorXd> State(std::size_t k) const {
    return Eigen::Map<const Eigen::VectorXd>(x.data() + k * size, size);
  }
};

struct IntegrationResult {
  Trajectory trajectory;  // the grid up to t_end; its last sample is at t_end
  IntegratorStats stats;
  int stop_event = -1;  // index of the event that ended the run early, -1 if none did
  double t_end = 0;     // t_final, or the time of that event (an extra, off-grid sample)
};

namespace detail {

class StepPolynomial;

// CVODE's last step's interpolating polynomial, read at times inside the step (src/integrator.cpp:
// the first read by CVodeGetDky, the others from the same polynomial summed in the library,
// src/integrator_step_polynomial.hpp).
class StepSampler {
 public:
  StepSampler(void* cvode_memory, StepPolynomial& polynomial)
      : mem_(cvode_memory), polynomial_(polynomial) {}
  // The k-th derivative (0 or 1) of the interpolated state at t into values(); CVODE's flag
  // (negative: refused).
  int At(double t, int k);
  const double* values() const;

 private:
  void* mem_;
  StepPolynomial& polynomial_;
  bool tried_ = false, captured_ = false;
};

}  // namespace detail

// One internal step of CVODE, from t_start to t_end, and its interpolating polynomial (CVODE's
// dense output, as CVodeGetDky gives it), valid inside the step. Handed to a StepHook after
// every step.
class StepInterpolant {
 public:
  StepInterpolant(detail::StepSampler& sampler, int size, double t_start, double t_end)
      : sampler_(&sampler), size_(size), t_start_(t_start), t_end_(t_end) {}
  double t_start() const { return t_start_; }
  double t_end() const { return t_end_; }
  int size() const { return size_; }
  // The k-th time derivative of the interpolated state at t in [t_start, t_end], k = 0 (the
  // state) or 1, into out[0], ..., out[size - 1]. Throws NoSolutionError when CVODE refuses.
  void Evaluate(double t, int k, double* out) const;

 private:
  detail::StepSampler* sampler_;
  int size_;
  double t_start_, t_end_;
};

// Called after each internal step when given (Integrate's on_step; empty: nothing per step).
// After a stop at an event the last step ends at the event's time.
using StepHook = std::function<void(const StepInterpolant&)>;

namespace detail {

// The type-erased system the CVODE glue sees.
struct OdeCallbacks {
  int size = 0;
  int num_events = 0;
  const void* system = nullptr;
  void (*rhs)(const void*, double, const double*, double*) = nullptr;
  void (*jacobian)(const void*, double, const double*, double*) = nullptr;  // may be null
  void (*events)(const void*, double, const double*, double*) = nullptr;    // may be null
};

IntegrationResult IntegrateErased(const OdeCallbacks& system, const double* x0,
                                  const IntegrationSpan& span, const IntegratorOptions& options,
                                  const StepHook& on_step);

template <typename S, typename = void>
struct HasJacobian : std::false_type {};
template <typename S>
struct HasJacobian<S,
                   std::void_t<decltype(std::declval<const S&>().Jacobian(
                       0.0, static_cast<const double*>(nullptr), static_cast<double*>(nullptr)))>>
    : std::true_type {};

template <typename S, typename = void>
struct HasEvents : std::false_type {};
template <typename S>
struct HasEvents<S, std::void_t<decltype(std::declval<const S&>().NumEvents())>> : std::true_type {
};

}  // namespace detail

// Integrates `system` from x0 over `span`. Throws InputError for a bad span or tolerance (the
// message names the IntegrationSpan or IntegratorOptions field) and
// NoSolutionError when CVODE fails ("integration failed at t = ... s: <CVODE's reason>").
// `on_step`, when not empty, sees every internal step with its interpolant (StepHook).
template <typename System>
IntegrationResult Integrate(const System& system, const Eigen::VectorXd& x0,
                            const IntegrationSpan& span, const IntegratorOptions& options = {},
                            const StepHook& on_step = {}) {
  detail::OdeCallbacks cb;
  cb.size = system.Size();
  if (x0.size() != cb.size) throw InputError("Integrate: the initial state has the wrong size");
  cb.system = &system;
  cb.rhs = [](const void* s, double t, const double* x, double* f) {
    static_cast<const System*>(s)->Rhs(t, x, f);
  };
  if constexpr (detail::HasJacobian<System>::value) {
    cb.jacobian = [](const void* s, double t, const double* x, double* J) {
      static_cast<const System*>(s)->Jacobian(t, x, J);
    };
  }
  if constexpr (detail::HasEvents<System>::value) {
    cb.num_events = system.NumEvents();
    cb.events = [](const void* s, double t, const double* x, double* g) {
      static_cast<const System*>(s)->Events(t, x, g);
    };
  }
  return detail::IntegrateErased(cb, x0.data(), span, options, on_step);
}

}  // namespace flightsim
