#include "fsq/kernels/gaussian_kernel.hpp"

#include <algorithm>
#include <boost/math/quadrature/gauss.hpp>
#include <boost/math/special_functions/gamma.hpp>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "fsq/kernels/detail/incomplete_gamma.hpp"
#include "fsq/kernels/detail/radial_rules.hpp"

namespace fsq {
namespace {

using detail::check_positive_finite;
using detail::for_each_gauss20_node;
using detail::kEdgeFormSpan;
using std::numbers::pi;
using Gauss10 = boost::math::quadrature::gauss<double, 10>;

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

}  // namespace fsq
