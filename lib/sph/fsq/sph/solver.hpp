// The weakly compressible SPH solver: Euler equations with gravity and a tank body force,
//   du_i/dt = -G_i(p) / rho_i + f(t) + Pi_i,     drho_i/dt = -rho_i D_i(u) + delta_i,
//   dx_i/dt = u_i,   p_i = p(rho_i)  (Tait or linear),
// with (D, G) the chosen formulation pair of Table II, Pi_i Monaghan's artificial viscosity
// (Monaghan 1992, alpha term), delta_i the delta-SPH density diffusion (Molteni & Colagrossi
// 2009, with the hydrostatic part removed as Fourtakas et al. 2019), f = g - a_tank(t), free-slip
// walls by ghosts (walls.hpp). Integrators: classical RK4, or a staggered kick-drift-kick
// leapfrog ("symplectic", solver.cpp); both take dt = cfl min(h / (c0 + max|u|), sqrt(h / max|a|)).
// Leapfrog needs cfl <= about 0.4 with the default kernel (c0 dt k_max < 2); RK4 runs at 0.5.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "fsq/sph/neighbours.hpp"
#include "fsq/sph/scene.hpp"

namespace fsq::sph {

/// Integral quantities of the fluid at one time (all per unit depth).
struct Diagnostics {
  double t = 0, dt = 0;
  double mass = 0, px = 0, py = 0, angular = 0;     ///< sum m, sum m u, sum m (x v - y u)
  double kinetic = 0, potential = 0, internal = 0;  ///< sum m|u|^2/2, -sum m g.x, sum m e(rho)
  double wall_fx = 0, wall_fy = 0;                  ///< force of the fluid on the walls
  double max_speed = 0;
  /// Free-surface height at the left / right wall: the highest particle y + dx/2 among the
  /// particles within 1.5 dx of the wall (of the leftmost / rightmost particle if there is no
  /// such wall; the bottom if no particle is there); x_front: the rightmost particle x + dx/2
  /// (the dam-break front).
  double eta_left = 0, eta_right = 0, x_front = 0;
  std::vector<double> probe_p;  ///< Shepard-interpolated pressure at the scene's probes
  double energy() const { return kinetic + potential + internal; }
};

/// One right-hand-side evaluation: the rates and what the force loop measured on the way.
struct Evaluation {
  Rates rates;
  double wall_fx = 0, wall_fy = 0;
  std::int64_t pairs = 0;
};

class Solver {
 public:
  explicit Solver(const Scene& scene);
  /// Starts from a given state and particle masses (tests); the scene gives everything else.
  Solver(const Scene& scene, State initial, Array mass);

  const Scene& scene() const { return scene_; }
  const State& state() const { return state_; }
  const Array& mass() const { return mass_; }
  double time() const { return t_; }
  long steps() const { return steps_; }

  /// Advances one step of at most dt_max (so that output and end times are hit exactly).
  /// Returns the step taken.
  double step(double dt_max);
  /// The CFL step for the current state.
  double stable_dt();
  Diagnostics diagnostics();
  /// Why the run must stop (NaN, density blow-up), or nothing.
  std::optional<std::string> failure() const;
  /// Fluid plus ghosts with p, V, Gamma at the current state (for snapshots).
  Cloud cloud_now() const;
  /// The right-hand side at (s, t).
  Evaluation evaluate(const State& s, double t) const;
  std::int64_t pair_interactions() const { return pair_interactions_; }
  /// The force loop alone: rates and wall force from a built cloud and its pair list.
  Evaluation forces(const PairList& pairs, const Cloud& cloud, double t) const;

 private:
  Cloud make_cloud(const State& s, double t, PairList* pairs) const;
  std::array<double, 2> body_force(double t) const;
  const Evaluation& current();
  void rk4(double dt);
  void kick_drift_kick(double dt);

  Scene scene_;
  AnyKernel kernel_;
  double support_;
  State state_;
  Array mass_;
  double t_ = 0;
  long steps_ = 0;
  std::int64_t pair_interactions_ = 0;
  std::optional<Evaluation> cache_;  ///< rates at (state_, t_)
  mutable PairList workspace_;       ///< reused by evaluate()
};

/// Initial particles of a scene: square lattice of spacing dx in each block, mass rho dx^2.
void initial_particles(const Scene& scene, State& s, Array& mass);

}  // namespace fsq::sph
