// One feedback loop of a flight-control system (notes ch. 7, Fig. 7.2, eqs. 7.1-7.9): the plant
// F(s) from a control to a measured signal y, the sensor H(s), a washout, the controller
// J(s) = k1/s + k2 + k3 s (eq. 7.8) with a filtered derivative, an actuator lag, and the
// reference r, sensor noise n and gust g inputs. The closed loop is one state-space system; its
// poles are the eigenvalues of its A. Margins (notes §7.2) and the Nyquist criterion are on the
// open loop L(s), with the sign convention that the closed loop is always 1 + L(s) = 0.
//
// The block diagram, signal by signal (the loop's default negative feedback has sign = -1):
//   plant      x' = A x + B c + T g,   y = C x + D c + D_g g       (eqs. 7.1-7.4; T, D_g: gust)
//   sensor     m = y + n,   z_s = H(s) m,   H(s) = k_s / (tau_s s + 1)
//   washout    z = tau_w s / (tau_w s + 1) z_s                      (only where tau_w > 0)
//   error      e = r + sign z                                      (eq. 7.4: e = r - z)
//   controller u_cmd = J(s) e,  J(s) = ki / s + kp + kd s / (tau_d s + 1)   (eq. 7.8 made proper)
//              (with LoopAction::kMeasurement the kd or kp term takes sign z in place of e)
//   actuator   c = u_cmd / (tau_a s + 1)                            (only where tau_a > 0)
// and the control applied is c_trim + c. The open loop is L(s) = -sign J(s) A(s) F(s) H(s) W(s):
// 1 + L = 0 is the closed loop's characteristic equation for either sign (eq. 7.9).
#pragma once

#include <Eigen/Core>
#include <complex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "flightsim/linear_model.hpp"
#include "flightsim/linear_response.hpp"
#include "flightsim/state_space.hpp"
#include "flightsim/transfer.hpp"

namespace flightsim {

// The derivative filter's default time constant, s: fast against every rigid-body mode of an
// aircraft (a short period or roll subsidence of a few rad/s) and slow enough to keep the
// high-frequency gain of the derivative term at kd / tau_d = 100 kd.
inline constexpr double kDefaultDerivativeFilter = 0.01;

// The range of a loop's time constants (a sensor or actuator lag, a washout, a derivative
// filter), s: 0 (none; the derivative filter has no "none") or within [kMinTimeConstant,
// kMaxTimeConstant]. The floor: the fastest flight-control hardware lags by about 1 ms (rate
// gyros, electric actuators, a 1 kHz digital filter), so 1 us is 1000 times faster, its effect
// on the aircraft's poles (of order tau lambda) below 1e-5 of them; and below it the pole at
// -1/tau is beyond what the analysis resolves: the eigenvalue problem's rounding grows as
// eps / tau, and the transfer function takes any root within 1e-10 of the spectral scale of 0
// for an integrator (transfer.hpp), which at tau = 1e-6 s is 1e-4 rad/s, slower than any mode
// of an aircraft (a near-neutral spiral: the 747's is 4.3e-3 rad/s) but at 1e-9 s the phugoid.
// (Past it: at 1e-9 s the margins lose their crossovers, at 1e-30 s rounding of 1e14 makes
// spurious unstable poles, at 1e-300 s the QR iteration does not converge.) The ceiling, 1e4 s
// (2.8 h), is slower than any mode of an aircraft, as the loop spec file's range.
inline constexpr double kMinTimeConstant = 1e-6;
inline constexpr double kMaxTimeConstant = 1e4;

// Throws InputError naming `field` unless tau is 0 (where zero_is_none) or within
// [kMinTimeConstant, kMaxTimeConstant] s.
void CheckTimeConstant(double tau, const std::string& field, bool zero_is_none = true);

// The largest |gain| of a loop (kp, ki, kd, the sensor gain, a measured signal's gain): 1e6 rad
// of control per rad of error is far past any control's range already; near 1e308 the closed
// loop's matrix overflows and its eigenvalues are not computed (QR does not converge).
inline constexpr double kMaxLoopGain = 1e6;

// The signal a term of the controller acts on: the error e = r + sign z of eq. 7.4 (the
// notes' J(s) e, the default), or the measurement alone, sign z (the error with r = 0), so that a
// reference step does not kick the actuator through that term. Only the path from r changes
// (G_yr); the loop from y is the same, so the poles, margins, G_yn and G_yg are too.
enum class LoopAction { kError, kMeasurement };

struct LoopDesign {
  double kp = 0, ki = 0, kd = 0;  // k2, k1, k3 of eq. 7.8: per rad of error (SI)
  double derivative_filter = kDefaultDerivativeFilter;  // tau_d, s (> 0; used where kd != 0)
  double sensor_gain = 1.0;                             // k_s
  double sensor_lag = 0;                                // tau_s, s; 0: none
  double washout = 0;                                   // tau_w, s; 0: none
  double actuator_lag = 0;                              // tau_a, s; 0: none
  int sign = -1;  // e = r + sign z: -1 negative feedback (the default), +1 positive
  LoopAction derivative_on = LoopAction::kError;    // the kd term's signal
  LoopAction proportional_on = LoopAction::kError;  // the kp term's signal (ki: always e)
};

// Everything of the loop but the plant, as a linear system from [y, r] to the control c:
// x_k' = A x_k + B [y; r], c = C x_k + D [y; r]. Its states, in this order where present:
// actuator, sensor, washout, integral, derivative filter. `command` is u_cmd (before the
// actuator), the signal the control limits clamp in a nonlinear run.
struct Compensator {
  Eigen::MatrixXd A;
  Eigen::Matrix<double, Eigen::Dynamic, 2> B;
  Eigen::RowVectorXd C, command_C;
  Eigen::RowVector2d D, command_D;
  std::vector<std::string> states;
  int actuator_state = -1, integral_state = -1;  // indices into the states, -1 if absent
  double actuator_lag = 0;
};

// Throws InputError (naming the LoopDesign field) for a gain not finite or beyond kMaxLoopGain, a
// time constant outside CheckTimeConstant's range (the derivative filter where kd != 0, and never
// 0), or a sign other than -1 and +1.
Compensator MakeCompensator(const LoopDesign& design);

// The plant of the loop: the block from the control to the measured signal, and the gust
// input of eqs. 7.1-7.3. The gust g is the wind velocity along z_B (w_g, m/s, positive down;
// longitudinal) or y_B (v_g, positive right; lateral), uniform and frozen: the aircraft's
// perturbation states are its air-relative velocities, so a gust acts through the aerodynamics
// as a change -g of the aircraft's own w or v: T = -A e_w (the aerodynamic column of A) for the
// inertial motion, and an air-relative output (w, alpha, V, v, beta) reads D_g = -C e_w.
struct LoopPlant {
  StateSpace block;
  Eigen::VectorXd gust_B;  // T of eq. 7.1 (zero where the block has no w or v state)
  double gust_D = 0;       // D_g
  std::string gust;        // "w_g" or "v_g" (empty for a plant given directly)
};

// A plant given as a state space, with no gust input (textbook plants in tests).
LoopPlant LoopPlantOf(const StateSpace& block);

// The plant from `input` to y = sum of gain * signal over `measure` (signals of one block, as
// MakeStateSpace names them; e.g. {{"theta", 1}} or {{"q", 1}, {"theta", 0.5}}). Throws
// InputError for an empty list, an unknown name or signals of the other block.
LoopPlant MakeLoopPlant(const LinearizedAircraft& model, const std::string& input,
                        const std::vector<std::pair<std::string, double>>& measure);

// The closed loop as one state space (plant states, then the compensator's), inputs
// [r, n, g, d], outputs y (the plant output) and c (the control increment the compensator
// commands). d is a disturbance at the plant's input: the control applied is c_trim + c + d (a
// trim change, a control offset), in the control's own unit (rad; throttle 0..1).
enum LoopInput : int {
  kReferenceInput = 0,
  kNoiseInput = 1,
  kGustInput = 2,
  kInputDisturbance = 3
};
inline constexpr int kLoopInputs = 4;
struct ClosedLoop {
  Eigen::MatrixXd A;
  Eigen::Matrix<double, Eigen::Dynamic, kLoopInputs> B;
  Eigen::RowVectorXd C_y, C_c;
  Eigen::Matrix<double, 1, kLoopInputs> D_y, D_c;
  std::vector<std::string> states;
  int plant_states = 0;  // the first plant_states of `states` are the plant's
};
// Throws InputError where the loop has an algebraic loop with no solution (1 - D_plant D_comp = 0).
ClosedLoop MakeClosedLoop(const LoopPlant& plant, const Compensator& compensator);

// G_yr, G_yn, G_yg of eqs. 7.6, 7.9 (and G_yd) as SISO blocks (or, with control_output, the same
// inputs to the control c), ready for ComputeTransferFunction, StepResponse, Bode.
StateSpace ClosedLoopBlock(const ClosedLoop& loop, LoopInput input, bool control_output = false);

// L(s) = -(compensator from y to c) F(s): the loop broken at the plant's control input.
StateSpace OpenLoop(const LoopPlant& plant, const Compensator& compensator);

// Margins of notes §7.2 on L(i w). A phase crossover is where arg L = -180 deg (mod 360), with
// the gain margin -20 log10 |L| there; a gain crossover is where |L| = 1, with the phase margin
// 180 deg + arg L there (wrapped into (-180, 180]). Every crossover strictly inside the search
// grid is found, and one at w = 0 where L(0) is finite and negative (unless 200 dB below the
// peak of |L|: a zero at the origin to rounding). Its gain margin is negative for an
// open-loop-unstable plant the loop stabilises (the gain may be reduced by that much). The
// headline margins are the ones nearest to instability (smallest |GM dB|, smallest |PM|), empty
// where there is no crossover.
struct PhaseCrossover {
  double frequency = 0;       // rad/s
  double gain_margin_db = 0;  // dB
};
struct GainCrossover {
  double frequency = 0;         // rad/s
  double phase_margin_deg = 0;  // deg
};
struct StabilityMargins {
  std::vector<PhaseCrossover> phase_crossovers;  // increasing frequency
  std::vector<GainCrossover> gain_crossovers;
  std::optional<PhaseCrossover> gain_margin;
  std::optional<GainCrossover> phase_margin;
};
// The search grid: 40 points per decade from 1/100 of the smallest nonzero (beyond 1e-10 of the
// spectral scale) |pole| or |zero| of
// L to 100 times the largest (at least 1e-4 to 1e3 rad/s); crossings refined to 1e-10 relative.
StabilityMargins ComputeMargins(const HessenbergRealization& open_loop,
                                const TransferFunction& open_loop_tf);
std::vector<double> MarginGrid(const TransferFunction& open_loop_tf);

// The band about the imaginary axis in which a computed pole is on the axis to rounding, as a
// fraction of the spectral scale max(1, |pole|) over the open and the closed loop's poles: twice
// the transfer function's 1e-10 that sets a root to 0 (transfer.hpp), so a root set to 0 is
// always inside it. The verdict and the Nyquist count share it: a loop is stable where every
// closed-loop pole is left of -band, the Nyquist contour is Re s = +band, and a closed-loop pole
// inside the band is listed with real part 0 (neither stable nor counted in Z). With every time
// constant at least kMinTimeConstant, the band stays below 2e-4 rad/s unless the gains move a
// pole past 1e6 rad/s.
inline constexpr double kAxisBand = 2e-10;
double AxisBand(const std::vector<std::complex<double>>& open_loop_poles,
                const std::vector<std::complex<double>>& closed_loop_poles);

// Nyquist criterion: Z = N + P, with P the open-loop poles in the right half-plane, N the
// clockwise encirclements of -1 by L(s) as s runs up the imaginary axis (indented to the right
// of poles on it: the contour is Re s = band, AxisBand), counted by the unwrapped argument of
// 1 + L, and Z the closed-loop poles it predicts right of the band.
struct NyquistCount {
  int open_loop_unstable = 0;    // P
  int encirclements = 0;         // N, clockwise positive
  int closed_loop_unstable = 0;  // Z = N + P
};
NyquistCount NyquistCriterion(const HessenbergRealization& open_loop,
                              const TransferFunction& open_loop_tf, double band);

// Nyquist and Nichols data of L(i w) over a frequency grid (phase unwrapped as Bode() does).
struct LoopFrequencyData {
  std::vector<double> frequency, re, im, magnitude_db, phase_deg;
};
LoopFrequencyData OpenLoopFrequencyData(const HessenbergRealization& open_loop,
                                        const TransferFunction& open_loop_tf,
                                        const std::vector<double>& frequency);

// The closed-loop poles named as modes, one name per pole of `poles` (the eigenvalues of
// loop.A; a conjugate pair alike). Each pole is split between the plant's states and the
// compensator's by its participation factors |w_k v_k| / sum |w_j v_j| (w, v the left and right
// eigenvectors: invariant under a scaling of the states, so m/s and rad compare). A pole mostly
// (> 1/2) of the plant is named as modes.hpp names the block's modes (NameModes), on the plant
// part of its eigenvector (psi, where the plant leaves it out, from psi' = r: psi = r / lambda,
// the wings-level kinematics); one the rules leave unnamed is `longitudinal_oscillation`,
// `lateral_real`, ..., and a plant whose states are not an aircraft block's is `plant`. Other
// poles take the name of the compensator state with the largest participation: `actuator`,
// `sensor`, `washout`, `integral`, `derivative_filter`.
std::vector<std::string> ClosedLoopModeNames(const ClosedLoop& loop,
                                             const std::vector<std::complex<double>>& poles);
// The names a designer gives the poles `poles` of the loop with the gain `gain` in series with
// the controller (1: the design; root_locus.hpp): the mode each comes from, followed along the
// root locus from gain 0, where plant and compensator are apart and ClosedLoopModeNames names
// the plant's poles as the aircraft's modes and the compensator's after its states. (Named
// directly at the design gain by content, a pole the loop merges with a compensator state can
// take another mode's name: the 747 yaw damper's roll-washout pair reads as the Dutch roll.)
// A conjugate pair takes its upper root's name.
std::vector<std::string> ClosedLoopModeNamesAt(const LoopPlant& plant,
                                               const Compensator& compensator, double gain,
                                               const std::vector<std::complex<double>>& poles);

// The eigenvalues of a closed loop's A, sorted by real part then imaginary part (conjugates
// adjacent, upper first); and asymptotic stability: every pole left of the imaginary axis by
// more than `band` (AxisBand; an uncontrolled integrator at 0 computes as +-1e-14 and is not
// stable).
std::vector<std::complex<double>> PolesOf(const Eigen::MatrixXd& A);
bool AllPolesStable(const std::vector<std::complex<double>>& poles, double band);

// The whole analysis of one loop.
struct LoopAnalysis {
  Compensator compensator;
  ClosedLoop closed_loop;
  StateSpace open_loop;
  TransferFunction open_loop_tf;
  HessenbergRealization open_loop_hessenberg;
  StabilityMargins margins;
  NyquistCount nyquist;
  std::vector<std::complex<double>> closed_loop_poles;  // eigenvalues of closed_loop.A
  std::vector<std::string> closed_loop_modes;           // ClosedLoopModeNames, per pole
  double axis_band = 0;  // AxisBand of the open and closed loop's poles, 1/s
  bool stable = false;   // every pole with Re < -axis_band
};
LoopAnalysis AnalyzeLoop(const LoopPlant& plant, const LoopDesign& design);

// Step of `amplitude` in r on the linear closed loop from rest, over the step grid of its
// poles: y(t) and the figures (rise, overshoot, settling, relative to amplitude * G_yr(0)).
// The figures are empty where the loop is unstable or G_yr(0) is 0 or infinite.
struct ClosedLoopStep {
  TimeResponse response;
  std::optional<StepFigures> figures;
};
ClosedLoopStep ReferenceStep(const LoopAnalysis& analysis, double amplitude,
                             std::optional<double> duration = std::nullopt);

// The regulator's view (no reference): the linear closed loop's response y(t) from rest to a
// step of `amplitude` in the gust g (m/s), the sensor noise n (a sensor bias, in y's unit) or
// the input disturbance d (the control's unit), over the step grid of its poles, and figures
// that mean something for a regulator. The figures are empty where the loop is unstable or the
// response is zero throughout.
struct RegulatorFigures {
  double peak = 0;       // the deviation of largest |y| (signed), on the sampled grid
  double peak_time = 0;  // s
  double residual = 0;   // y(inf) = amplitude G(0): the deviation the loop leaves
  // s: from then on |y - residual| <= 5 % of |peak|; empty if still outside at the end.
  std::optional<double> recovery_time;
};
RegulatorFigures ComputeRegulatorFigures(const TimeResponse& response, double residual);
struct DisturbanceResponse {
  TimeResponse response;
  std::optional<RegulatorFigures> figures;
};
DisturbanceResponse DisturbanceStep(const LoopAnalysis& analysis, LoopInput input, double amplitude,
                                    std::optional<double> duration = std::nullopt);
// The same step on the plant alone (the loop open: the unaugmented aircraft), for comparison:
// gust or input disturbance only (the noise does not reach an open loop's y). Throws
// InputError for the noise or the reference.
DisturbanceResponse OpenLoopDisturbanceStep(const LoopPlant& plant, LoopInput input,
                                            double amplitude,
                                            std::optional<double> duration = std::nullopt);

}  // namespace flightsim
