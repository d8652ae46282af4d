// The one visit of the surface for the C and D forms' band: each surface's file gives its band.
#include "fsq/moments/disc_inverse_gamma_moments.hpp"
#include "fsq/moments/flat_inverse_gamma_moments.hpp"
#include "fsq/moments/polygon_inverse_gamma_moments.hpp"
#include "fsq/moments/wave_inverse_gamma_moments.hpp"

namespace fsq {

std::unique_ptr<const InverseGammaBand> inverse_gamma_band(const AnyKernel& kernel,
                                                           const Surface& surface) {
  return std::visit([&](const auto& s) { return inverse_gamma_band(kernel, s); }, surface);
}

}  // namespace fsq
