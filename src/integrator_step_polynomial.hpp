// CVODE's interpolating polynomial over its last step, evaluated here at the step's output times
// (internal to src/integrator.cpp).
//
// CVodeGetDky(t, 0) sums the Nordsieck array zn[0..q] of the step that ended at tn, with step h,
// as dky = sum_j s^j zn[j], s = (t - tn) / h, in one N_VLinearCombination over zn[q], ..., zn[0]
// dispatched on dky's operations (SUNDIALS 5 and 6); CVodeGetDky(t, 1) sums j s^(j-1) zn[j] over
// zn[q], ..., zn[1] and scales by 1 / h. At 10 Hz the 600 s 747 step has about eight
// output times a step, and each call's checks and coefficient loops, which Debian compiles
// without optimisation, cost a quarter of the run. So the output vector is one whose linear
// combination also remembers its operands: after one CVodeGetDky into it the step's other output
// times are summed here, with the same coefficients computed the same way and the same
// LinearCombination, so every output is CVODE's own to the last bit. The remembered call is
// checked against the polynomial's form (CVODE's coefficients for that t, bit for bit) and every
// output falls back to CVodeGetDky when it does not match.
#pragma once

#include <nvector/nvector_serial.h>

namespace flightsim::detail {

class StepPolynomial {
 public:
  // A vector of `size` with the operations of `like` (integrator_vector_ops.hpp); null vector()
  // if it cannot be allocated.
  StepPolynomial(N_Vector like, int size);
  ~StepPolynomial();
  StepPolynomial(const StepPolynomial&) = delete;
  StepPolynomial& operator=(const StepPolynomial&) = delete;

  // The vector to pass to CVodeGetDky(t, 0, vector()), and the values written into it.
  N_Vector vector() const { return vector_; }
  const double* values() const;

  // After a CVodeGetDky(t, 0, vector()) of the step that ended at tn with step h (CVODE's
  // current time and last step): true when the call's sum had the polynomial's form, and then
  // Evaluate gives the polynomial at the step's other times.
  bool Capture(double t, double tn, double h);
  // The polynomial (k = 0) or its derivative (k = 1) at t into vector()'s values, as
  // CVodeGetDky(t, k) would (after a Capture that returned true); false, as CVodeGetDky's
  // CV_BAD_T, where t is outside the step.
  bool Evaluate(double t, int k);

 private:
  N_Vector vector_ = nullptr;
  double tn_ = 0, h_ = 0;
};

}  // namespace flightsim::detail
