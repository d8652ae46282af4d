// Validation flows at CI size (each a few seconds on 2 cores); bigger runs are documented in
// docs/solver.md. Every test states its reference and its tolerance, and prints the measured
// numbers (docs/solver.md quotes them).
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>

#include "fsq/sph/elliptical_drop.hpp"
#include "fsq/sph/linear_sloshing.hpp"
#include "fsq/sph/validation.hpp"

namespace fsq::sph {
namespace {

using json = nlohmann::json;

/// A scene of scenes/sph/ with fields replaced (JSON merge patch).
Scene scene(const std::string& file, const json& patch) {
  return scene_file(std::string(FSQ_SOURCE_DIR) + "/scenes/sph/" + file, patch);
}

/// Steps to t_end exactly, recording diagnostics after every step; fails the test on blow-up.
Recording run(Solver& s, double t_end) {
  Recording r = run_recorded(s, t_end);
  EXPECT_FALSE(r.failure) << *r.failure;
  return r;
}

// ---- elliptical drop (Monaghan 1994) ---------------------------------------------------------

double drop_error(const std::string& formulation, double dx, double h_over_dx) {
  const Scene sc =
      scene("elliptical_drop.json",
            {{"dx", dx}, {"formulation", formulation}, {"kernel", {{"h_over_dx", h_over_dx}}}});
  const DropHistory h = drop_history(sc, {0.0076});
  EXPECT_FALSE(h.failure) << *h.failure;
  std::printf(
      "elliptical drop %s dx = %g h/dx = %g: a = %.6f (ODE %.6f), b = %.6f (ODE %.6f), error "
      "%.3e\n",
      formulation.c_str(), dx, h_over_dx, h.a.back(), h.a_ode.back(), h.b.back(),
      1 / h.a_ode.back(), h.error);
  return h.error;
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

/// The verdicts of reference_data/sph/table2_drift.csv (written by fsq-sph-validate table2).
std::map<std::string, std::pair<std::string, std::string>> committed_table2_verdicts() {
  std::ifstream in(std::string(FSQ_SOURCE_DIR) + "/reference_data/sph/table2_drift.csv");
  std::map<std::string, std::pair<std::string, std::string>> out;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ls(line);
    for (std::string cell; std::getline(ls, cell, ',');) f.push_back(cell);
    if (f.size() < 7 || f[6] == "refused") continue;
    // the pair "B,C" is quoted and so split in two cells
    const std::string pair = f[6].substr(1) + "," + f[7].substr(0, f[7].size() - 1);
    out[pair] = {f[f.size() - 2], f.back()};
  }
  return out;
}

// Table II on the jittered drop (dx = 0.1, alpha = 0, t = 0.0076 s), every runnable row at cfl
// 0.5 and 0.25: what the drifts show (drift_verdict: linear momentum to round-off and angular
// momentum to an RK4 error that falls with dt; energy to an error that falls with dt) must be
// Table II's "momenta" and "PVW" columns. (The committed file's verdicts are checked against the
// same columns by CommittedDriftVerdictsRegression below: equal to Table II here and there, the
// run and the file agree.)
// Measured: linear momentum <= 8e-16 for B, C, D gradients, 0.18-0.52 for std and S (which blow
// up before the end); energy of the PVW pairs -1.4e-6..-7.3e-6, falling 31x at dt/2, of (B,D)
// -1.5e-4 and of (B,C) +3.3e-2, not falling.
TEST(TableII, DriftsOnTheEllipticalDrop) {
  for (const TableIIRow& row : table_ii()) {
    if (!row.pair) {
      EXPECT_THROW((void)parse_formulation(std::string(row.div) + "," + row.grad),
                   std::invalid_argument)
          << row.div << "," << row.grad;
      continue;
    }
    const Scene sc = scene("elliptical_drop.json", {{"dx", 0.1}, {"formulation", row.pair}});
    Scene half = sc;
    half.cfl = sc.cfl / 2;
    const Drift d = drop_drift(sc), dh = drop_drift(half);
    const DriftVerdict v = drift_verdict(d, dh);
    std::printf(
        "%-6s momentum %.2e angular %.2e (dt/2 %.2e) energy %+.2e (dt/2 %+.2e) %s | "
        "measured: momenta %s energy %s | Table II: momenta %s PVW %s\n",
        row.pair, d.momentum, d.angular, dh.angular, d.energy, dh.energy,
        d.failure ? d.failure->c_str() : "", v.momenta ? "Yes" : "No", v.energy ? "Yes" : "No",
        row.momenta, row.pvw);
    EXPECT_EQ(v.momenta ? "Yes" : "No", std::string(row.momenta)) << row.pair;
    EXPECT_EQ(v.energy ? "Yes" : "No", std::string(row.pvw)) << row.pair;
  }
}

// The verdicts of the committed reference_data/sph/table2_drift.csv (same setup, written by
// fsq-sph-validate table2) are Table II's columns for every runnable pair. A regression check
// of fsq's own earlier output: with DriftsOnTheEllipticalDrop (the run's verdicts = Table II) it
// says that the committed file is what the solver measures now.
TEST(TableII, CommittedDriftVerdictsRegression) {
  const auto committed = committed_table2_verdicts();
  EXPECT_EQ(committed.size(), 7u);
  int runnable = 0;
  for (const TableIIRow& row : table_ii()) {
    if (!row.pair) continue;
    ++runnable;
    const auto it = committed.find(row.pair);
    ASSERT_NE(it, committed.end()) << row.pair;
    EXPECT_EQ(it->second.first, std::string(row.momenta)) << row.pair;
    EXPECT_EQ(it->second.second, std::string(row.pvw)) << row.pair;
  }
  EXPECT_EQ(runnable, 7);
}

// The symplectic (kick-drift-kick) option on the drop, (B,B), dx = 0.1, cfl 0.25 (leapfrog is
// unstable at the RK4 value 0.5: c0 dt k_max = 0.5 * 1.33 pi > 2): linear momentum to
// round-off (1e-13), energy to its time-discretisation error (measured -9.5e-4, tolerance
// 2e-3), and a semi-axis close to RK4's (measured 0.49 % from the ODE; tolerance 1.5 %).
TEST(EllipticalDrop, SymplecticIntegrator) {
  const Scene sc =
      scene("elliptical_drop.json", {{"dx", 0.1},
                                     {"formulation", "B,B"},
                                     {"time", {{"integrator", "symplectic"}, {"cfl", 0.25}}}});
  Solver s(sc);
  const State s0 = s.state();
  const Diagnostics d0 = s.diagnostics();
  run(s, 0.0076);
  const Diagnostics d1 = s.diagnostics();
  const double a = elliptical_drop(100, 0.0076).a;
  const auto ab = fitted_semi_axes(s0, s.state());
  const double pu = (s.mass() * (s0.u.square() + s0.v.square()).sqrt()).sum();
  std::printf("symplectic drop: a = %.6f (ODE %.6f), energy drift %.3e, momentum drift %.3e\n",
              ab[0], a, d1.energy() / d0.energy() - 1,
              std::hypot(d1.px - d0.px, d1.py - d0.py) / pu);
  EXPECT_LT(std::hypot(d1.px - d0.px, d1.py - d0.py) / pu, 1e-13);
  EXPECT_LT(std::abs(d1.energy() / d0.energy() - 1), 2e-3);
  EXPECT_NEAR(ab[0] / a, 1.0, 0.015);
}

// ---- hydrostatic tank ------------------------------------------------------------------------

// A 1 x 1 m tank at rest, settled for 1 s (about 2 periods of the first sloshing mode, 30 sound
// crossings). Reference: p = rho0 g (H - y). Tolerances from the measured numbers
// (docs/solver.md).
TEST(Hydrostatic, PressureAfterSettling) {
  const Scene sc = scene(
      "hydrostatic.json",
      {{"walls", {{"right", 1.0}}},
       {"output", {{"probes", {{0.5, 0.5}}}}},
       {"time", {{"end", 1.0}}},
       {"fluid", {{"blocks", {{{"shape", "rectangle"}, {"min", {0, 0}}, {"max", {1, 1}}}}}}}});
  const HydrostaticResult r = hydrostatic(sc);
  ASSERT_FALSE(r.recording.failure) << *r.recording.failure;
  std::printf(
      "hydrostatic: rms |p - rho g (H - y)| / (rho g H) = %.3e, max|u| / sqrt(gH) = %.3e, "
      "bottom force / weight = %.5f\n",
      r.rms_pressure_error, r.spurious_speed, r.bottom_force);
  EXPECT_LT(r.rms_pressure_error, 0.03);
  EXPECT_LT(r.spurious_speed, 0.02);
  EXPECT_NEAR(r.bottom_force, 1.0, 0.02);  // the walls carry the weight
  // Probe (Shepard interpolation) at mid-depth against rho0 g H / 2: measured within 0.5 %.
  const double half = 0.5 * sc.eos.rho0 * 9.81;
  std::printf("hydrostatic: probe p(0.5, 0.5) = %.2f Pa, rho g (H - y) = %.2f Pa\n", r.probe_p[0],
              half);
  EXPECT_NEAR(r.probe_p[0] / half, 1.0, 0.01);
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
  const Scene sc = scene("dam_break.json", {{"output", {{"probes", json::array()}}}});
  Solver s(sc);
  const double tscale = std::sqrt(2 * 9.81 / 1.0);
  std::vector<Point> sph;
  for (const Diagnostics& d : run(s, data.back().T / tscale + 0.01).series)
    sph.push_back({d.t * tscale, d.x_front});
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
  std::printf(
      "dam break: front error for T >= 1: max %.3e relative, lead %.3f..%.3f a; "
      "speed dZ/dT sph %.4f, experiment %.4f\n",
      worst, lead_min, lead_max, speed_sph, speed_exp);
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
  const double period = standing_wave_period(run(s, 1.7));
  ASSERT_GT(period, 0);
  const double exact = 2 * std::numbers::pi / RectangularTank{1.0, 0.5, 9.81}.omega(1);
  std::printf("standing wave: period %.5f s, linear theory %.5f s, error %.3e\n", period, exact,
              period / exact - 1);
  EXPECT_NEAR(period / exact, 1.0, 0.015);
}

// ---- sloshing in a swaying tank --------------------------------------------------------------

// The paper's Fig. 4 setting, in the tank frame with the body force g - a_tank(t): the 1 x 0.5 m
// tank of scenes/sph/sloshing.json (B,C), at rest and hydrostatic, is swayed at omega_1 with
// amplitude 5 mm for one period (tank_motion.duration), then left to slosh freely. Free
// sloshing is dominated by the first mode; the free-surface height at the left wall (highest
// particle within 1.5 dx of the wall, eta_left) over the free phase, 1.2 .. 3.7 s (about two
// periods), is fitted by c + a cos(w t) + b sin(w t) and w compared with linear theory
// omega_1^2 = g k_1 tanh(k_1 H), k_1 = pi/L (omega_1 = 5.3165 rad/s, T_1 = 1.1818 s).
// Measured at dx = H/10 (200 particles): omega = 5.2793 rad/s, 0.70 % low (period 1.1902 s, the
// same resolution error as the standing wave at this dx); dx = H/20 via
// scenes/sph/sloshing_burst.json is in docs/solver.md. Tolerance 2 %: about three times the H/10
// resolution error, and tight enough to tell the finite-depth dispersion relation from its limits
// (deep water sqrt(g k_1) is 4.4 % higher, shallow water k_1 sqrt(g H) 31 % higher, the second mode
// 47 % higher). The burst must excite the mode (range > 5 mm) and keep it linear (range < 0.1 H
// each way; measured 0.4823..0.5181 m, i.e. about 1.8 cm amplitude against H = 0.5 m). The
// horizontal force of the fluid on the walls (wall_fx, about +-100 N per metre of span) is fitted
// the same way: measured 5.2830 rad/s, 0.63 % low; same tolerance.
TEST(Sloshing, WallElevationFrequencyAgainstLinearTheory) {
  const double H = 0.5, w1 = RectangularTank{1.0, H, 9.81}.omega(1);
  const Scene sc =
      scene("sloshing.json",
            {{"dx", 0.05},
             {"tank_motion",
              {{"amplitude", 0.005}, {"omega", w1}, {"duration", 2 * std::numbers::pi / w1}}},
             {"output", {{"probes", json::array()}}}});
  Solver s(sc);
  const double t_free = 2 * std::numbers::pi / w1 + 0.02, t_end = t_free + 2.5;
  std::vector<double> t, eta, fx;
  for (const Diagnostics& d : run(s, t_end).series) {
    if (d.t < t_free) continue;
    t.push_back(d.t);
    eta.push_back(d.eta_left);
    fx.push_back(d.wall_fx);
  }
  ASSERT_GT(t.size(), 100u);
  const double w = fitted_frequency(t, eta, 0.7 * w1, 1.3 * w1);
  const auto [lo, hi] = std::minmax_element(eta.begin(), eta.end());
  std::printf(
      "sloshing dx = %g: wall elevation frequency %.4f rad/s (period %.4f s), linear "
      "theory %.4f rad/s (%.4f s), error %.3e; wall elevation range %.4f..%.4f m\n",
      sc.dx, w, 2 * std::numbers::pi / w, w1, 2 * std::numbers::pi / w1, w / w1 - 1, *lo, *hi);
  const double wf = fitted_frequency(t, fx, 0.7 * w1, 1.3 * w1);
  std::printf("sloshing dx = %g: horizontal wall force frequency %.4f rad/s, error %.3e\n", sc.dx,
              wf, wf / w1 - 1);
  EXPECT_NEAR(w / w1, 1.0, 0.02);
  EXPECT_NEAR(wf / w1, 1.0, 0.02);
  EXPECT_GT(*hi - *lo, 0.005);        // the burst did excite the mode
  EXPECT_LT(*hi - *lo, 2 * 0.1 * H);  // and it stays small (linear regime)
}

// The "forced_sway" start: flat, hydrostatic, with the steady-state velocity of the sway at t = 0,
// whose horizontal momentum is rho0 int u dA = (F_hat - rho0 L H X w^2) / w (eq. 6, dP/dt = -F - M
// a_T; linear_sloshing.test.cpp checks the identity by quadrature). Here rho0 sum_i V_i u_i, V_i =
// dx^2 (a midpoint rule over the dx-cells; sum_i m_i u_i would be 0.4 % higher, the hydrostatic
// compression of the Tait fluid) against it at dx = H/10 and H/20: measured 4e-6 and 5e-7
// (O(dx^2)); tolerance 1e-4.
TEST(Sloshing, ForcedSwayStartsOnTheLinearSteadyState) {
  const double X = 0.005, w = 0.7 * RectangularTank{1.0, 0.5, 9.81}.omega(1);
  const LinearSway th(RectangularTank{1.0, 0.5, 9.81}, X, w);
  const double P = (th.force_amplitude(1000) - 1000 * 0.5 * X * w * w) / w;
  for (double dx : {0.05, 0.025}) {
    Solver s(scene("sloshing.json", {{"dx", dx},
                                     {"fluid", {{"initial", {{"type", "forced_sway"}}}}},
                                     {"tank_motion", {{"amplitude", X}, {"omega", w}}}}));
    const double px = 1000 * dx * dx * s.state().u.sum();
    std::printf("forced_sway start dx = %g: rho0 sum V u = %.6e kg m/s per m, linear %.6e\n", dx,
                px, P);
    EXPECT_NEAR(px / P, 1.0, 1e-4) << dx;
    EXPECT_NEAR(s.state().y.maxCoeff(), 0.5 - dx / 2, 1e-12);  // flat
  }
}

// Forced sway against linear sloshing theory (linear_sloshing.hpp, eqs. 4 and 6): the tank of
// scenes/sph/sloshing.json swayed continuously, X = 5 mm, at 0.7 and 1.3 omega_1 (away from
// resonance, on either side of it: the response changes sign), started on the linear steady
// state (fluid.initial "forced_sway"); the forced part of each observable fitted over the last
// 3 (0.7) and 5 (1.3) forcing periods (validation.hpp, forced_sway). dx = H/10 (200 particles).
// Measured (docs/solver.md, fsq-sph-validate forced-sway):
//   surface mode-1 amplitude vs Ahat_1:  H/10 +2.0 % / -2.8 %, H/20 -0.19 % / +0.52 %
//   wall force, part beyond the rigid rho L H X w^2:  H/10 +0.9 % / -4.1 %, H/20 +0.21 % / -0.39 %
//   wall elevation vs eta(0, t):  H/10 -7.3 % / -0.4 %, H/20 -2.3 % / +3.8 % (the corner)
// so the H/10 errors are resolution errors that shrink 4-10x at H/20. Tolerances at H/10: mode 1
// 4 %, sloshing force 6 %, wall elevation 10 %; all well inside what wrong physics would give
// (the quasi-static response at 0.7 omega_1 is 49 % smaller, dropping tanh(k_n H) changes
// Ahat_1 by 8 %, the sign flips across resonance). The quadrature part (theory 0; SPH's
// viscosity lags the phase) is within 6 % of the in-phase part for mode 1 (measured 3.5 %).
TEST(Sloshing, ForcedSwayAgainstLinearTheory) {
  const double w1 = RectangularTank{1.0, 0.5, 9.81}.omega(1);
  for (double ratio : {0.7, 1.3}) {
    const double w = ratio * w1, T = 2 * std::numbers::pi / w, periods = ratio < 1 ? 4 : 6;
    const Scene sc = scene("sloshing.json", {{"dx", 0.05},
                                             {"fluid", {{"initial", {{"type", "forced_sway"}}}}},
                                             {"tank_motion", {{"amplitude", 0.005}, {"omega", w}}},
                                             {"time", {{"end", periods * T}}},
                                             {"output", {{"probes", json::array()}}}});
    const ForcedSwayResult r = forced_sway(sc, T);
    ASSERT_FALSE(r.recording.failure) << *r.recording.failure;
    std::printf(
        "forced sway %.1f omega_1, dx = H/10: mode 1 %.5e (linear %.5e, error %+.3e, "
        "quadrature %.2e); mode 3 %.4e (linear %.4e); wall %.5e (linear %.5e, error "
        "%+.3e); force %.4e N/m (linear %.4e, error %+.3e; beyond rigid: error %+.3e)\n",
        ratio, r.mode1.s, r.mode1.theory, r.mode1.error(), r.mode1.c, r.mode3.s, r.mode3.theory,
        r.wall.s, r.wall.theory, r.wall.error(), r.force.s, r.force.theory, r.force.error(),
        r.sloshing_force_error());
    EXPECT_NEAR(r.mode1.s / r.mode1.theory, 1.0, 0.04) << ratio;
    EXPECT_LT(std::abs(r.mode1.c), 0.06 * std::abs(r.mode1.s)) << ratio;
    EXPECT_NEAR(r.sloshing_force_error(), 0.0, 0.06) << ratio;
    EXPECT_NEAR(r.wall.s / r.wall.theory, 1.0, 0.10) << ratio;
  }
}

// ---- determinism -----------------------------------------------------------------------------

// Gather loops, serial reductions: 20 steps of the dam break give bitwise the same state on
// 1 and 2 threads (a determinism check, not a validation).
TEST(Determinism, ThreadCountBitIdentity) {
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
              (a.v == b.v).all() && (a.rho == b.rho).all());
}

}  // namespace
}  // namespace fsq::sph
