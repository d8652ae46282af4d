// Moments of a radial kernel over the truncated support Omega_* = B_delta(x) ∩ Omega for any
// free surface of surface.hpp, in local coordinates xi = x* - x, eta = y* - y:
//
//   mu^W_ij  = int_{Omega*} xi^i eta^j W(r) dA,      mu^dW_ij = int_{Omega*} xi^i eta^j W'(r)/r dA,
//   s^x_ij, s^y_ij = int_{dOmega_F ∩ B_delta} xi^i eta^j W(r) n*_{x,y} dS*   (the free-surface part
//                    of d Omega*; W = 0 on the support circle, docs/conventions.md).
//
// Method: the cone decomposition from the kernel centre (docs/method.md). With R_n(rho) =
// int_0^rho r^{n+1} K dr (K = W or W'/r) and n = i + j, every boundary piece of Omega* gives
// int cos^i sin^j R_n(rho(t)) dtheta(t); the support-circle arcs give R_n(delta) times an angular
// integral. Writing R_n(rho) = R_n(delta) - Rbar_n(rho), Rbar_n(rho) = int_rho^delta r^{n+1} K dr,
// the arcs and the R_n(delta) parts of the pieces add up to R_n(delta) times the whole angular
// integral of d Omega* around x, which is the full circle when x is inside the fluid (winding
// number 1), and the sector of directions into the fluid when x is on the surface:
//
//   mu_ij = R_n(delta) A_ij - sum_pieces orientation int cos^i sin^j Rbar_n(rho(t)) theta'(t) dt,
//   theta'(t) = det(v, gamma') / rho^2.                                                   (*)
//
// Only the free-surface pieces inside the disc are integrated, where Rbar_n vanishes at the
// ends (rho = delta): the support barely touching the surface gives a small, accurately
// integrated correction to the full-disc value (the cancellation of docs/method.md avoided).
// Each piece is split at its crossings of the support circle and of the kernel's break radii,
// at its points nearest x (where, for a centre close to the surface, t - t_min = w sinh(u)
// turns theta's peak of width w into a smooth bump; a straight side whose foot is farther is
// integrated in its angle, t - t_min = c tan(u), unsplit), and integrated by the vector adaptive
// Gauss-Kronrod rule (gauss_kronrod.hpp).
//
// Gamma alone (orders {0, -1, -1}) for the Gaussian inside a disc or a polygon: the series or
// closed form of curved_gamma.hpp instead of the quadrature.
//
// A centre closer to the surface than double precision resolves (surface.hpp, locate) is taken
// on the surface; its distance times a bound on the moments' gradient is added to the estimates.
#pragma once

#include <memory>

#include "fsq/geometry/local_surface.hpp"
#include "fsq/kernels/kernel.hpp"
#include "fsq/moments/flat_moments.hpp"

namespace fsq {

/// What to compute: the highest total degree of each table (-1: none).
struct MomentOrders {
  int W = 0;
  int dW = 1;
  int surface = -1;
};

struct SupportMoments {
  Location location;
  MomentTable W, dW, surface_x, surface_y;
  int evaluations = 0;
  bool converged = true;
};

/// Moments at centre x (inside the fluid or on its surface), each to relative accuracy rel_tol
/// of its L1 norm. Throws std::domain_error when x is outside the fluid.
SupportMoments support_moments(const AnyKernel& kernel, const Surface& surface, Vec2 x,
                               MomentOrders orders, double rel_tol = 1e-14);

/// The same at x + p for the surface seen from x (local_surface.hpp), made for this kernel's
/// support: the centre itself (p = 0), or the x* of the C and D forms' band near it. The Gamma
/// fast paths serve the centre only.
SupportMoments support_moments(const AnyKernel& kernel, const LocalSurface& local, Vec2 p,
                               MomentOrders orders, double rel_tol = 1e-14);

/// int cos^i(t) sin^j(t) dt over the directions counter-clockwise from the unit vector `from`
/// through the angle alpha to the unit vector `to`, for all i + j <= n (exact recurrences, or a
/// Gauss rule for a thin sector), with a bound on each value's rounding error.
MomentTable sector_trig_moments(int n, Vec2 from, Vec2 to, double alpha);

}  // namespace fsq
