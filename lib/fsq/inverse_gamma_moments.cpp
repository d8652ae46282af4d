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
InverseGammaMoments compute(const K& k, const AnyKernel& kernel_any, const GammaTable& table,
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
  std::vector<MomentIndex> comps;
  for (int i = 0; i <= order; i += 2)
    for (int j = 0; i + j <= order; ++j) comps.push_back({i, j});

  std::vector<double> j_value(comps.size(), 0.0), j_error(comps.size(), 0.0);
  bool all_converged = true;
  // int_band |W'/r| / Gamma*^2 and int_band |W'/r| phi (1 + phi): the table error e + rho (1 - Gamma)
  // moves phi by (e + rho (1 - Gamma)) / Gamma^2 <= e (1 + phi)^2 + rho phi (1 + phi)
  double table_weight = 0.0, table_relative_weight = 0.0;
  // shared by the pieces; the two table weights are not chased
  const std::vector<double> abs_tol =
      band_tolerances(comps, rel_tol, delta, std::abs(mu_dW.value(0, 0)), double(cuts.size()), 2);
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
      // the table error's weights: |I_0| = int |W'/r| over the chord (W'/r <= 0), 1/Gamma^2 = (1 + phi)^2
      f[comps.size()] = jac * std::abs(id[0]) * (1 + phi) * (1 + phi);
      f[comps.size() + 1] = jac * std::abs(id[0]) * phi * (1 + phi);
    };
    const double range[] = {0.0, std::numbers::pi};
    // smooth on each piece after the substitution: the G20-K41 rule needs the fewest nodes
    const auto r = integrate_gauss_kronrod<41>(integrand, range, comps.size() + 2, rel_tol, 400, abs_tol);
    table_weight += r.value[comps.size()] + r.error[comps.size()];
    table_relative_weight += r.value[comps.size() + 1] + r.error[comps.size() + 1];
    // J is needed only to the accuracy of nu = mu + J: a band far thinner than the support (a
    // point near depth 2 delta) may stop at the panel limit on its own round-off and still be
    // well within that (judged below, once J is summed)
    all_converged = all_converged && r.converged;
    for (std::size_t q = 0; q < comps.size(); ++q) {
      j_value[q] += r.value[q];
      j_error[q] += r.error[q];
    }
  }
  bool within = true;
  for (std::size_t q = 0; q < comps.size(); ++q)
    within = within && j_error[q] <= rel_tol * std::pow(delta, comps[q].i + comps[q].j) *
                                         std::abs(mu_dW.value(0, 0));
  out.converged = out.converged && (all_converged || within);
  assemble_inverse_gamma_moments(out.nu, mu_dW, comps, j_value, j_error, delta,
                                 table.error() * table_weight + table.relative_error() * table_relative_weight);
  return out;
}

}  // namespace

std::vector<double> band_tolerances(std::span<const MomentIndex> comps, double rel_tol, double delta,
                                    double mu00, double shares, std::size_t extra) {
  std::vector<double> out(comps.size() + extra, std::numeric_limits<double>::infinity());
  for (std::size_t q = 0; q < comps.size(); ++q)
    out[q] = rel_tol * std::pow(delta, comps[q].i + comps[q].j) * mu00 / shares;
  return out;
}

void assemble_inverse_gamma_moments(MomentTable& nu, const MomentTable& mu_dW,
                                    std::span<const MomentIndex> comps, std::span<const double> J,
                                    std::span<const double> J_error, double delta, double gamma_error) {
  for (std::size_t q = 0; q < comps.size(); ++q) {
    const int i = comps[q].i, j = comps[q].j;
    const double mu = mu_dW.value(i, j);
    const double table_term = std::pow(delta, i + j) * gamma_error;
    nu.set(i, j, mu + J[q],
           mu_dW.error(i, j) + J_error[q] + table_term + 4 * kEps * (std::abs(mu) + std::abs(J[q])));
  }
}

InverseGammaMoments inverse_gamma_moments(const AnyKernel& kernel, const GammaTable& table,
                                          double depth, const MomentTable& mu_dW, int order,
                                          double rel_tol) {
  return std::visit(
      [&](const auto& k) { return compute(k, kernel, table, depth, mu_dW, order, rel_tol); }, kernel);
}

}  // namespace fsq
