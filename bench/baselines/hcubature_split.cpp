// hcubature on the best smooth split of Omega* we can hand it: the polar sectors of
// Geometry::patches (each a rectangle in (theta, r), split where the boundary changes from the
// support circle to the surface and, for the C forms, where Gamma(x*) stops being smooth), each
// mapped to the unit square. The absolute tolerance is shared among the sectors.
//
// hcubature_split_nested: the same, but the C forms compute Gamma(x*) at every node by their own
// nested hcubature_split of Gamma at x* (tolerance a tenth of the outer one): the true cost of
// the C forms for a generic code without fsq's table.
#include <algorithm>

#include "baselines.hpp"
#include "hcubature.hpp"

namespace fsq::bench {
namespace {

Estimate split(const Problem& p, double tol, std::size_t max_eval) {
  Estimate e;
  const auto patches = p.geometry().patches(p.kinks());
  const double abs =
      tol * p.scale() / static_cast<double>(std::max<std::size_t>(patches.size(), 1));
  const double lo[2] = {0.0, 0.0}, hi[2] = {1.0, 1.0};
  for (const Patch& patch : patches) {
    const BoxIntegrand f = [&](const double* uv, double* out) {
      double xs[2], jac;
      patch.map(uv[0], uv[1], xs, &jac);
      p.volume(xs[0], xs[1], out);
      out[0] *= jac;
      if (p.components() == 2) out[1] *= jac;
    };
    hcubature_add(p.components(), 2, f, lo, hi, tol, abs, max_eval, e);
  }
  hcubature_surface(p, tol, tol * p.scale(), max_eval, e);
  return e;
}

}  // namespace

MethodInfo hcubature_split_method() {
  return {"hcubature_split",
          "tolerance",
          "libcubature hcubature on polar sectors mapped to squares",
          {1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11, 1e-12, 1e-13},
          {1e-6},
          [](const Problem& p, double tol) { return split(p, tol, kHcubatureMaxEval); }};
}

MethodInfo hcubature_split_nested_method() {
  auto run = [](const Problem& p, double tol) {
    if (!needs_gamma_star(p.quantity())) return split(p, tol, kHcubatureMaxEval);
    // Gamma(x*) at each node: hcubature_split of Gamma at x*, at a tenth of the tolerance
    long inner_evaluations = 0;
    const auto geo = p.geometry_ptr();
    const GammaStar own = [&, geo](double xs, double ys) {
      const Problem g(Quantity::Gamma, p.kernel(), p.fields(), geo->at({xs, ys}));
      const Estimate r = split(g, tol / 10, kHcubatureMaxEval);
      inner_evaluations += r.evaluations;
      return r.value[0];
    };
    const Problem q(p.quantity(), p.kernel(), p.fields(), geo, own);
    Estimate e = split(q, tol, kHcubatureMaxEval);
    e.evaluations += inner_evaluations;
    return e;
  };
  MethodInfo m{"hcubature_split_nested",
               "tolerance",
               "hcubature on polar sectors; C forms: every Gamma(x*) by its own nested hcubature",
               {1e-2, 1e-3, 1e-4, 1e-5, 1e-6},
               {1e-2},
               run};
  m.own_gamma_star = true;
  m.c_forms_only = true;
  return m;
}

}  // namespace fsq::bench
