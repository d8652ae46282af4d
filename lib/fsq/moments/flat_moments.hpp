// Moments of a radial kernel over the truncated support Omega_* = B_delta(x) ∩ Omega for a flat
// free surface (y = 0, fluid y <= 0), in local coordinates xi = x* - x, eta = y* - y:
//
//   W-moments     mu^W_ij  = int_{Omega*} xi^i eta^j W(r) dA
//   dW-moments    mu^dW_ij = int_{Omega*} xi^i eta^j W'(r)/r dA      (grad W = -W'(r)/r (xi, eta))
//   chord moments sigma_i  = int_{-a}^{a} t^i W(sqrt(t^2 + d^2)) dt  (the free-surface piece of
//                            d Omega*, at eta = d, a = sqrt(delta^2 - d^2); n* = (0, 1) there)
//
// Every polynomial-field operator of the paper is a finite combination of these.
//
// Method: Omega* is the full disc minus the cap {eta > d}. The full-disc moments are closed forms
// (angular beta integrals times radial moments). Subtracting the cap rather than summing its
// complement keeps the result accurate when the support barely touches the surface (d -> delta),
// where the cap is the small part. The cap is a 1-D integral of closed forms:
// - Gaussian (separable in xi, eta): Cartesian strips, cap_ij = int_d^delta eta^j I_i(eta),
//   with closed-form chord moments I_i (chord_moments.hpp);
// - polynomial kernels (exact radial moments): the cone decomposition from the kernel centre
//   (docs/method.md), theta in (theta0, pi - theta0), sin(theta0) = d/delta, r in (d/sin, delta):
//   cap_ij = int cos^i sin^j R_{i+j}(d/sin(theta), delta) d(theta), R_n = int r^{n+1} K dr,
//   with panels graded geometrically from theta0 (the integrand is singular at theta = 0).
// Both by adaptive Gauss-Kronrod (gauss_kronrod.hpp), whose estimate is returned per moment.
// By the xi -> -xi symmetry every odd-i moment is exactly 0 and is not computed.
#pragma once

#include <utility>
#include <vector>

#include "fsq/kernels/kernel.hpp"

namespace fsq {

/// A triangular table of moments t_ij, i + j <= order, with an error estimate per entry.
class MomentTable {
 public:
  MomentTable() = default;
  explicit MomentTable(int order);
  int order() const { return order_; }
  double value(int i, int j) const { return in_range(i, j) ? value_[index(i, j)] : 0.0; }
  double error(int i, int j) const { return in_range(i, j) ? error_[index(i, j)] : 0.0; }
  void set(int i, int j, double v, double e) {
    value_[index(i, j)] = v;
    error_[index(i, j)] = e;
  }
  bool in_range(int i, int j) const { return i >= 0 && j >= 0 && i + j <= order_; }

 private:
  int index(int i, int j) const { return i * (order_ + 1) + j; }
  int order_ = -1;
  std::vector<double> value_, error_;
};

/// What to compute: the highest total degree of each table (-1: none).
struct FlatMomentOrders {
  int W = 0;      ///< mu^W_ij, i + j <= W
  int dW = 1;     ///< mu^dW_ij, i + j <= dW
  int chord = 0;  ///< sigma_i, i <= chord
};

struct FlatMoments {
  double depth = 0.0;  ///< d = -y >= 0
  MomentTable W, dW;
  std::vector<double> chord, chord_error;  ///< sigma_i and its estimate
  int evaluations = 0;                     ///< integrand evaluations used (radial-moment sets)
  bool converged = true;
};

/// Moments for a point at depth d >= 0 below the flat surface, to relative accuracy rel_tol of
/// each moment's L1 norm. A Gaussian request for mu^W_00 alone (orders {0, -1, -1}: Gamma) is
/// answered from a Chebyshev series of the cap (flat_moments.cpp, GaussianCapTable), whose error
/// estimate is absolute (~1e-14) rather than relative to the cap.
FlatMoments flat_moments(const AnyKernel& kernel, double depth, FlatMomentOrders orders,
                         double rel_tol);
/// The same at rel_tol = 1e-14 by the adaptive rule only, never the series: what a table of
/// Gamma(depth) samples (gamma_table.cpp), whose relative error near the support edge must stay
/// relative to 1 - Gamma (a series' absolute bound would swamp it there).
FlatMoments flat_moments(const AnyKernel& kernel, double depth, FlatMomentOrders orders);

/// 1 - Gamma at depth d for the flat surface, as the cap of the support above the surface (the
/// whole disc's integral of W is 1), with its error estimate: accurate relative to 1 - Gamma
/// itself (the adaptive cap at 1e-16, a positive integrand), where 1 - (full - cap) would carry
/// the full disc's rounding, ~1e-16 absolute. 0 for d >= delta. The samples of GammaTable.
std::pair<double, double> flat_gamma_complement(const AnyKernel& kernel, double depth);

/// The Gaussian cap integrand of mu^W_00 in its quadrature variable u in [0, 1] (so that
/// Gamma = 1 - int_0^1 of it): exposed for the convergence study of the rule.
double gaussian_gamma_cap_integrand(const GaussianKernel& k, double depth, double u);

/// int_0^{2 pi} cos^i(t) sin^j(t) dt (0 unless i and j are both even).
double full_circle_trig_moment(int i, int j);

}  // namespace fsq
