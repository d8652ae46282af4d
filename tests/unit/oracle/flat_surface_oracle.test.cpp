// Closed forms and claims that the flat-surface oracle must reproduce exactly (docs/conventions.md,
// docs/method.md).
// Tolerances are small multiples of eps = 2.2e-16 relative to the natural scale of the value
// (1 for Gamma, 1/h for gradients of Gamma, P/h for field gradients, P = max |field| on the
// support).
#include <gtest/gtest.h>

#include <boost/math/quadrature/gauss.hpp>
#include <cmath>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <tuple>

#include "fsq/moments/flat_moments.hpp"
#include "fsq/moments/gamma_table.hpp"
#include "fsq/oracle/oracle.hpp"
#include "fsq/oracle/scene.hpp"
#include "support/reference_compare.hpp"

namespace fsq {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

std::vector<std::pair<std::string, double>> kernel_configs() {
  return {{"gaussian", 3.0},
          {"gaussian", 2.0},
          {"gaussian", 4.0},
          {"wendland_c2", 0},
          {"cubic_spline", 0}};
}

Scene make_scene(const std::string& kernel, double b, double h,
                 std::vector<std::array<double, 2>> pts, const std::string& p = "-y",
                 std::array<std::string, 2> u = {"x", "-y"}) {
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

TEST(FlatSurfaceOracle, CheckValuesOfPaperNotes) {
  // The check values of docs/method.md: Gaussian b = 3, h = 1, depth d (17 significant digits).
  // They are the closed form Gamma(d) = 1 - int_d^delta I(eta) d eta with the chord integral
  // I(eta) = N [sqrt(pi) e^{-eta^2} erf(c) - 2 c e^{-b^2}], c = sqrt(delta^2 - eta^2),
  // N = 1 / (pi (1 - (1 + b^2) e^{-b^2})), and dGamma/dd = I(d); evaluated at 40 digits (mpmath)
  // they agree with every digit below. Tolerance 2 eps (4 eps for the derivative): rounding.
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
  // dGamma/dd at d = 1 is 0.20757455336962107; y = -d, so gradGamma_y = -dGamma/dd, and
  // gradGamma_y = -mu^dW_01 (operators.cpp): mu^dW_01 = dGamma/dd.
  const auto m = flat_moments(k, 1.0, {0, 1, 0});
  EXPECT_NEAR(m.dW.value(0, 1), 0.20757455336962107, 4 * kEps);
}

TEST(FlatSurfaceOracle, GammaIsExactlyOneHalfOnTheSurfaceForEveryKernelAndH) {
  // Claim 1: Gamma = 1/2 on a flat surface for every h (the half disc). Tolerance (8 + 4 b^2) eps:
  // the cap's chord moments represent e^{-eta^2/h^2} as e^{-b^2} e^{c^2/h^2}, exact up to the
  // rounding of exponents of size b^2.
  for (const auto& [kernel, b] : kernel_configs()) {
    for (double h : {1.0, 0.1, 0.01}) {
      const auto s = make_scene(kernel, b, h, {{0.0, 0.0}});
      const auto r = Oracle(s).evaluate(s.points[0]);
      // exact in exact arithmetic; in double the Gaussian's exponents (~b^2) carry b^2 eps
      EXPECT_NEAR(r.gamma->value, 0.5, (8 + 4 * b * b) * kEps)
          << kernel << " b=" << b << " h=" << h;
    }
  }
}

TEST(FlatSurfaceOracle, DeeperThanTheSupportEverythingIsTheInteriorValue) {
  // Gamma = 1, gradGamma = 0, std = exact gradient of a linear p, full div = exact div.
  for (const auto& [kernel, b] : kernel_configs()) {
    for (double h : {1.0, 0.1, 0.01}) {
      Scene s = make_scene(kernel, b, h, {{0.3 * h, 0.0}}, "2 - 3*x - y", {"x + 2*y", "3*x - y"});
      const double delta = support(s);
      s.points = {{0.3 * h, -1.001 * delta}, {0.3 * h, -5 * delta}};
      const Oracle oracle(s);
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

/// The hard depths (on the surface, just under it, just short of delta and at it) and between,
/// over 0 <= |y| <= delta, at x = 0.1 h.
std::vector<std::array<double, 2>> layer_points(double h, double delta) {
  std::vector<std::array<double, 2>> points;
  for (double f : {0.0, 1e-12, 1e-6, 0.01, 0.2, 0.5, 0.77, 0.99, 1 - 1e-9, 1.0})
    points.push_back({0.1 * h, -f * delta});
  return points;
}

TEST(FlatSurfaceOracle, LayerClosedFormsAtEveryDepth) {
  // Closed forms, independent of fsq's other outputs, over the layer:
  //  - Shepard is exact for linear p vanishing on the surface (claim 9, eq. 37): S = (0, -2);
  //  - full div of u = (x, -y) is div u = 0 (claim 12, eq. 23).
  // Tolerance 64 eps of the natural scale P/h (P = 2 delta, the bound of p over the support):
  // both are ratios or sums of moments of size P/h, each good to a few eps.
  for (const auto& [kernel, b] : kernel_configs()) {
    for (double h : {1.0, 0.05}) {
      Scene s = make_scene(kernel, b, h, {{0.0, 0.0}}, "-2*y");
      const double delta = support(s);
      s.points = layer_points(h, delta);
      const Oracle oracle(s);
      for (const auto& x : s.points) {
        const auto r = oracle.evaluate(x);
        const double tol = 64 * kEps * 2 * delta / h;  // P/h with P = 2 delta
        const auto& shepard = gradp(r, GradientForm::S);
        EXPECT_NEAR(shepard.value[0], 0.0, tol) << kernel << " y=" << x[1];
        EXPECT_NEAR(shepard.value[1], -2.0, tol) << kernel << " y=" << x[1];
        EXPECT_NEAR(divu(r, DivergenceForm::full).value, 0.0, tol) << kernel << " y=" << x[1];
      }
    }
  }
}

TEST(FlatSurfaceOracle, LayerRelationsAtEveryDepthIdentity) {
  // Relations between fsq's own outputs over the layer; not accuracy evidence (an error common
  // to both sides passes):
  //  - std = Gamma grad p (eq. 20, p = 0 on y = 0): the W'/r cap against the W cap, related by
  //    the divergence theorem;
  //  - gradGamma volume = - surface integral of W n* (eq. 16, claim 3): the W'/r cap against the
  //    chord of W at the surface;
  //  - std of a constant = constant * gradGamma (eq. 18, claim 4): both sides are mu^dW_01, so
  //    this one holds by construction (a check of the combination code only).
  // Tolerances 64 eps of the natural scale (P/h, 1/h, 7/h): a few roundings of moments that size.
  for (const auto& [kernel, b] : kernel_configs()) {
    for (double h : {1.0, 0.05}) {
      Scene s = make_scene(kernel, b, h, {{0.0, 0.0}}, "-2*y");
      const double delta = support(s);
      s.points = layer_points(h, delta);
      const Oracle oracle(s);
      Scene c = make_scene(kernel, b, h, s.points, "7");
      c.request.gradp = {GradientForm::std};
      const Oracle constant(c);
      for (const auto& x : s.points) {
        const auto r = oracle.evaluate(x);
        const double tol = 64 * kEps * 2 * delta / h;  // P/h with P = 2 delta
        EXPECT_NEAR(gradp(r, GradientForm::std).value[1], -2.0 * r.gamma->value, tol);
        EXPECT_NEAR(r.grad_gamma->value[1], r.grad_gamma_surface->value[1], 64 * kEps / h)
            << kernel << " y=" << x[1];
        const auto rc = constant.evaluate(x);
        EXPECT_NEAR(gradp(rc, GradientForm::std).value[1], 7.0 * r.grad_gamma->value[1],
                    7 * 64 * kEps / h);
      }
    }
  }
}

TEST(FlatSurfaceOracle, SpectralConvergenceOfTheCapRule) {
  // Gauss-Legendre with N nodes on fsq's Gaussian cap integrand (its quadrature variable u)
  // against the float128 reference (reference_data/flat_gaussian_h1_b3.csv: cap = 1 - Gamma at
  // the file's depths 0, 0.25, 0.5, 0.9 and 0.99 delta): the error falls exponentially and is
  // below 1e-13 by N = 30 (absolute, on a cap of at most 1/2; the reference is good to 1e-22,
  // its 1 - Gamma read as a double to ~6e-17, the floor seen at 0.9 and 0.99 delta).
  const GaussianKernel k(1.0, 3.0);
  const auto path =
      std::filesystem::path(FSQ_SOURCE_DIR) / "reference_data" / "flat_gaussian_h1_b3.csv";
  std::map<double, double> cap_at;  // depth -> 1 - Gamma
  for (const auto& r : reference::read_rows(path))
    if (r.quantity == "Gamma" && r.kernel == "gaussian" && r.h == 1 && r.b == 3)
      cap_at[-r.y] = 1 - r.value;
  int checked = 0;
  for (double d : {0.0, 0.75, 1.5, 2.7, 2.97}) {
    ASSERT_TRUE(cap_at.count(d)) << "reference row at depth " << d;
    const double exact = cap_at.at(d);
    auto rule = [&](auto tag) {
      using G = decltype(tag);
      return G::integrate([&](double u) { return gaussian_gamma_cap_integrand(k, d, u); }, 0.0,
                          1.0);
    };
    const double e10 = std::abs(rule(boost::math::quadrature::gauss<double, 10>()) - exact);
    const double e20 = std::abs(rule(boost::math::quadrature::gauss<double, 20>()) - exact);
    const double e30 = std::abs(rule(boost::math::quadrature::gauss<double, 30>()) - exact);
    std::printf("d=%.2f: N=10 %.2e  N=20 %.2e  N=30 %.2e\n", d, e10, e20, e30);
    EXPECT_LT(e30, 1e-13) << "d=" << d;
    EXPECT_TRUE(e20 < 1e-3 * e10 || e20 < 1e-14) << "exponential decay expected, d=" << d;
    ++checked;
  }
  EXPECT_EQ(checked, 5);
}

TEST(FlatSurfaceOracle, GammaTableAgreesWithTheDirectPathItSamplesConsistency) {
  // The C/D table against direct evaluation of 1 - Gamma (the cap, accurate relative to itself) at
  // 200 random depths in [0, delta]: within the table's relative bound plus the direct value's
  // own estimate, and that bound below 1e-13 (relative to 1 - Gamma, which is 1e-20 near delta).
  // The table is built from that direct path, so this checks the interpolation against its own
  // samples, not accuracy: GammaTableMatchesTheFloat128References below holds the table to the
  // independent reference.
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

TEST(FlatSurfaceOracle, GammaTableMatchesTheFloat128References) {
  // The C/D table against every Gamma row of the flat float128 reference files (tools/reference,
  // no lib/ code) at depths inside the support: within the table's bound (error() +
  // relative_error() (1 - Gamma), plus the reference's own estimate, plus the half unit in the
  // last place of Gamma = 1 - complement, the rounding of the final subtraction) and within
  // 5e-14 absolute, the bound the Consistency test above holds it to. A file may list several
  // kernels (flat_sharp_cd does), so each row takes the table of its own kernel.
  std::map<std::tuple<std::string, double, double>, FlatGammaTable> tables;
  int checked = 0;
  for (const std::string& file : reference::flat_reference_files()) {
    const auto rows =
        reference::read_rows(std::filesystem::path(FSQ_SOURCE_DIR) / "reference_data" / file);
    ASSERT_FALSE(rows.empty()) << file;
    for (const auto& r : rows) {
      if (r.quantity != "Gamma") continue;
      const auto key = std::tuple{r.kernel, r.h, r.b};
      auto it = tables.find(key);
      if (it == tables.end())
        it = tables.emplace(key, FlatGammaTable(make_kernel(r.kernel, r.h, r.b))).first;
      const FlatGammaTable& table = it->second;
      const double d = -r.y;
      if (!(d < table.support())) continue;
      const double rounding = 0.5 * std::numeric_limits<double>::epsilon() * std::abs(r.value);
      double local = 0.0;  // the relative table's bound at d
      const double complement = table.complement(d, &local, nullptr);
      const double relative = table.relative() ? local : table.relative_error();
      const double diff = std::abs(table.gamma(d) - r.value);
      EXPECT_LE(diff, table.error() + relative * (1 - r.value) + r.error + rounding)
          << file << " d=" << d << " 1 - Gamma " << complement << " vs " << 1 - r.value;
      EXPECT_LE(diff, 5e-14) << file << " d=" << d;
      ++checked;
    }
  }
  EXPECT_GE(checked, 6 * 10) << "Gamma rows inside the support";
}

}  // namespace
}  // namespace fsq
