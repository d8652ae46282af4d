// The pieces of the 1/Gamma(x*)-weighted moments of the C and D forms (eqs. 39-44) that every
// geometry shares:
//
//   nu_ij = int_{Omega*} xi^i eta^j W'(r)/r / Gamma(x*) dA = mu^dW_ij + J_ij,
//   J_ij  = int xi^i eta^j W'(r)/r phi(x*) dA,  phi = 1/Gamma(x*) - 1 = (1 - Gamma)/Gamma,
//
// phi vanishing where x* is deeper than delta, so that J lives on the band within delta of the
// surface. Each geometry integrates the band its own way: flat_inverse_gamma_moments.hpp (the
// flat surface), disc_inverse_gamma_moments.hpp (a drop or a cavity),
// polygon_inverse_gamma_moments.hpp and wave_inverse_gamma_moments.hpp (polar about x, through
// detail/polar_band_moments.hpp); all assemble nu here.
#pragma once

#include <memory>
#include <span>
#include <vector>

#include "fsq/geometry/local_surface.hpp"
#include "fsq/moments/flat_moments.hpp"
#include "fsq/moments/gamma_table.hpp"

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
/// all the relative precision the integrand has: J's own L1 norm would be chased to the panel
/// limit.
std::vector<double> band_tolerances(std::span<const MomentIndex> comps, double rel_tol,
                                    double delta, double mu00, double shares, std::size_t extra);

/// Fills nu_ij = mu^dW_ij + J_ij for the listed (i, j) with the error: mu's, J's, Gamma(x*)'s
/// through phi, delta^{i+j} gamma_error (a bound on int_band |W'/r| |d phi|: for a table with
/// error e absolute and rho relative to 1 - Gamma, e K + rho L, K = int_band |W'/r| / Gamma*^2,
/// L = int_band |W'/r| phi (1 + phi); 0 where J's error holds it already), and 4 eps of the
/// magnitudes.
void assemble_inverse_gamma_moments(MomentTable& nu, const MomentTable& mu_dW,
                                    std::span<const MomentIndex> comps, std::span<const double> J,
                                    std::span<const double> J_error, double delta,
                                    double gamma_error);

/// The C and D forms' band of one scene's surface: its nu at each centre, from the surface seen
/// from there. Each surface's file gives one (inverse_gamma_band overloads): by the depth for the
/// flat surface and a disc, whose Gamma(x*) is a function of it (a table), by the polar band over
/// the view's loci for a polygon and a wave.
class InverseGammaBand {
 public:
  virtual ~InverseGammaBand() = default;
  /// nu_ij, i + j <= order, at the centre of `local`, given mu^dW there to that order.
  virtual InverseGammaMoments moments(const LocalSurface& local, const MomentTable& mu_dW,
                                      int order, double rel_tol) const = 0;
  /// The Gamma(depth) table of a surface whose Gamma(x*) is a function of the depth, or nullptr.
  virtual const GammaTable* table() const { return nullptr; }
};

/// The band of a scene's surface for this kernel (built once: a table where there is one).
std::unique_ptr<const InverseGammaBand> inverse_gamma_band(const AnyKernel& kernel,
                                                           const Surface& surface);

/// nu_ij, i + j <= order, at the centre of `local` by the polar band integral over the view's
/// loci (LocalSurface::band_loci; detail/polar_band_moments.hpp), Gamma(x*) at each radial node by
/// the cone decomposition: any surface whose view gives its loci (the wave's band; the polygon's
/// for the kernels without a closed form).
InverseGammaMoments polar_inverse_gamma_moments(const AnyKernel& kernel, const LocalSurface& local,
                                                const MomentTable& mu_dW, int order,
                                                double rel_tol = 1e-14);

/// A band whose nu is a function of the view alone (the polar band of a polygon or a wave).
using ViewBandFunction = InverseGammaMoments (*)(const AnyKernel&, const LocalSurface&,
                                                 const MomentTable&, int, double);
std::unique_ptr<const InverseGammaBand> polar_band(const AnyKernel& kernel, ViewBandFunction f);

}  // namespace fsq
