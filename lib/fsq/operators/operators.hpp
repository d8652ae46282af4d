// The smoothed operators of Colagrossi, Antuono & Le Touzé (2009) (docs/conventions.md), as finite
// combinations of the moments of the truncated support, for polynomial fields.
//
// In local coordinates xi = x* - x a field is f(x + xi) = sum f_ij xi^i eta^j (Polynomial2::
// shifted), grad W = -W'(r)/r (xi, eta), and with mu = mu^dW, nu = the 1/Gamma(x*)-weighted mu and
// s^x, s^y the free-surface moments (support_moments.hpp; on a flat surface s^x = 0 and s^y_ij =
// d^j sigma_i, the chord moments):
//
//   int f* grad W dV*         = -sum f_ij (mu_{i+1,j}, mu_{i,j+1})               (volume part)
//   int_{dOmega*} f* W n* dS* = sum f_ij (s^x_ij, s^y_ij)                         (surface part)
//
// gradp:  std (17), surface, full = std + surface (15), B = std + p(x) gradGamma (31),
//         S = std / Gamma (37), C = std / Gamma + p(x) int gradW / Gamma(x*) (39),
//         D = int p* gradW / Gamma(x*) + p(x) gradGamma / Gamma (44)
// divu:   raw = int u*.gradW + int u*.n W (21), surface = int (u* - u).n W,
//         B = int (u* - u).gradW (29), full = B + surface (23), S = full / Gamma (38),
//         C = int (u* - u).gradW / Gamma(x*) (43), D = B / Gamma (44)
//
// Error estimates propagate the moments' estimates linearly (sum |c| e) plus the round-off of
// the combination (4 eps sum |c m|), and for quotients the first-order bound.
#pragma once

#include <array>
#include <cmath>
#include <limits>
#include <optional>

#include "fsq/fields/polynomial.hpp"
#include "fsq/moments/flat_moments.hpp"

namespace fsq {

struct ScalarEstimate {
  double value = 0.0, error = 0.0;
};
struct VectorEstimate {
  std::array<double, 2> value{0.0, 0.0};
  double error = 0.0;  ///< bound on the larger component error
};

/// sum c_k m_k with its propagated error sum |c_k| e_k, plus 4 eps sum |c_k m_k| for the rounding.
struct Accumulator {
  double value = 0.0, error = 0.0, magnitude = 0.0;
  void add(double c, double m, double e) {
    value += c * m;
    error += std::abs(c) * e;
    magnitude += std::abs(c * m);
  }
  double total_error() const {
    return error + 4 * std::numeric_limits<double>::epsilon() * magnitude;
  }
  ScalarEstimate estimate() const { return {value, total_error()}; }
};

/// a / g with the first-order error bound (and 2 eps of the quotient).
ScalarEstimate quotient(const ScalarEstimate& a, const ScalarEstimate& g);

/// The moments of one point (flat_moments.hpp or support_moments.hpp); tables a requested
/// quantity does not need may be null.
struct PointMoments {
  const MomentTable* W = nullptr;              ///< mu^W
  const MomentTable* dW = nullptr;             ///< mu^dW
  const MomentTable* surface_x = nullptr;      ///< int xi^i eta^j W n*_x dS* over the free surface
  const MomentTable* surface_y = nullptr;      ///< the same with n*_y
  const MomentTable* inverse_gamma = nullptr;  ///< nu, needed by C and D
};

ScalarEstimate gamma_value(const PointMoments& m);         // eq. (10)
VectorEstimate grad_gamma_volume(const PointMoments& m);   // eq. (16), volume
VectorEstimate grad_gamma_surface(const PointMoments& m);  // eq. (16), surface
ScalarEstimate smoothed_value(const PointMoments& m, const Polynomial2& f_local);  // eq. (9)

/// int f* grad W dV* (weighted by 1/Gamma(x*) when inverse_gamma), f in local coordinates.
VectorEstimate gradient_volume(const PointMoments& m, const Polynomial2& f_local,
                               bool inverse_gamma = false);
/// int_{dOmega* ∩ free surface} f* W n* dS*.
VectorEstimate gradient_surface(const PointMoments& m, const Polynomial2& f_local);

enum class GradientForm { full, std, surface, B, S, C, D };
enum class DivergenceForm { raw, full, surface, B, S, C, D };

/// One pressure-gradient form for p given in local coordinates (p_local = p.shifted(x)).
VectorEstimate pressure_gradient(GradientForm form, const PointMoments& m,
                                 const Polynomial2& p_local);
/// One velocity-divergence form for u = (u, v) given in local coordinates.
ScalarEstimate velocity_divergence(DivergenceForm form, const PointMoments& m,
                                   const Polynomial2& u_local, const Polynomial2& v_local);

}  // namespace fsq
