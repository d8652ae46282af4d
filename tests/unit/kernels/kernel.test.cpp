// Kernel invariants: unit mass, moments, derivatives, closed forms.
#include "fsq/kernels/kernel.hpp"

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
          GaussianKernel(h, 1.0), WendlandC2Kernel(h),    WendlandC4Kernel(h),
          WendlandC6Kernel(h),    CubicSplineKernel(h),   QuinticSplineKernel(h),
          LucyKernel(h)};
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
  // 2 pi int_0^delta r W dr = 1: the normalisation is derived from this very moment, so the
  // evidence is the independent adaptive rule on W itself (first assertion). The second
  // (radial_moments against 1) is an identity for the polynomial kernels, whose normalisation is
  // computed by the same exact Gauss-Legendre rule; for the Gaussian it compares the incomplete
  // gamma closed form of the moments with the P(2, b^2) of the normalisation.
  for (double h : {1.0, 0.1, 0.01}) {
    for (const auto& any : all_kernels(h)) {
      std::visit(
          [&](const auto& k) {
            const double mass = 2 * std::numbers::pi *
                                reference_radial(
                                    k, [&](double r) { return r * k.W(r); }, 0.0, k.support());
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
  // Dehnen & Aly (2012), Table 1, in 2-D with their support H = 2h: 9/(pi H^2), 78/(7 pi H^2)
  EXPECT_NEAR(WendlandC4Kernel(h).normalisation() / (9 / (4 * pi * h * h)), 1.0, 4 * kEps);
  EXPECT_NEAR(WendlandC6Kernel(h).normalisation() / (39 / (14 * pi * h * h)), 1.0, 4 * kEps);
  // Morris, Fox & Zhu (1997): 7/(478 pi h^2); Lucy (1977) with support h: 5/(pi h^2)
  EXPECT_NEAR(QuinticSplineKernel(h).normalisation() / (7 / (478 * pi * h * h)), 1.0, 4 * kEps);
  EXPECT_NEAR(LucyKernel(h).normalisation() / (5 / (pi * h * h)), 1.0, 4 * kEps);
}

// The kernels written out here in long double, independently of kernel.cpp, in the factored
// forms of the literature: eq. (B1) (with e^{-q^2} - e^{-b^2} = e^{-b^2} expm1(b^2 - q^2), exact
// near the edge), Wendland C2, C4, C6 and Lucy as (1 - q/q_max)^k times a polynomial of positive
// coefficients, the B-splines as sums of truncated powers; zero for q >= q_max.
long double closed_form_W(const std::string& name, long double h, long double b, long double r) {
  const long double pi = std::numbers::pi_v<long double>, q = r / h, t = 1 - q / 2;
  auto plus = [](long double x, int n) { return x > 0 ? std::pow(x, n) : 0.0L; };
  if (name == "gaussian") {
    if (!(q < b)) return 0.0L;
    const long double norm = pi * h * h * (1 - (1 + b * b) * std::exp(-b * b));
    return std::exp(-b * b) * std::expm1((b - q) * (b + q)) / norm;
  }
  const long double C = 1 / (pi * h * h);
  if (name == "quintic_spline")
    return 7 * C / 478 * (plus(3 - q, 5) - 6 * plus(2 - q, 5) + 15 * plus(1 - q, 5));
  if (name == "lucy") return q < 1 ? 5 * C * std::pow(1 - q, 3) * (1 + 3 * q) : 0.0L;
  if (!(q < 2)) return 0.0L;
  if (name == "wendland_c2") return 7 * C / 4 * std::pow(t, 4) * (2 * q + 1);
  if (name == "wendland_c4") return 9 * C / 4 * std::pow(t, 6) * (35 * q * q / 12 + 3 * q + 1);
  if (name == "wendland_c6")
    return 39 * C / 14 * std::pow(t, 8) * (4 * q * q * q + 25 * q * q / 4 + 4 * q + 1);
  return 10 * C / 7 * (plus(2 - q, 3) - 4 * plus(1 - q, 3)) / 4;  // cubic_spline
}

/// (dW/dr)/r of the polynomial kernels, from the closed forms above differentiated by hand:
/// Wendland C2 -5 C q (1 - q/2)^3, C4 -(14/3) C q (1 - q/2)^5 (5q/2 + 1), C6 -(11/2) C q
/// (1 - q/2)^7 (4q^2 + 7q/2 + 1), Lucy -12 C q (1 - q)^2 (each w'(q), over q h^2); the splines'
/// first pieces divided by q exactly, their outer ones term by term.
long double closed_form_dW_over_r(const std::string& name, long double h, long double r) {
  const long double pi = std::numbers::pi_v<long double>, q = r / h, t = 1 - q / 2;
  const long double C = 1 / (pi * h * h * h * h);  // 1/(pi h^2) over h^2
  if (name == "quintic_spline") {
    if (q < 1) return 7 * C / 478 * (-120 + 120 * q * q - 50 * q * q * q);
    auto plus = [](long double x) { return x > 0 ? std::pow(x, 4) : 0.0L; };
    return q < 3 ? -5 * 7 * C / 478 * (plus(3 - q) - 6 * plus(2 - q)) / q : 0.0L;
  }
  if (name == "lucy") return q < 1 ? -12 * 5 * C * (1 - q) * (1 - q) : 0.0L;
  if (!(q < 2)) return 0.0L;
  if (name == "wendland_c2") return -5 * 7 * C / 4 * std::pow(t, 3);
  if (name == "wendland_c4") return -14 * 9 * C / (3 * 4) * std::pow(t, 5) * (2.5L * q + 1);
  if (name == "wendland_c6")
    return -11 * 39 * C / (2 * 14) * std::pow(t, 7) * (4 * q * q + 3.5L * q + 1);
  return q <= 1 ? 10 * C / 7 * (2.25L * q - 3) : -0.75L * 10 * C / 7 * (2 - q) * (2 - q) / q;
}

TEST(Kernel, ValuesMatchTheirClosedFormsAndVanishBeyondTheSupport) {
  // h = 0.5 keeps delta = b h exact for every b here, so both sides see the same support.
  // Tolerance 16 eps of the value: a handful of roundings in each (the Gaussian's expm1 form
  // keeps its relative accuracy up to the edge, the polynomials are evaluated by Horner).
  int compared = 0;
  for (const auto& any : all_kernels(0.5)) {
    std::visit(
        [&](const auto& k) {
          const long double b = k.support() / k.h();
          for (double f : {0.0, 0.1, 0.3, 0.5, 0.77, 0.9, 0.999, 1 - 1e-6}) {
            const double r = f * k.support();
            const long double ref = closed_form_W(k.name(), k.h(), b, r);
            EXPECT_NEAR(k.W(r), double(ref), 16 * kEps * double(ref)) << k.name() << " r=" << r;
            EXPECT_GT(k.W(r), 0.0) << k.name() << " r=" << r;
            ++compared;
          }
          // compact support: zero on and beyond the circle (a definition; the code returns 0 for
          // r >= delta, so these three hold by construction and guard only against its removal)
          EXPECT_EQ(k.W(k.support()), 0.0);
          EXPECT_EQ(k.W(2 * k.support()), 0.0);
          EXPECT_EQ(k.dW(k.support() * 1.5), 0.0);
        },
        any);
  }
  EXPECT_EQ(compared, 10 * 8);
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
            // an identity (the Gaussian's dW is r dW_over_r by definition in kernel.cpp): the
            // two entry points stay consistent for the polynomial kernels' separate code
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
                const double l1 = reference_radial(
                    k, [&](double r) { return std::abs(f(r)); }, a, b);
                const double fmax = std::max(std::abs(f(a)), std::abs(f(b)));
                EXPECT_NEAR(m[n], ref, 1e-14 * l1 + 4 * kEps * d * fmax)
                    << k.name() << " n=" << n << " [" << a << "," << b << "]";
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
  EXPECT_THROW(LucyKernel(0.0), std::invalid_argument);
  try {
    make_kernel("gaussian", -2.0);
    ADD_FAILURE() << "h = -2 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("h"), std::string::npos);
  }
}

}  // namespace
}  // namespace fsq

#include "fsq/moments/chord_moments.hpp"
#include "fsq/numerics/format.hpp"

namespace fsq {
namespace {

TEST(ChordMoments, PolynomialKernelsMatchAnIndependentRuleOnTheirClosedForms) {
  // chord_moments (int xi^i K(sqrt(xi^2 + eta^2)) d xi over the chord, K = W or W'/r) for the
  // polynomial kernels against Boost's adaptive Gauss-Kronrod in long double on the closed forms
  // above (not kernel.cpp), split where the chord crosses the splines' inner circles; chords at
  // heights |eta| <= 0.74 delta, both weights, every highest order i_max <= 8 a caller may ask.
  // Tolerance: the estimate plus 1e-14 of the scale c^i |I_0| (an upper bound of int |xi^i K| up
  // to the sign changes of K), and, whatever the estimate says, 1e-13 of the scale. (The estimate
  // alone falls short on the W'/r chord through the kernel centre, eta = 0, by up to 4x, ~40 eps
  // of the moment: likely the rounding of r = sqrt(delta^2 - s) near xi = 0, which it does not
  // count; the worst ratio of the difference to the estimate is printed.)
  // chord_moments takes its closed form (binomial sums, the asinh recurrence) where that form's
  // round-off bound is below 1e-14 of every moment, else the adaptive rule of chord_moments.cpp;
  // both paths are held to the same reference, and the count of each is printed.
  using Rule = boost::math::quadrature::gauss_kronrod<long double, 61>;
  int closed_form = 0, adaptive = 0;
  double worst_ratio = 0;
  std::string worst_at;
  auto check = [&](const PiecewisePolynomialKernel& k) {
    const double delta = k.support();
    for (double f : {0.0, 1e-9, 1e-3, 0.1, 0.37, 0.5, 0.74}) {
      for (double sign : {1.0, -1.0}) {
        const double eta = sign * f * delta, c = std::sqrt((delta - eta) * (delta + eta));
        std::vector<long double> cuts{0.0L};
        for (double rk : k.breakpoints())
          if (rk > std::abs(eta) && rk < delta)
            cuts.push_back(std::sqrt((long double)rk * rk - (long double)eta * eta));
        cuts.push_back(c);
        for (auto weight : {RadialWeight::value, RadialWeight::gradient}) {
          double reference[9] = {};  // the even orders; the odd ones vanish by symmetry
          for (int i = 0; i <= 8; i += 2)
            for (std::size_t p = 0; p + 1 < cuts.size(); ++p)
              reference[i] += double(Rule::integrate(
                  [&](long double xi) {
                    const long double r = std::sqrt(xi * xi + (long double)eta * eta);
                    const long double K = weight == RadialWeight::value
                                              ? closed_form_W(k.name(), k.h(), 0, r)
                                              : closed_form_dW_over_r(k.name(), k.h(), r);
                    return 2 * std::pow(xi, i) * K;  // the chord is symmetric: twice [0, c]
                  },
                  cuts[p], cuts[p + 1], 8, 1e-17L));
          for (int i_max = 0; i_max <= 8; ++i_max) {
            double value[9], error[9], fallback[9], fallback_err[9];
            chord_moments(k, weight, eta, c, i_max, value, error);
            polynomial_chord_adaptive(k, weight, eta, c, i_max, fallback, fallback_err);
            bool same = true;
            for (int i = 0; i <= i_max; i += 2) same = same && value[i] == fallback[i];
            ++(same ? adaptive : closed_form);
            for (int i = 0; i <= i_max; i += 2) {
              const double ref = reference[i], scale = std::abs(reference[0]) * std::pow(c, i);
              const std::string where = k.name() + " eta/delta=" + std::to_string(eta / delta) +
                                        " i=" + std::to_string(i) + " of " + std::to_string(i_max);
              EXPECT_NEAR(value[i], ref, error[i] + 1e-14 * scale) << where;
              EXPECT_NEAR(value[i], ref, 1e-13 * scale) << where;
              if (error[i] > 0 && std::abs(value[i] - ref) / error[i] > worst_ratio) {
                worst_ratio = std::abs(value[i] - ref) / error[i];
                worst_at =
                    where + (weight == RadialWeight::value ? " W" : " W'/r") + ": |difference| " +
                    format_number("%.2g", std::abs(value[i] - ref) / scale) + " of the scale";
              }
            }
          }
        }
      }
    }
  };
  check(WendlandC2Kernel(0.4));
  check(WendlandC4Kernel(0.4));
  check(WendlandC6Kernel(0.4));
  check(CubicSplineKernel(0.4));
  check(QuinticSplineKernel(0.4));
  check(LucyKernel(0.4));
  std::printf(
      "%d requests by the closed form, %d by the adaptive rule; "
      "worst |fsq - ref| / estimate %.3g (%s)\n",
      closed_form, adaptive, worst_ratio, worst_at.c_str());
  EXPECT_EQ(closed_form + adaptive, 6 * 7 * 2 * 2 * 9);
}

}  // namespace
}  // namespace fsq
