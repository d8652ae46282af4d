// The band integral J_ij of the C and D forms in polar coordinates about x, on pieces split
// exactly where Gamma(x*) is not smooth: the part polygon_inverse_gamma_moments.cpp and
// wave_inverse_gamma_moments.cpp share, over the loci, crossings and events their surfaces give
// (LocalSurface::band_loci).
//
//   J_ij = int dtheta cos^i sin^j int_{ray in Omega*} r^{i+j} W'(r) phi(x + r e_theta) dr,
//   phi = 1/Gamma - 1 = (1 - Gamma) / Gamma,
//
// between consecutive angular events (the caller's: where a ray's crossings change) by adaptive
// G20-K41 after theta = alpha + (beta - alpha)(1 - cos u)/2, and along each ray between its cuts
// (the caller's crossings, plus 0, delta and the kernel's breakpoints) by the same rule and map; a
// radial piece whose midpoint is not in the band (outside the fluid, or farther than delta from
// the surface: phi = 0 there) is skipped.
//
// Error estimate: the angular rule's, plus the radial rules' estimates integrated over the angle
// as more components (|cos^i sin^j| <= 1), plus the Gamma evaluations' own estimates propagated
// through phi (|d phi| <= e / Gamma^2) against |W'|. J is taken to the accuracy nu = mu + J needs,
// rel_tol delta^{i+j} |mu_00| shared between the pieces (inverse_gamma_moments.hpp,
// band_tolerances).
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <utility>
#include <vector>

#include "fsq/geometry/local_surface.hpp"
#include "fsq/kernels/kernel.hpp"
#include "fsq/moments/inverse_gamma_moments.hpp"
#include "fsq/moments/support_moments.hpp"
#include "fsq/numerics/gauss_kronrod.hpp"

namespace fsq {

/// Gamma(x*) and 1 - Gamma(x*), each accurate relative to itself where it is the smaller (one
/// from the other where it is the larger), and a bound on their error: phi = (1 - Gamma)/Gamma
/// needs Gamma's own digits where x* sits in a thin wedge, and the complement's near the band's
/// deep edge.
struct GammaStar {
  double gamma = 1.0, complement = 0.0, error = 0.0;
  static GammaStar from_complement(double complement, double error) {
    return {1 - complement, complement, error};
  }
  static GammaStar from_gamma(double gamma, double error) { return {gamma, 1 - gamma, error}; }
};

/// What the polar band integral needs of a geometry.
struct PolarBand {
  /// the ray x + t e's crossings with the loci and the surface, t in (0, delta) (others ignored)
  std::function<void(Vec2 e, std::vector<double>& cuts)> crossings;
  /// whether a radial piece (given by its midpoint) lies in the band: in the fluid, within delta
  /// of the surface
  std::function<bool(Vec2 mid)> in_band;
  /// Gamma(x*), its complement and their error estimate
  std::function<GammaStar(Vec2 x_star)> gamma_star;
};

/// The radial integrals along one direction theta: radial[0..nr) the values int t^n W'(t) phi dt
/// over the ray's pieces in the band, [nr] the Gamma errors' weight, [nr + 1 ..) the radial
/// rules' error estimates.
template <RadialKernel K>
struct PolarRay {
  const K& k;
  Vec2 x;
  const PolarBand& band;
  std::size_t nr;
  double mu00, rel_tol;
  InverseGammaMoments& out;
  std::vector<double> radial = std::vector<double>(2 * nr + 1);
  std::vector<double> radial_abs_tol =
      std::vector<double>(nr + 1, std::numeric_limits<double>::infinity());

  void operator()(double theta) {
    constexpr double kPi = std::numbers::pi;
    const double delta = k.support();
    std::fill(radial.begin(), radial.end(), 0.0);
    const Vec2 e{std::cos(theta), std::sin(theta)};
    std::vector<double> cuts{0.0, delta};
    band.crossings(e, cuts);
    for (double r : k.breakpoints()) cuts.push_back(r);
    std::sort(cuts.begin(), cuts.end());
    // the ray's radial integrals, which the angle integrates over 2 pi, share its tolerance
    for (std::size_t n = 0; n < nr; ++n)
      radial_abs_tol[n] =
          rel_tol * std::pow(delta, double(n)) * mu00 / (2 * kPi * double(cuts.size()));
    for (std::size_t c = 0; c + 1 < cuts.size(); ++c) {
      const double alpha = cuts[c], beta = cuts[c + 1];
      if (!(beta > alpha)) continue;
      if (!band.in_band({x[0] + 0.5 * (alpha + beta) * e[0], x[1] + 0.5 * (alpha + beta) * e[1]}))
        continue;
      piece(e, alpha, beta);
    }
  }

  /// The radial piece [alpha, beta] of the ray x + t e, after t = alpha + (beta - alpha)(1 - cos
  /// u)/2.
  void piece(Vec2 e, double alpha, double beta) {
    constexpr double kPi = std::numbers::pi;
    auto integrand = [&](double u, double* f) {
      const double t = alpha + (beta - alpha) * 0.5 * (1 - std::cos(u));
      const double jac = 0.5 * (beta - alpha) * std::sin(u);
      const GammaStar g = band.gamma_star({x[0] + t * e[0], x[1] + t * e[1]});
      const double gamma = g.gamma, phi = g.complement / gamma, complement_error = g.error;
      const double w = jac * k.dW_over_r(t) * t;  // W'(t) dt
      double tn = 1.0;
      for (std::size_t n = 0; n < nr; ++n, tn *= t) f[n] = w * tn * phi;
      f[nr] = std::abs(w) * complement_error / (gamma * gamma);
    };
    const double range[] = {0.0, kPi};
    const VectorIntegral r = integrate_gauss_kronrod<41>(integrand, range, nr + 1, rel_tol,
                                                         kBandMaxPanels, radial_abs_tol);
    out.evaluations += r.evaluations;
    out.converged = out.converged && r.converged;
    for (std::size_t n = 0; n < nr; ++n) {
      radial[n] += r.value[n];
      radial[nr + 1 + n] += r.error[n];
    }
    radial[nr] += r.value[nr] + r.error[nr];
  }
};

/// Adds J's evaluations to out and assembles out.nu = mu^dW + J (order `order`) from the sorted
/// angular events (spanning 2 pi).
template <RadialKernel K>
void polar_band_moments(const K& k, Vec2 x, const std::vector<double>& events,
                        const PolarBand& band, const MomentTable& mu_dW, int order, double rel_tol,
                        InverseGammaMoments& out) {
  constexpr double kPi = std::numbers::pi;
  const double delta = k.support();
  std::vector<MomentIndex> comps;
  for (int i = 0; i <= order; ++i)
    for (int j = 0; i + j <= order; ++j) comps.push_back({i, j});
  const std::size_t nc = comps.size(), nr = std::size_t(order) + 1;
  const double mu00 = std::abs(mu_dW.value(0, 0));
  PolarRay<K> ray{k, x, band, nr, mu00, rel_tol, out};
  const std::vector<double>& radial = ray.radial;

  // angular components: the nc moments, the Gamma errors' weight, the nr radial errors
  const std::size_t na = nc + 1 + nr;
  std::vector<double> j_value(nc, 0.0), j_error(nc, 0.0), radial_error(nr, 0.0);
  double gamma_error_weight = 0.0;
  const std::vector<double> abs_tol =
      band_tolerances(comps, rel_tol, delta, mu00, double(events.size()), 1 + nr);
  for (std::size_t p = 0; p + 1 < events.size(); ++p) {
    const double alpha = events[p], beta = events[p + 1];
    if (!(beta > alpha)) continue;
    auto integrand = [&](double u, double* f) {
      const double theta = alpha + (beta - alpha) * 0.5 * (1 - std::cos(u));
      const double jac = 0.5 * (beta - alpha) * std::sin(u);
      ray(theta);
      const double c = std::cos(theta), s = std::sin(theta);
      for (std::size_t q = 0; q < nc; ++q)
        f[q] = jac * ipow(c, comps[q].i) * ipow(s, comps[q].j) *
               radial[std::size_t(comps[q].i + comps[q].j)];
      for (std::size_t n = 0; n <= nr; ++n) f[nc + n] = jac * radial[nr + n];
    };
    const double range[] = {0.0, kPi};
    const VectorIntegral r =
        integrate_gauss_kronrod<41>(integrand, range, na, rel_tol, kBandMaxPanels, abs_tol);
    out.converged = out.converged && r.converged;
    for (std::size_t q = 0; q < nc; ++q) {
      j_value[q] += r.value[q];
      j_error[q] += r.error[q];
    }
    gamma_error_weight += r.value[nc] + r.error[nc];
    for (std::size_t n = 0; n < nr; ++n)
      radial_error[n] += r.value[nc + 1 + n] + r.error[nc + 1 + n];
  }
  // the radial rules' errors, integrated over the angle (|cos^i sin^j| <= 1)
  for (std::size_t q = 0; q < nc; ++q)
    j_error[q] += radial_error[std::size_t(comps[q].i + comps[q].j)];
  assemble_inverse_gamma_moments(out.nu, mu_dW, comps, j_value, j_error, delta, gamma_error_weight);
}

/// Gamma(x*) at x + p by the cone decomposition (support_moments.hpp) to rel_tol, its
/// evaluations and convergence added to out: its estimate, propagated through phi, is what J's
/// error carries.
inline GammaStar cone_gamma_star(const AnyKernel& kernel, const LocalSurface& local, Vec2 p,
                                 double rel_tol, InverseGammaMoments& out) {
  const SupportMoments g = support_moments(kernel, local, p, MomentOrders{0, -1, -1}, rel_tol);
  out.evaluations += g.evaluations;
  out.converged = out.converged && g.converged;
  return GammaStar::from_gamma(g.W.value(0, 0), g.W.error(0, 0));
}

/// nu at the centre of `local` by the polar band integral over the surface's loci
/// (LocalSurface::band_loci), Gamma(x*) from gamma_star(p, out).
template <RadialKernel K, class GammaStarAt>
InverseGammaMoments polar_band_integral(const K& k, const LocalSurface& local,
                                        GammaStarAt gamma_star, const MomentTable& mu_dW, int order,
                                        double rel_tol) {
  InverseGammaMoments out;
  out.nu = MomentTable(order);
  std::vector<double> radii{k.support()};
  for (double r : k.breakpoints()) radii.push_back(r);
  const BandLoci loci = local.band_loci(radii);
  PolarBand band;
  band.crossings = loci.crossings;
  band.in_band = [&](Vec2 p) { return local.in_band(p); };
  band.gamma_star = [&](Vec2 p) { return gamma_star(p, out); };
  polar_band_moments(k, {0.0, 0.0}, loci.events, band, mu_dW, order, rel_tol, out);
  return out;
}

}  // namespace fsq
