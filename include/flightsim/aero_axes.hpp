// Aerodynamic coefficients between axes and reference points, shared by the tabulated models
// (DAVE-ML and the aircraft file's tables): the moment transfer from the moment reference
// centre to the centre of mass, and body axes to the stability axes of alpha the dynamics take
// (aerodynamics.hpp).
#pragma once

#include <Eigen/Core>
#include <array>
#include <cmath>

#include "flightsim/aerodynamics.hpp"
#include "flightsim/aircraft.hpp"

namespace flightsim {

// The body-axis moment coefficients (Cl, Cm, Cn) the force coefficients add when the moments
// move from the moment reference centre to the centre of mass: M_cg = M_mrc + r x F with
// r = -cg_from_mrc (the MRC seen from the CG); Cl and Cn on the span, Cm on the chord.
template <typename T>
std::array<T, 3> MomentTransferToCg(const Eigen::Vector3d& cg_from_mrc, const Geometry& geo,
                                    const T& CX, const T& CY, const T& CZ) {
  const Eigen::Vector3d r = -cg_from_mrc;
  return {(r.y() * CZ - r.z() * CY) / geo.b, (r.z() * CX - r.x() * CZ) / geo.c,
          (r.x() * CY - r.y() * CX) / geo.b};
}

// Body-axis coefficients about the CG in the stability axes of alpha (the inverse of
// AeroLoadsInBodyAxes, dynamics.hpp). CL_alphadot_hat is left 0.
template <typename T>
AeroCoefficients<T> StabilityFromBodyCoefficients(const T& alpha, const T& CX, const T& CY,
                                                  const T& CZ, const T& Cl, const T& Cm,
                                                  const T& Cn) {
  using std::cos;
  using std::sin;
  const T ca = cos(alpha), sa = sin(alpha);
  AeroCoefficients<T> c;
  c.CL = CX * sa - CZ * ca;
  c.CD = -CX * ca - CZ * sa;
  c.CY = CY;
  c.Cl = Cl * ca + Cn * sa;
  c.Cm = Cm;
  c.Cn = -Cl * sa + Cn * ca;
  c.CL_alphadot_hat = T(0.0);
  return c;
}

}  // namespace flightsim
