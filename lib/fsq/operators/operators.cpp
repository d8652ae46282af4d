#include "fsq/operators/operators.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace fsq {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

const MomentTable& table(const MomentTable* t, const char* what) {
  if (t == nullptr) throw std::logic_error(std::string(what) + " moments were not computed");
  return *t;
}

const MomentTable& gradient_table(const PointMoments& m, bool inverse_gamma) {
  return inverse_gamma ? table(m.inverse_gamma, "1/Gamma(x*)") : table(m.dW, "W'/r");
}

void require_order(const MomentTable& t, int order, const char* what) {
  if (t.order() < order) throw std::logic_error(std::string(what) + " moments of too low an order");
}

VectorEstimate quotient(const VectorEstimate& a, const ScalarEstimate& g) {
  VectorEstimate r;
  r.value = {a.value[0] / g.value, a.value[1] / g.value};
  const double vmax = std::max(std::abs(r.value[0]), std::abs(r.value[1]));
  r.error = a.error / g.value + vmax * g.error / g.value + 2 * kEps * vmax;
  return r;
}
VectorEstimate sum(const VectorEstimate& a, const VectorEstimate& b, double scale_b = 1.0,
                   double scale_b_error = -1.0) {
  VectorEstimate r;
  r.value = {a.value[0] + scale_b * b.value[0], a.value[1] + scale_b * b.value[1]};
  const double se = scale_b_error < 0 ? std::abs(scale_b) : scale_b_error;
  const double vmax = std::max(std::abs(r.value[0]), std::abs(r.value[1]));
  r.error = a.error + se * b.error + 2 * kEps * vmax;
  return r;
}
ScalarEstimate sum(const ScalarEstimate& a, const ScalarEstimate& b) {
  return {a.value + b.value, a.error + b.error + 2 * kEps * std::abs(a.value + b.value)};
}

Polynomial2 without_constant(Polynomial2 f) {
  f.set_coeff(0, 0, 0.0);
  return f;
}

}  // namespace

ScalarEstimate quotient(const ScalarEstimate& a, const ScalarEstimate& g) {
  const double v = a.value / g.value;
  return {v, a.error / g.value + std::abs(v) * g.error / g.value + 2 * kEps * std::abs(v)};
}

ScalarEstimate gamma_value(const PointMoments& m) {
  const MomentTable& w = table(m.W, "W");
  return {w.value(0, 0), w.error(0, 0)};
}

VectorEstimate grad_gamma_volume(const PointMoments& m) {
  return gradient_volume(m, Polynomial2::constant(1.0));
}

VectorEstimate grad_gamma_surface(const PointMoments& m) {
  // eq. (16): gradGamma = -int_{dOmega*} W n* dS*
  VectorEstimate s = gradient_surface(m, Polynomial2::constant(1.0));
  s.value = {-s.value[0], -s.value[1]};
  return s;
}

ScalarEstimate smoothed_value(const PointMoments& m, const Polynomial2& f) {
  const MomentTable& w = table(m.W, "W");
  require_order(w, f.degree(), "W");
  Accumulator acc;
  for (int i = 0; i <= f.degree(); ++i)
    for (int j = 0; i + j <= f.degree(); ++j)
      if (f.coeff(i, j) != 0.0) acc.add(f.coeff(i, j), w.value(i, j), w.error(i, j));
  return {acc.value, acc.total_error()};
}

namespace {

/// The x (axis 0) or y (axis 1) component of int f* grad W dV*, with its own error.
ScalarEstimate gradient_volume_component(const PointMoments& m, const Polynomial2& f, int axis,
                                         bool inverse_gamma) {
  const MomentTable& t = gradient_table(m, inverse_gamma);
  require_order(t, f.degree() + 1, "W'/r");
  Accumulator g;
  for (int i = 0; i <= f.degree(); ++i) {
    for (int j = 0; i + j <= f.degree(); ++j) {
      const double c = f.coeff(i, j);
      if (c == 0.0) continue;
      const int di = axis == 0 ? 1 : 0, dj = 1 - di;
      g.add(-c, t.value(i + di, j + dj), t.error(i + di, j + dj));
    }
  }
  return {g.value, g.total_error()};
}

/// The x or y component of int_{dOmega*} f* W n* dS*.
ScalarEstimate gradient_surface_component(const PointMoments& m, const Polynomial2& f, int axis) {
  const MomentTable& s = table(axis == 0 ? m.surface_x : m.surface_y, "surface");
  require_order(s, f.degree(), "surface");
  Accumulator g;
  for (int i = 0; i <= f.degree(); ++i) {
    for (int j = 0; i + j <= f.degree(); ++j) {
      const double c = f.coeff(i, j);
      if (c != 0.0) g.add(c, s.value(i, j), s.error(i, j));
    }
  }
  return {g.value, g.total_error()};
}

VectorEstimate vector_of(const ScalarEstimate& x, const ScalarEstimate& y) {
  return {{x.value, y.value}, std::max(x.error, y.error)};
}

}  // namespace

VectorEstimate gradient_volume(const PointMoments& m, const Polynomial2& f, bool inverse_gamma) {
  return vector_of(gradient_volume_component(m, f, 0, inverse_gamma),
                   gradient_volume_component(m, f, 1, inverse_gamma));
}

VectorEstimate gradient_surface(const PointMoments& m, const Polynomial2& f) {
  return vector_of(gradient_surface_component(m, f, 0), gradient_surface_component(m, f, 1));
}

VectorEstimate pressure_gradient(GradientForm form, const PointMoments& m, const Polynomial2& p) {
  const double p0 = p.coeff(0, 0);  // p(x)
  switch (form) {
    case GradientForm::std:
      return gradient_volume(m, p);
    case GradientForm::surface:
      return gradient_surface(m, p);
    case GradientForm::full:
      return sum(gradient_volume(m, p), gradient_surface(m, p));
    case GradientForm::B:
      return sum(gradient_volume(m, p), grad_gamma_volume(m), p0);
    case GradientForm::S:
      return quotient(gradient_volume(m, p), gamma_value(m));
    case GradientForm::C: {
      const auto shepard = quotient(gradient_volume(m, p), gamma_value(m));
      return sum(shepard, gradient_volume(m, Polynomial2::constant(1.0), true), p0);
    }
    case GradientForm::D: {
      const auto g = quotient(grad_gamma_volume(m), gamma_value(m));
      return sum(gradient_volume(m, p, true), g, p0);
    }
  }
  throw std::logic_error("unknown gradient form");
}

ScalarEstimate velocity_divergence(DivergenceForm form, const PointMoments& m, const Polynomial2& u,
                                   const Polynomial2& v) {
  // div = d/dx of the u part + d/dy of the v part: each with its own component's error
  auto divergence_volume = [&](const Polynomial2& fu, const Polynomial2& fv, bool inverse_gamma) {
    return sum(gradient_volume_component(m, fu, 0, inverse_gamma),
               gradient_volume_component(m, fv, 1, inverse_gamma));
  };
  auto divergence_surface = [&](const Polynomial2& fu,
                                const Polynomial2& fv) {  // u*.n* = u n_x + v n_y
    return sum(gradient_surface_component(m, fu, 0), gradient_surface_component(m, fv, 1));
  };
  const Polynomial2 du = without_constant(u), dv = without_constant(v);  // u* - u(x)
  switch (form) {
    case DivergenceForm::raw:
      return sum(divergence_volume(u, v, false), divergence_surface(u, v));
    case DivergenceForm::surface:
      return divergence_surface(du, dv);
    case DivergenceForm::B:
      return divergence_volume(du, dv, false);
    case DivergenceForm::full:
      return sum(divergence_volume(du, dv, false), divergence_surface(du, dv));
    case DivergenceForm::S:
      return quotient(sum(divergence_volume(du, dv, false), divergence_surface(du, dv)),
                      gamma_value(m));
    case DivergenceForm::C:
      return divergence_volume(du, dv, true);
    case DivergenceForm::D:
      return quotient(divergence_volume(du, dv, false), gamma_value(m));
  }
  throw std::logic_error("unknown divergence form");
}

}  // namespace fsq
