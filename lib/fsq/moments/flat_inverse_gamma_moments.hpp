// The 1/Gamma(x*)-weighted moments nu_ij = mu^dW_ij + J_ij of the symmetrised-Shepard forms C
// and D (eqs. 39-44; inverse_gamma_moments.hpp) under the flat surface, at depth d:
//
//   J_ij  = int xi^i eta^j W'(r)/r phi(x*) dA,  phi = 1/Gamma(x*) - 1 = (1 - Gamma)/Gamma,
//
// phi is zero where x* is deeper than delta, so J lives on the band d - delta < eta <= d. Since
// phi depends on eta only, J_ij = int eta^j phi(d - eta) I_i(eta) d(eta) with the chord moments
// I_i of W'/r (chord_moments.hpp): a 1-D adaptive Gauss-Kronrod integral, split where phi or I_i
// is not smooth (eta = d - delta, the table's breakpoints, eta = +-r_k for kernel breakpoints r_k,
// and eta = 0 for the polynomial kernels, whose chord moments have a log term there), with
// eta = alpha + (beta - alpha)(1 - cos s)/2 on each piece, which makes the (.)^{k+3/2} behaviour
// of phi at eta = d - delta and the square root of c(eta) at eta = -delta analytic.
//
// The error estimate adds to the quadrature estimate the rounding of every node's values
// integrated over the rule (a weighted rule, gauss_kronrod.hpp): the chord moments' own bounds
// (with what the node's rounded eta does to them), and the table's relative bound rho at the
// node's depth, with its slope times the depth's rounding: 1 - Gamma's relative error moves phi
// by (1 + phi) times it. So a depth where 1 - Gamma is 1e-15 charges J with 1e-15 of rho, not
// with the table's largest absolute error, and each J_ij with its own |xi^i eta^j| weight.
#pragma once

#include "fsq/geometry/surface.hpp"
#include "fsq/moments/gamma_table.hpp"
#include "fsq/moments/inverse_gamma_moments.hpp"

namespace fsq {

/// nu_ij given mu^dW (from flat_moments, at least to the same order) for a point at depth d;
/// the table must be the flat surface's (relative()).
InverseGammaMoments inverse_gamma_moments(const AnyKernel& kernel, const GammaTable& table,
                                          double depth, const MomentTable& mu_dW, int order,
                                          double rel_tol = 1e-14);

/// The flat surface's band for the oracle (inverse_gamma_moments.hpp), with its table.
std::unique_ptr<const InverseGammaBand> inverse_gamma_band(const AnyKernel& kernel,
                                                           const FlatSurface& flat);

}  // namespace fsq
