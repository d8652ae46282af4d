#include "fsq/paper/detail/exchanged_forms.hpp"

#include <algorithm>
#include <utility>

#include "fsq/moments/support_moments.hpp"

namespace fsq {
ExchangedForms::ExchangedForms(const AnyKernel& kernel, const Surface& surface,
                               const Polynomial2& p, const Polynomial2& u, const Polynomial2& v,
                               std::vector<VectorWeight> weights, const Polynomial2& q,
                               double rel_tol)
    : kernel_(kernel),
      surface_(surface),
      p_(p),
      u_(u),
      v_(v),
      q_(q),
      qu_(q * u),
      qv_(q * v),
      weights_(std::move(weights)),
      rel_tol_(rel_tol) {
  int degree = std::max({p_.degree(), q_.degree(), qu_.degree(), qv_.degree()});
  for (const VectorWeight& g : weights_) {
    p_weights_.push_back({p_ * g.x, p_ * g.y});
    degree = std::max({degree, p_weights_.back().x.degree(), p_weights_.back().y.degree()});
  }
  order_ = degree + 1;
}

ExchangedValues ExchangedForms::operator()(Vec2 y) const {
  const SupportMoments s =
      support_moments(kernel_, surface_, y, MomentOrders{0, order_, -1}, rel_tol_);
  const PointMoments m{&s.W, &s.dW, nullptr, nullptr, nullptr};
  const ScalarEstimate gamma = gamma_value(m);
  // <grad f>^std(y) and <div g>^std(y) for global polynomials
  auto grad = [&](const Polynomial2& f) { return gradient_volume(m, f.shifted(y[0], y[1])); };
  auto div = [&](const VectorWeight& g, Accumulator& into, double c) {
    const VectorEstimate gx = grad(g.x), gy = grad(g.y);
    into.add(c, gx.value[0], gx.error);
    into.add(c, gy.value[1], gy.error);
  };
  const double p = p_(y[0], y[1]);
  const VectorEstimate grad_p = grad(p_), grad_gamma = grad(Polynomial2::constant(1.0));
  ExchangedValues out;
  for (std::size_t k = 0; k < weights_.size(); ++k) {
    const double gx = weights_[k].x(y[0], y[1]), gy = weights_[k].y(y[0], y[1]);
    Accumulator c;  // g . <grad p>^std - <div (p g)>^std
    c.add(gx, grad_p.value[0], grad_p.error);
    c.add(gy, grad_p.value[1], grad_p.error);
    div(p_weights_[k], c, -1.0);
    out.grad_C.push_back(quotient(c.estimate(), gamma));
    Accumulator d;  // p g . gradGamma - p <div g>^std
    d.add(p * gx, grad_gamma.value[0], grad_gamma.error);
    d.add(p * gy, grad_gamma.value[1], grad_gamma.error);
    div(weights_[k], d, -p);
    out.grad_D.push_back(quotient(d.estimate(), gamma));
  }
  Accumulator c;  // <div (q u)>^std - u . <grad q>^std
  div({qu_, qv_}, c, 1.0);
  const VectorEstimate grad_q = grad(q_);
  c.add(-u_(y[0], y[1]), grad_q.value[0], grad_q.error);
  c.add(-v_(y[0], y[1]), grad_q.value[1], grad_q.error);
  out.div_C = quotient(c.estimate(), gamma);
  return out;
}

}  // namespace fsq
