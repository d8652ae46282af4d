#include "fsq/sph/elliptical_drop.hpp"

#include <array>
#include <boost/numeric/odeint.hpp>

namespace fsq::sph {

DropEllipse elliptical_drop(double A0, double t) {
  using S = std::array<double, 2>;  // (A, a)
  S s{A0, 1.0};
  if (t <= 0) return {s[0], s[1]};
  auto rhs = [](const S& y, S& dydt, double) {
    const double a4 = y[1] * y[1] * y[1] * y[1];
    dydt[0] = y[0] * y[0] * (a4 - 1) / (a4 + 1);
    dydt[1] = -y[1] * y[0];
  };
  namespace odeint = boost::numeric::odeint;
  auto stepper = odeint::make_controlled(1e-14, 1e-14, odeint::runge_kutta_dopri5<S>());
  odeint::integrate_adaptive(stepper, rhs, s, 0.0, t, t * 1e-3);
  return {s[0], s[1]};
}

}  // namespace fsq::sph
