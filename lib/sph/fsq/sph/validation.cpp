#include "fsq/sph/validation.hpp"

#include <Eigen/Dense>
#include <boost/math/tools/minima.hpp>
#include <cmath>
#include <fstream>
#include <limits>
#include <random>
#include <stdexcept>

#include "fsq/sph/elliptical_drop.hpp"
#include "fsq/sph/linear_sloshing.hpp"

namespace fsq::sph {

Scene scene_file(const std::string& path, const nlohmann::json& patch) {
  std::ifstream in(path);
  if (!in) throw SceneError("scene: cannot open '" + path + "'");
  nlohmann::json j = nlohmann::json::parse(in, nullptr, true, true);
  j.merge_patch(patch);
  return parse_scene(j);
}

std::vector<double> Recording::column(double Diagnostics::*field) const {
  std::vector<double> out;
  out.reserve(series.size());
  for (const Diagnostics& d : series) out.push_back(d.*field);
  return out;
}

Recording run_recorded(Solver& s, double t_end, double every,
                       const std::function<void(Solver&)>& each_step) {
  Recording r;
  r.series.push_back(s.diagnostics());
  double next = every > 0 ? every : t_end;
  while (s.time() < t_end * (1 - 1e-12)) {
    double dt = 0;
    try {
      dt = s.step(std::min(t_end, next) - s.time());
    } catch (const std::runtime_error& e) {  // e.g. a NaN position inside an RK4 stage
      r.failure = std::string(e.what()).append(" at t = ").append(std::to_string(s.time()));
      r.series.push_back(s.diagnostics());
      break;
    }
    if (each_step) each_step(s);
    if (auto why = s.failure()) {
      r.failure = why;
      r.series.push_back(s.diagnostics());
      break;
    }
    if (every <= 0 || s.time() >= next * (1 - 1e-12)) {
      r.series.push_back(s.diagnostics());
      r.series.back().dt = dt;
      if (every > 0) next += every;
    }
  }
  return r;
}

// ---- fits --------------------------------------------------------------------------------------

HarmonicFit fit_harmonics(const std::vector<double>& t, const std::vector<double>& y,
                          const std::vector<double>& omegas, bool trend) {
  const auto n = static_cast<Eigen::Index>(t.size());
  const Eigen::Index first = trend ? 2 : 1;
  const auto m = first + static_cast<Eigen::Index>(2 * omegas.size());
  Eigen::MatrixXd F(n, m);
  Eigen::VectorXd Y(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    Y[i] = y[k];
    F(i, 0) = 1;
    if (trend) F(i, 1) = t[k];
    for (std::size_t w = 0; w < omegas.size(); ++w) {
      const auto col = first + static_cast<Eigen::Index>(2 * w);
      F(i, col) = std::sin(omegas[w] * t[k]);
      F(i, col + 1) = std::cos(omegas[w] * t[k]);
    }
  }
  const Eigen::VectorXd c = F.colPivHouseholderQr().solve(Y);
  HarmonicFit fit;
  fit.mean = c[0];
  if (trend) fit.slope = c[1];
  for (std::size_t w = 0; w < omegas.size(); ++w) {
    fit.s.push_back(c[first + static_cast<Eigen::Index>(2 * w)]);
    fit.c.push_back(c[first + static_cast<Eigen::Index>(2 * w) + 1]);
  }
  fit.rms = std::sqrt((F * c - Y).squaredNorm() / double(std::max<Eigen::Index>(n, 1)));
  return fit;
}

double fitted_frequency(const std::vector<double>& t, const std::vector<double>& y, double w0,
                        double w1, const std::vector<double>& fixed, bool trend) {
  auto residual = [&](double w) {
    std::vector<double> om = fixed;
    om.push_back(w);
    return fit_harmonics(t, y, om, trend).rms;
  };
  const int n = 200;
  double best = w0, rbest = residual(w0);
  for (int k = 1; k <= n; ++k) {
    const double w = w0 + (w1 - w0) * k / n, rw = residual(w);
    if (rw < rbest) rbest = rw, best = w;
  }
  const double step = (w1 - w0) / n;
  return boost::math::tools::brent_find_minima(residual, best - step, best + step, 40).first;
}

// ---- elliptical drop
// -----------------------------------------------------------------------------

std::array<double, 2> fitted_semi_axes(const State& s0, const State& s) {
  return {(s.x * s0.x).sum() / s0.x.square().sum(), (s.y * s0.y).sum() / s0.y.square().sum()};
}

DropHistory drop_history(const Scene& sc, const std::vector<double>& times) {
  Solver s(sc);
  const State s0 = s.state();
  const double A0 = sc.initial.A;
  DropHistory h;
  h.particles = static_cast<long>(s0.size());
  for (double t : times) {
    while (s.time() < t * (1 - 1e-12)) {
      s.step(t - s.time());
      if (auto why = s.failure()) {
        h.failure = why;
        return h;
      }
    }
    const auto ab = fitted_semi_axes(s0, s.state());
    h.t.push_back(s.time());
    h.a.push_back(ab[0]);
    h.b.push_back(ab[1]);
    h.a_ode.push_back(elliptical_drop(A0, s.time()).a);
  }
  if (!h.t.empty()) {
    const double a = h.a_ode.back();
    h.error = std::max(std::abs(h.a.back() - a) / a, std::abs(h.b.back() - 1 / a) * a);
  }
  return h;
}

// ---- Table II --------------------------------------------------------------------------------

const std::array<TableIIRow, 9>& table_ii() {
  // Table II (docs/paper.md#table-ii); the row "B, full" runs as "B,std" (the same volume integral
  // without the surface term, which is what "no surface terms needed: Yes" means).
  static const std::array<TableIIRow, 9> rows{{
      {"full", "full", "No", "No", "No", "No", nullptr},
      {"S", "S", "Yes", "No", "No", "No", nullptr},
      {"B", "full", "No", "No", "No", "Yes", "B,std"},
      {"B", "S", "Yes", "No", "No", "Yes", "B,S"},
      {"B", "D", "No", "No", "Yes", "Yes", "B,D"},
      {"C", "C", "No", "Yes", "Yes", "Yes", "C,C"},
      {"D", "D", "No", "Yes", "Yes", "Yes", "D,D"},
      {"B", "B", "No", "Yes", "Yes", "Yes", "B,B"},
      {"B", "C", "Yes", "No", "Yes", "Yes", "B,C"},
  }};
  return rows;
}

Drift drop_drift(const Scene& sc, double jitter) {
  State s0;
  Array m;
  initial_particles(sc, s0, m);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> d(-jitter * sc.dx, jitter * sc.dx);
  for (Eigen::Index i = 0; i < s0.size(); ++i) s0.x[i] += d(rng), s0.y[i] += d(rng);
  Solver s(sc, s0, m);
  const Diagnostics d0 = s.diagnostics();
  Drift out;
  while (s.time() < sc.t_end * (1 - 1e-12)) {
    s.step(sc.t_end - s.time());
    if (auto why = s.failure()) {
      out.failure = why;
      break;
    }
  }
  const Diagnostics d1 = s.diagnostics();
  const Array speed = (s0.u.square() + s0.v.square()).sqrt();
  const double pu = (m * speed).sum();
  const double lu = (m * speed * (s0.x.square() + s0.y.square()).sqrt()).sum();
  out.momentum = std::hypot(d1.px - d0.px, d1.py - d0.py) / pu;
  out.angular = std::abs(d1.angular - d0.angular) / lu;
  out.energy = (d1.energy() - d0.energy()) / d0.energy();
  out.t = s.time();
  out.steps = s.steps();
  out.particles = static_cast<long>(s0.size());
  return out;
}

DriftVerdict drift_verdict(const Drift& d, const Drift& half) {
  DriftVerdict v;
  if (d.failure || half.failure) return v;
  // Linear momentum: an antisymmetric pair force cancels in every sum, so only round-off is left
  // (~1e-16 per step, a few hundred steps): 1e-13. Angular momentum: the pair forces are central
  // as well, but it is a quadratic invariant, which RK4 does not keep exactly; its truncation
  // error must also fall with the step (required: a factor 2, well apart from the factors the
  // conservative and the non-conservative pairs show: docs/solver.md).
  v.momenta = d.momentum < 1e-13 && half.momentum < 1e-13 && d.angular < 1e-8 &&
              half.angular < d.angular / 2;
  // Energy: the discrete PVW pairs conserve it in the semi-discrete system, so the drift is the
  // time integrator's and falls with dt (required: a factor 4); the others drift by a
  // semi-discrete amount that does not (the measured factors: docs/solver.md).
  v.energy = std::abs(d.energy) < 1e-4 && std::abs(half.energy) < std::abs(d.energy) / 4;
  return v;
}

// ---- hydrostatic tank
// ----------------------------------------------------------------------------

HydrostaticResult hydrostatic(const Scene& sc, double every) {
  Solver s(sc);
  HydrostaticResult r;
  r.recording = run_recorded(s, sc.t_end, every);
  r.final_cloud = s.cloud_now();
  const Block& b = sc.blocks.at(0);
  r.H = b.max[1] - b.min[1];
  const double g = std::hypot(sc.gravity[0], sc.gravity[1]), rg = sc.eos.rho0 * g;
  const Cloud& c = r.final_cloud;
  double sq = 0;
  for (Eigen::Index i = 0; i < c.n_fluid; ++i) sq += std::pow(c.p[i] - rg * (b.max[1] - c.y[i]), 2);
  r.rms_pressure_error = std::sqrt(sq / double(c.n_fluid)) / (rg * r.H);
  const Diagnostics& d = r.recording.series.back();
  r.spurious_speed = d.max_speed / std::sqrt(g * r.H);
  r.bottom_force = -d.wall_fy / (d.mass * g);
  r.probe_p = d.probe_p;
  return r;
}

// ---- standing wave and sloshing
// ------------------------------------------------------------------

double standing_wave_period(const Recording& r) {
  std::vector<double> zeros;
  for (std::size_t k = 1; k < r.series.size(); ++k) {
    const Diagnostics &a = r.series[k - 1], &b = r.series[k];
    if (a.px * b.px < 0) zeros.push_back(a.t + (b.t - a.t) * a.px / (a.px - b.px));
  }
  if (zeros.size() < 3) return 0;
  return 2 * (zeros.back() - zeros.front()) / double(zeros.size() - 1);
}

namespace {

/// Fits the forced response at w with a free oscillation searched in [w_lo, w_hi].
Response fit_response(const std::vector<double>& t, const std::vector<double>& y, double w,
                      double w_lo, double w_hi, double theory) {
  Response r;
  r.theory = theory;
  r.free_omega = fitted_frequency(t, y, w_lo, w_hi, {w}, true);
  const HarmonicFit f = fit_harmonics(t, y, {w, r.free_omega}, true);
  r.s = f.s[0];
  r.c = f.c[0];
  r.free = std::hypot(f.s[1], f.c[1]);
  return r;
}

}  // namespace

ForcedSwayResult forced_sway(const Scene& sc, double t_fit) {
  const Block& b = sc.blocks.at(0);
  const RectangularTank tank{b.max[0] - b.min[0], b.max[1] - b.min[1],
                             std::hypot(sc.gravity[0], sc.gravity[1])};
  const LinearSway theory(tank, sc.tank.amplitude, sc.tank.omega);
  ForcedSwayResult r;
  r.X = sc.tank.amplitude;
  r.omega = sc.tank.omega;
  r.omega1 = tank.omega(1);
  r.force_rigid = sc.eos.rho0 * tank.L * tank.H * r.X * r.omega * r.omega;
  Solver s(sc);
  const State s0 = s.state();
  // The top row (rest height H - dx/2) and, in it, the particle at the wall.
  std::vector<Eigen::Index> top;
  Eigen::Index wall = -1;
  for (Eigen::Index i = 0; i < s0.size(); ++i) {
    if (std::abs(s0.y[i] - (b.max[1] - sc.dx / 2)) > sc.dx / 4) continue;
    top.push_back(i);
    if (wall < 0 || s0.x[i] < s0.x[wall]) wall = i;
  }
  const double k1 = tank.wavenumber(1), k3 = tank.wavenumber(3), N = double(top.size());
  auto project = [&](const auto& zeta, double k) {  // (2/N) sum_i zeta_i cos(k x_i)
    double sum = 0;
    for (Eigen::Index i : top) sum += zeta(i) * std::cos(k * (s0.x[i] - b.min[0]));
    return 2 * sum / N;
  };
  const double mode1 = theory.modal_amplitude(1), mode3 = theory.modal_amplitude(3);
  const double wall_theory = theory.eta_amplitude(0.0), force = theory.force_amplitude(sc.eos.rho0);
  auto record = [&](const State& st, double t) {
    auto zeta = [&](Eigen::Index i) { return st.y[i] - s0.y[i]; };
    r.t.push_back(t);
    r.p1.push_back(project(zeta, k1));
    r.p3.push_back(project(zeta, k3));
    r.zeta_wall.push_back(zeta(wall));
  };
  record(s0, 0);
  r.recording = run_recorded(s, sc.t_end, 0, [&](Solver& sv) { record(sv.state(), sv.time()); });
  if (r.recording.failure) return r;
  std::vector<double> t, p1, p3, zw, fx;
  for (std::size_t k = 0; k < r.t.size(); ++k) {
    if (r.t[k] < t_fit) continue;
    t.push_back(r.t[k]);
    p1.push_back(r.p1[k]);
    p3.push_back(r.p3[k]);
    zw.push_back(r.zeta_wall[k]);
    fx.push_back(r.recording.series[k].wall_fx);
  }
  // Free parts at the SPH's own mode frequencies (they differ from omega_n by the resolution
  // error); the wall and the force see mostly mode 1.
  const double w = r.omega, w1 = r.omega1, w3 = tank.omega(3);
  r.mode1 = fit_response(t, p1, w, 0.8 * w1, 1.2 * w1, mode1);
  r.mode3 = fit_response(t, p3, w, 0.8 * w3, 1.2 * w3, mode3);
  r.wall = fit_response(t, zw, w, 0.8 * w1, 1.2 * w1, wall_theory);
  r.force = fit_response(t, fx, w, 0.8 * w1, 1.2 * w1, force);
  return r;
}

}  // namespace fsq::sph
