// DAVE-ML models flying as an aircraft's aerodynamics and propulsion: each model's inputs bound
// to flightsim's flight quantities (or to constants), its outputs to what the aircraft needs,
// with the unit and sign of each binding folded into one factor at load
// (src/aircraft_daveml.cpp). Evaluation is templated on the scalar (double for CVODE,
// ceres::Jet for trim) and allocates nothing: the slots and scratch live in a fixed-capacity
// InlineWorkspace on the caller's stack, whose capacity the loader checks once.
#pragma once

#include <array>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "flightsim/aero_axes.hpp"
#include "flightsim/aerodynamics.hpp"
#include "flightsim/air_data.hpp"
#include "flightsim/daveml_program.hpp"
#include "flightsim/propulsion.hpp"
#include "flightsim/types.hpp"

namespace flightsim {

// What a model input can be bound to: SI units, radians, body-axis rates; controls in
// flightsim's signs (docs/model.md), the throttle 0-1.
enum class FlightQuantity : int {
  kAirspeed,  // true airspeed, m/s
  kAlpha,     // rad
  kBeta,      // rad
  kMach,
  kAltitude,  // m
  kP,         // body-axis rates, rad/s
  kQ,
  kR,
  kElevator,  // rad
  kAileron,
  kRudder,
  kThrottle,  // 0-1
  kCount
};
inline constexpr int kNumFlightQuantities = static_cast<int>(FlightQuantity::kCount);

// The flight quantities at one evaluation, indexed by FlightQuantity.
template <typename T>
using FlightQuantities = std::array<T, kNumFlightQuantities>;

// The largest model an aircraft evaluates in place (InlineWorkspace); the F-16's aerodynamics
// has 50 variables, 4 look-ups and a stack depth under 10.
inline constexpr int kMaxModelSlots = 128;
inline constexpr int kMaxModelStack = 64;
inline constexpr int kMaxModelLookups = 32;

// One input of a model fed from a flight quantity: file value = scale * flightsim value.
struct InputBinding {
  int slot = 0;
  FlightQuantity quantity = FlightQuantity::kAlpha;
  double scale = 1.0;  // sign of the mapping / the variable's si_scale
};

// One output of a model read as an aircraft quantity: flightsim value = scale * file value.
struct OutputBinding {
  int slot = -1;       // -1: not given by the model (then 0)
  double scale = 1.0;  // sign * si_scale
};

// A model with its bindings. `initial` holds every slot's value before the inputs are set: the
// variables' initialValue, and the constants the aircraft file gives for some inputs.
struct BoundModel {
  std::shared_ptr<const daveml::Model> model;
  std::vector<double> initial;
  std::vector<InputBinding> inputs;
};

// The slots and scratch of one evaluation, on the caller's stack (no allocation).
template <typename T>
using InlineWorkspace = daveml::FixedWorkspace<T, kMaxModelSlots, kMaxModelStack, kMaxModelLookups>;

// Sets the slots from `initial` and the bound inputs from q, and runs the program.
template <typename T>
void RunBoundModel(const BoundModel& m, const FlightQuantities<T>& q, InlineWorkspace<T>& w) {
  const std::size_t n = m.initial.size();
  for (std::size_t i = 0; i < n; ++i) w.slots[i] = T(m.initial[i]);
  for (const InputBinding& b : m.inputs)
    w.slots[b.slot] = b.scale * q[static_cast<int>(b.quantity)];
  daveml::EvaluateProgram(*m.model, w.slots.data(), w.stack.data(), w.fracs.data(), w.cells.data());
}

template <typename T>
T BoundOutput(const InlineWorkspace<T>& w, const OutputBinding& o) {
  return o.slot < 0 ? T(0) : o.scale * w.slots[o.slot];
}

// Aerodynamics from a DAVE-ML model: body-axis coefficients CX CY CZ Cl Cm Cn about the
// moment reference centre (on flightsim's geometry S, b, c), moved to the centre of mass.
struct DavemlAerodynamics {
  enum Output { kCX, kCY, kCZ, kCl, kCm, kCn, kNumOutputs };
  BoundModel bound;
  std::array<OutputBinding, kNumOutputs> outputs;
  // The centre of mass from the moment reference centre, body axes, m (`mass_properties`'
  // outputs cg_x, cg_y, cg_z; 0 without them).
  Eigen::Vector3d cg_from_mrc = Eigen::Vector3d::Zero();
  std::string file;  // as the aircraft file names it
};

// Propulsion from a DAVE-ML model: body-axis force and moment about the centre of mass.
struct DavemlPropulsion {
  enum Output { kFx, kFy, kFz, kL, kM, kN, kNumOutputs };
  BoundModel bound;
  std::array<OutputBinding, kNumOutputs> outputs;
  std::string file;
};

template <typename T>
FlightQuantities<T> FlightQuantitiesAt(const AirData<T>& air, const T& altitude,
                                       const Vector3<T>& w_B, const ControlVector<T>& u) {
  return {air.V,   air.alpha, air.beta,     air.mach,    altitude,   w_B.x(),
          w_B.y(), w_B.z(),   u[kElevator], u[kAileron], u[kRudder], u[kThrottle]};
}

// The coefficients as the dynamics take them (aerodynamics.hpp: CL, CD, Cl, Cn in the
// stability axes of alpha, CY along y_B, all about the centre of mass). The model has no
// alphadot input, so CL_alphadot_hat is 0.
template <typename T>
AeroCoefficients<T> DavemlAeroCoefficients(const DavemlAerodynamics& a, const Geometry& geo,
                                           const FlightQuantities<T>& q) {
  InlineWorkspace<T> w;
  RunBoundModel(a.bound, q, w);
  using D = DavemlAerodynamics;
  const T CX = BoundOutput(w, a.outputs[D::kCX]), CY = BoundOutput(w, a.outputs[D::kCY]),
          CZ = BoundOutput(w, a.outputs[D::kCZ]);
  const std::array<T, 3> dM = MomentTransferToCg(a.cg_from_mrc, geo, CX, CY, CZ);
  return StabilityFromBodyCoefficients(q[static_cast<int>(FlightQuantity::kAlpha)], CX, CY, CZ,
                                       BoundOutput(w, a.outputs[D::kCl]) + dM[0],
                                       BoundOutput(w, a.outputs[D::kCm]) + dM[1],
                                       BoundOutput(w, a.outputs[D::kCn]) + dM[2]);
}

// Thrust force and moment about the CG; `thrust` is the force's x component.
template <typename T>
PropulsionLoads<T> DavemlPropulsionLoads(const DavemlPropulsion& p, const FlightQuantities<T>& q) {
  InlineWorkspace<T> w;
  RunBoundModel(p.bound, q, w);
  using D = DavemlPropulsion;
  PropulsionLoads<T> loads;
  loads.force_B = Vector3<T>(BoundOutput(w, p.outputs[D::kFx]), BoundOutput(w, p.outputs[D::kFy]),
                             BoundOutput(w, p.outputs[D::kFz]));
  loads.moment_B = Vector3<T>(BoundOutput(w, p.outputs[D::kL]), BoundOutput(w, p.outputs[D::kM]),
                              BoundOutput(w, p.outputs[D::kN]));
  loads.thrust = loads.force_B.x();
  return loads;
}

}  // namespace flightsim
