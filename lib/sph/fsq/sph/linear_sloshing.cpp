#include "fsq/sph/linear_sloshing.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace fsq::sph {
namespace {

/// cosh(k y) / cosh(k H) and sinh(k y) / cosh(k H) for 0 <= y <= H without overflow.
std::array<double, 2> depth_factors(double k, double y, double H) {
  const double decay = std::exp(k * (y - H)), e2y = std::exp(-2 * k * y),
               e2H = std::exp(-2 * k * H);
  return {decay * (1 + e2y) / (1 + e2H), decay * (1 - e2y) / (1 + e2H)};
}

}  // namespace

double RectangularTank::wavenumber(int n) const { return n * std::numbers::pi / L; }

double RectangularTank::omega(int n) const {
  const double k = wavenumber(n);
  return std::sqrt(g * k * std::tanh(k * H));
}

LinearSway::LinearSway(RectangularTank tank, double X, double omega, int modes)
    : tank_(tank), X_(X), omega_(omega) {
  for (int i = 0; i < modes; ++i) {
    const int n = 2 * i + 1;
    const double k = tank_.wavenumber(n), wn = tank_.omega(n);
    if (std::abs(wn - omega) < 1e-9 * wn)
      throw std::invalid_argument("LinearSway: forcing at a natural frequency (no steady state)");
    const double kappa = 4 * std::tanh(k * tank_.H) / (tank_.L * k);  // eq. 3
    k_.push_back(k);
    omega_n_.push_back(wn);
    kappa_.push_back(kappa);
    ahat_.push_back(-kappa * X * omega * omega / (wn * wn - omega * omega));  // eq. 4
  }
}

double LinearSway::modal_amplitude(int n) const {
  return ahat_.at(static_cast<std::size_t>(n / 2));
}

double LinearSway::modal_from_rest(int n, double t) const {
  const double wn = omega_n_.at(static_cast<std::size_t>(n / 2));
  return modal_amplitude(n) * (std::sin(omega_ * t) - omega_ / wn * std::sin(wn * t));
}

double LinearSway::eta_amplitude(double x) const {
  // Quasi-static part in closed form (eq. 2): sum_n -kappa_n X w^2 / w_n^2 cos(k_n x)
  // = X w^2 (x - L/2) / g; the remainder ~ 1/n^3.
  const double w2 = omega_ * omega_;
  double sum = X_ * w2 * (x - tank_.L / 2) / tank_.g;
  for (std::size_t i = 0; i < k_.size(); ++i) {
    const double wn2 = omega_n_[i] * omega_n_[i];
    sum += -kappa_[i] * X_ * w2 * w2 / (wn2 * (wn2 - w2)) * std::cos(k_[i] * x);
  }
  return sum;
}

double LinearSway::zeta_amplitude(double x, double y) const {
  double sum = 0;
  for (std::size_t i = 0; i < k_.size(); ++i) {
    const auto [ch, sh] = depth_factors(k_[i], y, tank_.H);
    sum += ahat_[i] * std::cos(k_[i] * x) * sh / std::tanh(k_[i] * tank_.H);  // sinh/sinh
  }
  return sum;
}

double LinearSway::eta(double x, double t) const { return eta_amplitude(x) * std::sin(omega_ * t); }

double LinearSway::eta_from_rest(double x, double t) const {
  double free = 0;  // eq. 5: the free part, ~ 1/n^2.5
  for (std::size_t i = 0; i < k_.size(); ++i)
    free += ahat_[i] * omega_ / omega_n_[i] * std::sin(omega_n_[i] * t) * std::cos(k_[i] * x);
  return eta(x, t) - free;
}

double LinearSway::force_amplitude(double rho) const {
  // eq. 6 with A_n'' = -w^2 Ahat_n sin(w t) and -M a_T = rho L H X w^2 sin(w t).
  double s = 0;
  for (std::size_t i = 0; i < k_.size(); ++i) s += ahat_[i] / (k_[i] * k_[i]);
  return rho * omega_ * omega_ * (tank_.L * tank_.H * X_ - 2 * s);
}

double LinearSway::force_from_rest(double rho, double t) const {
  double free = 0;  // A_n'' of the free part of eq. 5: Ahat_n w w_n sin(w_n t)
  for (std::size_t i = 0; i < k_.size(); ++i)
    free += ahat_[i] * omega_ * omega_n_[i] * std::sin(omega_n_[i] * t) / (k_[i] * k_[i]);
  return force_amplitude(rho) * std::sin(omega_ * t) + 2 * rho * free;
}

std::array<double, 2> LinearSway::velocity(double x, double y, double t) const {
  double u = 0, v = 0;
  const double c = omega_ * std::cos(omega_ * t);
  for (std::size_t i = 0; i < k_.size(); ++i) {
    const double k = k_[i];
    const double beta = ahat_[i] * c / (k * std::tanh(k * tank_.H));  // A_n' / (k_n tanh k_n H)
    const auto [ch, sh] = depth_factors(k, y, tank_.H);
    u -= beta * k * std::sin(k * x) * ch;
    v += beta * k * std::cos(k * x) * sh;
  }
  return {u, v};
}

}  // namespace fsq::sph
