// Ladders of lower incomplete gamma functions gamma(a0 + k, z) and of upper ones Gamma(a0 + k, z),
// k = 0..count-1, to full relative accuracy, for the Gaussian kernel's closed-form moments.
//
// Boost's tgamma_lower computes one value at a time, each dearer than the whole ladder here; the
// kernels need 5-20 consecutive orders at every quadrature node. The top order comes from the
// series gamma(a, z) = z^a e^{-z} sum_k z^k / (a (a+1) ... (a+k)) (DLMF 8.7.1), the lower ones
// from the downward recurrence gamma(a, z) = (gamma(a+1, z) + z^a e^{-z}) / a (DLMF 8.8.1), which
// adds positive terms and so loses nothing. The upper ladder (a0 = 1 or 1/2 + m) starts from
// Gamma(1, z) = e^{-z} or Gamma(1/2, z) = sqrt(pi) erfc(sqrt z) and recurs upward,
// Gamma(a+1, z) = a Gamma(a, z) + z^a e^{-z} (DLMF 8.8.2): positive terms again.
// tests/unit/kernels/radial_rounding.test.cpp checks the radial tails they give against Boost in
// float128.
#pragma once

#include <cmath>
#include <numbers>

namespace fsq {

/// The longest ladder lower_gamma_ladder takes.
inline constexpr int kMaxLadder = 64;

/// out[k] = gamma(a0 + k, z) for k = 0..count-1 (count <= kMaxLadder); a0 > 0, z >= 0.
inline void lower_gamma_ladder(double z, double a0, int count, double* out) {
  if (count <= 0) return;
  if (z == 0.0) {
    for (int k = 0; k < count; ++k) out[k] = 0.0;
    return;
  }
  // z^a e^{-z} for a = a0, a0 + 1, ... upward by products (no pow; a top power that underflows
  // belongs to a gamma value that underflows with it), each step within 1/2 ulp
  double za[kMaxLadder];
  za[0] = (a0 == 1.0 ? z : a0 == 1.5 ? z * std::sqrt(z) : std::pow(z, a0)) * std::exp(-z);
  for (int k = 1; k < count; ++k) za[k] = za[k - 1] * z;
  double a = a0 + (count - 1);
  double term = 1.0 / a, sum = term;
  for (int k = 1; k < 100000 && term > 1e-17 * sum; ++k) {
    term *= z / (a + k);
    sum += term;
  }
  double gam = za[count - 1] * sum;
  for (int k = count - 1; k >= 0; --k) {
    out[k] = gam;
    if (k == 0) break;
    a -= 1.0;
    gam = (gam + za[k - 1]) / a;
  }
}

/// out[k] = Gamma(a0 + k, z) for k = 0..count-1; a0 = 1 or a0 - 1/2 a non-negative integer,
/// 0 <= z <= 700 (e^{-z} stays normal).
inline void upper_gamma_ladder(double z, double a0, int count, double* out) {
  if (count <= 0) return;
  const double ez = std::exp(-z);
  const bool half = a0 != std::floor(a0);
  double a = half ? 0.5 : 1.0;
  double gam = half ? std::sqrt(std::numbers::pi) * std::erfc(std::sqrt(z)) : ez;
  double za = (half ? std::sqrt(z) : z) * ez;  // z^a e^{-z}
  for (int k = 0; k < count; a += 1.0, za *= z) {
    if (a >= a0) out[k++] = gam;
    gam = a * gam + za;
  }
}

}  // namespace fsq
