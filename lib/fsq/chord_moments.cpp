#include "fsq/chord_moments.hpp"

#include <array>
#include <cmath>
#include <numbers>
#include <limits>
#include <vector>

#include "fsq/gauss_kronrod.hpp"

namespace fsq {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

/// 1/(j + 1/2), j = 0..kInverseHalfSize-1: the series of gaussian_chord multiply by these.
/// The series for z = c^2/h^2 <= b^2 needs about z + 10 sqrt(z) + 20 terms; 2048 covers b <= 26
/// (the largest b the Gaussian kernel accepts).
constexpr int kInverseHalfSize = 2048;
const auto kInverseHalf = [] {
  std::array<double, kInverseHalfSize> t{};
  for (int j = 0; j < kInverseHalfSize; ++j) t[j] = 1.0 / (j + 0.5);
  return t;
}();

void zero(int i_max, double* value, double* error) {
  for (int i = 0; i <= i_max; ++i) value[i] = error[i] = 0.0;
}

}  // namespace

void gaussian_chord_moments(const GaussianKernel& k, double eta, double c, int i_max_value,
                            int i_max_gradient, double* value_w, double* value_dw) {
  const int i_max = std::max(i_max_value, i_max_gradient);
  for (int i = 0; i <= i_max_value; ++i) value_w[i] = 0.0;
  for (int i = 0; i <= i_max_gradient; ++i) value_dw[i] = 0.0;
  if (!(c > 0) || i_max < 0) return;
  (void)eta;  // enters only through c: e^{-eta^2/h^2} = e^{-b^2} e^{c^2/h^2}
  // With z = c^2/h^2 and a = (i+1)/2, the closed form e^{-eta^2/h^2} h^{i+1} gamma(a, z) equals
  // e^{-b^2} c^{i+1} F(a), F(a) = sum_{m>=0} z^m / (a (a+1) ... (a+m)) (DLMF 8.7.1), and the
  // truncation constant's part e^{-b^2} 2 c^{i+1}/(i+1) is its m = 0 term. So
  //   I_i[W'/r] = -(2C/h^2) e^{-b^2} c^{i+1} F(a),   I_i[W] = C e^{-b^2} c^{i+1} (F(a) - 1/a):
  // positive series, no transcendental function, and no cancellation as W -> 0 on short chords.
  // F at the top a by its series, lower a by F(a) = (1 + z F(a+1)) / a and F(a) - 1/a =
  // z F(a+1) / a, both sums of positive terms.
  const double h = k.h(), C = k.normalisation(), tail = k.tail();
  const int n_even = i_max / 2 + 1;
  const double z = c * c / (h * h);
  double Fs[kMaxChordOrder / 2 + 2] = {}, Gs[kMaxChordOrder / 2 + 2] = {};
  if (z > n_even + 1.5) {
    // Large z: F(1/2) = sqrt(pi/z) e^z erf(sqrt z), then upward F(a+1) = (a F(a) - 1)/z, which
    // amplifies errors by a/z < 1 per step here; G = F - 1/a loses nothing since F >> 1/a.
    const double sz = std::sqrt(z);
    Fs[0] = std::sqrt(std::numbers::pi) / sz * std::exp(z) * std::erf(sz);
    for (int q = 0; q + 1 < n_even; ++q) Fs[q + 1] = ((q + 0.5) * Fs[q] - 1.0) / z;
    for (int q = 0; q < n_even; ++q) Gs[q] = Fs[q] - kInverseHalf[q];
  } else {
    // F(a_top + 1) by its series (a table of 1/(j + 1/2): no division in the loop), then
    // downward: F(a) = (1 + z F(a+1)) / a and G(a) = F(a) - 1/a = z F(a+1) / a.
    const int top = n_even;  // a_top + 1 = top + 1/2
    double term = kInverseHalf[top], F_above = term;
    for (int m = 1; m < kInverseHalfSize - top - 1 && term > 1e-17 * F_above; ++m) {
      term *= z * kInverseHalf[top + m];
      F_above += term;
    }
    for (int q = n_even - 1; q >= 0; --q) {  // a = q + 1/2
      Gs[q] = z * F_above * kInverseHalf[q];
      Fs[q] = kInverseHalf[q] + Gs[q];
      F_above = Fs[q];
    }
  }
  double cp = c * tail;  // e^{-b^2} c^{i+1}
  for (int q = 0; q < n_even; ++q, cp *= c * c) {
    if (2 * q <= i_max_gradient) value_dw[2 * q] = -2.0 * C / (h * h) * cp * Fs[q];
    if (2 * q <= i_max_value) value_w[2 * q] = C * cp * Gs[q];
  }
}

namespace {

int gaussian_chord(const GaussianKernel& k, RadialWeight weight, double eta, double c, int i_max,
                   double* value, double* error) {
  double unused[kMaxChordOrder + 1];
  if (weight == RadialWeight::value)
    gaussian_chord_moments(k, eta, c, i_max, -1, value, unused);
  else
    gaussian_chord_moments(k, eta, c, -1, i_max, unused, value);
  // the series and the recurrences add positive terms: a few ulps per term
  for (int i = 0; i <= i_max; ++i) error[i] = 8 * (i / 2 + 2) * kEps * std::abs(value[i]);
  return 1;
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
