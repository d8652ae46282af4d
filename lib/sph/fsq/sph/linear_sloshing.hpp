// Linear potential-flow sloshing in a rectangular tank, the reference for the standing-wave and
// sloshing validations of fsq-sph.
//
// Tank [0, L] x [0, H] (x from the left wall, y from the bottom), fluid at rest of depth H,
// gravity g, walls free-slip. Small motion: a potential phi with Laplace's equation, phi_x = 0 on
// the walls, phi_y = 0 on the bottom, and on y = H the linearised kinematic and dynamic
// conditions. Natural modes: eta = cos(k_n x) with
//   omega_n^2 = g k_n tanh(k_n H),  k_n = n pi / L                                     (1)
// (e.g. Lamb, Hydrodynamics, §257; Faltinsen & Timokha, Sloshing, 2009, ch. 4).
//
// Forced sway x_T(t) = X sin(omega t), solved in the tank frame (as fsq-sph does), where the fluid
// feels the body force -a_T(t) in x, a_T = x_T'' = -X omega^2 sin(omega t). Bernoulli in that
// frame gives on y = H:  phi_t + g eta + a_T (x - L/2) = 0 (the constant chosen so that the mean
// of eta stays 0), with eta_t = phi_y. Expand eta = sum_n A_n(t) cos(k_n x),
// phi = sum_n beta_n(t) cos(k_n x) cosh(k_n y) / cosh(k_n H), and project
//   x - L/2 = sum_{n odd} c_n cos(k_n x),  c_n = (2/L) int_0^L (x - L/2) cos(k_n x) dx
//           = -4 / (L k_n^2)  (n odd; 0 for n even).                                   (2)
// Kinematic: A_n' = k_n tanh(k_n H) beta_n; dynamic: beta_n' = -g A_n - c_n a_T. Hence each odd
// mode is a forced oscillator (even modes are not excited):
//   A_n'' + omega_n^2 A_n = kappa_n a_T(t),  kappa_n = -omega_n^2 c_n / g = 4 tanh(k_n H) / (L
//   k_n). (3)
// Steady state (the particular solution, no damping):
//   A_n(t) = Ahat_n sin(omega t),  Ahat_n = -kappa_n X omega^2 / (omega_n^2 - omega^2);    (4)
// from rest (A_n = A_n' = 0 at t = 0) the free oscillation is added:
//   A_n(t) = Ahat_n [sin(omega t) - (omega / omega_n) sin(omega_n t)].                  (5)
// Limit check, omega -> 0 at fixed a_T: A_n -> kappa_n a_T / omega_n^2 = 4 a_T / (g L k_n^2),
// whose sum is eta = -(a_T / g)(x - L/2): the surface tilts quasi-statically with slope -a_T/g
// (tests/sph/linear_sloshing.test.cpp checks this, eq. 2, and eq. 5 against a numerical
// integration of eq. 3).
//
// Horizontal force of the fluid on the walls (per unit span, density rho): momentum balance in the
// tank frame, F = -M a_T - dP/dt, with M = rho L H and P = rho int u dA = rho d/dt int x (H + eta)
// dx = -2 rho sum_{n odd} A_n' / k_n^2 (int_0^L x cos(k_n x) dx = -2 / k_n^2, n odd):
//   F(t) = -M a_T(t) + 2 rho sum_{n odd} A_n''(t) / k_n^2.                             (6)
//
// Sums: eq. 4 decays like 1/n^2; for eta the quasi-static part is summed in closed form (eq. 2)
// and only the remainder -X omega^4 kappa_n / (omega_n^2 (omega_n^2 - omega^2)) ~ 1/n^3 is
// summed over the modes (tail ~ 1/(2 modes^2): 2000 odd modes give eta to ~1e-7 relative); the
// free part of eq. 5 decays like 1/n^2.5 (tail ~ 1e-5 relative).
#pragma once

#include <array>
#include <vector>

namespace fsq::sph {

struct RectangularTank {
  double L = 1, H = 0.5, g = 9.81;

  double wavenumber(int n) const;  ///< k_n = n pi / L
  double omega(int n) const;       ///< eq. 1
};

/// The linear response of a rectangular tank to the sway x_T = X sin(omega t), eqs. 3-6.
class LinearSway {
 public:
  /// omega must differ from every omega_n (n odd).
  LinearSway(RectangularTank tank, double X, double omega, int modes = 2000);

  const RectangularTank& tank() const { return tank_; }
  double omega() const { return omega_; }
  /// Ahat_n of eq. 4 for the odd mode n = 2k + 1, k < modes.
  double modal_amplitude(int n) const;
  /// A_n(t) from rest, eq. 5 (odd n).
  double modal_from_rest(int n, double t) const;

  /// Steady state: eta(x, t) = eta_amplitude(x) sin(omega t), eq. 4.
  double eta_amplitude(double x) const;
  double eta(double x, double t) const;
  /// Steady vertical displacement of the fluid particle whose rest position is (x, y), y < H:
  /// zeta(x, y, t) = zeta_amplitude(x, y) sin(omega t), zeta = sum_n A_n cos(k_n x) sinh(k_n y) /
  /// sinh(k_n H) (zeta_t = phi_y); zeta(x, H) = eta(x). The series converges like
  /// exp(-k_n (H - y)): keep H - y >> L / (2 modes).
  double zeta_amplitude(double x, double y) const;
  /// From rest, eq. 5.
  double eta_from_rest(double x, double t) const;
  /// Horizontal force of the fluid on the walls per unit span, eq. 6, steady state:
  /// F(t) = force_amplitude(rho) sin(omega t).
  double force_amplitude(double rho) const;
  double force_from_rest(double rho, double t) const;
  /// Velocity (u, v) of the steady state at (x, y) and time t (y from the bottom, y < H):
  /// u = grad phi with beta_n = A_n' / (k_n tanh(k_n H)).
  std::array<double, 2> velocity(double x, double y, double t) const;

 private:
  RectangularTank tank_;
  double X_, omega_;
  std::vector<double> k_, omega_n_, kappa_, ahat_;  ///< per odd mode n = 2i + 1
};

}  // namespace fsq::sph
