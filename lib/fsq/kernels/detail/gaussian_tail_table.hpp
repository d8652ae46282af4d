// The Gaussian's radial tails as piecewise Chebyshev series in the gap, built once per kernel and
// orders: the cone decomposition's integrand (support_moments.hpp) needs, at every node,
//
//   Rbar^W_n(g) = int_{delta-g}^{delta} r^{n+1} W(r) dr,  Rbar^dW_n(g) = the same with W'(r)/r,
//
// n = 0..n_W and 0..n_dW, which GaussianKernel::radial_tails forms from incomplete-gamma ladders
// or a 10-20 node expm1 rule, dear at every node. W vanishes linearly at the support edge, so that
// F^W_n = Rbar^W_n / g^2 and F^dW_n = Rbar^dW_n / g are entire and of one sign on [0, delta];
// each varies like e^{g (2 delta - g)/h^2}, by e^{b^2} over the range. On P equal panels of the
// gap (the exponent moving by at most ~1.5 across one) a Chebyshev series of degree D represents
// them to a relative accuracy near eps. Evaluation: T_m(t) by doubling (a dependency chain of
// log2 D steps; Clenshaw's chain of D steps is latency-bound), then sum_m c_m T_m
// for all functions at once (vectorised over them), ~D (n_W + n_dW + 2) multiply-adds: a few
// times less than the ladders.
//
// Construction and error (relative to the tail itself): the tails at D Chebyshev points per
// panel in long double (exact(): a Gauss-Legendre sum of the kernel's own W accumulated from the
// edge, ~1e-18 relative, more accurate than radial_tails' ~5e-15), the coefficients by the
// discrete cosine sums, then compared with the same at 2 D check points between the nodes per
// panel; D = 16, 24, 32, 40 until the largest relative deviation is within 4 eps.
// relative_error(): twice the largest relative deviation, plus twice the top quarter of the
// coefficients (truncation), 8 eps of their sum (the sum's rounding) and eps sum m^2 |c_m| (T_m's
// own: doubling multiplies an error by at most 4 a step), each over the function's
// smallest size on the panel. A table whose bound stays above 1e-15 is not used (ok() false).
//
// With `weight`, the table also holds F^S = W(delta - g) / g (entire, of one sign), so that the
// surface moments' W at a node comes with the tails instead of from its own expm1; its values
// are those of W_gap in long double, and the same construction and bound cover it.
#pragma once

#include <vector>

#include "fsq/kernels/kernel.hpp"

namespace fsq {

class GaussianTailTable {
 public:
  GaussianTailTable(const GaussianKernel& k, int n_value, int n_gradient, bool weight = false);
  bool ok() const { return ok_; }
  bool matches(const GaussianKernel& k, int n_value, int n_gradient, bool weight = false) const {
    return k.h() == h_ && k.b() == b_ && k.support() == delta_ && n_value == n_value_ &&
           n_gradient == n_gradient_ && weight == weight_;
  }
  bool has_weight() const { return weight_; }
  double relative_error() const { return relative_error_; }
  int degree() const { return degree_; }
  int panels() const { return panels_; }
  /// As GaussianKernel::radial_tails(gap, n_value, n_gradient, value, gradient).
  /// With a weight table (has_weight()) and weight != nullptr, also *weight = W_gap(delta - gap,
  /// gap).
  void tails(double gap, double* value, double* gradient, double* weight = nullptr) const;

  /// The table of this kernel and orders (built on first use; one cache per thread).
  static const GaussianTailTable& of(const GaussianKernel& k, int n_value, int n_gradient,
                                     bool weight = false);

 private:
  /// The scaled functions [F^W_0..n_W | F^dW_0..n_dW | F^S] at every gap of gs, one row per gap.
  std::vector<long double> exact(const GaussianKernel& k, std::vector<double> gs) const;
  double h_, b_, delta_;
  int n_value_, n_gradient_;
  bool weight_;
  int functions_;
  int panels_ = 0, degree_ = 0;
  double width_ = 0.0, inv_width_ = 0.0;
  std::vector<double> coef_;  ///< [panel][term][function]
  double relative_error_ = 0.0;
  bool ok_ = false;
};

}  // namespace fsq
