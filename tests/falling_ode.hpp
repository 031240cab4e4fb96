// Free fall x'' = -g from a height, with the event "height <= 0": the integrator tests' system
// with a closed-form root (t = sqrt(2 h / g)).
#pragma once

namespace flightsim::testing {

struct Falling {
  int Size() const { return 2; }
  void Rhs(double, const double* x, double* f) const {
    f[0] = x[1];
    f[1] = -9.80665;
  }
  int NumEvents() const { return 1; }
  void Events(double, const double* x, double* g) const { g[0] = x[0]; }
};

}  // namespace flightsim::testing
