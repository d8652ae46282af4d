// Particle storage (structure of arrays) for the 2-D SPH solver.
//
//   State   what the time integrator advances: positions, velocities, densities of the fluid;
//   Cloud   fluid followed by its wall ghosts, with the derived fields every operator reads
//           (pressure p, volume V = m / rho, Shepard sum Gamma).
#pragma once

#include <Eigen/Core>
#include <vector>

namespace fsq::sph {

using Array = Eigen::ArrayXd;

/// The integrated variables of the n fluid particles.
struct State {
  Array x, y, u, v, rho;

  explicit State(Eigen::Index n = 0)
      : x(Array::Zero(n)),
        y(Array::Zero(n)),
        u(Array::Zero(n)),
        v(Array::Zero(n)),
        rho(Array::Zero(n)) {}
  Eigen::Index size() const { return x.size(); }
};

/// Time derivatives of a State (dx/dt = u is stored too, so integrators treat all alike).
using Rates = State;

/// y + a * k, component-wise (the integrators' only operation).
inline State axpy(const State& y, double a, const Rates& k) {
  State r;
  r.x = y.x + a * k.x;
  r.y = y.y + a * k.y;
  r.u = y.u + a * k.u;
  r.v = y.v + a * k.v;
  r.rho = y.rho + a * k.rho;
  return r;
}

/// Fluid particles [0, n_fluid) followed by ghosts [n_fluid, size()).
struct Cloud {
  Array x, y, u, v, rho, p, m, V, gamma;
  /// For a ghost: the fluid particle it mirrors; for a fluid particle: itself.
  std::vector<int> parent;
  Eigen::Index n_fluid = 0;

  Eigen::Index size() const { return x.size(); }
  bool is_ghost(Eigen::Index j) const { return j >= n_fluid; }
  void resize(Eigen::Index n);
};

inline void Cloud::resize(Eigen::Index n) {
  for (Array* a : {&x, &y, &u, &v, &rho, &p, &m, &V, &gamma}) a->conservativeResize(n);
  parent.resize(static_cast<std::size_t>(n));
}

}  // namespace fsq::sph
