// Curved and composite free surfaces, checked against what does not share their code:
// - the flat closed forms (flat_moments.cpp: disc minus cap, Cartesian strips) for the cone
//   decomposition run on a flat surface and on a large polygon with one side at y = 0;
// - exact values: Gamma = alpha / 2 pi at a corner whose sides leave the support, the moments of
//   a drop inside the support seen from its centre (the kernel's radial moments);
// - the divergence theorem applied to every moment: the volume tables (from the tails of the
//   radial moments) and the surface tables (direct integrals of W n) come from different
//   integrands, so eq. (16) and its higher-order relatives test them against each other (an
//   identity between fsq's own tables, on the same geometry and nodes: consistency, not accuracy);
// - the curvature term of Gamma on a drop and a cavity, Gamma -> 1/2 -/+ c kappa h.
// The comparison with the independent float128 reference is in curved_reference.test.cpp.
#include <gtest/gtest.h>

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>

#include "fsq/moments/flat_moments.hpp"
#include "fsq/moments/support_moments.hpp"
#include "fsq/oracle/oracle.hpp"
#include "fsq/paper/maps.hpp"

namespace fsq {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kPi = std::numbers::pi;

double support(const AnyKernel& k) {
  return std::visit([](const auto& kk) { return kk.support(); }, k);
}

/// The worst violation, relative to the magnitude scale, of the divergence theorem for F =
/// xi^i eta^j W e_x and e_y (d/dxi (xi^i eta^j W) = i xi^(i-1) eta^j W + xi^(i+1) eta^j W'/r):
///   i mu^W_{i-1,j} + mu^dW_{i+1,j} = s^x_ij,   j mu^W_{i,j-1} + mu^dW_{i,j+1} = s^y_ij,
/// each side judged against its own estimate.
double divergence_theorem_ratio(const SupportMoments& m, int n, double h,
                                double* worst_estimate = nullptr) {
  double worst = 0;
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; i + j <= n; ++j) {
      const double lx = (i > 0 ? i * m.W.value(i - 1, j) : 0.0) + m.dW.value(i + 1, j);
      const double ly = (j > 0 ? j * m.W.value(i, j - 1) : 0.0) + m.dW.value(i, j + 1);
      const double ex =
          (i > 0 ? i * m.W.error(i - 1, j) : 0.0) + m.dW.error(i + 1, j) + m.surface_x.error(i, j);
      const double ey =
          (j > 0 ? j * m.W.error(i, j - 1) : 0.0) + m.dW.error(i, j + 1) + m.surface_y.error(i, j);
      // allowed: the estimates, and a floor of a few eps of the moment's natural size delta^n / h
      const double floor = 16 * kEps * std::pow(3 * h, i + j) / h;
      worst = std::max(worst, std::abs(lx - m.surface_x.value(i, j)) / (ex + floor));
      worst = std::max(worst, std::abs(ly - m.surface_y.value(i, j)) / (ey + floor));
      // the estimates relative to the natural size delta^{i+j} / h (delta = 3 h)
      if (worst_estimate)
        *worst_estimate =
            std::max(*worst_estimate, std::max(ex, ey) / (std::pow(3 * h, i + j) / h));
    }
  }
  return worst;
}

// The cone decomposition integrates the radial tails Rbar_n(rho) = int_rho^delta r^{n+1} K dr,
// which for a large b are tiny next to the full moments (e^{-(2b-1)} at rho = delta - h): each
// must keep its relative accuracy, (8 + 4 b^2) eps as support_moments assumes (the exponent's
// rounding), against Boost's Gauss-Kronrod in long double (eps 1e-19) on e^{-r^2/h^2} - e^{-b^2}.
TEST(SupportMoments, GaussianRadialTailsKeepTheirRelativeAccuracyForLargeB) {
  for (double b : {2.0, 3.0, 8.0, 12.0}) {
    const GaussianKernel k(0.1, b);
    const long double h = k.h(), d = k.support(), tail = std::exp(-(d / h) * (d / h));
    for (double gap_h : {0.01, 0.5, 1.0, 1.5, 3.0, 0.5 * b, 0.9 * b, b}) {
      const double gap = std::min(gap_h * k.h(), k.support());
      double value[kMaxRadialOrder + 1], gradient[kMaxRadialOrder + 1];
      k.radial_tails(gap, kMaxRadialOrder, kMaxRadialOrder, value, gradient);
      const long double rho = d - gap;
      for (int n = 0; n <= kMaxRadialOrder; ++n) {
        auto reference = [&](bool gradient_weight) {
          auto f = [&](long double r) {
            const long double e = std::exp(-(r / h) * (r / h));
            return std::pow(r, n + 1) * (gradient_weight ? -2 * e / (h * h) : e - tail);
          };
          return k.normalisation() *
                 boost::math::quadrature::gauss_kronrod<long double, 61>::integrate(f, rho, d, 8,
                                                                                    1e-17L);
        };
        const double allowed = (8 + 4 * b * b) * kEps;
        const long double rv = reference(false), rg = reference(true);
        EXPECT_LE(std::abs(value[n] - rv), allowed * std::abs(rv))
            << "b=" << b << " gap=" << gap_h << "h n=" << n << " W: " << value[n];
        EXPECT_LE(std::abs(gradient[n] - rg), allowed * std::abs(rg))
            << "b=" << b << " gap=" << gap_h << "h n=" << n << " W'/r: " << gradient[n];
      }
    }
  }
}

TEST(SupportMoments, ConeDecompositionOnAFlatSurfaceAgreesWithTheFlatClosedForms) {
  // Two algorithms (disc - cap by strips or polar caps; tails of radial moments along the
  // surface line): agreement within their estimates plus 8 eps of the moment's scale, and,
  // whatever the estimates say, within 1e-13 of the scale delta^{i+j} (both are asked 1e-14).
  for (const char* name : {"gaussian", "wendland_c2", "cubic_spline"}) {
    const AnyKernel k = make_kernel(name, 1.0, 3.0);
    const double delta = support(k);
    for (double s : {0.0, 1e-12, 1e-6, 0.01, 0.1, 0.5, 0.9, 0.99, 1 - 1e-9}) {
      const double d = s * delta;
      const FlatMoments f = flat_moments(k, d, {3, 4, 3}, 1e-14);
      const SupportMoments g = support_moments(k, FlatSurface{}, {0.3, -d}, {3, 4, 3}, 1e-14);
      auto check = [&](const MomentTable& a, const MomentTable& b, const char* what) {
        for (int i = 0; i <= a.order(); ++i)
          for (int j = 0; i + j <= a.order(); ++j) {
            const double scale = std::pow(delta, i + j);  // h = 1: W and W'/r alike
            const double diff = std::abs(a.value(i, j) - b.value(i, j));
            EXPECT_LE(diff, a.error(i, j) + b.error(i, j) + 8 * kEps * scale)
                << name << " d/delta = " << s << " " << what << " " << i << "," << j;
            EXPECT_LE(diff, 1e-13 * scale)
                << name << " d/delta = " << s << " " << what << " " << i << "," << j;
          }
      };
      check(f.W, g.W, "W");
      check(f.dW, g.dW, "dW");
      for (int i = 0; i <= 3; ++i) {
        double dj = 1;
        for (int j = 0; i + j <= 3; ++j, dj *= d) {
          const double diff = std::abs(dj * f.chord[i] - g.surface_y.value(i, j));
          EXPECT_LE(diff, dj * f.chord_error[i] + g.surface_y.error(i, j) +
                              8 * kEps * std::pow(delta, i + j))
              << name << " surface " << i << "," << j;
          EXPECT_LE(diff, 1e-13 * std::pow(delta, i + j)) << name << " surface " << i << "," << j;
          EXPECT_EQ(g.surface_x.value(i, j), 0.0);
        }
      }
    }
  }
}

TEST(SupportMoments, LargePolygonWithOneSideOnTheSurfaceIsTheFlatSurface) {
  const AnyKernel k = make_kernel("gaussian", 0.1, 3.0);
  const PolygonSurface box{{{-5, -5}, {5, -5}, {5, 0}, {-5, 0}}};
  for (double d : {0.0, 0.003, 0.15, 0.29}) {
    const FlatMoments f = flat_moments(k, d, {2, 3, 0}, 1e-14);
    const SupportMoments g = support_moments(k, box, {0.03, -d}, {2, 3, 0}, 1e-14);
    EXPECT_NEAR(g.W.value(0, 0), f.W.value(0, 0), 8 * kEps) << d;
    EXPECT_NEAR(g.dW.value(0, 1), f.dW.value(0, 1), 8 * kEps / 0.1) << d;
    EXPECT_NEAR(g.dW.value(1, 0), 0.0, 8 * kEps / 0.1) << d;
  }
}

TEST(SupportMoments, GammaAtACornerIsTheAngleFraction) {
  // The wedge seen from its vertex is a cone of directions: Gamma = alpha / 2 pi exactly, and
  // gradGamma = -R^dW_1(delta) int_wedge (cos, sin) dtheta, for any radial kernel.
  const AnyKernel k = make_kernel("gaussian", 0.1, 3.0);
  for (double degrees : {5.0, 45.0, 90.0, 135.0, 270.0, 355.0}) {
    const double a = degrees * kPi / 180, L = 5.0;
    PolygonSurface p;
    if (degrees < 180) {
      p.vertices = {{0, 0},
                    {L * std::cos(-a / 2), L * std::sin(-a / 2)},
                    {L * std::cos(a / 2), L * std::sin(a / 2)}};
    } else if (degrees == 270) {  // an L: the square without its lower right quadrant
      p.vertices = {{-L, -L}, {0, -L}, {0, 0}, {L, 0}, {L, L}, {-L, L}};
    } else {  // a big square with a notch of 360 - alpha degrees at the origin
      const double t = std::tan((2 * kPi - a) / 2);
      p.vertices = {{0, 0}, {L, L * t}, {L, L}, {-L, L}, {-L, -L}, {L, -L}, {L, -L * t}};
    }
    ASSERT_EQ(polygon_problem(p), "");
    const SupportMoments m = support_moments(k, p, {0, 0}, {0, 1, 0}, 1e-14);
    ASSERT_GE(m.location.vertex, 0);
    EXPECT_NEAR(m.W.value(0, 0), a / (2 * kPi), 4 * kEps) << degrees;
    printf("corner %5.1f deg: Gamma = %.17g, alpha/2pi = %.17g\n", degrees, m.W.value(0, 0),
           a / (2 * kPi));
  }
}

TEST(SupportMoments, DropInsideTheSupportSeenFromItsCentre) {
  // Omega* is the whole drop: mu^W_00 = 2 pi int_0^R r W dr, mu^W_20 = pi int_0^R r^3 W dr.
  for (const char* name : {"gaussian", "wendland_c2", "cubic_spline"}) {
    const AnyKernel k = make_kernel(name, 0.1, 3.0);
    for (double R : {0.05, 0.13, 0.19}) {
      const SupportMoments m =
          support_moments(k, DiscSurface{{0.2, -0.1}, R, true}, {0.2, -0.1}, {2, 1, 0}, 1e-14);
      double rm[3];
      std::visit([&](const auto& kk) { kk.radial_moments(RadialWeight::value, 0.0, R, 2, rm); }, k);
      // the full disc minus the tail outside the drop: within the estimate (which holds the
      // round-off of that difference) and 4 eps of the value
      EXPECT_NEAR(m.W.value(0, 0), 2 * kPi * rm[0], m.W.error(0, 0) + 4 * kEps * m.W.value(0, 0))
          << name << " R = " << R;
      EXPECT_NEAR(m.W.value(2, 0), kPi * rm[2], m.W.error(2, 0) + 4 * kEps * m.W.value(2, 0))
          << name;
      EXPECT_NEAR(m.W.value(1, 1), 0.0, m.W.error(1, 1)) << name;
      // and the estimate is that of full accuracy (it holds the (8 + 4 b^2) eps exponent rounding
      // of the tail)
      EXPECT_LE(m.W.error(0, 0), 2e-14);
    }
  }
}

struct Geometry {
  const char* name;
  Surface surface;
  std::vector<Vec2> points;
};

std::vector<Geometry> hard_geometries() {
  const double a = 2.5 * kPi / 180;
  return {
      {"drop",
       DiscSurface{{0.1, -0.2}, 1.0, true},
       {{0.1 + std::cos(0.7), -0.2 + std::sin(0.7)}, {0.8, 0.3}, {0.5, 0.2}}},
      {"cavity",
       DiscSurface{{0.1, -0.2}, 1.0, false},
       {{0.1 + std::cos(0.7), -0.2 + std::sin(0.7)}, {0.9, 0.5}, {1.2, 0.6}}},
      {"small drop",
       DiscSurface{{0, 0}, 0.2, true},
       {{0, 0}, {0.05, 0.03}, {0.2 * std::cos(1.0), 0.2 * std::sin(1.0)}}},
      {"square",
       PolygonSurface{{{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}},
       {{1, 1}, {0.9, 0.95}, {0, 1}, {0.97, 0.5}}},
      {"wedge 5",
       PolygonSurface{{{0, 0}, {5, -5 * std::tan(a)}, {5, 5 * std::tan(a)}}},
       {{0, 0}, {0.15, 0}, {0.15, 0.003}}},
      {"wedge 355",
       PolygonSurface{{{0, 0},
                       {5, 5 * std::tan(a)},
                       {5, 5},
                       {-5, 5},
                       {-5, -5},
                       {5, -5},
                       {5, -5 * std::tan(a)}}},
       {{0, 0}, {-0.15, 0}, {0.15, 0.03}, {0.15, -0.03}}},
      {"thin slab",
       PolygonSurface{{{-3, -0.02}, {3, -0.02}, {3, 0}, {-3, 0}}},
       {{0.1, -0.01}, {0.1, 0}, {0.1, -0.02}}},
      {"wave",
       WaveSurface{0.04, 10, 0.3},
       {{0.2, 0.04 * std::sin(2.3)}, {0.2, 0.04 * std::sin(2.3) - 0.15}, {0.1, -0.1}}},
  };
}

// An identity between fsq's own tables (see the top): it finds an error in one of them, not one
// they share (the geometry, the nodes). Each side within its estimates (ratio <= 1), and the
// estimates themselves held to 1e-12 of the moment's natural size delta^{i+j} / h (the tables
// are asked 1e-14), so that a large estimate cannot pass anything.
TEST(SupportMoments, DivergenceTheoremRelatesVolumeAndSurfaceTablesEverywhereIdentity) {
  for (const char* name : {"gaussian", "wendland_c2", "cubic_spline"}) {
    const AnyKernel k = make_kernel(name, 0.1, 3.0);
    for (const auto& g : hard_geometries()) {
      for (const auto& x : g.points) {
        const SupportMoments m = support_moments(k, g.surface, x, {3, 4, 3}, 1e-14);
        EXPECT_TRUE(m.converged) << g.name;
        double worst_estimate = 0;
        const double ratio = divergence_theorem_ratio(m, 3, 0.1, &worst_estimate);
        EXPECT_LE(ratio, 1.0) << name << " " << g.name << " at (" << x[0] << ", " << x[1] << ")";
        EXPECT_LE(worst_estimate, 1e-12)
            << name << " " << g.name << " at (" << x[0] << ", " << x[1] << ")";
      }
    }
  }
}

TEST(SupportMoments, ACentreWithinRoundingOfTheSurfaceIsOnIt) {
  // The drop at s = 1e-15 delta (snapped) and 1e-12 delta (graded): Gamma moves by ~s |gradGamma|
  // delta
  const AnyKernel k = make_kernel("gaussian", 0.1, 3.0);
  const DiscSurface drop{{0.1, -0.2}, 1.0, true};
  auto at = [&](double s) {
    const double r = 1.0 - s * 0.3;
    return support_moments(k, drop, {0.1 + r * std::cos(0.7), -0.2 + r * std::sin(0.7)}, {0, 1, 0},
                           1e-14);
  };
  const auto m0 = at(0), m15 = at(1e-15), m12 = at(1e-12);
  EXPECT_EQ(m0.location.kind, Location::Kind::boundary);
  EXPECT_EQ(m12.location.kind, Location::Kind::inside);
  EXPECT_NEAR(m15.W.value(0, 0), m0.W.value(0, 0), 1e-14);
  EXPECT_NEAR(m12.W.value(0, 0), m0.W.value(0, 0), 2e-12);
  EXPECT_GT(m12.W.value(0, 0), m0.W.value(0, 0));
}

TEST(SupportMoments, CurvatureTermOfGammaOnADropAndACavity) {
  // Gamma on a smooth surface -> 1/2 as h -> 0, with an O(h) term set by the curvature kappa =
  // 1/R: less fluid in a convex support (drop), more in a concave one (cavity), and the same
  // size. To first order the fluid missing from the half-disc is the sliver between the
  // tangent and the circle, kappa xi^2 / 2 thick: Gamma = 1/2 -/+ (kappa/2) int xi^2 W(|xi|) dxi,
  // which for the Gaussian is c(b) kappa h with
  //   c(b) = [sqrt(pi)/4 erf(b) - (b/2 + b^3/3) e^{-b^2}] / (pi [1 - (1 + b^2) e^{-b^2}]).
  // The next term is O(h^2) relative (the data show 0.0087 (kappa h)^2): asserted below
  // 0.01 (kappa h)^2 plus the 1e-10 that a 2e-16 error in Gamma leaves in (Gamma - 1/2)/(kappa h)
  // at h = 1e-5. The point (3, 4) lies exactly on the circle of radius 5 (a point at a generic
  // angle of a circle in doubles is off it by ~1e-17, which fsq resolves and, at h = 1e-5,
  // moves Gamma by ~1e-12).
  const double kappa = 0.2;
  for (bool inside : {true, false}) {
    const DiscSurface disc{{0.0, 0.0}, 1 / kappa, inside};
    const Vec2 x{3.0, 4.0};
    std::vector<double> hs{1e-2, 1e-3, 1e-4, 1e-5}, dev;
    for (double h : hs) {
      const SupportMoments m =
          support_moments(make_kernel("gaussian", h, 3.0), disc, x, {0, 1, 0}, 1e-14);
      dev.push_back(m.W.value(0, 0) - 0.5);
      printf("%s h = %.0e: Gamma - 1/2 = %.6e, (Gamma - 1/2)/(kappa h) = %.10f\n",
             inside ? "drop  " : "cavity", h, dev.back(), dev.back() / (kappa * h));
    }
    const double b = 3, e = std::exp(-b * b);
    const double c = (std::sqrt(kPi) / 4 * std::erf(b) - (b / 2 + b * b * b / 3) * e) /
                     (kPi * (1 - (1 + b * b) * e));
    for (std::size_t i = 0; i < hs.size(); ++i)
      EXPECT_NEAR(dev[i] / (kappa * hs[i]), inside ? -c : c,
                  0.01 * (kappa * hs[i]) * (kappa * hs[i]) + 1e-10)
          << hs[i];
    for (std::size_t i = 0; i + 1 < hs.size(); ++i) {
      EXPECT_EQ(dev[i] < 0, inside);
      const double order = std::log(dev[i] / dev[i + 1]) / std::log(hs[i] / hs[i + 1]);
      EXPECT_NEAR(order, 1.0, 0.01);
    }
  }
}

TEST(Oracle, CurvedScenesGiveEveryNonNestedQuantityIdentity) {
  // Relations between fsq's own outputs, not accuracy evidence (the float128 comparison of these
  // forms is CurvedReference): on a drop, for linear p, full = int grad* p W dV* (eq. 14 = 15) =
  // grad p Gamma (volume and surface tables against the W table: the divergence theorem), within
  // the estimates and within 1e-13 of |grad p| = 3.6; std + surface = full and B = std + p(x)
  // gradGamma hold by construction (operators.cpp forms them so): 1e-13 and 1e-12 are rounding.
  Scene s = parse_scene_text(R"({"kernel": {"type": "gaussian", "h": 0.1},
      "surface": {"type": "disc", "center": [0, 0], "radius": 1, "fluid": "inside"},
      "points": [[0.3, 0.8], [0.5, 0.5], [0.0, 0.999]], "p": "2*x - 3*y + 1",
      "quantities": ["Gamma", "gradGamma", "gradp:std,full,surface,B"]})");
  const Oracle oracle(s);
  for (const auto& x : s.points) {
    const PointResult r = oracle.evaluate(x);
    ASSERT_TRUE(r.gamma && r.grad_gamma);
    const double g = r.gamma->value;
    std::map<GradientForm, VectorEstimate> f(r.gradp.begin(), r.gradp.end());
    const double p0 = 2 * x[0] - 3 * x[1] + 1;
    for (int c = 0; c < 2; ++c) {
      EXPECT_NEAR(f[GradientForm::full].value[c], (c == 0 ? 2 : -3) * g,
                  f[GradientForm::full].error + 3 * r.gamma->error);
      EXPECT_NEAR(f[GradientForm::full].value[c], (c == 0 ? 2 : -3) * g, 1e-13);
      EXPECT_NEAR(f[GradientForm::std].value[c] + f[GradientForm::surface].value[c],
                  f[GradientForm::full].value[c], 1e-13);
      EXPECT_NEAR(f[GradientForm::B].value[c],
                  f[GradientForm::std].value[c] + p0 * r.grad_gamma->value[c], 1e-12);
    }
  }
  // C and D need Gamma(x*) over the support: every geometry has them (*_inverse_gamma.test.cpp,
  // against independent rules), sharp-crested waves included
}

TEST(Scene, SurfacesAreReadAndCheckedWithMessagesNamingTheField) {
  auto message = [](const std::string& text) {
    try {
      parse_scene_text(text);
    } catch (const SceneError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string k = R"("kernel": {"type": "gaussian", "h": 0.1}, )";
  EXPECT_NE(
      message(
          "{" + k +
          R"("surface": {"type": "polygon", "vertices": [[0,0],[1,0],[0,1],[1,1]]}, "points": [[0.5,0.1]]})")
          .find("surface.vertices: sides 1 and 3 intersect: the polygon is not simple"),
      std::string::npos);
  EXPECT_NE(
      message(
          "{" + k +
          R"("surface": {"type": "polygon", "vertices": [[0,0],[0,1],[1,0]]}, "points": [[0.2,0.2]]})")
          .find("clockwise"),
      std::string::npos);
  EXPECT_NE(
      message(
          "{" + k +
          R"("surface": {"type": "polygon", "vertices": [[0,0],[1,0]]}, "points": [[0.2,0.2]]})")
          .find("at least 3 vertices"),
      std::string::npos);
  EXPECT_NE(
      message("{" + k +
              R"("surface": {"type": "disc", "center": [0,0], "radius": -1}, "points": [[0,0]]})")
          .find("surface.radius: must be positive"),
      std::string::npos);
  EXPECT_NE(
      message("{" + k +
              R"("surface": {"type": "disc", "center": [0,0], "radius": 1}, "points": [[2,0]]})")
          .find("points[0]: (2, 0) is outside the fluid (outside the disc"),
      std::string::npos);
  EXPECT_NE(
      message(
          "{" + k +
          R"("surface": {"type": "disc", "center": [0,0], "radius": 1, "fluid": "outside"}, "points": [[0,0]]})")
          .find("outside the fluid"),
      std::string::npos);
  EXPECT_NE(
      message(
          "{" + k +
          R"("surface": {"type": "wave", "amplitude": 0.1, "wavenumber": 2}, "points": [[0,0.2]]})")
          .find("points[0]"),
      std::string::npos);
  EXPECT_NE(
      message("{" + k + R"("surface": {"type": "wave", "amplitude": 0.1}, "points": [[0,-1]]})")
          .find("surface.wavenumber: missing"),
      std::string::npos);
  EXPECT_NE(message("{" + k + R"("surface": {"type": "torus"}, "points": [[0,-1]]})")
                .find("unknown surface 'torus'"),
            std::string::npos);
  EXPECT_EQ(
      message(
          "{" + k +
          R"("surface": {"type": "disc", "center": [0,0], "radius": 1}, "sweep": {"from": [0,0], "to": [1,0], "n": 5}})"),
      "no error");
}

}  // namespace
}  // namespace fsq

namespace fsq {
namespace {

TEST(Maps, CornerAndDropMapsKeepTheirSymmetriesIdentity) {
  // The engine does not know the symmetries (the corner's pieces and the drop's arc are cut
  // where the support circle crosses them, differently for mirrored points): a mirrored grid
  // point must give the same value to within the estimates (here 1e-14). A relation between
  // fsq's own values (consistency, not accuracy); the corner value 1/4 at the vertex below is a
  // closed form.
  for (auto spec : maps::standard_maps(3.0, 15)) {
    const auto g = maps::evaluate(spec);
    const int n = spec.n;
    auto at = [&](const std::vector<double>& v, int i, int j) { return v[std::size_t(j) * n + i]; };
    int inside = 0;
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) {
        const double v = at(g.gamma, i, j);
        if (std::isnan(v)) continue;
        ++inside;
        EXPECT_GE(v, 0.0);
        EXPECT_LE(v, 1.0 + 1e-15);
        if (spec.name == "map_corner") {  // mirror in the diagonal y = x
          EXPECT_NEAR(at(g.gamma, j, i), v, 1e-14);
          EXPECT_NEAR(at(g.grad_gamma_norm, j, i), at(g.grad_gamma_norm, i, j), 1e-14);
        } else {  // mirror in x = 0
          EXPECT_NEAR(at(g.gamma, n - 1 - i, j), v, 1e-14);
        }
      }
    }
    EXPECT_GT(inside, n * n / 3) << spec.name;
    if (spec.name == "map_corner") {
      // the grid passes through the vertex (0, 0) only if (0 - lo) / step is whole: check it
      // directly
      const auto m = support_moments(GaussianKernel(1.0, 3.0), spec.surface, {0, 0}, {0, 1, -1});
      EXPECT_NEAR(m.W.value(0, 0), 0.25, 4 * kEps);
    }
  }
}

}  // namespace
}  // namespace fsq

namespace fsq {
namespace {

TEST(Scenes, EveryExampleSceneMeetsItsToleranceByItsOwnEstimateConsistency) {
  // The example scenes (scenes/*.json, not the particle solver's scenes/sph/):
  // every point converges and every estimate is within the scene's tolerance. The truth here is
  // fsq's own estimate: a smoke test that every example runs and claims its tolerance, not
  // accuracy evidence (the estimates are held to independent references elsewhere). Sweep
  // scenes count too (their points are made on the fly: point(i), not points).
  int scenes = 0, points = 0;
  for (const auto& e :
       std::filesystem::directory_iterator(std::filesystem::path(FSQ_SOURCE_DIR) / "scenes")) {
    if (e.path().extension() != ".json") continue;
    std::ifstream in(e.path());
    std::stringstream text;
    text << in.rdbuf();
    const Scene s = parse_scene_text(text.str());
    const Oracle oracle(s);
    EXPECT_GT(s.point_count(), 0u) << e.path().filename();
    for (std::size_t i = 0; i < s.point_count(); ++i) {
      const Vec2 x = s.point(i);
      const PointResult r = oracle.evaluate(x);
      EXPECT_TRUE(r.converged) << e.path().filename();
      EXPECT_LE(r.worst_relative, s.tolerance)
          << e.path().filename() << " at (" << x[0] << ", " << x[1] << ")";
      ++points;
    }
    ++scenes;
  }
  std::printf("%d scenes, %d points\n", scenes, points);
  EXPECT_GE(scenes, 7);
}

}  // namespace
}  // namespace fsq
