// The 1/Gamma(x*)-weighted moments of the C and D forms (eqs. 39-44) under a periodic wave
// y = A sin(k X + phase), fluid below: the curved counterpart of polygon_inverse_gamma_moments.hpp,
// whose polar-about-x method it follows:
//
//   nu_ij = mu^dW_ij + J_ij,  J_ij = int dtheta cos^i sin^j int_{ray in Omega*} r^{i+j} W'(r) phi
//   dr, phi = 1/Gamma(x*) - 1, x* = x + r e_theta, Gamma(x*) by the adaptive cone decomposition
//   (support_moments.hpp) at every radial node.
//
// Where the integrand is not smooth. Gamma(x*) is analytic except where the circle of radius rho
// about x* (rho = delta or a kernel breakpoint) is tangent to the surface: x* on the offset curve
// c_rho(X) = y(X) - rho n(X) (n the upward unit normal), c_rho' = (1, y') q, q = 1 + rho y''/w^3,
// w = sqrt(1 + y'^2). Where rho kappa > 1 (below a crest with rho > 1/(A k^2)) q changes sign: the
// offset has two cusps and a swallowtail that crosses itself on the crest's vertical (the sine is
// symmetric about it). For steepness A k < 1 the lower offsets stay in the fluid and the upper
// ones (y + rho n) in the air, so only the lower ones matter. The band where phi != 0 (distance to
// the surface below delta) is bounded by (part of) c_delta.
//   Along a ray the radial integral is split at its crossings of the surface and of the offsets,
// and at the kernel's breakpoint radii; a piece outside the fluid or the band is skipped.
//   In theta it is split at the directions where the ray's crossings change: of the points where
// a ray from x is tangent to the surface or an offset, of the cusps, of the swallowtails' crossing
// points, of the surface's and the offsets' intersections with the circles r = delta, r = r_k about
// x. Each is a root of a scalar function of X isolated by a Lipschitz bound on its derivative
// (bounds on y', y'', y''' of the sine): an interval whose end values exceed the bound times its
// length holds no root, so none is missed down to 1e-13 of the window (the bisection's floor).
//   Not split: where two offsets of different radii cross each other (only inside a
// swallowtail of the larger one: rho_1 < rho_2 with rho_2 A k^2 > 1; a kernel with a breakpoint,
// the cubic spline's r = h). There the integrand has a kink of the
// (.)^{m + 3/2} kind and the adaptive rule bisects towards it; its estimate |K41 - G20| then
// converges algebraically and remains an estimate, not a bound. The Gaussian has no breakpoints.
// Each piece is integrated by adaptive G20-K41 after t = alpha + (beta - alpha)(1 - cos u)/2.
//
// Error estimate (as the polygon's): the angular rule's, the radial rules' integrated over the
// angle, and the Gamma evaluations' estimates propagated through phi (|d phi| <= e / Gamma^2)
// integrated against |W'|, times delta^{i+j}; J to the accuracy nu = mu + J needs.
//
// Cost: every radial node is one adaptive Gamma(x*), so a point costs far more than under a flat
// surface or a disc (docs/performance.md). Sharp crests (delta A k^2 > 1, swallowtails below
// them) stay within that because the cone decomposition of Gamma(x*) isolates the wave's critical
// points of rho^2 with a bound on the third derivative (curve.cpp), instead of bisecting where the
// evolute passes near x*, and integrates the tails of a support that barely reaches a crest to
// the moment's accuracy, not their own (support_moments.cpp).
#pragma once

#include "fsq/geometry/surface.hpp"
#include "fsq/kernels/kernel.hpp"
#include "fsq/moments/inverse_gamma_moments.hpp"
#include "fsq/numerics/lipschitz_roots.hpp"

namespace fsq {

/// nu_ij, i + j <= order, for a centre x in the fluid under the wave (or on it), given mu^dW at x
/// to that order (from support_moments). Needs steepness |A| k < 1.
InverseGammaMoments wave_inverse_gamma_moments(const AnyKernel& kernel, const WaveSurface& wave,
                                               Vec2 x, const MomentTable& mu_dW, int order,
                                               double rel_tol = 1e-14);

}  // namespace fsq
