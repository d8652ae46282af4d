// Moments weighted by 1/Gamma(x*), for the symmetrised-Shepard forms C and D (eqs. 39-44):
//
//   nu_ij = int_{Omega*} xi^i eta^j W'(r)/r / Gamma(x*) dA = mu^dW_ij + J_ij,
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

#include "fsq/moments/flat_moments.hpp"
#include "fsq/moments/gamma_table.hpp"

#include <span>
#include <vector>

namespace fsq {

struct InverseGammaMoments {
  MomentTable nu;  ///< nu_ij for i + j <= order
  int evaluations = 0;
  bool converged = true;
};

/// The panel cap of each adaptive rule of a band integral (outer, angular and radial): a node
/// costs Gamma(x*) or a whole ray, and J is needed only to the accuracy of nu (band_tolerances),
/// which a rule meets long before; one that does not stops here and reports converged = false.
inline constexpr int kBandMaxPanels = 400;

/// An (i, j) of a moment table.
struct MomentIndex {
  int i, j;
};

/// The absolute tolerances of an adaptive rule for the band moments J: J is needed only to the
/// accuracy of nu = mu + J, rel_tol delta^{i+j} |mu_00|, here split into `shares` equal parts
/// (pieces, and whatever else the error passes through); `extra` further components (error
/// weights, whose estimates are added to them) get no limit. Where phi is small its rounding is
/// all the relative precision the integrand has: J's own L1 norm would be chased to the panel limit.
std::vector<double> band_tolerances(std::span<const MomentIndex> comps, double rel_tol, double delta,
                                    double mu00, double shares, std::size_t extra);

/// Fills nu_ij = mu^dW_ij + J_ij for the listed (i, j) with the error: mu's, J's, Gamma(x*)'s
/// through phi, delta^{i+j} gamma_error (a bound on int_band |W'/r| |d phi|: for a table with
/// error e absolute and rho relative to 1 - Gamma, e K + rho L, K = int_band |W'/r| / Gamma*^2,
/// L = int_band |W'/r| phi (1 + phi); 0 where J's error holds it already), and 4 eps of the
/// magnitudes.
void assemble_inverse_gamma_moments(MomentTable& nu, const MomentTable& mu_dW,
                                    std::span<const MomentIndex> comps, std::span<const double> J,
                                    std::span<const double> J_error, double delta, double gamma_error);

/// nu_ij given mu^dW (from flat_moments, at least to the same order) for a point at depth d;
/// the table must be the flat surface's (relative()).
InverseGammaMoments inverse_gamma_moments(const AnyKernel& kernel, const GammaTable& table,
                                          double depth, const MomentTable& mu_dW, int order,
                                          double rel_tol = 1e-14);

}  // namespace fsq
