#include "fsq/moments/detail/curved_gamma.hpp"

#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "fsq/moments/disc_inverse_gamma_moments.hpp"
#include "fsq/moments/flat_moments.hpp"
#include "fsq/moments/polygon_inverse_gamma_moments.hpp"
#include "fsq/numerics/chebyshev_series.hpp"

namespace fsq {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

/// 1 - Gamma(d) on a disc, d in [0, delta), as a series in s = sqrt((delta - d)/delta): the
/// complement is odd and analytic in s for R >= delta (the region cut off near tangency grows as
/// (delta - d)^{3/2} times a series in delta - d, as the flat cap does), so the series converges
/// geometrically; where it does not by 512 terms (R just above delta), ok() is false.
class DiscGammaSeries {
 public:
  DiscGammaSeries(const GaussianKernel& k, const DiscSurface& disc)
      : h_(k.h()), b_(k.b()), delta_(k.support()), R_(disc.radius), inside_(disc.fluid_inside) {
    const AnyKernel kernel = k;
    series_ = ChebyshevSeries([&](double s, double* err) {
      const double d = delta_ * (1 - s * s);
      const auto [complement, error] = disc_gamma_complement(kernel, disc, d);
      *err = error;
      return complement;
    });
    if (series_.ok()) complement_max_ = series_(1.0);  // d = 0: the largest complement
  }
  bool matches(const GaussianKernel& k, const DiscSurface& disc) const {
    return k.h() == h_ && k.b() == b_ && k.support() == delta_ && disc.radius == R_ &&
           disc.fluid_inside == inside_;
  }
  /// No worse than the cone decomposition at rel_tol would promise at its worst: rel_tol times
  /// the largest L1 norm (the complement's, its integrand being positive), the kernel's rounding
  /// (the samples' own estimate carries the same (8 + 4 b^2) eps), and 4 eps of the full-disc
  /// value (1) and of the complement.
  bool serves(double rel_tol) const {
    return series_.ok() && series_.error() <= rel_tol * complement_max_ + series_.sample_error() +
                                                  4 * kEps * (1 + complement_max_);
  }
  double error() const { return series_.error(); }
  double at_depth(double d) const { return series_(std::sqrt((delta_ - d) / delta_)); }

 private:
  double h_, b_, delta_, R_;
  bool inside_;
  ChebyshevSeries series_;
  double complement_max_ = 0.0;
};

/// One cache per thread (no lock; every thread builds the same series from the same samples).
const DiscGammaSeries& disc_gamma_series(const GaussianKernel& k, const DiscSurface& disc) {
  static thread_local std::vector<std::unique_ptr<DiscGammaSeries>> cache;
  for (const auto& t : cache)
    if (t->matches(k, disc)) return *t;
  if (cache.size() >= 8) cache.erase(cache.begin());
  cache.push_back(std::make_unique<DiscGammaSeries>(k, disc));
  return *cache.back();
}

/// The full support's Gamma, 1 to rounding.
double full_disc_gamma(const GaussianKernel& k) {
  double full[1];
  k.radial_moments(RadialWeight::value, 0.0, k.support(), 0, full);
  return full_circle_trig_moment(0, 0) * full[0];
}

using GammaEstimate = std::optional<std::pair<double, double>>;

/// The surfaces without a fast path.
template <class AnySurface>
GammaEstimate gamma_of(const GaussianKernel&, const AnySurface&, const Location&, double) {
  return std::nullopt;
}

GammaEstimate gamma_of(const GaussianKernel& k, const DiscSurface& disc, const Location& where,
                       double rel_tol) {
  const double delta = k.support(), disc_value = full_disc_gamma(k);
  const double slope = 2 * delta * k.W(0.0);  // bounds |dGamma/dd|
  if (!(disc.radius >= delta)) return std::nullopt;
  const double d = where.distance;
  if (!(d < delta)) return std::pair{disc_value, 4 * kEps * disc_value};
  const DiscGammaSeries& series = disc_gamma_series(k, disc);
  if (!series.serves(rel_tol)) return std::nullopt;
  const double complement = series.at_depth(d);
  return std::pair{
      disc_value - complement,
      series.error() + 4 * kEps * (disc_value + std::abs(complement)) + 2 * kEps * d * slope};
}

GammaEstimate gamma_of(const GaussianKernel& k, const PolygonSurface&, const Location& where,
                       double) {
  if (!where.polygon) return std::nullopt;
  const double delta = k.support(), disc_value = full_disc_gamma(k);
  const auto [complement, error, magnitude] =
      polygon_gamma_complement(k, *where.polygon, {0.0, 0.0});
  // a point in a thin wedge or slab, where 1 - Gamma nearly cancels the full disc (Gamma < 0.2:
  // more than two bits lost): the cone decomposition's direct form keeps Gamma's own accuracy
  if (complement > 0.8 * disc_value) return std::nullopt;
  // magnitude: the sum of the sides' terms' magnitudes, which bounds each term. The frame's
  // offsets carry a few eps of the support (polygon_frame.hpp); a side's term scales near its
  // tangency like (delta - c)^{5/2}, so that this moves it by up to 4 (rounding / (delta - d))
  // of its size: the cone decomposition's geometry term (support_moments.cpp).
  const double geometry = 4 * kEps * delta;
  const double geometry_factor = 4 * geometry / std::max(delta - where.distance, geometry);
  return std::pair{disc_value - complement, error + 4 * kEps * (disc_value + std::abs(complement)) +
                                                geometry_factor * magnitude};
}

}  // namespace

std::optional<std::pair<double, double>> curved_gamma(const GaussianKernel& kernel,
                                                      const Surface& surface, const Location& where,
                                                      double rel_tol) {
  if (where.kind != Location::Kind::inside) return std::nullopt;
  return std::visit([&](const auto& s) { return gamma_of(kernel, s, where, rel_tol); }, surface);
}

}  // namespace fsq
