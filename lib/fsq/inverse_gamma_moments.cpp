#include "fsq/inverse_gamma_moments.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "fsq/chord_moments.hpp"
#include "fsq/gauss_kronrod.hpp"

namespace fsq {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

template <RadialKernel K>
InverseGammaMoments compute(const K& k, const AnyKernel& kernel_any, const FlatGammaTable& table,
                            double d, const MomentTable& mu_dW, int order, double rel_tol) {
  InverseGammaMoments out;
  out.nu = MomentTable(order);
  const double delta = k.support();
  const double lo = std::max(d - delta, -delta), hi = std::min(d, delta);

  // Pieces in eta where phi(d - eta) or the chord moments stop being smooth.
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
  std::sort(cuts.begin(), cuts.end());

  // Components (i even, j): J_ij.
  struct Comp {
    int i, j;
  };
  std::vector<Comp> comps;
  for (int i = 0; i <= order; i += 2)
    for (int j = 0; i + j <= order; ++j) comps.push_back({i, j});

  std::vector<double> j_value(comps.size(), 0.0), j_error(comps.size(), 0.0);
  for (std::size_t p = 0; p + 1 < cuts.size(); ++p) {
    const double alpha = cuts[p], beta = cuts[p + 1];
    if (!(beta > alpha)) continue;
    auto integrand = [&](double s, double* f) {
      const double w = 0.5 * (1 - std::cos(s));
      const double eta = alpha + (beta - alpha) * w;
      const double jac = 0.5 * (beta - alpha) * std::sin(s);
      const double depth_star = d - eta;
      const double comp = table.complement(depth_star);
      const double phi = comp / (1.0 - comp);
      // c = sqrt(delta^2 - eta^2), accurate near both ends of the chord range
      const double c = std::sqrt(std::max((delta - eta) * (delta + eta), 0.0));
      double id[kMaxChordOrder + 1], e[kMaxChordOrder + 1];
      // inside the band integral, accuracy relative to the whole chord suffices
      out.evaluations += chord_moments_absolute(kernel_any, RadialWeight::gradient, eta, c, order, id, e);
      for (std::size_t q = 0; q < comps.size(); ++q)
        f[q] = jac * phi * ipow(eta, comps[q].j) * id[comps[q].i];
    };
    const double range[] = {0.0, std::numbers::pi};
    // smooth on each piece after the substitution: the G20-K41 rule needs the fewest nodes
    const auto r = integrate_gauss_kronrod<41>(integrand, range, comps.size(), rel_tol);
    out.converged = out.converged && r.converged;
    for (std::size_t q = 0; q < comps.size(); ++q) {
      j_value[q] += r.value[q];
      j_error[q] += r.error[q];
    }
  }
  for (std::size_t q = 0; q < comps.size(); ++q) {
    const int i = comps[q].i, j = comps[q].j;
    const double mu = mu_dW.value(i, j);
    // A table error e moves phi = (1 - G)/G by at most e/G^2 <= 4e (G >= 1/2); W' <= 0 for all
    // fsq kernels, so int |xi^i eta^j W'/r| over Omega* <= delta^{i+j} (-mu^dW_00).
    const double table_term = 4 * table.error() * std::pow(delta, i + j) * std::abs(mu_dW.value(0, 0));
    out.nu.set(i, j, mu + j_value[q],
               mu_dW.error(i, j) + j_error[q] + table_term +
                   4 * kEps * (std::abs(mu) + std::abs(j_value[q])));
  }
  return out;
}

}  // namespace

InverseGammaMoments inverse_gamma_moments(const AnyKernel& kernel, const FlatGammaTable& table,
                                          double depth, const MomentTable& mu_dW, int order,
                                          double rel_tol) {
  return std::visit(
      [&](const auto& k) { return compute(k, kernel, table, depth, mu_dW, order, rel_tol); }, kernel);
}

}  // namespace fsq
