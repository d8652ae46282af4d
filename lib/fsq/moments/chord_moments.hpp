// Moments of a radial kernel along a horizontal chord of its support disc (local coordinates):
//
//   I_i(eta) = int_{-c}^{c} xi^i K(sqrt(xi^2 + eta^2)) d(xi),   c = sqrt(delta^2 - eta^2),
//
// for K = W or W'/r and even i (odd i vanish by symmetry and are returned as 0). They are the
// inner integrals of Cartesian strips: the free-surface piece of d Omega* is the chord at
// eta = d, and every integral whose weight depends on eta only (the cap of Omega*, and the
// 1/Gamma(x*) factor of the C and D forms) is an outer 1-D integral of them.
//
// Gaussian: closed form, e^{-eta^2/h^2} h^{i+1} gamma((i+1)/2, c^2/h^2) (the kernel is separable
// in xi and eta), summed as a positive series that needs no transcendental function (see the
// .cpp). Polynomial kernels: closed form piece by piece (powers of r integrated along the chord:
// binomial sums and an asinh recurrence), and adaptive Gauss-Kronrod near the top of the disc,
// where the kernel is a small difference of its monomials.
#pragma once

#include <limits>

#include "fsq/kernels/kernel.hpp"

namespace fsq {

/// Highest chord-moment index supported.
inline constexpr int kMaxChordOrder = 24;

/// value[i], error[i] for i = 0..i_max; c must be sqrt(delta^2 - eta^2) computed accurately by
/// the caller (e.g. as sqrt((delta - eta)(delta + eta))). Returns the integrand evaluations used.
int chord_moments(const AnyKernel& kernel, RadialWeight weight, double eta, double c, int i_max,
                  double* value, double* error);

/// Bounds on the relative rounding errors of gaussian_chord_moments' entries I_{2q}: w[q] for W,
/// dw[q] for W'/r, q <= i_max / 2 (the others are not written: no initialisation on the hot path).
struct GaussianChordBounds {
  double w[kMaxChordOrder / 2 + 1], dw[kMaxChordOrder / 2 + 1];
};

/// The errors of the chord's inputs as the caller formed them: eta absolute, c relative (the
/// default: eta exact, c = sqrt(delta^2 - eta^2) to 2 ulps).
struct ChordInputErrors {
  double eta = 0.0, c = 2 * std::numeric_limits<double>::epsilon();
};

/// The Gaussian's chord moments of W (i <= i_max_value) and W'/r (i <= i_max_gradient) from one
/// shared series; a negative order skips that table. With bounds, each entry's relative rounding
/// bound: ~(8 + 1.5 (eta/h)^2) eps where the chord is long (c^2 > (i_max/2 + 2.5) h^2), the
/// series' (a few ulps per order of its mean term, and b^2 eps from e^{-b^2}) on short ones.
void gaussian_chord_moments(const GaussianKernel& k, double eta, double c, int i_max_value,
                            int i_max_gradient, double* value_w, double* value_dw,
                            GaussianChordBounds* bounds = nullptr, ChordInputErrors inputs = {});

/// The polynomial kernels' chord moments by adaptive Gauss-Kronrod (used near the top of the disc,
/// and as the cross-check of their closed form in the tests).
int polynomial_chord_adaptive(const PiecewisePolynomialKernel& k, RadialWeight weight, double eta,
                              double c, int i_max, double* value, double* error);

/// As chord_moments, but accurate only relative to the scale of the whole chord's integral
/// (enough inside an outer integral): the polynomial kernels use their closed form at every height.
int chord_moments_absolute(const AnyKernel& kernel, RadialWeight weight, double eta, double c,
                           int i_max, double* value, double* error);

template <RadialKernel K>
int chord_moments(const K& kernel, RadialWeight weight, double eta, double c, int i_max,
                  double* value, double* error);

}  // namespace fsq
