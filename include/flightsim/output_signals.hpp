// Output signals of the full 12-state linear model, y = C x + D u (notes eq. 7.4): measured
// quantities that are not states (normal load factor at the centre of mass and at a sensor,
// lateral acceleration, flight-path angle) and the air data, as perturbations about the trim.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "flightsim/aircraft.hpp"
#include "flightsim/environment.hpp"
#include "flightsim/linear_model.hpp"
#include "flightsim/state_space.hpp"
#include "flightsim/trim.hpp"

namespace flightsim {

// The signals, in this order, with their units (perturbations; SI and radians):
//   nz         normal load factor at the centre of mass, -f_z / g (f: specific force, body axes)
//   nz_sensor  the same at a sensor on the body x axis, x = sensor_x m ahead of the centre of mass
//   altitude   m, -z
//   gamma      rad, flight-path angle asin(-z_dot / V) of the air-relative velocity
//   ay         m/s^2, specific force along y_B at the centre of mass
//   V          m/s, airspeed
//   alpha      rad, atan(w / u)
//   beta       rad, asin(v / V)
inline constexpr int kNumOutputSignals = 8;
inline constexpr const char* kOutputSignalNames[kNumOutputSignals] = {
    "nz", "nz_sensor", "altitude", "gamma", "ay", "V", "alpha", "beta"};
inline constexpr const char* kOutputSignalUnits[kNumOutputSignals] = {"",      "",    "m",   "rad",
                                                                      "m/s^2", "m/s", "rad", "rad"};

struct OutputSignals {
  double sensor_x = 0;  // m, body x of the nz_sensor position from the centre of mass
  Eigen::Matrix<double, kNumOutputSignals, kNumStates> C;
  Eigen::Matrix<double, kNumOutputSignals, kNumControls> D;
};

// C and D about `trim` from the body-axes model `body` (Linearize(aircraft, trim, Axes::kBody):
// its A_full and B_full), exactly as the first-order forms of the definitions above: the
// specific force from the force equations, f = v_dot_B + w x v_B - g_B (notes eq. 2.21), and at
// the sensor f + w_dot x r + w x (w x r). Throws InputError without A_full/B_full (an analytic
// stability-derivative model) or in other than body axes, naming the field.
OutputSignals OutputSignalsAt(const LinearizedAircraft& body, const TrimResult& trim,
                              double sensor_x = 0);

// The signals of the nonlinear model at state `x`, controls `u` (absolute) in `env`, as the
// definitions above give them, whole values rather than perturbations: the specific force is
// f = (aerodynamic + thrust force) / m (no weight, what an accelerometer reads), at the sensor
// f_z - q_dot sensor_x + p r sensor_x; gamma is of the air-relative velocity (the earth-axes
// rate less env.wind_E); altitude = env.reference_altitude - z. Needs `aerodynamics`.
using OutputSignalVector = Eigen::Matrix<double, kNumOutputSignals, 1>;
OutputSignalVector NonlinearOutputSignals(const Aircraft& aircraft, const StateVector<double>& x,
                                          const ControlVector<double>& u, const Environment& env,
                                          double sensor_x = 0);

// Index of an output signal by its name above, or nothing.
std::optional<int> OutputSignalIndexOf(const std::string& name);

// Whether the output signal `index` belongs to the lateral motion (ay, beta) rather than the
// longitudinal one (nz, nz_sensor, altitude, gamma, V, alpha).
bool IsLateralOutputSignal(int index);

// The single-input single-output block from the control `input` (elevator, throttle, aileron,
// rudder) to the output signal `output`, y = C x + D u with the rows of OutputSignalsAt(body,
// trim, sensor_x), on the states of its motion in body axes: [u, w, q, theta, z] for the
// longitudinal signals, [v, p, r, phi, psi] for the lateral ones. As in the decoupled blocks,
// the forces' dependence on z (the density's change with height) is left out of A and C, so z
// is only the integral of its rate and is kept only by `altitude`; the unobserved states are
// removed (RemoveUnobservedStates). Throws InputError for an unknown name (listing the legal
// ones) or a longitudinal control with a lateral signal or the reverse (G(s) = 0), and
// CoupledFlightError at a coupled trim (RequireDecoupledBlocks).
StateSpace OutputSignalBlock(const LinearizedAircraft& body, const TrimResult& trim,
                             const std::string& input, const std::string& output,
                             double sensor_x = 0);

// The same block for a measured combination y = sum of gain * signal over `measure`, each
// signal an output signal above or a state of the block (u, w, q, theta; v, p, r, phi, psi),
// e.g. {{"nz", 1}, {"q", 2.5}} (a C*-like blend). The output is named as the loop names it:
// the signal alone for one term of gain 1, else "gain*signal+...". Throws InputError also for an
// empty list, a gain that is not finite or a signal named twice.
StateSpace OutputSignalBlock(const LinearizedAircraft& body, const TrimResult& trim,
                             const std::string& input,
                             const std::vector<std::pair<std::string, double>>& measure,
                             double sensor_x = 0);

// Whether `measure` names an output signal that only OutputSignalBlock gives (nz, nz_sensor,
// altitude, gamma, ay: not a state, alpha, V or beta of the decoupled blocks).
bool NeedsOutputSignals(const std::vector<std::pair<std::string, double>>& measure);

}  // namespace flightsim
