#include "fsq/moments/inverse_gamma_moments.hpp"

#include <cmath>
#include <limits>
#include <span>
#include <vector>

#include "fsq/moments/detail/polar_band_moments.hpp"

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

namespace {

class ViewBand final : public InverseGammaBand {
 public:
  ViewBand(const AnyKernel& kernel, ViewBandFunction f) : kernel_(kernel), f_(f) {}
  InverseGammaMoments moments(const LocalSurface& local, const MomentTable& mu_dW, int order,
                              double rel_tol) const override {
    return f_(kernel_, local, mu_dW, order, rel_tol);
  }

 private:
  AnyKernel kernel_;
  ViewBandFunction f_;
};

}  // namespace

InverseGammaMoments polar_inverse_gamma_moments(const AnyKernel& kernel, const LocalSurface& local,
                                                const MomentTable& mu_dW, int order,
                                                double rel_tol) {
  return std::visit(
      [&](const auto& k) {
        auto gamma_star = [&](Vec2 p, InverseGammaMoments& out) {
          return cone_gamma_star(kernel, local, p, rel_tol, out);
        };
        return polar_band_integral(k, local, gamma_star, mu_dW, order, rel_tol);
      },
      kernel);
}

std::unique_ptr<const InverseGammaBand> polar_band(const AnyKernel& kernel, ViewBandFunction f) {
  return std::make_unique<const ViewBand>(kernel, f);
}

}  // namespace fsq
