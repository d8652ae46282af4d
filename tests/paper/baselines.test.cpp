// The baselines' geometry and integrands (bench/baselines/problem.hpp), checked independently of
// any baseline: the polar sectors and the Cartesian strips of Omega* both have the area of the
// disc minus the cap above the surface (closed form), with and without the Gamma(x*) kink
// splits; the sectors map into Omega*; and two baselines agree with fsq's flat oracle (itself
// checked against the float128 reference) on Gamma and div u full; on the drop and the wave two
// baselines reproduce the float128 curved reference.
#include "baselines.hpp"

#include <gtest/gtest.h>

#include <boost/math/quadrature/gauss.hpp>
#include <cmath>
#include <memory>
#include <numbers>

#include "fsq/oracle/oracle.hpp"
#include "fsq/oracle/scene.hpp"
#include "reference.hpp"
#include "study.hpp"

namespace fsq::bench {
namespace {

constexpr double kDelta = 3.0;

/// |Omega*| = pi delta^2 - (delta^2 acos(d/delta) - d sqrt(delta^2 - d^2)) for 0 <= d < delta.
double area(double d) {
  if (d >= kDelta) return std::numbers::pi * kDelta * kDelta;
  return std::numbers::pi * kDelta * kDelta -
         (kDelta * kDelta * std::acos(d / kDelta) - d * std::sqrt(kDelta * kDelta - d * d));
}

using Gauss = boost::math::quadrature::gauss<double, 40>;

TEST(BaselineGeometry, PolarSectorsTileOmegaStar) {
  // the sector integrands are smooth (polynomial in r times 1/sin): 40-point Gauss in each
  // direction is exact to round-off; 1e-12 relative leaves room for it
  for (double d : {0.0, 0.5, 1.0, 2.0, 2.99, 3.5}) {
    const FlatGeometry g({0.3, -d}, kDelta);
    for (const auto& kinks : {std::vector<double>{}, g.gamma_star_kinks()}) {
      double sum = 0.0;
      for (const Patch& p : g.patches(kinks)) {
        sum += Gauss::integrate(
            [&](double u) {
              return Gauss::integrate(
                  [&](double v) {
                    double xs[2], jac;
                    p.map(0.5 * (u + 1), 0.5 * (v + 1), xs, &jac);
                    EXPECT_TRUE(g.inside(xs[0], xs[1]) || jac == 0.0)
                        << d << " " << xs[0] << " " << xs[1];
                    return jac / 4;
                  },
                  -1.0, 1.0);
            },
            -1.0, 1.0);
      }
      EXPECT_NEAR(sum, area(d), 1e-12 * area(d)) << "d = " << d << ", kinks " << kinks.size();
    }
  }
}

TEST(BaselineGeometry, StripsTileOmegaStar) {
  // the chord length has sqrt endpoint behaviour: integrate in the angle y - y0 = delta sin(phi)
  for (double d : {0.0, 1.0, 2.99}) {
    const FlatGeometry g({0.3, -d}, kDelta);
    const auto ys = g.strip_breaks(g.gamma_star_kinks());
    EXPECT_EQ(ys.front(), -d - kDelta);
    double sum = 0.0;
    for (std::size_t k = 0; k + 1 < ys.size(); ++k) {
      const double p0 = std::asin((ys[k] + d) / kDelta), p1 = std::asin((ys[k + 1] + d) / kDelta);
      sum += Gauss::integrate(
          [&](double phi) {
            const double y = -d + kDelta * std::sin(phi);
            const auto x = g.strip(y);
            return (x[1] - x[0]) * kDelta * std::cos(phi);
          },
          p0, p1);
    }
    EXPECT_NEAR(sum, area(d), 1e-12 * area(d)) << "d = " << d;
  }
}

/// fsq's value of one quantity at the study's point (fsq is checked against float128 elsewhere).
double fsq_value(Quantity q, double d_over_h) {
  const auto x = study::point(d_over_h);
  const Scene s = parse_scene(study::scene_json({x}, {study::scene_quantity(q)}, 1e-13));
  double estimate = 0;
  return study::fsq_value(Oracle(s).evaluate(x), q, &estimate)[0];
}

TEST(Baselines, AgreeWithFsqOnGammaAndDivuFull) {
  const FlatGammaTable table(study::kernel());
  for (double d : {0.0, 1.0, 2.5}) {
    const Problem gamma = study::problem(Quantity::Gamma, d, table);
    const Problem divu = study::problem(Quantity::divu_full, d, table);
    // tolerance 1e-10 asked, 1e-8 checked: each adaptive code's estimate is honest to ~10x here
    EXPECT_NEAR(hcubature_split_method().run(gamma, 1e-10).value[0], fsq_value(Quantity::Gamma, d),
                1e-8)
        << d;
    EXPECT_NEAR(gsl_cquad_method().run(divu, 1e-10).value[0], fsq_value(Quantity::divu_full, d),
                1e-8 * divu.scale())
        << d;
    // the lattice converges to the same integral: at h/dx = 16, within 1e-3 of the scale
    EXPECT_NEAR(particle_lattice_method().run(gamma, 16).value[0], fsq_value(Quantity::Gamma, d),
                1e-3)
        << d;
  }
}

TEST(BaselineGeometry, DropAndWaveStripsAndPiecesGiveTheCurvedReference) {
  // The curved geometries (strip breaks, strip ends, the surface piece, the default strip
  // patches) checked through two baselines against the float128 curved reference (group "bench"
  // of tools/reference/fsq_curved_reference: vertical strips with its own exact intervals). Asked
  // 1e-10, checked 1e-8 of the natural scale: tanh-sinh and hcubature meet their targets to ~10x.
  const Reference ref(std::string(FSQ_SOURCE_DIR) +
                      "/reference_data/bench_curved_gaussian_h0.1_b3.csv");
  for (const std::string g : {"drop", "wave"})
    for (double d : {0.0, 1.0})
      for (Quantity q :
           {Quantity::Gamma, Quantity::gradGamma, Quantity::gradp_B, Quantity::divu_full}) {
        const Problem p = study::curved_problem(q, g, d);
        const auto r = ref.at(study::point(g, d), q);
        const auto ts = boost_tanh_sinh_method().run(p, 1e-10);
        EXPECT_LE(true_error(ts.value, r, p.components(), p.scale()), 1e-8)
            << g << " d/h " << d << " " << quantity_name(q);
        const auto hc = hcubature_split_method().run(p, 1e-10);
        EXPECT_LE(true_error(hc.value, r, p.components(), p.scale()), 1e-8)
            << g << " d/h " << d << " " << quantity_name(q);
      }
}

TEST(BaselineGeometry, DropCFormsWithTheDiscTableGiveTheCurvedReference) {
  // The drop's C forms (the study's Gamma(x*) provider drop_gamma_star: fsq's disc table at depth
  // R - |x* - c|) through Gauss-Kronrod on strips against the float128 reference's own Gamma(x*)
  // (a Chebyshev table of the radial integral, CURVED_SPEC.md). The strips are not split at the
  // kink circle |x* - c| = R - delta (Gamma(x*) ~ (delta - depth)^2.5 there): asked 1e-8, they
  // reach ~1e-11; checked 1e-9 of the natural scale. A wrong provider is off by 1e-3 or more.
  const Reference ref(std::string(FSQ_SOURCE_DIR) +
                      "/reference_data/bench_curved_gaussian_h0.1_b3.csv");
  const auto table = study::drop_gamma_table();
  for (double d : {0.0, 1.0, 2.99})
    for (Quantity q : {Quantity::gradp_C, Quantity::divu_C}) {
      const Problem p = study::curved_problem(q, "drop", d, table.get());
      const auto gk = boost_gauss_kronrod_method().run(p, 1e-8);
      EXPECT_LE(true_error(gk.value, ref.at(study::point("drop", d), q), p.components(), p.scale()),
                1e-9)
          << "d/h " << d << " " << quantity_name(q);
    }
}

}  // namespace
}  // namespace fsq::bench
