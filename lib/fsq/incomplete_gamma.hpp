// A ladder of lower incomplete gamma functions gamma(a0 + k, z), k = 0..count-1, to full relative
// accuracy, for the Gaussian kernel's closed-form moments.
//
// Boost's tgamma_lower computes one value at a time (~10x the cost of the whole ladder here); the
// kernels need 5-20 consecutive orders at every quadrature node. The top order comes from the
// series gamma(a, z) = z^a e^{-z} sum_k z^k / (a (a+1) ... (a+k)) (DLMF 8.7.1), the lower ones
// from the downward recurrence gamma(a, z) = (gamma(a+1, z) + z^a e^{-z}) / a (DLMF 8.8.1), which
// adds positive terms and so loses nothing. tests/incomplete_gamma.test.cpp checks it against
// Boost's tgamma_lower.
#pragma once

#include <cmath>

namespace fsq {

/// out[k] = gamma(a0 + k, z) for k = 0..count-1; a0 > 0, z >= 0.
inline void lower_gamma_ladder(double z, double a0, int count, double* out) {
  if (count <= 0) return;
  if (z == 0.0) {
    for (int k = 0; k < count; ++k) out[k] = 0.0;
    return;
  }
  const double ez = std::exp(-z);
  double a = a0 + (count - 1);
  double term = 1.0 / a, sum = term;
  for (int k = 1; k < 100000 && term > 1e-17 * sum; ++k) {
    term *= z / (a + k);
    sum += term;
  }
  double gam = std::pow(z, a) * ez * sum;
  for (int k = count - 1; k >= 0; --k) {
    out[k] = gam;
    if (k == 0) break;
    a -= 1.0;
    gam = (gam + std::pow(z, a) * ez) / a;  // pow each step: z^a alone may underflow
  }
}

}  // namespace fsq
