// The incompressible elliptical drop of Monaghan (1994, J. Comput. Phys. 110, 399), the reference
// for fsq-sph's drop: a disc of radius R = 1 with u = (-A x, A y), zero pressure on its surface,
// stays an ellipse with semi-axes a (along x) and 1/a (along y), and
//   dA/dt = A^2 (a^4 - 1) / (a^4 + 1),   da/dt = -a A,   A(0) = A0, a(0) = 1.
// Its kinetic energy is conserved: A^2 (a^2 + 1/a^2) = 2 A0^2 (the check the tests use).
#pragma once

namespace fsq::sph {

struct DropEllipse {
  double A, a;  ///< strain rate (1/s) and x semi-axis (units of R)
};

/// Integrates the ODE to time t (Boost odeint, Dormand-Prince 5(4), tolerances 1e-14).
DropEllipse elliptical_drop(double A0, double t);

}  // namespace fsq::sph
