#include "dynamics_node/core/vehicle/SerialVectorOps.hpp"

#include <cmath>
#include <stdexcept>

#include <nvector/nvector_serial.h>

namespace railcosim::dynamics::vehicle {
namespace {

// Length and data of a serial vector. Every operation below is element-wise or a sequential
// reduction in index order: without -ffast-math the compiler keeps the order of the sums, so the
// results are those of the library's serial kernels bit for bit.
inline sunindextype len(N_Vector v) {
  return NV_LENGTH_S(v);
}
inline realtype* data(N_Vector v) {
  return NV_DATA_S(v);
}

void linearSum(realtype a, N_Vector x, realtype b, N_Vector y, N_Vector z) {
  const sunindextype n = len(x);
  const realtype* xd = data(x);
  const realtype* yd = data(y);
  realtype* zd = data(z);
  // The cases of the serial vector, in its order: where a coefficient is ±1 the product is
  // exact, so a·x + b·y gives the same bits as its special kernels; a = ±b is computed as
  // a·(x ± y), as there (a different rounding from a·x + b·y).
  const bool unitCoefficient = a == 1.0 || b == 1.0 || a == -1.0 || b == -1.0;
  if (!unitCoefficient && a == b) {
    for (sunindextype i = 0; i < n; ++i) zd[i] = a * (xd[i] + yd[i]);
    return;
  }
  if (!unitCoefficient && a == -b) {
    for (sunindextype i = 0; i < n; ++i) zd[i] = a * (xd[i] - yd[i]);
    return;
  }
  if (a == 1.0 && b == 1.0) {
    for (sunindextype i = 0; i < n; ++i) zd[i] = xd[i] + yd[i];
    return;
  }
  if (a == 1.0 && b == -1.0) {
    for (sunindextype i = 0; i < n; ++i) zd[i] = xd[i] - yd[i];
    return;
  }
  if (a == -1.0 && b == 1.0) {
    for (sunindextype i = 0; i < n; ++i) zd[i] = yd[i] - xd[i];
    return;
  }
  for (sunindextype i = 0; i < n; ++i) zd[i] = a * xd[i] + b * yd[i];
}

void constant(realtype c, N_Vector z) {
  const sunindextype n = len(z);
  realtype* zd = data(z);
  for (sunindextype i = 0; i < n; ++i) zd[i] = c;
}

void prod(N_Vector x, N_Vector y, N_Vector z) {
  const sunindextype n = len(x);
  const realtype *xd = data(x), *yd = data(y);
  realtype* zd = data(z);
  for (sunindextype i = 0; i < n; ++i) zd[i] = xd[i] * yd[i];
}

void div(N_Vector x, N_Vector y, N_Vector z) {
  const sunindextype n = len(x);
  const realtype *xd = data(x), *yd = data(y);
  realtype* zd = data(z);
  for (sunindextype i = 0; i < n; ++i) zd[i] = xd[i] / yd[i];
}

void scale(realtype c, N_Vector x, N_Vector z) {
  const sunindextype n = len(x);
  const realtype* xd = data(x);
  realtype* zd = data(z);
  for (sunindextype i = 0; i < n; ++i) zd[i] = c * xd[i];
}

void absolute(N_Vector x, N_Vector z) {
  const sunindextype n = len(x);
  const realtype* xd = data(x);
  realtype* zd = data(z);
  for (sunindextype i = 0; i < n; ++i) zd[i] = std::fabs(xd[i]);
}

void inverse(N_Vector x, N_Vector z) {
  const sunindextype n = len(x);
  const realtype* xd = data(x);
  realtype* zd = data(z);
  for (sunindextype i = 0; i < n; ++i) zd[i] = 1.0 / xd[i];
}

void addConst(N_Vector x, realtype b, N_Vector z) {
  const sunindextype n = len(x);
  const realtype* xd = data(x);
  realtype* zd = data(z);
  for (sunindextype i = 0; i < n; ++i) zd[i] = xd[i] + b;
}

realtype dotProd(N_Vector x, N_Vector y) {
  const sunindextype n = len(x);
  const realtype *xd = data(x), *yd = data(y);
  realtype sum = 0.0;
  for (sunindextype i = 0; i < n; ++i) sum += xd[i] * yd[i];
  return sum;
}

realtype maxNorm(N_Vector x) {
  const sunindextype n = len(x);
  const realtype* xd = data(x);
  realtype m = 0.0;
  for (sunindextype i = 0; i < n; ++i) {
    if (std::fabs(xd[i]) > m) m = std::fabs(xd[i]);
  }
  return m;
}

realtype weightedSquareSum(N_Vector x, N_Vector w) {
  const sunindextype n = len(x);
  const realtype *xd = data(x), *wd = data(w);
  realtype sum = 0.0;
  for (sunindextype i = 0; i < n; ++i) {
    const realtype p = xd[i] * wd[i];
    sum += p * p;
  }
  return sum;
}

realtype wrmsNorm(N_Vector x, N_Vector w) {
  return std::sqrt(weightedSquareSum(x, w) / static_cast<realtype>(len(x)));
}

realtype minimum(N_Vector x) {
  const sunindextype n = len(x);
  const realtype* xd = data(x);
  realtype m = xd[0];
  for (sunindextype i = 1; i < n; ++i) {
    if (xd[i] < m) m = xd[i];
  }
  return m;
}

}  // namespace

void SerialVectorOps::install(N_Vector v) {
  if (v == nullptr || N_VGetVectorID(v) != SUNDIALS_NVEC_SERIAL) {
    throw std::invalid_argument("SerialVectorOps: not a serial N_Vector");
  }
  N_Vector_Ops ops = v->ops;
  ops->nvlinearsum = &linearSum;
  ops->nvconst = &constant;
  ops->nvprod = &prod;
  ops->nvdiv = &div;
  ops->nvscale = &scale;
  ops->nvabs = &absolute;
  ops->nvinv = &inverse;
  ops->nvaddconst = &addConst;
  ops->nvdotprod = &dotProd;
  ops->nvdotprodlocal = &dotProd;
  ops->nvmaxnorm = &maxNorm;
  ops->nvmaxnormlocal = &maxNorm;
  ops->nvwrmsnorm = &wrmsNorm;
  ops->nvwsqrsumlocal = &weightedSquareSum;
  ops->nvmin = &minimum;
  ops->nvminlocal = &minimum;
}

}  // namespace railcosim::dynamics::vehicle
