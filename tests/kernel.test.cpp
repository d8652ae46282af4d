// Kernel invariants: unit mass, moments, derivatives, closed forms.
#include "fsq/kernel.hpp"

#include <gtest/gtest.h>

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <cmath>
#include <limits>
#include <numbers>

namespace fsq {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

std::vector<AnyKernel> all_kernels(double h) {
  return {GaussianKernel(h, 3.0), GaussianKernel(h, 2.0), GaussianKernel(h, 4.0),
          GaussianKernel(h, 1.0), WendlandC2Kernel(h), CubicSplineKernel(h)};
}

// Reference: adaptive Gauss-Kronrod (Boost) of the kernel itself, split at its breakpoints.
template <class K, class F>
double reference_radial(const K& k, F f, double a, double b) {
  std::vector<double> cuts{a};
  for (double r : k.breakpoints())
    if (r > a && r < b) cuts.push_back(r);
  cuts.push_back(b);
  double s = 0;
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i)
    s += boost::math::quadrature::gauss_kronrod<double, 61>::integrate(f, cuts[i], cuts[i + 1], 4,
                                                                       1e-17);
  return s;
}

TEST(Kernel, UnitMassOverTheFullDiscForEveryKernelAndH) {
  // 2 pi int_0^delta r W dr = 1 by construction; checked by an independent adaptive rule.
  for (double h : {1.0, 0.1, 0.01}) {
    for (const auto& any : all_kernels(h)) {
      std::visit(
          [&](const auto& k) {
            const double mass = 2 * std::numbers::pi *
                                reference_radial(k, [&](double r) { return r * k.W(r); }, 0.0,
                                                 k.support());
            EXPECT_NEAR(mass, 1.0, 20 * kEps) << k.name() << " h=" << h;
            double m[1];
            k.radial_moments(RadialWeight::value, 0.0, k.support(), 0, m);
            EXPECT_NEAR(2 * std::numbers::pi * m[0], 1.0, 8 * kEps) << k.name();
          },
          any);
    }
  }
}

TEST(Kernel, DerivedNormalisationsMatchTheLiterature) {
  const double h = 0.37, pi = std::numbers::pi;
  // eq. (B1): 1 / (pi h^2 [1 - (1 + b^2) e^{-b^2}])
  EXPECT_NEAR(GaussianKernel(h, 3).normalisation() * pi * h * h * (1 - 10 * std::exp(-9.0)), 1.0,
              4 * kEps);
  EXPECT_NEAR(WendlandC2Kernel(h).normalisation() / (7 / (4 * pi * h * h)), 1.0, 4 * kEps);
  EXPECT_NEAR(CubicSplineKernel(h).normalisation() / (10 / (7 * pi * h * h)), 1.0, 4 * kEps);
}

TEST(Kernel, ZeroOnAndBeyondTheSupportCircle) {
  for (const auto& any : all_kernels(0.5)) {
    std::visit(
        [](const auto& k) {
          EXPECT_EQ(k.W(k.support()), 0.0);
          EXPECT_EQ(k.W(2 * k.support()), 0.0);
          EXPECT_EQ(k.dW(k.support() * 1.5), 0.0);
          EXPECT_GT(k.W(0.999 * k.support()), 0.0);
        },
        any);
  }
}

TEST(Kernel, DerivativeMatchesCentralDifferences) {
  // Richardson-extrapolated central differences; tolerance 1e-9 relative to max|W'| (the
  // difference formula's own error at step 1e-3 h, extrapolated, is ~1e-12).
  for (const auto& any : all_kernels(0.7)) {
    std::visit(
        [](const auto& k) {
          const double hs = 1e-3 * k.h();
          for (double q = 0.05; q < k.support() / k.h() - 0.05; q += 0.0973) {
            const double r = q * k.h();
            auto d = [&](double s) { return (k.W(r + s) - k.W(r - s)) / (2 * s); };
            const double fd = (4 * d(hs / 2) - d(hs)) / 3;
            EXPECT_NEAR(k.dW(r), fd, 1e-9 * std::abs(k.dW_over_r(0.0)) * k.h()) << k.name() << q;
            EXPECT_NEAR(k.dW_over_r(r) * r, k.dW(r), 4 * kEps * std::abs(k.dW(r)) + 1e-300);
          }
        },
        any);
  }
}

TEST(Kernel, RadialMomentsMatchAnIndependentAdaptiveRule) {
  // out[n] = int r^{n+1} K dr against Boost's adaptive Gauss-Kronrod, for full, inner, outer
  // and short intervals; tolerance 1e-14 relative to int |r^{n+1} K| over the interval, plus the
  // conditioning of the integrand itself: a node r carries a rounding error eps r, which near the
  // support edge moves f = r^{n+1} K by eps r |f'| (both rules see it; ~ 4 eps delta max|f|).
  for (const auto& any : all_kernels(0.3)) {
    std::visit(
        [](const auto& k) {
          const double d = k.support();
          const std::pair<double, double> intervals[] = {
              {0, d}, {0, 0.3 * d}, {0.2 * d, 0.9 * d}, {0.7 * d, d}, {d * (1 - 1e-6), d}};
          for (auto [a, b] : intervals) {
            for (auto weight : {RadialWeight::value, RadialWeight::gradient}) {
              double m[9];
              k.radial_moments(weight, a, b, 8, m);
              for (int n = 0; n <= 8; ++n) {
                auto f = [&](double r) {
                  return std::pow(r, n + 1) *
                         (weight == RadialWeight::value ? k.W(r) : k.dW_over_r(r));
                };
                const double ref = reference_radial(k, f, a, b);
                const double l1 = reference_radial(k, [&](double r) { return std::abs(f(r)); }, a, b);
                const double fmax = std::max(std::abs(f(a)), std::abs(f(b)));
                EXPECT_NEAR(m[n], ref, 1e-14 * l1 + 4 * kEps * d * fmax) << k.name() << " n=" << n << " [" << a << ","
                                                   << b << "]";
              }
            }
          }
        },
        any);
  }
}

TEST(Kernel, BadParametersAreRejectedWithTheirName) {
  EXPECT_THROW(GaussianKernel(0.0, 3), std::invalid_argument);
  EXPECT_THROW(GaussianKernel(-1.0, 3), std::invalid_argument);
  EXPECT_THROW(GaussianKernel(1.0, std::nan("")), std::invalid_argument);
  EXPECT_THROW(GaussianKernel(1.0, 30.0), std::invalid_argument);
  EXPECT_THROW(WendlandC2Kernel(std::numeric_limits<double>::infinity()), std::invalid_argument);
  EXPECT_THROW(make_kernel("quintic", 1.0), std::invalid_argument);
  try {
    make_kernel("gaussian", -2.0);
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("h"), std::string::npos);
  }
}

}  // namespace
}  // namespace fsq

#include "fsq/chord_moments.hpp"

namespace fsq {
namespace {

TEST(ChordMoments, PolynomialClosedFormMatchesTheAdaptiveRule) {
  // The closed form (binomial sums and the asinh recurrence) against adaptive Gauss-Kronrod of the
  // kernel itself, for chords at heights |eta| <= 0.75 delta (where the closed form is used), both
  // weights, i <= 8; tolerance: the larger of the two error estimates plus 1e-14 of the scale
  // c^i |I_0| (an upper bound of int |xi^i K| up to the sign changes of K).
  auto check = [](const auto& k) {
    const double delta = k.support();
    for (double f : {0.0, 1e-9, 1e-3, 0.1, 0.37, 0.5, 0.74}) {
      for (double sign : {1.0, -1.0}) {
        const double eta = sign * f * delta, c = std::sqrt((delta - eta) * (delta + eta));
        for (auto weight : {RadialWeight::value, RadialWeight::gradient}) {
          double closed[9], closed_err[9], adaptive[9], adaptive_err[9];
          chord_moments(k, weight, eta, c, 8, closed, closed_err);
          polynomial_chord_adaptive(k, weight, eta, c, 8, adaptive, adaptive_err);
          for (int i = 0; i <= 8; i += 2) {
            const double scale = std::abs(adaptive[0]) * std::pow(c, i);
            EXPECT_NEAR(closed[i], adaptive[i],
                        std::max(closed_err[i], adaptive_err[i]) + 1e-14 * scale)
                << k.name() << " eta/delta=" << eta / delta << " i=" << i;
          }
        }
      }
    }
  };
  check(WendlandC2Kernel(0.4));
  check(CubicSplineKernel(0.4));
}

}  // namespace
}  // namespace fsq
