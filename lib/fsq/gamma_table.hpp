// Gamma(x*) for a flat free surface as a function of depth D, tabulated once per scene for the
// C and D forms (eqs. 39-44), whose integrands contain 1/Gamma(x*) at every quadrature point.
//
// Near D = delta, 1 - Gamma behaves like (delta - D)^{k + 3/2} (k the order to which W vanishes
// at the support edge: 1 for the Gaussian, 4 Wendland C2, 3 cubic spline), so a polynomial in D
// converges slowly; in t = sqrt(D_right - D) it is analytic (PAPER_NOTES §6). The table is a
// Chebyshev series (GSL gsl_cheb) of 1 - Gamma in t on each panel between the kernel's
// breakpoints (the cubic spline's q = 1 makes Gamma non-smooth at D = h).
//
// error() bounds |interpolant - Gamma| over [0, delta]: twice the largest deviation from direct
// evaluation at 2 x order check points between the nodes, plus 4 eps. (The direct Gamma values
// are themselves checked against the float128 reference in the tests; the table is checked
// against direct evaluation at other random depths.)
#pragma once

#include <memory>
#include <vector>

#include "fsq/kernel.hpp"

namespace fsq {

class FlatGammaTable {
 public:
  explicit FlatGammaTable(const AnyKernel& kernel, int order = 48);
  ~FlatGammaTable();
  FlatGammaTable(FlatGammaTable&&) noexcept;
  FlatGammaTable& operator=(FlatGammaTable&&) noexcept;

  /// 1 - Gamma at depth D >= 0 (0 for D >= delta).
  double complement(double depth) const;
  double gamma(double depth) const { return 1.0 - complement(depth); }
  double error() const { return error_; }
  double support() const { return delta_; }
  /// Depths where Gamma is not smooth (panel ends), excluding 0 and delta.
  const std::vector<double>& breakpoints() const { return inner_breaks_; }
  int samples() const { return samples_; }

 private:
  struct Panel;
  std::vector<Panel> panels_;
  std::vector<double> inner_breaks_;
  double delta_ = 0.0, error_ = 0.0;
  int samples_ = 0;
};

}  // namespace fsq
