// The references of the flow validations, checked against limits and independent computations:
// linear sloshing of a swaying tank (linear_sloshing.hpp) and the elliptical-drop ODE
// (elliptical_drop.hpp).
#include "fsq/sph/linear_sloshing.hpp"

#include <gtest/gtest.h>

#include <array>
#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <numbers>

#include "fsq/sph/elliptical_drop.hpp"

namespace fsq::sph {
namespace {

const RectangularTank tank{1.0, 0.5, 9.81};  // the tank of scenes/sph/sloshing.json
const double w1 = tank.omega(1);

double gk(const auto& f, double a, double b) {
  return boost::math::quadrature::gauss_kronrod<double, 61>::integrate(f, a, b, 15, 1e-12);
}

// omega_1 of the 1 x 0.5 m tank (the value the sloshing scenes quote, T_1 = 1.18182 s) and the
// limits of eq. 1: deep water omega^2 -> g k, shallow water omega -> k sqrt(g H).
TEST(LinearSloshing, NaturalFrequencies) {
  EXPECT_NEAR(w1, 5.31655337, 1e-8);
  const RectangularTank deep{1.0, 50.0, 9.81}, shallow{1.0, 1e-4, 9.81};
  EXPECT_NEAR(deep.omega(3), std::sqrt(9.81 * 3 * std::numbers::pi), 1e-12);
  EXPECT_NEAR(shallow.omega(1) / (std::numbers::pi * std::sqrt(9.81e-4)), 1.0, 1e-7);
}

// Eq. 2, the expansion of the tilt x - L/2 over the odd cosines, by its partial sums (10^6 odd
// modes: the tail is below 2 L / (pi^2 N) = 2e-7).
TEST(LinearSloshing, TiltExpansion) {
  for (double x : {0.0, 0.1, 0.37, 1.0}) {
    double sum = 0;
    for (int n = 2 * 1000000 - 1; n >= 1; n -= 2) {
      const double k = tank.wavenumber(n);
      sum += -4 / (tank.L * k * k) * std::cos(k * x);
    }
    EXPECT_NEAR(sum, x - tank.L / 2, 3e-7) << x;
  }
}

/// The raw modal sum sum_n Ahat_n cos(k_n x) of eq. 4 (no closed-form split).
double raw_eta_amplitude(const LinearSway& s, int modes, double x) {
  double sum = 0;
  for (int i = modes - 1; i >= 0; --i) {
    const int n = 2 * i + 1;
    sum += s.modal_amplitude(n) * std::cos(s.tank().wavenumber(n) * x);
  }
  return sum;
}

// The limit omega -> 0 of the raw modal sum (which carries the kappa_n of eq. 3): the surface
// tilts quasi-statically, eta = -(a_T / g)(x - L/2) with a_T = -X omega^2 sin(omega t).
// 10^5 odd modes: tail ~ 2e-6 of L/(2g). At omega = 1e-4 omega_1 the dynamic correction is
// (omega / omega_1)^2 = 1e-8 relative: the split sum must show the tilt to that (3e-8).
TEST(LinearSloshing, QuasiStaticTilt) {
  const double X = 0.01, w = 1e-4 * w1;
  const int modes = 100000;
  const LinearSway s(tank, X, w, modes);
  for (double x : {0.0, 0.25, 0.8}) {
    const double tilt = X * w * w * (x - tank.L / 2) / tank.g;
    EXPECT_NEAR(raw_eta_amplitude(s, modes, x) / (X * w * w), tilt / (X * w * w), 1e-5) << x;
    EXPECT_NEAR(s.eta_amplitude(x) / tilt, 1.0, 3e-8) << x;
  }
}

// eta_amplitude sums the quasi-static part in closed form and 2000 modes of the remainder; the
// raw sum with 10^5 modes agrees (tail ~ 1e-5 relative), at the forcing frequencies of the SPH
// test and at the wall, where the raw sum converges slowest.
TEST(LinearSloshing, SplitSumAgreesWithRawSum) {
  for (double ratio : {0.7, 1.3, 2.5}) {
    const LinearSway fast(tank, 0.005, ratio * w1), raw(tank, 0.005, ratio * w1, 100000);
    for (double x : {0.0, 0.2, 0.5, 0.9}) {
      const double ref = raw_eta_amplitude(raw, 100000, x);
      EXPECT_NEAR(fast.eta_amplitude(x), ref, 2e-5 * std::abs(fast.eta_amplitude(0)))
          << ratio << ' ' << x;
    }
    std::printf(
        "linear sway omega = %.1f omega_1, X = 5 mm: eta(0) = %.6e sin(wt) m, wall force "
        "%.6e sin(wt) N/m\n",
        ratio, fast.eta_amplitude(0), fast.force_amplitude(1000));
  }
}

// Eq. 5 against a numerical integration of the modal oscillators of eq. 3 from rest (Boost
// odeint, Dormand-Prince, tolerances 1e-13; its global error over up to 8 periods is below 1e-8
// of Ahat_n), with kappa_n = -omega_n^2 c_n / g and c_n of eq. 2 computed by quadrature, not
// from the closed form. The summed surface starts flat and at rest: eta_from_rest(0) = 0, and
// its slope to the truncation of the free sum (2000 modes, tail ~ 1e-4 of omega eta(0)).
TEST(LinearSloshing, FromRestAgainstModalOdeIntegration) {
  const double X = 0.005, w = 0.7 * w1;
  const LinearSway s(tank, X, w);
  for (int n : {1, 3, 5}) {
    const double k = tank.wavenumber(n), wn = tank.omega(n);
    const double cn =
        2 / tank.L * gk([&](double x) { return (x - tank.L / 2) * std::cos(k * x); }, 0.0, tank.L);
    const double kappa = -wn * wn * cn / tank.g;
    using S = std::array<double, 2>;
    S y{0, 0};
    auto rhs = [&](const S& q, S& dq, double t) {
      dq[0] = q[1];
      dq[1] = -wn * wn * q[0] + kappa * (-X * w * w * std::sin(w * t));
    };
    namespace odeint = boost::numeric::odeint;
    auto stepper = odeint::make_controlled(1e-13, 1e-13, odeint::runge_kutta_dopri5<S>());
    double t = 0;
    for (double t_next : {0.3, 1.1, 2.9, 5.0}) {
      odeint::integrate_adaptive(stepper, rhs, y, t, t_next, 1e-3);
      t = t_next;
      EXPECT_NEAR(y[0], s.modal_from_rest(n, t), 1e-8 * std::abs(s.modal_amplitude(n)))
          << "n = " << n << ", t = " << t;
    }
  }
  EXPECT_NEAR(s.eta_from_rest(0.0, 0.0), 0.0, 1e-15);
  const double e = 1e-5;
  EXPECT_NEAR((s.eta_from_rest(0.0, e) - s.eta_from_rest(0.0, -e)) / (2 * e), 0.0,
              1e-4 * w * std::abs(s.eta_amplitude(0)));
}

// Eq. 6 against the momentum of the steady velocity field: P(t) = rho int u dA (2-D adaptive
// Gauss-Kronrod of velocity()) must be the P with dP/dt = -F - M a_T, i.e.
// P(0) = (F_hat - rho L H X omega^2) / omega. The identity holds mode by mode, so 40 modes
// (a smooth integrand) test it as well as 2000 (tolerance: the quadrature's, 1e-9). And the
// velocity is that of the particles: v(x, y, 0) = d zeta / dt = omega zeta_amplitude(x, y).
TEST(LinearSloshing, WallForceAgainstMomentumOfTheFlow) {
  for (double ratio : {0.7, 1.3}) {
    const double X = 0.005, w = ratio * w1, rho = 1000;
    const LinearSway s(tank, X, w, 40);
    const double P =
        rho * gk(
                  [&](double y) {
                    return gk([&](double x) { return s.velocity(x, y, 0)[0]; }, 0.0, tank.L);
                  },
                  0.0, tank.H);
    const double expected = (s.force_amplitude(rho) - rho * tank.L * tank.H * X * w * w) / w;
    EXPECT_NEAR(P / expected, 1.0, 1e-9) << ratio;
    for (auto [x, y] : {std::array<double, 2>{0.1, 0.45}, {0.8, 0.2}})
      EXPECT_NEAR(s.velocity(x, y, 0)[1], w * s.zeta_amplitude(x, y), 1e-12) << x << ' ' << y;
  }
}

// Monaghan's drop ODE: its kinetic-energy invariant A^2 (a^2 + 1/a^2) = 2 A0^2 to 1e-12, and the
// value at t = 0.0076 s that the SPH tests compare with (a classical RK4 with 20000 steps gives
// 0.514266).
TEST(EllipticalDropOde, InvariantAndValue) {
  for (double t : {0.002, 0.0076, 0.02}) {
    const DropEllipse e = elliptical_drop(100, t);
    EXPECT_NEAR(e.A * e.A * (e.a * e.a + 1 / (e.a * e.a)) / (2 * 100 * 100), 1.0, 1e-12) << t;
  }
  EXPECT_NEAR(elliptical_drop(100, 0.0076).a, 0.514266, 1e-6);
}

}  // namespace
}  // namespace fsq::sph
