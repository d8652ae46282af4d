#include "hcubature.hpp"

#include <cubature.h>

#include <algorithm>
#include <cmath>

namespace fsq::bench {

namespace {
struct Context {
  const BoxIntegrand* f;
  long evaluations = 0;
};
}  // namespace

void hcubature_add(unsigned fdim, unsigned dim, const BoxIntegrand& f, const double* lo,
                   const double* hi, double rel, double abs, std::size_t max_eval, Estimate& e) {
  Context ctx{&f};
  auto thunk = [](unsigned, const double* x, void* data, unsigned, double* out) -> int {
    auto* c = static_cast<Context*>(data);
    ++c->evaluations;
    (*c->f)(x, out);
    return 0;
  };
  double val[2] = {0, 0}, err[2] = {0, 0};
  const int status =
      hcubature(fdim, thunk, &ctx, dim, lo, hi, max_eval, abs, rel, ERROR_INDIVIDUAL, val, err);
  bool met = status == 0;
  for (unsigned c = 0; c < fdim; ++c) {
    e.value[c] += val[c];
    e.error_estimate = std::max(e.error_estimate, err[c]);
    met = met && (err[c] <= abs || err[c] <= rel * std::abs(val[c]));
  }
  e.evaluations += ctx.evaluations;
  e.converged = e.converged && met;
}

void hcubature_surface(const Problem& p, double rel, double abs, std::size_t max_eval,
                       Estimate& e) {
  if (!p.has_surface()) return;
  const SurfacePiece s = *p.geometry().surface();
  const BoxIntegrand f = [&](const double* t, double* out) {
    double xs[2], n[2], speed;
    s.at(t[0], xs, n, &speed);
    p.surface(xs, n, out);
    out[0] *= speed;
  };
  hcubature_add(1, 1, f, &s.t0, &s.t1, rel, abs, max_eval, e);
}

}  // namespace fsq::bench
