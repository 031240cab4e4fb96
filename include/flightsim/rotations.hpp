// Direction cosine matrices, Euler-angle kinematics (notes §1.2 and §2.3), the attitude and
// Earth velocity the models read and the flight-path angle.
#pragma once

#include <cmath>

#include "flightsim/types.hpp"

namespace flightsim {

// [L]_EB, body -> earth axes, notes eq. (1.9).
template <typename T>
Matrix3<T> RotationEarthFromBody(const T& phi, const T& theta, const T& psi) {
  using std::cos;
  using std::sin;
  const T cf = cos(phi), sf = sin(phi), ct = cos(theta), st = sin(theta), cp = cos(psi),
          sp = sin(psi);
  Matrix3<T> R_EB;
  R_EB << ct * cp, sf * st * cp - cf * sp, cf * st * cp + sf * sp,  //
      ct * sp, sf * st * sp + cf * cp, cf * st * sp - sf * cp,      //
      -st, sf * ct, cf * ct;
  return R_EB;
}

// Euler-angle rates from body rates, notes eq. (2.19). Singular at |theta| = 90 deg: callers
// check ModelValidity (validity.hpp) before integrating through it.
template <typename T>
Vector3<T> EulerRates(const T& phi, const T& theta, const Vector3<T>& w_B) {
  using std::cos;
  using std::sin;
  using std::tan;
  const T cf = cos(phi), sf = sin(phi);
  const T p = w_B.x(), q = w_B.y(), r = w_B.z();
  return Vector3<T>(p + (q * sf + r * cf) * tan(theta), q * cf - r * sf,
                    (q * sf + r * cf) / cos(theta));
}

// Body rates of a given set of Euler-angle rates, notes eq. (2.18).
template <typename T>
Vector3<T> BodyRatesFromEulerRates(const T& phi, const T& theta, const Vector3<T>& euler_rates) {
  using std::cos;
  using std::sin;
  const T cf = cos(phi), sf = sin(phi), ct = cos(theta), st = sin(theta);
  return Vector3<T>(euler_rates.x() - st * euler_rates.z(),
                    cf * euler_rates.y() + ct * sf * euler_rates.z(),
                    -sf * euler_rates.y() + ct * cf * euler_rates.z());
}

// The aircraft's attitude and velocity relative to the Earth, as an aerodynamic model may read
// them (a JSBSim model's attitude/, flight-path/ and velocities/v-north|east|down-fps): the Euler
// angles (rad) and v_E (north, east, down; m/s).
template <typename T>
struct EarthKinematics {
  T phi, theta, psi;
  Vector3<T> v_E;
};

// The flight-path angle gamma = atan2(-v_down, |v_horizontal|) of the Earth-relative velocity
// (JSBSim's FGAuxiliary::Run; the angle of the velocity above the horizontal, the gamma of notes
// eq. (1.6)).
template <typename T>
T FlightPathAngle(const Vector3<T>& v_E) {
  using std::atan2;
  using std::sqrt;
  return atan2(-v_E.z(), sqrt(v_E.x() * v_E.x() + v_E.y() * v_E.y()));
}

}  // namespace flightsim
