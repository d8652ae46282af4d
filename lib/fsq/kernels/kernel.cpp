#include "fsq/kernels/kernel.hpp"

#include <algorithm>
#include <boost/math/quadrature/gauss.hpp>
#include <boost/math/special_functions/gamma.hpp>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "fsq/kernels/detail/incomplete_gamma.hpp"

namespace fsq {
namespace {

using std::numbers::pi;
using Gauss20 = boost::math::quadrature::gauss<double, 20>;
using Gauss10 = boost::math::quadrature::gauss<double, 10>;

/// The part of the support, from its edge, where the radial moments come from the gap
/// delta - r (exact there, where r itself would cancel against delta): at most its outer half,
/// nearer the centre the forms in r lose nothing.
constexpr double kEdgeFormSpan = 0.5;

/// Calls f(r, w) for the 20 Gauss-Legendre nodes r on [a, b] with weights w (exact for degree 39).
template <class F>
void for_each_gauss20_node(double a, double b, F&& f) {
  const double mid = 0.5 * (a + b), half = 0.5 * (b - a);
  const auto& x = Gauss20::abscissa();
  const auto& w = Gauss20::weights();
  for (std::size_t i = 0; i < x.size(); ++i) {
    f(mid - half * x[i], half * w[i]);
    f(mid + half * x[i], half * w[i]);
  }
}

/// Coefficients of p(q) = sum c_m q^m re-expanded in powers of (q - q0) (exact binomial sums;
/// the kernels' coefficients are small dyadic rationals, so this is exact in double).
PiecewisePolynomialKernel::Coefficients taylor_shift(PiecewisePolynomialKernel::Coefficients c,
                                                     double q0) {
  const int n = PiecewisePolynomialKernel::kMaxDegree;
  for (int i = 0; i < n; ++i)  // repeated synthetic division (Horner's shift)
    for (int m = n - 1; m >= i; --m) c[m] += q0 * c[m + 1];
  return c;
}

/// sum c_m t^m and its derivative in t, by Horner's rule.
double horner(const PiecewisePolynomialKernel::Coefficients& c, double t) {
  double s = 0.0;
  for (int m = PiecewisePolynomialKernel::kMaxDegree; m >= 0; --m) s = s * t + c[m];
  return s;
}
double horner_derivative(const PiecewisePolynomialKernel::Coefficients& c, double t) {
  double s = 0.0;
  for (int m = PiecewisePolynomialKernel::kMaxDegree; m >= 1; --m) s = s * t + m * c[m];
  return s;
}

void check_positive_finite(double v, const char* what) {
  if (!(std::isfinite(v) && v > 0)) {
    throw std::invalid_argument(std::string(what) + " must be positive and finite, got " +
                                std::to_string(v));
  }
}

/// g[n] = int_rho^inf r^{n+1} e^{-r^2/h^2} dr = h^{n+2}/2 Gamma((n+2)/2, z), z = rho^2/h^2.
void upper_gaussian_moments(double z, double h, int n_max, double* g) {
  double even[kMaxRadialOrder / 2 + 2], odd[kMaxRadialOrder / 2 + 2];
  upper_gamma_ladder(z, 1.0, n_max / 2 + 1, even);
  upper_gamma_ladder(z, 1.5, (n_max + 1) / 2, odd);
  double hp = 0.5 * h * h;
  for (int n = 0; n <= n_max; ++n, hp *= h) g[n] = hp * (n % 2 == 0 ? even[n / 2] : odd[n / 2]);
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Gaussian, eq. (B1)

GaussianKernel::GaussianKernel(double h, double b) : h_(h), b_(b) {
  check_positive_finite(h, "kernel h");
  check_positive_finite(b, "kernel b");
  if (b > 26.0) {
    throw std::invalid_argument("kernel b = " + std::to_string(b) +
                                " is too large: exp(-b^2) underflows double precision (b <= 26)");
  }
  delta_ = b * h;
  // The kernel is eq. (B1) with the support radius delta as held in double: b h rounded. Its
  // e^{-delta^2/h^2} and normalisation use that delta, so that W vanishes exactly there and the
  // expm1 form of W agrees with e^{-r^2/h^2} - e^{-delta^2/h^2} (with e^{-b^2} and a rounded
  // delta they would differ by a factor 1 + 2 b (delta - b h)/h, ~1.7e-15 for h = 0.05, b = 3).
  const double bb = (delta_ / h) * (delta_ / h);
  tail_ = std::exp(-bb);
  // Zeroth moment: 2 pi h^2 int_0^b q (e^{-q^2} - e^{-b^2}) dq = pi h^2 P(2, b^2); P is the
  // regularised lower incomplete gamma, which avoids the cancellation in 1 - (1 + b^2) e^{-b^2}.
  c_ = 1.0 / (pi * h * h * boost::math::gamma_p(2.0, bb));
  closed_form_moments(RadialWeight::value, 0.0, delta_, kMaxRadialOrder, full_value_.data());
  closed_form_moments(RadialWeight::gradient, 0.0, delta_, kMaxRadialOrder, full_gradient_.data());
  gaussian_radial_moments(delta_, kMaxRadialOrder, full_gauss_.data());
  upper_gaussian_moments(bb, h_, kMaxRadialOrder, beyond_gauss_.data());
}

void GaussianKernel::closed_form_moments(RadialWeight weight, double rho1, double rho2, int n_max,
                                         double* out) const {
  // int_0^rho r^{n+1} e^{-r^2/h^2} dr = h^{n+2}/2 gamma((n+2)/2, rho^2/h^2), differenced; used
  // where rho1 <= rho2 / 2, so the difference loses at most a factor ~2.
  double g1[kMaxRadialOrder + 1], g2[kMaxRadialOrder + 1];
  gaussian_radial_moments(rho1, n_max, g1);
  gaussian_radial_moments(rho2, n_max, g2);
  double p1 = rho1 * rho1, p2 = rho2 * rho2;  // rho^{n+2}
  for (int n = 0; n <= n_max; ++n, p1 *= rho1, p2 *= rho2) {
    const double gauss_part = g2[n] - g1[n];
    out[n] = weight == RadialWeight::value ? c_ * (gauss_part - tail_ * (p2 - p1) / (n + 2))
                                           : -2.0 * c_ / (h_ * h_) * gauss_part;
  }
}

double GaussianKernel::W(double r) const {
  if (!(r < delta_)) return 0.0;
  // e^{-r^2/h^2} - e^{-b^2} = e^{-b^2} expm1((delta^2 - r^2)/h^2): no cancellation near r = delta.
  return c_ * tail_ * std::expm1((delta_ - r) * (delta_ + r) / (h_ * h_));
}

double GaussianKernel::dW(double r) const { return r * dW_over_r(r); }

double GaussianKernel::W_gap(double r, double gap) const {
  if (!(gap > 0)) return 0.0;
  return c_ * tail_ * std::expm1(gap * (delta_ + r) / (h_ * h_));
}

void GaussianKernel::radial_moments_to_edge(RadialWeight weight, double gap, int n_max,
                                            double* out) const {
  if (weight == RadialWeight::value)
    radial_tails(gap, n_max, -1, out, nullptr);
  else
    radial_tails(gap, -1, n_max, nullptr, out);
}

void GaussianKernel::radial_tails(double gap, int n_value, int n_gradient, double* value,
                                  double* gradient) const {
  gap = std::min(gap, delta_);
  for (int n = 0; n <= n_value; ++n) value[n] = 0.0;
  for (int n = 0; n <= n_gradient; ++n) gradient[n] = 0.0;
  if (!(gap > 0)) return;
  const double rho = delta_ - gap;
  if (gap > h_ || gap > kEdgeFormSpan * delta_) {
    // Closed forms (gaussian_tails), then the truncation constant's part: for rho <= delta - h
    // e^{-r^2/h^2} exceeds e^{-b^2} by e^{2b-1} at rho, so the difference loses little.
    double g[kMaxRadialOrder + 1];
    gaussian_tails(rho, std::max(n_value, n_gradient), g);
    const double r2 = rho * rho, d2 = delta_ * delta_;
    double p1 = r2, p2 = d2;  // rho^{n+2}, delta^{n+2}
    for (int n = 0; n <= n_value; ++n, p1 *= rho, p2 *= delta_)
      value[n] = c_ * (g[n] - tail_ * (p2 - p1) / (n + 2));
    for (int n = 0; n <= n_gradient; ++n) gradient[n] = -2.0 * c_ / (h_ * h_) * g[n];
    return;
  }
  // Nodes placed by their distance g to the edge, so that W(r) ~ g keeps its relative accuracy;
  // W and W'/r share e^{-r^2/h^2} = e^{-b^2} (1 + E), E = expm1(g (delta + r)/h^2). The
  // integrand varies like e^{2 delta g / h^2}: an m-point Gauss rule errs by about
  // (m!)^4/((2m)!)^3 phase^{2m}, phase = 2 delta gap / h^2: below 1e-16 for m = 10 up to
  // phase 4 and for m = 20 up to phase 20; beyond, panels of phase <= 20. The factor r^{n+1}
  // takes n + 1 of the rule's 2m degrees: m = 10 only for n <= 8.
  const double cw = c_ * tail_, cg = -2.0 * c_ * tail_ / (h_ * h_);
  auto add = [&](double g, double w) {
    const double r = delta_ - g;
    const double E = std::expm1(g * (delta_ + r) / (h_ * h_));
    double tv = w * r * cw * E, tg = w * r * cg * (1.0 + E);
    for (int n = 0; n <= n_value; ++n, tv *= r) value[n] += tv;
    for (int n = 0; n <= n_gradient; ++n, tg *= r) gradient[n] += tg;
  };
  const double phase = 2 * delta_ * gap / (h_ * h_);
  if (phase <= 4 && std::max(n_value, n_gradient) <= 8) {
    const double half = 0.5 * gap;
    const auto& x = Gauss10::abscissa();
    const auto& w = Gauss10::weights();
    for (std::size_t i = 0; i < x.size(); ++i) {
      add(half - half * x[i], half * w[i]);
      add(half + half * x[i], half * w[i]);
    }
    return;
  }
  const int panels = int(std::ceil(phase / 20));
  for (int p = 0; p < panels; ++p)
    for_each_gauss20_node(gap * p / panels, gap * (p + 1) / panels, add);
}

double GaussianKernel::dW_over_r(double r) const {
  if (!(r < delta_)) return 0.0;
  return -2.0 * c_ / (h_ * h_) * std::exp(-r * r / (h_ * h_));
}

double GaussianKernel::tail_rounding() const {
  return (8 + 1.5 * b_ * b_) * std::numeric_limits<double>::epsilon();
}
double GaussianKernel::inner_rounding() const {
  return (8 + 20 / (b_ * b_) + 0.15 * b_ * b_) * std::numeric_limits<double>::epsilon();
}

void GaussianKernel::radial_moments(RadialWeight weight, double rho1, double rho2, int n_max,
                                    double* out) const {
  rho2 = std::min(rho2, delta_);
  rho1 = std::max(rho1, 0.0);
  if (rho1 == 0.0 && rho2 == delta_) {  // the full disc: cached at construction
    const auto& full = weight == RadialWeight::value ? full_value_ : full_gradient_;
    for (int n = 0; n <= n_max; ++n) out[n] = full[n];
    return;
  }
  for (int n = 0; n <= n_max; ++n) out[n] = 0.0;
  if (!(rho1 < rho2)) return;
  if (rho1 > 0.5 * rho2) {
    // rho1 close to rho2: Gauss rules on panels of length <= h applied to the integrand itself
    // keep the relative accuracy that differencing two incomplete gamma values would lose.
    const int panels = std::max(1, int(std::ceil((rho2 - rho1) / h_)));
    for (int p = 0; p < panels; ++p) {
      const double a = rho1 + (rho2 - rho1) * p / panels;
      const double b = p + 1 == panels ? rho2 : rho1 + (rho2 - rho1) * (p + 1) / panels;
      for_each_gauss20_node(a, b, [&](double r, double w) {
        double term = w * r * (weight == RadialWeight::value ? W(r) : dW_over_r(r));
        for (int n = 0; n <= n_max; ++n, term *= r) out[n] += term;
      });
    }
    return;
  }
  closed_form_moments(weight, rho1, rho2, n_max, out);
}

void GaussianKernel::gaussian_tails(double rho, int n_max, double* g) const {
  // int_rho^delta = int_0^delta - int_0^rho loses the factor int_0^delta / int_rho^delta, large
  // for a small n and b >> 3 (e^{-(2b - 1)} for rho = delta - h); int_rho^inf - int_delta^inf
  // loses int_rho^inf / int_rho^delta, large for a large n (the moments' weight r^{n+1} moves
  // the mass out). Per order, the difference whose larger term is smaller: both losses are large
  // only for an interval carrying little of the integrand's mass on either side, and its peak
  // (at r = h sqrt((n+1)/2)) is ~h wide while [rho, delta] is at least h (or delta/2) long.
  double upper[kMaxRadialOrder + 1];
  upper_gaussian_moments(rho * rho / (h_ * h_), h_, n_max, upper);
  bool need_lower = false;
  for (int n = 0; n <= n_max; ++n) need_lower = need_lower || full_gauss_[n] < upper[n];
  double lower[kMaxRadialOrder + 1];
  if (need_lower) gaussian_radial_moments(rho, n_max, lower);
  for (int n = 0; n <= n_max; ++n)
    g[n] = full_gauss_[n] < upper[n] ? full_gauss_[n] - lower[n] : upper[n] - beyond_gauss_[n];
}

void GaussianKernel::gaussian_radial_moments(double rho, int n_max, double* g) const {
  // g[n] = h^{n+2}/2 gamma(a_n, z), a_n = (n+2)/2, z = rho^2/h^2: two ladders, a = 1, 2, ...
  // for even n and a = 3/2, 5/2, ... for odd n.
  const double z = rho * rho / (h_ * h_);
  double even[kMaxRadialOrder / 2 + 2], odd[kMaxRadialOrder / 2 + 2];
  lower_gamma_ladder(z, 1.0, n_max / 2 + 1, even);
  lower_gamma_ladder(z, 1.5, (n_max + 1) / 2, odd);
  double hp = 0.5 * h_ * h_;
  for (int n = 0; n <= n_max; ++n, hp *= h_) g[n] = hp * (n % 2 == 0 ? even[n / 2] : odd[n / 2]);
}

// ---------------------------------------------------------------------------------------------
// Piecewise polynomial kernels

PiecewisePolynomialKernel::PiecewisePolynomialKernel(double h, int pieces,
                                                     std::array<double, kMaxPieces + 1> q_breaks,
                                                     std::array<Coefficients, kMaxPieces> w)
    : h_(h), pieces_(pieces), q_breaks_(q_breaks) {
  check_positive_finite(h, "kernel h");
  for (int k = 0; k < pieces_; ++k) {
    left_[k] = taylor_shift(w[k], q_breaks_[k]);
    right_[k] = taylor_shift(w[k], q_breaks_[k + 1]);
    about_zero_[k] = w[k];
  }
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
  return horner(left ? left_[k] : right_[k], q - (left ? q_breaks_[k] : q_breaks_[k + 1]));
}

double PiecewisePolynomialKernel::w_prime(int k, double q) const {
  const bool left = q - q_breaks_[k] <= q_breaks_[k + 1] - q;
  return horner_derivative(left ? left_[k] : right_[k],
                           q - (left ? q_breaks_[k] : q_breaks_[k + 1]));
}

double PiecewisePolynomialKernel::w_prime_over_q(int k, double q) const {
  if (k == 0 && q <= 0.5 * q_breaks_[1]) {
    // w'(0) = 0 for a kernel smooth at the origin: divide the expansion about 0 exactly.
    double s = 0.0;
    for (int m = kMaxDegree; m >= 2; --m) s = s * q + m * left_[k][m];
    return s;
  }
  return w_prime(k, q) / q;
}

double PiecewisePolynomialKernel::w_last(double t) const { return horner(right_[pieces_ - 1], t); }

double PiecewisePolynomialKernel::w_prime_last(double t) const {
  return horner_derivative(right_[pieces_ - 1], t);
}

std::array<double, PiecewisePolynomialKernel::kMaxDegree + 2>
PiecewisePolynomialKernel::radial_polynomial(RadialWeight weight, int k) const {
  std::array<double, kMaxDegree + 2> c{};  // c[m + 1] multiplies r^m
  const auto& w = about_zero_[k];
  for (int m = 0; m <= kMaxDegree; ++m) {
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

WendlandC2Kernel::WendlandC2Kernel(double h)
    // (1 - q/2)^4 (2q + 1) = 1 - 5/2 q^2 + 5/2 q^3 - 15/16 q^4 + 1/8 q^5
    : PiecewisePolynomialKernel(h, 1, {0.0, 2.0, 2.0},
                                {{{1.0, 0.0, -2.5, 2.5, -15.0 / 16.0, 0.125, 0.0}, {}}}) {}

CubicSplineKernel::CubicSplineKernel(double h)
    // (2 - q)^3 / 4 = 2 - 3 q + 3/2 q^2 - 1/4 q^3
    : PiecewisePolynomialKernel(
          h, 2, {0.0, 1.0, 2.0},
          {{{1.0, 0.0, -1.5, 0.75, 0.0, 0.0, 0.0}, {2.0, -3.0, 1.5, -0.25, 0.0, 0.0, 0.0}}}) {}

AnyKernel make_kernel(const std::string& type, double h, double b) {
  if (type == "gaussian") return GaussianKernel(h, b);
  if (type == "wendland_c2") return WendlandC2Kernel(h);
  if (type == "cubic_spline") return CubicSplineKernel(h);
  throw std::invalid_argument("unknown kernel type '" + type +
                              "' (expected gaussian, wendland_c2 or cubic_spline)");
}

}  // namespace fsq
