#include "fsq/moments/wave_inverse_gamma_moments.hpp"

namespace fsq {

InverseGammaMoments wave_inverse_gamma_moments(const AnyKernel& kernel, const LocalSurface& local,
                                               const MomentTable& mu_dW, int order,
                                               double rel_tol) {
  return polar_inverse_gamma_moments(kernel, local, mu_dW, order, rel_tol);
}

InverseGammaMoments wave_inverse_gamma_moments(const AnyKernel& kernel, const WaveSurface& wave,
                                               Vec2 x, const MomentTable& mu_dW, int order,
                                               double rel_tol) {
  const Surface surface = wave;
  const double delta = std::visit([](const auto& k) { return k.support(); }, kernel);
  return wave_inverse_gamma_moments(kernel, *seen_from(surface, x, delta), mu_dW, order, rel_tol);
}

std::unique_ptr<const InverseGammaBand> inverse_gamma_band(const AnyKernel& kernel,
                                                           const WaveSurface&) {
  return polar_band(kernel, &wave_inverse_gamma_moments);
}

}  // namespace fsq
