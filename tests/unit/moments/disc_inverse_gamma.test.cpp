// The C and D forms near a disc (disc_inverse_gamma_moments.hpp) against independent algorithms:
//  - the disc's Gamma(depth) by its radial integral and its table against the cone
//    decomposition (support_moments), a different algorithm, at depths off the table's nodes;
//  - the 1/Gamma(x*)-weighted band moments J_ij (polar about the centre, Gamma from the table)
//    against polar coordinates about x with Boost's rules and Gamma(x*) by its radial integral
//    (no table; checked against the cone decomposition in the first test);
//  - discs smaller than the support (R < delta: the extra loci where x*'s support holds the
//    whole disc), a drop held whole by the support of x, a cavity;
//  - the Oracle's C and D forms on a drop against the float128 reference of group bench
//    (reference_compare.hpp), and, on discs smaller than the support where no reference has
//    them, the requested accuracy reached by fsq's own estimate (a consistency check).
#include <gtest/gtest.h>

#include <boost/math/quadrature/gauss.hpp>
#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "fsq/moments/disc_inverse_gamma_moments.hpp"
#include "fsq/moments/support_moments.hpp"
#include "fsq/oracle/oracle.hpp"
#include "fsq/oracle/scene.hpp"
#include "support/reference_compare.hpp"

namespace {

using fsq::DiscSurface;

const fsq::AnyKernel kKernel = fsq::make_kernel("gaussian", 0.05, 3.0);
constexpr double kDelta = 0.15;

fsq::GammaTable disc_table(const DiscSurface& disc) { return fsq::disc_gamma_table(kKernel, disc); }

// Gamma by the cone decomposition. Gamma alone ({0, -1, -1}) may take the disc's fast path, a
// series of the very radial integral tested against this: the surface table asked too
// ({0, -1, 0}) keeps the cone decomposition, and the count of its nodes shows it.
double direct_gamma(const DiscSurface& disc, fsq::Vec2 x, double* error = nullptr) {
  const auto m = fsq::support_moments(kKernel, disc, x, {0, -1, 0}, 1e-15);
  // (every depth here is below delta: a piece of the circle is in the support)
  EXPECT_GT(m.evaluations, 1) << "the cone decomposition, not the disc's series";
  if (error) *error = m.W.error(0, 0);
  return m.W.value(0, 0);
}

TEST(DiscGamma, RadialIntegralAndTableAgreeWithTheConeDecomposition) {
  // R < delta: a drop whose support circle holds it all below depth 2R - delta = 0.05, a drop
  // smaller than half the support (always), a cavity whose support passes it all beyond depth
  // delta - 2R = 0.07
  for (const DiscSurface disc :
       {DiscSurface{{0.0, -1.0}, 1.0, true}, DiscSurface{{0.3, 0.2}, 0.4, false},
        DiscSurface{{0.1, -0.2}, 0.1, true}, DiscSurface{{0.0, 0.0}, 0.06, true},
        DiscSurface{{0.2, 0.1}, 0.04, false}}) {
    const fsq::GammaTable table = disc_table(disc);
    const double depth_end = disc.fluid_inside ? std::min(disc.radius, kDelta) : kDelta;
    double worst = 0.0, worst_radial = 0.0;
    for (int k = 0; k <= 40; ++k) {
      const double depth = depth_end * (k + 0.37) / 41;  // off the Chebyshev nodes
      const double sign = disc.fluid_inside ? -1.0 : 1.0;
      const fsq::Vec2 x{disc.centre[0] + (disc.radius + sign * depth) * 0.6,
                        disc.centre[1] + (disc.radius + sign * depth) * 0.8};
      double e_direct = 0.0;
      const double g = direct_gamma(disc, x, &e_direct);
      const auto [c, e] = fsq::disc_gamma_complement(kKernel, disc, depth);
      EXPECT_LE(std::abs((1 - c) - g), e + e_direct) << "depth " << depth;
      const double allowed = table.error() + table.relative_error() * c + e_direct;
      EXPECT_LE(std::abs(table.gamma(depth) - g), allowed) << "depth " << depth;
      // and, whatever the estimates say: the radial integral within 1e-14 (Gamma is of size 1,
      // both are asked 1e-15), the table within 5e-14 (the budget of the C and D forms for a
      // Gamma(x*) table, which Oracle holds the flat table's bound to as well)
      EXPECT_LE(std::abs((1 - c) - g), 1e-14) << "depth " << depth;
      EXPECT_LE(std::abs(table.gamma(depth) - g), 5e-14) << "depth " << depth;
      worst = std::max(worst, std::abs(table.gamma(depth) - g));
      worst_radial = std::max(worst_radial, std::abs((1 - c) - g));
    }
    std::printf(
        "disc R = %g (%s): radial integral vs cone decomposition worst %.2g; "
        "table vs cone decomposition worst %.2g, table bound %.2g + %.2g (1 - Gamma)\n",
        disc.radius, disc.fluid_inside ? "drop" : "cavity", worst_radial, worst, table.error(),
        table.relative_error());
  }
}

// J_ij in polar coordinates about x (not about the centre, as the library): for each radius r
// the directions theta whose x* = x + r (cos theta, sin theta) lies in the band form intervals in
// closed form (s^2 = D^2 + r^2 + 2 D r cos(theta - beta)); each by a 40-point Gauss rule after a
// cosine map (phi ~ (s - lo)^{5/2} at their ends), r by Boost's adaptive Gauss-Kronrod after the
// same map on each piece between the radii where an arc appears or closes, and
// phi(x*) = 1/Gamma - 1 from the radial integral disc_gamma_complement (no table).
// For R < delta phi(s) is also not smooth at the radii s_c of disc_gamma_breakpoints(): the
// direction intervals are split where x* crosses them, and r where those circles' arcs appear or
// close.
double polar_J(const DiscSurface& disc, fsq::Vec2 x, int i, int j, double* error) {
  using boost::math::quadrature::gauss;
  using boost::math::quadrature::gauss_kronrod;
  const double R = disc.radius, lo = disc.fluid_inside ? std::max(R - kDelta, 0.0) : R;
  const double hi = disc.fluid_inside ? R : R + kDelta;
  std::vector<double> s_cuts;
  for (double d : fsq::disc_gamma_breakpoints(kKernel, disc))
    s_cuts.push_back(disc.fluid_inside ? R - d : R + d);
  const fsq::GaussianKernel& k = std::get<fsq::GaussianKernel>(kKernel);
  const double ox = x[0] - disc.centre[0], oy = x[1] - disc.centre[1];
  const double D = std::hypot(ox, oy), beta = std::atan2(oy, ox);
  auto phi_at = [&](double s) {
    const double depth = disc.fluid_inside ? R - s : s - R;
    if (depth >= kDelta) return 0.0;
    const double c = fsq::disc_gamma_complement(kKernel, disc, std::max(depth, 0.0)).first;
    return c / (1 - c);
  };
  // cos(theta - beta) in [c_lo, c_hi] keeps s in [lo, hi]
  auto at_radius = [&](double r) {
    const double c_lo = std::clamp((lo * lo - D * D - r * r) / (2 * D * r), -1.0, 1.0);
    const double c_hi = std::clamp((hi * hi - D * D - r * r) / (2 * D * r), -1.0, 1.0);
    if (!(c_hi > c_lo)) return 0.0;
    std::vector<double> ts{std::acos(c_hi), std::acos(c_lo)};  // |theta - beta| in [t1, t2]
    for (double sc : s_cuts) {
      const double cc = (sc * sc - D * D - r * r) / (2 * D * r);
      if (cc > c_lo && cc < c_hi) ts.push_back(std::acos(cc));
    }
    std::sort(ts.begin(), ts.end());
    double sum = 0.0;
    for (std::size_t q = 0; q + 1 < ts.size(); ++q) {
      const double t1 = ts[q], t2 = ts[q + 1];
      for (double sign : {1.0, -1.0}) {
        auto f = [&](double u) {
          const double t = t1 + (t2 - t1) * 0.5 * (1 - std::cos(u));
          const double theta = beta + sign * t;
          const double xi = r * std::cos(theta), eta = r * std::sin(theta);
          const double s = std::hypot(ox + xi, oy + eta);
          return 0.5 * (t2 - t1) * std::sin(u) * std::pow(xi, i) * std::pow(eta, j) * phi_at(s);
        };
        sum += gauss<double, 40>::integrate(f, 0.0, std::numbers::pi);
      }
    }
    return r * k.dW_over_r(r) * sum;
  };
  std::vector<double> cuts{0.0, kDelta};
  std::vector<double> radii{lo, hi};
  radii.insert(radii.end(), s_cuts.begin(), s_cuts.end());
  for (double s : radii)
    for (double c : {std::abs(D - s), D + s})
      if (c > 0 && c < kDelta) cuts.push_back(c);
  std::sort(cuts.begin(), cuts.end());
  double total = 0.0;
  *error = 0.0;
  for (std::size_t p = 0; p + 1 < cuts.size(); ++p) {
    // the arcs appear or close like square roots at the cuts: r = a + (b - a)(1 - cos u)/2
    const double a = cuts[p], b = cuts[p + 1];
    auto mapped = [&](double u) {
      return 0.5 * (b - a) * std::sin(u) * at_radius(a + (b - a) * 0.5 * (1 - std::cos(u)));
    };
    double e = 0.0;
    total += gauss_kronrod<double, 31>::integrate(mapped, 0.0, std::numbers::pi, 8, 1e-13, &e);
    *error += e;
  }
  return total;
}

void check_band_moments(const DiscSurface& drop, std::initializer_list<fsq::Vec2> points) {
  const fsq::GammaTable table = disc_table(drop);
  const fsq::MomentTable zero(3);  // nu - mu^dW = J
  double worst = 0.0;
  for (const fsq::Vec2 x : points) {
    std::printf("x = (%g, %g)\n", x[0], x[1]);
    std::fflush(stdout);
    const auto fast = fsq::disc_inverse_gamma_moments(kKernel, table, drop, x, zero, 3);
    const double scale = std::abs(fast.nu.value(0, 0));
    for (auto [i, j] : {std::pair{0, 0}, std::pair{0, 1}, std::pair{1, 0}, std::pair{2, 1}}) {
      // zero by symmetry: the reference would chase round-off
      if ((i == 1 && x[0] == drop.centre[0]) || (j == 1 && x[1] == drop.centre[1])) continue;
      double ref_error = 0.0;
      const double ref = polar_J(drop, x, i, j, &ref_error);
      const double diff = std::abs(fast.nu.value(i, j) - ref);
      std::printf("  J_%d%d: fsq %.16g +- %.2g, reference %.16g +- %.2g\n", i, j,
                  fast.nu.value(i, j), fast.nu.error(i, j), ref, ref_error);
      std::fflush(stdout);
      // 1e-13 of the moment's size (delta^{i+j} |J_00|)
      EXPECT_LE(diff, 1e-13 * scale * std::pow(kDelta, i + j))
          << "x = (" << x[0] << ", " << x[1] << ") J_" << i << j << " fsq " << fast.nu.value(i, j)
          << " reference " << ref;
      // the estimate covers the difference (less the reference's own estimate)
      EXPECT_GE(fast.nu.error(i, j) + ref_error, diff) << "J_" << i << j;
      worst = std::max(worst, diff / (scale * std::pow(kDelta, i + j)));
    }
  }
  std::printf(
      "band moments J_ij vs polar about x with Gamma(x*) from its radial integral: worst |diff| / "
      "(delta^(i+j) |J_00|) = %.2g\n",
      worst);
}

TEST(DiscInverseGamma, BandMomentsAgreeWithPolarCoordinatesAboutTheCentreX) {
  check_band_moments({{0.0, -1.0}, 1.0, true},
                     {fsq::Vec2{0.0, 0.0}, fsq::Vec2{0.0, -0.06}, fsq::Vec2{0.31, -0.11}});
}

// R < delta: phi on the whole drop, Gamma with the depth 2R - delta = 0.05 where x*'s support holds
// the drop; at (0.12, -0.21) the support of x holds the whole drop too (|x - c| + R <= delta).
TEST(DiscInverseGamma, BandMomentsOnADropSmallerThanTheSupport) {
  check_band_moments({{0.1, -0.2}, 0.1, true}, {fsq::Vec2{0.17, -0.23}, fsq::Vec2{0.12, -0.21}});
}

// a cavity of R = 0.04: x*'s support passes the whole cavity beyond depth delta - 2R = 0.07
TEST(DiscInverseGamma, BandMomentsNearACavitySmallerThanTheSupport) {
  check_band_moments({{0.2, 0.1}, 0.04, false}, {fsq::Vec2{0.31, 0.13}});
}

// The Oracle's C and D forms on a drop (disc_inverse_gamma_moments.hpp through the Oracle)
// against the float128 reference (reference_data/bench_curved_gaussian_h0.1_b3.csv, case
// bench_drop: tools/reference/fsq_curved_reference, group bench; nested tanh-sinh with Gamma(x*)
// at every node from the generator's own float128 table of the disc's radial integral, no lib/
// code): grad p C and D, div u C and D, linear and quadratic fields, d/h in {0, 0.5, 1, 2, 2.99}.
// Tolerance and promise of reference_compare.hpp: |fsq - ref| <= 1e-13 |ref| + 1e-14 scale, and
// every estimate at least the true error.
TEST(DiscInverseGamma, OracleCAndDOnADropMatchTheFloat128Reference) {
  const auto rows = fsq::reference::bench_curved_rows("bench_drop", [](const std::string& q) {
    return fsq::reference::nested_form(q) || q == "divu_D";
  });
  ASSERT_EQ(rows.size(), 2u * 5u * (2 + 2 + 1 + 1)) << "two field sets, five depths, 6 components";
  fsq::reference::expect_rows_match(rows, "bench_drop C and D", [](const fsq::reference::Row& r) {
    return fsq::reference::scene_json(r, fsq::reference::bench_curved_surface(r.case_name),
                                      {"gradp:C,D", "divu:C,D"});
  });
}

// Another drop with a cubic p, at points on the surface and in the layer (no reference there):
// the Oracle converges and its estimate is within the requested 1e-12. A consistency check (the
// truth is fsq's own estimate); the test above holds such estimates to the reference.
TEST(DiscInverseGamma, OracleGivesCAndDOnADropToTheRequestedToleranceConsistency) {
  const fsq::Scene scene = fsq::parse_scene_text(R"json({
    "kernel": {"type": "gaussian", "h": 0.05, "b": 3},
    "surface": {"type": "disc", "center": [0, -1], "radius": 1, "fluid": "inside"},
    "points": [[0, 0], [0, -0.05], [0.2, -0.1]],
    "p": "-y*(2 + y)*(1 + x)", "u": ["x^2 + x*y", "x*y - y^2"],
    "tolerance": 1e-12,
    "quantities": ["gradp:C,D", "divu:C"]})json");
  const fsq::Oracle oracle(scene);
  for (const auto& x : scene.points) {
    const auto r = oracle.evaluate(x);
    EXPECT_TRUE(r.converged);
    EXPECT_LE(r.worst_relative, 1e-12) << x[0] << ", " << x[1];
    ASSERT_EQ(r.gradp.size(), 2u);
    ASSERT_EQ(r.divu.size(), 1u);
  }
}

// discs smaller than the support (a drop the support holds whole at its centre, a cavity), and a
// polynomial kernel with a breakpoint (cubic spline: loci also at rho = h). No reference has C
// and D there: the truth is fsq's own estimate (converged, within the requested 1e-11), a
// consistency check; the band moments of such discs are held to an independent rule above.
TEST(DiscInverseGamma, OracleGivesCAndDOnDiscsSmallerThanTheSupportConsistency) {
  for (
      const char* surface_and_kernel :
      {R"("kernel": {"type": "gaussian", "h": 0.05, "b": 3}, "surface": {"type": "disc", "center": [0, 0], "radius": 0.1, "fluid": "inside"})",
       R"("kernel": {"type": "cubic_spline", "h": 0.05}, "surface": {"type": "disc", "center": [0, 0], "radius": 0.07, "fluid": "inside"})",
       R"("kernel": {"type": "gaussian", "h": 0.05, "b": 3}, "surface": {"type": "disc", "center": [0, 0], "radius": 0.04, "fluid": "outside"})"}) {
    std::string text = "{";
    text.append(surface_and_kernel);
    text.append(
        R"(, "points": [[0, 0.05], [0.03, -0.05], [0.06, 0.03]], "p": "1 + x + x*y", "u": ["x^2 + y", "x*y"],
      "tolerance": 1e-11, "quantities": ["gradp:C,D", "divu:C"]})");
    const fsq::Scene scene = fsq::parse_scene_text(text);
    const fsq::Oracle oracle(scene);
    for (const auto& x : scene.points) {
      const auto r = oracle.evaluate(x);
      EXPECT_TRUE(r.converged) << surface_and_kernel;
      EXPECT_LE(r.worst_relative, 1e-11) << surface_and_kernel << " at " << x[0] << ", " << x[1];
      ASSERT_EQ(r.gradp.size(), 2u) << surface_and_kernel;
      ASSERT_EQ(r.divu.size(), 1u) << surface_and_kernel;
    }
  }
}

}  // namespace
