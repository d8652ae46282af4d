#include "fsq/moments/chord_moments.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include "fsq/numerics/gauss_kronrod.hpp"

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

namespace {

constexpr double kUnit = kEps / 2;  // the unit roundoff
// The normalisation C = 1 / (pi h^2 P(2, b^2)) of every moment (gamma_p to a few ulps).
constexpr double kNormalisationError = 4 * kEps;

/// The large-z chords: H_q = int_{-c}^{c} xi^{2q} e^{-xi^2/h^2} d(xi) upward from
/// H_0 = sqrt(pi) h erf(c/h) by H_{q+1} = h^2 ((q + 1/2) H_q - c^{2q+1} e^{-z}) (by parts), the
/// relative rounding bound of each entry carried through: a step divides the error of
/// (q + 1/2) H_q and of the subtracted term, weighted by their sizes, by their difference (at most
/// a factor 1.3 where z > a + 2, far less where z >> a: the subtracted term is then e^{-z} small).
void chord_gauss_parts(double h, double c, double e_z, double rel_ez, double rel_c, int n,
                       double* H, double* cp, double* rel_H, double* rel_cp) {
  const double x = c / h, erf_x = std::erf(x);
  H[0] = std::sqrt(std::numbers::pi) * h * erf_x;
  // erf within an ulp; c's error (and x's rounding) times erf's condition number
  // x erf'(x) / erf(x) = 2 x e^{-x^2} / (sqrt(pi) erf(x)) <= 1, e^{-x^2} = e^{-z}; here
  // x^2 = z > 2.5, so erf(x) > 0.975 and the condition number is below 1.16 x e^{-z}
  const double condition = std::min(1.0, 1.16 * x * e_z);
  rel_H[0] = kEps + condition * (rel_c + kUnit) + 2 * kUnit;
  cp[0] = c;
  rel_cp[0] = rel_c;
  for (int q = 0; q + 1 < n; ++q) {
    const double P = (q + 0.5) * H[q], X = cp[q] * e_z;
    H[q + 1] = h * h * (P - X);
    rel_H[q + 1] =
        (P * (rel_H[q] + kUnit) + X * (rel_cp[q] + rel_ez + kUnit)) / (P - X) + 3 * kUnit;
    cp[q + 1] = cp[q] * c * c;
    rel_cp[q + 1] = rel_cp[q] + 2 * rel_c + 2 * kUnit;
  }
}

/// The series for small z = c^2/h^2 (see gaussian_chord_moments): F(a) and G(a) = F(a) - 1/a,
/// a = q + 1/2, with the relative bound of the arithmetic (the series' positive terms, ~1.5 ulp
/// per order of the mean term and one per term summed, then 2 ulps a step down); z's own error
/// is the caller's (F and G change by at most 1 + z times it).
void chord_series(double z, int n, double* Fs, double* Gs, double* rel) {
  const int top = n;  // a_top + 1 = top + 1/2
  double term = kInverseHalf[top], F_above = term;
  int m = 1;
  for (; m < kInverseHalfSize - top - 1 && term > 1e-17 * F_above; ++m) {
    term *= z * kInverseHalf[top + m];
    F_above += term;
  }
  double arith = (1.5 * z + 0.5 * m + 0.5) * kEps;
  for (int q = n - 1; q >= 0; --q) {  // a = q + 1/2
    Gs[q] = z * F_above * kInverseHalf[q];
    Fs[q] = kInverseHalf[q] + Gs[q];
    F_above = Fs[q];
    arith += 2 * kEps;
    rel[q] = arith;
  }
}

}  // namespace

void gaussian_chord_moments(const GaussianKernel& k, double eta, double c, int i_max_value,
                            int i_max_gradient, double* value_w, double* value_dw,
                            GaussianChordBounds* bounds, ChordInputErrors inputs) {
  const int i_max = std::max(i_max_value, i_max_gradient);
  for (int i = 0; i <= i_max_value; ++i) value_w[i] = 0.0;
  for (int i = 0; i <= i_max_gradient; ++i) value_dw[i] = 0.0;
  if (!(c > 0) || i_max < 0) {
    if (bounds != nullptr)
      for (int q = 0; q <= std::max(i_max, 0) / 2; ++q) bounds->w[q] = bounds->dw[q] = 0.0;
    return;
  }
  // With z = c^2/h^2 and a = (i+1)/2, the closed form e^{-eta^2/h^2} h^{i+1} gamma(a, z) equals
  // e^{-b^2} c^{i+1} F(a), F(a) = sum_{m>=0} z^m / (a (a+1) ... (a+m)) (DLMF 8.7.1), and the
  // truncation constant's part e^{-b^2} 2 c^{i+1}/(i+1) is its m = 0 term. So
  //   I_i[W'/r] = -(2C/h^2) e^{-b^2} c^{i+1} F(a),   I_i[W] = C e^{-b^2} c^{i+1} (F(a) - 1/a).
  // Small z: F at the top a by its positive series, lower a by F(a) = (1 + z F(a+1)) / a and
  // F(a) - 1/a = z F(a+1) / a, both sums of positive terms (no cancellation as W -> 0 on short
  // chords). Large z: e^{-b^2} e^{z} F(a) = e^{-eta^2/h^2} H_q / c^{i+1} (chord_gauss_parts), so
  // the chord's Gaussian factor comes from eta itself: its rounding is ~(eta/h)^2 eps, where
  // e^{-b^2} e^{z} would carry b^2 eps (the roundings of b^2 and z) onto the whole chord.
  const double h = k.h(), C = k.normalisation(), tail = k.tail();
  const int n_even = i_max / 2 + 1;
  const double z = c * c / (h * h);
  // e^{-b^2} as the kernel holds it: b^2 rounded by 1.5 ulps, the exponential by one (b^2 for
  // (delta/h)^2 in the bound: they differ by ulps)
  const double rel_tail = (1.5 * k.b() * k.b() + 1) * kEps;
  double rel_w[kMaxChordOrder / 2 + 1], rel_dw[kMaxChordOrder / 2 + 1];
  if (z > n_even + 1.5) {
    const double y = eta / h, E = std::exp(-y * y);
    // y^2 to 1.5 ulps, the exponential to one, and the caller's error in eta: d(y^2) = 2 y d(eta)/h
    const double rel_E = (1 + 1.5 * y * y) * kEps + 2 * std::abs(y) * inputs.eta / h;
    const double e_z = tail / E;  // e^{-z}
    double H[kMaxChordOrder / 2 + 1], cp[kMaxChordOrder / 2 + 1];
    double rel_H[kMaxChordOrder / 2 + 1], rel_cp[kMaxChordOrder / 2 + 1];
    chord_gauss_parts(h, c, e_z, rel_tail + rel_E + kUnit, inputs.c, n_even, H, cp, rel_H, rel_cp);
    const double K = -2.0 * C / (h * h);
    for (int q = 0; q < n_even; ++q) {
      const double A = E * H[q], B = tail * cp[q] * kInverseHalf[q];  // W = C (A - B)
      if (2 * q <= i_max_gradient) value_dw[2 * q] = K * A;
      if (2 * q <= i_max_value) value_w[2 * q] = C * (A - B);
      rel_dw[q] = kNormalisationError + rel_E + rel_H[q] + 3 * kUnit;
      if (2 * q <= i_max_value)
        rel_w[q] =
            kNormalisationError +
            (A * (rel_E + rel_H[q] + kUnit) + B * (rel_tail + rel_cp[q] + 2 * kUnit)) / (A - B) +
            2 * kUnit;
    }
  } else {
    double Fs[kMaxChordOrder / 2 + 2], Gs[kMaxChordOrder / 2 + 2], rel_F[kMaxChordOrder / 2 + 2];
    chord_series(z, n_even, Fs, Gs, rel_F);
    // z from c to 1.5 ulps and the caller's c (twice): F and G move by at most (1 + z) times that
    const double rel_z = 1.5 * kEps + 2 * inputs.c;
    // W'/r near the centre line (eta^2 < 4 h^2, where a short chord carries weight: b < 2.5):
    // e^{-b^2} F(a) = e^{-eta^2/h^2} e^{-z} F(a) with z the same rounded z in both, so that z's
    // error moves the product only through e^{-z} F(a) = z^{-a} gamma(a, z), by at most a + 1
    // times it (e^{-b^2} F carries b^2 eps of e^{-b^2}'s exponent and z times z's error); the
    // exponent's sum rounds by half an ulp of b^2. Elsewhere, and for W (e^{-z} F(a) - 1/a
    // cancels as z -> 0), e^{-b^2} F and e^{-b^2} G, which need no exponential.
    const double y = eta / h;
    const bool centre = y * y < 4;
    const double tail_dw = centre ? std::exp(-(y * y + z)) : tail;
    // the exponential's and z's parts of W'/r's bound in either form
    const double exp_part =
        centre ? (1 + 1.5 * y * y + 0.5 * (y * y + z)) * kEps + 2 * std::abs(y) * inputs.eta / h
               : rel_tail;
    double cp = c, rel_cp = inputs.c;  // c^{i+1}
    for (int q = 0; q < n_even; ++q, cp *= c * c, rel_cp += 2 * inputs.c + 2 * kUnit) {
      if (2 * q <= i_max_gradient) value_dw[2 * q] = -2.0 * C / (h * h) * cp * tail_dw * Fs[q];
      if (2 * q <= i_max_value) value_w[2 * q] = C * cp * tail * Gs[q];
      const double z_part = (centre ? q + 1.5 : 1 + z) * rel_z;
      rel_dw[q] = kNormalisationError + rel_cp + exp_part + rel_F[q] + z_part + 5 * kUnit;
      rel_w[q] = kNormalisationError + rel_cp + rel_tail + rel_F[q] + (1 + z) * rel_z + 5 * kUnit;
    }
  }
  if (bounds == nullptr) return;
  for (int q = 0; 2 * q <= i_max_value; ++q) bounds->w[q] = rel_w[q];
  for (int q = 0; 2 * q <= i_max_gradient; ++q) bounds->dw[q] = rel_dw[q];
}

namespace {

int gaussian_chord(const GaussianKernel& k, RadialWeight weight, double eta, double c, int i_max,
                   double* value, double* error) {
  double unused[kMaxChordOrder + 1];
  GaussianChordBounds bounds;
  const bool w = weight == RadialWeight::value;
  if (w)
    gaussian_chord_moments(k, eta, c, i_max, -1, value, unused, &bounds);
  else
    gaussian_chord_moments(k, eta, c, -1, i_max, unused, value, &bounds);
  for (int i = 0; i <= i_max; ++i)
    error[i] = i % 2 == 0 ? (w ? bounds.w[i / 2] : bounds.dw[i / 2]) * std::abs(value[i]) : 0.0;
  return 1;
}

/// int_{xa}^{xb} r^n d(xi), r = sqrt(xi^2 + eta^2), for n = -1 .. n_max (A[n + 1]), with a
/// running bound E[n + 1] on each one's rounding (xa, xb, eta taken as exact): every operation
/// adds half an ulp of its result, a power x^k by repeated squaring 5 ulps, asinh, log and hypot
/// one. Even n: the binomial expansion (positive terms, the differences xb^k - xa^k aside); odd
/// n: the upward recurrence A(n) = ([xi r^n] + n eta^2 A(n-2)) / (n+1) from A(-1) = asinh(xb/|eta|)
/// - asinh(xa/|eta|), which adds positive terms. eta = 0: r = xi (xa > 0 where n = -1 is needed).
void power_integrals(double xa, double xb, double eta, int n_max, double* A, double* E) {
  constexpr double u = kUnit, pow_error = 10 * kUnit;
  const double e2 = eta * eta, ae = std::abs(eta);
  auto difference = [&](double pb, double pa, double* error) {  // pb - pa and its bound
    const double d = pb - pa;
    *error = (std::abs(pb) + std::abs(pa)) * pow_error + u * std::abs(d);
    return d;
  };
  if (ae == 0.0) {
    A[0] = xa > 0 ? std::log(xb / xa) : 0.0;
    E[0] = xa > 0 ? 2 * kEps + 2 * u * std::abs(A[0]) : 0.0;
    for (int n = 0; n <= n_max; ++n) {
      double e;
      A[n + 1] = difference(ipow(xb, n + 1), ipow(xa, n + 1), &e) / (n + 1);
      E[n + 1] = e / (n + 1) + u * std::abs(A[n + 1]);
    }
    return;
  }
  const double ra = std::hypot(xa, eta), rb = std::hypot(xb, eta);
  const double sb = std::asinh(xb / ae), sa = std::asinh(xa / ae);
  A[0] = sb - sa;
  E[0] = kEps * (std::abs(sb) + std::abs(sa)) + 2 * kEps + u * std::abs(A[0]);
  for (int n = 1; n <= n_max; n += 2) {
    const double Tb = xb * ipow(rb, n), Ta = xa * ipow(ra, n), X = n * e2 * A[n - 1];
    const double S = Tb - Ta + X;
    const double ES = (std::abs(Tb) + std::abs(Ta)) * (n * kEps + pow_error + 2 * u) +
                      n * e2 * E[n - 1] + 2 * kEps * std::abs(X) +
                      u * (std::abs(Tb - Ta) + std::abs(S));
    A[n + 1] = S / (n + 1);
    E[n + 1] = ES / (n + 1) + u * std::abs(A[n + 1]);
  }
  for (int n = 0; n <= n_max; n += 2) {
    double sum = 0.0, error = 0.0, binom = 1.0;  // binomial coefficients: integers, exact
    const int half = n / 2;
    for (int j = 0; j <= half; ++j) {
      double e;
      const double P = binom * ipow(ae, n - 2 * j) / (2 * j + 1);
      const double D = difference(ipow(xb, 2 * j + 1), ipow(xa, 2 * j + 1), &e), term = P * D;
      sum += term;
      error += std::abs(P) * e + std::abs(term) * (pow_error + 3 * u) + u * std::abs(sum);
      binom = binom * (half - j) / (j + 1);
    }
    A[n + 1] = sum;
    E[n + 1] = error;
  }
}

/// Closed form for chords away from the top of the disc: piece by piece, K = sum_m b_m r^m and
/// xi^i = (r^2 - eta^2)^{i/2} expanded, so int xi^i K = sum b_m binom (-eta^2)^{i/2-l} A(m + 2l).
/// The terms cancel (K is a small difference of its monomials near the support edge, ~15x at
/// the centre), so the error is a running bound: each term's, from A's bound and its own 4 + 3l
/// ulps (b_m and binom (-eta^2)^k), and half an ulp of every partial sum; where 64 eps of the sum
/// of |terms| would charge every term the worst case of all of them.
void polynomial_chord_closed(const PiecewisePolynomialKernel& k, RadialWeight weight, double eta,
                             double c, int i_max, double* value, double* error) {
  constexpr int kMaxPower = PiecewisePolynomialKernel::kMaxDegree + kMaxChordOrder + 1;
  const int n_power = k.degree() + i_max + 1;  // the highest A(m + 2l) the sums below read
  const double ae = std::abs(eta), e2 = eta * eta;
  for (int piece = 0; piece < k.pieces(); ++piece) {
    const double ra = k.radial_break(piece), rb = k.radial_break(piece + 1);
    if (rb <= ae) continue;
    const double xa = ra <= ae ? 0.0 : std::sqrt((ra - ae) * (ra + ae));
    const double xb = std::min(c, std::sqrt((rb - ae) * (rb + ae)));
    if (!(xb > xa)) continue;
    const auto b = k.radial_polynomial(weight, piece);
    double A[kMaxPower + 2], E[kMaxPower + 2];
    power_integrals(xa, xb, eta, n_power, A, E);
    for (int i = 0; i <= i_max; i += 2) {
      double sum = 0.0, bound = 0.0;
      for (int m = -1; m <= k.degree(); ++m) {
        const double bm = b[m + 1];
        if (bm == 0.0) continue;
        double binom = 1.0;  // binom(i/2, l) (-eta^2)^{i/2 - l}, l from i/2 down
        for (int l = i / 2; l >= 0; --l) {
          const double t = bm * binom * A[m + 2 * l + 1];
          sum += t;
          bound += std::abs(bm * binom) * E[m + 2 * l + 1] +
                   std::abs(t) * (4 + 3 * (i / 2 - l)) * kEps + kUnit * std::abs(sum);
          binom = -binom * e2 * l / (i / 2 - l + 1);
        }
      }
      value[i] += 2.0 * sum;
      error[i] += 2.0 * bound + kUnit * std::abs(value[i]);
    }
  }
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
    const double kr =
        2.0 * (weight == RadialWeight::value ? k.W_gap(r, gap) : k.dW_over_r_gap(r, gap));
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
  // adaptive rule on the edge-accurate kernel keeps the relative accuracy; elsewhere the closed
  // form.
  if (std::abs(eta) > 0.75 * k.support())
    return polynomial_chord_adaptive(k, weight, eta, c, i_max, value, error);
  zero(i_max, value, error);
  if (!(c > 0)) return 0;
  polynomial_chord_closed(k, weight, eta, c, i_max, value, error);
  // The binomial sums cancel for some chords (terms 10^3 times their sum): where the closed
  // form's round-off bound exceeds 1e-14 of a moment, the adaptive rule gives it to full accuracy.
  for (int i = 0; i <= i_max; i += 2)
    if (error[i] > 1e-14 * std::abs(value[i]))
      return polynomial_chord_adaptive(k, weight, eta, c, i_max, value, error);
  return 1;
}

}  // namespace

template <>
int chord_moments(const GaussianKernel& k, RadialWeight weight, double eta, double c, int i_max,
                  double* value, double* error) {
  return gaussian_chord(k, weight, eta, c, i_max, value, error);
}
template <>
int chord_moments(const PiecewisePolynomialKernel& k, RadialWeight weight, double eta, double c,
                  int i_max, double* value, double* error) {
  return polynomial_chord(k, weight, eta, c, i_max, value, error);
}

int chord_moments_absolute(const AnyKernel& kernel, RadialWeight weight, double eta, double c,
                           int i_max, double* value, double* error) {
  if (const auto* g = std::get_if<GaussianKernel>(&kernel))
    return chord_moments(*g, weight, eta, c, i_max, value, error);
  const auto& k = std::get<PiecewisePolynomialKernel>(kernel);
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
