// What every radial kernel's moments are written in: the weight a moment integrates, its
// highest order, and small integer powers.
#pragma once

namespace fsq {

/// x^n for small integer n >= 0 by repeated squaring (std::pow is far slower in hot loops).
inline double ipow(double x, int n) {
  double r = 1.0;
  for (; n > 0; n >>= 1, x *= x)
    if (n & 1) r *= x;
  return r;
}

/// Which radial function a moment integrates: W itself, or W'(r)/r (gradient kernels).
enum class RadialWeight { value, gradient };

/// Highest radial moment order n that radial_moments() supports.
inline constexpr int kMaxRadialOrder = 24;

}  // namespace fsq
