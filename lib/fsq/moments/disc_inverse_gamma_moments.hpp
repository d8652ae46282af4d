// The 1/Gamma(x*)-weighted moments of the C and D forms (eqs. 39-44) near a disc (a drop or a
// cavity), the curved counterpart of flat_inverse_gamma_moments.hpp:
//
//   nu_ij = mu^dW_ij + J_ij,  J_ij = int_{Omega* in the band} xi^i eta^j W'(r)/r phi(x*) dA,
//   phi = 1/Gamma(x*) - 1,  (xi, eta) = x* - x,  r = |x* - x|.
//
// By symmetry Gamma(x*) depends only on s = |x* - c| (through the depth |R - s|), so phi is a
// function of s, tabulated once per scene (GammaTable), and nonzero only on the band of the
// depths below delta: R - delta < s < R for a drop, R < s < R + delta for a cavity. In polar
// coordinates about the centre, x* = c + s (cos psi, sin psi), psi = beta + theta with beta the
// direction of x - c:
//
//   J_ij = int_band phi(s) s M_ij(s) ds,  M_ij(s) = int_{|theta| < theta_m(s)} xi^i eta^j W'/r
//   dtheta,
//
// the arc of the circle of radius s inside the support, cos theta_m = (s^2 + D^2 - delta^2)/(2 s D)
// (D = |x - c|; the whole circle when s + D <= delta). M_ij(s) has square-root behaviour where the
// arc appears, closes or becomes a full circle (s = |D - delta|, D + delta, delta - D), and where
// the circle of a kernel breakpoint r_k does (s = |D - r_k|, D + r_k); phi is not smooth at the
// table's breakpoints (and like (delta - depth)^{k+3/2} at the band's inner edge). The outer
// integral is split at all of these and at s = D (where x* = x lies on the circle), each piece
// mapped by s = alpha + (beta - alpha)(1 - cos u)/2, which makes square roots at both ends
// analytic; the inner integral is adaptive Gauss-Kronrod over [0, theta_m] (theta and -theta
// together), split at the kernel breakpoints' angles. Both are taken in x's local frame (along
// x - c and across it), where the moments odd across vanish and the arc's two halves add without
// cancellation, and rotated to the global frame at the end (exact polynomial algebra; its
// rounding is in the estimate). J needs only the accuracy of nu = mu + J, rel_tol delta^{i+j}
// |mu_00|: the outer rule stops there instead of chasing J's own L1 norm where phi is small.
//
// Error estimate: the outer quadrature's, plus the inner quadratures' (their largest ratio to
// delta^{i+j} |M_00|, as W'/r <= 0, times delta^{i+j} |J_00|), plus the table's error bound (e
// absolute, rho relative to 1 - Gamma) propagated exactly: it moves phi by at most
// e (1 + phi)^2 + rho phi (1 + phi), whose integrals against |W'/r| over the band are two more
// components of the outer integral, times delta^{i+j}; plus 4 eps of the magnitudes.
//
// A disc smaller than the support (R < delta): phi is nonzero on the whole drop (0 <= s < R) or on
// R < s < R + delta, and Gamma(depth) has further non-smooth depths, where the circle of radius
// rho about x* (rho = delta or a kernel breakpoint) holds the whole drop (rho = 2R - D) or the
// whole cavity (rho = 2R + D): disc_gamma_breakpoints(). There omega(r) of disc_gamma_complement()
// becomes 2 pi (drop) or 0 (cavity) beyond r = 2R - D (D + 2R), split there; the table
// (disc_gamma_table()) takes those depths as extra breakpoints with the cosine map at both panel
// ends (gamma_table.hpp), and the outer integral below is split at them as at the flat ones. The
// support may then hold the whole drop (|x - c| + R <= delta): the circles s about c lie wholly in
// it (theta_m = pi).
#pragma once

#include "fsq/geometry/surface.hpp"
#include "fsq/moments/gamma_table.hpp"
#include "fsq/moments/inverse_gamma_moments.hpp"

namespace fsq {

/// 1 - Gamma at depth D in [0, delta] below a disc's surface (D <= R for a drop), by the radial
/// integral
///   1 - Gamma = int_D^delta r W(r) omega(r) dr,
/// omega(r) the angle of the circle of radius r about x that lies outside the fluid:
/// 4 asin sqrt(w/2), w = (r - D)(r - D + 2R)/(2 s r) for a drop (s = R - D), w = (r - D)(2R + D -
/// r)/ (2 s r) for a cavity (s = R + D), factored so that w is accurate as r -> D; r = D + (delta -
/// D) (1 - cos u)/2 makes the square root at r = D analytic. Returns {1 - Gamma, error estimate}:
/// the adaptive rule's, plus the kernel's rounding ((8 + 4 b^2) eps for the Gaussian) relative to
/// the value. This is the sampler of the disc's GammaTable: accurate relative to 1 - Gamma itself.
std::pair<double, double> disc_gamma_complement(const AnyKernel& kernel, const DiscSurface& disc,
                                                double depth);

/// Gamma itself at depth D in [0, R] in a drop, by the same radial integral over the angles inside
/// the drop (and 2 pi int_0^D r W dr for the circles wholly inside): accurate relative to Gamma,
/// where 1 - Gamma is near 1 (a drop much smaller than the support).
std::pair<double, double> disc_gamma_inside(const AnyKernel& kernel, const DiscSurface& disc,
                                            double depth);

/// The depths in (0, depth_end) where Gamma(depth) is not smooth besides the kernel's breakpoints:
/// empty for R >= delta; for R < delta those where x*'s circle of radius rho holds the whole disc.
std::vector<double> disc_gamma_breakpoints(const AnyKernel& kernel, const DiscSurface& disc);

/// The disc's Gamma(depth) table, sampled by disc_gamma_complement: for R >= delta the flat
/// breakpoints over [0, delta]; for R < delta also disc_gamma_breakpoints(), over [0, R] (drop) or
/// [0, delta] (cavity); a drop whose Gamma stays below 1/2 tabulates Gamma (disc_gamma_inside).
GammaTable disc_gamma_table(const AnyKernel& kernel, const DiscSurface& disc);

/// nu_ij, i + j <= order, for a centre x in the fluid of the disc, given mu^dW at x to that order
/// (from support_moments) and the disc's Gamma(depth) table.
InverseGammaMoments disc_inverse_gamma_moments(const AnyKernel& kernel, const GammaTable& table,
                                               const DiscSurface& disc, Vec2 x,
                                               const MomentTable& mu_dW, int order,
                                               double rel_tol = 1e-14);

/// The disc's band for the oracle (inverse_gamma_moments.hpp), with its table.
std::unique_ptr<const InverseGammaBand> inverse_gamma_band(const AnyKernel& kernel,
                                                           const DiscSurface& disc);

}  // namespace fsq
