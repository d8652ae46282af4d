// Boost.Math tanh-sinh (double exponential; insensitive to the endpoint singularities of the
// strip integrals) nested over the Cartesian strips of Omega*. One integrator object per nesting
// level (building its abscissa tables is the expensive part, not counted per evaluation).
// Boost 1.74 returns the error estimate of the integral mapped to [-1, 1]: rescaled here.
#include <boost/math/quadrature/tanh_sinh.hpp>
#include <cmath>
#include <stdexcept>

#include "baselines.hpp"
#include "nested_strips.hpp"

namespace fsq::bench {
namespace {

struct Integrators {
  boost::math::quadrature::tanh_sinh<double> level[2] = {
      boost::math::quadrature::tanh_sinh<double>(15),
      boost::math::quadrature::tanh_sinh<double>(15)};
  int depth = 0;
};

OneDResult tanh_sinh(const std::function<double(double)>& f, double a, double b, double rel,
                     double) {
  static thread_local Integrators ts;
  OneDResult r;
  if (!(b > a)) return r;
  double l1 = 0.0;
  std::size_t levels = 0;
  auto& q = ts.level[ts.depth];
  ++ts.depth;
  try {
    r.value = q.integrate(f, a, b, rel, &r.error, &l1, &levels);
    r.error *= (b - a) / 2;
    r.ok = r.error <= rel * l1 || r.error == 0.0;
  } catch (const std::exception&) {  // Boost throws when the integrand is not finite
    r.ok = false;
  }
  --ts.depth;
  return r;
}

}  // namespace

MethodInfo boost_tanh_sinh_method() {
  return nested_strips_method("boost_tanh_sinh", "Boost tanh_sinh nested over Cartesian strips",
                              {1e-4, 1e-6, 1e-8, 1e-10, 1e-12, 1e-14}, tanh_sinh);
}

}  // namespace fsq::bench
