// The notes' general flight-control loop with matrices (ch. 7, Fig. 7.2, Table 7.1, eqs.
// 7.1-7.6), described by a small YAML file (docs/cli/loop-spec.md):
//   plant      x' = A x + B c + T g,   y = D x + E c + E_g g       (7.1, 7.4; E_g: gust, as
//   loop.hpp) feedback   z = H(s) (y + n),   H_ij = h_ij / (tau_i s + 1) W_i(s)   (row i: one
//   feedback
//              signal; W_i(s) = tau_w s / (tau_w s + 1) an optional washout)
//   error      e = r - z                                           (7.4)
//   controller c = J(s) e,   J_ki(s) = ki/s + kp + kd s/(tau_d s + 1)   (loop.hpp's PID element)
// with c the m controls, y the q measured outputs, z, e and r the p feedback signals, errors and
// references, g the l gusts and n the q sensor noises. F = (D G + E) J (eq. 7.6); the closed
// loop's characteristic equation is det(I + F H) = 0.
#pragma once

#include <Eigen/Core>
#include <complex>
#include <string>
#include <utility>
#include <vector>

#include "flightsim/aircraft.hpp"
#include "flightsim/linear_model.hpp"
#include "flightsim/loop.hpp"
#include "flightsim/simulation.hpp"
#include "flightsim/state_space.hpp"
#include "flightsim/trim.hpp"

namespace flightsim {

// One row of H: z_i = sum_j gain_j y_j, through an optional first-order lag.
struct SpecFeedback {
  std::string name;                                   // names z_i, e_i and r_i
  std::vector<std::pair<std::string, double>> gains;  // output name -> h_ij
  double lag = 0;                                     // tau_i, s; 0: none
  double washout = 0;  // tau_w s / (tau_w s + 1) after the lag, tau_w in s; 0: none
};

// One nonzero element of J: control `control` from error `feedback`.
struct SpecElement {
  std::string control, feedback;
  double kp = 0, ki = 0, kd = 0;
  double derivative_filter = kDefaultDerivativeFilter;
};

struct LoopSpec {
  std::vector<std::string> controls;  // c: elevator, throttle, aileron, rudder
  std::vector<std::string> outputs;   // y: states u, w, q, theta, v, p, r, phi, psi; alpha, V, beta
  std::vector<SpecFeedback> feedback;
  std::vector<SpecElement> controller;
  std::vector<std::string> gusts;  // g: w_g (along z_B, m/s) and/or v_g (along y_B)
  std::vector<double> step;        // the reference step r of each feedback signal (SI), 0 default
  // The files the spec was read from (LoadLoopSpec: its own; none from ParseLoopSpec's text):
  // the inputs an output must never replace.
  std::vector<std::string> files_read;
};

// Caps of a spec, so that its analysis ends (not yet in a second or two at the caps: see
// docs/cli/loop-spec.md for the times measured). The analysis breaks the loop at
// each feedback signal and at each control and computes each broken loop's transfer function,
// O(n^3) in the n states, which grow with the rows (a lag, a washout and the elements' states
// per row): its time grows with the fourth power of the rows (10, 20, 40 rows: 0.08, 0.5,
// 3.6 s). A flight-control loop has a handful of rows (notes Table 7.1; the example specs 1 and
// 3): 16 rows, and at most one element per control and row (4 x 16), hold every loop of the
// notes with room to spare.
inline constexpr int kMaxSpecFeedback = 16;
// The shortest lag, washout or derivative filter (s) besides 0 (none, for a lag or a washout):
// ten times faster than a 1 kHz flight-control computer's step, a thousand times faster than
// an aircraft's fastest rigid-body mode. A shorter one is no dynamics at all (gain 1 or 0 at
// every frequency of the loop) and makes the closed loop stiff beyond its eigensolver (a
// washout of 1e-300 s is a pole at -1e300 rad/s: the Nyquist contour never closed).
inline constexpr double kMinSpecTimeConstant = 1e-4;

// Reads and checks a spec file: one-line InputErrors `FILE:LINE: KEY: what, legal, got`
// (unknown keys, names not declared, gains and time constants out of range). Names are checked
// against each other here; against the model in MakeSpecPlant.
LoopSpec LoadLoopSpec(const std::string& path);
LoopSpec ParseLoopSpec(const std::string& text, const std::string& file_name);

// The plant of eqs. 7.1-7.4 from the linear model (body axes): the blocks the controls and
// outputs belong to, longitudinal [u, w, q, theta] then lateral [v, p, r, phi] (psi where an
// output reads it). Gust columns as loop.hpp's LoopPlant: T = -A e_w, E_g = -D e_w.
struct SpecPlant {
  Eigen::MatrixXd A, B, T, D, E, E_g;
  std::vector<std::string> states;
  int longitudinal = -1, lateral = -1;  // first state index of each block, -1 if absent
};
// Throws InputError (naming the LoopSpec field) for an unknown signal or a control of a block
// with no output of that block.
SpecPlant MakeSpecPlant(const LinearizedAircraft& model, const LoopSpec& spec);

// The closed loop as one state space: plant states, then the feedback lags, then the PID
// elements' states (integral, derivative filter); inputs [r (p), n (q), g (l)]; outputs
// [y (q), c (m), z (p)].
struct SpecClosedLoop {
  Eigen::MatrixXd A, B, C, D;
  std::vector<std::string> states, inputs, outputs;
  int num_plant_states = 0;
};
// Throws InputError where I - E J_0 H_0 is singular (an algebraic loop with no solution).
SpecClosedLoop MakeSpecClosedLoop(const SpecPlant& plant, const LoopSpec& spec);

// Where a loop is broken for its margins: the feedback signal z_i (the loop is L_i(s) =
// -z_i / w with z_i replaced by w in the error, every other loop closed) or the control c_k.
struct BreakPoint {
  enum Kind { kFeedback, kControl } kind = kFeedback;
  int index = 0;
};
// The SISO loop transfer at the break point, with 1 + L = 0 the closed loop's equation.
StateSpace BrokenLoop(const SpecPlant& plant, const LoopSpec& spec, BreakPoint at);

// det(I + F(s) H(s)) at s, F and H evaluated from the state-space matrices (eq. 7.6).
std::complex<double> ReturnDifference(const SpecPlant& plant, const LoopSpec& spec,
                                      std::complex<double> s);

// Generalized Nyquist criterion: P the open-loop poles (plant and compensator) right of the
// contour Re s = sigma_0, N the clockwise encirclements of the origin by det(I + F H) along it,
// Z = N + P the closed-loop poles it predicts there; checked against the closed-loop poles.
struct SpecNyquist {
  int open_loop_unstable = 0, encirclements = 0, closed_loop_unstable = 0;
  int closed_loop_unstable_poles = 0;  // counted from the eigenvalues
};

struct NamedPole {
  std::complex<double> pole;
  std::string name;  // the open-loop mode or compensator state its branch comes from
};

struct SpecLoopMargins {
  std::string name;  // "z theta" or "c elevator"
  BreakPoint at;
  StabilityMargins margins;
};

struct SpecAnalysis {
  SpecPlant plant;
  SpecClosedLoop closed_loop;
  std::vector<NamedPole> poles;  // complex pairs both listed
  bool stable = false;
  SpecNyquist nyquist;
  std::vector<SpecLoopMargins> loops;  // each feedback signal, then each control
  // DC gains of G_yr (q x p), G_yn (q x q), G_yg (q x l); NaN where a pole is at 0.
  Eigen::MatrixXd dc_yr, dc_yn, dc_yg;
};
SpecAnalysis AnalyzeLoopSpec(const LinearizedAircraft& model, const LoopSpec& spec);

// Names each closed-loop pole after the open-loop mode (modes.hpp's names) or compensator
// state it comes from: followed along the gain k that scales every controller gain, from k = 0
// (the plant and the compensator apart) to the design k = 1, as the one loop's
// ClosedLoopModeNamesAt (loop.hpp). Where a gain on the way makes an algebraic loop (I - k E J H
// singular), each pole is named after the open-loop mode or compensator state with the largest
// share of its eigenvector in the open-loop modal coordinates.
std::vector<NamedPole> NamePoles(const LinearizedAircraft& model, const SpecPlant& plant,
                                 const LoopSpec& spec, const SpecClosedLoop& loop);

// The nonlinear closed loop of the spec in one CVODE run from `trim` (the 12 aircraft states,
// then the compensator's), the reference steps of spec.step at t = 0. As SimulateClosedLoop
// (loop_simulation.hpp): each control limited to the aircraft file's range, each integral with
// clamping anti-windup (frozen while its control's command is beyond a limit and the error
// pushes it further out), the measured outputs the nonlinear signals (MeasuredSignal). Throws
// InputError (no `aerodynamics`, bad options, an output the nonlinear run cannot measure) or
// NoSolutionError (CVODE); a run that leaves the model's validity stops with stop_reason set.
struct SpecRun {
  SimulationResult simulation;                // the aircraft's 12 states, the applied controls
  std::vector<std::vector<double>> outputs;   // y_i(t) per output (perturbation, SI)
  std::vector<std::vector<double>> commands;  // u_cmd_k(t) per control (increment)
  std::vector<bool> saturated;                // some control's command beyond its limit
};
SpecRun SimulateLoopSpec(const Aircraft& aircraft, const TrimResult& trim, const LoopSpec& spec,
                         const SimulationOptions& options);

}  // namespace flightsim
