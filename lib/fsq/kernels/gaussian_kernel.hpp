// The truncated renormalised Gaussian of Colagrossi et al. (2009), eq. (B1), with its radial
// moments in closed form (incomplete gamma functions).
#pragma once

#include <array>
#include <span>
#include <string>

#include "fsq/kernels/radial.hpp"

namespace fsq {

/// The truncated renormalised Gaussian, eq. (B1):
///   W = [exp(-r^2/h^2) - exp(-b^2)] / (pi h^2 [1 - (1 + b^2) exp(-b^2)]),  r < delta = b h.
class GaussianKernel {
 public:
  /// Throws std::invalid_argument for h or b not positive and finite, or b so large that
  /// exp(-b^2) underflows (b > 26).
  explicit GaussianKernel(double h, double b = 3.0);

  double h() const { return h_; }
  double b() const { return b_; }
  double support() const { return delta_; }
  double normalisation() const { return c_; }
  double tail() const { return tail_; }  ///< e^{-b^2}

  double W(double r) const;
  double dW(double r) const;         ///< dW/dr
  double dW_over_r(double r) const;  ///< (dW/dr)/r, finite at r = 0
  /// W(r) given also gap = delta - r to full relative accuracy (r itself may be rounded): near
  /// the support edge W ~ gap, and r alone would leave it with a relative error eps r / gap.
  double W_gap(double r, double gap) const;
  /// Interior radii where the kernel is not analytic: none for the Gaussian.
  std::span<const double> breakpoints() const { return {}; }
  void radial_moments(RadialWeight weight, double rho1, double rho2, int n_max, double* out) const;
  /// out[n] = int_{delta - gap}^{delta} r^{n+1} K(r) dr, accurate relative to its size for small
  /// gap.
  void radial_moments_to_edge(RadialWeight weight, double gap, int n_max, double* out) const;
  /// Both weights at once (n_value or n_gradient < 0: that one is not wanted): the nodes near
  /// the edge share one exponential.
  void radial_tails(double gap, int n_value, int n_gradient, double* value, double* gradient) const;
  /// Bounds on the relative error of radial_tails() (any gap) and of radial_moments() from 0
  /// (the direct form's R_n(rho)), n <= 6, both weights: the exponent r^2/h^2 carries a few eps
  /// into e^{-r^2/h^2}, which the tails near the edge (where their integrand is e^{-b^2}-small
  /// against its value at rho) see b^2-fold; the inner moments of a small b cancel the constant
  /// e^{-b^2} against the exponential. Measured against float128 incomplete gamma functions at
  /// 8000 gaps and b from 1 to 10 (worst: tails 1.3 b^2 eps; inner moments 26 eps at b = 1,
  /// 6.6 eps at b = 3, 18 eps at b = 10), bounded here by (8 + 1.5 b^2) eps and
  /// (8 + 20 / b^2 + 0.15 b^2) eps, and checked by tests/unit/kernels/radial_rounding.test.cpp.
  double tail_rounding() const;
  double inner_rounding() const;
  std::string name() const { return "gaussian"; }

 private:
  void gaussian_radial_moments(double rho, int n_max, double* g) const;
  void closed_form_moments(RadialWeight weight, double rho1, double rho2, int n_max,
                           double* out) const;
  double h_, b_, delta_, c_, tail_;  // tail_ = exp(-b^2)
  /// int_rho^delta r^{n+1} e^{-r^2/h^2} dr (the kernel's Gaussian part, no truncation constant)
  /// to full relative accuracy for rho <= delta - h or rho <= delta / 2 (gaussian_tails in .cpp).
  void gaussian_tails(double rho, int n_max, double* g) const;
  /// int_0^delta r^{n+1} K dr for both weights, computed once (every point needs them)
  std::array<double, kMaxRadialOrder + 1> full_value_{}, full_gradient_{};
  /// the Gaussian part's int_0^delta and int_delta^inf r^{n+1} e^{-r^2/h^2} dr
  std::array<double, kMaxRadialOrder + 1> full_gauss_{}, beyond_gauss_{};
};

}  // namespace fsq
