// The step polynomial of integrator_step_polynomial.hpp: a serial vector (its content begins with
// SUNDIALS's serial content, so NV_DATA_S and the serial operations read it) whose linear
// combination remembers its operands before summing them with the operation it replaces.
#include "integrator_step_polynomial.hpp"

#include <cmath>
#include <limits>
#include <new>

namespace flightsim::detail {
namespace {

// CVODE's highest order is 12: at most 13 Nordsieck vectors.
constexpr int kMaxTerms = 13;

using LinearCombinationFn = int (*)(int, double*, N_Vector*, N_Vector);

struct Content {
  _N_VectorContent_Serial serial;  // first: the vector is a serial vector to SUNDIALS
  LinearCombinationFn sum;         // the operation of the vector it was made like
  int terms = 0;                   // of the last sum; 0 when it had more than kMaxTerms
  double c[kMaxTerms];
  N_Vector x[kMaxTerms];
};

Content& ContentOf(N_Vector v) { return *static_cast<Content*>(v->content); }

int RememberingLinearCombination(int nvec, double* c, N_Vector* X, N_Vector z) {
  Content& content = ContentOf(z);
  content.terms = nvec <= kMaxTerms ? nvec : 0;
  for (int k = 0; k < content.terms; ++k) {
    content.c[k] = c[k];
    content.x[k] = X[k];
  }
  return content.sum(nvec, c, X, z);
}

void Destroy(N_Vector v) {
  if (!v) return;
  auto* content = static_cast<Content*>(v->content);
  if (content) delete[] content->serial.data;
  delete content;
  v->content = nullptr;
  N_VFreeEmpty(v);
}

// CVodeGetDky's coefficients of the k-th derivative (k = 0, 1), zn[q] first: for each j from q
// down to k, j (k = 1) times s^(j - k), the products taken left to right from 1 as CVODE forms
// them, so that every rounding is the same (for k = 0 each s^j is s^(j - 1) s).
void Coefficients(double s, int terms, int k, double* c) {
  if (k == 0) {
    double power = 1.0;
    for (int m = terms - 1; m >= 0; --m, power *= s) c[m] = power;
    return;
  }
  for (int m = 0; m < terms - 1; ++m) {
    const int j = terms - 1 - m;
    double product = 1.0 * j;
    for (int i = 0; i < j - 1; ++i) product *= s;
    c[m] = product;
  }
}

}  // namespace

StepPolynomial::StepPolynomial(N_Vector like, int size) {
  N_Vector v = N_VNewEmpty(like->sunctx);
  if (!v) return;
  if (N_VCopyOps(like, v) != 0) {
    N_VFreeEmpty(v);
    return;
  }
  auto* content = new (std::nothrow) Content{};
  double* data = new (std::nothrow) double[size]();
  if (!content || !data || !like->ops->nvlinearcombination) {
    delete content;
    delete[] data;
    N_VFreeEmpty(v);
    return;
  }
  content->serial = {size, SUNFALSE, data};
  content->sum = like->ops->nvlinearcombination;
  v->content = content;
  v->ops->nvdestroy = Destroy;
  v->ops->nvlinearcombination = RememberingLinearCombination;
  v->ops->nvclone = nullptr;  // CVODE only writes into it
  v->ops->nvcloneempty = nullptr;
  vector_ = v;
}

StepPolynomial::~StepPolynomial() { Destroy(vector_); }

const double* StepPolynomial::values() const { return NV_DATA_S(vector_); }

bool StepPolynomial::Capture(double t, double tn, double h) {
  const Content& content = ContentOf(vector_);
  const double s = (t - tn) / h;
  if (content.terms < 2 || s == 0.0) return false;  // at tn every h gives the same sum
  double c[kMaxTerms];
  Coefficients(s, content.terms, 0, c);
  for (int m = 0; m < content.terms; ++m)
    if (c[m] != content.c[m]) return false;
  tn_ = tn;
  h_ = h;
  return true;
}

bool StepPolynomial::Evaluate(double t, int k) {
  // CVodeGetDky's range, [tn - h, tn] and 100 roundings of |tn| + |h| either side.
  const double fuzz = 100 * std::numeric_limits<double>::epsilon() * (std::abs(tn_) + std::abs(h_));
  if ((t - (tn_ - h_ - fuzz)) * (t - (tn_ + fuzz)) > 0) return false;
  Content& content = ContentOf(vector_);
  double c[kMaxTerms];
  Coefficients((t - tn_) / h_, content.terms, k, c);
  // zn[q], ..., zn[k]: the first terms - k of the remembered vectors.
  content.sum(content.terms - k, c, content.x, vector_);
  if (k == 0) return true;
  // CVODE's h^-1 (SUNRpowerI: 1 / (1 h)) and N_VScale through the vector's operation.
  const double r = 1.0 / (1.0 * h_);
  vector_->ops->nvscale(r, vector_, vector_);
  return true;
}

}  // namespace flightsim::detail
