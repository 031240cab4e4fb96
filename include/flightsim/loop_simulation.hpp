// The nonlinear closed loop: the 6-DOF aircraft of ch. 2 with the loop's compensator (sensor,
// washout, PID, actuator; loop.hpp) inside one CVODE run from a trim. The compensator's states
// (the integral, the derivative filter, ...) are extra states of the ODE after the twelve of
// the aircraft.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "flightsim/aircraft.hpp"
#include "flightsim/loop.hpp"
#include "flightsim/simulation.hpp"
#include "flightsim/trim.hpp"

namespace flightsim {

// The measured signal of the nonlinear state, as a perturbation from the trim: the sum of gain
// times (signal(x) - signal(x_trim)) over the list. Signals are the body-axes ones of the
// linear model linearized with Axes::kBody (u, w, q, theta, v, p, r, phi, psi as states;
// alpha = atan2(w, u), V = |v|, beta = asin(v / V) exactly), so to first order the nonlinear y
// is the linear plant's C x. Throws InputError for an unknown signal name.
double MeasuredSignal(const StateVector<double>& x, const StateVector<double>& x_trim,
                      const std::vector<std::pair<std::string, double>>& measure);

struct ClosedLoopRun {
  SimulationResult simulation;  // the aircraft's 12 states and the applied controls
  std::vector<double> reference, measured, command;  // r, y and u_cmd (increment) per sample
  std::vector<double> integral;                      // the integral state (0 without ki)
  std::vector<bool> saturated;                       // the command was beyond a control limit
};

// The steps the nonlinear closed loop takes at t = 0 (SI; loop.hpp's LoopInput): the reference
// r; the sensor noise n, a bias added to the measured y where it feeds the compensator (the
// run's `measured` is y itself); the gust g, m/s, of LoopPlant's w_g (along z_B, an elevator or
// throttle loop) or v_g (along y_B, aileron or rudder), the constant wind whose body components
// at the trim attitude are that, so the air-relative velocity jumps by -g at t = 0 while the
// inertial one does not; the input disturbance d, added to the control after the limits and the
// actuator (rad, throttle 0..1). `sensor_x` places the nz_sensor signal (m, output_signals.hpp).
struct ClosedLoopInputs {
  double reference = 0, noise = 0, gust = 0, input_disturbance = 0;
  double sensor_x = 0;
};

// The closed loop from the trim with `inputs`. The measured signals are the states, alpha, V
// and beta of MeasuredSignal, or the output signals of output_signals.hpp (nz, nz_sensor,
// altitude, gamma, ay) of the nonlinear model at each right-hand side (nz from the specific
// force), as perturbations from the trim. The control is limited to the aircraft file's
// `controls` range; the integral has conditional-integration anti-windup (clamping): while the
// command u_cmd is beyond a limit and the error would push it further out, the integral state
// is frozen. With an actuator lag the actuator follows the limited command, so the deflection
// never leaves its range. Throws InputError (no `aerodynamics`, bad options, nz, nz_sensor or ay
// fed straight to the command without an actuator lag: an algebraic loop) or NoSolutionError
// (CVODE failure); a run that leaves the model's validity stops there with stop_reason set.
ClosedLoopRun SimulateClosedLoop(const Aircraft& aircraft, const TrimResult& trim,
                                 const std::string& input,
                                 const std::vector<std::pair<std::string, double>>& measure,
                                 const LoopDesign& design, const ClosedLoopInputs& inputs,
                                 const SimulationOptions& options);

// A step of `reference` (SI: rad for an angle) in r at t = 0, from the trim, no disturbance.
ClosedLoopRun SimulateClosedLoop(const Aircraft& aircraft, const TrimResult& trim,
                                 const std::string& input,
                                 const std::vector<std::pair<std::string, double>>& measure,
                                 const LoopDesign& design, double reference,
                                 const SimulationOptions& options);

// The regulator figures (loop.hpp) of a nonlinear run's measured y: its peak, the recovery into
// 5 % of the peak about the residual, the residual being y at the run's last sample (the
// nonlinear loop has no DC gain). Nothing for a run without samples or with a peak of 0.
std::optional<RegulatorFigures> NonlinearRegulatorFigures(const ClosedLoopRun& run);

}  // namespace flightsim
