#include "fsq/sph/solver.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include "fsq/sph/linear_sloshing.hpp"

namespace fsq::sph {
namespace {

/// Parameters the force loop needs besides the cloud.
struct ForceParams {
  double h, c0, rho0, alpha, delta, fx, fy;
};

/// Per-row sums of the force loop.
struct RowSums {
  double gx = 0, gy = 0;  // G_i(p)
  double div = 0;         // D_i(u)
  double ax = 0, ay = 0;  // artificial viscosity acceleration
  double drho = 0;        // delta-SPH term
  double wx = 0, wy = 0;  // acceleration due to ghosts (wall force on particle / m_i)
};

/// Monaghan (1992) viscosity, alpha term: -m_j Pi_ij grad W_ij, Pi_ij = -alpha c0 mu_ij / rho_ij,
/// mu_ij = h u_ij.x_ij / (r^2 + 0.01 h^2) for approaching pairs. Returns the factor of x_ij.
inline double viscosity_factor(const ForceParams& fp, double ux, double uy, double dx, double dy,
                               double rho_bar, double m_j, double F) {
  const double ux_dot = ux * dx + uy * dy;
  if (ux_dot >= 0) return 0.0;
  const double mu = fp.h * ux_dot / (dx * dx + dy * dy + 0.01 * fp.h * fp.h);
  return m_j * fp.alpha * fp.c0 * mu / rho_bar * F;
}

/// delta-SPH: 2 delta h c0 sum_j psi_ij (x_j - x_i).grad W_ij / r^2 V_j, with
/// (x_j - x_i).grad W_ij / r^2 = -F_ij and psi_ij = rho_j - rho_i minus its hydrostatic part.
inline double diffusion_term(const ForceParams& fp, double rho_i, double rho_j, double dx,
                             double dy, double F, double V_j) {
  const double hydro = fp.rho0 / (fp.c0 * fp.c0) * (-fp.fx * dx - fp.fy * dy);
  return 2.0 * fp.delta * fp.h * fp.c0 * ((rho_j - rho_i) - hydro) * (-F) * V_j;
}

template <class Div, class Grad>
RowSums force_row(const PairList& pl, const Cloud& c, const ForceParams& fp, Eigen::Index i) {
  RowSums s;
  for (std::int64_t e = pl.offset[i]; e < pl.offset[i + 1]; ++e) {
    const int j = pl.j[e];
    const double F = pl.F[e], Vj = c.V[j];
    const double dx = c.x[i] - c.x[j], dy = c.y[i] - c.y[j];
    const PairScalars ps{c.p[i], c.p[j], c.gamma[i], c.gamma[j]};
    const double g = Grad::coefficient(ps) * F * Vj;
    const double ux = c.u[i] - c.u[j], uy = c.v[i] - c.v[j];
    s.div -= Div::weight(ps) * F * Vj * (ux * dx + uy * dy);
    const double visc =
        fp.alpha > 0 ? viscosity_factor(fp, ux, uy, dx, dy, 0.5 * (c.rho[i] + c.rho[j]), c.m[j], F)
                     : 0.0;
    s.gx += g * dx;
    s.gy += g * dy;
    s.ax += visc * dx;
    s.ay += visc * dy;
    if (fp.delta > 0) s.drho += diffusion_term(fp, c.rho[i], c.rho[j], dx, dy, F, Vj);
    if (c.is_ghost(j)) {
      s.wx += -g * dx / c.rho[i] + visc * dx;
      s.wy += -g * dy / c.rho[i] + visc * dy;
    }
  }
  return s;
}

template <class Div, class Grad>
void force_loop(const PairList& pl, const Cloud& c, const ForceParams& fp, Evaluation& ev) {
  const Eigen::Index n = c.n_fluid;
  Array wx(n), wy(n);
#pragma omp parallel for schedule(static) if (n > parallel_min_rows)
  for (Eigen::Index i = 0; i < n; ++i) {
    const RowSums s = force_row<Div, Grad>(pl, c, fp, i);
    ev.rates.x[i] = c.u[i];
    ev.rates.y[i] = c.v[i];
    ev.rates.u[i] = -s.gx / c.rho[i] + s.ax + fp.fx;
    ev.rates.v[i] = -s.gy / c.rho[i] + s.ay + fp.fy;
    ev.rates.rho[i] = -c.rho[i] * s.div + s.drho;
    wx[i] = c.m[i] * s.wx;
    wy[i] = c.m[i] * s.wy;
  }
  // Serial reduction in index order: the same sum for every thread count.
  ev.wall_fx = -wx.sum();
  ev.wall_fy = -wy.sum();
}

void fill_block(const Scene& sc, const Block& b, std::vector<std::array<double, 2>>& pts) {
  const double dx = sc.dx;
  if (b.shape == Block::Shape::rectangle) {
    const long nx = std::lround((b.max[0] - b.min[0]) / dx),
               ny = std::lround((b.max[1] - b.min[1]) / dx);
    for (long j = 0; j < ny; ++j)
      for (long i = 0; i < nx; ++i)
        pts.push_back({b.min[0] + (double(i) + 0.5) * dx, b.min[1] + (double(j) + 0.5) * dx});
    return;
  }
  const long n = static_cast<long>(std::ceil(b.radius / dx));
  for (long j = -n; j < n; ++j)
    for (long i = -n; i < n; ++i) {
      const double x = (double(i) + 0.5) * dx, y = (double(j) + 0.5) * dx;
      if (x * x + y * y < b.radius * b.radius) pts.push_back({b.center[0] + x, b.center[1] + y});
    }
}

/// The linear standing-wave mode at its zero crossing (scene.hpp, Initial::standing_wave).
void standing_wave_velocity(const Scene& sc, double g, State& s, Eigen::Index i) {
  const Block& b = sc.blocks[0];
  const double L = b.max[0] - b.min[0], H = b.max[1] - b.min[1];
  const double k = sc.initial.mode * std::numbers::pi / L,
               omega = std::sqrt(g * k * std::tanh(k * H));
  const double x = s.x[i] - b.min[0], y = s.y[i] - b.min[1], c = sc.initial.amplitude * omega;
  s.u[i] = -c * std::sin(k * x) * std::cosh(k * y) / std::sinh(k * H);
  s.v[i] = c * std::cos(k * x) * std::sinh(k * y) / std::sinh(k * H);
}

}  // namespace

void initial_particles(const Scene& sc, State& s, Array& mass) {
  std::vector<std::array<double, 2>> pts;
  std::vector<double> top;
  for (const Block& b : sc.blocks) {
    fill_block(sc, b, pts);
    top.resize(pts.size(), b.shape == Block::Shape::disc ? b.center[1] + b.radius : b.max[1]);
  }
  const auto n = static_cast<Eigen::Index>(pts.size());
  s = State(n);
  mass.resize(n);
  const double g = std::hypot(sc.gravity[0], sc.gravity[1]);
  std::optional<LinearSway> sway;
  if (sc.initial.type == Initial::Type::forced_sway) {
    const Block& b = sc.blocks[0];
    sway.emplace(RectangularTank{b.max[0] - b.min[0], b.max[1] - b.min[1], g}, sc.tank.amplitude,
                 sc.tank.omega);
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    s.x[i] = pts[i][0];
    s.y[i] = pts[i][1];
    double p = 0;
    if (sc.initial.type == Initial::Type::hydrostatic ||
        sc.initial.type == Initial::Type::standing_wave ||
        sc.initial.type == Initial::Type::forced_sway)
      p = sc.eos.rho0 * g * (top[i] - s.y[i]);
    if (sc.initial.type == Initial::Type::standing_wave) standing_wave_velocity(sc, g, s, i);
    if (sway) {
      const auto uv = sway->velocity(s.x[i] - sc.blocks[0].min[0], s.y[i] - sc.blocks[0].min[1], 0);
      s.u[i] = uv[0];
      s.v[i] = uv[1];
    }
    if (sc.initial.type == Initial::Type::elliptical_drop) {
      // Incompressible solution at t = 0 (a = 1, dA/dt = 0): p = rho A^2 (R^2 - r^2) / 2.
      const Block& b = sc.blocks[0];
      const double x = s.x[i] - b.center[0], y = s.y[i] - b.center[1], A = sc.initial.A;
      s.u[i] = -A * x;
      s.v[i] = A * y;
      p = 0.5 * sc.eos.rho0 * A * A * (b.radius * b.radius - x * x - y * y);
    }
    s.rho[i] = sc.eos.density(p);
    mass[i] = s.rho[i] * sc.dx * sc.dx;
  }
}

Solver::Solver(const Scene& scene) : scene_(scene), kernel_(scene.kernel()) {
  support_ = std::visit([](const auto& k) { return k.support(); }, kernel_);
  initial_particles(scene_, state_, mass_);
}

Solver::Solver(const Scene& scene, State initial, Array mass)
    : scene_(scene), kernel_(scene.kernel()), state_(std::move(initial)), mass_(std::move(mass)) {
  support_ = std::visit([](const auto& k) { return k.support(); }, kernel_);
}

std::array<double, 2> Solver::body_force(double t) const {
  return {scene_.gravity[0] - scene_.tank.acceleration(t), scene_.gravity[1]};
}

Cloud Solver::make_cloud(const State& s, double t, PairList* pairs) const {
  Cloud c;
  c.n_fluid = s.size();
  c.resize(s.size());
  c.x = s.x;
  c.y = s.y;
  c.u = s.u;
  c.v = s.v;
  c.rho = s.rho;
  c.m = mass_;
  for (Eigen::Index i = 0; i < s.size(); ++i) {
    c.p[i] = scene_.eos.pressure(s.rho[i]);
    c.parent[i] = static_cast<int>(i);
  }
  c.V = c.m / c.rho;
  c.gamma.setOnes();
  const auto f = body_force(t);
  add_ghosts(scene_.walls, support_, f[0], f[1], scene_.eos, c);
  PairList local;
  PairList& pl = pairs ? *pairs : local;
  build_pairs(c, kernel_, pl);
  shepard_gamma(pl, c);
  return c;
}

Evaluation Solver::evaluate(const State& s, double t) const {
  const Cloud c = make_cloud(s, t, &workspace_);
  return forces(workspace_, c, t);
}

Evaluation Solver::forces(const PairList& pl, const Cloud& c, double t) const {
  const auto f = body_force(t);
  const ForceParams fp{scene_.h(), scene_.eos.c0, scene_.eos.rho0, scene_.alpha, scene_.delta,
                       f[0],       f[1]};
  Evaluation ev;
  ev.rates = Rates(c.n_fluid);
  ev.pairs = pl.pairs();
  std::visit(
      [&](const auto& d, const auto& g) {
        force_loop<std::decay_t<decltype(d)>, std::decay_t<decltype(g)>>(pl, c, fp, ev);
      },
      scene_.formulation.div, scene_.formulation.grad);
  return ev;
}

const Evaluation& Solver::current() {
  if (!cache_) {
    cache_ = evaluate(state_, t_);
    pair_interactions_ += cache_->pairs;
  }
  return *cache_;
}

double Solver::stable_dt() {
  const Evaluation& ev = current();
  const double vmax = std::sqrt((state_.u.square() + state_.v.square()).maxCoeff());
  const double amax = std::sqrt((ev.rates.u.square() + ev.rates.v.square()).maxCoeff());
  const double h = scene_.h();
  double dt = h / (scene_.eos.c0 + vmax);
  if (amax > 0) dt = std::min(dt, std::sqrt(h / amax));
  return scene_.cfl * dt;
}

void Solver::rk4(double dt) {
  const Rates k1 = current().rates;
  auto eval = [&](const State& s, double t) {
    Evaluation e = evaluate(s, t);
    pair_interactions_ += e.pairs;
    return std::move(e.rates);
  };
  const Rates k2 = eval(axpy(state_, 0.5 * dt, k1), t_ + 0.5 * dt);
  const Rates k3 = eval(axpy(state_, 0.5 * dt, k2), t_ + 0.5 * dt);
  const Rates k4 = eval(axpy(state_, dt, k3), t_ + dt);
  state_ = axpy(axpy(axpy(axpy(state_, dt / 6, k1), dt / 3, k2), dt / 3, k3), dt / 6, k4);
  cache_.reset();
}

// Staggered kick-drift-kick: the density is drifted with the half-step velocity, so that the
// acoustic pair (u, rho) is staggered like (momentum, position) in Stormer-Verlet:
//   u_{1/2} = u_n + dt/2 a(x_n, rho_n);  x_{n+1} = x_n + dt u_{1/2};
//   rho_{n+1} = rho_n + dt rho'(x_n, u_{1/2});  u_{n+1} = u_{1/2} + dt/2 a(x_{n+1}, rho_{n+1}).
// (Kicking rho together with u instead is unstable for acoustic waves.) Two evaluations a step.
void Solver::kick_drift_kick(double dt) {
  const Rates& k0 = current().rates;
  State s = state_;
  s.u += 0.5 * dt * k0.u;
  s.v += 0.5 * dt * k0.v;
  const Evaluation half = evaluate(s, t_ + 0.5 * dt);
  pair_interactions_ += half.pairs;
  s.rho += dt * half.rates.rho;
  s.x += dt * s.u;
  s.y += dt * s.v;
  Evaluation e = evaluate(s, t_ + dt);
  pair_interactions_ += e.pairs;
  s.u += 0.5 * dt * e.rates.u;
  s.v += 0.5 * dt * e.rates.v;
  state_ = std::move(s);
  // The end-of-step accelerations (at x_{n+1}, rho_{n+1}, viscosity with u_{1/2}) start the next.
  e.rates.x = state_.u;
  e.rates.y = state_.v;
  cache_ = std::move(e);
}

double Solver::step(double dt_max) {
  const double dt = std::min(stable_dt(), dt_max);
  if (scene_.integrator == Integrator::rk4)
    rk4(dt);
  else
    kick_drift_kick(dt);
  t_ += dt;
  ++steps_;
  return dt;
}

std::optional<std::string> Solver::failure() const {
  for (const Array* a : {&state_.x, &state_.y, &state_.u, &state_.v, &state_.rho}) {
    if (!a->allFinite()) {
      Eigen::Index i = 0;
      while (std::isfinite((*a)[i])) ++i;
      std::ostringstream os;
      os << "non-finite particle state (NaN or Inf) at particle " << i << ", t = " << t_;
      return os.str();
    }
  }
  Eigen::Index i = 0;
  const double dev = (state_.rho / scene_.eos.rho0 - 1.0).abs().maxCoeff(&i);
  if (dev > 0.5) {
    std::ostringstream os;
    os << "density blow-up: particle " << i << " has rho/rho0 = " << state_.rho[i] / scene_.eos.rho0
       << " at t = " << t_ << " (limit |rho/rho0 - 1| <= 0.5)";
    return os.str();
  }
  return std::nullopt;
}

Cloud Solver::cloud_now() const { return make_cloud(state_, t_, nullptr); }

Diagnostics Solver::diagnostics() {
  const State& s = state_;
  const Evaluation& ev = current();
  Diagnostics d;
  d.t = t_;
  const auto& g = scene_.gravity;
  for (Eigen::Index i = 0; i < s.size(); ++i) {
    const double m = mass_[i], u2 = s.u[i] * s.u[i] + s.v[i] * s.v[i];
    d.mass += m;
    d.px += m * s.u[i];
    d.py += m * s.v[i];
    d.angular += m * (s.x[i] * s.v[i] - s.y[i] * s.u[i]);
    d.kinetic += 0.5 * m * u2;
    d.potential -= m * (g[0] * s.x[i] + g[1] * s.y[i]);
    d.internal += m * scene_.eos.internal_energy(s.rho[i]);
    d.max_speed = std::max(d.max_speed, std::sqrt(u2));
  }
  d.wall_fx = ev.wall_fx;
  d.wall_fy = ev.wall_fy;
  if (s.size() > 0) {
    const double dx = scene_.dx;
    const double xl = scene_.walls.left ? *scene_.walls.left : s.x.minCoeff();
    const double xr = scene_.walls.right ? *scene_.walls.right : s.x.maxCoeff();
    double el = -std::numeric_limits<double>::infinity(), er = el;
    for (Eigen::Index i = 0; i < s.size(); ++i) {
      if (s.x[i] < xl + 1.5 * dx) el = std::max(el, s.y[i]);
      if (s.x[i] > xr - 1.5 * dx) er = std::max(er, s.y[i]);
    }
    // no fluid at a wall: the surface is at the bottom (zero depth)
    const double ground = (scene_.walls.bottom ? *scene_.walls.bottom : s.y.minCoeff()) - dx / 2;
    d.eta_left = std::max(el, ground) + dx / 2;
    d.eta_right = std::max(er, ground) + dx / 2;
    d.x_front = s.x.maxCoeff() + dx / 2;
  }
  if (!scene_.output.probes.empty()) {
    const Cloud c = cloud_now();
    for (const auto& pr : scene_.output.probes) {
      double num = 0, den = 0;
      for (Eigen::Index j = 0; j < c.size(); ++j) {
        const double w = std::visit(
            [&](const auto& k) { return k.W(std::hypot(pr[0] - c.x[j], pr[1] - c.y[j])); },
            kernel_);
        num += c.p[j] * w * c.V[j];
        den += w * c.V[j];
      }
      d.probe_p.push_back(den > 0 ? num / den : 0.0);
    }
  }
  return d;
}

}  // namespace fsq::sph
