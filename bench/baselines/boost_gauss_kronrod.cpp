// Boost.Math adaptive Gauss-Kronrod (G15-K31, bisection to depth 15) nested over the Cartesian
// strips of Omega*. Boost stops bisecting a piece when its error is below tol x |first estimate
// of the whole integral|: an integral that vanishes (the x component of gradGamma, odd in x* - x)
// then never converges and bisects to the full depth (2^15 pieces, seconds per evaluation). As a
// user would, we add an absolute floor: one G15-K31 pass first; if its error is already below the
// absolute tolerance that is the result, otherwise the relative tolerance handed to Boost is
// raised to abs / |first estimate| where that is larger.
#include <algorithm>
#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <cmath>

#include "baselines.hpp"
#include "nested_strips.hpp"

namespace fsq::bench {
namespace {

OneDResult gauss_kronrod(const std::function<double(double)>& f, double a, double b, double rel,
                         double abs) {
  OneDResult r;
  if (!(b > a)) return r;
  using GK = boost::math::quadrature::gauss_kronrod<double, 31>;
  double l1 = 0.0;
  const double first = GK::integrate(f, a, b, 0, rel, &r.error, &l1);
  if (r.error <= abs) {
    r.value = first;
    return r;
  }
  const double tol = std::max(rel, std::abs(first) > 0 ? abs / std::abs(first) : rel);
  r.value = GK::integrate(f, a, b, 15, tol, &r.error, &l1);
  r.ok = r.error <= std::max(rel * std::abs(r.value), abs);
  return r;
}

}  // namespace

MethodInfo boost_gauss_kronrod_method() {
  return nested_strips_method("boost_gauss_kronrod",
                              "Boost gauss_kronrod<31> nested over Cartesian strips",
                              {1e-4, 1e-6, 1e-8, 1e-10, 1e-12, 1e-14}, gauss_kronrod);
}

}  // namespace fsq::bench
