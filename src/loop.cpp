// One feedback loop (notes ch. 7): the compensator, the closed loop as one state space, the
// open loop, margins (§7.2) and the Nyquist criterion.
#include "flightsim/loop.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <iterator>
#include <string>

#include "flightsim/errors.hpp"
#include "flightsim/types.hpp"
#include "loop_contour.hpp"

namespace flightsim {
namespace {

using Complex = std::complex<double>;

// Index of `name` in `names`, -1 if absent.
int IndexOf(const std::vector<std::string>& names, const std::string& name) {
  const auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

}  // namespace

void CheckTimeConstant(double tau, const std::string& field, bool zero_is_none) {
  if (zero_is_none && tau == 0) return;
  if (!(tau >= kMinTimeConstant && tau <= kMaxTimeConstant))
    throw InputError(field + ": must be " + (zero_is_none ? "0 (none) or " : "") + "in [" +
                     FormatNumber(kMinTimeConstant) + ", " + FormatNumber(kMaxTimeConstant) +
                     "] s (a faster pole is past what the analysis resolves; flight-control "
                     "elements lag by 1 ms or more), got " +
                     FormatNumber(tau, tau < 1 ? kMinTimeConstant : kMaxTimeConstant));
}

namespace detail {

double ArgumentChangeAlongContour(const std::function<Complex(Complex)>& f, double sigma0,
                                  double w_max) {
  // Each step of the grid is subdivided until the argument moves by less than 0.3 rad.
  double total = 0.0;
  struct Step {
    double w0, w1;
    Complex f0, f1;
    int depth;
  };
  std::vector<Step> stack;
  const std::vector<double> grid = LogSpace(1e-3 * sigma0, w_max, 20 * 16 + 1);
  auto at = [&](double w) { return f(Complex(sigma0, w)); };
  double w_prev = 0.0;
  Complex f_prev = at(0.0);
  for (double w : grid) {
    const Complex fw = at(w);
    stack.push_back({w_prev, w, f_prev, fw, 0});
    while (!stack.empty()) {
      const Step s = stack.back();
      stack.pop_back();
      const double d = std::arg(s.f1 / s.f0);
      if (std::abs(d) < 0.3 || s.depth >= 40) {
        total += d;
        continue;
      }
      const double wm = s.w0 == 0.0 ? 0.5 * s.w1 : std::sqrt(s.w0 * s.w1);
      const Complex fm = at(wm);
      stack.push_back({wm, s.w1, fm, s.f1, s.depth + 1});  // popped after the first half
      stack.push_back({s.w0, wm, s.f0, fm, s.depth + 1});
    }
    w_prev = w;
    f_prev = fw;
  }
  return total;
}

}  // namespace detail

Compensator MakeCompensator(const LoopDesign& d) {
  for (double k : {d.kp, d.ki, d.kd}) {
    if (!std::isfinite(k)) throw InputError("LoopDesign::kp/ki/kd: gains must be finite numbers");
    if (std::abs(k) > kMaxLoopGain)
      throw InputError("LoopDesign::kp/ki/kd: gains must be within +-" +
                       FormatNumber(kMaxLoopGain) + " (SI, per rad of error), got " +
                       FormatNumber(k, kMaxLoopGain));
  }
  if (d.kd != 0) CheckTimeConstant(d.derivative_filter, "LoopDesign::derivative_filter", false);
  CheckTimeConstant(d.sensor_lag, "LoopDesign::sensor_lag");
  CheckTimeConstant(d.washout, "LoopDesign::washout");
  CheckTimeConstant(d.actuator_lag, "LoopDesign::actuator_lag");
  if (!std::isfinite(d.sensor_gain) || d.sensor_gain == 0 || std::abs(d.sensor_gain) > kMaxLoopGain)
    throw InputError("LoopDesign::sensor_gain: must be a nonzero number within +-" +
                     FormatNumber(kMaxLoopGain) + ", got " + FormatNumber(d.sensor_gain));
  if (d.proportional_on == LoopAction::kMeasurement && d.ki == 0)
    throw InputError(
        "LoopDesign::proportional_on: the measurement needs ki != 0 (with kp on the measurement "
        "the reference enters only through the integral)");
  if (d.sign != -1 && d.sign != 1)
    throw InputError("LoopDesign::sign: must be -1 (negative feedback) or +1, got " +
                     std::to_string(d.sign));

  Compensator k;
  int n = 0;
  auto add = [&](bool present, const char* name) {
    if (!present) return -1;
    k.states.push_back(name);
    return n++;
  };
  const int ia = add(d.actuator_lag > 0, "actuator");
  const int is = add(d.sensor_lag > 0, "sensor");
  const int iw = add(d.washout > 0, "washout");
  const int ii = add(d.ki != 0, "integral");
  const int id = add(d.kd != 0, "derivative_filter");
  k.actuator_state = ia;
  k.integral_state = ii;
  k.actuator_lag = d.actuator_lag;

  // Each signal as a row over [x_k, y, r]: the block diagram of the header, in order.
  using Row = Eigen::RowVectorXd;
  auto state = [&](int i) {
    Row v = Row::Zero(n + 2);
    v(i) = 1.0;
    return v;
  };
  const Row y = state(n), r = state(n + 1);
  const Row m = y;  // the closed loop adds the noise n to y where it feeds the compensator
  const Row z_s = d.sensor_gain * (is >= 0 ? state(is) : m);
  const Row z = iw >= 0 ? Row(z_s - state(iw)) : z_s;
  const Row e = r + static_cast<double>(d.sign) * z;           // eq. 7.4
  const Row on_measurement = static_cast<double>(d.sign) * z;  // e with r = 0
  const Row e_p = d.proportional_on == LoopAction::kMeasurement ? on_measurement : e;
  const Row e_d = d.derivative_on == LoopAction::kMeasurement ? on_measurement : e;
  Row command = d.kp * e_p;  // eq. 7.8, derivative filtered
  if (ii >= 0) command += d.ki * state(ii);
  if (id >= 0) command += d.kd / d.derivative_filter * (e_d - state(id));
  const Row c = ia >= 0 ? state(ia) : command;

  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n, n + 2);  // [A, B] of the compensator
  if (ia >= 0) M.row(ia) = (command - state(ia)) / d.actuator_lag;
  if (is >= 0) M.row(is) = (m - state(is)) / d.sensor_lag;
  if (iw >= 0) M.row(iw) = (z_s - state(iw)) / d.washout;
  if (ii >= 0) M.row(ii) = e;
  if (id >= 0) M.row(id) = (e_d - state(id)) / d.derivative_filter;
  k.A = M.leftCols(n);
  k.B = M.rightCols(2);
  k.C = c.head(n);
  k.D = c.tail(2);
  k.command_C = command.head(n);
  k.command_D = command.tail(2);
  return k;
}

LoopPlant LoopPlantOf(const StateSpace& block) {
  LoopPlant p;
  p.block = block;
  p.gust_B = Eigen::VectorXd::Zero(block.A.rows());
  return p;
}

LoopPlant MakeLoopPlant(const LinearizedAircraft& model, const std::string& input,
                        const std::vector<std::pair<std::string, double>>& measure) {
  if (measure.empty()) throw InputError("MakeLoopPlant(measure): needs at least one signal");
  const bool longitudinal = input == "elevator" || input == "throttle";
  StateSpace full;
  if (longitudinal) {
    full.A = model.longitudinal.A;
    full.B = model.longitudinal.B.col(input == "elevator" ? 0 : 1);
    full.states.assign(std::begin(kLongitudinalStates), std::end(kLongitudinalStates));
  } else {
    full.A = model.lateral.A;
    full.B = model.lateral.B.col(input == "aileron" ? 0 : 1);
    full.states.assign(std::begin(kLateralStates), std::end(kLateralStates));
  }
  full.C = Eigen::RowVectorXd::Zero(full.A.rows());
  std::string output;
  for (const auto& [signal, gain] : measure) {
    if (!std::isfinite(gain))
      throw InputError("MakeLoopPlant(measure): the gain of " + signal +
                       " must be a finite number");
    if (std::abs(gain) > kMaxLoopGain)
      throw InputError("MakeLoopPlant(measure): the gain of " + signal + " must be within +-" +
                       FormatNumber(kMaxLoopGain) + ", got " + FormatNumber(gain, kMaxLoopGain));
    if (std::count_if(measure.begin(), measure.end(),
                      [&](const auto& m) { return m.first == signal; }) > 1)
      throw InputError("MakeLoopPlant(measure): '" + signal +
                       "' is named twice (give each signal once, with the sum of its gains)");
    // The signal's output row, from the one place that defines the signals (it also checks the
    // names and that input and signal are of the same block).
    const StateSpace one = MakeStateSpace(model, input, signal);
    for (size_t j = 0; j < one.states.size(); ++j)
      full.C(IndexOf(full.states, one.states[j])) += gain * one.C(j);
    if (!output.empty()) output += "+";
    output += measure.size() == 1 && gain == 1.0 ? signal : FormatNumber(gain) + "*" + signal;
  }
  full.input = input;
  full.output = output;
  LoopPlant p;
  p.block = RemoveUnobservedStates(full);
  p.gust = longitudinal ? "w_g" : "v_g";
  p.gust_B = Eigen::VectorXd::Zero(p.block.A.rows());
  const int iv = IndexOf(p.block.states, longitudinal ? "w" : "v");
  if (iv >= 0) {
    p.gust_B = -p.block.A.col(iv);
    p.gust_D = -p.block.C(iv);
  }
  return p;
}

ClosedLoop MakeClosedLoop(const LoopPlant& plant, const Compensator& k) {
  const StateSpace& f = plant.block;
  const int np = static_cast<int>(f.A.rows()), nk = static_cast<int>(k.A.rows());
  const int n = np + nk, N = n + kLoopInputs;  // rows over [x, x_k, r, n, g, d]
  const double d_y = k.D(0), d_r = k.D(1);
  const double q = 1.0 - f.D * d_y;
  if (std::abs(q) < 1e-12)
    throw InputError(
        "loop: the direct feedthrough of plant and controller makes 1 - D_F D_J = 0 "
        "(an algebraic loop with no solution); add LoopDesign::actuator_lag");
  using Row = Eigen::RowVectorXd;
  auto unit = [&](int i) {
    Row v = Row::Zero(N);
    v(i) = 1.0;
    return v;
  };
  const Row r = unit(n + kReferenceInput), noise = unit(n + kNoiseInput);
  const Row g = unit(n + kGustInput), dist = unit(n + kInputDisturbance);
  // c = C_k x_k + d_y (y + n) + d_r r and y = C x + D (c + d) + D_g g, solved for y.
  Row c_without_y = Row::Zero(N);
  c_without_y.segment(np, nk) = k.C;
  c_without_y += d_y * noise + d_r * r;
  Row y = Row::Zero(N);
  y.head(np) = f.C;
  y += f.D * (c_without_y + dist) + plant.gust_D * g;
  y /= q;
  const Row c = c_without_y + d_y * y;
  const Row measured = y + noise;  // eq. 7.4: the sensor sees y + n

  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n, N);
  M.topLeftCorner(np, np) = f.A;
  M.topRows(np) += f.B * (c + dist) + plant.gust_B * g;  // eq. 7.1
  M.block(np, np, nk, nk) = k.A;
  M.bottomRows(nk) += k.B.col(0) * measured + k.B.col(1) * r;
  ClosedLoop loop;
  loop.A = M.leftCols(n);
  loop.B = M.rightCols(kLoopInputs);
  loop.C_y = y.head(n);
  loop.D_y = y.tail(kLoopInputs);
  loop.C_c = c.head(n);
  loop.D_c = c.tail(kLoopInputs);
  loop.plant_states = np;
  loop.states = f.states;
  if (static_cast<int>(loop.states.size()) != np) loop.states.assign(np, "plant");
  loop.states.insert(loop.states.end(), k.states.begin(), k.states.end());
  return loop;
}

StateSpace ClosedLoopBlock(const ClosedLoop& loop, LoopInput input, bool control_output) {
  static const char* kInputs[kLoopInputs] = {"r", "n", "g", "d"};
  StateSpace ss;
  ss.A = loop.A;
  ss.B = loop.B.col(input);
  ss.C = control_output ? loop.C_c : loop.C_y;
  ss.D = control_output ? loop.D_c(input) : loop.D_y(input);
  ss.states = loop.states;
  ss.input = kInputs[input];
  ss.output = control_output ? "c" : "y";
  return ss;
}

StateSpace OpenLoop(const LoopPlant& plant, const Compensator& k) {
  const StateSpace& f = plant.block;
  const int np = static_cast<int>(f.A.rows()), nk = static_cast<int>(k.A.rows());
  StateSpace L;
  L.A = Eigen::MatrixXd::Zero(np + nk, np + nk);
  L.A.topLeftCorner(np, np) = f.A;
  L.A.bottomLeftCorner(nk, np) = k.B.col(0) * f.C;
  L.A.bottomRightCorner(nk, nk) = k.A;
  L.B.resize(np + nk);
  L.B << f.B, k.B.col(0) * f.D;
  L.C.resize(np + nk);
  L.C << -k.D(0) * f.C, -k.C;
  L.D = -k.D(0) * f.D;
  L.input = "c";
  L.output = "L";
  return L;
}

// MarginGrid and ComputeMargins: src/loop_margins.cpp.

double AxisBand(const std::vector<Complex>& open_loop_poles,
                const std::vector<Complex>& closed_loop_poles) {
  double scale = 1.0;
  for (const std::vector<Complex>* poles : {&open_loop_poles, &closed_loop_poles})
    for (const Complex& p : *poles) scale = std::max(scale, std::abs(p));
  return kAxisBand * scale;
}

NyquistCount NyquistCriterion(const HessenbergRealization& h, const TransferFunction& tf,
                              double band) {
  double scale = 1.0;
  for (const Complex& p : tf.poles) scale = std::max(scale, std::abs(p));
  for (const Complex& z : tf.zeros) scale = std::max(scale, std::abs(z));
  const double sigma0 = band;
  NyquistCount count;
  for (const Complex& p : tf.poles)
    if (p.real() > sigma0) ++count.open_loop_unstable;
  // arg(1 + L) along s = sigma0 + i w, w from 0 to far above every root (where L has fallen to
  // its direct term); the lower half of the contour is the mirror image, so the whole change is
  // twice this one.
  const double total = detail::ArgumentChangeAlongContour(
      [&](Complex s) { return 1.0 + EvaluateTransferFunction(h, s); }, sigma0, 1e4 * scale);
  // Counter-clockwise change 2 total = -2 pi (Z - P) for the clockwise contour: N = Z - P.
  count.encirclements = static_cast<int>(std::lround(-2.0 * total / (2.0 * kPi)));
  count.closed_loop_unstable = count.encirclements + count.open_loop_unstable;
  return count;
}

LoopFrequencyData OpenLoopFrequencyData(const HessenbergRealization& h, const TransferFunction& tf,
                                        const std::vector<double>& frequency) {
  const BodeData bode = Bode(h, tf, frequency);
  LoopFrequencyData d;
  d.frequency = bode.frequency;
  d.magnitude_db = bode.magnitude_db;
  d.phase_deg = bode.phase_deg;
  for (size_t k = 0; k < frequency.size(); ++k) {
    const Complex l =
        std::polar(std::pow(10.0, bode.magnitude_db[k] / 20.0), bode.phase_deg[k] * kDegToRad);
    d.re.push_back(l.real());
    d.im.push_back(l.imag());
  }
  return d;
}

LoopAnalysis AnalyzeLoop(const LoopPlant& plant, const LoopDesign& design) {
  LoopAnalysis a;
  a.compensator = MakeCompensator(design);
  a.closed_loop = MakeClosedLoop(plant, a.compensator);
  a.open_loop = OpenLoop(plant, a.compensator);
  a.open_loop_tf = ComputeTransferFunction(a.open_loop);
  a.open_loop_hessenberg = MakeHessenbergRealization(a.open_loop);
  a.margins = ComputeMargins(a.open_loop_hessenberg, a.open_loop_tf);
  a.closed_loop_poles = PolesOf(a.closed_loop.A);
  a.closed_loop_modes = ClosedLoopModeNamesAt(plant, a.compensator, 1.0, a.closed_loop_poles);
  // One band for the verdict, the poles listed and the Nyquist contour (AxisBand).
  a.axis_band = AxisBand(a.open_loop_tf.poles, a.closed_loop_poles);
  for (Complex& p : a.closed_loop_poles)
    if (std::abs(p.real()) <= a.axis_band) p.real(0.0);
  a.nyquist = NyquistCriterion(a.open_loop_hessenberg, a.open_loop_tf, a.axis_band);
  a.stable = AllPolesStable(a.closed_loop_poles, a.axis_band);
  return a;
}

std::vector<Complex> PolesOf(const Eigen::MatrixXd& A) {
  StateSpace A_only;
  A_only.A = A;
  A_only.B = Eigen::VectorXd::Zero(A.rows());
  A_only.C = Eigen::RowVectorXd::Zero(A.rows());
  return ComputeTransferFunction(A_only).poles;  // eigenvalues of A, sorted
}

bool AllPolesStable(const std::vector<Complex>& poles, double band) {
  return std::all_of(poles.begin(), poles.end(), [&](Complex p) { return p.real() < -band; });
}

ClosedLoopStep ReferenceStep(const LoopAnalysis& a, double amplitude,
                             std::optional<double> duration) {
  if (!std::isfinite(amplitude))
    throw InputError("ReferenceStep(amplitude) must be finite, got " + FormatNumber(amplitude));
  const StateSpace g_yr = ClosedLoopBlock(a.closed_loop, kReferenceInput);
  const StepGrid grid = StepGridFor(a.closed_loop_poles, duration);
  ClosedLoopStep step;
  step.response = StepResponse(g_yr, grid.duration, grid.dt);
  for (double& y : step.response.y) y *= amplitude;
  if (!a.stable || amplitude == 0.0) return step;
  const std::optional<double> dc = ComputeTransferFunction(g_yr).dc_gain;
  if (!dc || std::abs(*dc) < 1e-9) return step;
  step.figures = ComputeStepFigures(step.response, amplitude * *dc);
  return step;
}

}  // namespace flightsim
