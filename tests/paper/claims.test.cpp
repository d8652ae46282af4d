// The claims of Colagrossi, Antuono & Le Touzé (2009) that the numbers can check
// (docs/paper.md#claims), one named test per claim 1-13. Each test measures, prints the measured
// numbers, and asserts what they show. Geometry: flat free surface y = 0, fluid below, points
// x = (0, y), Gaussian kernel (B1) with b = 3 unless said. "The layer" is 0 <= |y| <= delta = b h,
// sampled at 201 equally spaced points; a "mean error over the layer" is the trapezoid mean of
// |form - exact|.
// Claims that need h -> 0 (2, 6, 7, 8, 12) use h = 0.1, 0.05, 0.025, 0.0125 and fit
// log|quantity| = a + s log h by least squares; the asserted slope window says what "O(h)",
// "O(1/h)" or "does not decrease" means for each.
//
// Tolerances: identities and closed forms (claims 1, 3, 4, 5, 9, 10c, 12a) hold to round-off;
// the oracle's estimates are ~1e-14 relative (flat_surface_oracle.test.cpp), so they are asserted
// to 1e-12 relative to the natural scale of the value (1 for Gamma, 1/h for gradients of Gamma,
// |grad p| for pressure gradients). Comparisons between forms (8, 10, 11, 13) assert the
// ordering the numbers show with a margin that the printed ratio exceeds by far.
//
// What is evidence of fsq's accuracy here: the values against closed forms (claims 1, 9, 12a,
// and for the Gaussian claims 3, 4 and 5 against gradGamma_y = -I(d/h)/h and Gamma(d) = 1 -
// int_{d/h}^b I(s) ds, I the chord integral below). The relations between fsq's own outputs
// (claim 3's volume = surface, claim 4's std = f0 gradGamma, which holds by construction since both
// are the same moment, claim 6's sum, 10c) are identities; the slopes and orderings (2, 6-8,
// 10-13) measure the paper's claims with fsq as the instrument.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>
#include <vector>

#include "fsq/oracle/oracle.hpp"
#include "fsq/oracle/scene.hpp"

namespace fsq {
namespace {

constexpr int kLayerPoints = 201;
const std::vector<double> kHs{0.1, 0.05, 0.025, 0.0125};
const char* kQuadP = "-y*(1 + x + y)";
const std::array<std::string, 2> kQuadU{"x^2 + x*y + y^2", "x^2 - 2*x*y + y^2"};

struct Sweep {
  std::vector<double> abs_y;
  std::vector<PointResult> r;
};

// The scene: kernel, h, fields, quantities at the given depths (|y| values).
Sweep run(const std::vector<double>& abs_y, double h, const std::string& p,
          const std::array<std::string, 2>& u, const std::vector<std::string>& quantities,
          const std::string& kernel = "gaussian", double b = 3.0) {
  nlohmann::json k{{"type", kernel}, {"h", h}};
  if (kernel == "gaussian") k["b"] = b;
  nlohmann::json pts = nlohmann::json::array();
  for (double d : abs_y) pts.push_back({0.0, -d});
  const Scene s = parse_scene(
      {{"kernel", k}, {"points", pts}, {"p", p}, {"u", {u[0], u[1]}}, {"quantities", quantities}});
  const Oracle oracle(s);
  Sweep out{abs_y, {}};
  for (const auto& x : s.points) out.r.push_back(oracle.evaluate(x));
  return out;
}

std::vector<double> layer(double delta, int n = kLayerPoints) {
  std::vector<double> v(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) v[std::size_t(i)] = delta * double(i) / double(n - 1);
  return v;
}

Sweep run_layer(double h, const std::string& p, const std::array<std::string, 2>& u,
                const std::vector<std::string>& q) {
  return run(layer(3.0 * h), h, p, u, q);
}

std::array<double, 2> gradp(const PointResult& r, GradientForm f) {
  for (const auto& [g, e] : r.gradp)
    if (g == f) return e.value;
  ADD_FAILURE() << "form not computed";
  return {NAN, NAN};
}
double divu(const PointResult& r, DivergenceForm f) {
  for (const auto& [g, e] : r.divu)
    if (g == f) return e.value;
  ADD_FAILURE() << "form not computed";
  return NAN;
}

// Trapezoid mean over the layer of g(i).
template <class G>
double layer_mean(const Sweep& s, G g) {
  double sum = 0;
  const std::size_t n = s.abs_y.size();
  for (std::size_t i = 0; i < n; ++i) sum += (i == 0 || i + 1 == n ? 0.5 : 1.0) * g(i);
  return sum / double(n - 1);
}
template <class G>
double layer_max(const Sweep& s, G g) {
  double m = 0;
  for (std::size_t i = 0; i < s.abs_y.size(); ++i) m = std::max(m, g(i));
  return m;
}

// Mean |form - exact| over the layer for one gradient component.
double mean_grad_error(const Sweep& s, GradientForm f, int c) {
  return layer_mean(s, [&](std::size_t i) {
    return std::abs(gradp(s.r[i], f)[std::size_t(c)] - s.r[i].gradp_exact[std::size_t(c)]);
  });
}

// Least-squares slope of log|v| against log h.
double slope(const std::vector<double>& h, const std::vector<double>& v) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double n = double(h.size());
  for (std::size_t i = 0; i < h.size(); ++i) {
    const double x = std::log(h[i]), y = std::log(std::abs(v[i]));
    sx += x, sy += y, sxx += x * x, sxy += x * y;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

void print_series(const char* what, const std::vector<double>& v) {
  std::printf("  %-44s", what);
  for (double x : v) std::printf(" %12.5e", x);
  std::printf("   slope %.3f\n", slope(kHs, v));
}

// The truncated Gaussian (B1) integrated along the chord at depth d = s h, times h (written out
// here, not lib/'s): I(s) = h int W dxi = [sqrt(pi) e^{-s^2} erf(c) - 2 c e^{-b^2}] / (pi N),
// c = sqrt(b^2 - s^2), N = 1 - (1 + b^2) e^{-b^2}. On the flat surface dGamma/dd = I(d/h)/h
// (y = -d: gradGamma_y = -I(d/h)/h) and Gamma(d) = 1 - int_{d/h}^b I(s) ds.
double chord_integral(double s, double b) {
  const double c = std::sqrt(std::max(0.0, (b - s) * (b + s))), eb = std::exp(-b * b);
  return (std::sqrt(std::numbers::pi) * std::exp(-s * s) * std::erf(c) - 2 * c * eb) /
         (std::numbers::pi * (1 - (1 + b * b) * eb));
}
// Gamma at depth d, by Boost's Gauss-Kronrod in t = sqrt(b - s) (the chord's square root at
// s = b becomes smooth): to ~1e-16, far below the 1e-12 asserted.
double gamma_closed_form(double d, double h, double b) {
  const double t_max = std::sqrt(std::max(0.0, b - d / h));
  if (t_max == 0.0) return 1.0;
  const double cap = boost::math::quadrature::gauss_kronrod<double, 61>::integrate(
      [&](double t) { return 2 * t * chord_integral(b - t * t, b); }, 0.0, t_max, 10, 1e-16);
  return 1 - cap;
}

// ---------------------------------------------------------------------------------------------
// Claim 1: Gamma = 1/2 on a flat surface for every h (eq. 10). Reference: the symmetry of the
// half-disc; tolerance 1e-14 (a few eps on a value of size 1). The curved surface and corners:
// Claim01b below.
TEST(PaperClaims, Claim01_GammaIsHalfOnFlatSurface) {
  double worst = 0;
  for (const std::string kernel : {"gaussian", "wendland_c2", "cubic_spline"})
    for (double h : {1e-3, 0.0125, 0.05, 0.1, 1.0, 7.3}) {
      const Sweep s = run({0.0}, h, "-y", {"x", "-y"}, {"Gamma"}, kernel);
      const double e = std::abs(s.r[0].gamma->value - 0.5);
      worst = std::max(worst, e);
      EXPECT_LT(e, 1e-14) << kernel << " h = " << h;
    }
  std::printf("claim 1: max |Gamma(0,0) - 1/2| over 3 kernels x 6 h = %.3g\n", worst);
}

// Claim 1, curved part: Gamma -> 1/2 on a smooth curve as h -> 0, with an O(h) curvature term,
// and Gamma = alpha / (2 pi) at a corner of angle alpha.
//
// Closed form of the curvature term. At a surface point of a disc of curvature kappa = 1/R the
// fluid near the point is y <= -kappa x^2/2 + O(x^4) (drop) or y <= +kappa x^2/2 + O(x^4)
// (cavity), so Gamma = 1/2 -/+ int W(|x|, 0) kappa x^2/2 dx + ... = 1/2 -/+ c kappa h with
//   c h = int_0^delta W(x, 0) x^2 dx   (W radial, dW/dy = 0 on y = 0: no O(kappa h) term from
//   the variation of W across the thin crescent).
// Drop and cavity of the same circle fill the support between them, Gamma_drop + Gamma_cavity = 1
// exactly, so Gamma - 1/2 is odd in kappa: Gamma = 1/2 -/+ c (h/R) + O((h/R)^3). The constants:
//   truncated Gaussian (B1): c = [sqrt(pi)/4 erf(b) - (b/2 + b^3/3) e^{-b^2}] / (pi [1 - (1 + b^2)
//   e^{-b^2}])
//                            = 0.140805581084349 for b = 3 (untruncated: 1/(4 sqrt(pi)) =
//                            0.141047);
//   Wendland C2:  c = (7/(4 pi)) int_0^2 (1 - q/2)^4 (2q + 1) q^2 dq = 1/(3 pi);
//   cubic spline: c = (10/(7 pi)) [int_0^1 (1 - 3q^2/2 + 3q^3/4) q^2 dq + int_1^2 (2 - q)^3/4 q^2
//   dq] = 5/(14 pi)
// (sympy). Measured: Gamma at the surface point for h = R 2^-k, k = 3..10 (R = 1); the
// least-squares fit (Gamma - 1/2)/(h/R) = -/+ c + d (h/R)^2 over the eight h gives c.
double curvature_constant(const std::string& kernel, double b) {
  const double pi = std::numbers::pi;
  if (kernel == "wendland_c2") return 1.0 / (3.0 * pi);
  if (kernel == "cubic_spline") return 5.0 / (14.0 * pi);
  const double e = std::exp(-b * b);
  return (std::sqrt(pi) / 4 * std::erf(b) - (b / 2 + b * b * b / 3) * e) /
         (pi * (1 - (1 + b * b) * e));
}

// Gamma at the points x of a scene on the given surface (the general oracle, oracle.hpp).
std::vector<double> gamma_on(const nlohmann::json& surface,
                             const std::vector<std::array<double, 2>>& xs,
                             const std::string& kernel, double h, double b = 3.0) {
  nlohmann::json k{{"type", kernel}, {"h", h}};
  if (kernel == "gaussian") k["b"] = b;
  nlohmann::json pts = nlohmann::json::array();
  for (const auto& x : xs) pts.push_back({x[0], x[1]});
  const Scene s = parse_scene(
      {{"kernel", k}, {"surface", surface}, {"points", pts}, {"quantities", {"Gamma"}}});
  const Oracle oracle(s);
  std::vector<double> g;
  for (const auto& x : s.points) g.push_back(oracle.evaluate(x).gamma->value);
  return g;
}

TEST(PaperClaims, Claim01b_GammaOnCurvedSurfaceTendsToHalf) {
  const double R = 1.0;
  const nlohmann::json drop{
      {"type", "disc"}, {"center", {0.0, -R}}, {"radius", R}, {"fluid", "inside"}};
  const nlohmann::json cavity{
      {"type", "disc"}, {"center", {0.0, R}}, {"radius", R}, {"fluid", "outside"}};
  std::printf("claim 1b: Gamma at the surface point (0, 0) of a disc R = 1, h = R 2^-k\n");
  for (const std::string kernel : {"gaussian", "wendland_c2", "cubic_spline"}) {
    const double c = curvature_constant(kernel, 3.0);
    std::vector<double> t, drop_c, cavity_c;  // t = h/R; (Gamma - 1/2)/(h/R)
    std::printf("  %s: closed form c = %.15f\n", kernel.c_str(), c);
    for (int k = 3; k <= 10; ++k) {
      const double h = R * std::ldexp(1.0, -k);
      const double gd = gamma_on(drop, {{0.0, 0.0}}, kernel, h)[0];
      const double gc = gamma_on(cavity, {{0.0, 0.0}}, kernel, h)[0];
      // drop and cavity fill the support: an identity, to round-off (values of size 1)
      EXPECT_NEAR(gd + gc, 1.0, 1e-14) << kernel << " h = " << h;
      t.push_back(h / R);
      drop_c.push_back((gd - 0.5) / (h / R));
      cavity_c.push_back((gc - 0.5) / (h / R));
      std::printf(
          "    k = %2d  Gamma drop %.15f  cavity %.15f  (Gamma - 1/2)/(h/R): %+.12f %+.12f\n", k,
          gd, gc, drop_c.back(), cavity_c.back());
    }
    // least squares v = a + d t^2 + e t^4: the correction is odd in kappa, so even in t after
    // dividing by t (Eigen's column-pivoting QR)
    auto fit = [&](const std::vector<double>& v) {
      Eigen::MatrixXd A(Eigen::Index(t.size()), 3);
      Eigen::VectorXd rhs(Eigen::Index(t.size()));
      for (std::size_t i = 0; i < t.size(); ++i) {
        const double t2 = t[i] * t[i];
        A.row(Eigen::Index(i)) << 1.0, t2, t2 * t2;
        rhs(Eigen::Index(i)) = v[i];
      }
      const Eigen::VectorXd x = A.colPivHouseholderQr().solve(rhs);
      return std::array<double, 2>{x(0), x(1)};
    };
    const auto fd = fit(drop_c), fc = fit(cavity_c);
    std::printf(
        "    fit: drop c = %.12f (d = %+.4f), cavity c = %.12f (d = %+.4f); closed form %.12f; "
        "|fit - closed form| / c = %.2e, %.2e\n",
        -fd[0], fd[1], fc[0], fc[1], c, std::abs(-fd[0] - c) / c, std::abs(fc[0] - c) / c);
    // Tolerance on c, relative: the oracle's Gamma is good to its tolerance 1e-13 (~1e-15 in
    // fact), which becomes <= 1e-10 in (Gamma - 1/2)/(h/R) at h/R = 2^-10, i.e. ~1e-9 of c, times
    // the fit's amplification (a few); the neglected t^6 term is smaller still (measured: 7e-11
    // Gaussian, 1e-11 Wendland and cubic). 1e-8 holds that; a wrong constant fails by far (the
    // untruncated Gaussian's 1/(4 sqrt(pi)) is 1.7e-3 off, the fit without t^4 1.3e-7).
    const double kFitTolerance = 1e-8;
    EXPECT_NEAR(-fd[0], c, kFitTolerance * c) << kernel << " drop";
    EXPECT_NEAR(fc[0], c, kFitTolerance * c) << kernel << " cavity";
    EXPECT_LT(drop_c.back(), 0.0) << "a drop has Gamma below 1/2";
    EXPECT_GT(cavity_c.back(), 0.0) << "a cavity has Gamma above 1/2";
  }

  // Corners: at the vertex of a straight-sided corner of angle alpha whose other sides lie
  // beyond the support, Omega* is a circular sector of angle alpha and W is radial, so
  // Gamma = alpha/(2 pi) exactly, for every h (as long as the support stays inside the two
  // sides). Tolerance 1e-14: round-off on a value of size 1.
  const double pi = std::numbers::pi, L = 10.0;
  struct Corner {
    double degrees;
    nlohmann::json polygon;
  };
  const double a30 = 30.0 * pi / 180.0;
  const std::vector<Corner> corners{
      {30.0,
       {{"type", "polygon"},
        {"vertices", {{0.0, 0.0}, {L, 0.0}, {L * std::cos(a30), L * std::sin(a30)}}}}},
      {90.0, {{"type", "polygon"}, {"vertices", {{0.0, 0.0}, {L, 0.0}, {L, L}, {0.0, L}}}}},
      {270.0,
       {{"type", "polygon"}, {"vertices", {{0.0, 0.0}, {-L, L}, {-L, -L}, {L, -L}, {L, L}}}}}};
  double worst = 0;
  for (const auto& corner : corners)
    for (const std::string kernel : {"gaussian", "wendland_c2", "cubic_spline"})
      for (double h : {0.01, 0.1, 1.0}) {
        const double g = gamma_on(corner.polygon, {{0.0, 0.0}}, kernel, h)[0];
        const double expected = corner.degrees / 360.0;
        worst = std::max(worst, std::abs(g - expected));
        EXPECT_NEAR(g, expected, 1e-14) << corner.degrees << " degrees, " << kernel << " h = " << h;
        if (kernel == "gaussian" && h == 0.1)
          std::printf("  corner %5.1f deg: Gamma(vertex) = %.16f, alpha/2pi = %.16f\n",
                      corner.degrees, g, expected);
      }
  std::printf(
      "  corners 30, 90, 270 deg x 3 kernels x h = 0.01, 0.1, 1: max |Gamma - alpha/2pi| = %.3g\n",
      worst);
}

// Claim 2: <f> = f/2 + O(h) on the surface, and O(h) when f = 0 there (eqs. 12, 13).
// Measured at x = (0, 0) for f = 1 + x + 2y + x^2 - xy + y^2/2 (f = 1 there) and f = -y(1 + x + y);
// "O(h)" means a fitted slope in [0.9, 1.1] (Taylor: the leading term is h * int eta W).
TEST(PaperClaims, Claim02_SmoothedValueIsHalfPlusOh) {
  std::vector<double> e_nonzero, e_zero;
  for (double h : kHs) {
    e_nonzero.push_back(
        run({0.0}, h, "1 + x + 2*y + x^2 - x*y + 0.5*y^2", {"x", "-y"}, {"p"}).r[0].p_mean->value -
        0.5);
    e_zero.push_back(run({0.0}, h, kQuadP, {"x", "-y"}, {"p"}).r[0].p_mean->value);
  }
  std::printf("claim 2: at x = (0,0), h = 0.1, 0.05, 0.025, 0.0125\n");
  print_series("<f> - f/2, f = 1+x+2y+x^2-xy+y^2/2", e_nonzero);
  print_series("<f>, f = -y(1 + x + y)", e_zero);
  EXPECT_NEAR(slope(kHs, e_nonzero), 1.0, 0.1);
  EXPECT_NEAR(slope(kHs, e_zero), 1.0, 0.1);
}

// Claim 3: grad Gamma as a volume integral = minus the surface integral of W n (eq. 16).
// Two computations from different integrands (the W'/r cap against the chord of W at the
// surface): an identity between fsq's outputs, tolerance 1e-12 / h. For the Gaussian both are
// also held to the closed form gradGamma = (0, -I(d/h)/h) (accuracy evidence), 1e-12 / h.
TEST(PaperClaims, Claim03_GradGammaVolumeEqualsSurface) {
  double worst = 0, biggest = 0, worst_closed = 0;
  for (const std::string kernel : {"gaussian", "wendland_c2", "cubic_spline"}) {
    const double h = 0.05, delta = kernel == "gaussian" ? 3 * h : 2 * h;
    const Sweep s = run(layer(delta, 101), h, "-y", {"x", "-y"}, {"gradGamma"}, kernel);
    for (std::size_t i = 0; i < s.r.size(); ++i) {
      const auto& r = s.r[i];
      for (int c : {0, 1}) {
        const double d = std::abs(r.grad_gamma->value[std::size_t(c)] -
                                  r.grad_gamma_surface->value[std::size_t(c)]);
        worst = std::max(worst, d * h);
        EXPECT_LT(d * h, 1e-12);
      }
      if (kernel == "gaussian") {
        const double closed = -chord_integral(s.abs_y[i] / h, 3.0) / h;
        for (const auto* g : {&r.grad_gamma->value, &r.grad_gamma_surface->value}) {
          EXPECT_LT(std::abs((*g)[0]) * h, 1e-12) << "|y| = " << s.abs_y[i];
          EXPECT_LT(std::abs((*g)[1] - closed) * h, 1e-12) << "|y| = " << s.abs_y[i];
          worst_closed = std::max(worst_closed, std::abs((*g)[1] - closed) * h);
        }
      }
      biggest = std::max(biggest, std::abs(r.grad_gamma->value[1]) * h);
    }
  }
  std::printf(
      "claim 3: max h |gradGamma_vol - gradGamma_surf| = %.3g over the layer "
      "(max h |gradGamma| = %.3f); Gaussian against the closed form: max h |gradGamma - closed| "
      "= %.3g\n",
      worst, biggest, worst_closed);
}

// Claim 4: [std] of a constant f0 equals f0 grad Gamma (eq. 18), nonzero near the surface.
// Against f0 times the oracle's volume grad Gamma this is an identity by construction (both are
// f0 mu^dW, the same moments: 0 exactly); the evidence is std against the closed form
// f0 (0, -I(d/h)/h) over the layer. Tolerance 1e-12 f0 / h.
TEST(PaperClaims, Claim04_StdOfConstantIsF0GradGamma) {
  const double h = 0.05, f0 = 2.5;
  const Sweep s = run_layer(h, "2.5", {"x", "-y"}, {"gradGamma_volume", "gradp:std"});
  double worst = 0, worst_closed = 0, at_surface = 0;
  for (std::size_t i = 0; i < s.r.size(); ++i) {
    const auto& r = s.r[i];
    const auto g = gradp(r, GradientForm::std);
    for (int c : {0, 1})
      worst = std::max(
          worst, std::abs(g[std::size_t(c)] - f0 * r.grad_gamma->value[std::size_t(c)]) * h / f0);
    const double closed = -f0 * chord_integral(s.abs_y[i] / h, 3.0) / h;
    worst_closed =
        std::max({worst_closed, std::abs(g[0]) * h / f0, std::abs(g[1] - closed) * h / f0});
  }
  at_surface = gradp(s.r[0], GradientForm::std)[1];
  std::printf(
      "claim 4: f0 = 2.5, h = 0.05: max h|std - f0 gradGamma|/f0 = %.3g; "
      "max h|std - closed form|/f0 = %.3g; std_y at the surface = %.6f (not 0; closed form %.6f)\n",
      worst, worst_closed, at_surface, -f0 * chord_integral(0.0, 3.0) / h);
  EXPECT_LT(worst, 1e-12);
  EXPECT_LT(worst_closed, 1e-12);
  EXPECT_GT(std::abs(at_surface) * h / f0, 0.1);
}

// Claim 5: for linear p (zero on the surface), [std] = grad p Gamma (eq. 20): half the exact
// value on the surface. p = -1.7 y; tolerance 1e-12 |grad p|, against the oracle's Gamma (an
// identity between fsq's outputs: the W'/r table against the W table) and against the closed
// form Gamma(d) above (accuracy evidence); on the surface 1/2 to 1e-14 (round-off on size 1).
TEST(PaperClaims, Claim05_StdOfLinearIsGradPTimesGamma) {
  const double h = 0.05;
  const Sweep s = run_layer(h, "-1.7*y", {"x", "-y"}, {"Gamma", "gradp:std"});
  double worst = 0, worst_closed = 0;
  for (std::size_t i = 0; i < s.r.size(); ++i) {
    const auto& r = s.r[i];
    const auto g = gradp(r, GradientForm::std);
    worst = std::max({worst, std::abs(g[1] - (-1.7) * r.gamma->value) / 1.7, std::abs(g[0]) / 1.7});
    worst_closed = std::max(worst_closed,
                            std::abs(g[1] - (-1.7) * gamma_closed_form(s.abs_y[i], h, 3.0)) / 1.7);
  }
  const double ratio = gradp(s.r[0], GradientForm::std)[1] / -1.7;
  std::printf(
      "claim 5: p = -1.7y: max |std - gradp Gamma|/|gradp| = %.3g (closed-form Gamma: %.3g); "
      "std/exact at the surface = %.15f\n",
      worst, worst_closed, ratio);
  EXPECT_LT(worst, 1e-12);
  EXPECT_LT(worst_closed, 1e-12);
  EXPECT_NEAR(ratio, 0.5, 1e-14);
}

// Claim 6: u = u0 = const: the volume part u0 . int grad W and the surface part
// int u0 . n* W of [raw] (eq. 21) each grow like 1/h, their sum stays bounded.
// Measured at (0, 0) with u0 = (0.3, 1): slope in [-1.05, -0.95] for each part, and the sum
// below 1e-12 / h (here it is exactly 0: eq. 16).
TEST(PaperClaims, Claim06_RawDivergencePartsGrowLikeOneOverH) {
  std::vector<double> vol, surf, sum;
  for (double h : kHs) {
    const Sweep s = run({0.0}, h, "-y", {"0.3", "1"}, {"gradGamma", "divu:raw"});
    const auto& r = s.r[0];
    const double v = 0.3 * r.grad_gamma->value[0] + 1.0 * r.grad_gamma->value[1];
    const double su =
        -(0.3 * r.grad_gamma_surface->value[0] + 1.0 * r.grad_gamma_surface->value[1]);
    vol.push_back(v);
    surf.push_back(su);
    sum.push_back(divu(r, DivergenceForm::raw));
    EXPECT_LT(std::abs(sum.back()) * h, 1e-12);
    EXPECT_LT(std::abs(v + su - sum.back()) * h, 1e-12);
  }
  std::printf("claim 6: u0 = (0.3, 1) at x = (0,0)\n");
  print_series("volume part  u0 . int grad W", vol);
  print_series("surface part int u0 . n W", surf);
  std::printf("  %-44s", "raw = sum");
  for (double x : sum) std::printf(" %12.5e", x);
  std::printf("\n");
  EXPECT_NEAR(slope(kHs, vol), -1.0, 0.05);
  EXPECT_NEAR(slope(kHs, surf), -1.0, 0.05);
}

// Claim 7: the volume part [B] and the surface part of [full] div u are each O(h) at the
// surface (eqs. A6, A9) when div u = 0 there. Two quadratic fields with div u = 0 on y = 0:
// the paper's u = (x^2+xy+y^2, x^2-2xy+y^2) and u = (x + xy + y^2, -y + x^2 + y^2/2) (a linear
// part too). "O(h)": fitted slope >= 0.95.
TEST(PaperClaims, Claim07_FullDivergencePartsAreOhAtSurface) {
  const std::vector<std::array<std::string, 2>> fields{kQuadU,
                                                       {"x + x*y + y^2", "-y + x^2 + 0.5*y^2"}};
  std::printf("claim 7: at x = (0,0)\n");
  for (const auto& u : fields) {
    std::vector<double> vol, surf;
    for (double h : kHs) {
      const Sweep s = run({0.0}, h, "-y", u, {"divu:B,surface,full"});
      vol.push_back(divu(s.r[0], DivergenceForm::B));
      surf.push_back(divu(s.r[0], DivergenceForm::surface));
    }
    std::printf("  u = (%s, %s)\n", u[0].c_str(), u[1].c_str());
    print_series("volume part (B)", vol);
    print_series("surface part", surf);
    EXPECT_GE(slope(kHs, vol), 0.95);
    EXPECT_GE(slope(kHs, surf), 0.95);
  }
}

// Claim 8: [B] -> grad p lim Gamma as h -> 0 at the surface (eq. 33), like [std], but its mean
// error over the layer is below [std]'s (Fig. 6). p = -y(1 + x + y) (grad p = (0, -1) at 0):
// |B_y(0,0) - (-1/2)| = O(h) (slope in [0.9, 1.1]); mean |error| and mean signed error of B and
// std over the layer for each h (p = -y: exactly h-independent, it is a function of y/h).
TEST(PaperClaims, Claim08_BonetLokTendsToHalfButSmallerMeanError) {
  std::vector<double> dev;
  for (double h : kHs)
    dev.push_back(gradp(run({0.0}, h, kQuadP, {"x", "-y"}, {"gradp:B"}).r[0], GradientForm::B)[1] +
                  0.5);
  std::printf("claim 8: p = -y(1+x+y) at x = (0,0)\n");
  print_series("B_y + 1/2 (-> 0: B -> grad p / 2)", dev);
  EXPECT_NEAR(slope(kHs, dev), 1.0, 0.1);
  for (const char* p : {"-y", kQuadP}) {
    std::printf("  p = %s, layer means over 0 <= |y| <= 3h\n", p);
    std::printf("  %8s %14s %14s %14s %14s %8s\n", "h", "mean|B-ex|", "mean|std-ex|", "mean(B-ex)",
                "mean(std-ex)", "ratio");
    for (double h : kHs) {
      const Sweep s = run_layer(h, p, {"x", "-y"}, {"gradp:std,B"});
      const double eb = mean_grad_error(s, GradientForm::B, 1),
                   es = mean_grad_error(s, GradientForm::std, 1);
      const double sb = layer_mean(s, [&](std::size_t i) {
        return gradp(s.r[i], GradientForm::B)[1] - s.r[i].gradp_exact[1];
      });
      const double ss = layer_mean(s, [&](std::size_t i) {
        return gradp(s.r[i], GradientForm::std)[1] - s.r[i].gradp_exact[1];
      });
      std::printf("  %8.4f %14.6e %14.6e %14.6e %14.6e %8.4f\n", h, eb, es, sb, ss, eb / es);
      EXPECT_LT(eb, es) << "mean |error| of B below std's, h = " << h;
      EXPECT_LT(std::abs(sb), 0.5 * std::abs(ss))
          << "signed mean error of B (oscillates) well below std's";
    }
  }
}

// Claim 9: [S] equals the exact gradient for linear p (zero on the surface): p = -1.7 y over
// the layer; tolerance 1e-12 |grad p|.
TEST(PaperClaims, Claim09_ShepardExactForLinearP) {
  for (double h : {0.05, 0.02}) {
    const Sweep s = run_layer(h, "-1.7*y", {"x", "-y"}, {"gradp:S"});
    const double worst = layer_max(s, [&](std::size_t i) {
      const auto g = gradp(s.r[i], GradientForm::S);
      return std::max(std::abs(g[0]), std::abs(g[1] + 1.7)) / 1.7;
    });
    std::printf("claim 9: p = -1.7y, h = %g: max |S - grad p| / |grad p| over the layer = %.3g\n",
                h, worst);
    EXPECT_LT(worst, 1e-12);
  }
}

// Claim 10: quadratic p = -y(1 + x + y), h = 0.05 (Fig. 7): (a) [S] is the best dp/dy of std,
// B, S (mean |error| over the layer); (b) in x, [S] is worse than [std]; (c) [B] and [std]
// coincide in x at x = 0 (p(x) dGamma/dx = 0 by symmetry; tolerance 1e-13 |grad p|).
TEST(PaperClaims, Claim10_ShepardBestInYWorseInX) {
  const Sweep s = run_layer(0.05, kQuadP, {"x", "-y"}, {"gradp:std,B,S"});
  const double ys = mean_grad_error(s, GradientForm::std, 1),
               yb = mean_grad_error(s, GradientForm::B, 1),
               yS = mean_grad_error(s, GradientForm::S, 1);
  const double xs = mean_grad_error(s, GradientForm::std, 0),
               xS = mean_grad_error(s, GradientForm::S, 0);
  const double bx = layer_max(s, [&](std::size_t i) {
    return std::abs(gradp(s.r[i], GradientForm::B)[0] - gradp(s.r[i], GradientForm::std)[0]);
  });
  std::printf(
      "claim 10: p = -y(1+x+y), h = 0.05, mean |error| over the layer\n"
      "  dp/dy: std %.6e  B %.6e  S %.6e   (S/std %.4f, S/B %.4f)\n"
      "  dp/dx: std %.6e  S %.6e   (S/std %.4f)\n  max |B_x - std_x| = %.3g\n",
      ys, yb, yS, yS / ys, yS / yb, xs, xS, xS / xs, bx);
  EXPECT_LT(yS, 0.5 * std::min(ys, yb));
  EXPECT_GT(xS, 1.5 * xs);
  EXPECT_LT(bx, 1e-13);
}

// Claim 11: [C] matches the exact gradient better than [B] for linear and quadratic p
// (Figs. 8, 9). Mean |error|, max |error| and rms error over the layer, h = 0.05 and 0.02
// (p = -y: the errors are functions of y/h, so both h give the same numbers). Margins: the
// asserted factors (0.5, 0.9, 1.05, 2) sit well inside the measured ratios printed.
TEST(PaperClaims, Claim11_SymmetrisedShepardAgainstBonetLok) {
  std::printf("claim 11: mean |error| (max |error|) over the layer\n");
  std::printf("  %-16s %6s %4s %14s %14s %8s %12s %12s %12s %12s\n", "p", "h", "comp", "mean|B-ex|",
              "mean|C-ex|", "C/B", "max|B-ex|", "max|C-ex|", "rms(B-ex)", "rms(C-ex)");
  struct Case {
    const char* p;
    double h;
    int comp;
  };
  for (const Case& c :
       {Case{"-y", 0.05, 1}, Case{"-y", 0.02, 1}, Case{kQuadP, 0.05, 1}, Case{kQuadP, 0.05, 0}}) {
    const Sweep s = run_layer(c.h, c.p, {"x", "-y"}, {"gradp:B,C"});
    const double eb = mean_grad_error(s, GradientForm::B, c.comp),
                 ec = mean_grad_error(s, GradientForm::C, c.comp);
    auto max_err = [&](GradientForm f) {
      return layer_max(s, [&](std::size_t i) {
        return std::abs(gradp(s.r[i], f)[std::size_t(c.comp)] -
                        s.r[i].gradp_exact[std::size_t(c.comp)]);
      });
    };
    auto rms_err = [&](GradientForm f) {
      return std::sqrt(layer_mean(s, [&](std::size_t i) {
        const double e =
            gradp(s.r[i], f)[std::size_t(c.comp)] - s.r[i].gradp_exact[std::size_t(c.comp)];
        return e * e;
      }));
    };
    const double mb = max_err(GradientForm::B), mc = max_err(GradientForm::C);
    const double rb = rms_err(GradientForm::B), rc = rms_err(GradientForm::C);
    std::printf("  %-16s %6.3f %4s %14.6e %14.6e %8.4f %12.6e %12.6e %12.6e %12.6e\n", c.p, c.h,
                c.comp ? "y" : "x", eb, ec, ec / eb, mb, mc, rb, rc);
    // What the numbers show (see plots/README_FIGURES.md): in y, C beats B on the max and the rms
    // error for both fields (by 2.6x and 1.3x for linear p), but on the mean |error| only for
    // quadratic p (ratio 0.95): for linear p C's mean |error| is 10 % above B's. In x at x = 0,
    // C = S (the p(x) term has no x component by symmetry), which is worse than B = std.
    if (c.comp == 1) {
      EXPECT_LT(mc, 0.5 * mb) << c.p << " h = " << c.h;
      EXPECT_LT(rc, 0.9 * rb) << c.p << " h = " << c.h;
      if (std::string(c.p) == "-y") {
        EXPECT_GT(ec, 1.05 * eb)
            << "disagrees with the paper: mean |error| of C above B's for linear p";
      } else {
        EXPECT_LT(ec, eb);
      }
    } else {
      EXPECT_GT(ec, 2.0 * eb) << "disagrees with the paper: C worse than B in x";
    }
  }
}

// Claim 12: u = (x, -y): [full] div equals div u = 0 (tolerance 1e-12 / h times |grad u| = 1,
// i.e. round-off of O(1/h) parts); [B] differs a lot and its maximum over the layer does not
// decrease with h (fitted slope of max |B| within 0.05 of 0: it is a function of y/h).
TEST(PaperClaims, Claim12_LinearVelocityFullExactBNot) {
  std::vector<double> max_full, max_b, where;
  for (double h : kHs) {
    const Sweep s = run_layer(h, "-y", {"x", "-y"}, {"divu:full,B"});
    max_full.push_back(
        layer_max(s, [&](std::size_t i) { return std::abs(divu(s.r[i], DivergenceForm::full)); }));
    std::size_t arg = 0;
    double m = 0;
    for (std::size_t i = 0; i < s.r.size(); ++i)
      if (std::abs(divu(s.r[i], DivergenceForm::B)) > m)
        m = std::abs(divu(s.r[i], DivergenceForm::B)), arg = i;
    max_b.push_back(m);
    where.push_back(s.abs_y[arg] / h);
    EXPECT_LT(max_full.back() * h, 1e-12);
  }
  std::printf("claim 12: u = (x, -y), max over the layer\n");
  std::printf("  %-44s", "max |full|");
  for (double x : max_full) std::printf(" %12.5e", x);
  std::printf("\n");
  print_series("max |B|", max_b);
  std::printf("  %-44s", "|y|/h at the max of |B|");
  for (double x : where) std::printf(" %12.5f", x);
  std::printf("\n");
  EXPECT_NEAR(slope(kHs, max_b), 0.0, 0.05);
  EXPECT_GT(max_b.back(), 0.2);
}

// Claim 13: u = (x^2+xy+y^2, x^2-2xy+y^2) (div u = 3y), h = 0.05: [full] and [B] both close to
// div u: mean |error| over the layer relative to max |div u| = 3 delta, asserted below 5 %.
TEST(PaperClaims, Claim13_QuadraticVelocityBothClose) {
  const double h = 0.05;
  const Sweep s = run_layer(h, "-y", kQuadU, {"divu:full,B"});
  const double scale = 3 * 3 * h;
  const double ef = layer_mean(s, [&](std::size_t i) {
    return std::abs(divu(s.r[i], DivergenceForm::full) - s.r[i].divu_exact);
  });
  const double eb = layer_mean(s, [&](std::size_t i) {
    return std::abs(divu(s.r[i], DivergenceForm::B) - s.r[i].divu_exact);
  });
  const double mf = layer_max(s, [&](std::size_t i) {
    return std::abs(divu(s.r[i], DivergenceForm::full) - s.r[i].divu_exact);
  });
  const double mb = layer_max(s, [&](std::size_t i) {
    return std::abs(divu(s.r[i], DivergenceForm::B) - s.r[i].divu_exact);
  });
  std::printf(
      "claim 13: u quadratic, h = 0.05, relative to max|div u| = %.2f: mean |full - ex| %.4f, "
      "mean |B - ex| %.4f, max |full - ex| %.4f, max |B - ex| %.4f\n",
      scale, ef / scale, eb / scale, mf / scale, mb / scale);
  EXPECT_LT(ef / scale, 0.05);
  EXPECT_LT(eb / scale, 0.05);
}

}  // namespace
}  // namespace fsq
