// The check of a tabulated model's exact Jacobian that tests share: the state derivative's
// ceres::Jet derivatives with respect to every state and control against central differences.
#pragma once

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "flightsim/dynamics.hpp"

namespace flightsim::testing {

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
