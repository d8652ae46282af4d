#include "fsq/moments/polygon_inverse_gamma_moments.hpp"

#include <algorithm>
#include <boost/math/special_functions/owens_t.hpp>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <type_traits>
#include <utility>
#include <vector>

#include "fsq/moments/detail/polar_band_moments.hpp"
#include "fsq/moments/support_moments.hpp"

namespace fsq {
namespace {

constexpr double kPi = std::numbers::pi;

// 1 - Gamma(x*) inside a polygon for the Gaussian (B1), W = A (e^{-r^2/h^2} - E), E = e^{-b^2}, in
// closed form. The cone decomposition about x* (support_moments.hpp) gives 1 - Gamma = sum over the
// sides of int Rbar_0(rho) dtheta over the part of the side inside the support, Rbar_0(rho) =
// int_rho^delta r W dr = A [h^2/2 (e^{-rho^2/h^2} - E) - E (delta^2 - rho^2)/2]. On a side at
// signed distance c (x* on its fluid side: c > 0), with s along it from the foot of x* and
// phi = atan(s/|c|), rho = |c| sec phi and dtheta = sign(c) dphi, so that
//   int e^{-c^2 sec^2 phi / h^2} dphi = int e^{-(c/h)^2 (1 + a^2)} da / (1 + a^2) = 2 pi [T(sqrt2
//   |c|/h, a)]
// (Owen's T function, Boost) between a = s1/|c| and s2/|c|, and int sec^2 phi dphi = (s2 - s1)/|c|:
//   side = sign(c) A [pi h^2 dT - E/2 ((h^2 + delta^2) dphi - |c| (s2 - s1))].
// Owen's T runs in double (Boost's default promotes a double argument to long double, several
// times slower, and the T values are most of a polygon Gamma). Its error is then absolute: at
// most 7.2e-17 (0.33 eps) over 2e5 random (h, a), |a| from 1e-6 to 50 and h up to 3 sqrt2
// (against float128 Owen's T; the promoted one 1.4e-17), so the bound allows 2 eps absolute a
// T value.
// The error: a rounding bound, 16 eps times the terms' magnitudes plus the two T values' 2 eps
// each, times A pi h^2.
PolygonGammaComplement gaussian_polygon_complement(const GaussianKernel& k,
                                                   const std::vector<FrameSide>& sides, Vec2 p) {
  using OwensPolicy = boost::math::policies::policy<boost::math::policies::promote_double<false>>;
  constexpr double kEps = std::numeric_limits<double>::epsilon(), kOwensTAbs = 2 * kEps;
  const double h = k.h(), delta = k.support(), E = k.tail(), A = k.normalisation();
  const double hT = std::sqrt(2.0) / h;
  double sum = 0.0, magnitude = 0.0, owens = 0.0;
  for (const FrameSide& side : sides) {
    const double c =
        side.c_at(p);  // > 0: p on the left (the fluid side of a counter-clockwise side)
    const double ac = std::abs(c);
    if (!(ac < delta) || ac == 0.0) continue;
    const double half = std::sqrt((delta - ac) * (delta + ac));  // the chord's half length
    const double foot = side.s_at(p);                            // p's foot along the side
    const double s1 = std::max(side.s0 - foot, -half), s2 = std::min(side.s1 - foot, half);
    if (!(s2 > s1)) continue;
    const double a1 = s1 / ac, a2 = s2 / ac;
    const double dT = boost::math::owens_t(hT * ac, a2, OwensPolicy()) -
                      boost::math::owens_t(hT * ac, a1, OwensPolicy());
    const double dphi = std::atan(a2) - std::atan(a1);
    const double t1 = kPi * h * h * dT, t2 = 0.5 * E * (h * h + delta * delta) * dphi,
                 t3 = 0.5 * E * ac * (s2 - s1);
    sum += std::copysign(A * (t1 - t2 + t3), c);
    magnitude += A * (std::abs(t1) + std::abs(t2) + std::abs(t3));
    owens += A * kPi * h * h * 2 * kOwensTAbs;
  }
  return {sum, 16 * kEps * magnitude + owens, magnitude};
}

/// The sides within 2 delta of x, cut to the frame's reach (as the loci are): Gamma(x*) for an x*
/// in the support needs no others.
std::vector<FrameSide> sides_near(const PolygonFrame& frame, double delta) {
  std::vector<FrameSide> out;
  const double lim = frame.reach();
  for (const FrameSide& side : frame.sides()) {
    const double s0 = std::max(side.s0, -lim), s1 = std::min(side.s1, lim);
    if (!(s1 > s0)) continue;
    if (edge_foot(side.point(s0), side.point(s1), {0.0, 0.0}).distance <= 2 * delta)
      out.push_back(side);
  }
  return out;
}

/// Above this 1 - Gamma (Gamma below 0.2) the closed form loses more than two bits of Gamma.
constexpr double kClosedFormComplement = 0.8;

/// The polar band integral (polar_band_moments.hpp) with Gamma(x*) from the cone decomposition,
/// or for the Gaussian in closed form over the sides near x.
template <RadialKernel K>
InverseGammaMoments compute(const K& k, const AnyKernel& kernel, const LocalSurface& local,
                            const MomentTable& mu_dW, int order, double rel_tol) {
  if constexpr (std::is_same_v<K, GaussianKernel>) {
    const std::shared_ptr<const PolygonFrame> frame = local.locate({0.0, 0.0}).polygon;
    if (!frame) throw std::invalid_argument("polygon_inverse_gamma_moments: not a polygon");
    const std::vector<FrameSide> sides = sides_near(*frame, k.support());
    auto gamma_star = [&](Vec2 p, InverseGammaMoments& out) {
      const PolygonGammaComplement g = gaussian_polygon_complement(k, sides, p);
      // in a thin wedge or slab the closed form's 1 - Gamma nearly cancels the full disc: Gamma
      // from the cone decomposition's direct form keeps its own digits (phi ~ 1/Gamma)
      if (g.value > kClosedFormComplement) return cone_gamma_star(kernel, local, p, rel_tol, out);
      return GammaStar::from_complement(g.value, g.error);
    };
    return polar_band_integral(k, local, gamma_star, mu_dW, order, rel_tol);
  } else {
    auto gamma_star = [&](Vec2 p, InverseGammaMoments& out) {
      return cone_gamma_star(kernel, local, p, rel_tol, out);
    };
    return polar_band_integral(k, local, gamma_star, mu_dW, order, rel_tol);
  }
}

}  // namespace

PolygonGammaComplement polygon_gamma_complement(const GaussianKernel& kernel,
                                                const PolygonFrame& frame, Vec2 p) {
  return gaussian_polygon_complement(kernel, frame.sides(), p);
}

PolygonGammaComplement polygon_gamma_complement(const GaussianKernel& kernel,
                                                const PolygonSurface& polygon, Vec2 x) {
  return gaussian_polygon_complement(
      kernel, PolygonFrame(polygon.vertices, x, 2 * kernel.support()).sides(), {0.0, 0.0});
}

InverseGammaMoments polygon_inverse_gamma_moments(const AnyKernel& kernel,
                                                  const LocalSurface& local,
                                                  const MomentTable& mu_dW, int order,
                                                  double rel_tol) {
  return std::visit([&](const auto& k) { return compute(k, kernel, local, mu_dW, order, rel_tol); },
                    kernel);
}

InverseGammaMoments polygon_inverse_gamma_moments(const AnyKernel& kernel,
                                                  const PolygonSurface& polygon, Vec2 x,
                                                  const MomentTable& mu_dW, int order,
                                                  double rel_tol) {
  const Surface surface = polygon;
  const double delta = std::visit([](const auto& k) { return k.support(); }, kernel);
  return polygon_inverse_gamma_moments(kernel, *seen_from(surface, x, delta), mu_dW, order,
                                       rel_tol);
}

std::unique_ptr<const InverseGammaBand> inverse_gamma_band(const AnyKernel& kernel,
                                                           const PolygonSurface&) {
  return polar_band(kernel, &polygon_inverse_gamma_moments);
}

}  // namespace fsq
