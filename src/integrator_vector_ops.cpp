// The operations of integrator_vector_ops.hpp: plain loops over NV_DATA_S and SM_DATA_D, each
// with the meaning SUNDIALS documents for it. A result may be one of the operands (CVODE writes z =
// a x + b z), so every loop reads an element before it writes it.
#include "integrator_vector_ops.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "flightsim/types.hpp"

namespace flightsim::detail {
namespace {

sunindextype Length(N_Vector v) { return NV_LENGTH_S(v); }
double* Data(N_Vector v) { return NV_DATA_S(v); }

void LinearSum(double a, N_Vector x, double b, N_Vector y, N_Vector z) {
  const double *xd = Data(x), *yd = Data(y);
  double* zd = Data(z);
  const sunindextype n = Length(z);
  if (a == 1.0 && b == 1.0) {  // CVODE's prediction, q (q + 1) / 2 sums a step: 1 x is x
    for (sunindextype i = 0; i < n; ++i) zd[i] = xd[i] + yd[i];
    return;
  }
  for (sunindextype i = 0; i < n; ++i) zd[i] = a * xd[i] + b * yd[i];
}

void Const(double c, N_Vector z) { std::fill_n(Data(z), Length(z), c); }

void Prod(N_Vector x, N_Vector y, N_Vector z) {
  const double *xd = Data(x), *yd = Data(y);
  double* zd = Data(z);
  for (sunindextype i = 0, n = Length(z); i < n; ++i) zd[i] = xd[i] * yd[i];
}

void Div(N_Vector x, N_Vector y, N_Vector z) {
  const double *xd = Data(x), *yd = Data(y);
  double* zd = Data(z);
  for (sunindextype i = 0, n = Length(z); i < n; ++i) zd[i] = xd[i] / yd[i];
}

void Scale(double c, N_Vector x, N_Vector z) {
  const double* xd = Data(x);
  double* zd = Data(z);
  for (sunindextype i = 0, n = Length(z); i < n; ++i) zd[i] = c * xd[i];
}

void Abs(N_Vector x, N_Vector z) {
  const double* xd = Data(x);
  double* zd = Data(z);
  for (sunindextype i = 0, n = Length(z); i < n; ++i) zd[i] = std::abs(xd[i]);
}

void Inv(N_Vector x, N_Vector z) {
  const double* xd = Data(x);
  double* zd = Data(z);
  for (sunindextype i = 0, n = Length(z); i < n; ++i) zd[i] = 1.0 / xd[i];
}

void AddConst(N_Vector x, double b, N_Vector z) {
  const double* xd = Data(x);
  double* zd = Data(z);
  for (sunindextype i = 0, n = Length(z); i < n; ++i) zd[i] = xd[i] + b;
}

double DotProd(N_Vector x, N_Vector y) {
  const double *xd = Data(x), *yd = Data(y);
  double sum = 0;
  for (sunindextype i = 0, n = Length(x); i < n; ++i) sum += xd[i] * yd[i];
  return sum;
}

double MaxNorm(N_Vector x) {
  const double* xd = Data(x);
  double max = 0;
  for (sunindextype i = 0, n = Length(x); i < n; ++i) max = std::max(max, std::abs(xd[i]));
  return max;
}

double WSqrSum(N_Vector x, N_Vector w) {
  const double *xd = Data(x), *wd = Data(w);
  double sum = 0;
  for (sunindextype i = 0, n = Length(x); i < n; ++i) {
    const double p = xd[i] * wd[i];
    sum += p * p;
  }
  return sum;
}

double WrmsNorm(N_Vector x, N_Vector w) {
  return std::sqrt(WSqrSum(x, w) / static_cast<double>(Length(x)));
}

double Min(N_Vector x) {
  const double* xd = Data(x);
  double min = xd[0];
  for (sunindextype i = 1, n = Length(x); i < n; ++i) min = std::min(min, xd[i]);
  return min;
}

void Compare(double c, N_Vector x, N_Vector z) {
  const double* xd = Data(x);
  double* zd = Data(z);
  for (sunindextype i = 0, n = Length(z); i < n; ++i) zd[i] = std::abs(xd[i]) >= c ? 1.0 : 0.0;
}

booleantype InvTest(N_Vector x, N_Vector z) {
  const double* xd = Data(x);
  double* zd = Data(z);
  booleantype all_nonzero = SUNTRUE;
  for (sunindextype i = 0, n = Length(z); i < n; ++i) {
    if (xd[i] == 0.0) {
      all_nonzero = SUNFALSE;
    } else {
      zd[i] = 1.0 / xd[i];
    }
  }
  return all_nonzero;
}

// z = sum_k c[k] X[k]; z may be X[0]. The vectors' data pointers are read once and the sum is
// taken vector by vector (each pass a contiguous, vectorisable loop over z): CVODE calls this
// for every interpolated output (CVodeGetDky sums order + 1 vectors).
int LinearCombination(int nvec, double* c, N_Vector* X, N_Vector z) {
  double* zd = Data(z);
  const sunindextype n = Length(z);
  if (n == kNumStates) {  // the aircraft's: the sum held in registers, in the same order
    using State = Eigen::Matrix<double, kNumStates, 1>;
    State sum = c[0] * Eigen::Map<const State>(Data(X[0]));
    for (int k = 1; k < nvec; ++k) sum += c[k] * Eigen::Map<const State>(Data(X[k]));
    Eigen::Map<State> out(zd);
    out = sum;
    return 0;
  }
  const double* x0 = Data(X[0]);
  for (sunindextype i = 0; i < n; ++i) zd[i] = c[0] * x0[i];
  for (int k = 1; k < nvec; ++k) {
    const double* xk = Data(X[k]);
    const double ck = c[k];
    for (sunindextype i = 0; i < n; ++i) zd[i] += ck * xk[i];
  }
  return 0;
}

// Z[k] = a[k] x + Y[k].
int ScaleAddMulti(int nvec, double* a, N_Vector x, N_Vector* Y, N_Vector* Z) {
  const double* xd = Data(x);
  const sunindextype n = Length(x);
  for (int k = 0; k < nvec; ++k) {
    const double* yd = Data(Y[k]);
    double* zd = Data(Z[k]);
    for (sunindextype i = 0; i < n; ++i) zd[i] = a[k] * xd[i] + yd[i];
  }
  return 0;
}

// Z[k] = a X[k] + b Y[k].
int LinearSumVectorArray(int nvec, double a, N_Vector* X, double b, N_Vector* Y, N_Vector* Z) {
  for (int k = 0; k < nvec; ++k) LinearSum(a, X[k], b, Y[k], Z[k]);
  return 0;
}

// Z[k] = c[k] X[k].
int ScaleVectorArray(int nvec, double* c, N_Vector* X, N_Vector* Z) {
  for (int k = 0; k < nvec; ++k) Scale(c[k], X[k], Z[k]);
  return 0;
}

int ConstVectorArray(int nvec, double c, N_Vector* Z) {
  for (int k = 0; k < nvec; ++k) Const(c, Z[k]);
  return 0;
}

int WrmsNormVectorArray(int nvec, N_Vector* X, N_Vector* W, double* norms) {
  for (int k = 0; k < nvec; ++k) norms[k] = WrmsNorm(X[k], W[k]);
  return 0;
}

// B = A, of the same size (CVODE saves its Jacobian and restores the Newton matrix from it).
int MatrixCopy(SUNMatrix A, SUNMatrix B) {
  if (SM_ROWS_D(A) != SM_ROWS_D(B) || SM_COLUMNS_D(A) != SM_COLUMNS_D(B)) return SUNMAT_ILL_INPUT;
  std::copy_n(SM_DATA_D(A), SM_LDATA_D(A), SM_DATA_D(B));
  return SUNMAT_SUCCESS;
}

// A = c A + I (the Newton matrix I - gamma J from J).
int MatrixScaleAddI(double c, SUNMatrix A) {
  double* a = SM_DATA_D(A);
  const sunindextype rows = SM_ROWS_D(A), diagonal = std::min(rows, SM_COLUMNS_D(A));
  for (sunindextype k = 0, n = SM_LDATA_D(A); k < n; ++k) a[k] *= c;
  for (sunindextype j = 0; j < diagonal; ++j) a[j * rows + j] += 1.0;
  return SUNMAT_SUCCESS;
}

int MatrixZero(SUNMatrix A) {
  std::fill_n(SM_DATA_D(A), SM_LDATA_D(A), 0.0);
  return SUNMAT_SUCCESS;
}

// A new matrix of A's size with these operations (CVODE's saved Jacobian is a clone).
SUNMatrix MatrixClone(SUNMatrix A) {
  SUNMatrix B = SUNDenseMatrix(SM_ROWS_D(A), SM_COLUMNS_D(A), A->sunctx);
  if (B) UseOptimisedDenseOps(B);
  return B;
}

}  // namespace

void UseOptimisedDenseOps(SUNMatrix A) {
  SUNMatrix_Ops ops = A->ops;
  ops->copy = MatrixCopy;
  ops->scaleaddi = MatrixScaleAddI;
  ops->zero = MatrixZero;
  ops->clone = MatrixClone;
}

void UseOptimisedSerialOps(N_Vector v) {
  N_Vector_Ops ops = v->ops;
  ops->nvlinearsum = LinearSum;
  ops->nvconst = Const;
  ops->nvprod = Prod;
  ops->nvdiv = Div;
  ops->nvscale = Scale;
  ops->nvabs = Abs;
  ops->nvinv = Inv;
  ops->nvaddconst = AddConst;
  ops->nvdotprod = DotProd;
  ops->nvmaxnorm = MaxNorm;
  ops->nvwrmsnorm = WrmsNorm;
  ops->nvmin = Min;
  ops->nvcompare = Compare;
  ops->nvinvtest = InvTest;
  ops->nvlinearcombination = LinearCombination;
  ops->nvscaleaddmulti = ScaleAddMulti;
  ops->nvlinearsumvectorarray = LinearSumVectorArray;
  ops->nvscalevectorarray = ScaleVectorArray;
  ops->nvconstvectorarray = ConstVectorArray;
  ops->nvwrmsnormvectorarray = WrmsNormVectorArray;
  ops->nvdotprodlocal = DotProd;
  ops->nvmaxnormlocal = MaxNorm;
  ops->nvminlocal = Min;
  ops->nvinvtestlocal = InvTest;
  ops->nvwsqrsumlocal = WSqrSum;
}

}  // namespace flightsim::detail
