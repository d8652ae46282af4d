// What the kernels' radial moments share: the fixed Gauss-Legendre rule, the span of the
// support where moments are taken from the gap to the edge, and the check of their parameters.
#pragma once

#include <boost/math/quadrature/gauss.hpp>
#include <cmath>
#include <stdexcept>
#include <string>

namespace fsq::detail {

/// The part of the support, from its edge, where the radial moments come from the gap
/// delta - r (exact there, where r itself would cancel against delta): at most its outer half,
/// nearer the centre the forms in r lose nothing.
inline constexpr double kEdgeFormSpan = 0.5;

/// Calls f(r, w) for the 20 Gauss-Legendre nodes r on [a, b] with weights w (exact for degree 39).
template <class F>
void for_each_gauss20_node(double a, double b, F&& f) {
  using Gauss20 = boost::math::quadrature::gauss<double, 20>;
  const double mid = 0.5 * (a + b), half = 0.5 * (b - a);
  const auto& x = Gauss20::abscissa();
  const auto& w = Gauss20::weights();
  for (std::size_t i = 0; i < x.size(); ++i) {
    f(mid - half * x[i], half * w[i]);
    f(mid + half * x[i], half * w[i]);
  }
}

inline void check_positive_finite(double v, const char* what) {
  if (!(std::isfinite(v) && v > 0)) {
    throw std::invalid_argument(std::string(what) + " must be positive and finite, got " +
                                std::to_string(v));
  }
}

}  // namespace fsq::detail
