#include "fsq/moments/inverse_gamma_moments.hpp"

#include <cmath>
#include <limits>
#include <span>
#include <vector>

namespace fsq {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

}  // namespace

std::vector<double> band_tolerances(std::span<const MomentIndex> comps, double rel_tol,
                                    double delta, double mu00, double shares, std::size_t extra) {
  std::vector<double> out(comps.size() + extra, std::numeric_limits<double>::infinity());
  for (std::size_t q = 0; q < comps.size(); ++q)
    out[q] = rel_tol * std::pow(delta, comps[q].i + comps[q].j) * mu00 / shares;
  return out;
}

void assemble_inverse_gamma_moments(MomentTable& nu, const MomentTable& mu_dW,
                                    std::span<const MomentIndex> comps, std::span<const double> J,
                                    std::span<const double> J_error, double delta,
                                    double gamma_error) {
  for (std::size_t q = 0; q < comps.size(); ++q) {
    const int i = comps[q].i, j = comps[q].j;
    const double mu = mu_dW.value(i, j);
    const double table_term = std::pow(delta, i + j) * gamma_error;
    nu.set(
        i, j, mu + J[q],
        mu_dW.error(i, j) + J_error[q] + table_term + 4 * kEps * (std::abs(mu) + std::abs(J[q])));
  }
}

}  // namespace fsq
