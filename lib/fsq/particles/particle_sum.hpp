// Particle-summation values of the forms: the discrete counterparts of the oracle's
// integrals, at a particle or at any point, from particle positions, volumes and fields.
//
//   Gamma_i      = sum_j W_ij V_j                                   (discrete eq. 10)
//   gradGamma_i  = sum_j grad W_ij V_j                              (eq. 16, volume)
//   <p>_i        = sum_j p_j W_ij V_j                               (eq. 9)
//   grad p:  std, B, S, C, D = sum_j c_ij grad W_ij V_j with the pair coefficients c_ij of the
//            solver (lib/sph/fsq/sph/operators.hpp: GradStd ... GradD, eqs. 17, 31, 37, 39, 44)
//   div u:   B, C, D = sum_j w_ij (u_j - u_i) . grad W_ij V_j with the solver's weights
//            (DivB, DivC, DivD: eqs. 29, 43, 44)
// grad W_ij = grad_i W(x_i - x_j) = W'(r)/r (x_i - x_j). The sum runs over every particle within
// the support, the particle itself included when x is a particle (its W(0) V_i enters Gamma and
// <p>; its gradient term is zero). At a point that is not a particle, p_i and u_i are given.
//
// The forms that need the free-surface integral (grad full, div full and S) are not particle
// sums; crosscheck.hpp builds them from these volume parts and the oracle's surface part.
// Neighbours come from the solver's cell list (sph::CellList); the sums are streamed (no pair
// list is stored), so a lattice of 10^6 particles costs memory O(N) only.
#pragma once

#include <array>
#include <cstddef>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "fsq/kernels/kernel.hpp"
#include "fsq/operators/operators.hpp"
#include "fsq/oracle/scene.hpp"

namespace fsq {

using Vec2d = std::array<double, 2>;

/// The particles a sum reads (a snapshot's, or a lattice's).
struct ParticleField {
  std::vector<double> x, y, volume, p, u, v;
  std::size_t size() const { return x.size(); }
};

struct ParticleValues {
  double gamma = 0.0, p_mean = 0.0;
  Vec2d grad_gamma{};
  std::vector<std::pair<GradientForm, Vec2d>> gradp;    ///< std, B, S, C, D as requested
  std::vector<std::pair<DivergenceForm, double>> divu;  ///< B, C, D as requested
};

/// Whether a form is a particle sum here (std, B, S, C, D; div B, C, D).
bool is_particle_form(GradientForm f);
bool is_particle_form(DivergenceForm f);

class ParticleSummation {
 public:
  ParticleSummation(ParticleField particles, const AnyKernel& kernel);
  ~ParticleSummation();
  ParticleSummation(const ParticleSummation&) = delete;
  ParticleSummation& operator=(const ParticleSummation&) = delete;

  /// At particle i (p_i, u_i its own; self term included). Forms of the request that are not
  /// particle forms are left out.
  ParticleValues at_particle(std::size_t i, const Request& request) const;
  /// At a point that need not be a particle, with p and u there given.
  ParticleValues at_point(Vec2d x, double p, Vec2d u, const Request& request) const;
  /// Gamma_j at particle j (computed once, then kept): what the C and D forms read.
  double gamma_at(std::size_t j) const;
  const ParticleField& particles() const { return particles_; }

 private:
  struct Neighbours;
  ParticleField particles_;
  AnyKernel kernel_;
  std::unique_ptr<Neighbours> cells_;
  mutable std::vector<double> gamma_;  ///< NaN until computed
};

}  // namespace fsq
