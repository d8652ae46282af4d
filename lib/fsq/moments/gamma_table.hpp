// Gamma(x*) as a function of the depth D alone (the distance into the fluid from the free
// surface), tabulated once per scene for the C and D forms (eqs. 39-44), whose integrands contain
// 1/Gamma(x*) at every quadrature point. Gamma depends on D only for a flat surface (the default
// constructor: flat_moments) and a disc (a drop or a cavity: by rotational symmetry; the caller
// passes Gamma at depth D, e.g. from support_moments).
//
// Near D = delta, 1 - Gamma behaves like (delta - D)^{k + 3/2} (k the order to which W vanishes
// at the support edge: 1 for the Gaussian, 4 Wendland C2, 3 cubic spline), so a polynomial in D
// converges slowly; in t = sqrt(D_right - D) it is analytic (docs/method.md). The table is a
// Chebyshev series (GSL gsl_cheb) of 1 - Gamma in t on each panel between the kernel's
// breakpoints (the cubic spline's q = 1 makes Gamma non-smooth at D = h).
//
// A disc smaller than the support (radius R < delta) has more such depths: where the support
// circle (or a breakpoint's circle) of x* contains the whole drop or cavity. There 1 - Gamma has
// its half-integer power on the deeper side, so the table built with extra breakpoints maps every
// panel [a, b] by D = a + (b - a)(1 - cos u)/2 (a Chebyshev series in u), which makes such powers
// analytic at both ends; its depths end at depth_end (R for a drop: its centre).
//
// error() bounds |interpolant - samples| over [0, delta]: twice the largest deviation from direct
// evaluation at 2 x order check points between the nodes, plus 4 eps; relative_error() is the
// samples' own largest error estimate relative to 1 - Gamma. (The direct Gamma values
// are themselves checked against the float128 reference in the tests; the table is checked
// against direct evaluation at other random depths.)
//
// The flat surface's table is relative instead (relative() true, error() 0): 1 - Gamma =
// (t / t_max)^m exp(S(t)) on the panel that ends at delta (m = 2k + 3, the power above) and
// exp(S(t)) on the others, S a Chebyshev series of the logarithm of samples that are accurate
// relative to 1 - Gamma (flat_gamma_complement). Its error is then relative at every depth,
// ~1e-15 where 1 - Gamma is 1e-300 as where it is 1/2, which an absolute bound cannot be: the
// samples' rounding near D = 0 (~1e-16 absolute) spreads through any interpolant over the whole
// panel, and near D = delta 1 - Gamma is far below it. The Gaussian's panels are at most 1.5 h
// deep: log(1 - Gamma) ~ -(D/h)^2 has complex singularities (zeros of 1 - Gamma) ~2h off the
// real axis, so wider panels converge slowly for large b, and a narrower S rounds less.
#pragma once

#include <functional>
#include <memory>
#include <vector>

#include "fsq/kernels/kernel.hpp"

namespace fsq {

class GammaTable {
 public:
  /// What the series holds: 1 - Gamma (accurate where Gamma nears 1), or Gamma itself (accurate
  /// where Gamma is small everywhere: a drop much smaller than the support, where phi = 1/Gamma -
  /// 1 needs Gamma's own digits).
  enum class Stored { complement, gamma };
  /// Gamma at depth D in [0, delta] and its error estimate.
  using DepthGamma = std::function<std::pair<double, double>(double depth)>;
  /// The flat free surface (Gamma from the closed forms of flat_moments).
  explicit GammaTable(const AnyKernel& kernel, int order = 32);
  /// A surface where Gamma depends on the depth only; gamma_at_depth is sampled at the nodes.
  GammaTable(const AnyKernel& kernel, DepthGamma gamma_at_depth, int order = 48);
  /// The same with extra depths where Gamma is not smooth, over [0, depth_end] (depth_end <= delta;
  /// complement() clamps deeper depths to it): every panel by the cosine map (see above).
  GammaTable(const AnyKernel& kernel, DepthGamma gamma_at_depth,
             const std::vector<double>& extra_breaks, double depth_end, int order = 48,
             Stored stored = Stored::complement);
  ~GammaTable();
  GammaTable(GammaTable&&) noexcept;
  GammaTable& operator=(GammaTable&&) noexcept;

  /// 1 - Gamma at depth D >= 0 (0 for D >= delta; D clamped to [0, depth_end]).
  double complement(double depth) const;
  /// The same with, for a relative table, bounds at D: *relative >= |table - (1 - Gamma)| /
  /// (1 - Gamma), and *log_slope >= |d ln(1 - Gamma) / dD| (what an error in D does to it).
  double complement(double depth, double* relative, double* log_slope) const;
  /// Whether the bounds are relative (the flat surface's table) rather than error() +
  /// relative_error() (1 - Gamma).
  bool relative() const { return relative_; }
  /// Gamma at depth D >= 0 (1 for D >= delta).
  double gamma(double depth) const;
  /// phi = 1/Gamma - 1 at depth D >= 0 from one evaluation, with the stored value's digits
  /// (1 - Gamma over Gamma either way).
  double phi(double depth) const;
  /// |interpolant - Gamma| <= error() + relative_error() (1 - Gamma): the interpolation's bound
  /// (absolute) and the samples' own error estimates (relative to 1 - Gamma; folded into error()
  /// when the table stores Gamma).
  double error() const { return error_; }
  double relative_error() const { return relative_error_; }
  double support() const { return delta_; }
  /// Depths where Gamma is not smooth (panel ends), excluding 0 and delta.
  const std::vector<double>& breakpoints() const { return inner_breaks_; }
  int samples() const { return samples_; }

 private:
  struct Panel;
  std::vector<Panel> panels_;
  std::vector<double> inner_breaks_;
  void build(const AnyKernel& kernel, const DepthGamma& gamma_at_depth,
             const std::vector<double>& extra_breaks, bool cosine_map, int order);
  double stored_value(double depth) const;
  void set_breaks(const AnyKernel& kernel, const std::vector<double>& extra_breaks);
  std::vector<double> panel_ends(const AnyKernel& kernel) const;
  void build_relative(const AnyKernel& kernel, int order);
  void fit_log_panel(const AnyKernel& kernel, Panel& panel, int order);
  double delta_ = 0.0, depth_end_ = 0.0, error_ = 0.0, relative_error_ = 0.0;
  int samples_ = 0;
  bool relative_ = false;
  Stored stored_ = Stored::complement;
};

/// The flat surface's table: a GammaTable made by its default constructor.
using FlatGammaTable = GammaTable;

}  // namespace fsq
