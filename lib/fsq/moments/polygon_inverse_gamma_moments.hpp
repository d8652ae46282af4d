// The 1/Gamma(x*)-weighted moments of the C and D forms (eqs. 39-44) inside a polygon, whose
// Gamma(x*) depends on both coordinates of x* (near a corner) so that no table in the depth
// serves, unlike under the flat surface (flat_inverse_gamma_moments.hpp) or a disc
// (disc_inverse_gamma_moments.hpp):
//
//   nu_ij = mu^dW_ij + J_ij,  J_ij = int_{Omega*} xi^i eta^j W'(r)/r phi(x*) dA,  phi = 1/Gamma -
//   1,
//
// phi nonzero only in the band of the x* within delta of a side. In polar coordinates about x,
//
//   J_ij = int dtheta cos^i sin^j int_{ray in Omega*} r^{i+j} W'(r) phi(x + r e_theta) dr,
//
// with Gamma(x*) at every radial node: for the Gaussian in closed form, the cone decomposition
// about x* with each side's angular integral an Owen's T function (polygon_gamma_complement);
// for the other kernels by the adaptive cone decomposition (support_moments.hpp).
//
// Where the integrand is not smooth. Gamma(x*) is analytic except where the circle of radius
// rho about x* (rho = delta or a kernel breakpoint) is tangent to a side inside its extent or
// passes through a vertex: on the offset segments (each side moved inward by rho) and the
// circles of radius rho about the vertices, the "loci". Along a ray the radial integral is
// split at its crossings of the loci, of the sides (the ray leaves or re-enters the polygon)
// and of the kernel's breakpoint radii; a piece outside the band (every side farther than
// delta) is skipped (phi = 0). In theta, the radial integral stops being smooth where the
// ray's crossings change: directions of the vertices and of the offset segments' ends, of every
// intersection of two curves among sides, loci and the circles r = delta, r = r_k about x, of
// the tangents from x to the locus circles, and of any line through x. Between these events
// each angular and radial piece is integrated by adaptive G20-K41 (it needs fewer nodes than
// G10-K21 here) after t = alpha + (beta - alpha)(1 - cos u)/2, which makes the half-integer
// powers at both ends analytic.
//
// Error estimate: the angular rule's, plus the radial rules' estimates integrated over the
// angle as more components of the angular integral (|cos^i sin^j| <= 1), plus the Gamma
// evaluations' own estimates e propagated through phi (|d phi| <= e / Gamma^2), integrated the
// same way against |W'|, times delta^{i+j}. J is taken to the accuracy nu = mu + J needs,
// rel_tol delta^{i+j} |mu_00| (shared by the pieces): where phi is small, its rounding (from
// 1 - Gamma) is all the relative precision it has, and chasing J's own L1 norm would not end.
//
// Cost: every radial node is one Gamma(x*), in closed form for the Gaussian and adaptive for the
// others, so a point near a side or a corner costs far more than under a flat surface
// (docs/performance.md). An oracle, not a fast path.
#pragma once

#include <memory>
#include <utility>

#include "fsq/geometry/local_surface.hpp"
#include "fsq/kernels/kernel.hpp"
#include "fsq/moments/inverse_gamma_moments.hpp"

namespace fsq {

/// 1 - Gamma(x) for the Gaussian (B1) and x inside the polygon, in closed form (Owen's T function
/// per side within delta; see the .cpp): its value, a bound on its rounding error, and the sum of
/// the magnitudes of the sides' terms (which bounds each term: curved_gamma.cpp scales it by the
/// geometry's rounding). The C and D forms take Gamma(x*) from here (other kernels: from
/// support_moments).
struct PolygonGammaComplement {
  double value = 0.0, error = 0.0, magnitude = 0.0;
};
PolygonGammaComplement polygon_gamma_complement(const GaussianKernel& kernel,
                                                const PolygonSurface& polygon, Vec2 x);
/// The same at p, an offset from the frame's centre (polygon_frame.hpp; its sides within delta of
/// p must lie within its reach).
PolygonGammaComplement polygon_gamma_complement(const GaussianKernel& kernel,
                                                const PolygonFrame& frame, Vec2 p);

/// nu_ij, i + j <= order, at the centre of the polygon seen from it (in the fluid or on its
/// boundary), given mu^dW there to that order (from support_moments).
InverseGammaMoments polygon_inverse_gamma_moments(const AnyKernel& kernel,
                                                  const LocalSurface& local,
                                                  const MomentTable& mu_dW, int order,
                                                  double rel_tol = 1e-14);

/// The same for a centre x in the polygon.
InverseGammaMoments polygon_inverse_gamma_moments(const AnyKernel& kernel,
                                                  const PolygonSurface& polygon, Vec2 x,
                                                  const MomentTable& mu_dW, int order,
                                                  double rel_tol = 1e-14);

/// The polygon's band for the oracle (inverse_gamma_moments.hpp).
std::unique_ptr<const InverseGammaBand> inverse_gamma_band(const AnyKernel& kernel,
                                                           const PolygonSurface& polygon);

}  // namespace fsq
