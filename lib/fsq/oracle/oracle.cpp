#include "fsq/oracle/oracle.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "fsq/moments/flat_inverse_gamma_moments.hpp"

namespace fsq {
namespace {

// The adaptive rules aim kRuleMargin below the scene's tolerance: theirs is relative to the
// integrands' L1 norms, the scene's to the values' natural scales, and the forms combine several
// moments. Clamped to [kMinRuleTolerance, kMaxRuleTolerance]: below it a rule would bisect on its
// round-off floor (4 eps of the L1 norm) up to its panel cap without gaining a digit; above it a
// loose scene would stop on panels too coarse for |K - G| to estimate the error.
constexpr double kRuleMargin = 10;
constexpr double kMinRuleTolerance = 1e-14, kMaxRuleTolerance = 1e-6;

// The least natural scale of a field: keeps error / max(|value|, scale) a number for a field that
// vanishes on the whole support (p = 0: value and error 0).
constexpr double kMinFieldScale = 1e-300;

// Raises out.worst_relative to error / max(|value|, scale). A value, estimate or scale that is
// not finite (an overflow) counts as not reached: a NaN would be dropped by std::max and an
// infinite value would pass with a relative error 0.
void judge(PointResult& out, double value, double error, double scale) {
  const bool finite = std::isfinite(value) && std::isfinite(error) && std::isfinite(scale);
  out.worst_relative =
      std::max(out.worst_relative, finite ? error / std::max(std::abs(value), scale) : HUGE_VAL);
}

void judge(PointResult& out, const VectorEstimate& e, double scale) {
  judge(out, std::max(std::abs(e.value[0]), std::abs(e.value[1])), e.error, scale);
}

}  // namespace

Oracle::Oracle(const Scene& scene)
    : scene_(scene), flat_(std::holds_alternative<FlatSurface>(scene.surface)) {
  const Request& r = scene_.request;
  const int dp = scene_.p.degree(), du = std::max(scene_.u.degree(), scene_.v.degree());
  const bool any_grad = !r.gradp.empty(), any_div = !r.divu.empty();
  orders_.W = std::max(r.p_mean ? dp : -1,
                       (r.gamma || r.needs_inverse_gamma() || any_grad || any_div) ? 0 : -1);
  // every gradient and divergence form needs mu^dW to degree + 1; gradGamma and B, C, D need order
  // 1
  int od = (r.grad_gamma || any_grad || any_div) ? 1 : -1;
  if (any_grad) od = std::max(od, dp + 1);
  if (any_div) od = std::max(od, du + 1);
  orders_.dW = od;
  int oc = r.grad_gamma_surface ? 0 : -1;
  for (auto f : r.gradp)
    if (f == GradientForm::full || f == GradientForm::surface) oc = std::max(oc, std::max(dp, 0));
  for (auto f : r.divu)
    if (f == DivergenceForm::raw || f == DivergenceForm::full || f == DivergenceForm::surface ||
        f == DivergenceForm::S)
      oc = std::max(oc, std::max(du, 0));
  orders_.chord = oc;
  support_orders_ = {orders_.W, orders_.dW, oc};
  if (r.needs_inverse_gamma()) {
    band_ = inverse_gamma_band(scene_.kernel, scene_.surface);
    for (auto f : r.gradp) {
      if (f == GradientForm::C) inverse_gamma_order_ = std::max(inverse_gamma_order_, 1);
      if (f == GradientForm::D) inverse_gamma_order_ = std::max(inverse_gamma_order_, dp + 1);
    }
    for (auto f : r.divu)
      if (f == DivergenceForm::C) inverse_gamma_order_ = std::max(inverse_gamma_order_, du + 1);
  }
  delta_ = std::visit([](const auto& k) { return k.support(); }, scene_.kernel);
  rel_tol_ = std::clamp(scene_.tolerance / kRuleMargin, kMinRuleTolerance, kMaxRuleTolerance);
}

/// The moments at one point, owned here: PointMoments points into them.
struct Oracle::Moments {
  std::optional<FlatMoments> flat;
  std::optional<SupportMoments> general;
  std::optional<InverseGammaMoments> nu;
  MomentTable flat_surface_x, flat_surface_y;
};

PointMoments Oracle::flat_point_moments(double depth, Moments& m, PointResult& out) const {
  m.flat = flat_moments(scene_.kernel, depth, orders_, rel_tol_);
  out.evaluations += m.flat->evaluations;
  out.converged = m.flat->converged;
  if (band_) {
    m.nu = inverse_gamma_moments(scene_.kernel, *band_->table(), depth, m.flat->dW,
                                 inverse_gamma_order_, rel_tol_);
    out.evaluations += m.nu->evaluations;
    out.converged = out.converged && m.nu->converged;
  }
  // the free-surface piece eta = d, n* = (0, 1): s^x = 0, s^y_ij = d^j sigma_i
  if (orders_.chord >= 0) {
    m.flat_surface_x = m.flat_surface_y = MomentTable(orders_.chord);
    for (int i = 0; i <= orders_.chord; ++i) {
      double dj = 1.0;
      for (int j = 0; i + j <= orders_.chord; ++j, dj *= depth) {
        m.flat_surface_x.set(i, j, 0.0, 0.0);
        m.flat_surface_y.set(i, j, dj * m.flat->chord[i], dj * m.flat->chord_error[i]);
      }
    }
  }
  return {&m.flat->W, &m.flat->dW, &m.flat_surface_x, &m.flat_surface_y,
          m.nu ? &m.nu->nu : nullptr};
}

PointMoments Oracle::general_point_moments(std::array<double, 2> x, Moments& m,
                                           PointResult& out) const {
  // x enters here once: the moments and the band see the surface from it
  with_view(scene_.surface, x, delta_, [&](const LocalSurface& local) {
    m.general = support_moments(scene_.kernel, local, {0.0, 0.0}, support_orders_, rel_tol_);
    if (band_ && inverse_gamma_order_ >= 0)
      m.nu = band_->moments(local, m.general->dW, inverse_gamma_order_, rel_tol_);
    return true;
  });
  out.evaluations += m.general->evaluations;
  out.converged = m.general->converged;
  if (m.nu) {
    out.evaluations += m.nu->evaluations;
    out.converged = out.converged && m.nu->converged;
  }
  return {&m.general->W, &m.general->dW, &m.general->surface_x, &m.general->surface_y,
          m.nu ? &m.nu->nu : nullptr};
}

PointResult Oracle::evaluate(std::array<double, 2> x) const {
  PointResult out;
  out.x = x;
  // the moments, by the flat closed forms or the cone decomposition
  Moments moments;
  const PointMoments m =
      flat_ ? flat_point_moments(-x[1], moments, out) : general_point_moments(x, moments, out);
  evaluate_forms(x, m, out);
  return out;
}

void Oracle::evaluate_forms(std::array<double, 2> x, const PointMoments& m,
                            PointResult& out) const {
  const Request& req = scene_.request;
  const double h = scene_.h;
  const double delta = delta_;
  // The fields in the local coordinates r = x' - x, shifted only when a requested form reads them
  // (Gamma and grad Gamma alone skip this: the shift is a large part of a flat Gamma evaluation).
  const bool wants_p = req.p_mean || !req.gradp.empty(), wants_u = !req.divu.empty();
  const Polynomial2 p = wants_p ? scene_.p.shifted(x[0], x[1]) : Polynomial2();
  const Polynomial2 u = wants_u ? scene_.u.shifted(x[0], x[1]) : Polynomial2();
  const Polynomial2 v = wants_u ? scene_.v.shifted(x[0], x[1]) : Polynomial2();
  // Natural scales of each kind of value: a value counts as reached when its error is within
  // tolerance of max(|value|, scale) (so that values that vanish are judged absolutely).
  const double p_scale = wants_p ? std::max(p.abs_bound(delta), kMinFieldScale) : 1.0;
  const double u_scale =
      wants_u ? std::max(std::max(u.abs_bound(delta), v.abs_bound(delta)), kMinFieldScale) : 1.0;
  if (req.gamma) {
    out.gamma = gamma_value(m);
    judge(out, out.gamma->value, out.gamma->error, 1.0);
  }
  if (req.grad_gamma) {
    out.grad_gamma = grad_gamma_volume(m);
    judge(out, *out.grad_gamma, 1.0 / h);
  }
  if (req.grad_gamma_surface) {
    out.grad_gamma_surface = grad_gamma_surface(m);
    judge(out, *out.grad_gamma_surface, 1.0 / h);
  }
  out.p_exact = scene_.p(x[0], x[1]);
  if (req.p_mean) {
    out.p_mean = smoothed_value(m, p);
    judge(out, out.p_mean->value, out.p_mean->error, p_scale);
  }
  if (wants_p) out.gradp_exact = {p.coeff(1, 0), p.coeff(0, 1)};
  for (auto f : req.gradp) {
    out.gradp.emplace_back(f, pressure_gradient(f, m, p));
    judge(out, out.gradp.back().second, p_scale / h);
  }
  if (wants_u) out.divu_exact = u.coeff(1, 0) + v.coeff(0, 1);
  for (auto f : req.divu) {
    out.divu.emplace_back(f, velocity_divergence(f, m, u, v));
    judge(out, out.divu.back().second.value, out.divu.back().second.error, u_scale / h);
  }
}

nlohmann::json to_json(const PointResult& r) {
  using nlohmann::json;
  auto scalar = [](const ScalarEstimate& e) {
    return json{{"value", e.value}, {"error", e.error}};
  };
  auto vector = [](const VectorEstimate& e) {
    return json{{"value", {e.value[0], e.value[1]}}, {"error", e.error}};
  };
  json j;
  j["x"] = {r.x[0], r.x[1]};
  if (r.gamma) j["Gamma"] = scalar(*r.gamma);
  if (r.grad_gamma) j["gradGamma"] = vector(*r.grad_gamma);
  if (r.grad_gamma_surface) j["gradGamma_surface"] = vector(*r.grad_gamma_surface);
  if (r.p_mean) j["p"] = {{"exact", r.p_exact}, {"mean", scalar(*r.p_mean)}};
  if (!r.gradp.empty()) {
    json g{{"exact", {r.gradp_exact[0], r.gradp_exact[1]}}};
    for (const auto& [f, e] : r.gradp) g[gradient_form_name(f)] = vector(e);
    j["gradp"] = g;
  }
  if (!r.divu.empty()) {
    json d{{"exact", r.divu_exact}};
    for (const auto& [f, e] : r.divu) d[divergence_form_name(f)] = scalar(e);
    j["divu"] = d;
  }
  return j;
}

}  // namespace fsq
