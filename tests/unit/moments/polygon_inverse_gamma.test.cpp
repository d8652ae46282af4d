// The C and D forms inside a polygon (polygon_inverse_gamma_moments.hpp) against independent
// algorithms:
//  - Gamma(x*) in closed form (Owen's T per side) against the adaptive cone decomposition
//    (support_moments) near corners of a convex and of a concave polygon;
//  - the band moments J_ij near one side of a large square against the flat surface's
//    (inverse_gamma_moments.hpp: chord moments, a Gamma table in the depth);
//  - J_ij near a convex and a reflex corner against Cartesian Gauss-Legendre (Boost's nodes, two
//    orders; polar adaptive Gauss-Kronrod in fsq), split where Gamma(x*) is not smooth;
//  - the Oracle's C and D forms in a square: the same as the flat surface's.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <boost/math/quadrature/gauss.hpp>
#include <boost/math/special_functions/owens_t.hpp>
#include <boost/multiprecision/float128.hpp>
#include <cmath>
#include <cstdio>
#include <limits>
#include <nlohmann/json.hpp>
#include <numbers>
#include <random>
#include <vector>

#include "fsq/moments/flat_inverse_gamma_moments.hpp"
#include "fsq/moments/flat_moments.hpp"
#include "fsq/moments/gamma_table.hpp"
#include "fsq/moments/polygon_inverse_gamma_moments.hpp"
#include "fsq/moments/support_moments.hpp"
#include "fsq/oracle/oracle.hpp"
#include "fsq/oracle/scene.hpp"

namespace {

using fsq::PolygonSurface;
using fsq::Vec2;

constexpr double kH = 1.0, kB = 3.0, kDelta = kH * kB;
const fsq::AnyKernel kKernel = fsq::make_kernel("gaussian", kH, kB);
const fsq::GaussianKernel& gaussian() { return std::get<fsq::GaussianKernel>(kKernel); }

// The square [-50, 50] x [-100, 0]: its top side is the flat surface for points near (0, 0).
const PolygonSurface kBigSquare{{{-50, -100}, {50, -100}, {50, 0}, {-50, 0}}};
// A corner square [-10, 0]^2 (vertex (0, 0)) and an L (the reflex vertex at (0, 0)).
const PolygonSurface kSquare{{{-10, -10}, {0, -10}, {0, 0}, {-10, 0}}};
const PolygonSurface kL{{{-10, -10}, {10, -10}, {10, 0}, {0, 0}, {0, 10}, {-10, 10}}};

// Gamma by the cone decomposition. Gamma alone ({0, -1, -1}) would take the Gaussian polygon's
// fast path, which is the very Owen's T closed form tested against this: the surface table asked
// too ({0, -1, 0}) keeps the cone decomposition, and the count of its nodes shows it (the fast
// path counts one; a point whose support meets no side, none).
double cone_gamma(const PolygonSurface& p, Vec2 x, double* error = nullptr,
                  int* evaluations = nullptr) {
  const auto m = fsq::support_moments(kKernel, p, x, {0, -1, 0}, 1e-15);
  EXPECT_NE(m.evaluations, 1) << "the cone decomposition, not the closed form";
  if (error) *error = m.W.error(0, 0);
  if (evaluations) *evaluations = m.evaluations;
  return m.W.value(0, 0);
}

// The closed form's Owen's T runs in double, without Boost's promotion to long double; its bound
// (polygon_inverse_gamma_moments.cpp) allows 2 eps absolute a T value. Checked here against
// float128 Owen's T over the arguments a side can give: h = sqrt2 |c|/h_kernel in [0, 3 sqrt2]
// (|c| < delta = 3 h), |a| = |s|/|c| log-uniform over [1e-8, 1e4], both signs.
TEST(PolygonGammaComplement, DoubleOwensTWithinTwoEpsAbsolute) {
  using boost::multiprecision::float128;
  using Policy = boost::math::policies::policy<boost::math::policies::promote_double<false>>;
  constexpr double kEps = std::numeric_limits<double>::epsilon();
  std::mt19937_64 rng(20261215);
  std::uniform_real_distribution<double> uh(0.0, 3 * std::numbers::sqrt2), ulog(-8.0, 4.0);
  double worst = 0.0;
  for (int i = 0; i < 20000; ++i) {
    const double h = uh(rng), a = (i % 2 == 0 ? 1 : -1) * std::pow(10.0, ulog(rng));
    const double fast = boost::math::owens_t(h, a, Policy());
    const float128 exact = boost::math::owens_t(float128(h), float128(a));
    worst = std::max(worst, std::abs(double(float128(fast) - exact)));
  }
  std::printf("double Owen's T: worst absolute error %.3g (%.2f eps)\n", worst, worst / kEps);
  EXPECT_LE(worst, 2 * kEps);
}

// Closed form against the cone decomposition, |difference| within the two bounds (+ 2 eps).
TEST(PolygonGammaComplement, AgreesWithTheConeDecompositionNearCorners) {
  double worst = 0.0;
  int n = 0, near_a_side = 0;
  for (const PolygonSurface* p : {&kSquare, &kL})
    for (double px = -4.0; px <= 4.0; px += 0.37)
      for (double py = -4.0; py <= 4.0; py += 0.41) {
        const Vec2 x{px, py};
        if (!fsq::in_fluid(*p, x, kDelta)) continue;
        double e_cone = 0.0;
        int evaluations = 0;
        const double gamma = cone_gamma(*p, x, &e_cone, &evaluations);
        near_a_side += evaluations > 1;
        const auto [complement, e_closed, magnitude] =
            fsq::polygon_gamma_complement(gaussian(), *p, x);
        const double diff = std::abs((1 - complement) - gamma);
        EXPECT_LE(diff, e_cone + e_closed + 4e-16) << "x = (" << px << ", " << py << ")";
        // and, whatever the bounds say, within 1e-14 (Gamma is of size 1; the cone
        // decomposition is asked 1e-15, the closed form errs by a few eps a side)
        EXPECT_LE(diff, 1e-14) << "x = (" << px << ", " << py << ")";
        worst = std::max(worst, diff);
        ++n;
      }
  std::printf(
      "1 - Gamma in closed form vs the cone decomposition, %d points near a convex and a reflex "
      "corner (%d with a side in the support): worst |difference| %.2g\n",
      n, near_a_side, worst);
  EXPECT_GT(n, 300);
  EXPECT_GT(near_a_side, 200);
}

// nu_ij - mu_ij = J_ij for order 3 at x from fsq's polygon path.
std::vector<double> polygon_J(const PolygonSurface& p, Vec2 x, int order,
                              std::vector<double>* error, double* mu00) {
  const auto m = fsq::support_moments(kKernel, p, x, {0, order, -1}, 1e-14);
  const auto nu = fsq::polygon_inverse_gamma_moments(kKernel, p, x, m.dW, order, 1e-14);
  EXPECT_TRUE(nu.converged);
  std::vector<double> J;
  error->clear();
  for (int i = 0; i <= order; ++i)
    for (int j = 0; i + j <= order; ++j) {
      J.push_back(nu.nu.value(i, j) - m.dW.value(i, j));
      error->push_back(nu.nu.error(i, j));
    }
  *mu00 = std::abs(m.dW.value(0, 0));
  return J;
}

TEST(PolygonInverseGamma, NearOneSideOfABigSquareIsTheFlatSurface) {
  const fsq::GammaTable table(kKernel);
  constexpr int kOrder = 3;
  double worst = 0.0;
  for (double depth : {0.0, 0.4, 1.7, 2.9, 3.0, 3.6, 5.2, 5.99}) {
    const Vec2 x{0.3, -depth};
    std::vector<double> err;
    double mu00 = 0.0;
    const auto J = polygon_J(kBigSquare, x, kOrder, &err, &mu00);
    const auto flat = fsq::flat_moments(kKernel, depth, {0, kOrder, -1}, 1e-14);
    const auto nu = fsq::inverse_gamma_moments(kKernel, table, depth, flat.dW, kOrder, 1e-14);
    std::size_t q = 0;
    for (int i = 0; i <= kOrder; ++i)
      for (int j = 0; i + j <= kOrder; ++j, ++q) {
        const double flat_J = nu.nu.value(i, j) - flat.dW.value(i, j);
        const double diff = std::abs(J[q] - flat_J);
        const double scale = std::pow(kDelta, i + j) * mu00;
        // the two estimates bound the difference (plus the subtraction of mu: 4 eps mu00
        // delta^{i+j})
        EXPECT_LE(diff, err[q] + nu.nu.error(i, j) + 4e-16 * scale)
            << "depth " << depth << " J_" << i << j;
        // and the accuracy asked of nu, 1e-13 of delta^{i+j} |mu_00|, by both estimates
        EXPECT_LE(err[q], 1e-13 * scale) << "depth " << depth << " J_" << i << j;
        EXPECT_LE(nu.nu.error(i, j), 1e-13 * scale) << "depth " << depth << " J_" << i << j;
        worst = std::max(worst, diff / scale);
      }
  }
  std::printf(
      "J_ij near a side of a large square vs the flat surface: worst |diff| / (delta^(i+j) "
      "|mu_00|) = %.2g\n",
      worst);
}

// The other kernels take Gamma(x*) from the cone decomposition and have loci at their breakpoint
// radius too (the cubic spline's r = h): the same comparison at one depth whose support crosses
// the locus at distance h from the side (slow: an adaptive Gamma a node).
TEST(PolygonInverseGamma, CubicSplineNearASideIsTheFlatSurface) {
  const fsq::AnyKernel spline = fsq::make_kernel("cubic_spline", 1.0);
  const double depth = 2.6, support = 2.0;
  const Vec2 x{0.3, -depth};
  const auto m = fsq::support_moments(spline, kBigSquare, x, {0, 2, -1}, 1e-14);
  const auto nu = fsq::polygon_inverse_gamma_moments(spline, kBigSquare, x, m.dW, 2, 1e-14);
  EXPECT_TRUE(nu.converged);
  const fsq::GammaTable table(spline);
  const auto flat = fsq::flat_moments(spline, depth, {0, 2, -1}, 1e-14);
  const auto ref = fsq::inverse_gamma_moments(spline, table, depth, flat.dW, 2, 1e-14);
  const double mu00 = std::abs(m.dW.value(0, 0));
  for (int i = 0; i <= 2; ++i)
    for (int j = 0; i + j <= 2; ++j) {
      const double scale = std::pow(support, i + j) * mu00;
      EXPECT_LE(std::abs(nu.nu.value(i, j) - ref.nu.value(i, j)),
                nu.nu.error(i, j) + ref.nu.error(i, j) + 4e-16 * scale)
          << "nu_" << i << j;
      // both estimates within the accuracy asked, 1e-13 of delta^{i+j} |mu_00|
      EXPECT_LE(nu.nu.error(i, j), 1e-13 * scale) << "nu_" << i << j;
      EXPECT_LE(ref.nu.error(i, j), 1e-13 * scale) << "nu_" << i << j;
    }
}

// Independent J_ij, i + j <= 1: Cartesian x* = (X, Y), X outer and Y inner, each piece between
// the loci where the integrand is not smooth (the support circle about x, the lines at distance
// 0 and delta from the sides through the vertex at the origin, the circle of radius delta about
// it) by an N-point Gauss-Legendre rule (Boost's nodes) after t = a + (b - a)(1 - cos u)/2 (the
// square roots where the pieces' ends meet become analytic). Gamma(x*) in closed form, which the
// first test holds to the cone decomposition (the cone decomposition here would be far slower).
// Returns J_00, J_01, J_10 (fsq's order).
template <int N>
std::array<double, 3> reference_J(const PolygonSurface& p, Vec2 x) {
  using Rule = boost::math::quadrature::gauss<double, N>;
  // the N nodes and weights of [a, b] after the cos map
  auto rule = [](double a, double b, auto&& f) {
    const auto& z = Rule::abscissa();
    const auto& w = Rule::weights();
    for (std::size_t k = 0; k < z.size(); ++k)
      for (double sgn : {-1.0, 1.0}) {
        if (z[k] == 0.0 && sgn > 0) continue;
        const double u = 0.5 * std::numbers::pi * (1 + sgn * z[k]);
        const double t = a + (b - a) * 0.5 * (1 - std::cos(u));
        f(t, w[k] * 0.5 * std::numbers::pi * 0.5 * (b - a) * std::sin(u));
      }
  };
  const auto& k = gaussian();
  std::vector<double> xs{x[0] - kDelta, x[0] + kDelta, 0.0, -kDelta, kDelta};
  for (double Y : {0.0, -kDelta, kDelta}) {  // the support circle meets the horizontal loci
    const double dy = Y - x[1];
    if (std::abs(dy) < kDelta)
      for (double sgn : {-1.0, 1.0})
        xs.push_back(x[0] + sgn * std::sqrt(kDelta * kDelta - dy * dy));
  }
  const double D = std::hypot(x[0], x[1]);  // and the vertex circle (both of radius delta)
  if (D > 0 && D < 2 * kDelta) {
    const double across = std::sqrt(kDelta * kDelta - D * D / 4);
    for (double sgn : {-1.0, 1.0}) xs.push_back(x[0] / 2 + sgn * across * (-x[1] / D));
  }
  std::sort(xs.begin(), xs.end());
  std::array<double, 3> J{0.0, 0.0, 0.0};
  for (std::size_t a = 0; a + 1 < xs.size(); ++a) {
    const double X0 = std::max(xs[a], x[0] - kDelta), X1 = std::min(xs[a + 1], x[0] + kDelta);
    if (!(X1 > X0)) continue;
    rule(X0, X1, [&](double X, double wx) {
      const double dx = X - x[0];
      const double half = std::sqrt(std::max((kDelta - dx) * (kDelta + dx), 0.0));
      std::vector<double> ys{x[1] - half, x[1] + half, 0.0, -kDelta, kDelta};
      if (std::abs(X) < kDelta)
        for (double sgn : {-1.0, 1.0}) ys.push_back(sgn * std::sqrt((kDelta - X) * (kDelta + X)));
      std::sort(ys.begin(), ys.end());
      for (std::size_t b = 0; b + 1 < ys.size(); ++b) {
        const double Y0 = std::max(ys[b], x[1] - half), Y1 = std::min(ys[b + 1], x[1] + half);
        if (!(Y1 > Y0) || !fsq::in_fluid(p, {X, 0.5 * (Y0 + Y1)}, kDelta)) continue;
        rule(Y0, Y1, [&](double Y, double wy) {
          const double g = 1 - fsq::polygon_gamma_complement(k, p, {X, Y}).value;
          const double xi = X - x[0], eta = Y - x[1];
          const double f = wx * wy * k.dW_over_r(std::hypot(xi, eta)) * (1 - g) / g;
          J[0] += f;
          J[1] += f * eta;
          J[2] += f * xi;
        });
      }
    });
  }
  return J;
}

TEST(PolygonInverseGamma, NearAConvexAndAReflexCornerAgainstCartesianGaussLegendre) {
  double worst = 0.0;
  struct Case {
    const PolygonSurface* p;
    Vec2 x;
    const char* name;
  };
  for (const Case& c :
       {Case{&kSquare, {-0.7, -1.1}, "convex corner"}, Case{&kL, {0.8, -0.6}, "reflex corner"}}) {
    std::vector<double> err;
    double mu00 = 0.0;
    const auto J = polygon_J(*c.p, c.x, 1, &err, &mu00);
    const auto coarse = reference_J<30>(*c.p, c.x), fine = reference_J<40>(*c.p, c.x);
    for (std::size_t q = 0; q < 3; ++q) {
      const double scale = (q == 0 ? 1.0 : kDelta) * mu00;
      const double ref_error = std::abs(fine[q] - coarse[q]), diff = std::abs(J[q] - fine[q]);
      std::printf("%s J[%zu]: fsq %.16g +- %.1e, reference %.16g (30 vs 40 nodes: %.1e)\n", c.name,
                  q, J[q], err[q], fine[q], ref_error);
      // the reference converged (its two rules agree to 1e-13 of the scale), and fsq is within
      // its estimate plus the reference's difference (and rounding)
      EXPECT_LE(ref_error, 1e-13 * scale) << c.name << " component " << q;
      EXPECT_LE(diff, err[q] + ref_error + 1e-15 * scale) << c.name << " component " << q;
      // fsq's estimate within the accuracy asked (1e-14 of the scale, with room: 1e-13)
      EXPECT_LE(err[q], 1e-13 * scale) << c.name << " component " << q;
      worst = std::max(worst, diff / scale);
    }
  }
  std::printf(
      "J_ij near corners vs Cartesian Gauss-Legendre: worst |diff| / (delta^(i+j) |mu_00|) = "
      "%.2g\n",
      worst);
}

// The Oracle's C and D forms in the big square equal the flat surface's (eqs. 40, 44): two
// algorithms (polar band with Owen's T per side; chord moments with the flat Gamma table),
// within their estimates and, whatever those say, within 1e-13 of the natural scale P/h of the
// quadratic fields (P = the largest of their bounds over the support; h = 1).
TEST(PolygonInverseGamma, OracleFormsInASquareAreTheFlatOnes) {
  const nlohmann::json base = {{"kernel", {{"type", "gaussian"}, {"h", kH}, {"b", kB}}},
                               {"points", {{0.3, 0.0}, {0.3, -0.8}, {0.3, -3.2}}},
                               {"p", "-y*(1 + x + y)"},
                               {"u", {"x^2 + x*y + y^2", "x^2 - 2*x*y + y^2"}},
                               {"quantities", {"gradp:C,D", "divu:C"}}};
  nlohmann::json square = base;
  square["surface"] = {{"type", "polygon"},
                       {"vertices", {{-50, -100}, {50, -100}, {50, 0}, {-50, 0}}}};
  const fsq::Oracle flat(fsq::parse_scene(base)), poly(fsq::parse_scene(square));
  for (const auto& x : fsq::parse_scene(base).points) {
    const auto a = poly.evaluate(x), b = flat.evaluate(x);
    EXPECT_TRUE(a.converged);
    ASSERT_EQ(a.gradp.size(), 2u);
    ASSERT_EQ(b.gradp.size(), 2u);
    ASSERT_EQ(a.divu.size(), 1u);
    ASSERT_EQ(b.divu.size(), 1u);
    const fsq::Scene s = fsq::parse_scene(base);
    const double bound = std::max({s.p.shifted(x[0], x[1]).abs_bound(kDelta),
                                   s.u.shifted(x[0], x[1]).abs_bound(kDelta),
                                   s.v.shifted(x[0], x[1]).abs_bound(kDelta)});
    const double scale = bound / kH;
    for (std::size_t f = 0; f < a.gradp.size(); ++f) {
      ASSERT_EQ(a.gradp[f].first, b.gradp[f].first);
      for (int c = 0; c < 2; ++c) {
        const double diff = std::abs(a.gradp[f].second.value[c] - b.gradp[f].second.value[c]);
        EXPECT_LE(diff, a.gradp[f].second.error + b.gradp[f].second.error);
        EXPECT_LE(diff, 1e-13 * scale);
      }
    }
    for (std::size_t f = 0; f < a.divu.size(); ++f) {
      const double diff = std::abs(a.divu[f].second.value - b.divu[f].second.value);
      EXPECT_LE(diff, a.divu[f].second.error + b.divu[f].second.error);
      EXPECT_LE(diff, 1e-13 * scale);
    }
  }
}

}  // namespace
