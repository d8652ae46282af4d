// The discrete identities of the operator forms, to round-off (Colagrossi et al. 2009, Sec. IV
// and Table II, after discretisation): momentum conservation of the antisymmetric gradients
// (B, C, D), the adjoint (discrete PVW) pairs (B,B), (C,C), (D,D), and what is refused. These
// hold by construction of the pair coefficients (the tests named ...Identity); the controls
// (std, S and the non-adjoint pairs violate them by far) show that the checks can fail.
#include "fsq/sph/operators.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <limits>
#include <random>

#include "fsq/sph/formulation.hpp"
#include "fsq/sph/neighbours.hpp"

namespace fsq::sph {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

/// A jittered lattice in the unit disc (every particle near its free surface or inside), with
/// random volumes, pressures and velocities: nothing symmetric that could hide an error.
Cloud random_cloud(double dx, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.3 * dx, 0.3 * dx), unit(0.0, 1.0);
  Cloud c;
  std::vector<std::array<double, 2>> pts;
  const int n = static_cast<int>(1.0 / dx);
  for (int j = -n; j <= n; ++j)
    for (int i = -n; i <= n; ++i) {
      const double x = i * dx + jitter(rng), y = j * dx + jitter(rng);
      if (x * x + y * y < 1.0) pts.push_back({x, y});
    }
  c.n_fluid = static_cast<Eigen::Index>(pts.size());
  c.resize(c.n_fluid);
  for (Eigen::Index k = 0; k < c.n_fluid; ++k) {
    c.x[k] = pts[k][0];
    c.y[k] = pts[k][1];
    c.V[k] = dx * dx * (0.8 + 0.4 * unit(rng));
    c.m[k] = 1000 * c.V[k];
    c.rho[k] = 1000;
    c.p[k] = (1 - c.x[k] * c.x[k] - c.y[k] * c.y[k]) * (1 + 0.5 * c.x[k]) + 0.1 * unit(rng);
    c.u[k] = std::sin(3 * c.y[k]) + 0.1 * unit(rng);
    c.v[k] = c.x[k] * c.y[k] - 0.1 * unit(rng);
    c.parent[k] = static_cast<int>(k);
  }
  return c;
}

struct Fixture : ::testing::Test {
  Cloud cloud = random_cloud(0.05, 7);
  AnyKernel kernel = GaussianKernel(1.33 * 0.05, 3.0);
  PairList pairs;
  void SetUp() override {
    pairs = build_pairs(cloud, kernel);
    shepard_gamma(pairs, cloud);
  }
  /// Sum over all pairs of |c_ij F_ij V_i V_j r_ij|: the scale against which a cancellation of
  /// pair terms is measured.
  template <class G>
  double pair_scale(const G&) const {
    double s = 0;
    for (Eigen::Index i = 0; i < cloud.n_fluid; ++i)
      for (auto e = pairs.offset[i]; e < pairs.offset[i + 1]; ++e) {
        const int j = pairs.j[e];
        const PairScalars ps{cloud.p[i], cloud.p[j], cloud.gamma[i], cloud.gamma[j]};
        s += std::abs(G::coefficient(ps) * pairs.F[e]) * cloud.V[i] * cloud.V[j] *
             std::hypot(cloud.x[i] - cloud.x[j], cloud.y[i] - cloud.y[j]) *
             (1 + std::hypot(cloud.x[i], cloud.y[i]));
      }
    return s;
  }
  /// |sum_i V_i G_i| and |sum_i V_i x_i x G_i| relative to the pair scale.
  template <class G>
  std::array<double, 2> momentum_residual(const G& g) const {
    Array gx, gy;
    pressure_gradient(g, pairs, cloud, gx, gy);
    const double lin = std::hypot((cloud.V * gx).sum(), (cloud.V * gy).sum());
    const double ang = std::abs((cloud.V * (cloud.x * gy - cloud.y * gx)).sum());
    const double scale = pair_scale(g);
    return {lin / scale, ang / scale};
  }
  /// |sum V u.G(p) + sum V p D(u)| / (|sum V u.G(p)| + |sum V p D(u)|).
  double pvw_residual(const Formulation& f) const {
    Array gx, gy, div;
    pressure_gradient(f.grad, pairs, cloud, gx, gy);
    velocity_divergence(f.div, pairs, cloud, div);
    const double work_p = (cloud.V * (cloud.u * gx + cloud.v * gy)).sum();
    const double work_u = (cloud.V * cloud.p * div).sum();
    return std::abs(work_p + work_u) / (std::abs(work_p) + std::abs(work_u));
  }
};

TEST_F(Fixture, CloudIsNotTrivial) {
  EXPECT_GT(cloud.n_fluid, 1000);
  // Every row sees tens of neighbours (support 3 h = 4 dx: about 50 on a lattice).
  EXPECT_GT(double(pairs.pairs()) / double(cloud.n_fluid), 30.0);
  // Gamma (eq. 10) drops to about one half at the free surface and is near 1 inside.
  EXPECT_LT(cloud.gamma.minCoeff(), 0.7);
  EXPECT_GT(cloud.gamma.maxCoeff(), 0.9);
}

// Sum_i V_i G_i = 0 and sum_i V_i x_i x G_i = 0 for pair-symmetric coefficients c_ij = c_ji
// (grad W_ij = -grad W_ji). Tolerance: 100 eps relative to the sum of |pair terms| (each pair
// cancels exactly; only the summation order rounds).
TEST_F(Fixture, AntisymmetricGradientsConserveMomentaIdentity) {
  for (auto r :
       {momentum_residual(GradB{}), momentum_residual(GradC{}), momentum_residual(GradD{})}) {
    EXPECT_LT(r[0], 100 * kEps);
    EXPECT_LT(r[1], 100 * kEps);
  }
}

// The control: std and S have no pair symmetry; on this cloud their residual is 2e-4 to 6e-4
// of the pair scale (measured), twelve orders above round-off.
TEST_F(Fixture, StdAndShepardGradientsDoNotConserveMomentum) {
  EXPECT_GT(momentum_residual(GradStd{})[0], 1e-5);
  EXPECT_GT(momentum_residual(GradS{})[0], 1e-5);
}

// Discrete PVW (eq. 28 after discretisation): sum V u.G(p) = -sum V p D(u) for every p and u
// for the adjoint pairs (B,B), (C,C), (D,D). Tolerance 1000 eps relative to the two works (sums
// of ~10^5 terms of both signs). Table II: PVW satisfied for exactly these three.
TEST_F(Fixture, AdjointPairsSatisfyTheDiscretePVWIdentity) {
  for (const char* name : {"B,B", "C,C", "D,D"}) {
    const Formulation f = parse_formulation(name);
    EXPECT_TRUE(f.is_adjoint()) << name;
    EXPECT_LT(pvw_residual(f), 1000 * kEps) << name;
  }
}

TEST_F(Fixture, OtherTableIIPairsViolateTheDiscretePVW) {
  for (const char* name : {"B,std", "B,S", "B,D", "B,C"}) {
    const Formulation f = parse_formulation(name);
    EXPECT_FALSE(f.is_adjoint()) << name;
    EXPECT_GT(pvw_residual(f), 1e-4) << name;
  }
}

// Constant p = p0: G^std(p0) = p0 sum_j grad W_ij V_j, the discrete eq. (18), which does not
// vanish near the free surface; and G^B(p0) = 2 G^std(p0) exactly. Tolerance 10 eps of |G^std|.
TEST_F(Fixture, ConstantPressureGivesTheDiscreteEq18Identity) {
  cloud.p.setConstant(2.5);
  Array sx, sy, bx, by;
  pressure_gradient(GradStd{}, pairs, cloud, sx, sy);
  pressure_gradient(GradB{}, pairs, cloud, bx, by);
  Eigen::Index worst = 0;
  const double scale = (sx.abs() + sy.abs()).maxCoeff(&worst);
  EXPECT_GT(scale, 1.0);  // nonzero near the surface: the eq. (18) defect
  EXPECT_LT((bx - 2 * sx).abs().maxCoeff(), 10 * kEps * scale);
  EXPECT_LT((by - 2 * sy).abs().maxCoeff(), 10 * kEps * scale);
}

// Results must not depend on the thread count (gather, no atomics): bitwise equal.
TEST_F(Fixture, GradientThreadCountBitIdentity) {
  Array g1x, g1y, g2x, g2y;
  const int saved = omp_get_max_threads(), saved_min = parallel_min_rows;
  parallel_min_rows = 0;
  omp_set_num_threads(1);
  pressure_gradient(GradC{}, build_pairs(cloud, kernel), cloud, g1x, g1y);
  omp_set_num_threads(2);
  pressure_gradient(GradC{}, build_pairs(cloud, kernel), cloud, g2x, g2y);
  omp_set_num_threads(saved);
  parallel_min_rows = saved_min;
  EXPECT_TRUE((g1x == g2x).all() && (g1y == g2y).all());
}

// The identities hold for every kernel of the library (Wendland C2 and the cubic spline, support
// 2h, h = 1.33 dx): same tolerances as above.
TEST(OtherKernels, MomentumAndPVWIdentities) {
  for (AnyKernel k :
       {AnyKernel(WendlandC2Kernel(1.33 * 0.05)), AnyKernel(CubicSplineKernel(1.33 * 0.05))}) {
    Cloud c = random_cloud(0.05, 11);
    const PairList pl = build_pairs(c, k);
    shepard_gamma(pl, c);
    for (const char* name : {"B,B", "C,C", "D,D"}) {
      const Formulation f = parse_formulation(name);
      Array gx, gy, div;
      pressure_gradient(f.grad, pl, c, gx, gy);
      velocity_divergence(f.div, pl, c, div);
      const double wp = (c.V * (c.u * gx + c.v * gy)).sum(), wu = (c.V * c.p * div).sum();
      EXPECT_LT(std::abs(wp + wu) / (std::abs(wp) + std::abs(wu)), 1000 * kEps) << name;
      const double lin = std::hypot((c.V * gx).sum(), (c.V * gy).sum());
      const double scale = (c.V * (gx.abs() + gy.abs())).sum();
      EXPECT_LT(lin / scale, 1000 * kEps) << name;  // looser scale: sum of |V_i G_i|
    }
  }
}

// Table II: the seven pairs that need no surface terms run; the two that need them are refused.
TEST(Formulation, TableIIRows) {
  const char* rows[] = {"B,std", "B,S", "B,D", "C,C", "D,D", "B,B", "B,C"};
  for (int r = 0; r < 7; ++r) {
    const Formulation f = parse_formulation(rows[r]);
    EXPECT_EQ(f.name(), rows[r]);
    EXPECT_EQ(f.table_row(), r + 3);
  }
  EXPECT_TRUE(parse_formulation("B, C").conserves_momenta());
  EXPECT_FALSE(parse_formulation("B,S").conserves_momenta());
  EXPECT_EQ(parse_formulation("D,B").table_row(), 0);  // allowed, but not a Table II row
}

TEST(Formulation, SurfaceTermPairsAreRefused) {
  for (const char* bad : {"full,full", "S,S", "B,full", "raw,B"}) {
    try {
      (void)parse_formulation(bad);
      ADD_FAILURE() << bad << " was accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("free-surface integral"), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW((void)parse_formulation("B"), std::invalid_argument);
  EXPECT_THROW((void)parse_formulation("X,B"), std::invalid_argument);
}

}  // namespace
}  // namespace fsq::sph
