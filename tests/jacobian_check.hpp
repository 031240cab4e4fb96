// The check of a tabulated model's exact Jacobian that tests share: the state derivative's
// ceres::Jet derivatives with respect to every state and control against central differences.
#pragma once

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "flightsim/dynamics.hpp"

namespace flightsim::testing {

// The state of a Jacobian check: airspeed V (m/s), alpha and beta (rad), `height` (m) above the
// environment's reference altitude (z = -height), and every rate and attitude nonzero (p 0.11,
// q 0.07, r -0.05 rad/s, phi 0.2, theta 0.1 rad) so that no chain-rule term of the state
// derivative is multiplied by zero.
inline StateVector<double> JacobianCheckState(double V, double alpha, double beta, double height) {
  using std::cos;
  using std::sin;
  StateVector<double> x = StateVector<double>::Zero();
  x[kU] = V * cos(alpha) * cos(beta);
  x[kV] = V * sin(beta);
  x[kW] = V * sin(alpha) * cos(beta);
  x[kP] = 0.11, x[kQ] = 0.07, x[kR] = -0.05;
  x[kPhi] = 0.2, x[kTheta] = 0.1;
  x[kZ] = -height;
  return x;
}

// Step h = 1e-6 max(1, |z_j|); each derivative must agree to 1e-6 max(1, |central difference|)
// (the callers justify that tolerance at their state).
inline void ExpectJetJacobianMatchesCentralDifferences(const Aircraft& ac,
                                                       const StateVector<double>& x,
                                                       const ControlVector<double>& u,
                                                       const Environment& env) {
  constexpr int N = kNumStates + kNumControls;
  using Jet = ceres::Jet<double, N>;
  StateVector<Jet> xj;
  ControlVector<Jet> uj;
  for (int i = 0; i < kNumStates; ++i) xj[i] = Jet(x[i], i);
  for (int i = 0; i < kNumControls; ++i) uj[i] = Jet(u[i], kNumStates + i);
  const StateVector<Jet> fj = StateDerivative(ac, xj, uj, env);
  for (int j = 0; j < N; ++j) {
    StateVector<double> xp = x, xm = x;
    ControlVector<double> up = u, um = u;
    double& vp = j < kNumStates ? xp[j] : up[j - kNumStates];
    double& vm = j < kNumStates ? xm[j] : um[j - kNumStates];
    const double h = 1e-6 * std::max(1.0, std::abs(vp));
    vp += h;
    vm -= h;
    const StateVector<double> d =
        (StateDerivative(ac, xp, up, env) - StateDerivative(ac, xm, um, env)) / (2 * h);
    for (int i = 0; i < kNumStates; ++i)
      EXPECT_NEAR(fj[i].v[j], d[i], 1e-6 * std::max(1.0, std::abs(d[i])))
          << "d x_dot[" << i << "] / d z[" << j << "]";
  }
}

}  // namespace flightsim::testing
