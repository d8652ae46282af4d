// The Gaussian's chord moments (chord_moments.cpp) and their relative rounding bounds against the
// same closed forms in float128: I_{2q}[W'/r] = -(2C/h^2) e^{-eta^2/h^2} H_q and I_{2q}[W] =
// C (e^{-eta^2/h^2} H_q - e^{-b^2} 2 c^{2q+1} / (2q + 1)), H_q = int_{-c}^{c} xi^{2q}
// e^{-xi^2/h^2}, by the upward recurrence from erf where c^2/h^2 > q + 2 (where it is stable) and
// the alternating series of e^{-xi^2/h^2} below. Every value within its bound, over b from 1 to 10,
// both tables, to order 8, heights over the whole disc; the bounds are printed as multiples of
// the errors seen (how sharp they are).
#include <gtest/gtest.h>

#include <boost/math/constants/constants.hpp>
#include <boost/multiprecision/float128.hpp>
#include <cmath>
#include <cstdio>
#include <limits>

#include "fsq/moments/chord_moments.hpp"

namespace fsq {
namespace {

using boost::multiprecision::float128;

/// H_q = int_{-c}^{c} xi^{2q} e^{-xi^2/h^2} d(xi) in float128.
float128 gauss_moment(float128 h, float128 c, int q) {
  const float128 z = c * c / (h * h);
  if (z > q + 2) {
    float128 H = sqrt(boost::math::constants::pi<float128>()) * h * erf(c / h), cp = c;
    for (int k = 0; k < q; ++k, cp *= c * c) H = h * h * ((k + 0.5) * H - cp * exp(-z));
    return H;
  }
  float128 sum = 0, term = 1;  // 2 c^{2q+1} sum_m (-z)^m / (m! (2q + 2m + 1))
  for (int m = 0; m < 200; ++m, term *= -z / m) sum += term / (2 * q + 2 * m + 1);
  return 2 * pow(c, 2 * q + 1) * sum;
}

struct Exact {
  float128 w, dw;
};

Exact exact_chord(const GaussianKernel& k, double eta, double c, int q) {
  const float128 h = k.h(), delta = k.support(), bb = delta * delta / (h * h);
  const float128 C =
      1 / (boost::math::constants::pi<float128>() * h * h * (1 - (1 + bb) * exp(-bb)));
  const float128 E = exp(-float128(eta) * eta / (h * h)), H = gauss_moment(h, c, q);
  return {C * (E * H - exp(-bb) * 2 * pow(float128(c), 2 * q + 1) / (2 * q + 1)),
          -2 * C / (h * h) * E * H};
}

TEST(GaussianChordBounds, EveryEntryWithinItsRelativeBound) {
  constexpr double kEps = std::numeric_limits<double>::epsilon();
  for (double b : {1.0, 2.0, 3.0, 4.0, 6.0, 10.0}) {
    for (double h : {1.0, 0.01}) {
      const GaussianKernel k(h, b);
      const double delta = k.support();
      double worst_ratio = 0.0, smallest_margin = HUGE_VAL;
      for (int i_max : {0, 2, 4, 8}) {
        for (int n = 1; n < 400; ++n) {
          const double eta = delta * (2.0 * n / 400 - 1) * (1 - 1e-9),
                       c = std::sqrt((delta - eta) * (delta + eta));
          double w[9], dw[9];
          GaussianChordBounds bounds;
          gaussian_chord_moments(k, eta, c, i_max, i_max, w, dw, &bounds);
          for (int q = 0; 2 * q <= i_max; ++q) {
            const Exact e = exact_chord(k, eta, c, q);
            const double err_w = std::abs(double((float128(w[2 * q]) - e.w) / e.w));
            const double err_dw = std::abs(double((float128(dw[2 * q]) - e.dw) / e.dw));
            EXPECT_LE(err_w, bounds.w[q] + 1e-30)
                << "b " << b << " h " << h << " eta " << eta << " q " << q;
            EXPECT_LE(err_dw, bounds.dw[q] + 1e-30)
                << "b " << b << " h " << h << " eta " << eta << " q " << q;
            worst_ratio = std::max({worst_ratio, err_w / bounds.w[q], err_dw / bounds.dw[q]});
            smallest_margin = std::min(smallest_margin, bounds.dw[q] / std::max(err_dw, kEps / 2));
          }
        }
      }
      std::printf(
          "b %g h %g: largest true / bound %.2f, smallest bound / max(true, eps/2) of W'/r %.1f\n",
          b, h, worst_ratio, smallest_margin);
    }
  }
}

// Long chords, where the Gaussian factor comes from eta itself: the bound is the chord's own
// rounding, 8 to 12 ulps for q <= 2 plus 1.5 (eta/h)^2 ulps, not b^2 of them.
TEST(GaussianChordBounds, LongChordsAreChargedTheirOwnHeightNotB2) {
  constexpr double kEps = std::numeric_limits<double>::epsilon();
  const GaussianKernel k(0.01, 6.0);
  const double delta = k.support(), eta = 0.5 * k.h(), c = std::sqrt((delta - eta) * (delta + eta));
  double w[5], dw[5];
  GaussianChordBounds bounds;
  gaussian_chord_moments(k, eta, c, 4, 4, w, dw, &bounds);
  for (int q = 0; q <= 2; ++q) {
    EXPECT_LT(bounds.dw[q], 16 * kEps) << q;
    EXPECT_LT(bounds.w[q], 16 * kEps) << q;
  }
}

}  // namespace
}  // namespace fsq
