// Validation flows at CI size (each a few seconds on 2 cores); bigger runs are documented in
// lib/sph/README.md. Every test states its reference and its tolerance, and prints the measured
// numbers (they are quoted in the README).
#include "fsq/sph/solver.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <omp.h>
#include <random>
#include <sstream>

namespace fsq::sph {
namespace {

using json = nlohmann::json;

/// A scene of scenes/sph/ with fields replaced (JSON merge patch).
Scene scene(const std::string& file, const json& patch) {
  std::ifstream in(std::string(FSQ_SOURCE_DIR) + "/scenes/sph/" + file);
  json j = json::parse(in, nullptr, true, true);
  j.merge_patch(patch);
  return parse_scene(j);
}

/// Steps to t_end exactly; calls probe(solver) after every step; fails the test on blow-up.
template <class Probe>
void run(Solver& s, double t_end, Probe&& probe) {  // probe(Solver&)
  while (s.time() < t_end * (1 - 1e-12)) {
    s.step(t_end - s.time());
    probe(s);
    const auto why = s.failure();
    ASSERT_FALSE(why) << *why;
  }
}
void run(Solver& s, double t_end) { run(s, t_end, [](Solver&) {}); }

// ---- elliptical drop (Monaghan 1994) ---------------------------------------------------------

/// The incompressible reference: dA/dt = A^2 (a^4 - 1)/(a^4 + 1), da/dt = -a A, A(0) = A0,
/// a(0) = 1, by RK4 with 20000 steps (step error ~1e-16 at these rates). Returns a(t).
double drop_semi_axis(double A0, double t) {
  auto f = [](double A, double a) {
    const double a4 = a * a * a * a;
    return std::array<double, 2>{A * A * (a4 - 1) / (a4 + 1), -a * A};
  };
  double A = A0, a = 1;
  const int n = 20000;
  const double h = t / n;
  for (int k = 0; k < n; ++k) {
    const auto k1 = f(A, a);
    const auto k2 = f(A + h / 2 * k1[0], a + h / 2 * k1[1]);
    const auto k3 = f(A + h / 2 * k2[0], a + h / 2 * k2[1]);
    const auto k4 = f(A + h * k3[0], a + h * k3[1]);
    A += h / 6 * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0]);
    a += h / 6 * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1]);
  }
  return a;
}

/// Semi-axes of the SPH drop as the least-squares linear map x -> alpha x0, y -> beta y0 of
/// the particles (the exact flow is linear, so every material point obeys it).
std::array<double, 2> fitted_semi_axes(const State& s0, const State& s) {
  return {(s.x * s0.x).sum() / s0.x.square().sum(), (s.y * s0.y).sum() / s0.y.square().sum()};
}

double drop_error(const std::string& formulation, double dx, double h_over_dx) {
  const Scene sc = scene("elliptical_drop.json", {{"dx", dx},
                                                  {"formulation", formulation},
                                                  {"kernel", {{"h_over_dx", h_over_dx}}}});
  Solver s(sc);
  const State s0 = s.state();
  run(s, 0.0076);
  const double a = drop_semi_axis(100, 0.0076);
  const auto ab = fitted_semi_axes(s0, s.state());
  const double err = std::max(std::abs(ab[0] - a) / a, std::abs(ab[1] - 1 / a) * a);
  std::printf("elliptical drop %s dx = %g h/dx = %g: a = %.6f (ODE %.6f), b = %.6f (ODE %.6f), error %.3e\n",
              formulation.c_str(), dx, h_over_dx, ab[0], a, ab[1], 1 / a, err);
  return err;
}

// The reference ODE is resolved: 20000 and 40000 RK4 steps agree to 1e-12 (its value at
// t = 0.0076 s is a = 0.514266, b = 1/a = 1.94452).
TEST(EllipticalDrop, ReferenceOdeIsResolved) {
  EXPECT_NEAR(drop_semi_axis(100, 0.0076), 0.514266, 1e-6);
}

// SPH (B,C) against the ODE. At the default h/dx = 1.33 the error stalls near 2 % as dx -> 0
// (measured 0.7 %, 2.0 %, 2.0 % at dx = 0.1, 0.05, 0.025): by t = 0.0076 s the lattice is
// stretched 1 : 3.8, the particle spacing along y is 1.5 h and the kernel sums lose consistency
// at any dx. With h/dx = 2 the error shrinks with dx (measured 2.4 % at dx = 0.1, 0.50 % at
// 0.05). Tolerances: the measured values times about 1.3.
TEST(EllipticalDrop, SemiAxesConvergeToTheOde) {
  EXPECT_LT(drop_error("B,C", 0.1, 1.33), 0.01);
  const double e1 = drop_error("B,C", 0.1, 2.0), e2 = drop_error("B,C", 0.05, 2.0);
  EXPECT_LT(e2, 0.5 * e1);
  EXPECT_LT(e2, 0.0065);
}

// ---- conservation per Table II pair, on the elliptical drop -----------------------------------

struct Drift {
  double momentum, angular, energy;
  std::string failure;  ///< non-empty if the run blew up
};

/// The drop at dx = 0.1 with positions perturbed by up to 0.1 dx (deterministic RNG), so that
/// lattice symmetry cannot cancel a non-conservative form; no viscosity.
Drift drop_drift(const std::string& formulation) {
  const Scene sc = scene("elliptical_drop.json", {{"dx", 0.1}, {"formulation", formulation}});
  State s0;
  Array m;
  initial_particles(sc, s0, m);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> d(-0.01, 0.01);
  for (Eigen::Index i = 0; i < s0.size(); ++i) s0.x[i] += d(rng), s0.y[i] += d(rng);
  Solver s(sc, s0, m);
  const Diagnostics d0 = s.diagnostics();
  std::string failure;
  while (s.time() < 0.0076 * (1 - 1e-12) && failure.empty()) {
    s.step(0.0076 - s.time());
    if (auto why = s.failure()) failure = *why;
  }
  const Diagnostics d1 = s.diagnostics();
  // Scales: sum m |u| and sum m |x| |u| at t = 0.
  const double pu = (m * (s0.u.square() + s0.v.square()).sqrt()).sum();
  const double lu =
      (m * (s0.u.square() + s0.v.square()).sqrt() * (s0.x.square() + s0.y.square()).sqrt()).sum();
  return {std::hypot(d1.px - d0.px, d1.py - d0.py) / pu, std::abs(d1.angular - d0.angular) / lu,
          (d1.energy() - d0.energy()) / d0.energy(), failure};
}

// Table II's "momenta conservation" column: the antisymmetric gradients (B, C, D) keep linear
// momentum to round-off (tolerance 1e-13 relative to sum m|u|: ~1000 steps of ~1e-16) and
// angular momentum to the RK4 truncation error (it is a quadratic invariant, which RK4 does not
// preserve exactly: tolerance 1e-8, measured <= 5e-10). The PVW column: (B,B), (C,C), (D,D)
// conserve total energy to the RK4 error (tolerance 2e-5, measured <= 8e-6). The others drift
// (printed; (B,std) blows up: the std gradient lacks the surface term, eq. 17-18).
TEST(TableII, DriftsOnTheEllipticalDrop) {
  std::printf("%-6s %-12s %-12s %-12s | Table II: PVW momenta\n", "pair", "d momentum",
              "d angular", "d energy");
  for (const char* name : {"B,std", "B,S", "B,D", "C,C", "D,D", "B,B", "B,C"}) {
    const Formulation f = parse_formulation(name);
    const Drift d = drop_drift(name);
    std::printf("%-6s %-12.3e %-12.3e %-12.3e | %s %s %s\n", name, d.momentum, d.angular,
                d.energy, f.is_adjoint() ? "Yes" : "No ", f.conserves_momenta() ? "Yes" : "No ",
                d.failure.c_str());
    if (f.conserves_momenta()) {
      EXPECT_TRUE(d.failure.empty()) << name << ": " << d.failure;
      EXPECT_LT(d.momentum, 1e-13) << name;
      EXPECT_LT(d.angular, 1e-8) << name;
    } else {
      EXPECT_TRUE(!d.failure.empty() || d.momentum + d.angular > 1e-6) << name;
    }
    if (f.is_adjoint()) {
      EXPECT_LT(std::abs(d.energy), 2e-5) << name;
    }
  }
}

// The symplectic (kick-drift-kick) option on the drop, (B,B), dx = 0.1, cfl 0.25 (leapfrog is
// unstable at the RK4 value 0.5: c0 dt k_max = 0.5 * 1.33 pi > 2): linear momentum to
// round-off (1e-13), energy to its time-discretisation error (measured -9.5e-4, tolerance
// 2e-3), and a semi-axis close to RK4's (measured 0.49 % from the ODE; tolerance 1.5 %).
TEST(EllipticalDrop, SymplecticIntegrator) {
  const Scene sc = scene("elliptical_drop.json",
                         {{"dx", 0.1}, {"formulation", "B,B"}, {"time", {{"integrator", "symplectic"}, {"cfl", 0.25}}}});
  Solver s(sc);
  const State s0 = s.state();
  const Diagnostics d0 = s.diagnostics();
  run(s, 0.0076);
  const Diagnostics d1 = s.diagnostics();
  const double a = drop_semi_axis(100, 0.0076);
  const auto ab = fitted_semi_axes(s0, s.state());
  const double pu = (s.mass() * (s0.u.square() + s0.v.square()).sqrt()).sum();
  std::printf("symplectic drop: a = %.6f (ODE %.6f), energy drift %.3e, momentum drift %.3e\n",
              ab[0], a, d1.energy() / d0.energy() - 1, std::hypot(d1.px - d0.px, d1.py - d0.py) / pu);
  EXPECT_LT(std::hypot(d1.px - d0.px, d1.py - d0.py) / pu, 1e-13);
  EXPECT_LT(std::abs(d1.energy() / d0.energy() - 1), 2e-3);
  EXPECT_NEAR(ab[0] / a, 1.0, 0.015);
}

// ---- hydrostatic tank ------------------------------------------------------------------------

// A 1 x 1 m tank at rest, settled for 1 s (about 2 periods of the first sloshing mode, 30 sound
// crossings). Reference: p = rho0 g (H - y). Tolerances from the measured numbers (README).
TEST(Hydrostatic, PressureAfterSettling) {
  const Scene sc = scene("hydrostatic.json", {{"walls", {{"right", 1.0}}},
                                              {"output", {{"probes", {{0.5, 0.5}}}}},
                                              {"fluid", {{"blocks", {{{"shape", "rectangle"},
                                                                      {"min", {0, 0}},
                                                                      {"max", {1, 1}}}}}}}});
  Solver s(sc);
  run(s, 1.0);
  const Cloud c = s.cloud_now();
  const double rg = sc.eos.rho0 * 9.81, H = 1.0;
  double sq = 0;
  for (Eigen::Index i = 0; i < c.n_fluid; ++i) sq += std::pow(c.p[i] - rg * (H - c.y[i]), 2);
  const double rms = std::sqrt(sq / double(c.n_fluid)) / (rg * H);
  const double spurious = s.diagnostics().max_speed / std::sqrt(9.81 * H);
  const Diagnostics d = s.diagnostics();
  const double weight = d.mass * 9.81;
  std::printf("hydrostatic: rms |p - rho g (H - y)| / (rho g H) = %.3e, max|u| / sqrt(gH) = %.3e, "
              "bottom force / weight = %.5f\n", rms, spurious, -d.wall_fy / weight);
  EXPECT_LT(rms, 0.03);
  EXPECT_LT(spurious, 0.02);
  EXPECT_NEAR(-d.wall_fy / weight, 1.0, 0.02);  // the walls carry the weight
  // Probe (Shepard interpolation) at mid-depth against rho0 g H / 2: measured within 0.5 %.
  std::printf("hydrostatic: probe p(0.5, 0.5) = %.2f Pa, rho g (H - y) = %.2f Pa\n", d.probe_p[0],
              0.5 * rg);
  EXPECT_NEAR(d.probe_p[0] / (0.5 * rg), 1.0, 0.01);
}

// ---- dam break (Martin & Moyce 1952) ---------------------------------------------------------

struct Point {
  double T, value;
};

std::vector<Point> martin_moyce_front() {
  std::ifstream in(std::string(FSQ_SOURCE_DIR) + "/tests/sph/data/martin_moyce_1952.csv");
  std::vector<Point> pts;
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("front,", 0) != 0) continue;
    std::istringstream ls(line.substr(6));
    Point p{};
    char comma;
    ls >> p.T >> comma >> p.value;
    pts.push_back(p);
  }
  return pts;
}

/// Z(T) of the SPH run, linear interpolation in its per-step record.
double interpolate(const std::vector<Point>& sph, double T) {
  std::size_t k = 1;
  while (k + 1 < sph.size() && sph[k].T < T) ++k;
  const double w = (T - sph[k - 1].T) / (sph[k].T - sph[k - 1].T);
  return sph[k - 1].value + w * (sph[k].value - sph[k - 1].value);
}

// Column a x 2a, a = 1 m, dx = a/20, (B,C), free-slip walls. Front Z = x_front / a against
// T = t sqrt(2 g / a) (the file's header), x_front = largest particle x + dx/2, for T >= 1 (the
// header: the experiment lags before). The inviscid, free-slip SPH front runs ahead of the
// experiment, as in the SPH literature (Colagrossi & Landrini 2003): measured 10-19 % ahead
// (0.27-0.41 a), while the mean front speed dZ/dT over T = 1.19..3.33 agrees to 5 % (SPH 1.313,
// experiment 1.248; shallow-water theory 2). Tolerances: lead in (0, 0.5 a); speed within 7 %.
TEST(DamBreak, FrontAgainstMartinMoyce) {
  const auto data = martin_moyce_front();
  ASSERT_EQ(data.size(), 15u);  // the front rows of the file
  const Scene sc = scene("dam_break.json", json::object());
  Solver s(sc);
  std::vector<Point> sph{{0, 1}};
  const double tscale = std::sqrt(2 * 9.81 / 1.0);
  run(s, data.back().T / tscale + 0.01, [&](Solver& sv) {
    sph.push_back({sv.time() * tscale, sv.state().x.maxCoeff() + sc.dx / 2});
  });
  double worst = 0, lead_min = 1e9, lead_max = -1e9;
  std::vector<Point> fit;
  for (const Point& p : data) {
    if (p.T < 1) continue;
    const double Z = interpolate(sph, p.T);
    worst = std::max(worst, std::abs(Z - p.value) / p.value);
    lead_min = std::min(lead_min, Z - p.value);
    lead_max = std::max(lead_max, Z - p.value);
    std::printf("dam break T = %.2f: Z sph %.3f, Martin & Moyce %.3f\n", p.T, Z, p.value);
    fit.push_back(p);
  }
  const Point &p0 = fit.front(), &p1 = fit.back();
  const double speed_exp = (p1.value - p0.value) / (p1.T - p0.T);
  const double speed_sph = (interpolate(sph, p1.T) - interpolate(sph, p0.T)) / (p1.T - p0.T);
  std::printf("dam break: front error for T >= 1: max %.3e relative, lead %.3f..%.3f a; "
              "speed dZ/dT sph %.4f, experiment %.4f\n", worst, lead_min, lead_max, speed_sph,
              speed_exp);
  EXPECT_GT(lead_min, 0.0);
  EXPECT_LT(lead_max, 0.5);
  EXPECT_NEAR(speed_sph / speed_exp, 1.0, 0.07);
}

// ---- standing wave ---------------------------------------------------------------------------

// First mode of a 1 x 0.5 m tank, amplitude 1 cm, dx = H/10. The horizontal momentum of the
// mode is proportional to cos(omega t); its zero crossings give the period, against linear
// theory omega^2 = g k tanh(k H), k = pi / L (T = 1.18182 s). Measured 0.7 % long; tolerance 1.5 %.
TEST(StandingWave, PeriodAgainstLinearTheory) {
  const Scene sc = scene("standing_wave.json", {{"dx", 0.05}});
  Solver s(sc);
  std::vector<double> zeros;
  double t_prev = 0, p_prev = s.diagnostics().px;
  run(s, 1.7, [&](Solver& sv) {
    const double p = sv.diagnostics().px;
    if (p * p_prev < 0) zeros.push_back(t_prev + (sv.time() - t_prev) * p_prev / (p_prev - p));
    t_prev = sv.time();
    p_prev = p;
  });
  ASSERT_GE(zeros.size(), 3u);
  const double period = 2 * (zeros.back() - zeros.front()) / double(zeros.size() - 1);
  const double k = std::numbers::pi, exact = 2 * std::numbers::pi / std::sqrt(9.81 * k * std::tanh(k * 0.5));
  std::printf("standing wave: period %.5f s, linear theory %.5f s, error %.3e\n", period, exact,
              period / exact - 1);
  EXPECT_NEAR(period / exact, 1.0, 0.015);
}

// ---- sloshing in a swaying tank --------------------------------------------------------------

/// Least-squares fit of c + a cos(w t) + b sin(w t) to (t, y), scanning w over [w0, w1] (golden
/// refinement of the best of a coarse grid). Returns the w of least residual.
double fitted_frequency(const std::vector<double>& t, const std::vector<double>& y, double w0,
                        double w1) {
  auto residual = [&](double w) {
    // normal equations of the 3 x 3 problem, by Cramer's rule
    double A[3][3] = {}, r[3] = {}, yy = 0;
    for (std::size_t k = 0; k < t.size(); ++k) {
      const double f[3] = {1, std::cos(w * t[k]), std::sin(w * t[k])};
      for (int i = 0; i < 3; ++i) {
        r[i] += f[i] * y[k];
        for (int j = 0; j < 3; ++j) A[i][j] += f[i] * f[j];
      }
      yy += y[k] * y[k];
    }
    auto det = [](double M[3][3]) {
      return M[0][0] * (M[1][1] * M[2][2] - M[1][2] * M[2][1]) -
             M[0][1] * (M[1][0] * M[2][2] - M[1][2] * M[2][0]) +
             M[0][2] * (M[1][0] * M[2][1] - M[1][1] * M[2][0]);
    };
    const double D = det(A);
    double c[3];
    for (int col = 0; col < 3; ++col) {
      double M[3][3];
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) M[i][j] = j == col ? r[i] : A[i][j];
      c[col] = det(M) / D;
    }
    return yy - (c[0] * r[0] + c[1] * r[1] + c[2] * r[2]);  // |y - F c|^2 at the optimum
  };
  const int n = 200;
  double best = w0, rbest = residual(w0);
  for (int k = 1; k <= n; ++k) {
    const double w = w0 + (w1 - w0) * k / n, rw = residual(w);
    if (rw < rbest) rbest = rw, best = w;
  }
  double a = best - (w1 - w0) / n, b = best + (w1 - w0) / n;
  const double phi = (std::sqrt(5.0) - 1) / 2;
  for (int it = 0; it < 60; ++it) {
    const double c = b - phi * (b - a), d = a + phi * (b - a);
    if (residual(c) < residual(d)) b = d; else a = c;
  }
  return (a + b) / 2;
}

// The paper's Fig. 4 setting, in the tank frame with the body force g - a_tank(t): the 1 x 0.5 m
// tank of scenes/sph/sloshing.json (B,C), at rest and hydrostatic, is swayed at omega_1 with
// amplitude 5 mm for one period (tank_motion.duration), then left to slosh freely. Free
// sloshing is dominated by the first mode; the free-surface height at the left wall (highest
// particle within 1.5 dx of the wall, eta_left) over the free phase, 1.2 .. 3.7 s (about two
// periods), is fitted by c + a cos(w t) + b sin(w t) and w compared with linear theory
// omega_1^2 = g k_1 tanh(k_1 H), k_1 = pi/L (omega_1 = 5.3165 rad/s, T_1 = 1.1818 s).
// Measured at dx = H/10 (200 particles): omega = 5.2793 rad/s, 0.70 % low (period 1.1902 s, the
// same resolution error as the standing wave at this dx); dx = H/20 via scenes/sph/sloshing_burst.json
// is in lib/sph/README.md. Tolerance 2 %: about three times the H/10 resolution error, and tight
// enough to tell the finite-depth dispersion relation from its limits (deep water sqrt(g k_1) is
// 4.4 % higher, shallow water k_1 sqrt(g H) 31 % higher, the second mode 47 % higher). The
// burst must excite the mode (range > 5 mm) and keep it linear (range < 0.1 H each way; measured
// 0.4823..0.5181 m, i.e. about 1.8 cm amplitude against H = 0.5 m). The horizontal force of the
// fluid on the walls (wall_fx, about +-100 N per metre of span) is fitted the same way: measured
// 5.2830 rad/s, 0.63 % low; same tolerance.
TEST(Sloshing, WallElevationFrequencyAgainstLinearTheory) {
  const double L = 1, H = 0.5, g = 9.81, k1 = std::numbers::pi / L;
  const double w1 = std::sqrt(g * k1 * std::tanh(k1 * H));
  const Scene sc = scene("sloshing.json",
                         {{"dx", 0.05},
                          {"tank_motion", {{"amplitude", 0.005}, {"omega", w1},
                                           {"duration", 2 * std::numbers::pi / w1}}},
                          {"output", {{"probes", json::array()}}}});
  Solver s(sc);
  const double t_free = 2 * std::numbers::pi / w1 + 0.02, t_end = t_free + 2.5;
  std::vector<double> t, eta, fx;
  run(s, t_end, [&](Solver& sv) {
    if (sv.time() < t_free) return;
    const Diagnostics d = sv.diagnostics();
    t.push_back(sv.time());
    eta.push_back(d.eta_left);
    fx.push_back(d.wall_fx);
  });
  ASSERT_GT(t.size(), 100u);
  const double w = fitted_frequency(t, eta, 0.7 * w1, 1.3 * w1);
  const auto [lo, hi] = std::minmax_element(eta.begin(), eta.end());
  std::printf("sloshing dx = %g: wall elevation frequency %.4f rad/s (period %.4f s), linear "
              "theory %.4f rad/s (%.4f s), error %.3e; wall elevation range %.4f..%.4f m\n",
              sc.dx, w, 2 * std::numbers::pi / w, w1, 2 * std::numbers::pi / w1, w / w1 - 1, *lo,
              *hi);
  const double wf = fitted_frequency(t, fx, 0.7 * w1, 1.3 * w1);
  std::printf("sloshing dx = %g: horizontal wall force frequency %.4f rad/s, error %.3e\n", sc.dx,
              wf, wf / w1 - 1);
  EXPECT_NEAR(w / w1, 1.0, 0.02);
  EXPECT_NEAR(wf / w1, 1.0, 0.02);
  EXPECT_GT(*hi - *lo, 0.005);     // the burst did excite the mode
  EXPECT_LT(*hi - *lo, 2 * 0.1 * H);  // and it stays small (linear regime)
}

// ---- determinism -----------------------------------------------------------------------------

// Gather loops, serial reductions: 20 steps of the dam break give bitwise the same state on
// 1 and 2 threads.
TEST(Determinism, IndependentOfThreadCount) {
  const Scene sc = scene("dam_break.json", {{"dx", 0.1}});
  auto final_state = [&](int threads) {
    omp_set_num_threads(threads);
    Solver s(sc);
    for (int k = 0; k < 20; ++k) s.step(1.0);
    return s.state();
  };
  const int saved = omp_get_max_threads(), saved_min = parallel_min_rows;
  parallel_min_rows = 0;  // threads even for this small case
  const State a = final_state(1), b = final_state(2);
  omp_set_num_threads(saved);
  parallel_min_rows = saved_min;
  EXPECT_TRUE((a.x == b.x).all() && (a.y == b.y).all() && (a.u == b.u).all() &&
              (a.rho == b.rho).all());
}

}  // namespace
}  // namespace fsq::sph
