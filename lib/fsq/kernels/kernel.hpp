// Radial SPH kernels in two dimensions, with closed-form radial moments.
//
// Every kernel is W(r) = C w(r/h) on r < support(), zero beyond, where the normalisation C is
// derived from the zeroth moment (2 pi int_0^delta r w(r/h) dr = 1/C), never typed in.
//
//   GaussianKernel     the truncated renormalised Gaussian of Colagrossi et al. (2009), eq. (B1),
//                      support delta = b h (fsq default b = 3);
//   WendlandC2Kernel   Wendland's C2 function, support 2h;
//   CubicSplineKernel  the cubic B-spline (Monaghan & Lattanzio 1985), support 2h.
//
// Radial moments (the only place a kernel enters a polynomial-field integral):
//   radial_moments(weight, rho1, rho2, n_max, out)   out[n] = int_{rho1}^{rho2} r^{n+1} K(r) dr,
// with K = W (RadialWeight::value) or K = W'(r)/r (RadialWeight::gradient), n = 0..n_max.
// Gaussian: lower incomplete gamma functions; polynomial kernels: Gauss-Legendre of degree
// 2*20-1, exact for their polynomial pieces (it evaluates the closed form without the
// cancellation of differencing antiderivatives).
#pragma once

#include <array>
#include <span>
#include <string>
#include <variant>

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

/// A kernel made of polynomial pieces in q = r/h: W = C w_k(q) for q in [q_k, q_{k+1}).
class PiecewisePolynomialKernel {
 public:
  static constexpr int kMaxPieces = 2;
  static constexpr int kMaxDegree = 6;
  using Coefficients = std::array<double, kMaxDegree + 1>;  ///< ascending powers

  double h() const { return h_; }
  double support() const { return delta_; }
  double normalisation() const { return c_; }
  double W(double r) const;
  double dW(double r) const;
  double dW_over_r(double r) const;
  double W_gap(double r, double gap) const;  ///< as GaussianKernel::W_gap
  /// As GaussianKernel's: the Gauss rules' sums over polynomial pieces (at most 5.5 eps measured
  /// against float128, tests/unit/kernels/radial_rounding.test.cpp).
  double tail_rounding() const;
  double inner_rounding() const { return tail_rounding(); }
  double dW_over_r_gap(double r, double gap) const;
  std::span<const double> breakpoints() const { return {breaks_.data() + 1, size_t(pieces_ - 1)}; }
  void radial_moments(RadialWeight weight, double rho1, double rho2, int n_max, double* out) const;
  void radial_moments_to_edge(RadialWeight weight, double gap, int n_max, double* out) const;
  void radial_tails(double gap, int n_value, int n_gradient, double* value,
                    double* gradient) const {
    if (n_value >= 0) radial_moments_to_edge(RadialWeight::value, gap, n_value, value);
    if (n_gradient >= 0) radial_moments_to_edge(RadialWeight::gradient, gap, n_gradient, gradient);
  }
  /// The pieces as polynomials in r: K(r) = sum_{m=-1}^{kMaxDegree} coeff[m+1] r^m on the k-th
  /// radial interval [breakpoint k, breakpoint k+1], K = W or W'/r (W'/r of the cubic spline's
  /// outer piece has an r^-1 term). radial_break(k): the k-th end, 0 .. pieces().
  std::array<double, kMaxDegree + 2> radial_polynomial(RadialWeight weight, int k) const;
  int pieces() const { return pieces_; }
  double radial_break(int k) const { return breaks_[k]; }

 protected:
  /// breaks in q: q_0 = 0 < q_1 < ... < q_pieces = support/h; w[k] in ascending powers of q.
  PiecewisePolynomialKernel(double h, int pieces, std::array<double, kMaxPieces + 1> q_breaks,
                            std::array<Coefficients, kMaxPieces> w);

 private:
  int piece(double q) const;
  double w(int k, double q) const;
  double w_prime(int k, double q) const;
  /// w and w' on the last piece from t = q - q_max given accurately (t <= 0).
  double w_last(double t) const;
  double w_prime_last(double t) const;
  /// w'(q)/q on piece k; exact division of the polynomial when w'(0) = 0 on the first piece.
  double w_prime_over_q(int k, double q) const;

  double h_, delta_, c_;
  int pieces_;
  std::array<double, kMaxPieces + 1> q_breaks_;
  std::array<double, kMaxPieces + 1> breaks_;  ///< the same in r
  /// Each piece twice: in powers of (q - q_k) and of (q - q_{k+1}); a value is evaluated in the
  /// expansion about the nearer end, so that w stays accurate where it vanishes at the support
  /// edge ((2 - q)^3 / 4 near q = 2 would otherwise be a difference of O(1) terms).
  std::array<Coefficients, kMaxPieces> left_, right_, about_zero_;
};

/// Wendland C2 in 2-D, support 2h: w(q) = (1 - q/2)^4 (2q + 1); C = 7/(4 pi h^2) (derived).
class WendlandC2Kernel : public PiecewisePolynomialKernel {
 public:
  explicit WendlandC2Kernel(double h);
  std::string name() const { return "wendland_c2"; }
};

/// Cubic B-spline in 2-D, support 2h: w = 1 - 3/2 q^2 + 3/4 q^3 (q < 1), (2 - q)^3 / 4 (q < 2);
/// C = 10/(7 pi h^2) (derived).
class CubicSplineKernel : public PiecewisePolynomialKernel {
 public:
  explicit CubicSplineKernel(double h);
  std::string name() const { return "cubic_spline"; }
};

/// A kernel chosen at run time (from a scene); numerics are templated on the concrete type.
using AnyKernel = std::variant<GaussianKernel, WendlandC2Kernel, CubicSplineKernel>;

/// Builds a kernel from its scene name: "gaussian" (uses b), "wendland_c2", "cubic_spline".
/// Throws std::invalid_argument naming the problem.
AnyKernel make_kernel(const std::string& type, double h, double b = 3.0);

/// What every kernel offers; the quadrature code is written against this.
template <class K>
concept RadialKernel = requires(const K& k, double r, double* out) {
  { k.h() } -> std::convertible_to<double>;
  { k.support() } -> std::convertible_to<double>;
  { k.W(r) } -> std::convertible_to<double>;
  { k.dW(r) } -> std::convertible_to<double>;
  { k.dW_over_r(r) } -> std::convertible_to<double>;
  { k.breakpoints() } -> std::convertible_to<std::span<const double>>;
  k.radial_moments(RadialWeight::value, r, r, 0, out);
  k.radial_moments_to_edge(RadialWeight::value, r, 0, out);
  { k.W_gap(r, r) } -> std::convertible_to<double>;
  { k.tail_rounding() } -> std::convertible_to<double>;
  { k.inner_rounding() } -> std::convertible_to<double>;
};

}  // namespace fsq
