// The C and D forms under a wave (wave_inverse_gamma_moments.hpp) against independent results:
//  - lipschitz_roots against functions with known, close and touching roots;
//  - A = 0 (a flat surface given as a wave): the band moments J_ij against the flat path
//    (inverse_gamma_moments: the chord moments and the Gamma(depth) table, another algorithm);
//  - A k = 0.1 (k = 10) and A k = 0.4 (k = 5): delta A k^2 = 0.3 and 0.6, no swallowtails; and
//    A k = 0.4 (k = 10, wave.json's and wave_cd.json's wave): delta A k^2 = 1.2, a point whose
//    support holds the swallowtail below a crest. J_ij against Cartesian coordinates, vertical
//    lines X = x0 + xi (the surface meets each once, at the graph, the offsets where c_x = X),
//    split exactly in eta at those crossings and in xi at the cusps, the crests' verticals (the
//    swallowtails' crossings), the intersections with the circle r = delta and xi = +-delta;
//    Boost's adaptive Gauss-Kronrod in xi, a 30-point Gauss rule in eta, both after the cosine map,
//    and Gamma(x*) from support_moments;
//  - the Oracle's C and D forms under the sharp-crested wave against the float128 reference of
//    group bench (reference_compare.hpp), and at two more points (a steep wave, the sharp one)
//    the requested accuracy reached by fsq's own estimate (a consistency check).
#include <gtest/gtest.h>

#include <boost/math/quadrature/gauss.hpp>
#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "fsq/moments/flat_inverse_gamma_moments.hpp"
#include "fsq/moments/flat_moments.hpp"
#include "fsq/moments/gamma_table.hpp"
#include "fsq/moments/support_moments.hpp"
#include "fsq/moments/wave_inverse_gamma_moments.hpp"
#include "fsq/numerics/lipschitz_roots.hpp"
#include "fsq/oracle/oracle.hpp"
#include "fsq/oracle/scene.hpp"
#include "support/reference_compare.hpp"

namespace {

constexpr double kPi = std::numbers::pi;

TEST(LipschitzRoots, FindsCloseAndTouchingRoots) {
  // (X - 0.3)(X - 0.3 - 1e-9) sin(20 X) on [0, 1]: the close pair and the sine's roots j pi / 20
  auto F = [](double X) { return (X - 0.3) * (X - 0.3 - 1e-9) * std::sin(20 * X); };
  auto dF = [](double X) {
    return (2 * X - 0.6 - 1e-9) * std::sin(20 * X) +
           20 * (X - 0.3) * (X - 0.3 - 1e-9) * std::cos(20 * X);
  };
  // |F''| <= 2 + 2 * 20 * 2 * 1 + 400 * 1 (|X - 0.3| <= 1)
  const auto roots = fsq::lipschitz_roots(F, dF, 2 + 80 + 400, 0.0, 1.0);
  std::vector<double> expected{0.0};
  for (int j = 1; j * kPi / 20 < 1; ++j) expected.push_back(j * kPi / 20);
  expected.push_back(0.3);
  expected.push_back(0.3 + 1e-9);
  std::sort(expected.begin(), expected.end());
  ASSERT_EQ(roots.size(), expected.size());
  for (std::size_t i = 0; i < roots.size(); ++i) EXPECT_NEAR(roots[i], expected[i], 1e-12) << i;
  // a touching root: (X - 0.5)^2 (listed, within the floor's width 1e-13)
  const auto touch = fsq::lipschitz_roots([](double X) { return (X - 0.5) * (X - 0.5); },
                                          [](double X) { return 2 * (X - 0.5); }, 2.0, 0.0, 1.0);
  ASSERT_EQ(touch.size(), 1u);
  EXPECT_NEAR(touch[0], 0.5, 1e-12);
}

const fsq::AnyKernel kKernel = fsq::make_kernel("gaussian", 0.1, 3.0);
constexpr double kDelta = 0.3;

TEST(WaveInverseGamma, FlatWaveAgreesWithTheFlatPath) {
  const fsq::WaveSurface flat_wave{0.0, 10.0, 0.3};
  const fsq::GammaTable table(kKernel);
  for (double depth : {0.0, 0.05, 0.17}) {
    const fsq::Vec2 x{0.2, -depth};
    // J to the accuracy nu = mu + J needs (rel_tol |mu_00|): the moments mu^dW at x are needed
    const auto mu = fsq::support_moments(kKernel, flat_wave, x, {0, 3, -1}, 1e-14);
    const auto t0 = std::chrono::steady_clock::now();
    const auto wave = fsq::wave_inverse_gamma_moments(kKernel, flat_wave, x, mu.dW, 3, 1e-13);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const auto flat_mu = fsq::flat_moments(kKernel, depth, {0, 3, -1}, 1e-14);
    const auto flat = fsq::inverse_gamma_moments(kKernel, table, depth, flat_mu.dW, 3, 1e-14);
    std::printf("depth %g: nu_00 wave %.16g +- %.2g, flat %.16g +- %.2g (%.2f s, %d evaluations)\n",
                depth, wave.nu.value(0, 0), wave.nu.error(0, 0), flat.nu.value(0, 0),
                flat.nu.error(0, 0), seconds, wave.evaluations);
    EXPECT_TRUE(wave.converged);
    for (int i = 0; i <= 3; ++i)
      for (int j = 0; i + j <= 3; ++j) {
        // nu (the moments mu^dW from two algorithms too: the cone decomposition and closed forms)
        const double diff = std::abs(wave.nu.value(i, j) - flat.nu.value(i, j));
        // the estimates cover the difference, and it is at most 1e-12 of delta^{i+j} |nu_00|
        EXPECT_LE(diff, wave.nu.error(i, j) + flat.nu.error(i, j))
            << "depth " << depth << " nu_" << i << j;
        EXPECT_LE(diff, 1e-12 * std::pow(kDelta, i + j) * std::abs(flat.nu.value(0, 0)))
            << "nu_" << i << j;
      }
  }
}

// J_ij by vertical lines (see the top). Returns the estimate of Boost's outer rule in *error.
double cartesian_J(const fsq::WaveSurface& s, fsq::Vec2 x, int i, int j, double* error) {
  using boost::math::quadrature::gauss;
  using boost::math::quadrature::gauss_kronrod;
  const double A = s.amplitude, k = s.wavenumber, ph = s.phase, p = std::abs(A) * k;
  const auto& kernel = std::get<fsq::GaussianKernel>(kKernel);
  auto Y = [&](double X) { return A * std::sin(k * X + ph); };
  auto Y1 = [&](double X) { return A * k * std::cos(k * X + ph); };
  auto offset = [&](double X) {  // the lower offset at rho = delta
    const double w = std::hypot(1.0, Y1(X));
    return fsq::Vec2{X + kDelta * Y1(X) / w, Y(X) - kDelta / w};
  };
  // the offsets' X' over a window, sampled finely with every sign change of c_x - X bisected:
  // c_x' = q, whose zeros (the cusps) are found the same way (q has few zeros, 1e-4 sampling)
  const double lo = x[0] - 2 * kDelta, hi = x[0] + 2 * kDelta;
  auto roots = [&](auto f) {
    std::vector<double> out;
    const int n = 20000;
    double a = lo, fa = f(a);
    for (int m = 1; m <= n; ++m) {
      const double b = lo + (hi - lo) * m / n, fb = f(b);
      if ((fa < 0) != (fb < 0)) {
        double l = a, r = b, fl = fa;
        for (int it = 0; it < 100; ++it) {
          const double c = 0.5 * (l + r), fc = f(c);
          if ((fc < 0) == (fl < 0))
            l = c, fl = fc;
          else
            r = c;
        }
        out.push_back(0.5 * (l + r));
      }
      a = b, fa = fb;
    }
    return out;
  };
  auto q = [&](double X) {
    const double w = std::hypot(1.0, Y1(X));
    return 1 - kDelta * A * k * k * std::sin(k * X + ph) / (w * w * w);
  };
  std::vector<double> xi_cuts{-kDelta, kDelta};
  auto add_xi = [&](double xi) {
    if (xi > -kDelta && xi < kDelta) xi_cuts.push_back(xi);
  };
  if (kDelta * p * k > 1)
    for (double X : roots(q)) add_xi(offset(X)[0] - x[0]);  // cusps
  for (int m = -20; m <= 20; ++m)
    add_xi((2 * kPi * m + (A > 0 ? kPi / 2 : -kPi / 2) - ph) / k - x[0]);  // crests
  for (double X : roots([&](double X) { return std::hypot(X - x[0], Y(X) - x[1]) - kDelta; }))
    add_xi(X - x[0]);
  for (double X : roots(
           [&](double X) { return std::hypot(offset(X)[0] - x[0], offset(X)[1] - x[1]) - kDelta; }))
    add_xi(offset(X)[0] - x[0]);
  std::sort(xi_cuts.begin(), xi_cuts.end());
  auto column = [&](double xi) {
    const double half = std::sqrt(std::max((kDelta - xi) * (kDelta + xi), 0.0));
    const double top = std::min(half, Y(x[0] + xi) - x[1]);
    if (!(top > -half)) return 0.0;
    std::vector<double> cuts{-half, top};
    for (double X : roots([&](double X) { return offset(X)[0] - (x[0] + xi); })) {
      const double eta = offset(X)[1] - x[1];
      if (eta > -half && eta < top) cuts.push_back(eta);
    }
    std::sort(cuts.begin(), cuts.end());
    double sum = 0.0;
    for (std::size_t c = 0; c + 1 < cuts.size(); ++c) {
      const double a = cuts[c], b = cuts[c + 1];
      auto f = [&](double u) {
        const double eta = a + (b - a) * 0.5 * (1 - std::cos(u));
        const fsq::Vec2 P{x[0] + xi, x[1] + eta};
        const auto g = fsq::support_moments(kKernel, s, P, {0, -1, -1}, 1e-14);
        const double gamma = g.W.value(0, 0);
        if (!(gamma < 1)) return 0.0;
        const double r = std::hypot(xi, eta);
        return 0.5 * (b - a) * std::sin(u) * std::pow(xi, i) * std::pow(eta, j) *
               kernel.dW_over_r(r) * (1 / gamma - 1);
      };
      sum += gauss<double, 30>::integrate(f, 0.0, kPi);
    }
    return sum;
  };
  double total = 0.0;
  *error = 0.0;
  for (std::size_t c = 0; c + 1 < xi_cuts.size(); ++c) {
    const double a = xi_cuts[c], b = xi_cuts[c + 1];
    if (!(b > a)) continue;
    auto mapped = [&](double u) {
      return 0.5 * (b - a) * std::sin(u) * column(a + (b - a) * 0.5 * (1 - std::cos(u)));
    };
    double e = 0.0;
    total += gauss_kronrod<double, 31>::integrate(mapped, 0.0, kPi, 5, 1e-12, &e);
    *error += e;
  }
  return total;
}

TEST(WaveInverseGamma, BandMomentsAgreeWithVerticalLines) {
  double worst = 0.0;
  const fsq::WaveSurface gentle{0.01, 10.0, 0.3}, steep{0.08, 5.0, 0.3}, sharp{0.04, 10.0, 0.3};
  // sharp: the crest at X = (pi/2 - 0.3)/10 = 0.127, its swallowtail about y = A - delta = -0.26
  const std::pair<fsq::WaveSurface, fsq::Vec2> cases[] = {{gentle, {0.2, -0.06}},
                                                          {gentle, {0.05, -0.2}},
                                                          {steep, {0.2, -0.06}},
                                                          {steep, {0.05, -0.2}},
                                                          {sharp, {0.13, -0.1}}};
  for (const auto& [s, x] : cases) {
    const auto mu = fsq::support_moments(kKernel, s, x, {0, 2, -1}, 1e-14);
    const auto t0 = std::chrono::steady_clock::now();
    const auto fast = fsq::wave_inverse_gamma_moments(kKernel, s, x, mu.dW, 2, 1e-13);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_TRUE(fast.converged);
    const double scale = std::abs(fast.nu.value(0, 0));  // |nu_00|: J's accuracy is relative to it
    std::printf("A k = %g, delta A k^2 = %g, x = (%g, %g): %.2f s, %d evaluations\n",
                s.amplitude * s.wavenumber, kDelta * s.amplitude * s.wavenumber * s.wavenumber,
                x[0], x[1], seconds, fast.evaluations);
    for (auto [i, j] : {std::pair{0, 0}, std::pair{1, 0}, std::pair{0, 1}, std::pair{1, 1}}) {
      double ref_error = 0.0;
      const double ref = cartesian_J(s, x, i, j, &ref_error);
      const double J = fast.nu.value(i, j) - mu.dW.value(i, j);
      const double diff = std::abs(J - ref);
      std::printf("  J_%d%d: fsq %.16g +- %.2g, reference %.16g +- %.2g\n", i, j, J,
                  fast.nu.error(i, j), ref, ref_error);
      std::fflush(stdout);
      EXPECT_GE(fast.nu.error(i, j) + ref_error, diff) << "J_" << i << j;
      // 1e-11 of the moment's size (delta^{i+j} |nu_00|): the requested 1e-13 and the reference's
      // rules
      EXPECT_LE(diff, 1e-11 * scale * std::pow(kDelta, i + j)) << "J_" << i << j;
      worst = std::max(worst, diff / (scale * std::pow(kDelta, i + j)));
    }
  }
  std::printf("wave band moments vs vertical lines: worst |diff| / (delta^(i+j) |nu_00|) = %.2g\n",
              worst);
}

// The Oracle's C and D forms under the sharp-crested wave (delta A k^2 = 1.2, wave.json's)
// against the float128 reference (reference_data/bench_curved_gaussian_h0.1_b3.csv, case
// bench_wave: tools/reference/fsq_curved_reference, group bench; nested tanh-sinh split on the
// offset curve, Gamma(x*) by erf vertical lines at every node, no lib/ code): grad p C and D,
// div u C and D, linear and quadratic fields, d/h in {0, 0.5, 1, 2, 2.99} (ten slow Oracle
// points). Tolerance and promise of reference_compare.hpp: |fsq - ref| <= 1e-13 |ref| + 1e-14
// scale, and every estimate at least the true error.
TEST(WaveInverseGamma, OracleCAndDUnderASharpWaveMatchTheFloat128Reference) {
  const auto rows = fsq::reference::bench_curved_rows("bench_wave", [](const std::string& q) {
    return fsq::reference::nested_form(q) || q == "divu_D";
  });
  ASSERT_EQ(rows.size(), 2u * 5u * (2 + 2 + 1 + 1)) << "two field sets, five depths, 6 components";
  fsq::reference::expect_rows_match(rows, "bench_wave C and D", [](const fsq::reference::Row& r) {
    return fsq::reference::scene_json(r, fsq::reference::bench_curved_surface(r.case_name),
                                      {"gradp:C,D", "divu:C,D"});
  });
}

// A steep wave (A k = 0.4, k = 5) at tolerance 1e-10 and the sharp one at the default 1e-13, at
// points of no reference: the Oracle converges and its estimate is within the tolerance. A
// consistency check (the truth is fsq's own estimate); the test above holds such estimates to
// the reference.
TEST(WaveInverseGamma, OracleGivesCAndDUnderAWaveToTheRequestedToleranceConsistency) {
  const fsq::Scene scene = fsq::parse_scene_text(R"json({
    "kernel": {"type": "gaussian", "h": 0.1, "b": 3},
    "surface": {"type": "wave", "amplitude": 0.08, "wavenumber": 5, "phase": 0.3},
    "points": [[0.2, -0.1]], "p": "1 - y + x*y", "u": ["x + y^2", "x*y"],
    "tolerance": 1e-10, "quantities": ["gradp:C,D", "divu:C"]})json");
  const fsq::Oracle oracle(scene);
  const auto r = oracle.evaluate(scene.points[0]);
  EXPECT_TRUE(r.converged);
  EXPECT_LE(r.worst_relative, 1e-10);
  ASSERT_EQ(r.gradp.size(), 2u);
  ASSERT_EQ(r.divu.size(), 1u);
  // wave.json's wave: delta A k^2 = 1.2, swallowtails below the crests, at the default tolerance
  // 1e-13 (the hard case: a support that barely reaches a crest, whose Gamma must be integrated
  // to the moment's accuracy, not its own)
  const fsq::Scene sharp = fsq::parse_scene_text(R"json({
    "kernel": {"type": "gaussian", "h": 0.1, "b": 3},
    "surface": {"type": "wave", "amplitude": 0.04, "wavenumber": 10, "phase": 0.3},
    "points": [[0.2, -0.1]], "p": "1 - y + x*y", "u": ["x + y^2", "x*y"],
    "quantities": ["gradp:C,D", "divu:C"]})json");
  const auto rs = fsq::Oracle(sharp).evaluate(sharp.points[0]);
  EXPECT_TRUE(rs.converged);
  EXPECT_LE(rs.worst_relative, 1e-13);
  ASSERT_EQ(rs.gradp.size(), 2u);
  ASSERT_EQ(rs.divu.size(), 1u);
}

}  // namespace
