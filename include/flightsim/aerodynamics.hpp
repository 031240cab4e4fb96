// Aerodynamic coefficient build-up: one templated function of the air data, the nondimensional
// rates and the controls, so that another model (tabulated data) can stand beside it.
#pragma once

#include <cmath>

#include "flightsim/air_data.hpp"
#include "flightsim/aircraft.hpp"
#include "flightsim/types.hpp"

namespace flightsim {

// Nondimensional inputs of the coefficient model. Rates are in the stability axes of the
// instantaneous alpha and use the instantaneous V (interface "Aerodynamic axes").
template <typename T>
struct AeroInputs {
  T alpha, beta, mach;
  T p_hat;         // p_s b / (2V)
  T q_hat;         // q c / (2V)
  T r_hat;         // r_s b / (2V)
  T alphadot_hat;  // alphadot c / (2V)
  ControlVector<T> controls;
};

// CL, CD in the stability axes of the instantaneous alpha; CY along y_B; Cm about y; Cl, Cn in
// the stability axes. CL_alphadot_hat is dCL/d(alphadot_hat): the dynamics solve alphadot
// exactly with it (dynamics.hpp), which needs CL affine in alphadot_hat.
template <typename T>
struct AeroCoefficients {
  T CL, CD, CY, Cl, Cm, Cn;
  T CL_alphadot_hat;
};

// The linear build-up of the aircraft file (interface "Aircraft file").
template <typename T>
AeroCoefficients<T> LinearAeroCoefficients(const Aerodynamics& a, const AeroInputs<T>& in) {
  const T& de = in.controls[kElevator];
  const T& da = in.controls[kAileron];
  const T& dr = in.controls[kRudder];
  const T dM = in.mach - T(a.reference_mach);
  AeroCoefficients<T> c;
  c.CL = T(a.CL0) + a.CLa * in.alpha + a.CLadot * in.alphadot_hat + a.CLq * in.q_hat + a.CLde * de +
         a.CLM * dM;
  c.CD = T(a.CD0) + a.CDa * in.alpha + a.K * c.CL * c.CL + a.CDde * de + a.CDM * dM;
  c.Cm = T(a.Cm0) + a.Cma * in.alpha + a.Cmadot * in.alphadot_hat + a.Cmq * in.q_hat + a.Cmde * de +
         a.CmM * dM;
  c.CY = a.CYb * in.beta + a.CYp * in.p_hat + a.CYr * in.r_hat + a.CYda * da + a.CYdr * dr;
  c.Cl = a.Clb * in.beta + a.Clp * in.p_hat + a.Clr * in.r_hat + a.Clda * da + a.Cldr * dr;
  c.Cn = a.Cnb * in.beta + a.Cnp * in.p_hat + a.Cnr * in.r_hat + a.Cnda * da + a.Cndr * dr;
  c.CL_alphadot_hat = T(a.CLadot);
  return c;
}

}  // namespace flightsim
