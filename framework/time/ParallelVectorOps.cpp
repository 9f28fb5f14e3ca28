#include "framework/time/ParallelVectorOps.hpp"

#include <nvector/nvector_serial.h>

#include <cmath>
#include <limits>

#include "framework/base/Parallel.hpp"

namespace pecm {

namespace {

std::size_t length(N_Vector v) {
  return static_cast<std::size_t>(NV_LENGTH_S(v));
}
double* data(N_Vector v) {
  return NV_DATA_S(v);
}

template <class Body>
void elementwise(N_Vector v, Body&& body) {
  parallelBlocks(length(v), [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) body(i);
  });
}

// N_VLinearSum_Serial's cases, each with its own arithmetic.
void linearSum(double a, N_Vector x, double b, N_Vector y, N_Vector z) {
  const double* xd = data(x);
  const double* yd = data(y);
  double* zd = data(z);
  if (a == 1.0 && b == 1.0) {
    elementwise(z, [=](std::size_t i) { zd[i] = xd[i] + yd[i]; });
  } else if (a == 1.0 && b == -1.0) {
    elementwise(z, [=](std::size_t i) { zd[i] = xd[i] - yd[i]; });
  } else if (a == -1.0 && b == 1.0) {
    elementwise(z, [=](std::size_t i) { zd[i] = yd[i] - xd[i]; });
  } else if (a == 1.0) {
    elementwise(z, [=](std::size_t i) { zd[i] = b * yd[i] + xd[i]; });
  } else if (b == 1.0) {
    elementwise(z, [=](std::size_t i) { zd[i] = a * xd[i] + yd[i]; });
  } else if (a == -1.0) {
    elementwise(z, [=](std::size_t i) { zd[i] = b * yd[i] - xd[i]; });
  } else if (b == -1.0) {
    elementwise(z, [=](std::size_t i) { zd[i] = a * xd[i] - yd[i]; });
  } else if (a == b) {
    elementwise(z, [=](std::size_t i) { zd[i] = a * (xd[i] + yd[i]); });
  } else if (a == -b) {
    elementwise(z, [=](std::size_t i) { zd[i] = a * (xd[i] - yd[i]); });
  } else {
    elementwise(z, [=](std::size_t i) { zd[i] = a * xd[i] + b * yd[i]; });
  }
}

void scale(double c, N_Vector x, N_Vector z) {
  const double* xd = data(x);
  double* zd = data(z);
  if (z == x) {
    elementwise(z, [=](std::size_t i) { zd[i] *= c; });
  } else if (c == 1.0) {
    elementwise(z, [=](std::size_t i) { zd[i] = xd[i]; });
  } else if (c == -1.0) {
    elementwise(z, [=](std::size_t i) { zd[i] = -xd[i]; });
  } else {
    elementwise(z, [=](std::size_t i) { zd[i] = c * xd[i]; });
  }
}

void constant(double c, N_Vector z) {
  double* zd = data(z);
  elementwise(z, [=](std::size_t i) { zd[i] = c; });
}

void product(N_Vector x, N_Vector y, N_Vector z) {
  const double *xd = data(x), *yd = data(y);
  double* zd = data(z);
  elementwise(z, [=](std::size_t i) { zd[i] = xd[i] * yd[i]; });
}

void divide(N_Vector x, N_Vector y, N_Vector z) {
  const double *xd = data(x), *yd = data(y);
  double* zd = data(z);
  elementwise(z, [=](std::size_t i) { zd[i] = xd[i] / yd[i]; });
}

void absolute(N_Vector x, N_Vector z) {
  const double* xd = data(x);
  double* zd = data(z);
  elementwise(z, [=](std::size_t i) { zd[i] = std::fabs(xd[i]); });
}

void inverse(N_Vector x, N_Vector z) {
  const double* xd = data(x);
  double* zd = data(z);
  elementwise(z, [=](std::size_t i) { zd[i] = 1.0 / xd[i]; });
}

void addConstant(N_Vector x, double b, N_Vector z) {
  const double* xd = data(x);
  double* zd = data(z);
  elementwise(z, [=](std::size_t i) { zd[i] = xd[i] + b; });
}

int linearCombination(int nvec, double* c, N_Vector* X, N_Vector z) {
  for (int k = 1; k < nvec; ++k) {
    if (X[k] == z) {  // SUNDIALS's fallback order, each pass in parallel
      scale(c[0], X[0], z);
      for (int j = 1; j < nvec; ++j) linearSum(c[j], X[j], 1.0, z, z);
      return 0;
    }
  }
  double* zd = data(z);
  parallelBlocks(length(z), [&](std::size_t begin, std::size_t end) {
    const double* x0 = data(X[0]);
    for (std::size_t i = begin; i < end; ++i) zd[i] = c[0] * x0[i];
    for (int k = 1; k < nvec; ++k) {
      const double* xk = data(X[k]);
      const double ck = c[k];
      // N_VLinearSum(ck, xk, 1, z, z): xk + z at ck = 1, z - xk at ck = -1, else ck xk + z.
      if (ck == 1.0) {
        for (std::size_t i = begin; i < end; ++i) zd[i] = xk[i] + zd[i];
      } else if (ck == -1.0) {
        for (std::size_t i = begin; i < end; ++i) zd[i] = zd[i] - xk[i];
      } else {
        for (std::size_t i = begin; i < end; ++i) zd[i] = ck * xk[i] + zd[i];
      }
    }
  });
  return 0;
}

double dotProduct(N_Vector x, N_Vector y) {
  const double *xd = data(x), *yd = data(y);
  return blockedSum(length(x), [=](std::size_t i) { return xd[i] * yd[i]; });
}

double weightedSquareSum(N_Vector x, N_Vector w) {
  const double *xd = data(x), *wd = data(w);
  return blockedSum(length(x), [=](std::size_t i) {
    const double p = xd[i] * wd[i];
    return p * p;
  });
}

double weightedRmsNorm(N_Vector x, N_Vector w) {
  return std::sqrt(weightedSquareSum(x, w) / static_cast<double>(length(x)));
}

double maxNorm(N_Vector x) {
  const double* xd = data(x);
  return parallelMax(length(x), 0.0, [=](std::size_t i) { return std::fabs(xd[i]); });
}

double minimum(N_Vector x) {
  const double* xd = data(x);
  return parallelMin(length(x), std::numeric_limits<double>::max(),
                     [=](std::size_t i) { return xd[i]; });
}

}  // namespace

void installParallelVectorOps(N_Vector v) {
  N_Vector_Ops ops = v->ops;
  ops->nvlinearsum = linearSum;
  ops->nvscale = scale;
  ops->nvconst = constant;
  ops->nvprod = product;
  ops->nvdiv = divide;
  ops->nvabs = absolute;
  ops->nvinv = inverse;
  ops->nvaddconst = addConstant;
  ops->nvlinearcombination = linearCombination;
  ops->nvdotprod = dotProduct;
  ops->nvdotprodlocal = dotProduct;
  ops->nvwsqrsumlocal = weightedSquareSum;
  ops->nvwrmsnorm = weightedRmsNorm;
  ops->nvmaxnorm = maxNorm;
  ops->nvmaxnormlocal = maxNorm;
  ops->nvmin = minimum;
  ops->nvminlocal = minimum;
}

}  // namespace pecm
