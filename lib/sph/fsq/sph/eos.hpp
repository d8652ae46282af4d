// Barotropic equations of state p(rho) and their compressible (internal) energy per unit mass,
// e(rho) = int_{rho0}^{rho} p(s)/s^2 ds (so that de/dt = (p/rho^2) drho/dt, e(rho0) = 0).
//   Tait:   p = B [(rho/rho0)^gamma - 1],  B = rho0 c0^2 / gamma   (gamma = 7 for water)
//   linear: p = c0^2 (rho - rho0)
#pragma once

#include <cmath>
#include <string>

namespace fsq::sph {

struct EquationOfState {
  enum class Type { tait, linear } type = Type::tait;
  double rho0 = 1000, c0 = 10, gamma = 7;

  double B() const { return rho0 * c0 * c0 / gamma; }
  double pressure(double rho) const {
    if (type == Type::linear) return c0 * c0 * (rho - rho0);
    return B() * (std::pow(rho / rho0, gamma) - 1.0);
  }
  double density(double p) const {
    if (type == Type::linear) return rho0 + p / (c0 * c0);
    return rho0 * std::pow(1.0 + p / B(), 1.0 / gamma);
  }
  double internal_energy(double rho) const {
    if (type == Type::linear) return c0 * c0 * (std::log(rho / rho0) + rho0 / rho - 1.0);
    const double g1 = gamma - 1.0;
    return B() * (std::pow(rho / rho0, g1) / (g1 * rho0) + 1.0 / rho - gamma / (g1 * rho0));
  }
  std::string name() const { return type == Type::linear ? "linear" : "tait"; }
};

}  // namespace fsq::sph
