// The step polynomial (src/integrator_step_polynomial.hpp) against CVODE's own dense output: on a
// bare CVODE run (Adams and BDF, SUNDIALS's own vector operations), at times across every step,
// the state and its derivative summed from the remembered Nordsieck array equal CVodeGetDky's to
// the last bit.
#include <cvode/cvode.h>
#include <gtest/gtest.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "../src/integrator_step_polynomial.hpp"

namespace flightsim::detail {
namespace {

// A lightly damped pair and a slow real root, x' = A x.
int Rhs(sunrealtype, N_Vector x, N_Vector f, void*) {
  const double* y = NV_DATA_S(x);
  double* d = NV_DATA_S(f);
  d[0] = -0.3 * y[0] + 1.2 * y[1];
  d[1] = -2.5 * y[0] - 0.4 * y[1] + 0.1 * y[2];
  d[2] = 0.05 * y[1] - 0.02 * y[2];
  return 0;
}

void ExpectSameBits(N_Vector reference, const double* values, double t, int k) {
  for (int i = 0; i < 3; ++i)
    EXPECT_EQ(NV_Ith_S(reference, i), values[i]) << "t " << t << " k " << k << " i " << i;
}

// CVODE on x' = A x from (1, -0.5, 2) with SUNDIALS's own dense solver and fused vector
// operations (the step polynomial needs a linear combination to remember).
struct BareCvode {
  explicit BareCvode(int lmm) {
    SUNContext_Create(nullptr, &ctx);
    x = N_VNew_Serial(3, ctx);
    NV_Ith_S(x, 0) = 1.0, NV_Ith_S(x, 1) = -0.5, NV_Ith_S(x, 2) = 2.0;
    N_VEnableFusedOps_Serial(x, SUNTRUE);
    mem = CVodeCreate(lmm, ctx);
    CVodeInit(mem, Rhs, 0.0, x);
    CVodeSStolerances(mem, 1e-6, 1e-8);
    J = SUNDenseMatrix(3, 3, ctx);
    ls = SUNLinSol_Dense(x, J, ctx);
    CVodeSetLinearSolver(mem, ls, J);
  }
  ~BareCvode() {
    CVodeFree(&mem);
    SUNLinSolFree(ls);
    SUNMatDestroy(J);
    N_VDestroy(x);
    SUNContext_Free(&ctx);
  }
  BareCvode(const BareCvode&) = delete;
  BareCvode& operator=(const BareCvode&) = delete;

  // One step; false when CVODE fails. tn and h: the step's end and size.
  bool Step(double& tn, double& h) {
    double t;
    return CVode(mem, 20.0, x, &t, CV_ONE_STEP) >= 0 &&
           CVodeGetCurrentTime(mem, &tn) == CV_SUCCESS && CVodeGetLastStep(mem, &h) == CV_SUCCESS;
  }

  SUNContext ctx = nullptr;
  N_Vector x = nullptr;
  void* mem = nullptr;
  SUNMatrix J = nullptr;
  SUNLinearSolver ls = nullptr;
};

TEST(StepPolynomial, EqualsCvodeGetDkyBitForBit) {
  for (int lmm : {CV_ADAMS, CV_BDF}) {
    BareCvode cv(lmm);
    N_Vector reference = N_VClone(cv.x);
    StepPolynomial polynomial(cv.x, 3);
    ASSERT_NE(polynomial.vector(), nullptr);
    int steps = 0, orders_above_one = 0;
    double tn = 0, h = 0;
    while (tn < 20.0) {
      ASSERT_TRUE(cv.Step(tn, h));
      int q;
      ASSERT_EQ(CVodeGetLastOrder(cv.mem, &q), CV_SUCCESS);
      orders_above_one += q > 1;
      const double first = tn - 0.75 * h;
      ASSERT_EQ(CVodeGetDky(cv.mem, first, 0, polynomial.vector()), CV_SUCCESS);
      ASSERT_TRUE(polynomial.Capture(first, tn, h)) << "step " << steps;
      // The step's start, inside, and its end.
      for (double f : {1.0, 0.9, 0.5, 0.3, 0.01, 0.0}) {
        const double at = tn - f * h;
        for (int k : {0, 1}) {
          ASSERT_EQ(CVodeGetDky(cv.mem, at, k, reference), CV_SUCCESS);
          ASSERT_TRUE(polynomial.Evaluate(at, k));
          ExpectSameBits(reference, polynomial.values(), at, k);
        }
      }
      ++steps;
    }
    N_VDestroy(reference);
    EXPECT_GT(steps, 20);
    EXPECT_GT(orders_above_one, steps / 2);  // the polynomials of high orders, not lines
  }
}

// At the step's end every h gives the same sum: no capture there, so the integrator asks CVODE
// for each output instead of trusting an unchecked step size; a wrong step size is caught by
// the coefficients; a time outside the step is refused as CVODE refuses it.
TEST(StepPolynomial, RefusesACaptureItCannotCheck) {
  BareCvode cv(CV_ADAMS);
  StepPolynomial polynomial(cv.x, 3);
  double tn = 0, h = 0;
  for (int i = 0; i < 5; ++i) ASSERT_TRUE(cv.Step(tn, h));
  ASSERT_EQ(CVodeGetDky(cv.mem, tn, 0, polynomial.vector()), CV_SUCCESS);
  EXPECT_FALSE(polynomial.Capture(tn, tn, h));
  ASSERT_EQ(CVodeGetDky(cv.mem, tn - 0.5 * h, 0, polynomial.vector()), CV_SUCCESS);
  EXPECT_FALSE(polynomial.Capture(tn - 0.5 * h, tn, 1.5 * h));
  EXPECT_TRUE(polynomial.Capture(tn - 0.5 * h, tn, h));
  // Outside the step, as CVodeGetDky (CV_BAD_T), nothing is extrapolated.
  EXPECT_EQ(CVodeGetDky(cv.mem, tn + 0.01 * h, 0, polynomial.vector()), CV_BAD_T);
  EXPECT_FALSE(polynomial.Evaluate(tn + 0.01 * h, 0));
  EXPECT_FALSE(polynomial.Evaluate(tn - 1.01 * h, 1));
  EXPECT_TRUE(polynomial.Evaluate(tn - h, 1));
}

}  // namespace
}  // namespace flightsim::detail
