#include "fsq/moments/flat_inverse_gamma_moments.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <span>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include "fsq/moments/chord_moments.hpp"
#include "fsq/numerics/gauss_kronrod.hpp"

namespace fsq {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

/// The chord moments I_i of W'/r at one node of the band with a bound on each one's relative
/// error: the Gaussian's own (gaussian_chord_moments, given the node's errors in eta and c); the
/// polynomial kernels' closed-form estimate, plus eta's error times a bound on the chord's
/// logarithmic derivative in eta: 1/|eta| (the centre's log term of the cubic spline) and
/// 4 / (delta - |eta|) (W'/r vanishes to order 3 at most at the support edge).
template <RadialKernel K>
int band_chords(const K& k, const AnyKernel& kernel_any, double eta, double eta_error, int order,
                double* id, double* rel) {
  const double delta = k.support();
  const double gap = delta - std::abs(eta),
               c = std::sqrt(std::max((delta - eta) * (delta + eta), 0.0));
  if (!(c > 0)) {  // eta rounded onto the support circle: an empty chord
    for (int i = 0; i <= order; ++i) id[i] = rel[i] = 0.0;
    return 0;
  }
  if constexpr (std::is_same_v<K, GaussianKernel>) {
    // c from delta -+ eta, each moved by eta's error: half of their relative errors, and 1.5 ulps
    const double rel_c = 0.5 * (eta_error / gap + eta_error / (delta + std::abs(eta))) + 1.5 * kEps;
    double unused[kMaxChordOrder + 1];
    GaussianChordBounds bounds;
    gaussian_chord_moments(k, eta, c, -1, order, unused, id, &bounds, {eta_error, rel_c});
    for (int i = 0; i <= order; i += 2) rel[i] = bounds.dw[i / 2];
    return 1;
  } else {
    double e[kMaxChordOrder + 1];
    int n = chord_moments_absolute(kernel_any, RadialWeight::gradient, eta, c, order, id, e);
    // The closed form is a sum of monomials that cancel the more, the higher the kernel's degree
    // (W'/r of Wendland C6 at r = h: ~10^3 times its value); where its bound passes 1e-14 of
    // the chord, the adaptive rule on the kernel itself.
    bool cancels = false;
    for (int i = 0; i <= order; i += 2) cancels = cancels || e[i] > 1e-14 * std::abs(id[0]);
    if (cancels) n += polynomial_chord_adaptive(k, RadialWeight::gradient, eta, c, order, id, e);
    const double moved = eta_error * (1 / std::abs(eta) + 4 / gap);
    for (int i = 0; i <= order; i += 2)
      rel[i] = (id[i] != 0.0 ? e[i] / std::abs(id[i]) : 0.0) + moved;
    return n;
  }
}

/// The band's pieces in eta: where phi(d - eta) or the chord moments stop being smooth.
template <RadialKernel K>
std::vector<double> band_cuts(const K& k, const GammaTable& table, double d, double lo, double hi) {
  std::vector<double> cuts{lo, hi};
  auto add = [&](double eta) {
    if (eta > lo && eta < hi) cuts.push_back(eta);
  };
  for (double depth_break : table.breakpoints()) add(d - depth_break);
  for (double r : k.breakpoints()) {
    add(r);
    add(-r);
  }
  if (!std::is_same_v<K, GaussianKernel>) add(0.0);
  // A point just above depth delta: the chords' square root at eta = delta lies delta - hi above
  // the band's end, where phi(d - eta) is near 1: graded pieces, each at least a quarter of its
  // length from it, let the rule see it (one piece would, with an estimate |K - G| that misses it)
  const double gap = k.support() - hi;
  if (gap > 0 && gap < (hi - lo) / 16)
    for (double g = 4 * gap; g < (hi - lo) / 4; g *= 4) add(hi - g);
  std::sort(cuts.begin(), cuts.end());
  return cuts;
}

/// One node of the band's piece [alpha, beta] (eta = alpha + (beta - alpha)(1 - cos s)/2):
/// f_q = jac phi eta^j I_i and, after them, each one's relative bound r_q: the chord's; the
/// table's relative error rho and its slope times the error of the depth d - eta, both times
/// 1 + phi (phi = (1 - Gamma)/Gamma moves by 1 + phi times 1 - Gamma's relative error, to first
/// order: rho < 1e-13); phi's division and the products (3 + j ulps). Returns the chord
/// evaluations.
template <RadialKernel K>
int band_node(const K& k, const AnyKernel& kernel_any, const GammaTable& table, double d,
              double alpha, double beta, std::span<const MomentIndex> comps, double s, double* f) {
  const double w = 0.5 * (1 - std::cos(s));
  const double eta = alpha + (beta - alpha) * w;
  const double jac = 0.5 * (beta - alpha) * std::sin(s);
  // eta to 2 ulps of the piece's length (w by 1 - cos s) and half an ulp of itself
  const double eta_error = kEps * (2 * (beta - alpha) + 0.5 * std::abs(eta));
  const double depth_star = d - eta;
  double rho = 0.0, slope = 0.0;
  const double comp = table.complement(depth_star, &rho, &slope);
  const double phi = comp / (1.0 - comp);
  const double depth_error = eta_error + 0.5 * kEps * std::abs(depth_star);
  const double table_rel = comp > 0 ? (1 + phi) * (rho + slope * depth_error) : 0.0;
  double id[kMaxChordOrder + 1], rel[kMaxChordOrder + 1];
  const int evaluations = band_chords(k, kernel_any, eta, eta_error, comps.back().i, id, rel);
  const std::size_t m = comps.size();
  for (std::size_t q = 0; q < m; ++q) {
    f[q] = jac * phi * ipow(eta, comps[q].j) * id[comps[q].i];
    f[m + q] = rel[comps[q].i] + table_rel + (3 + comps[q].j) * kEps;
  }
  return evaluations;
}

/// J's sums over the pieces: values, quadrature estimates (which judge convergence), and those
/// with the rounding and table bounds.
struct BandSums {
  std::vector<double> value, quadrature, bound;
  explicit BandSums(std::size_t m) : value(m), quadrature(m), bound(m) {}
};

template <RadialKernel K>
InverseGammaMoments compute(const K& k, const AnyKernel& kernel_any, const GammaTable& table,
                            double d, const MomentTable& mu_dW, int order, double rel_tol) {
  if (!table.relative())
    throw std::logic_error("inverse_gamma_moments: the flat band needs a relative table");
  InverseGammaMoments out;
  out.nu = MomentTable(order);
  const double delta = k.support();
  const double lo = std::max(d - delta, -delta), hi = std::min(d, delta);
  const std::vector<double> cuts = band_cuts(k, table, d, lo, hi);

  // Components (i even, j): J_ij.
  std::vector<MomentIndex> comps;
  for (int i = 0; i <= order; i += 2)
    for (int j = 0; i + j <= order; ++j) comps.push_back({i, j});
  const std::size_t m = comps.size();
  BandSums sums(m);
  bool all_converged = true;
  const std::vector<double> abs_tol =
      band_tolerances(comps, rel_tol, delta, std::abs(mu_dW.value(0, 0)), double(cuts.size()), 0);
  for (std::size_t p = 0; p + 1 < cuts.size(); ++p) {
    const double alpha = cuts[p], beta = cuts[p + 1];
    if (!(beta > alpha)) continue;
    auto integrand = [&](double s, double* f) {
      out.evaluations += band_node(k, kernel_any, table, d, alpha, beta, comps, s, f);
    };
    const double range[] = {0.0, std::numbers::pi};
    // smooth on each piece after the substitution: the G20-K41 rule needs the fewest nodes
    const auto r =
        integrate_gauss_kronrod<41, true>(integrand, range, m, rel_tol, kBandMaxPanels, abs_tol);
    // J is needed only to the accuracy of nu = mu + J: a band far thinner than the support (a
    // point near depth 2 delta) may stop at the panel limit on its own round-off and still be
    // well within that (judged below, once J is summed)
    all_converged = all_converged && r.converged;
    for (std::size_t q = 0; q < m; ++q) {
      sums.value[q] += r.value[q];
      sums.quadrature[q] += r.error[q];
      sums.bound[q] += r.error[q] + r.weighted_l1[q];
    }
  }
  bool within = true;
  for (std::size_t q = 0; q < m; ++q) {
    within = within && sums.quadrature[q] <= rel_tol * std::pow(delta, comps[q].i + comps[q].j) *
                                                 std::abs(mu_dW.value(0, 0));
  }
  out.converged = out.converged && (all_converged || within);
  // the table's error is in J's bound, node by node
  assemble_inverse_gamma_moments(out.nu, mu_dW, comps, sums.value, sums.bound, delta, 0.0);
  return out;
}

}  // namespace

InverseGammaMoments inverse_gamma_moments(const AnyKernel& kernel, const GammaTable& table,
                                          double depth, const MomentTable& mu_dW, int order,
                                          double rel_tol) {
  return std::visit(
      [&](const auto& k) { return compute(k, kernel, table, depth, mu_dW, order, rel_tol); },
      kernel);
}

namespace {

/// The flat surface's band: by the depth -y of the centre, over the scene's Gamma(depth) table.
class FlatBand final : public InverseGammaBand {
 public:
  explicit FlatBand(const AnyKernel& kernel) : kernel_(kernel), table_(kernel) {}
  InverseGammaMoments moments(const LocalSurface& local, const MomentTable& mu_dW, int order,
                              double rel_tol) const override {
    return inverse_gamma_moments(kernel_, table_, -local.centre()[1], mu_dW, order, rel_tol);
  }
  const GammaTable* table() const override { return &table_; }

 private:
  AnyKernel kernel_;
  GammaTable table_;
};

}  // namespace

std::unique_ptr<const InverseGammaBand> inverse_gamma_band(const AnyKernel& kernel,
                                                           const FlatSurface&) {
  return std::make_unique<const FlatBand>(kernel);
}

}  // namespace fsq
