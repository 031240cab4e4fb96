// The one nonlinear closed loop both loop simulations run (private to src/loop_simulation.cpp
// and src/loop_spec_simulation.cpp): the 6-DOF aircraft of ch. 2, a linear controller whose
// states follow the aircraft's twelve, the control limits, the integrals' clamping anti-windup,
// actuator lags that follow the limited command, the validity events and the CVODE call. The
// SISO loop is a 1 x 1 case of the loop spec's controller.
#pragma once

#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

#include "flightsim/aircraft.hpp"
#include "flightsim/simulation.hpp"
#include "flightsim/trim.hpp"

namespace flightsim::detail {

// The controller as the core sees it: states xk, the measured signals m (y plus the sensor
// noise) in, one command (an increment from the trim) per driven control out.
class LoopController {
 public:
  virtual ~LoopController() = default;
  virtual int NumStates() const = 0;
  // u_cmd(xk, m), before the control limits.
  virtual Eigen::VectorXd Commands(const double* xk, const Eigen::VectorXd& m) const = 0;
  // xk' = f(xk, m) without anti-windup or actuator (the core overrides those rows).
  virtual void Derivative(const double* xk, const Eigen::VectorXd& m, double* xk_dot) const = 0;
  // Whether command `control` depends on m(measured) directly (a feedthrough term).
  virtual bool FeedsThrough(int control, int measured) const = 0;
};

// An integral state of the controller and the command it feeds: its coefficient `gain` in that
// command gives the anti-windup its direction.
struct LoopIntegral {
  int state, control;
  double gain;
};

// An actuator lag 1/(lag s + 1) between the limited command of `control` and the deflection:
// its state among the controller's.
struct LoopActuator {
  int state, control;
  double lag;
};

struct ClosedLoopSetup {
  // Each measured signal y_i = sum of gain * (signal(x) - signal(x_trim)): a state, alpha, V,
  // beta (MeasuredSignal) or an output signal (output_signals.hpp: nz, nz_sensor, altitude,
  // gamma, ay) of the nonlinear model.
  std::vector<std::vector<std::pair<std::string, double>>> measured;
  double sensor_x = 0;        // m, nz_sensor's position
  std::vector<int> controls;  // the control vector's index of each command
  std::vector<LoopIntegral> integrals;
  std::vector<LoopActuator> actuators;
  // Disturbance steps at t = 0: a sensor bias per measured signal (m = y + noise), a
  // deflection per control added after the limits and the actuator, a gust (body axes of the
  // trim: the wind whose body components at the trim attitude are `gust`, constant from t = 0;
  // the air-relative velocity jumps by -gust while the inertial one does not).
  Eigen::VectorXd noise, input_disturbance;
  Eigen::Vector3d gust = Eigen::Vector3d::Zero();
};

// One sample of the run: the measured y (without the noise), the commands and the commands
// within the limits, the applied controls (absolute) and the controller's states.
struct ClosedLoopSamples {
  SimulationResult simulation;  // the aircraft's 12 states and the applied controls
  std::vector<Eigen::VectorXd> measured, command, applied, controller;
};

// Throws InputError (no `aerodynamics`, bad duration, an unknown signal or control, a signal
// that depends on the controls (nz, nz_sensor, ay) fed straight through to a command without an
// actuator: an algebraic loop) or NoSolutionError (CVODE).
ClosedLoopSamples RunClosedLoop(const Aircraft& aircraft, const TrimResult& trim,
                                const LoopController& controller, const ClosedLoopSetup& setup,
                                const SimulationOptions& options);

// Throws InputError without `aerodynamics` or for a duration not > 0 (RunClosedLoop checks
// them first; a caller checks them before its own fields).
void CheckClosedLoopRun(const Aircraft& aircraft, const SimulationOptions& options);

// Throws InputError for a measured-signal name the nonlinear loop cannot measure, naming
// `field` and the legal names.
void CheckMeasuredSignal(const std::string& name, const std::string& field);

}  // namespace flightsim::detail
