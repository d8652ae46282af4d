#include "fsq/chord_moments.hpp"

#include <boost/math/quadrature/gauss.hpp>
#include <cmath>
#include <limits>
#include <vector>

#include "fsq/gauss_kronrod.hpp"
#include "fsq/incomplete_gamma.hpp"

namespace fsq {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

void zero(int i_max, double* value, double* error) {
  for (int i = 0; i <= i_max; ++i) value[i] = error[i] = 0.0;
}

int gaussian_chord(const GaussianKernel& k, RadialWeight weight, double eta, double c, int i_max,
                   double* value, double* error) {
  zero(i_max, value, error);
  if (!(c > 0)) return 0;
  const double h = k.h(), C = k.normalisation();
  const int n_even = i_max / 2 + 1;
  // int_{-c}^{c} xi^i e^{-xi^2/h^2} = h^{i+1} gamma((i+1)/2, c^2/h^2), i even.
  double gam[kMaxChordOrder / 2 + 1];
  const double z = c * c / (h * h);
  const double ee = std::exp(-eta * eta / (h * h));
  if (weight == RadialWeight::gradient) {
    lower_gamma_ladder(z, 0.5, n_even, gam);
    double hp = h;
    for (int q = 0; q < n_even; ++q, hp *= h * h) {
      value[2 * q] = -2.0 * C / (h * h) * ee * hp * gam[q];
      error[2 * q] = 8 * (q + 2) * kEps * std::abs(value[2 * q]);
    }
    return 1;
  }
  if (c > 0.5 * h) {
    lower_gamma_ladder(z, 0.5, n_even, gam);
    double hp = h, cp = 2 * c;
    for (int q = 0; q < n_even; ++q, hp *= h * h, cp *= c * c) {
      const double gauss_part = C * ee * hp * gam[q];
      const double tail_part = C * std::exp(-k.b() * k.b()) * cp / (2 * q + 1);
      value[2 * q] = gauss_part - tail_part;
      error[2 * q] = 8 * (q + 2) * kEps * (std::abs(gauss_part) + std::abs(tail_part));
    }
    return 1;
  }
  // Short chord (c <= h/2): W = C e^{-b^2} expm1((c^2 - xi^2)/h^2) is small and smooth; a
  // 20-point Gauss rule on [0, c] integrates this near-polynomial to round-off.
  using G = boost::math::quadrature::gauss<double, 20>;
  const double delta = k.support();
  for (std::size_t n = 0; n < G::abscissa().size(); ++n) {
    for (int sign : {-1, 1}) {
      const double xi = 0.5 * c * (1 + sign * G::abscissa()[n]);
      const double s = (c - xi) * (c + xi);  // delta^2 - r^2
      const double r = std::sqrt(delta * delta - s);
      const double w = 0.5 * c * G::weights()[n] * 2.0 * k.W_gap(r, s / (delta + r));
      double p = 1.0;
      for (int q = 0; q < n_even; ++q, p *= xi * xi) value[2 * q] += w * p;
    }
  }
  for (int q = 0; q < n_even; ++q) error[2 * q] = 8 * (q + 2) * kEps * std::abs(value[2 * q]);
  return 40;
}

int polynomial_chord(const PiecewisePolynomialKernel& k, RadialWeight weight, double eta, double c,
                     int i_max, double* value, double* error) {
  zero(i_max, value, error);
  if (!(c > 0)) return 0;
  const double delta = k.support(), ae = std::abs(eta);
  std::vector<double> cuts{0.0};
  // Odd powers of r = sqrt(xi^2 + eta^2): branch points at xi = +-i eta; grade towards 0.
  if (ae > 0 && ae < c / 8)
    for (double t = ae; t < c; t *= 4) cuts.push_back(t);
  for (double rk : k.breakpoints())
    if (rk > ae && rk < delta) cuts.push_back(std::sqrt((rk - ae) * (rk + ae)));
  cuts.push_back(c);
  std::sort(cuts.begin(), cuts.end());
  const int n_even = i_max / 2 + 1;
  auto integrand = [&](double xi, double* f) {
    const double s = (c - xi) * (c + xi);  // delta^2 - r^2, accurate near the chord's ends
    const double r = std::sqrt(delta * delta - s), gap = s / (delta + r);
    const double kr = 2.0 * (weight == RadialWeight::value ? k.W_gap(r, gap) : k.dW_over_r_gap(r, gap));
    double p = 1.0;
    for (int q = 0; q < n_even; ++q, p *= xi * xi) f[q] = kr * p;
  };
  const auto res = integrate_gauss_kronrod(integrand, cuts, std::size_t(n_even));
  for (int q = 0; q < n_even; ++q) {
    value[2 * q] = res.value[q];
    error[2 * q] = res.error[q];
  }
  return res.evaluations;
}

}  // namespace

template <>
int chord_moments(const GaussianKernel& k, RadialWeight weight, double eta, double c, int i_max,
                  double* value, double* error) {
  return gaussian_chord(k, weight, eta, c, i_max, value, error);
}
template <>
int chord_moments(const WendlandC2Kernel& k, RadialWeight weight, double eta, double c, int i_max,
                  double* value, double* error) {
  return polynomial_chord(k, weight, eta, c, i_max, value, error);
}
template <>
int chord_moments(const CubicSplineKernel& k, RadialWeight weight, double eta, double c, int i_max,
                  double* value, double* error) {
  return polynomial_chord(k, weight, eta, c, i_max, value, error);
}

int chord_moments(const AnyKernel& kernel, RadialWeight weight, double eta, double c, int i_max,
                  double* value, double* error) {
  return std::visit(
      [&](const auto& k) { return chord_moments(k, weight, eta, c, i_max, value, error); }, kernel);
}

}  // namespace fsq
