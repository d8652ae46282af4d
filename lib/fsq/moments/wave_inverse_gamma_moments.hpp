// The 1/Gamma(x*)-weighted moments of the C and D forms (eqs. 39-44) under a periodic wave
// y = A sin(k X + phase), fluid below: the curved counterpart of polygon_inverse_gamma_moments.hpp,
// whose polar-about-x method it follows:
//
//   nu_ij = mu^dW_ij + J_ij,  J_ij = int dtheta cos^i sin^j int_{ray in Omega*} r^{i+j} W'(r) phi
//   dr, phi = 1/Gamma(x*) - 1, x* = x + r e_theta, Gamma(x*) by the adaptive cone decomposition
//   (support_moments.hpp) at every radial node.
//
// Where the integrand is not smooth: where the circle of radius rho about x* (rho = delta or a
// kernel breakpoint) is tangent to the surface, x* on the offset curves c_rho; the view's loci
// (geometry/detail/wave_loci.hpp) cut each ray at its crossings of the surface and the offsets and
// split the angle where those crossings change. A piece outside the fluid or the band is skipped.
// Where two offsets of different radii cross (inside a swallowtail of the larger one, for a
// kernel with a breakpoint) the integrand keeps a kink of the (.)^{m + 3/2} kind; the adaptive
// rule bisects towards it, and its estimate |K41 - G20| there converges algebraically and remains
// an estimate, not a bound.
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

#include "fsq/geometry/local_surface.hpp"
#include "fsq/kernels/kernel.hpp"
#include "fsq/moments/inverse_gamma_moments.hpp"

namespace fsq {

/// nu_ij, i + j <= order, at the centre of the wave seen from it (in the fluid or on the
/// surface), given mu^dW there to that order (from support_moments). Needs steepness |A| k < 1.
InverseGammaMoments wave_inverse_gamma_moments(const AnyKernel& kernel, const LocalSurface& local,
                                               const MomentTable& mu_dW, int order,
                                               double rel_tol = 1e-14);

/// The same for a centre x under the wave.
InverseGammaMoments wave_inverse_gamma_moments(const AnyKernel& kernel, const WaveSurface& wave,
                                               Vec2 x, const MomentTable& mu_dW, int order,
                                               double rel_tol = 1e-14);

/// The wave's band for the oracle (inverse_gamma_moments.hpp).
std::unique_ptr<const InverseGammaBand> inverse_gamma_band(const AnyKernel& kernel,
                                                           const WaveSurface& wave);

}  // namespace fsq
