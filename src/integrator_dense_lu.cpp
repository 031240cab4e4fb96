// The solver of integrator_dense_lu.hpp: setup factors the matrix CVODE passes (I - gamma J, column
// major) once, solve reuses the factors for every Newton iteration, as SUNLinSol_Dense does.
#include "integrator_dense_lu.hpp"

#include <sunmatrix/sunmatrix_dense.h>

#include <Eigen/LU>
#include <new>

#include "flightsim/types.hpp"

namespace flightsim::detail {
namespace {

// The factors of an n x n system: of fixed size N where the system's size is known at compile
// time (the aircraft's 12 states: Eigen unrolls the factorisation and the triangular solves,
// which at this size cost less than the calls of the dynamic-size kernels), else dynamic.
template <int N>
struct Content {
  explicit Content(int n) : lu(n), rhs(n) {}
  Eigen::PartialPivLU<Eigen::Matrix<double, N, N>> lu;
  Eigen::Matrix<double, N, 1> rhs;  // b copied first: CVODE may pass the same vector as x and b
  sunindextype last_flag = SUNLS_SUCCESS;
};

template <int N>
Content<N>& ContentOf(SUNLinearSolver s) {
  return *static_cast<Content<N>*>(s->content);
}

SUNLinearSolver_Type Type(SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; }
SUNLinearSolver_ID Id(SUNLinearSolver) { return SUNLINEARSOLVER_CUSTOM; }

template <int N>
int Initialize(SUNLinearSolver s) {
  ContentOf<N>(s).last_flag = SUNLS_SUCCESS;
  return SUNLS_SUCCESS;
}

// A zero pivot is a recoverable failure (CVODE retries with a smaller step), as the index of
// that pivot is in SUNLinSol_Dense.
template <int N>
int Setup(SUNLinearSolver s, SUNMatrix a) {
  Content<N>& c = ContentOf<N>(s);
  const sunindextype n = SUNDenseMatrix_Rows(a);
  c.lu.compute(Eigen::Map<const Eigen::Matrix<double, N, N>>(SUNDenseMatrix_Data(a), n, n));
  c.last_flag = SUNLS_SUCCESS;
  for (sunindextype i = 0; i < n; ++i)
    if (c.lu.matrixLU()(i, i) == 0.0) c.last_flag = i + 1;
  return c.last_flag == SUNLS_SUCCESS ? SUNLS_SUCCESS : SUNLS_LUFACT_FAIL;
}

template <int N>
int Solve(SUNLinearSolver s, SUNMatrix, N_Vector x, N_Vector b, sunrealtype) {
  Content<N>& c = ContentOf<N>(s);
  const Eigen::Index n = c.rhs.size();
  c.rhs = Eigen::Map<const Eigen::Matrix<double, N, 1>>(N_VGetArrayPointer(b), n);
  Eigen::Map<Eigen::Matrix<double, N, 1>>(N_VGetArrayPointer(x), n) = c.lu.solve(c.rhs);
  c.last_flag = SUNLS_SUCCESS;
  return SUNLS_SUCCESS;
}

template <int N>
sunindextype LastFlag(SUNLinearSolver s) {
  return ContentOf<N>(s).last_flag;
}

template <int N>
int Free(SUNLinearSolver s) {
  if (!s) return SUNLS_SUCCESS;
  delete static_cast<Content<N>*>(s->content);
  s->content = nullptr;
  SUNLinSolFreeEmpty(s);
  return SUNLS_SUCCESS;
}

template <int N>
SUNLinearSolver NewSolver(int size, SUNContext context) {
  SUNLinearSolver s = SUNLinSolNewEmpty(context);
  if (!s) return nullptr;
  s->content = new (std::nothrow) Content<N>(size);
  if (!s->content) {
    SUNLinSolFreeEmpty(s);
    return nullptr;
  }
  s->ops->gettype = Type;
  s->ops->getid = Id;
  s->ops->initialize = Initialize<N>;
  s->ops->setup = Setup<N>;
  s->ops->solve = Solve<N>;
  s->ops->lastflag = LastFlag<N>;
  s->ops->free = Free<N>;
  return s;
}

}  // namespace

SUNLinearSolver NewDenseLuSolver(int size, SUNContext context) {
  return size == kNumStates ? NewSolver<kNumStates>(size, context)
                            : NewSolver<Eigen::Dynamic>(size, context);
}

}  // namespace flightsim::detail
