#include "fsq/chord_moments.hpp"

#include <array>
#include <stdexcept>
#include <type_traits>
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
  // The series and the recurrences add positive terms: a few ulps per term. And e^{-eta^2/h^2} is
  // represented as e^{-b^2} e^{c^2/h^2}: the roundings of b^2 and c^2/h^2 (each ~b^2 eps absolute)
  // scale the result by up to 1 + 2 b^2 eps.
  const double bb = k.b() * k.b();
  for (int i = 0; i <= i_max; ++i)
    error[i] = (8 * (i / 2 + 2) + 4 * bb) * kEps * std::abs(value[i]);
  return 1;
}

/// int_{xa}^{xb} r^n d(xi), r = sqrt(xi^2 + eta^2), for n = -1 .. n_max (A[n + 1]).
/// Even n: the binomial expansion (positive terms); odd n: the upward recurrence
/// A(n) = ([xi r^n] + n eta^2 A(n-2)) / (n+1) from A(-1) = asinh(xb/|eta|) - asinh(xa/|eta|),
/// which adds positive terms. eta = 0: r = xi (xa > 0 where n = -1 is needed).
void power_integrals(double xa, double xb, double eta, int n_max, double* A, double* mag) {
  const double e2 = eta * eta, ae = std::abs(eta);
  const double ra = std::hypot(xa, eta), rb = std::hypot(xb, eta);
  if (ae == 0.0) {
    A[0] = xa > 0 ? std::log(xb / xa) : 0.0;
    for (int n = 0; n <= n_max; ++n) A[n + 1] = (ipow(xb, n + 1) - ipow(xa, n + 1)) / (n + 1);
  } else {
    A[0] = std::asinh(xb / ae) - std::asinh(xa / ae);
    for (int n = 1; n <= n_max; n += 2)
      A[n + 1] = (xb * ipow(rb, n) - xa * ipow(ra, n) + n * e2 * A[n - 1]) / (n + 1);
    for (int n = 0; n <= n_max; n += 2) {
      double sum = 0.0, binom = 1.0;
      const int half = n / 2;
      for (int j = 0; j <= half; ++j) {
        sum += binom * ipow(ae, n - 2 * j) * (ipow(xb, 2 * j + 1) - ipow(xa, 2 * j + 1)) / (2 * j + 1);
        binom = binom * (half - j) / (j + 1);
      }
      A[n + 1] = sum;
    }
  }
  for (int n = -1; n <= n_max; ++n) mag[n + 1] = std::abs(A[n + 1]);
}

/// Closed form for chords away from the top of the disc: piece by piece, K = sum_m b_m r^m and
/// xi^i = (r^2 - eta^2)^{i/2} expanded, so int xi^i K = sum b_m binom (-eta^2)^{i/2-l} A(m + 2l).
void polynomial_chord_closed(const PiecewisePolynomialKernel& k, RadialWeight weight, double eta,
                             double c, int i_max, double* value, double* error) {
  constexpr int kMaxPower = PiecewisePolynomialKernel::kMaxDegree + kMaxChordOrder + 1;
  const double ae = std::abs(eta), e2 = eta * eta;
  double magnitude[kMaxChordOrder + 1] = {};
  for (int piece = 0; piece < k.pieces(); ++piece) {
    const double ra = k.radial_break(piece), rb = k.radial_break(piece + 1);
    if (rb <= ae) continue;
    const double xa = ra <= ae ? 0.0 : std::sqrt((ra - ae) * (ra + ae));
    const double xb = std::min(c, std::sqrt((rb - ae) * (rb + ae)));
    if (!(xb > xa)) continue;
    const auto b = k.radial_polynomial(weight, piece);
    double A[kMaxPower + 2], mag[kMaxPower + 2];
    power_integrals(xa, xb, eta, kMaxPower, A, mag);
    for (int i = 0; i <= i_max; i += 2) {
      double sum = 0.0, size = 0.0;
      for (int m = -1; m <= PiecewisePolynomialKernel::kMaxDegree; ++m) {
        const double bm = b[m + 1];
        if (bm == 0.0) continue;
        double binom = 1.0;  // binom(i/2, l) (-eta^2)^{i/2 - l}, l from i/2 down
        for (int l = i / 2; l >= 0; --l) {
          const double t = bm * binom * A[m + 2 * l + 1];
          sum += t;
          size += std::abs(t);
          binom = -binom * e2 * l / (i / 2 - l + 1);
        }
      }
      value[i] += 2.0 * sum;
      magnitude[i] += 2.0 * size;
    }
  }
  for (int i = 0; i <= i_max; i += 2) error[i] = 64 * kEps * magnitude[i];
}

}  // namespace

int polynomial_chord_adaptive(const PiecewisePolynomialKernel& k, RadialWeight weight, double eta,
                              double c, int i_max, double* value, double* error) {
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

namespace {

int polynomial_chord(const PiecewisePolynomialKernel& k, RadialWeight weight, double eta, double c,
                     int i_max, double* value, double* error) {
  // Near the top of the disc the kernel is a small difference of O(1) monomials: there the
  // adaptive rule on the edge-accurate kernel keeps the relative accuracy; elsewhere the closed form.
  if (std::abs(eta) > 0.75 * k.support()) return polynomial_chord_adaptive(k, weight, eta, c, i_max, value, error);
  zero(i_max, value, error);
  if (!(c > 0)) return 0;
  polynomial_chord_closed(k, weight, eta, c, i_max, value, error);
  // The binomial sums cancel for some chords (terms 10^3 times their sum): where the closed
  // form's round-off bound exceeds 1e-14 of a moment, the adaptive rule gives it to full accuracy.
  for (int i = 0; i <= i_max; i += 2)
    if (error[i] > 1e-14 * std::abs(value[i])) return polynomial_chord_adaptive(k, weight, eta, c, i_max, value, error);
  return 1;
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

int chord_moments_absolute(const AnyKernel& kernel, RadialWeight weight, double eta, double c,
                           int i_max, double* value, double* error) {
  if (const auto* g = std::get_if<GaussianKernel>(&kernel))
    return chord_moments(*g, weight, eta, c, i_max, value, error);
  const auto& k = std::visit(
      [](const auto& kk) -> const PiecewisePolynomialKernel& {
        if constexpr (std::is_base_of_v<PiecewisePolynomialKernel, std::decay_t<decltype(kk)>>)
          return kk;
        else
          throw std::logic_error("not a polynomial kernel");
      },
      kernel);
  zero(i_max, value, error);
  if (!(c > 0)) return 0;
  polynomial_chord_closed(k, weight, eta, c, i_max, value, error);
  return 1;
}

int chord_moments(const AnyKernel& kernel, RadialWeight weight, double eta, double c, int i_max,
                  double* value, double* error) {
  return std::visit(
      [&](const auto& k) { return chord_moments(k, weight, eta, c, i_max, value, error); }, kernel);
}

}  // namespace fsq
