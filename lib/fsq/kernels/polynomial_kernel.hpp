// Kernels made of polynomial pieces in q = r/h (the B-splines, Wendland's functions, Lucy's),
// evaluated to the last bit near their support edge, where they vanish to a high order.
#pragma once

#include <array>
#include <span>
#include <string>

#include "fsq/kernels/radial.hpp"

namespace fsq {

/// A kernel made of polynomial pieces in q = r/h: W = C w_k(q) for q in [q_k, q_{k+1}); C from
/// the zeroth moment, so the pieces may carry any common factor.
class PiecewisePolynomialKernel {
 public:
  static constexpr int kMaxPieces = 3;
  static constexpr int kMaxDegree = 11;
  using Coefficients = std::array<double, kMaxDegree + 1>;  ///< ascending powers

  double h() const { return h_; }
  double support() const { return delta_; }
  /// C of W = C w(q) for the literature's w (the pieces given are `scale` times it).
  double normalisation() const { return c_ * scale_; }
  std::string name() const { return name_; }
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
  /// The pieces as polynomials in r: K(r) = sum_{m=-1}^{degree()} coeff[m+1] r^m on the k-th
  /// radial interval [breakpoint k, breakpoint k+1], K = W or W'/r (W'/r of the cubic spline's
  /// outer piece has an r^-1 term). radial_break(k): the k-th end, 0 .. pieces().
  std::array<double, kMaxDegree + 2> radial_polynomial(RadialWeight weight, int k) const;
  int pieces() const { return pieces_; }
  int degree() const { return degree_; }  ///< the highest degree of a piece
  double radial_break(int k) const { return breaks_[k]; }
  /// k of W ~ (delta - r)^k at the support edge (exact: the leading zeros of the last piece's
  /// expansion there).
  int edge_order() const { return edge_order_; }

 protected:
  /// breaks in q: q_0 = 0 < q_1 < ... < q_pieces = support/h; w[k] in ascending powers of q,
  /// dyadic rationals (then every re-expansion below is exact), `scale` times the literature's.
  PiecewisePolynomialKernel(const char* name, double h, int pieces,
                            std::array<double, kMaxPieces + 1> q_breaks,
                            std::array<Coefficients, kMaxPieces> w, double scale = 1.0);

 private:
  /// A piece re-expanded about one of its ends, in long double: a kernel of degree 11 is a
  /// difference of monomials up to 1600 times its value (Wendland C6 at q = 1), which the
  /// 64-bit significand leaves below an ulp of the double result.
  using Expansion = std::array<long double, kMaxDegree + 1>;
  int piece(double q) const;
  double w(int k, double q) const;
  double w_prime(int k, double q) const;
  /// w and w' on the last piece from t = q - q_max given accurately (t <= 0).
  double w_last(double t) const;
  double w_prime_last(double t) const;
  /// w'(q)/q on piece k; exact division of the polynomial when w'(0) = 0 on the first piece.
  double w_prime_over_q(int k, double q) const;

  const char* name_;
  double h_, delta_, c_, scale_;
  int pieces_, degree_ = 0, edge_order_ = 0;
  std::array<double, kMaxPieces + 1> q_breaks_;
  std::array<double, kMaxPieces + 1> breaks_;  ///< the same in r
  /// Each piece twice: in powers of (q - q_k) and of (q - q_{k+1}); a value is evaluated in the
  /// expansion about the nearer end, so that w stays accurate where it vanishes at the support
  /// edge ((2 - q)^3 / 4 near q = 2 would otherwise be a difference of O(1) terms).
  std::array<Expansion, kMaxPieces> left_, right_;
  std::array<Coefficients, kMaxPieces> about_zero_;
};

/// Wendland C2 in 2-D, support 2h: w(q) = (1 - q/2)^4 (2q + 1); C = 7/(4 pi h^2) (derived).
class WendlandC2Kernel : public PiecewisePolynomialKernel {
 public:
  explicit WendlandC2Kernel(double h);
};

/// Wendland C4 in 2-D, support 2h (Dehnen & Aly 2012; DualSPHysics, SPHinXsys):
/// w(q) = (1 - q/2)^6 (35/12 q^2 + 3q + 1); C = 9/(4 pi h^2) (derived).
class WendlandC4Kernel : public PiecewisePolynomialKernel {
 public:
  explicit WendlandC4Kernel(double h);
};

/// Wendland C6 in 2-D, support 2h: w(q) = (1 - q/2)^8 (4q^3 + 25/4 q^2 + 4q + 1);
/// C = 39/(14 pi h^2) (derived).
class WendlandC6Kernel : public PiecewisePolynomialKernel {
 public:
  explicit WendlandC6Kernel(double h);
};

/// Cubic B-spline in 2-D, support 2h: w = 1 - 3/2 q^2 + 3/4 q^3 (q < 1), (2 - q)^3 / 4 (q < 2);
/// C = 10/(7 pi h^2) (derived).
class CubicSplineKernel : public PiecewisePolynomialKernel {
 public:
  explicit CubicSplineKernel(double h);
};

/// Quintic B-spline in 2-D, support 3h (Morris, Fox & Zhu 1997; PySPH, SPHysics):
/// w = (3 - q)^5 - 6 (2 - q)^5 + 15 (1 - q)^5, each term where its base is positive;
/// C = 7/(478 pi h^2) (derived).
class QuinticSplineKernel : public PiecewisePolynomialKernel {
 public:
  explicit QuinticSplineKernel(double h);
};

/// Lucy's quartic in 2-D, support h (Lucy 1977; LAMMPS' SPH package, whose h is this support):
/// w = (1 + 3q) (1 - q)^3; C = 5/(pi h^2) (derived).
class LucyKernel : public PiecewisePolynomialKernel {
 public:
  explicit LucyKernel(double h);
};

}  // namespace fsq
