// The general loop of notes Fig. 7.2 with matrices: the plant from the linear model, the
// compensator (feedback lags H, PID elements J), the closed loop as one state space with the
// loop broken at one point or at none, det(I + F H) and the generalized Nyquist count.
#include "flightsim/loop_spec.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <optional>
#include <string>

#include "flightsim/errors.hpp"
#include "flightsim/types.hpp"
#include "loop_contour.hpp"
#include "loop_spec_stages.hpp"

namespace flightsim {
namespace {

using Complex = std::complex<double>;
using Matrix = Eigen::MatrixXd;

int IndexOf(const std::vector<std::string>& names, const std::string& name) {
  const auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

const std::vector<std::string> kLongitudinal(std::begin(kLongitudinalStates),
                                             std::end(kLongitudinalStates));
const std::vector<std::string> kLateral(std::begin(kLateralStates), std::end(kLateralStates));

bool IsLongitudinalControl(const std::string& c) { return c == "elevator" || c == "throttle"; }
bool IsLongitudinalSignal(const std::string& y) {
  return std::find(std::begin(kLongitudinalOutputs), std::end(kLongitudinalOutputs), y) !=
         std::end(kLongitudinalOutputs);
}

}  // namespace

namespace detail {

SpecStages MakeSpecStages(const LoopSpec& spec) {
  const int q = static_cast<int>(spec.outputs.size()), p = static_cast<int>(spec.feedback.size());
  const int m = static_cast<int>(spec.controls.size());
  SpecStages s;
  // Each row: z_s = lag(h m), z = washout(z_s), as rows over [xs, m] (MakeCompensator's way).
  int ns = 0;
  for (const SpecFeedback& f : spec.feedback) ns += (f.lag > 0) + (f.washout > 0);
  using Row = Eigen::RowVectorXd;
  auto unit = [&](int i) {
    Row v = Row::Zero(ns + q);
    v(i) = 1.0;
    return v;
  };
  Matrix dot = Matrix::Zero(ns, ns + q), z = Matrix::Zero(p, ns + q);
  int k = 0;
  for (int i = 0; i < p; ++i) {
    const SpecFeedback& f = spec.feedback[i];
    const std::string field = "LoopSpec::feedback[" + std::to_string(i) + "]";
    CheckTimeConstant(f.lag, field + ".lag");
    CheckTimeConstant(f.washout, field + ".washout");
    Row h = Row::Zero(ns + q);
    for (const auto& [name, gain] : f.gains) h(ns + IndexOf(spec.outputs, name)) += gain;
    Row z_s = h;
    if (f.lag > 0) {
      dot.row(k) = (h - unit(k)) / f.lag;
      z_s = unit(k++);
      s.states.push_back("lag " + f.name);
    }
    Row zi = z_s;
    if (f.washout > 0) {
      dot.row(k) = (z_s - unit(k)) / f.washout;
      zi = z_s - unit(k++);
      s.states.push_back("washout " + f.name);
    }
    z.row(i) = zi;
  }
  s.As = dot.leftCols(ns);
  s.Bs = dot.rightCols(q);
  s.Cs = z.leftCols(ns);
  s.Ds = z.rightCols(q);
  std::vector<std::string> feedback_names;
  for (const SpecFeedback& f : spec.feedback) feedback_names.push_back(f.name);
  std::vector<Compensator> elements;
  int nj = 0;
  for (const SpecElement& e : spec.controller) {
    if (e.kd != 0)
      CheckTimeConstant(
          e.derivative_filter,
          "LoopSpec::controller[" + std::to_string(elements.size()) + "].derivative_filter", false);
    LoopDesign d;
    d.kp = e.kp, d.ki = e.ki, d.kd = e.kd, d.derivative_filter = e.derivative_filter;
    elements.push_back(MakeCompensator(d));
    nj += static_cast<int>(elements.back().A.rows());
  }
  s.Aj = Matrix::Zero(nj, nj);
  s.Bjz = s.Bjr = Matrix::Zero(nj, p);
  s.Cj = Matrix::Zero(m, nj);
  s.Djz = s.Djr = Matrix::Zero(m, p);
  int o = 0;
  for (std::size_t n = 0; n < elements.size(); ++n) {
    const Compensator& c = elements[n];
    const int row = IndexOf(spec.controls, spec.controller[n].control);
    const int col = IndexOf(feedback_names, spec.controller[n].feedback);
    const int nc = static_cast<int>(c.A.rows());
    s.Aj.block(o, o, nc, nc) = c.A;
    s.Bjz.block(o, col, nc, 1) = c.B.col(0);
    s.Bjr.block(o, col, nc, 1) = c.B.col(1);
    s.Cj.block(row, o, 1, nc) = c.C;
    s.Djz(row, col) += c.D(0);
    s.Djr(row, col) += c.D(1);
    if (c.integral_state >= 0) s.integrals.push_back({o + c.integral_state, row});
    for (const std::string& st : c.states)
      s.states.push_back(st + " " + spec.controller[n].control + "<-" +
                         spec.controller[n].feedback);
    o += nc;
  }
  return s;
}

}  // namespace detail

namespace {

using detail::SpecStages;

// The interconnection of plant and stages, optionally broken at one point (the signal there
// replaced by an extra input w, its value an extra output v). Rows over
// xi = [x, xs, xj, r, n, g, w]: A | B of the states, C | D of [y, c, z, v].
struct Connected {
  Matrix A, B, C, D;
};

Connected Connect(const SpecPlant& plant, const SpecStages& st, std::optional<BreakPoint> at) {
  const int np = static_cast<int>(plant.A.rows()), ns = static_cast<int>(st.As.rows());
  const int nj = static_cast<int>(st.Aj.rows());
  const int q = static_cast<int>(plant.D.rows()), m = static_cast<int>(plant.B.cols());
  const int l = static_cast<int>(plant.T.cols()), p = static_cast<int>(st.Ds.rows());
  const int n = np + ns + nj, N = n + p + q + l + 1;
  auto select = [&](int offset, int rows) {
    Matrix S = Matrix::Zero(rows, N);
    S.middleCols(offset, rows).setIdentity();
    return S;
  };
  const Matrix X = select(0, np), Xs = select(np, ns), Xj = select(np + ns, nj);
  const Matrix R = select(n, p), Nn = select(n + p, q), G = select(n + p + q, l);
  const Matrix W = select(N - 1, 1);
  // The break: z' = Pz z + ez w, c' = Pc c + ec w (identity and zero where not broken there).
  Matrix Pz = Matrix::Identity(p, p), Pc = Matrix::Identity(m, m);
  Matrix ez = Matrix::Zero(p, 1), ec = Matrix::Zero(m, 1);
  if (at && at->kind == BreakPoint::kFeedback) Pz(at->index, at->index) = 0, ez(at->index) = 1;
  if (at && at->kind == BreakPoint::kControl) Pc(at->index, at->index) = 0, ec(at->index) = 1;
  // y = D x + E c' + E_g g with c' = Pc (Cj xj + Djr r + Djz (Pz (Cs xs + Ds (y + n)) + ez w))
  // + ec w: solved for y.
  const Matrix loop_gain = plant.E * Pc * st.Djz * Pz * st.Ds;
  const Matrix rest =
      plant.D * X + plant.E_g * G +
      plant.E *
          (Pc * (st.Cj * Xj + st.Djr * R + st.Djz * (Pz * (st.Cs * Xs + st.Ds * Nn) + ez * W)) +
           ec * W);
  const Eigen::FullPivLU<Matrix> lu(Matrix::Identity(q, q) - loop_gain);
  if (q > 0 && std::abs(lu.determinant()) < 1e-12)
    throw InputError(
        "LoopSpec: the direct feedthrough of plant and controller makes I - E J H singular "
        "(an algebraic loop with no solution)");
  const Matrix Y = q > 0 ? Matrix(lu.solve(rest)) : Matrix(0, N);
  const Matrix M = Y + Nn;
  const Matrix Z = st.Cs * Xs + st.Ds * M;
  const Matrix Zb = Pz * Z + ez * W;
  const Matrix C = st.Cj * Xj + st.Djz * Zb + st.Djr * R;
  const Matrix Cb = Pc * C + ec * W;
  Matrix dot(n, N);
  dot << plant.A * X + plant.B * Cb + plant.T * G, st.As * Xs + st.Bs * M,
      st.Aj * Xj + st.Bjz * Zb + st.Bjr * R;
  Matrix out(q + m + p + 1, N);
  Matrix V = Matrix::Zero(1, N);
  if (at)
    V = at->kind == BreakPoint::kFeedback ? Matrix(Z.row(at->index)) : Matrix(C.row(at->index));
  out << Y, Cb, Z, V;
  Connected c;
  c.A = dot.leftCols(n);
  c.B = dot.rightCols(N - n);
  c.C = out.leftCols(n);
  c.D = out.rightCols(N - n);
  return c;
}

// M (s I - A)^-1 N + P at s.
Eigen::MatrixXcd Evaluate(const Matrix& A, const Matrix& B, const Matrix& C, const Matrix& D,
                          Complex s) {
  const int n = static_cast<int>(A.rows());
  Eigen::MatrixXcd G = D.cast<Complex>();
  if (n == 0) return G;
  const Eigen::MatrixXcd sI_A = s * Eigen::MatrixXcd::Identity(n, n) - A.cast<Complex>();
  G += C.cast<Complex>() * sI_A.partialPivLu().solve(B.cast<Complex>());
  return G;
}

std::vector<Complex> Eigenvalues(const Matrix& A) {
  StateSpace a_only;
  a_only.A = A;
  a_only.B = Eigen::VectorXd::Zero(A.rows());
  a_only.C = Eigen::RowVectorXd::Zero(A.rows());
  return A.rows() == 0 ? std::vector<Complex>{} : ComputeTransferFunction(a_only).poles;
}

// D - C A^-1 B, NaN where A is singular (a pole at the origin).
Matrix DcGain(const Matrix& A, const Matrix& B, const Matrix& C, const Matrix& D) {
  Eigen::FullPivLU<Matrix> lu(A);
  lu.setThreshold(1e-12);
  if (!lu.isInvertible())
    return Matrix::Constant(D.rows(), D.cols(), std::numeric_limits<double>::quiet_NaN());
  return D - C * lu.solve(B);
}

}  // namespace

SpecPlant MakeSpecPlant(const LinearizedAircraft& model, const LoopSpec& spec) {
  bool longitudinal = false, lateral = false, psi = false;
  for (const std::string& c : spec.controls)
    (IsLongitudinalControl(c) ? longitudinal : lateral) = true;
  for (const std::string& y : spec.outputs) {
    (IsLongitudinalSignal(y) ? longitudinal : lateral) = true;
    psi = psi || y == "psi";
  }
  for (const std::string& c : spec.controls) {
    const bool lon = IsLongitudinalControl(c);
    if (std::none_of(spec.outputs.begin(), spec.outputs.end(),
                     [&](const std::string& y) { return IsLongitudinalSignal(y) == lon; }))
      throw InputError("LoopSpec::controls: '" + c + "' moves the " +
                       (lon ? "longitudinal" : "lateral") +
                       " block, which no output of LoopSpec::outputs reads");
  }
  SpecPlant p;
  // psi is left out unless read: its column of the lateral A is zero (the heading does not
  // act on the motion), so without it the rest of the loop is exactly the same.
  const int n_lat = psi ? 5 : 4;
  if (longitudinal) {
    p.longitudinal = 0;
    p.states.insert(p.states.end(), kLongitudinal.begin(), kLongitudinal.end());
  }
  if (lateral) {
    p.lateral = static_cast<int>(p.states.size());
    p.states.insert(p.states.end(), kLateral.begin(), kLateral.begin() + n_lat);
  }
  const int n = static_cast<int>(p.states.size()), m = static_cast<int>(spec.controls.size());
  const int q = static_cast<int>(spec.outputs.size()), l = static_cast<int>(spec.gusts.size());
  p.A = Matrix::Zero(n, n);
  p.B = Matrix::Zero(n, m);
  if (longitudinal) p.A.block(p.longitudinal, p.longitudinal, 4, 4) = model.longitudinal.A;
  if (lateral) {
    p.A.block(p.lateral, p.lateral, n_lat, n_lat) = model.lateral.A.topLeftCorner(n_lat, n_lat);
  }
  for (int j = 0; j < m; ++j) {
    const std::string& c = spec.controls[j];
    if (IsLongitudinalControl(c))
      p.B.block(p.longitudinal, j, 4, 1) = model.longitudinal.B.col(c == "elevator" ? 0 : 1);
    else
      p.B.block(p.lateral, j, n_lat, 1) = model.lateral.B.col(c == "aileron" ? 0 : 1).head(n_lat);
  }
  // Output rows from the one place that defines the signals (MakeStateSpace also checks names).
  p.D = Matrix::Zero(q, n);
  p.E = Matrix::Zero(q, m);
  for (int i = 0; i < q; ++i) {
    const std::string& y = spec.outputs[i];
    const bool lon = IsLongitudinalSignal(y);
    const int offset = lon ? p.longitudinal : p.lateral;
    const StateSpace one = MakeStateSpace(model, lon ? "elevator" : "aileron", y);
    const std::vector<std::string>& block = lon ? kLongitudinal : kLateral;
    for (std::size_t s = 0; s < one.states.size(); ++s)
      p.D(i, offset + IndexOf(block, one.states[s])) = one.C(s);
    for (int j = 0; j < m; ++j)
      if (IsLongitudinalControl(spec.controls[j]) == lon)
        p.E(i, j) = MakeStateSpace(model, spec.controls[j], y).D;
  }
  // Gusts: the wind along z_B (w_g) or y_B (v_g) acts as -w or -v of the aircraft (loop.hpp).
  p.T = Matrix::Zero(n, l);
  p.E_g = Matrix::Zero(q, l);
  for (int k = 0; k < l; ++k) {
    const bool w_g = spec.gusts[k] == "w_g";
    if ((w_g && !longitudinal) || (!w_g && !lateral))
      throw InputError("LoopSpec::gusts: '" + spec.gusts[k] + "' acts on the " +
                       (w_g ? "longitudinal" : "lateral") + " block, which the loop does not hold");
    const int iv = w_g ? p.longitudinal + 1 : p.lateral;
    p.T.col(k) = -p.A.col(iv);
    p.E_g.col(k) = -p.D.col(iv);
  }
  return p;
}

SpecClosedLoop MakeSpecClosedLoop(const SpecPlant& plant, const LoopSpec& spec) {
  const SpecStages st = detail::MakeSpecStages(spec);
  const Connected c = Connect(plant, st, std::nullopt);
  SpecClosedLoop loop;
  loop.A = c.A;
  loop.B = c.B.leftCols(c.B.cols() - 1);
  loop.C = c.C.topRows(c.C.rows() - 1);
  loop.D = c.D.topLeftCorner(c.D.rows() - 1, c.D.cols() - 1);
  loop.num_plant_states = static_cast<int>(plant.A.rows());
  loop.states = plant.states;
  loop.states.insert(loop.states.end(), st.states.begin(), st.states.end());
  for (const SpecFeedback& f : spec.feedback) loop.inputs.push_back("r " + f.name);
  for (const std::string& y : spec.outputs) loop.inputs.push_back("n " + y);
  for (const std::string& g : spec.gusts) loop.inputs.push_back(g);
  for (const std::string& y : spec.outputs) loop.outputs.push_back(y);
  for (const std::string& u : spec.controls) loop.outputs.push_back(u);
  for (const SpecFeedback& f : spec.feedback) loop.outputs.push_back("z " + f.name);
  return loop;
}

StateSpace BrokenLoop(const SpecPlant& plant, const LoopSpec& spec, BreakPoint at) {
  const int count = static_cast<int>(at.kind == BreakPoint::kFeedback ? spec.feedback.size()
                                                                      : spec.controls.size());
  if (at.index < 0 || at.index >= count)
    throw InputError("BrokenLoop(at): index " + std::to_string(at.index) + " out of [0, " +
                     std::to_string(count - 1) + "]");
  const SpecStages st = detail::MakeSpecStages(spec);
  const Connected c = Connect(plant, st, at);
  StateSpace L;
  L.A = c.A;
  L.B = c.B.rightCols(1);
  L.C = -c.C.bottomRows(1);
  L.D = -c.D(c.D.rows() - 1, c.D.cols() - 1);
  L.states = plant.states;
  L.states.insert(L.states.end(), st.states.begin(), st.states.end());
  L.input = "w";
  L.output = "L";
  return L;
}

std::complex<double> ReturnDifference(const SpecPlant& plant, const LoopSpec& spec, Complex s) {
  const SpecStages st = detail::MakeSpecStages(spec);
  const Eigen::MatrixXcd P = Evaluate(plant.A, plant.B, plant.D, plant.E, s);  // D G + E
  const Eigen::MatrixXcd H = Evaluate(st.As, st.Bs, st.Cs, st.Ds, s);
  // The elements see z with the sign of e = r - z: J(s) = -(their transfer from z).
  const Eigen::MatrixXcd J = -Evaluate(st.Aj, st.Bjz, st.Cj, st.Djz, s);
  const int q = static_cast<int>(P.rows());
  return (Eigen::MatrixXcd::Identity(q, q) + P * J * H).determinant();
}

SpecAnalysis AnalyzeLoopSpec(const LinearizedAircraft& model, const LoopSpec& spec) {
  SpecAnalysis a;
  a.plant = MakeSpecPlant(model, spec);
  a.closed_loop = MakeSpecClosedLoop(a.plant, spec);
  a.poles = NamePoles(model, a.plant, spec, a.closed_loop);
  const SpecStages st = detail::MakeSpecStages(spec);
  std::vector<Complex> open = Eigenvalues(a.plant.A);
  for (const Matrix* A : {&st.As, &st.Aj})
    for (const Complex& e : Eigenvalues(*A)) open.push_back(e);
  double scale = 1.0;
  std::vector<Complex> closed;
  for (const Complex& e : open) scale = std::max(scale, std::abs(e));
  for (const NamedPole& e : a.poles) {
    scale = std::max(scale, std::abs(e.pole));
    closed.push_back(e.pole);
  }
  // One band for the verdict, the poles listed and the Nyquist contour (AxisBand, loop.hpp).
  const double band = AxisBand(open, closed);
  for (NamedPole& p : a.poles)
    if (std::abs(p.pole.real()) <= band) p.pole.real(0.0);
  a.stable = std::all_of(a.poles.begin(), a.poles.end(),
                         [&](const NamedPole& p) { return p.pole.real() < -band; });
  // Generalized Nyquist (as NyquistCriterion, on det(I + F H) instead of 1 + L).
  const double sigma0 = band;
  for (const Complex& e : open) a.nyquist.open_loop_unstable += e.real() > sigma0;
  for (const NamedPole& e : a.poles) a.nyquist.closed_loop_unstable_poles += e.pole.real() > sigma0;
  const double total = detail::ArgumentChangeAlongContour(
      [&](Complex s) { return ReturnDifference(a.plant, spec, s); }, sigma0, 1e4 * scale);
  a.nyquist.encirclements = static_cast<int>(std::lround(-2.0 * total / (2.0 * kPi)));
  a.nyquist.closed_loop_unstable = a.nyquist.encirclements + a.nyquist.open_loop_unstable;
  // Each loop broken at its own point, the others closed.
  for (int i = 0; i < static_cast<int>(spec.feedback.size()); ++i)
    a.loops.push_back({"z " + spec.feedback[i].name, {BreakPoint::kFeedback, i}, {}});
  for (int k = 0; k < static_cast<int>(spec.controls.size()); ++k)
    a.loops.push_back({"c " + spec.controls[k], {BreakPoint::kControl, k}, {}});
  for (SpecLoopMargins& loop : a.loops) {
    const StateSpace L = BrokenLoop(a.plant, spec, loop.at);
    loop.margins = ComputeMargins(MakeHessenbergRealization(L), ComputeTransferFunction(L));
  }
  // DC gains of eq. 7.6's G_yr, G_yn, G_yg (the y rows of the closed loop).
  const SpecClosedLoop& cl = a.closed_loop;
  const int q = static_cast<int>(spec.outputs.size()), p = static_cast<int>(spec.feedback.size());
  const int l = static_cast<int>(spec.gusts.size());
  const Matrix dc = DcGain(cl.A, cl.B, cl.C.topRows(q), cl.D.topRows(q));
  a.dc_yr = dc.leftCols(p);
  a.dc_yn = dc.middleCols(p, q);
  a.dc_yg = dc.rightCols(l);
  return a;
}

}  // namespace flightsim
