// Output signals: C and D rows from the body-axes Jacobian and the trim (output_signals.hpp).
#include "flightsim/output_signals.hpp"

#include <algorithm>
#include <cmath>

#include "flightsim/dynamics.hpp"
#include "flightsim/errors.hpp"
#include "flightsim/format.hpp"
#include "flightsim/inputs.hpp"
#include "flightsim/linearize.hpp"

namespace flightsim {
namespace {

void CheckSensorX(double sensor_x) {
  if (!std::isfinite(sensor_x) || std::abs(sensor_x) > 1000)
    throw InputError("OutputSignalsAt: sensor_x must be within [-1000, 1000] m");
}

}  // namespace

OutputSignals OutputSignalsAt(const LinearizedAircraft& body, const TrimResult& trim,
                              double sensor_x) {
  if (!body.A_full || !body.B_full)
    throw InputError(
        "OutputSignalsAt: LinearizedAircraft::A_full is empty (an analytic stability-derivative "
        "model); output signals need the numeric linearization");
  if (body.axes != Axes::kBody)
    throw InputError("OutputSignalsAt: LinearizedAircraft::axes must be body axes");
  CheckSensorX(sensor_x);
  using Row = Eigen::Matrix<double, 1, kNumStates>;
  using ControlRow = Eigen::Matrix<double, 1, kNumControls>;
  const auto& A = *body.A_full;
  const auto& B = *body.B_full;
  const StateVector<double>& x = trim.x;
  const double u = x[kU], v = x[kV], w = x[kW], p = x[kP], q = x[kQ], r = x[kR];
  const double phi = x[kPhi], theta = x[kTheta];
  const double V = std::sqrt(u * u + v * v + w * w);
  OutputSignals out;
  out.sensor_x = sensor_x;
  out.C.setZero();
  out.D.setZero();

  // Specific force (no weight) at the centre of mass, from notes eq. 2.21:
  //   f_y = v_dot - (p w - r u) - g cos(theta) sin(phi)
  //   f_z = w_dot - (q u - p v) - g cos(theta) cos(phi)
  Row fy = A.row(kV), fz = A.row(kW);
  fy[kP] -= w, fy[kW] -= p, fy[kR] += u, fy[kU] += r;
  fz[kQ] -= u, fz[kU] -= q, fz[kP] += v, fz[kV] += p;
  fy[kTheta] += kGravity * std::sin(theta) * std::sin(phi);
  fy[kPhi] -= kGravity * std::cos(theta) * std::cos(phi);
  fz[kTheta] += kGravity * std::sin(theta) * std::cos(phi);
  fz[kPhi] += kGravity * std::cos(theta) * std::sin(phi);
  const ControlRow fy_u = B.row(kV), fz_u = B.row(kW);
  out.C.row(0) = -fz / kGravity;
  out.D.row(0) = -fz_u / kGravity;

  // At r = (sensor_x, 0, 0): (w_dot x r)_z = -q_dot x, (w x (w x r))_z = p r x.
  Row fz_s = fz - sensor_x * Row(A.row(kQ));
  fz_s[kP] += sensor_x * r, fz_s[kR] += sensor_x * p;
  out.C.row(1) = -fz_s / kGravity;
  out.D.row(1) = -(fz_u - sensor_x * ControlRow(B.row(kQ))) / kGravity;

  out.C(2, kZ) = -1;  // altitude

  // V, then gamma = asin(-z_dot / V): d gamma = -(d z_dot - (z_dot / V) dV) / (V cos gamma).
  Row dV = Row::Zero();
  dV[kU] = u / V, dV[kV] = v / V, dV[kW] = w / V;
  const double z_dot = -V * std::sin(trim.condition.gamma);
  const double cos_gamma = std::cos(trim.condition.gamma);
  out.C.row(3) = -(Row(A.row(kZ)) - (z_dot / V) * dV) / (V * cos_gamma);
  out.D.row(3) = -ControlRow(B.row(kZ)) / (V * cos_gamma);

  out.C.row(4) = fy;
  out.D.row(4) = fy_u;
  out.C.row(5) = dV;
  // alpha = atan(w / u): d alpha = (u dw - w du) / (u^2 + w^2).
  out.C(6, kU) = -w / (u * u + w * w);
  out.C(6, kW) = u / (u * u + w * w);
  // beta = asin(v / V): d beta = (dv - (v / V) dV) / (V cos beta).
  const double cos_beta = std::sqrt(u * u + w * w) / V;
  Row dbeta = -(v / V) * dV;
  dbeta[kV] += 1;
  out.C.row(7) = dbeta / (V * cos_beta);
  return out;
}

OutputSignalVector NonlinearOutputSignals(const Aircraft& aircraft, const StateVector<double>& x,
                                          const ControlVector<double>& u, const Environment& env,
                                          double sensor_x) {
  CheckSensorX(sensor_x);
  const ModelEvaluation<double> ev = EvaluateModel(aircraft, x, u, env);
  const Eigen::Vector3d f = ev.force_B / aircraft.mass;
  const double V = ev.air.V;
  const double fz_sensor = f.z() - ev.x_dot[kQ] * sensor_x + x[kP] * x[kR] * sensor_x;
  const double climb = -(ev.x_dot[kZ] - env.wind_E.z());
  OutputSignalVector y;
  y << -f.z() / kGravity, -fz_sensor / kGravity, env.reference_altitude - x[kZ],
      std::asin(std::clamp(climb / V, -1.0, 1.0)), f.y(), V, ev.air.alpha, ev.air.beta;
  return y;
}

std::optional<int> OutputSignalIndexOf(const std::string& name) {
  for (int i = 0; i < kNumOutputSignals; ++i)
    if (name == kOutputSignalNames[i]) return i;
  return std::nullopt;
}

bool IsLateralOutputSignal(int index) {
  return std::string(kOutputSignalNames[index]) == "ay" ||
         std::string(kOutputSignalNames[index]) == "beta";
}

StateSpace OutputSignalBlock(const LinearizedAircraft& body, const TrimResult& trim,
                             const std::string& input, const std::string& output, double sensor_x) {
  return OutputSignalBlock(body, trim, input, {{output, 1.0}}, sensor_x);
}

StateSpace OutputSignalBlock(const LinearizedAircraft& body, const TrimResult& trim,
                             const std::string& input,
                             const std::vector<std::pair<std::string, double>>& measure,
                             double sensor_x) {
  if (measure.empty()) throw InputError("OutputSignalBlock(output): needs at least one signal");
  const std::optional<int> control = ControlIndexOf(input);
  if (!control)
    throw InputError("OutputSignalBlock(input): unknown control '" + input +
                     "'; legal: elevator, throttle, aileron, rudder");
  const bool lateral = *control == kAileron || *control == kRudder;
  static constexpr int kLon[5] = {kU, kW, kQ, kTheta, kZ};
  static constexpr int kLat[5] = {kV, kP, kR, kPhi, kPsi};
  const int* states = lateral ? kLat : kLon;
  const OutputSignals signals = OutputSignalsAt(body, trim, sensor_x);
  // The row of one signal over the 12 states and its feedthrough; nothing for a wrong name.
  auto row_of = [&](const std::string& name, Eigen::Matrix<double, 1, kNumStates>& c, double& d,
                    bool& signal_lateral) {
    if (const std::optional<int> i = OutputSignalIndexOf(name)) {
      c = signals.C.row(*i);
      if (name != "altitude") c[kZ] = 0;  // the density's change with height: left out
      d = signals.D(*i, *control);
      signal_lateral = IsLateralOutputSignal(*i);
      return true;
    }
    for (int k : {kU, kW, kQ, kTheta, kV, kP, kR, kPhi, kPsi})
      if (name == kStateNames[k]) {
        c.setZero();
        c[k] = 1;
        d = 0;
        signal_lateral = k == kV || k == kP || k == kR || k == kPhi || k == kPsi;
        return true;
      }
    return false;
  };
  StateSpace ss;
  Eigen::Matrix<double, 1, kNumStates> C = Eigen::Matrix<double, 1, kNumStates>::Zero();
  double D = 0;
  std::string name;
  for (const auto& [signal, gain] : measure) {
    Eigen::Matrix<double, 1, kNumStates> c;
    double d = 0;
    bool signal_lateral = false;
    if (!row_of(signal, c, d, signal_lateral)) {
      std::string legal = "u, w, q, theta, v, p, r, phi, psi";
      for (const char* n : kOutputSignalNames) legal += ", " + std::string(n);
      throw InputError("OutputSignalBlock(output): unknown signal '" + signal +
                       "'; legal: " + legal);
    }
    if (signal_lateral != lateral)
      throw InputError(
          "OutputSignalBlock(input) " + input + " and OutputSignalBlock(output) " + signal +
          " are decoupled (one longitudinal, one lateral): the transfer function is 0; pair "
          "elevator or throttle with u, w, q, theta, nz, nz_sensor, altitude, gamma, V, alpha "
          "and aileron or rudder with v, p, r, phi, psi, ay, beta");
    if (!std::isfinite(gain))
      throw InputError("OutputSignalBlock(output): the gain of " + signal +
                       " must be a finite number");
    int times = 0;
    for (const auto& m : measure) times += m.first == signal;
    if (times > 1)
      throw InputError("OutputSignalBlock(output): '" + signal +
                       "' is named twice (give each signal once, with the sum of its gains)");
    C += gain * c;
    D += gain * d;
    if (!name.empty()) name += "+";
    name += measure.size() == 1 && gain == 1.0 ? signal : FormatNumber(gain) + "*" + signal;
  }
  RequireDecoupledBlocks(body);
  const auto& A = *body.A_full;
  const auto& B = *body.B_full;
  ss.A.resize(5, 5);
  ss.B.resize(5);
  ss.C.resize(5);
  for (int i = 0; i < 5; ++i) {
    for (int j = 0; j < 5; ++j) ss.A(i, j) = states[j] == kZ ? 0.0 : A(states[i], states[j]);
    ss.B(i) = B(states[i], *control);
    ss.C(i) = C[states[i]];
    ss.states.push_back(kStateNames[states[i]]);
  }
  ss.D = D;
  ss.input = input;
  ss.output = name;
  return RemoveUnobservedStates(ss);
}

bool NeedsOutputSignals(const std::vector<std::pair<std::string, double>>& measure) {
  for (const auto& m : measure)
    if (OutputSignalIndexOf(m.first)) {
      bool block_signal = false;
      for (const char* n : kLongitudinalOutputs) block_signal = block_signal || m.first == n;
      for (const char* n : kLateralOutputs) block_signal = block_signal || m.first == n;
      if (!block_signal) return true;
    }
  return false;
}

}  // namespace flightsim
