#pragma once

#include <string>
#include <vector>

namespace fsq {

// A bivariate polynomial p(x, y) = sum c_ij x^i y^j with double coefficients.
//
// Coefficients are stored densely by total degree s = i + j, up to the degree of the
// polynomial, so two equal polynomials always have identical storage (trailing zero rows
// are trimmed after every operation). Operations only add, subtract and multiply the
// coefficients; no division or transcendental function is involved.
class Polynomial2 {
 public:
  Polynomial2() = default;  // the zero polynomial
  static Polynomial2 constant(double c);
  static Polynomial2 x();
  static Polynomial2 y();

  // Total degree max(i + j) over nonzero c_ij; -1 for the zero polynomial.
  int degree() const { return degree_; }
  // c_ij; 0 for any (i, j) that is not stored, including negative indices.
  double coeff(int i, int j) const;
  // Sets c_ij; throws std::out_of_range if i or j is negative.
  void set_coeff(int i, int j, double c);
  // True if no coefficient is infinite or NaN.
  bool is_finite() const;

  // Horner in y inside Horner in x.
  double operator()(double x, double y) const;

  Polynomial2 dx() const;
  Polynomial2 dy() const;
  // q(xi, eta) = p(x0 + xi, y0 + eta), by a Taylor shift in x and then in y.
  Polynomial2 shifted(double x0, double y0) const;
  // r(t) = p(t, y0), returned as a polynomial in x only (coefficients coeff(i, 0)).
  Polynomial2 restricted_y(double y0) const;
  // sum |c_ij| radius^(i+j): an upper bound of |p| on the disc |(x, y)| <= radius (evaluated
  // in floating point, so within a relative (degree + 1) eps of the exact sum).
  // Throws std::invalid_argument unless radius >= 0.
  double abs_bound(double radius) const;
  // p^n by repeated squaring, with p^0 = 1 (also for p = 0); throws std::invalid_argument if n < 0.
  Polynomial2 pow(int n) const;

  friend Polynomial2 operator+(const Polynomial2& a, const Polynomial2& b);
  friend Polynomial2 operator-(const Polynomial2& a, const Polynomial2& b);
  friend Polynomial2 operator*(const Polynomial2& a, const Polynomial2& b);
  friend Polynomial2 operator-(const Polynomial2& a);
  friend Polynomial2 operator*(double s, const Polynomial2& a);
  friend Polynomial2 operator*(const Polynomial2& a, double s) { return s * a; }

  // Same coefficients (compared with ==, so 0.0 == -0.0 and NaN != NaN).
  bool operator==(const Polynomial2& other) const = default;

  // Terms by increasing total degree, then decreasing power of x, e.g. "-y - x*y - y^2";
  // "0" for the zero polynomial. Coefficients are printed in the shortest form that reads
  // back exactly, so parse_polynomial(p.to_string()) == p whenever the coefficients are
  // finite and p is within the parser's limits (degree, text length).
  std::string to_string() const;

 private:
  static Polynomial2 with_degree(int degree);  // all coefficients zero, storage for `degree`
  void trim();                                 // restores the invariant below

  int degree_ = -1;
  // c_ij for i + j <= degree_, in rows of total degree 0, 1, 2, ..., each row by increasing j
  // (see index() in polynomial.cpp). The row of total degree degree_ has a nonzero entry.
  std::vector<double> coeffs_;
};

}  // namespace fsq
