// Closed forms and claims that the flat-surface oracle must reproduce exactly (PAPER_NOTES §2, §6).
// Tolerances are small multiples of eps = 2.2e-16 relative to the natural scale of the value
// (1 for Gamma, 1/h for gradients of Gamma, P/h for field gradients, P = max |field| on the support).
#include <gtest/gtest.h>

#include <boost/math/quadrature/gauss.hpp>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>

#include "fsq/flat_moments.hpp"
#include "fsq/flat_oracle.hpp"
#include "fsq/gamma_table.hpp"
#include "fsq/scene.hpp"

namespace fsq {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

std::vector<std::pair<std::string, double>> kernel_configs() {
  return {{"gaussian", 3.0}, {"gaussian", 2.0}, {"gaussian", 4.0}, {"wendland_c2", 0}, {"cubic_spline", 0}};
}

Scene make_scene(const std::string& kernel, double b, double h, std::vector<std::array<double, 2>> pts,
                 const std::string& p = "-y", std::array<std::string, 2> u = {"x", "-y"}) {
  nlohmann::json k{{"type", kernel}, {"h", h}};
  if (kernel == "gaussian") k["b"] = b;
  nlohmann::json points = nlohmann::json::array();
  for (auto& x : pts) points.push_back({x[0], x[1]});
  return parse_scene({{"kernel", k}, {"points", points}, {"p", p}, {"u", {u[0], u[1]}}});
}

double support(const Scene& s) {
  return std::visit([](const auto& k) { return k.support(); }, s.kernel);
}

const VectorEstimate& gradp(const PointResult& r, GradientForm f) {
  for (const auto& [g, e] : r.gradp)
    if (g == f) return e;
  throw std::runtime_error("form not computed");
}
const ScalarEstimate& divu(const PointResult& r, DivergenceForm f) {
  for (const auto& [g, e] : r.divu)
    if (g == f) return e;
  throw std::runtime_error("form not computed");
}

TEST(FlatOracle, CheckValuesOfPaperNotes) {
  // PAPER_NOTES §6: Gaussian b = 3, h = 1, depth d (17 significant digits given).
  const AnyKernel k = GaussianKernel(1.0, 3.0);
  const std::pair<double, double> values[] = {{0.0, 0.5},
                                              {0.5, 0.76044779901991386},
                                              {1.0, 0.92162678659835138},
                                              {2.0, 0.99781479366078458}};
  for (auto [d, g] : values) {
    const auto m = flat_moments(k, d, {0, 1, 0});
    EXPECT_NEAR(m.W.value(0, 0), g, 2 * kEps) << "d=" << d;
    EXPECT_LE(std::abs(m.W.value(0, 0) - g), m.W.error(0, 0)) << "estimate must cover the error";
  }
  // dGamma/dd at d = 1 is 0.20757455336962107; y = -d, so gradGamma_y = -dGamma/dd.
  const auto m = flat_moments(k, 1.0, {0, 1, 0});
  EXPECT_NEAR(-m.dW.value(0, 1) * -1.0, -0.20757455336962107 * -1.0, 4 * kEps);
}

TEST(FlatOracle, GammaIsExactlyOneHalfOnTheSurfaceForEveryKernelAndH) {
  // Claim 1: Gamma = 1/2 on a flat surface for every h (the half disc). Tolerance (8 + 4 b^2) eps:
  // the cap's chord moments represent e^{-eta^2/h^2} as e^{-b^2} e^{c^2/h^2}, exact up to the
  // rounding of exponents of size b^2.
  for (const auto& [kernel, b] : kernel_configs()) {
    for (double h : {1.0, 0.1, 0.01}) {
      const auto s = make_scene(kernel, b, h, {{0.0, 0.0}});
      const auto r = FlatOracle(s).evaluate(s.points[0]);
      // exact in exact arithmetic; in double the Gaussian's exponents (~b^2) carry b^2 eps
      EXPECT_NEAR(r.gamma->value, 0.5, (8 + 4 * b * b) * kEps) << kernel << " b=" << b << " h=" << h;
    }
  }
}

TEST(FlatOracle, DeeperThanTheSupportEverythingIsTheInteriorValue) {
  // Gamma = 1, gradGamma = 0, std = exact gradient of a linear p, full div = exact div.
  for (const auto& [kernel, b] : kernel_configs()) {
    for (double h : {1.0, 0.1, 0.01}) {
      Scene s = make_scene(kernel, b, h, {{0.3 * h, 0.0}}, "2 - 3*x - y", {"x + 2*y", "3*x - y"});
      const double delta = support(s);
      s.points = {{0.3 * h, -1.001 * delta}, {0.3 * h, -5 * delta}};
      const FlatOracle oracle(s);
      for (const auto& x : s.points) {
        const auto r = oracle.evaluate(x);
        EXPECT_NEAR(r.gamma->value, 1.0, 4 * kEps) << kernel << " h=" << h;
        EXPECT_NEAR(r.grad_gamma->value[1], 0.0, 8 * kEps / h);
        EXPECT_NEAR(r.grad_gamma_surface->value[1], 0.0, 0.0) << "no free-surface piece";
        const auto& g = gradp(r, GradientForm::std);
        const double scale = s.p.shifted(x[0], x[1]).abs_bound(delta) / h;
        EXPECT_NEAR(g.value[0], -3.0, 16 * kEps * scale) << kernel << " h=" << h;
        EXPECT_NEAR(g.value[1], -1.0, 16 * kEps * scale) << kernel << " h=" << h;
        EXPECT_NEAR(divu(r, DivergenceForm::full).value, 0.0, 16 * kEps * scale);
        // C sees Gamma(x*) < 1 for x* within delta of the surface: interior only beyond 2 delta
        if (x[1] < -2 * delta) {
          EXPECT_NEAR(divu(r, DivergenceForm::C).value, 0.0, 16 * kEps * scale);
        }
      }
    }
  }
}

TEST(FlatOracle, LayerIdentitiesAtEveryDepth) {
  // Over 0 <= |y| <= delta, at the hard depths of issue 2 and between:
  //  - Shepard is exact for linear p (claim 9, eq. 37); std = Gamma grad p (eq. 20, p = 0 on y = 0)
  //  - full div of u = (x, -y) is 0 (claim 12, eq. 23)
  //  - gradGamma volume = - surface integral of W n* (eq. 16, claim 3)
  //  - std of a constant = constant * gradGamma (eq. 18, claim 4)
  for (const auto& [kernel, b] : kernel_configs()) {
    for (double h : {1.0, 0.05}) {
      Scene s = make_scene(kernel, b, h, {{0.0, 0.0}}, "-2*y");
      const double delta = support(s);
      s.points.clear();
      for (double f : {0.0, 1e-12, 1e-6, 0.01, 0.2, 0.5, 0.77, 0.99, 1 - 1e-9, 1.0})
        s.points.push_back({0.1 * h, -f * delta});
      const FlatOracle oracle(s);
      Scene c = make_scene(kernel, b, h, s.points, "7");
      c.request.gradp = {GradientForm::std};
      const FlatOracle constant(c);
      for (const auto& x : s.points) {
        const auto r = oracle.evaluate(x);
        const double tol = 64 * kEps * 2 * delta / h;  // P/h with P = 2 delta
        const auto& shepard = gradp(r, GradientForm::S);
        EXPECT_NEAR(shepard.value[0], 0.0, tol) << kernel << " y=" << x[1];
        EXPECT_NEAR(shepard.value[1], -2.0, tol) << kernel << " y=" << x[1];
        EXPECT_NEAR(gradp(r, GradientForm::std).value[1], -2.0 * r.gamma->value, tol);
        EXPECT_NEAR(divu(r, DivergenceForm::full).value, 0.0, tol) << kernel << " y=" << x[1];
        EXPECT_NEAR(r.grad_gamma->value[1], r.grad_gamma_surface->value[1], 64 * kEps / h)
            << kernel << " y=" << x[1];
        const auto rc = constant.evaluate(x);
        EXPECT_NEAR(gradp(rc, GradientForm::std).value[1], 7.0 * r.grad_gamma->value[1], 7 * 64 * kEps / h);
      }
    }
  }
}

TEST(FlatOracle, SpectralConvergenceOfTheCapRule) {
  // Gauss-Legendre with N nodes on the Gaussian cap integrand (its quadrature variable u): the
  // error against the converged value falls exponentially and below 1e-13 by N = 30.
  const GaussianKernel k(1.0, 3.0);
  for (double d : {0.0, 0.5, 1.5, 2.9}) {
    const double exact = 1.0 - flat_moments(AnyKernel(k), d, {0, -1, -1}).W.value(0, 0);
    auto rule = [&](auto tag) {
      using G = decltype(tag);
      return G::integrate([&](double u) { return gaussian_gamma_cap_integrand(k, d, u); }, 0.0, 1.0);
    };
    const double e10 = std::abs(rule(boost::math::quadrature::gauss<double, 10>()) - exact);
    const double e20 = std::abs(rule(boost::math::quadrature::gauss<double, 20>()) - exact);
    const double e30 = std::abs(rule(boost::math::quadrature::gauss<double, 30>()) - exact);
    std::printf("d=%.2f: N=10 %.2e  N=20 %.2e  N=30 %.2e\n", d, e10, e20, e30);
    EXPECT_LT(e30, 1e-13) << "d=" << d;
    EXPECT_TRUE(e20 < 1e-3 * e10 || e20 < 1e-14) << "exponential decay expected, d=" << d;
  }
}

TEST(FlatOracle, GammaTableAgreesWithDirectEvaluationWithinItsBound) {
  // The C/D table against direct evaluation of 1 - Gamma (the cap, accurate relative to itself) at
  // 200 random depths in [0, delta]: within the table's relative bound plus the direct value's
  // own estimate, and that bound below 1e-13 (relative to 1 - Gamma, which is 1e-20 near delta).
  for (const auto& [kernel, b] : kernel_configs()) {
    const AnyKernel k = make_kernel(kernel, 0.37, b == 0 ? 3.0 : b);
    const FlatGammaTable table(k);
    ASSERT_TRUE(table.relative()) << kernel;
    EXPECT_EQ(table.error(), 0.0) << kernel;
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    double worst = 0.0;
    for (int i = 0; i < 200; ++i) {
      const double d = table.support() * u(rng);
      const auto [direct, direct_error] = flat_gamma_complement(k, d);
      double relative = 0.0, slope = 0.0;
      const double tabulated = table.complement(d, &relative, &slope);
      EXPECT_LE(std::abs(tabulated - direct), relative * direct + direct_error)
          << kernel << " d=" << d;
      EXPECT_LT(relative, 1e-13) << kernel << " d=" << d;
      EXPECT_NEAR(table.gamma(d), flat_moments(k, d, {0, -1, -1}).W.value(0, 0), 1e-15)
          << kernel << " d=" << d;
      worst = std::max(worst, std::abs(tabulated - direct) / direct);
    }
    // at the Gaussian's panel ends (multiples of h) the slope stays finite: a non-edge panel's S
    // is even in t there (a smooth function of the depth)
    for (int i = 1; i < 10; ++i) {
      double relative = 0.0, slope = 0.0;
      table.complement(std::min(i * 0.37, table.support()), &relative, &slope);
      EXPECT_TRUE(std::isfinite(relative) && std::isfinite(slope))
          << kernel << " D = " << i << " h";
    }
    std::printf("%s: table vs direct 1 - Gamma, worst relative difference %.2g\n", kernel.c_str(),
                worst);
  }
}

}  // namespace
}  // namespace fsq
