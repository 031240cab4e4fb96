// Linear blocks with known answers for the transfer-function and response tests, and an
// independent fixed-step RK4 integration of x' = A x + B f(t), y = C x + D f.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <complex>
#include <functional>
#include <vector>

#include "flightsim/loop.hpp"
#include "flightsim/state_space.hpp"

namespace flightsim::testing {

// G(s) = C (sI - A)^-1 B + D by a dense complex LU: independent of the Hessenberg path the
// library's transfer functions, frequency responses and margins take.
inline std::complex<double> DirectG(const StateSpace& ss, std::complex<double> s) {
  using Complex = std::complex<double>;
  const int n = static_cast<int>(ss.A.rows());
  if (n == 0) return ss.D;
  const Eigen::MatrixXcd M = s * Eigen::MatrixXcd::Identity(n, n) - ss.A.cast<Complex>();
  return (ss.C.cast<Complex>() * M.partialPivLu().solve(ss.B.cast<Complex>())).value() + ss.D;
}

// The eigenvalues of a real square matrix (Eigen's EigenSolver, without eigenvectors).
inline std::vector<std::complex<double>> Eig(const Eigen::MatrixXd& M) {
  Eigen::EigenSolver<Eigen::MatrixXd> es(M, false);
  return {es.eigenvalues().data(), es.eigenvalues().data() + es.eigenvalues().size()};
}

// Every root of `a` has one of `b` within tol * max(1, |root|), paired one to one.
inline void ExpectSameRoots(std::vector<std::complex<double>> a,
                            std::vector<std::complex<double>> b, double tol) {
  using Complex = std::complex<double>;
  ASSERT_EQ(a.size(), b.size());
  for (const Complex& x : a) {
    auto best = std::min_element(b.begin(), b.end(), [&](Complex p, Complex q) {
      return std::abs(p - x) < std::abs(q - x);
    });
    EXPECT_LT(std::abs(*best - x), tol * std::max(1.0, std::abs(x))) << x << " vs " << *best;
    b.erase(best);
  }
}

// Etkin & Reid, Dynamics of Flight, 3rd ed., §6.2 (Boeing 747, 40 000 ft, Mach 0.8), states
// [u (ft/s), w (ft/s), q (rad/s), theta (rad)], elevator column of §7 (rad).
inline StateSpace Etkin747Elevator(int output_state) {
  StateSpace ss;
  ss.A.resize(4, 4);
  ss.A << -0.006868, 0.01395, 0, -32.2,  //
      -0.09055, -0.3151, 773.98, 0,      //
      0.0001187, -0.001026, -0.4285, 0,  //
      0, 0, 1, 0;
  ss.B.resize(4);
  ss.B << -0.000187, -17.85, -1.158, 0;
  ss.C = Eigen::RowVectorXd::Zero(4);
  ss.C(output_state) = 1.0;
  ss.states = {"u", "w", "q", "theta"};
  ss.input = "elevator";
  ss.output = ss.states[output_state];
  return ss;
}

// The pitch-attitude hold of docs/cli/loop.md on Etkin747Elevator(3): PID -2, -0.5, -1 and an
// actuator lag of 0.1 s.
inline LoopDesign PitchAttitudeHold() {
  LoopDesign d;
  d.kp = -2.0, d.ki = -0.5, d.kd = -1.0;
  d.actuator_lag = 0.1;
  return d;
}

// omega_n^2 / (s^2 + 2 zeta omega_n s + omega_n^2) in companion form.
inline StateSpace SecondOrder(double omega_n, double zeta) {
  StateSpace ss;
  ss.A.resize(2, 2);
  ss.A << 0, 1, -omega_n * omega_n, -2 * zeta * omega_n;
  ss.B.resize(2);
  ss.B << 0, omega_n * omega_n;
  ss.C.resize(2);
  ss.C << 1, 0;
  return ss;
}

// Controllable companion form of num(s)/den(s), den monic of degree n, num of degree < n, both
// highest power first.
inline StateSpace Companion(const std::vector<double>& num, const std::vector<double>& den) {
  const int n = static_cast<int>(den.size()) - 1;
  StateSpace ss;
  ss.A = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i + 1 < n; ++i) ss.A(i, i + 1) = 1.0;
  for (int j = 0; j < n; ++j) ss.A(n - 1, j) = -den[n - j];
  ss.B = Eigen::VectorXd::Zero(n);
  ss.B(n - 1) = 1.0;
  ss.C = Eigen::RowVectorXd::Zero(n);
  for (size_t k = 0; k < num.size(); ++k) ss.C(num.size() - 1 - k) = num[k];
  return ss;
}

// x' = A x as a system for Integrate (integrator.hpp); without Jacobian() the integrator takes
// CVODE's difference quotients of f.
struct LinearOde {
  Eigen::MatrixXd A;
  int Size() const { return static_cast<int>(A.rows()); }
  void Rhs(double, const double* x, double* f) const {
    Eigen::Map<Eigen::VectorXd>(f, Size()) = A * Eigen::Map<const Eigen::VectorXd>(x, Size());
  }
};

// The same with its exact Jacobian.
struct LinearOdeWithJacobian : LinearOde {
  void Jacobian(double, const double*, double* J) const {
    Eigen::Map<Eigen::MatrixXd>(J, Size(), Size()) = A;
  }
};

// y at t = 0, h, 2h, ... (samples times `substeps` RK4 steps each) from x(0) = x0.
inline std::vector<double> IntegrateRk4(const StateSpace& ss, const Eigen::VectorXd& x0,
                                        const std::function<double(double)>& f, double h,
                                        int samples, int substeps) {
  Eigen::VectorXd x = x0;
  std::vector<double> y;
  const double dt = h / substeps;
  auto rhs = [&](double t, const Eigen::VectorXd& xs) -> Eigen::VectorXd {
    return ss.A * xs + ss.B * f(t);
  };
  double t = 0;
  for (int k = 0; k < samples; ++k) {
    if (k > 0) {
      for (int s = 0; s < substeps; ++s, t += dt) {
        const Eigen::VectorXd k1 = rhs(t, x);
        const Eigen::VectorXd k2 = rhs(t + dt / 2, x + dt / 2 * k1);
        const Eigen::VectorXd k3 = rhs(t + dt / 2, x + dt / 2 * k2);
        const Eigen::VectorXd k4 = rhs(t + dt, x + dt * k3);
        x += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
      }
      t = k * h;
    }
    y.push_back(ss.C.dot(x) + ss.D * f(t));
  }
  return y;
}

}  // namespace flightsim::testing
