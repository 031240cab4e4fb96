// The CVODE glue (SUNDIALS 6.4): RAII over the context, vector, matrix, linear solver and
// integrator memory; C callbacks that never let an exception through; every flag checked.
#include "flightsim/integrator.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdlib>
#include <exception>
#include <iterator>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "flightsim/errors.hpp"
#include "integrator_dense_lu.hpp"
#include "integrator_step_polynomial.hpp"
#include "integrator_vector_ops.hpp"

namespace flightsim::detail {

int StepSampler::At(double t, int k) {
  if (!tried_) {
    tried_ = true;
    const int flag = CVodeGetDky(mem_, t, 0, polynomial_.vector());
    if (flag < 0) return flag;
    double tn, h;
    captured_ = CVodeGetCurrentTime(mem_, &tn) == CV_SUCCESS &&
                CVodeGetLastStep(mem_, &h) == CV_SUCCESS && polynomial_.Capture(t, tn, h);
    if (k == 0) return flag;  // CVODE's own sum at t
  }
  if (!captured_) return CVodeGetDky(mem_, t, k, polynomial_.vector());
  return polynomial_.Evaluate(t, k) ? CV_SUCCESS : CV_BAD_T;
}

const double* StepSampler::values() const { return polynomial_.values(); }

namespace {

// Output samples of one run: 1e6 rows of 21 columns is ~170 MB of trajectory and CSV.
constexpr double kMaxOutputSamples = 1e6;

// Adams-Moulton's highest order. CVODE's default, 12, lets the order climb where the 600 s 747
// elevator step gains nothing by it: capped at 6 the run takes 735 steps instead of 839, is 20 %
// faster (each output's interpolation sums order + 1 vectors) and is more accurate (every state
// within 3.5e-7 of its excursion of a 1e-12 reference instead of 5.8e-6); 4 takes 1256 steps.
constexpr int kMaxAdamsOrder = 6;

// What the C callbacks see through CVODE's user_data.
struct CallbackState {
  const OdeCallbacks* system;
  std::exception_ptr exception;  // thrown by the system inside a callback, rethrown later
  std::string last_error;        // CVODE's last error message (routed, never on stderr)
};

// Right-hand side: 0 on success, 1 (recoverable: CVODE retries a smaller step) when f is not
// finite, -1 (unrecoverable) when the system threw.
int Rhs(sunrealtype t, N_Vector x, N_Vector x_dot, void* user_data) {
  auto* s = static_cast<CallbackState*>(user_data);
  try {
    s->system->rhs(s->system->system, t, N_VGetArrayPointer(x), N_VGetArrayPointer(x_dot));
    const double* f = N_VGetArrayPointer(x_dot);
    for (int i = 0; i < s->system->size; ++i)
      if (!std::isfinite(f[i])) return 1;
    return 0;
  } catch (...) {
    s->exception = std::current_exception();
    return -1;
  }
}

int Jacobian(sunrealtype t, N_Vector x, N_Vector /*fx*/, SUNMatrix J, void* user_data, N_Vector,
             N_Vector, N_Vector) {
  auto* s = static_cast<CallbackState*>(user_data);
  try {
    // SUNDenseMatrix data is column-major and contiguous, as the system writes it.
    s->system->jacobian(s->system->system, t, N_VGetArrayPointer(x), SUNDenseMatrix_Data(J));
    return 0;
  } catch (...) {
    s->exception = std::current_exception();
    return -1;
  }
}

int Events(sunrealtype t, N_Vector x, sunrealtype* g, void* user_data) {
  auto* s = static_cast<CallbackState*>(user_data);
  try {
    s->system->events(s->system->system, t, N_VGetArrayPointer(x), g);
    return 0;
  } catch (...) {
    s->exception = std::current_exception();
    return -1;
  }
}

void ErrorHandler(int error_code, const char* /*module*/, const char* /*function*/, char* msg,
                  void* user_data) {
  if (error_code < 0) static_cast<CallbackState*>(user_data)->last_error = msg;
}

struct ContextDeleter {
  void operator()(SUNContext c) const { SUNContext_Free(&c); }
};
struct VectorDeleter {
  void operator()(N_Vector v) const { N_VDestroy(v); }
};
struct MatrixDeleter {
  void operator()(SUNMatrix m) const { SUNMatDestroy(m); }
};
struct LinearSolverDeleter {
  void operator()(SUNLinearSolver s) const { SUNLinSolFree(s); }
};
struct CvodeDeleter {
  void operator()(void* mem) const { CVodeFree(&mem); }
};

// Owns everything CVODE needs. Members are destroyed in reverse order of declaration: CVODE
// memory, linear solver, matrix, vector, context, as SUNDIALS requires.
class Cvode {
 public:
  Cvode(const OdeCallbacks& system, const double* x0, double t0, const IntegratorOptions& options,
        IntegrationMethod method)
      : state_{&system, nullptr, {}} {
    SUNContext ctx = nullptr;
    if (SUNContext_Create(nullptr, &ctx) != 0) throw NoSolutionError("SUNContext_Create failed");
    context_.reset(ctx);
    x_.reset(N_VNew_Serial(system.size, context_.get()));
    if (!x_) throw NoSolutionError("N_VNew_Serial failed");
    for (int i = 0; i < system.size; ++i) NV_Ith_S(x_.get(), i) = x0[i];
    // One loop for a linear combination of vectors (the prediction, the interpolation) instead
    // of a call per term, and every loop compiled with optimisation (integrator_vector_ops.hpp);
    // CVODE's vectors are clones of this one and copy its operations.
    Check(N_VEnableFusedOps_Serial(x_.get(), SUNTRUE), "N_VEnableFusedOps_Serial", t0);
    UseOptimisedSerialOps(x_.get());
    polynomial_.emplace(x_.get(), system.size);
    if (!polynomial_->vector()) throw NoSolutionError("StepPolynomial: allocation failed");
    mem_.reset(
        CVodeCreate(method == IntegrationMethod::kAdams ? CV_ADAMS : CV_BDF, context_.get()));
    if (!mem_) throw NoSolutionError("CVodeCreate failed");
    void* mem = mem_.get();
    Check(CVodeSetErrHandlerFn(mem, ErrorHandler, &state_), "CVodeSetErrHandlerFn", t0);
    Check(CVodeInit(mem, flightsim::detail::Rhs, t0, x_.get()), "CVodeInit", t0);
    Check(CVodeSetUserData(mem, &state_), "CVodeSetUserData", t0);
    Check(CVodeSStolerances(mem, options.rtol, options.atol), "CVodeSStolerances", t0);
    Check(CVodeSetMaxNumSteps(mem, options.max_steps_per_output), "CVodeSetMaxNumSteps", t0);
    if (method == IntegrationMethod::kAdams)
      Check(CVodeSetMaxOrd(mem, kMaxAdamsOrder), "CVodeSetMaxOrd", t0);
    // Newton iteration (CVODE's default nonlinear solver) with the dense LU of
    // integrator_dense_lu.hpp.
    matrix_.reset(SUNDenseMatrix(system.size, system.size, context_.get()));
    if (!matrix_) throw NoSolutionError("SUNDenseMatrix failed");
    UseOptimisedDenseOps(matrix_.get());
    solver_.reset(NewDenseLuSolver(system.size, context_.get()));
    if (!solver_) throw NoSolutionError("NewDenseLuSolver failed");
    Check(CVodeSetLinearSolver(mem, solver_.get(), matrix_.get()), "CVodeSetLinearSolver", t0);
    if (system.jacobian && options.jacobian == JacobianSource::kSystem)
      Check(CVodeSetJacFn(mem, flightsim::detail::Jacobian), "CVodeSetJacFn", t0);
    if (system.num_events > 0) {
      Check(CVodeRootInit(mem, system.num_events, flightsim::detail::Events), "CVodeRootInit", t0);
      std::vector<int> direction(system.num_events, -1);  // leaving: from > 0 to <= 0
      Check(CVodeSetRootDirection(mem, direction.data()), "CVodeSetRootDirection", t0);
    }
  }

  void* mem() const { return mem_.get(); }
  N_Vector x() const { return x_.get(); }
  StepPolynomial& polynomial() { return *polynomial_; }

  // Throws the system's own exception if a callback stored one, else NoSolutionError with
  // CVODE's flag name and message when flag < 0.
  void Check(int flag, const char* call, double t) {
    if (state_.exception) std::rethrow_exception(std::exchange(state_.exception, nullptr));
    if (flag >= 0) return;
    char* name = CVodeGetReturnFlagName(flag);
    std::string reason = name ? name : std::to_string(flag);
    std::free(name);
    if (!state_.last_error.empty()) reason += ": " + state_.last_error;
    throw NoSolutionError("integration failed at t = " + FormatNumber(t) + " s (" + call +
                          "): " + reason);
  }

 private:
  CallbackState state_;
  std::unique_ptr<std::remove_pointer_t<SUNContext>, ContextDeleter> context_;
  std::unique_ptr<std::remove_pointer_t<N_Vector>, VectorDeleter> x_;
  std::optional<StepPolynomial> polynomial_;  // the output samples' vector (before mem_: CVODE
                                              // never holds it)
  std::unique_ptr<std::remove_pointer_t<SUNMatrix>, MatrixDeleter> matrix_;
  std::unique_ptr<std::remove_pointer_t<SUNLinearSolver>, LinearSolverDeleter> solver_;
  std::unique_ptr<void, CvodeDeleter> mem_;
};

void AppendSample(Trajectory& out, double t, const double* x) {
  out.t.push_back(t);
  out.x.insert(out.x.end(), x, x + out.size);
}

// An output sample inside CVODE's last step.
void AppendInterpolated(Cvode& cv, StepSampler& step, Trajectory& out, double t) {
  cv.Check(step.At(t, 0), "CVodeGetDky", t);
  AppendSample(out, t, step.values());
}

IntegratorStats ReadStats(Cvode& cv, double t) {
  IntegratorStats s;
  void* mem = cv.mem();
  long nsteps, nfevals, nlinsetups, netfails;
  int qlast, qcur;
  double hinused, hlast, hcur, tcur;
  cv.Check(CVodeGetIntegratorStats(mem, &nsteps, &nfevals, &nlinsetups, &netfails, &qlast, &qcur,
                                   &hinused, &hlast, &hcur, &tcur),
           "CVodeGetIntegratorStats", t);
  s.steps = nsteps;
  s.rhs_evaluations = nfevals;
  s.error_test_failures = netfails;
  s.last_order = qlast;
  s.last_step = hlast;
  cv.Check(CVodeGetNonlinSolvStats(mem, &s.nonlinear_iterations, &s.nonlinear_convergence_failures),
           "CVodeGetNonlinSolvStats", t);
  cv.Check(CVodeGetNumJacEvals(mem, &s.jacobian_evaluations), "CVodeGetNumJacEvals", t);
  cv.Check(CVodeGetNumLinRhsEvals(mem, &s.rhs_evaluations_jacobian), "CVodeGetNumLinRhsEvals", t);
  cv.Check(CVodeGetNumGEvals(mem, &s.event_evaluations), "CVodeGetNumGEvals", t);
  return s;
}

void Accumulate(IntegratorStats& total, const IntegratorStats& part) {
  total.steps += part.steps;
  total.rhs_evaluations += part.rhs_evaluations;
  total.jacobian_evaluations += part.jacobian_evaluations;
  total.rhs_evaluations_jacobian += part.rhs_evaluations_jacobian;
  total.error_test_failures += part.error_test_failures;
  total.nonlinear_iterations += part.nonlinear_iterations;
  total.nonlinear_convergence_failures += part.nonlinear_convergence_failures;
  total.event_evaluations += part.event_evaluations;
  total.last_order = part.last_order;
  total.last_step = part.last_step;
}

void CheckTolerances(const IntegratorOptions& o) {
  if (!(o.rtol >= kMinRelativeTolerance && o.rtol <= kMaxRelativeTolerance))
    throw InputError(
        "IntegratorOptions::rtol must be in [" + FormatNumber(kMinRelativeTolerance) + ", " +
        FormatNumber(kMaxRelativeTolerance) + "], got " +
        FormatNumber(o.rtol, o.rtol < 1 ? kMinRelativeTolerance : kMaxRelativeTolerance));
  if (!(o.atol >= kMinAbsoluteTolerance && o.atol <= kMaxAbsoluteTolerance))
    throw InputError(
        "IntegratorOptions::atol must be in [" + FormatNumber(kMinAbsoluteTolerance) + ", " +
        FormatNumber(kMaxAbsoluteTolerance) + "], got " +
        FormatNumber(o.atol, o.atol < 1e-6 ? kMinAbsoluteTolerance : kMaxAbsoluteTolerance));
}

// The Jacobian at the start: the system's, else forward differences of f.
Eigen::MatrixXd StartJacobian(const OdeCallbacks& system, double t0, const double* x0) {
  const int n = system.size;
  Eigen::MatrixXd J(n, n);
  if (system.jacobian) {
    system.jacobian(system.system, t0, x0, J.data());
    return J;
  }
  Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(x0, n), f0(n), f1(n);
  system.rhs(system.system, t0, x.data(), f0.data());
  for (int j = 0; j < n; ++j) {
    // sqrt(eps) relative: the difference quotient's truncation and rounding errors balance.
    const double h =
        std::sqrt(std::numeric_limits<double>::epsilon()) * std::max(1.0, std::abs(x[j]));
    const double saved = x[j];
    x[j] = saved + h;
    system.rhs(system.system, t0, x.data(), f1.data());
    x[j] = saved;
    J.col(j) = (f1 - f0) / h;
  }
  return J;
}

// The stiffness ratio of kStiffnessRatio (integrator.hpp); infinite when the eigenvalues cannot
// be had (a Jacobian that is not finite), so the choice falls to BDF.
double StiffnessRatio(const Eigen::MatrixXd& J, double duration) {
  if (!J.allFinite()) return std::numeric_limits<double>::infinity();
  const Eigen::EigenSolver<Eigen::MatrixXd> eigen(J, false);
  if (eigen.info() != Eigen::Success) return std::numeric_limits<double>::infinity();
  const Eigen::VectorXcd& lambda = eigen.eigenvalues();
  const double largest = lambda.cwiseAbs().maxCoeff();
  double fastest_decay = 0, slowest = std::numeric_limits<double>::infinity();
  for (const std::complex<double>& l : lambda) {
    const double size = std::abs(l);
    if (!(size > 1e-9 * largest)) continue;  // an integrator, not a mode
    slowest = std::min(slowest, size);
    if (l.real() < 0) fastest_decay = std::max(fastest_decay, size);
  }
  if (fastest_decay == 0) return 0;
  return fastest_decay / std::max(slowest, 1.0 / duration);
}

// One time CVODE is asked to reach: an output sample, a breakpoint, or both.
struct Stop {
  double t;
  bool output;
  bool breakpoint;
};

// The output grid t0 + k / rate (computed without accumulating rounding, t_final itself last
// when it is not on the grid) and the breakpoints inside (t0, t_final), merged in time order.
// Times closer than kMergeUlps ulps of the span's largest |t| are one stop (at the grid's time
// where one of them is on the grid): a breakpoint one rounding step from an output time (0.3
// against 3 x 0.1) would otherwise make CVODE restart there and then be asked for a tout it
// cannot distinguish from its current time (CV_TOO_CLOSE). Every stop is then more than that
// apart from the previous one and from t0.
std::vector<Stop> MergeStops(const IntegrationSpan& span) {
  constexpr double kMergeUlps = 64;
  const double scale = std::max({std::abs(span.t0), std::abs(span.t_final), 1e-300});
  const double tol = kMergeUlps * std::numeric_limits<double>::epsilon() * scale;
  const double dt = 1.0 / span.rate;
  const long n_grid = static_cast<long>(std::floor((span.t_final - span.t0) / dt + 1e-9));
  std::vector<Stop> grid, breaks, stops;
  grid.reserve(n_grid + 1);
  for (long k = 1; k <= n_grid; ++k)
    grid.push_back({std::min(span.t0 + k * dt, span.t_final), true, false});
  if (grid.empty() || grid.back().t < span.t_final - 1e-9 * dt)
    grid.push_back({span.t_final, true, false});
  for (double b : span.breakpoints)
    if (b > span.t0 + tol && b < span.t_final - tol) breaks.push_back({b, false, true});
  // In time order, an output before a breakpoint at the same time (the grid is in order).
  const auto earlier = [](const Stop& a, const Stop& b) { return a.t < b.t; };
  std::stable_sort(breaks.begin(), breaks.end(), earlier);
  stops.reserve(grid.size() + breaks.size());
  std::merge(grid.begin(), grid.end(), breaks.begin(), breaks.end(), std::back_inserter(stops),
             earlier);
  std::vector<Stop> merged;
  merged.reserve(stops.size());
  for (const Stop& s : stops) {
    const double previous = merged.empty() ? span.t0 : merged.back().t;
    if (s.t - previous > tol) {
      merged.push_back(s);
      continue;
    }
    if (merged.empty()) continue;  // a breakpoint at t0 itself: the start is a restart already
    Stop& m = merged.back();
    if (s.output && !m.output) m.t = s.t;  // the grid's time wins
    m.output = m.output || s.output;
    m.breakpoint = m.breakpoint || s.breakpoint;
  }
  return merged;
}

// Hands CVODE's last step, [t_start, t_end], to the hook (when there is one).
void ObserveStep(const StepHook& on_step, StepSampler& step, int size, double t_start,
                 double t_end) {
  if (on_step && t_end > t_start) on_step(StepInterpolant(step, size, t_start, t_end));
}

}  // namespace

IntegrationResult IntegrateErased(const OdeCallbacks& system, const double* x0,
                                  const IntegrationSpan& span, const IntegratorOptions& options,
                                  const StepHook& on_step) {
  CheckTolerances(options);
  if (!(span.rate > 0.0) || !std::isfinite(span.rate))
    throw InputError("output rate must be > 0 Hz");
  if (!(span.t_final > span.t0) || !std::isfinite(span.t_final) || !std::isfinite(span.t0))
    throw InputError("integration span: the final time must be after the start");

  // Bounded before the grid is allocated (and before the cast to long, undefined past its range).
  const double samples = (span.t_final - span.t0) * span.rate;
  if (!(samples <= kMaxOutputSamples))
    throw InputError("integration span: duration x output rate = " + FormatNumber(samples) +
                     " samples, more than " + FormatNumber(kMaxOutputSamples) +
                     "; shorten IntegrationSpan::t_final or lower IntegrationSpan::rate");
  const std::vector<Stop> stops = MergeStops(span);

  IntegrationResult result;
  Trajectory& out = result.trajectory;
  out.size = system.size;
  out.t.reserve(stops.size() + 1);
  out.x.reserve((stops.size() + 1) * system.size);

  IntegrationMethod method = options.method;
  if (method == IntegrationMethod::kAuto) {
    result.stats.stiffness_ratio =
        StiffnessRatio(StartJacobian(system, span.t0, x0), span.t_final - span.t0);
    method = result.stats.stiffness_ratio <= kStiffnessRatio ? IntegrationMethod::kAdams
                                                             : IntegrationMethod::kBdf;
  }
  Cvode cv(system, x0, span.t0, options, method);
  AppendSample(out, span.t0, N_VGetArrayPointer(cv.x()));
  // CVODE never steps past the next breakpoint (its stop time), the end when none is left.
  std::size_t next_break = 0;
  const auto set_stop_time = [&](double t) {
    while (next_break < stops.size() && !stops[next_break].breakpoint) ++next_break;
    const double stop = next_break < stops.size() ? stops[next_break].t : span.t_final;
    cv.Check(CVodeSetStopTime(cv.mem(), stop), "CVodeSetStopTime", t);
  };
  set_stop_time(span.t0);

  // CVODE steps one at a time (CV_ONE_STEP) and the output times inside each step are read off
  // its interpolating polynomial (CVodeGetDky), as CV_NORMAL does at a tout, but without a call,
  // an interpolation and an event evaluation per output time besides: at 10 Hz those were most
  // of the cost of a run (600 s of the 747: 6,001 outputs against 933 steps). The steps, the
  // outputs and the end at each stop time are CV_NORMAL's; the search for an event's root starts
  // from the last step instead of the last output time, so its time can differ in the last bits.
  IntegratorStats totals;
  double t = span.t0;  // CVODE's time: the end of its last step, or the root, or a stop time
  long steps_since_stop = 0;
  std::size_t k = 0;  // the next stop
  while (k < stops.size()) {
    if (steps_since_stop >= options.max_steps_per_output)
      throw NoSolutionError("integration failed at t = " + FormatNumber(t) +
                            " s (CVode): CV_TOO_MUCH_WORK: IntegratorOptions::max_steps_per_output"
                            " = " +
                            std::to_string(options.max_steps_per_output) +
                            " steps taken before reaching t = " + FormatNumber(stops[k].t) + " s");
    // tout sizes the first step after a (re)start, as CV_NORMAL's first tout did.
    const double t_start = t;
    const int flag = CVode(cv.mem(), stops[k].t, cv.x(), &t, CV_ONE_STEP);
    cv.Check(flag, "CVode", t);
    ++steps_since_stop;
    StepSampler step(cv.mem(), cv.polynomial());
    ObserveStep(on_step, step, system.size, t_start, t);
    if (flag == CV_ROOT_RETURN) {
      for (; k < stops.size() && stops[k].t < t; ++k)
        if (stops[k].output) AppendInterpolated(cv, step, out, stops[k].t);
      std::vector<int> found(system.num_events);
      cv.Check(CVodeGetRootInfo(cv.mem(), found.data()), "CVodeGetRootInfo", t);
      for (int i = 0; i < system.num_events && result.stop_event < 0; ++i)
        if (found[i] != 0) result.stop_event = i;
      AppendSample(out, t, N_VGetArrayPointer(cv.x()));
      break;
    }
    // Every stop this step reached; a breakpoint only ever at the step's end (the stop time).
    for (; k < stops.size() && stops[k].t <= t; ++k) {
      const Stop& stop = stops[k];
      steps_since_stop = 0;
      if (stop.output) AppendInterpolated(cv, step, out, stop.t);
      if (stop.breakpoint) {
        // Restart at the discontinuity: the history before it says nothing about f after it.
        // CVODE returned at the stop time exactly, its state there in cv.x().
        t = stop.t;
        Accumulate(totals, ReadStats(cv, t));
        cv.Check(CVodeReInit(cv.mem(), t, cv.x()), "CVodeReInit", t);
        ++totals.restarts;
        ++next_break;
        set_stop_time(t);
        ++k;
        break;
      }
    }
  }
  Accumulate(totals, ReadStats(cv, t));
  totals.method = method;
  totals.stiffness_ratio = result.stats.stiffness_ratio;
  result.stats = totals;
  result.t_end = out.t.back();
  return result;
}

}  // namespace flightsim::detail

namespace flightsim {

namespace {
constexpr std::pair<IntegrationMethod, const char*> kMethodNames[] = {
    {IntegrationMethod::kAuto, "auto"},
    {IntegrationMethod::kAdams, "adams"},
    {IntegrationMethod::kBdf, "bdf"}};
}  // namespace

const char* IntegrationMethodName(IntegrationMethod method) {
  for (const auto& [m, name] : kMethodNames)
    if (m == method) return name;
  return "auto";
}

IntegrationMethod IntegrationMethodNamed(const std::string& name) {
  for (const auto& [m, known] : kMethodNames)
    if (name == known) return m;
  throw InputError("IntegratorOptions::method must be auto, adams or bdf, got '" + name + "'");
}

void StepInterpolant::Evaluate(double t, int k, double* out) const {
  if (sampler_->At(t, k) < 0)
    throw NoSolutionError(
        "StepInterpolant::Evaluate: CVodeGetDky failed at t = " + FormatNumber(t) + " s (step " +
        FormatNumber(t_start_) + " to " + FormatNumber(t_end_) + " s)");
  const double* data = sampler_->values();
  std::copy(data, data + size_, out);
}

}  // namespace flightsim
