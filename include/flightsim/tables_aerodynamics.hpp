// Tabulated aerodynamics written in the aircraft file (`aerodynamics.tables`): each coefficient
// a sum of gridded tables of 1 to 4 of the aerodynamic inputs, a table optionally times a
// nondimensional rate (the damping tables CXq, Cmq, ...) or alphadot_hat. The loader
// (src/aircraft_tables.cpp) compiles the tables into the same flat daveml::Model program the
// DAVE-ML models run (daveml_program.hpp: gridded tables, breakpoints, extrapolation, the sums),
// so there is one interpolator. Evaluation is templated on the scalar and allocates nothing.
#pragma once

#include <Eigen/Core>
#include <array>
#include <memory>

#include "flightsim/aero_axes.hpp"
#include "flightsim/aerodynamics.hpp"
#include "flightsim/air_data.hpp"
#include "flightsim/aircraft.hpp"
#include "flightsim/daveml_aircraft.hpp"
#include "flightsim/daveml_program.hpp"
#include "flightsim/types.hpp"

namespace flightsim {

struct TablesAerodynamics {
  // The axes of the set: body (CX CY CZ Cl Cm Cn, body-axis rates) or the stability axes of
  // alpha (CL CD CY Cl Cm Cn, stability-axis rates, as the build-up).
  enum class Axes { kBody, kStability };
  // The model's input slots, 0 to kNumInputs - 1: angles and deflections in rad, rates
  // nondimensional (p b/2V, q c/2V, r b/2V, alphadot c/2V) in the set's axes.
  enum Input {
    kAlpha,
    kBeta,
    kMach,
    kElevator,
    kAileron,
    kRudder,
    kPHat,
    kQHat,
    kRHat,
    kAlphadotHat,
    kNumInputs
  };
  static constexpr int kNumCoefficients = 6;  // in the set's order (CX CY CZ / CL CD CY, ...)

  Axes axes = Axes::kStability;
  std::shared_ptr<const daveml::Model> model;
  // Per coefficient: the slot of the sum of its tables but the alphadot ones, and the slot of
  // the sum of its alphadot tables (the coefficient of alphadot_hat); -1 where it has none.
  std::array<int, kNumCoefficients> outputs{};
  std::array<int, kNumCoefficients> alphadot_outputs{};
  bool has_alphadot = false;
  // The centre of mass from the moment reference centre, body axes, m (the file's
  // `cg_from_mrc`).
  Eigen::Vector3d cg_from_mrc = Eigen::Vector3d::Zero();
};

// The coefficients as the dynamics take them (aerodynamics.hpp), about the centre of mass.
// `in` gives alpha, beta, Mach, the controls, the stability-axis rates and alphadot_hat; w_B
// and air.V give the body-axis rates of a body-axis set.
template <typename T>
AeroCoefficients<T> TablesAeroCoefficients(const TablesAerodynamics& t, const Geometry& geo,
                                           const AirData<T>& air, const Vector3<T>& w_B,
                                           const AeroInputs<T>& in) {
  using std::cos;
  using std::sin;
  using A = TablesAerodynamics;
  const bool body = t.axes == A::Axes::kBody;
  InlineWorkspace<T> w;
  T* s = w.slots.data();
  s[A::kAlpha] = in.alpha;
  s[A::kBeta] = in.beta;
  s[A::kMach] = in.mach;
  s[A::kElevator] = in.controls[kElevator];
  s[A::kAileron] = in.controls[kAileron];
  s[A::kRudder] = in.controls[kRudder];
  s[A::kPHat] = body ? w_B.x() * geo.b / (T(2) * air.V) : in.p_hat;
  s[A::kQHat] = in.q_hat;
  s[A::kRHat] = body ? w_B.z() * geo.b / (T(2) * air.V) : in.r_hat;
  s[A::kAlphadotHat] = in.alphadot_hat;
  daveml::EvaluateProgram(*t.model, s, w.stack.data(), w.fracs.data(), w.cells.data());
  std::array<T, A::kNumCoefficients> k, kadot;
  for (int i = 0; i < A::kNumCoefficients; ++i) {
    kadot[i] = t.alphadot_outputs[i] < 0 ? T(0.0) : s[t.alphadot_outputs[i]];
    k[i] = (t.outputs[i] < 0 ? T(0.0) : s[t.outputs[i]]) + kadot[i] * in.alphadot_hat;
  }
  const T ca = cos(in.alpha), sa = sin(in.alpha);
  if (body) {
    const std::array<T, 3> dM = MomentTransferToCg(t.cg_from_mrc, geo, k[0], k[1], k[2]);
    AeroCoefficients<T> c = StabilityFromBodyCoefficients(in.alpha, k[0], k[1], k[2], k[3] + dM[0],
                                                          k[4] + dM[1], k[5] + dM[2]);
    c.CL_alphadot_hat = kadot[0] * sa - kadot[2] * ca;
    return c;
  }
  // A stability-axis set: the transfer needs the body-axis force (AeroLoadsInBodyAxes,
  // dynamics.hpp), and its roll and yaw parts go back to the stability axes.
  AeroCoefficients<T> c;
  c.CL = k[0];
  c.CD = k[1];
  c.CY = k[2];
  const T CX = c.CL * sa - c.CD * ca, CZ = -c.CL * ca - c.CD * sa;
  const std::array<T, 3> dM = MomentTransferToCg(t.cg_from_mrc, geo, CX, c.CY, CZ);
  c.Cl = k[3] + (dM[0] * ca + dM[2] * sa);
  c.Cm = k[4] + dM[1];
  c.Cn = k[5] + (-dM[0] * sa + dM[2] * ca);
  c.CL_alphadot_hat = kadot[0];
  return c;
}

}  // namespace flightsim
