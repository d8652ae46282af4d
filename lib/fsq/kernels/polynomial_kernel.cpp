#include "fsq/kernels/polynomial_kernel.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "fsq/kernels/detail/radial_rules.hpp"

namespace fsq {
namespace {

using detail::check_positive_finite;
using detail::for_each_gauss20_node;
using detail::kEdgeFormSpan;
using std::numbers::pi;
constexpr int kMaxDegree = PiecewisePolynomialKernel::kMaxDegree;

/// Coefficients of p(q) = sum c_m q^m re-expanded in powers of (q - q0), by repeated synthetic
/// division in binary128: exact for the kernels' dyadic coefficients and breaks (113 bits hold
/// every partial sum), then rounded once.
template <class Expansion>
Expansion taylor_shift(const PiecewisePolynomialKernel::Coefficients& c, double q0) {
  __extension__ using Quad = __float128;
  Quad s[kMaxDegree + 1];
  for (int m = 0; m <= kMaxDegree; ++m) s[m] = c[m];
  for (int i = 0; i < kMaxDegree; ++i)
    for (int m = kMaxDegree - 1; m >= i; --m) s[m] += Quad(q0) * s[m + 1];
  Expansion out{};
  for (int m = 0; m <= kMaxDegree; ++m) out[m] = static_cast<typename Expansion::value_type>(s[m]);
  return out;
}

/// sum c_m t^m and its derivative in t, by Horner's rule in long double, rounded once.
template <class Expansion>
double horner(const Expansion& c, int degree, double t) {
  long double s = 0.0L;
  for (int m = degree; m >= 0; --m) s = s * t + c[m];
  return static_cast<double>(s);
}
template <class Expansion>
double horner_derivative(const Expansion& c, int degree, double t) {
  long double s = 0.0L;
  for (int m = degree; m >= 1; --m) s = s * t + m * c[m];
  return static_cast<double>(s);
}

int highest_degree(const PiecewisePolynomialKernel::Coefficients& c) {
  int d = kMaxDegree;
  while (d > 0 && c[d] == 0.0) --d;
  return d;
}

}  // namespace

PiecewisePolynomialKernel::PiecewisePolynomialKernel(const char* name, double h, int pieces,
                                                     std::array<double, kMaxPieces + 1> q_breaks,
                                                     std::array<Coefficients, kMaxPieces> w,
                                                     double scale)
    : name_(name), h_(h), scale_(scale), pieces_(pieces), q_breaks_(q_breaks) {
  check_positive_finite(h, "kernel h");
  for (int k = 0; k < pieces_; ++k) {
    left_[k] = taylor_shift<Expansion>(w[k], q_breaks_[k]);
    right_[k] = taylor_shift<Expansion>(w[k], q_breaks_[k + 1]);
    about_zero_[k] = w[k];
    degree_ = std::max(degree_, highest_degree(w[k]));
  }
  while (edge_order_ < kMaxDegree && right_[pieces_ - 1][edge_order_] == 0.0L) ++edge_order_;
  for (int k = 0; k <= pieces_; ++k) breaks_[k] = q_breaks_[k] * h_;
  delta_ = breaks_[pieces_];
  // Normalisation from the zeroth moment, 2 pi int q w(q) dq, by a rule exact for the pieces.
  double m0 = 0.0;
  for (int k = 0; k < pieces_; ++k) {
    for_each_gauss20_node(q_breaks_[k], q_breaks_[k + 1],
                          [&](double q, double wt) { m0 += wt * q * this->w(k, q); });
  }
  c_ = 1.0 / (2.0 * pi * h_ * h_ * m0);
}

int PiecewisePolynomialKernel::piece(double q) const {
  int k = 0;
  while (k + 1 < pieces_ && q >= q_breaks_[k + 1]) ++k;
  return k;
}

double PiecewisePolynomialKernel::w(int k, double q) const {
  const bool left = q - q_breaks_[k] <= q_breaks_[k + 1] - q;
  return horner(left ? left_[k] : right_[k], degree_, q - (left ? q_breaks_[k] : q_breaks_[k + 1]));
}

double PiecewisePolynomialKernel::w_prime(int k, double q) const {
  const bool left = q - q_breaks_[k] <= q_breaks_[k + 1] - q;
  return horner_derivative(left ? left_[k] : right_[k], degree_,
                           q - (left ? q_breaks_[k] : q_breaks_[k + 1]));
}

double PiecewisePolynomialKernel::w_prime_over_q(int k, double q) const {
  if (k == 0 && q <= 0.5 * q_breaks_[1]) {
    // w'(0) = 0 for a kernel smooth at the origin: divide the expansion about 0 exactly.
    long double s = 0.0L;
    for (int m = degree_; m >= 2; --m) s = s * q + m * left_[k][m];
    return static_cast<double>(s);
  }
  return w_prime(k, q) / q;
}

double PiecewisePolynomialKernel::w_last(double t) const {
  return horner(right_[pieces_ - 1], degree_, t);
}

double PiecewisePolynomialKernel::w_prime_last(double t) const {
  return horner_derivative(right_[pieces_ - 1], degree_, t);
}

std::array<double, PiecewisePolynomialKernel::kMaxDegree + 2>
PiecewisePolynomialKernel::radial_polynomial(RadialWeight weight, int k) const {
  std::array<double, kMaxDegree + 2> c{};  // c[m + 1] multiplies r^m
  const auto& w = about_zero_[k];
  for (int m = 0; m <= degree_; ++m) {
    if (weight == RadialWeight::value) {
      c[m + 1] = c_ * w[m] / ipow(h_, m);  // C w_m (r/h)^m
    } else if (m >= 1) {
      // W'/r = C w'(q) / (q h^2) = C sum m w_m q^{m-2} / h^2 = sum C m w_m r^{m-2} / h^m
      c[m - 1] = c_ * m * w[m] / ipow(h_, m);
    }
  }
  return c;
}

double PiecewisePolynomialKernel::W_gap(double r, double gap) const {
  if (!(gap > 0)) return 0.0;
  if (r < breaks_[pieces_ - 1] || r <= kEdgeFormSpan * delta_) return W(r);
  return c_ * w_last(-gap / h_);
}

double PiecewisePolynomialKernel::dW_over_r_gap(double r, double gap) const {
  if (!(gap > 0)) return 0.0;
  if (r < breaks_[pieces_ - 1] || r <= kEdgeFormSpan * delta_) return dW_over_r(r);
  return c_ * w_prime_last(-gap / h_) / (h_ * r);
}

void PiecewisePolynomialKernel::radial_moments_to_edge(RadialWeight weight, double gap, int n_max,
                                                       double* out) const {
  gap = std::min(gap, delta_);
  const double last =
      delta_ - std::max(breaks_[pieces_ - 1], kEdgeFormSpan * delta_);  // gap-coordinate span
  for (int n = 0; n <= n_max; ++n) out[n] = 0.0;
  if (!(gap > 0)) return;
  // Part in the last piece near the edge, with nodes placed by their distance g to the edge.
  const double g_end = std::min(gap, last);
  for_each_gauss20_node(0.0, g_end, [&](double g, double wt) {
    const double r = delta_ - g;
    const double kr = weight == RadialWeight::value ? W_gap(r, g) : dW_over_r_gap(r, g);
    double term = wt * r * kr;
    for (int n = 0; n <= n_max; ++n, term *= r) out[n] += term;
  });
  if (gap > last) {
    double rest[kMaxRadialOrder + 1];
    radial_moments(weight, delta_ - gap, delta_ - last, n_max, rest);
    for (int n = 0; n <= n_max; ++n) out[n] += rest[n];
  }
}

double PiecewisePolynomialKernel::W(double r) const {
  if (!(r < delta_)) return 0.0;
  const double q = r / h_;
  return c_ * w(piece(q), q);
}

double PiecewisePolynomialKernel::dW(double r) const {
  if (!(r < delta_)) return 0.0;
  const double q = r / h_;
  return c_ * w_prime(piece(q), q) / h_;
}

double PiecewisePolynomialKernel::dW_over_r(double r) const {
  if (!(r < delta_)) return 0.0;
  const double q = r / h_;
  return c_ * w_prime_over_q(piece(q), q) / (h_ * h_);
}

double PiecewisePolynomialKernel::tail_rounding() const {
  return 8 * std::numeric_limits<double>::epsilon();
}

void PiecewisePolynomialKernel::radial_moments(RadialWeight weight, double rho1, double rho2,
                                               int n_max, double* out) const {
  rho2 = std::min(rho2, delta_);
  rho1 = std::max(rho1, 0.0);
  for (int n = 0; n <= n_max; ++n) out[n] = 0.0;
  for (int k = 0; k < pieces_; ++k) {
    const double a = std::max(rho1, breaks_[k]), b = std::min(rho2, breaks_[k + 1]);
    if (!(a < b)) continue;
    // r^{n+1} K(r) is a polynomial of degree <= n + 1 + kMaxDegree <= 39 on the piece (for the
    // gradient weight r^{n+1} w'(q)/q = r^n w'(q) h): the 20-point rule is exact.
    for_each_gauss20_node(a, b, [&](double r, double wt) {
      const double q = r / h_;
      const double kr =
          weight == RadialWeight::value ? c_ * w(k, q) : c_ * w_prime_over_q(k, q) / (h_ * h_);
      double term = wt * r * kr;
      for (int n = 0; n <= n_max; ++n, term *= r) out[n] += term;
    });
  }
}

static_assert(kMaxRadialOrder + 1 + PiecewisePolynomialKernel::kMaxDegree <= 39,
              "the 20-point rule must stay exact for every radial moment");

}  // namespace fsq
