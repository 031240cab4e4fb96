// Optimised arithmetic for SUNDIALS serial vectors and dense matrices (internal to
// src/integrator.cpp).
//
// Debian's SUNDIALS 6.4 is compiled without optimisation: each vector operation spills its loop
// variables to the stack, and on the 12 states of an aircraft CVODE's own arithmetic (the
// prediction, the interpolation, the error norms) cost more than the model. The same operations
// compiled here replace them in the vector's table of operations, which every clone CVODE makes
// copies. The mathematics of each operation is SUNDIALS's own (sundials_nvector.h).
#pragma once

#include <nvector/nvector_serial.h>
#include <sunmatrix/sunmatrix_dense.h>

namespace flightsim::detail {

// Replaces the arithmetic operations of the serial vector `v` (before CVODE clones it).
void UseOptimisedSerialOps(N_Vector v);

// Replaces the copy, zero, clone and A = cA + I of the dense matrix `A` (before CVODE clones it
// for its saved Jacobian): each Newton-matrix update copies and scales the 12 x 12 Jacobian.
void UseOptimisedDenseOps(SUNMatrix A);

}  // namespace flightsim::detail
