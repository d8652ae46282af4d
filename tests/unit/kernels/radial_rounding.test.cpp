// The radial moments' rounding bounds (kernel.hpp: tail_rounding, inner_rounding), which the
// cone decomposition's estimates charge per node, against float128: the Gaussian's tails and
// inner moments by Boost's float128 incomplete gamma functions (closed forms of the truncated
// Gaussian, eq. B1, with b^2 := delta^2 / h^2 as the kernel forms it), the polynomial kernels'
// by a 30-point Gauss-Legendre rule in float128 on each polynomial piece (exact there). Every
// gap from 1e-8 delta to delta (log- and evenly spaced), orders n <= 6, both weights: the
// worst relative error must stay within the bound.
#include <gtest/gtest.h>

#include <boost/math/quadrature/gauss.hpp>
#include <boost/math/special_functions/gamma.hpp>
#include <boost/multiprecision/float128.hpp>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <vector>

#include "fsq/kernels/kernel.hpp"

namespace fsq {
namespace {

using R = boost::multiprecision::float128;
constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr int kOrders = 6;

/// int_a^b r^{n+1} K dr in float128 for K = W or W'/r (gradient).
using Exact = std::function<R(int n, R a, R b, bool gradient)>;

struct Worst {
  double tail = 0, inner = 0;
};

/// The worst relative errors of k's radial_tails and radial_moments(0, rho) against `exact`.
template <class K>
Worst measure(const K& k, const Exact& exact) {
  const double delta = k.support();
  const R D = delta;
  Worst w;
  constexpr int kGaps = 800;
  for (int s = 0; s < kGaps; ++s) {
    for (double gap :
         {delta * std::pow(10.0, -8.0 * (s + 0.5) / kGaps), delta * (s + 0.5) / kGaps}) {
      double tv[kOrders + 1], td[kOrders + 1], iv[kOrders + 1], id[kOrders + 1];
      k.radial_tails(gap, kOrders, kOrders, tv, td);
      const double rho = delta - gap;
      k.radial_moments(RadialWeight::value, 0.0, rho, kOrders, iv);
      k.radial_moments(RadialWeight::gradient, 0.0, rho, kOrders, id);
      for (int n = 0; n <= kOrders; ++n) {
        for (bool g : {false, true}) {
          const R tail = exact(n, D - R(gap), D, g), inner = exact(n, R(0), R(rho), g);
          w.tail = std::max(w.tail, double(abs((R(g ? td[n] : tv[n]) - tail) / tail)));
          w.inner = std::max(w.inner, double(abs((R(g ? id[n] : iv[n]) - inner) / inner)));
        }
      }
    }
  }
  return w;
}

TEST(RadialRounding, GaussianTailsAndInnerMomentsWithinTheirBounds) {
  for (double b : {1.0, 1.5, 2.0, 3.0, 4.0, 6.0, 8.0, 10.0}) {
    const GaussianKernel k(0.1, b);
    const R H = k.h(), D = k.support(), bb = D * D / (H * H), E = exp(-bb);
    const R A = 1 / (boost::math::constants::pi<R>() * H * H * boost::math::gamma_p(R(2), bb));
    // int r^{n+1} e^{-r^2/h^2} dr = h^{n+2}/2 Gamma(n/2 + 1, r^2/h^2) (upper, unregularised)
    const Exact exact = [&](int n, R a, R c, bool gradient) {
      const R s = R(n) / 2 + 1, za = a * a / (H * H), zc = c * c / (H * H);
      const R gauss = pow(H, n + 2) / 2 *
                      (a == 0 ? boost::math::tgamma_lower(s, zc)
                              : boost::math::tgamma(s, za) - boost::math::tgamma(s, zc));
      if (gradient) return -2 * A / (H * H) * gauss;  // W'/r = -2 A e^{-r^2/h^2} / h^2
      return A * (gauss - E * (pow(c, n + 2) - pow(a, n + 2)) / (n + 2));
    };
    const Worst w = measure(k, exact);
    std::printf(
        "gaussian b = %4.1f: tails %6.2f eps (bound %6.2f), inner %6.2f eps (bound %6.2f)\n", b,
        w.tail / kEps, k.tail_rounding() / kEps, w.inner / kEps, k.inner_rounding() / kEps);
    EXPECT_LE(w.tail, k.tail_rounding()) << "b = " << b;
    EXPECT_LE(w.inner, k.inner_rounding()) << "b = " << b;
  }
}

TEST(RadialRounding, PolynomialKernelsWithinTheirBounds) {
  const double h = 0.1;
  // The quintic's support 3h as held in double is where fsq's kernel vanishes (as the Gaussian's
  // b h, eq. B1); an h with 3h exact makes it the shape's own edge.
  constexpr double kQuinticH = 0.125;
  const R H = h, pi = boost::math::constants::pi<R>();
  // shape w(q) and w'(q) of each polynomial kernel (2-D), its normalisation, its breaks
  struct Shape {
    std::function<R(R)> w, dw;
    R C;
    std::vector<R> breaks;  // in q
  };
  const Shape wendland{[](R q) { return q < 2 ? pow(1 - q / 2, 4) * (2 * q + 1) : R(0); },
                       [](R q) { return q < 2 ? -5 * q * pow(1 - q / 2, 3) : R(0); },
                       7 / (4 * pi * H * H),
                       {R(2)}};
  const Shape spline{
      [](R q) {
        return q < 1   ? 1 - R(1.5) * q * q + R(0.75) * q * q * q
               : q < 2 ? R(0.25) * pow(2 - q, 3)
                       : R(0);
      },
      [](R q) {
        return q < 1 ? -3 * q + R(2.25) * q * q : q < 2 ? R(-0.75) * pow(2 - q, 2) : R(0);
      },
      10 / (7 * pi * H * H),
      {R(1), R(2)}};
  // Wendland C4, C6, Lucy and the quintic spline in the literature's forms (kernel.hpp); the
  // derivatives differentiated by hand
  auto plus = [](R x, int n) { return x > 0 ? R(pow(x, n)) : R(0); };
  const Shape wendland_c4{
      [](R q) { return q < 2 ? pow(1 - q / 2, 6) * (R(35) / 12 * q * q + 3 * q + 1) : R(0); },
      [](R q) { return q < 2 ? -R(14) / 3 * q * pow(1 - q / 2, 5) * (R(5) / 2 * q + 1) : R(0); },
      9 / (4 * pi * H * H),
      {R(2)}};
  const Shape wendland_c6{
      [](R q) {
        return q < 2 ? pow(1 - q / 2, 8) * (4 * q * q * q + R(25) / 4 * q * q + 4 * q + 1) : R(0);
      },
      [](R q) {
        return q < 2 ? -R(11) / 2 * q * pow(1 - q / 2, 7) * (4 * q * q + R(7) / 2 * q + 1) : R(0);
      },
      39 / (14 * pi * H * H),
      {R(2)}};
  const Shape lucy{[](R q) { return q < 1 ? (1 + 3 * q) * pow(1 - q, 3) : R(0); },
                   [](R q) { return q < 1 ? -12 * q * pow(1 - q, 2) : R(0); },
                   5 / (pi * H * H),
                   {R(1)}};
  const Shape quintic{
      [plus](R q) { return plus(3 - q, 5) - 6 * plus(2 - q, 5) + 15 * plus(1 - q, 5); },
      [plus](R q) { return -5 * (plus(3 - q, 4) - 6 * plus(2 - q, 4) + 15 * plus(1 - q, 4)); },
      7 / (478 * pi * R(kQuinticH) * R(kQuinticH)),
      {R(1), R(2), R(3)}};
  auto exact_for = [&](const Shape& s, R hs) -> Exact {
    return [&s, hs](int n, R a, R c, bool gradient) {
      std::vector<R> cuts{a};
      for (R q : s.breaks)
        if (q * hs > a && q * hs < c) cuts.push_back(q * hs);
      cuts.push_back(c);
      R sum = 0;
      for (std::size_t p = 0; p + 1 < cuts.size(); ++p)
        sum += boost::math::quadrature::gauss<R, 30>::integrate(
            [&](R r) {
              return pow(r, n + 1) * s.C * (gradient ? s.dw(r / hs) / (hs * r) : s.w(r / hs));
            },
            cuts[p], cuts[p + 1]);
      return sum;
    };
  };
  const WendlandC2Kernel wk(h);
  const WendlandC4Kernel w4(h);
  const WendlandC6Kernel w6(h);
  const CubicSplineKernel ck(h);
  const QuinticSplineKernel qk(kQuinticH);
  const LucyKernel lk(h);
  for (const auto& [name, w, bound] :
       {std::tuple{"wendland_c2", measure(wk, exact_for(wendland, H)), wk.tail_rounding()},
        std::tuple{"wendland_c4", measure(w4, exact_for(wendland_c4, H)), w4.tail_rounding()},
        std::tuple{"wendland_c6", measure(w6, exact_for(wendland_c6, H)), w6.tail_rounding()},
        std::tuple{"cubic_spline", measure(ck, exact_for(spline, H)), ck.tail_rounding()},
        std::tuple{"quintic_spline", measure(qk, exact_for(quintic, R(kQuinticH))),
                   qk.tail_rounding()},
        std::tuple{"lucy", measure(lk, exact_for(lucy, H)), lk.tail_rounding()}}) {
    std::printf("%s: tails %.2f eps, inner %.2f eps (bound %.2f)\n", name, w.tail / kEps,
                w.inner / kEps, bound / kEps);
    EXPECT_LE(w.tail, bound) << name;
    EXPECT_LE(w.inner, bound) << name;
  }
}

}  // namespace
}  // namespace fsq
