// Trim with Ceres: unknowns z = [alpha, beta, phi, theta, psi_dot, de, da, dr, dp], residuals
// the six body accelerations, the flight-path angle and two constraints of the trim kind. A
// glide swaps the last unknown: the throttle is fixed and z[8] is the flight-path angle gamma.
#include "flightsim/trim.hpp"

#include <ceres/ceres.h>
#include <glog/logging.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <mutex>
#include <string>
#include <utility>

#include "flightsim/dynamics.hpp"
#include "flightsim/errors.hpp"
#include "flightsim/rotations.hpp"
#include "flightsim/validity.hpp"

namespace flightsim {
namespace {

constexpr int kUnknowns = 9;
enum Unknown : int { kAlpha = 0, kBeta, kBank, kPitch, kTurnRate, kControls };
// The unknown of the balance along the path: the throttle, or in a glide the flight-path angle.
constexpr int kPathUnknown = kControls + kThrottle;
constexpr const char* kResidualNames[kUnknowns] = {"u_dot",       "v_dot",        "w_dot",
                                                   "p_dot",       "q_dot",        "r_dot",
                                                   "flight path", "constraint 1", "constraint 2"};

// The kinematic setting of one trim: what is fixed, and the pitch rate of a pull-up.
struct TrimSetting {
  TrimKind kind;
  double V, gamma;
  double theta_dot = 0;    // pull-up: q = g (n - cos gamma) / V, wings level
  double load_factor = 1;  // pull-up
  double turn_rate = 0, bank = 0, sideslip = 0;
  bool bank_given = false;
  bool glide = false;  // gamma is z[kPathUnknown]; the throttle is fixed at `throttle`
  double throttle = 0;
};

// The controls of the unknowns: the throttle fixed in a glide.
template <typename T>
ControlVector<T> TrimControls(const TrimSetting& s, const T* z) {
  return ControlVector<T>(z[kControls + kElevator], z[kControls + kAileron], z[kControls + kRudder],
                          s.glide ? T(s.throttle) : z[kPathUnknown]);
}

// State of the trim unknowns: V_B from alpha, beta; body rates from the Euler-angle rates
// (0, theta_dot, psi_dot) by notes eq. (2.18). A gliding pull-up's theta_dot follows the
// solved gamma.
template <typename T>
StateVector<T> TrimState(const TrimSetting& s, const T* z) {
  using std::cos;
  using std::sin;
  StateVector<T> x = StateVector<T>::Zero();
  x[kU] = T(s.V) * cos(z[kAlpha]) * cos(z[kBeta]);
  x[kV] = T(s.V) * sin(z[kBeta]);
  x[kW] = T(s.V) * sin(z[kAlpha]) * cos(z[kBeta]);
  const T theta_dot = s.glide && s.kind == TrimKind::kPullUp
                          ? T(kGravity / s.V) * (T(s.load_factor) - cos(z[kPathUnknown]))
                          : T(s.theta_dot);
  const Vector3<T> euler_rates(T(0), theta_dot, z[kTurnRate]);
  x.template segment<3>(kP) = BodyRatesFromEulerRates(z[kBank], z[kPitch], euler_rates);
  x[kPhi] = z[kBank];
  x[kTheta] = z[kPitch];
  return x;
}

struct TrimResidual {
  const Aircraft& aircraft;
  const Environment& env;
  const TrimSetting& s;

  template <typename T>
  bool operator()(const T* z, T* r) const {
    using std::sin;
    const StateVector<T> x = TrimState(s, z);
    const ControlVector<T> u = TrimControls(s, z);
    StateVector<T> x_dot;
    try {
      x_dot = StateDerivative(aircraft, x, u, env);
    } catch (const NoSolutionError&) {
      // The model has no value here (a JSBSim piston engine that stops at this throttle and
      // airspeed): Ceres rejects the step and shortens it.
      return false;
    }
    // Accelerations over g; angular ones as the tangential acceleration at the reference
    // lengths (b/2 for roll and yaw, c/2 for pitch) over g.
    const double half_b = aircraft.geometry.b / 2, half_c = aircraft.geometry.c / 2;
    for (int i = 0; i < 3; ++i) r[i] = x_dot[kU + i] / kGravity;
    r[3] = x_dot[kP] * (half_b / kGravity);
    r[4] = x_dot[kQ] * (half_c / kGravity);
    r[5] = x_dot[kR] * (half_b / kGravity);
    const T gamma = s.glide ? z[kPathUnknown] : T(s.gamma);
    r[6] = -x_dot[kZ] / T(s.V) - sin(gamma);  // climb angle of the air-relative velocity
    switch (s.kind) {
      case TrimKind::kStraight:
      case TrimKind::kPullUp:
        r[7] = z[kBank];
        r[8] = z[kTurnRate];
        break;
      case TrimKind::kTurn:  // coordinated: beta = 0
        r[7] = s.bank_given ? z[kBank] - T(s.bank) : z[kTurnRate] - T(s.turn_rate);
        r[8] = z[kBeta];
        break;
      case TrimKind::kSideslip:
        r[7] = z[kBeta] - T(s.sideslip);
        r[8] = z[kTurnRate];
        break;
    }
    return true;
  }
};

using Unknowns = std::array<double, kUnknowns>;

// A deterministic first guess from the point-mass balance: CL for the load factor, Cm = 0 for
// the elevator, drag plus weight along the path for the throttle (a glide: the fixed thrust
// less the drag over the weight for sin gamma).
Unknowns InitialGuess(const Aircraft& ac, const FlightCondition& fc, const TrimSetting& s) {
  const Aerodynamics& a = *ac.aerodynamics;
  Unknowns z{};
  double bank = s.bank;
  if (s.kind == TrimKind::kTurn && !s.bank_given) bank = std::atan(s.V * s.turn_rate / kGravity);
  const double n = s.kind == TrimKind::kPullUp ? s.theta_dot * s.V / kGravity + std::cos(s.gamma)
                                               : std::cos(s.gamma) / std::cos(bank);
  const double qS = 0.5 * fc.density * s.V * s.V * ac.geometry.S;
  const double CL = n * ac.mass * kGravity / qS;
  const double alpha = a.CLa != 0 ? std::clamp((CL - a.CL0) / a.CLa, -0.2, 0.3) : 0.0;
  z[kAlpha] = alpha;
  z[kBeta] = s.kind == TrimKind::kSideslip ? s.sideslip : 0.0;
  z[kBank] = s.kind == TrimKind::kTurn ? bank : 0.0;
  z[kTurnRate] = s.kind == TrimKind::kTurn ? kGravity * std::tan(bank) / s.V : 0.0;
  z[kControls + kElevator] = a.Cmde != 0 ? -(a.Cm0 + a.Cma * alpha) / a.Cmde : 0.0;
  double max_thrust = 0;
  for (const Engine& e : ac.propulsion.engines) max_thrust += e.max_thrust;
  const double drag = qS * (a.CD0 + a.CDa * alpha + a.K * CL * CL);
  const double weight = ac.mass * kGravity;
  double gamma = s.gamma;
  if (s.glide) {
    gamma = std::asin(std::clamp((s.throttle * max_thrust - drag) / weight, -0.5, 0.5));
    z[kPathUnknown] = gamma;
  } else {
    const double needed = drag + weight * std::sin(s.gamma);
    z[kPathUnknown] = max_thrust > 0 ? std::clamp(needed / max_thrust, 0.05, 1.0) : 0.5;
  }
  z[kPitch] = alpha + gamma;
  return z;
}

// Ceres and glog write nothing: a failed trim is one line of the caller's (the library prints
// nothing, interface "Command line"). Ceres' own warnings (a non-finite residual, a rejected
// step) go through glog, whose threshold is process-wide: raised once, before the first solve.
void SilenceSolverLogging() {
  static std::once_flag once;
  std::call_once(once, [] {
    FLAGS_minloglevel = google::GLOG_FATAL;
    FLAGS_stderrthreshold = google::GLOG_FATAL;
    FLAGS_logtostderr = false;
  });
}

// Residuals at z, scaled as the solver sees them, evaluated afresh (not Ceres' bookkeeping).
std::array<double, kUnknowns> Residuals(const Aircraft& ac, const Environment& env,
                                        const TrimSetting& s, const Unknowns& z) {
  std::array<double, kUnknowns> r{};
  if (!TrimResidual{ac, env, s}(z.data(), r.data()))  // the model has no value here
    r.fill(std::numeric_limits<double>::quiet_NaN());
  return r;
}

// A model without a lift slope CLa (JSBSim's or DAVE-ML's functions and tables) gives the
// point-mass guess nothing (alpha and elevator 0, throttle 0.5 when it has no rated thrust),
// and a solve from there can fall onto a limit where the model is flat (a piston engine's
// thrust at full throttle) and stall. So the guess is taken from the model itself, one unknown
// at a time by the secant of two evaluations: alpha zeroing w_dot, then the elevator q_dot,
// then the throttle u_dot (not in a glide), each clamped to its range. An evaluation the model
// cannot make (an engine that stops) leaves that unknown as it was.
void GuessFromTheModel(const Aircraft& ac, const Environment& env, const TrimSetting& s,
                       Unknowns& z) {
  const double gamma = z[kPitch] - z[kAlpha];
  const auto secant = [&](int unknown, int residual, double a, double b, double lo, double hi) {
    Unknowns za = z, zb = z;
    za[unknown] = a;
    zb[unknown] = b;
    if (unknown == kAlpha) za[kPitch] = a + gamma, zb[kPitch] = b + gamma;
    const double ra = Residuals(ac, env, s, za)[residual];
    const double rb = Residuals(ac, env, s, zb)[residual];
    if (!std::isfinite(ra) || !std::isfinite(rb) || ra == rb) return;
    z[unknown] = std::clamp(a - ra * (b - a) / (rb - ra), lo, hi);
    if (unknown == kAlpha) z[kPitch] = z[kAlpha] + gamma;
  };
  secant(kAlpha, 2, 0.0, 0.1, -0.2, 0.3);
  const ControlLimit& de = ac.controls[kElevator];
  secant(kControls + kElevator, 4, std::clamp(0.0, de.min, de.max),
         std::clamp(-0.1, de.min, de.max), de.min, de.max);
  if (!s.glide) secant(kPathUnknown, 0, 0.5, 1.0, 0.05, 1.0);
}

// 0.5 |r|^2 of the residuals at z, or +inf when any of them is not finite.
double FreshCost(const std::array<double, kUnknowns>& r) {
  double cost = 0;
  for (double ri : r) {
    if (!std::isfinite(ri)) return std::numeric_limits<double>::infinity();
    cost += 0.5 * ri * ri;
  }
  return cost;
}

constexpr double kConvergedCost = 1e-20;  // 0.5 |r|^2: |r| ~ 1e-10 g

struct Solve {
  Unknowns z;
  double cost;  // FreshCost at z
  // Ceres stopped by one of its convergence tests (not the iteration limit, not a failed
  // evaluation) and the residuals evaluated afresh at z are finite and below kConvergedCost.
  // Ceres' final_cost is not used: it is -1 after a failed solve.
  bool converged;
  int iterations;
  ceres::TerminationType termination;
  bool stalled = false;  // stopped by StallOnALimit
};

// Stops a bounded solve that creeps to a minimum of positive cost on a limit, where no trim is
// (#22: a point without trim at most a few times a trimmed one). Such a descent is linear: each
// successful step's decrease d_k is about q d_(k-1) with q < 1, so the cost still to go is at
// most d_k q / (1 - q). It stops when three steps in a row shrink so (q < 0.9) and the cost less
// all that is still more than half the cost and above kStalledCost (|r| ~ 1e-4, 1e6 times a
// trim's): a descent to zero (a trim) never passes, its floor so estimated is about 0.
// A stall is only a shortcut: Trim takes it as "no trim inside the limits" only where the free
// solve then finds the trim past a limit, and otherwise runs the bounded search again without it
// (a slow descent that looked like a stall, the JSBSim minisgs's glide at 50 KCAS).
class StallOnALimit : public ceres::IterationCallback {
 public:
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& it) override {
    if (it.iteration == 0 || !it.step_is_successful) return ceres::SOLVER_CONTINUE;
    const double d = it.cost_change, q = d / last_decrease_;
    last_decrease_ = d;
    shrinking_ = d > 0 && q < 0.9 ? shrinking_ + 1 : 0;
    const double floor = it.cost - d * q / (1 - q);
    if (shrinking_ >= 3 && floor > 0.5 * it.cost && floor > kStalledCost) {
      stalled = true;
      return ceres::SOLVER_TERMINATE_SUCCESSFULLY;
    }
    return ceres::SOLVER_CONTINUE;
  }
  bool stalled = false;

 private:
  static constexpr double kStalledCost = 1e-8;
  double last_decrease_ = std::numeric_limits<double>::infinity();
  int shrinking_ = 0;
};

Solve RunSolver(const Aircraft& ac, const Environment& env, const TrimSetting& s, Unknowns z,
                bool bounded, bool stop_at_stall) {
  SilenceSolverLogging();
  ceres::Problem::Options problem_options;
  problem_options.cost_function_ownership = ceres::TAKE_OWNERSHIP;
  ceres::Problem problem(problem_options);
  auto* cost = new ceres::AutoDiffCostFunction<TrimResidual, kUnknowns, kUnknowns>(
      new TrimResidual{ac, env, s});
  problem.AddResidualBlock(cost, nullptr, z.data());
  // Angles stay inside the model's validity whatever the solver tries.
  for (int i : {kAlpha, kBeta, kBank, kPitch}) {
    problem.SetParameterLowerBound(z.data(), i, -kMaxAbsAngle);
    problem.SetParameterUpperBound(z.data(), i, kMaxAbsAngle);
  }
  if (s.glide) {  // the flight-path angle
    problem.SetParameterLowerBound(z.data(), kPathUnknown, -kMaxAbsAngle);
    problem.SetParameterUpperBound(z.data(), kPathUnknown, kMaxAbsAngle);
  }
  if (bounded) {
    for (int i = 0; i < kNumControls; ++i) {
      if (s.glide && i == kThrottle) continue;  // fixed
      problem.SetParameterLowerBound(z.data(), kControls + i, ac.controls[i].min);
      problem.SetParameterUpperBound(z.data(), kControls + i, ac.controls[i].max);
    }
    if (ac.aerodynamics->alpha_max) {
      problem.SetParameterLowerBound(z.data(), kAlpha, -*ac.aerodynamics->alpha_max);
      problem.SetParameterUpperBound(z.data(), kAlpha, *ac.aerodynamics->alpha_max);
    }
  }
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = 100;
  options.function_tolerance = 1e-9;  // relative change: stops a stagnating (failing) solve
  options.gradient_tolerance = 1e-20;
  options.parameter_tolerance = 1e-15;
  options.num_threads = 1;
  options.logging_type = ceres::SILENT;
  options.minimizer_progress_to_stdout = false;
  StallOnALimit stall;
  if (bounded && stop_at_stall) options.callbacks.push_back(&stall);
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  const double fresh = FreshCost(Residuals(ac, env, s, z));
  // A stall on a limit is the bounded problem's solution: CONVERGENCE, at a cost far from a trim.
  const ceres::TerminationType termination =
      stall.stalled ? ceres::CONVERGENCE : summary.termination_type;
  const bool converged = termination == ceres::CONVERGENCE && fresh < kConvergedCost;
  return {z,           fresh,        converged, static_cast<int>(summary.iterations.size()),
          termination, stall.stalled};
}

// A glide: the fixed throttle checked against its limits, and the flight-path angle left to the
// solver (a given one refused: it cannot be both).
void MakeGlide(const Aircraft& ac, const TrimRequest& req, TrimSetting& s) {
  s.glide = IsGlide(ac, req);
  if (!s.glide) return;
  const std::string why =
      req.glide || req.throttle
          ? "a glide (TrimRequest::glide, TrimRequest::throttle)"
          : "aircraft '" + ac.name + "' has no engines: its trim is a glide, which";
  if (req.given.gamma)
    throw InputError("trim: " + why +
                     " solves the flight-path angle; Condition::gamma cannot also be given");
  if (req.throttle) {
    const ControlLimit& lim = ac.controls[kThrottle];
    if (!std::isfinite(*req.throttle) || *req.throttle < lim.min || *req.throttle > lim.max)
      throw InputError("trim: TrimRequest::throttle must be within [" + FormatNumber(lim.min) +
                       ", " + FormatNumber(lim.max) + "] (controls.throttle), got " +
                       FormatNumber(*req.throttle));
    s.throttle = *req.throttle;
  }
  // Not used but by the first guess (InitialGuess: at gamma = 0); the residuals take the solved
  // gamma, and a pull-up's theta_dot from it (TrimState).
  s.gamma = 0;
  if (s.kind == TrimKind::kPullUp) s.theta_dot = kGravity * (s.load_factor - 1) / s.V;
}

TrimSetting MakeSetting(const Aircraft& ac, const TrimRequest& req, const FlightCondition& fc) {
  const int kinds = (req.turn_rate || req.bank) + bool(req.sideslip) + bool(req.load_factor);
  if (kinds > 1 || (req.turn_rate && req.bank))
    throw InputError(
        "trim: choose one of TrimRequest::turn_rate, TrimRequest::bank, TrimRequest::sideslip, "
        "TrimRequest::load_factor (they are different trim kinds)");
  TrimSetting s{TrimKind::kStraight, fc.speed, fc.gamma};
  if (req.turn_rate) {
    if (!std::isfinite(*req.turn_rate) || std::abs(*req.turn_rate) > 1.0)
      throw InputError("trim: TrimRequest::turn_rate must be within [-57.3, 57.3] deg/s");
    s.kind = TrimKind::kTurn;
    s.turn_rate = *req.turn_rate;
  } else if (req.bank) {
    if (!std::isfinite(*req.bank) || std::abs(*req.bank) >= 80 * kDegToRad)
      throw InputError("trim: TrimRequest::bank must be within (-80, 80) deg");
    s.kind = TrimKind::kTurn;
    s.bank = *req.bank;
    s.bank_given = true;
  } else if (req.sideslip) {
    if (!std::isfinite(*req.sideslip) || std::abs(*req.sideslip) >= 30 * kDegToRad)
      throw InputError("trim: TrimRequest::sideslip must be within (-30, 30) deg");
    s.kind = TrimKind::kSideslip;
    s.sideslip = *req.sideslip;
  } else if (req.load_factor) {
    if (!std::isfinite(*req.load_factor) || *req.load_factor <= 0 || *req.load_factor > 10)
      throw InputError("trim: TrimRequest::load_factor must be in (0, 10]");
    s.kind = TrimKind::kPullUp;
    s.load_factor = *req.load_factor;
    s.theta_dot = kGravity * (*req.load_factor - std::cos(fc.gamma)) / fc.speed;
  }
  MakeGlide(ac, req, s);
  return s;
}

// Why an unbounded solution is not a trim: the first control or alpha past its limit.
std::optional<std::string> LimitViolation(const Aircraft& ac, const TrimSetting& s,
                                          const Unknowns& z) {
  for (int i = 0; i < kNumControls; ++i) {
    if (s.glide && i == kThrottle) continue;  // fixed, within its limits
    const double v = z[kControls + i];
    const ControlLimit& lim = ac.controls[i];
    if (v < lim.min || v > lim.max) {
      const bool is_throttle = i == kThrottle;
      const std::string unit = is_throttle ? "" : " rad";
      std::string msg = std::string(kControlNames[i]) + " " + FormatNumber(v) + unit;
      if (!is_throttle) msg += " (" + FormatNumber(v / kDegToRad) + " deg)";
      msg += " is beyond its limit [" + FormatNumber(lim.min) + ", " + FormatNumber(lim.max) + "]" +
             unit + " by " + FormatNumber(v < lim.min ? lim.min - v : v - lim.max);
      return msg;
    }
  }
  const auto& alpha_max = ac.aerodynamics->alpha_max;
  if (alpha_max && std::abs(z[kAlpha]) > *alpha_max)
    return "alpha " + FormatNumber(z[kAlpha] / kDegToRad) +
           " deg is beyond aerodynamics.alpha_max " + FormatNumber(*alpha_max / kDegToRad) + " deg";
  return std::nullopt;
}

// The bounded unknowns (controls, alpha) that sit on a limit, as a list for messages.
std::string AtLimits(const Aircraft& ac, const TrimSetting& s, const Unknowns& z) {
  constexpr double kOnLimit = 1e-9;
  std::string names;
  auto add = [&names](const std::string& name) { names += (names.empty() ? "" : ", ") + name; };
  for (int i = 0; i < kNumControls; ++i) {
    if (s.glide && i == kThrottle) continue;  // fixed
    const double v = z[kControls + i];
    if (v <= ac.controls[i].min + kOnLimit || v >= ac.controls[i].max - kOnLimit)
      add(kControlNames[i]);
  }
  const auto& alpha_max = ac.aerodynamics->alpha_max;
  if (alpha_max && std::abs(z[kAlpha]) >= *alpha_max - kOnLimit) add("alpha");
  return names;
}

// The net moment at the answer as a coefficient, |I w_dot| / (qbar S l) with l = b, c, b: the
// solver's residuals are angular accelerations, which a huge inertia (1e300 kg m^2) makes
// vanish whatever the moment, so a solve can "converge" with the moments unbalanced (the
// Navion's elevator then 0.023 deg where the trim is 0.041 deg: a coefficient of ~3e-4). At the
// solver's own stopping test, |w_dot| ~ 1e-10 g / (l / 2), the coefficient is
// I / (qbar S l) x 2e-10 / l: 1e-10 for the Navion and the cruising 747, 6e-9 for the 747 near
// 20 km at 100 m/s (I / (qbar S c) = 24 s^2). 1e-6 (an elevator error of ~1e-6 rad) keeps a
// margin of 150 over that and still sees the unbalanced 3e-4.
constexpr double kMomentTolerance = 1e-6;

void RequireBalancedMoments(const Aircraft& ac, const ModelEvaluation<double>& ev) {
  const Eigen::Vector3d moment = ac.inertia.Tensor() * ev.x_dot.segment<3>(kP);
  const double qS = ev.air.qbar * ac.geometry.S;
  const double lengths[3] = {ac.geometry.b, ac.geometry.c, ac.geometry.b};
  const char* names[3] = {"rolling", "pitching", "yawing"};
  for (int i = 0; i < 3; ++i) {
    const double coefficient = std::abs(moment[i]) / (qS * lengths[i]);
    if (!(coefficient <= kMomentTolerance))
      throw NoSolutionError(std::string("no trim: the ") + names[i] +
                            " moment is not balanced at the solver's answer (net moment "
                            "coefficient " +
                            FormatNumber(coefficient) + ", more than " +
                            FormatNumber(kMomentTolerance) + ")");
  }
}

// Every quantity a trim reports is finite: a converged residual can hide an overflow elsewhere
// (a load factor or a thrust of 1e300 parameters). NoSolutionError names the first that is not.
void RequireFiniteResult(const TrimResult& t, const ModelEvaluation<double>& ev) {
  const std::pair<const char*, double> quantities[] = {{"alpha", t.alpha},
                                                       {"beta", t.beta},
                                                       {"theta", t.theta},
                                                       {"phi", t.phi},
                                                       {"turn rate", t.turn_rate},
                                                       {"elevator", t.elevator},
                                                       {"aileron", t.aileron},
                                                       {"rudder", t.rudder},
                                                       {"throttle", t.throttle},
                                                       {"thrust", t.thrust},
                                                       {"load factor", t.load_factor},
                                                       {"residual", t.residual}};
  for (const auto& [name, value] : quantities)
    if (!std::isfinite(value))
      throw NoSolutionError(std::string("no trim: the ") + name + " at the solution is " +
                            FormatNumber(value) + ", not a finite number");
  for (int i = 0; i < kNumStates; ++i)
    if (!std::isfinite(t.x[i]))
      throw NoSolutionError(std::string("no trim: the trimmed state is not finite (") +
                            kStateNames[i] + " = " + FormatNumber(t.x[i]) + ")");
  for (int i = 0; i < kNumStates; ++i)
    if (!std::isfinite(ev.x_dot[i]))
      throw NoSolutionError(std::string("no trim: the state derivative at the solution is not "
                                        "finite (") +
                            kStateNames[i] + "_dot = " + FormatNumber(ev.x_dot[i]) + ")");
}

}  // namespace

bool IsGlide(const Aircraft& ac, const TrimRequest& req) {
  return req.glide || req.throttle ||
         (ac.propulsion.engines.empty() && !ac.propulsion.daveml && !ac.propulsion.jsbsim);
}

TrimResult Trim(const Aircraft& ac, const TrimRequest& req) {
  if (!ac.aerodynamics)
    throw InputError("trim: aircraft '" + ac.name +
                     "' has only stability_derivatives; trim needs an `aerodynamics` block");
  const FlightCondition fc =
      ResolveCondition(req.condition.value_or(ac.condition), MachLimitOf(ac));
  const TrimSetting s = MakeSetting(ac, req, fc);
  const Environment env = fc.environment();

  // Bounded solves from the physical guess and, where the solver stalled away from every limit
  // (a local minimum, not a limit), from two fixed alternatives.
  Unknowns guess = InitialGuess(ac, fc, s);
  if (ac.aerodynamics->CLa == 0) GuessFromTheModel(ac, env, s, guess);
  const auto bounded_search = [&](bool stop_at_stall) {
    Solve best{guess, std::numeric_limits<double>::infinity(), false, 0, ceres::FAILURE};
    for (double alpha_shift : {0.0, 0.1, -0.05}) {
      Unknowns start = guess;
      start[kAlpha] += alpha_shift;
      start[kPitch] += alpha_shift;
      const Solve sol = RunSolver(ac, env, s, start, /*bounded=*/true, stop_at_stall);
      if (sol.converged || (!best.converged && sol.cost < best.cost)) best = sol;
      if (best.converged || !AtLimits(ac, s, best.z).empty()) break;
    }
    return best;
  };
  // First with the stall stop: where the limits leave no trim, the free solve then says by how
  // much without the bounded solve's slow creep to its limit.
  Solve best = bounded_search(/*stop_at_stall=*/true);
  if (!best.converged) {
    // No trim inside the limits: find out whether one exists outside them, to say by how much.
    const Solve free = RunSolver(ac, env, s, guess, /*bounded=*/false, /*stop_at_stall=*/false);
    if (free.converged) {
      if (auto why = LimitViolation(ac, s, free.z)) throw NoSolutionError("no trim: " + *why);
    }
    // A stall no limit explains (a slow descent to a trim): the bounded search again, to its end.
    if (best.stalled) best = bounded_search(/*stop_at_stall=*/false);
  }
  if (!best.converged) {
    const std::string stopped_at = AtLimits(ac, s, best.z);
    const std::array<double, kUnknowns> r = Residuals(ac, env, s, best.z);
    int worst = 0;  // the largest residual, a non-finite one first
    const auto size = [](double v) { return std::isfinite(v) ? std::abs(v) : HUGE_VAL; };
    for (int i = 1; i < kUnknowns; ++i)
      if (size(r[i]) > size(r[worst])) worst = i;
    const std::string solver =
        best.termination == ceres::CONVERGENCE
            ? ""
            : std::string(" (solver: ") + ceres::TerminationTypeToString(best.termination) + ")";
    throw NoSolutionError("no trim: did not converge" + solver + "; largest scaled residual " +
                          FormatNumber(r[worst]) + " in " + kResidualNames[worst] +
                          (stopped_at.empty() ? "" : "; at its limit: " + stopped_at));
  }

  TrimResult res;
  res.kind = s.kind;
  res.condition = fc;
  res.environment = env;
  res.iterations = best.iterations;
  const Unknowns& z = best.z;
  res.glide = s.glide;
  if (s.glide) res.condition.gamma = z[kPathUnknown];
  res.x = TrimState(s, z.data());
  res.u = TrimControls(s, z.data());
  const ModelEvaluation<double> ev = EvaluateModel(ac, res.x, res.u, env);
  if (auto why = ModelValidity(res.x, env)) throw NoSolutionError("no trim: " + *why);
  res.alpha = z[kAlpha];
  res.beta = z[kBeta];
  res.phi = z[kBank];
  res.theta = z[kPitch];
  res.turn_rate = z[kTurnRate];
  res.elevator = res.u[kElevator];
  res.aileron = res.u[kAileron];
  res.rudder = res.u[kRudder];
  res.throttle = res.u[kThrottle];
  res.thrust = ev.thrust;
  res.load_factor = ev.load_factor;
  res.residual = ev.x_dot.segment<6>(kU).cwiseAbs().maxCoeff();
  RequireFiniteResult(res, ev);
  RequireBalancedMoments(ac, ev);
  return res;
}

}  // namespace flightsim
