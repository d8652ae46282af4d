// hcubature on the bounding box of Omega* with the integrand times its indicator: what a user
// does who hands a cubature code "the integrand, zero outside". The jumps at the support circle
// and the surface force the adaptive rule to resolve curves of discontinuity by bisection.
#include "baselines.hpp"
#include "hcubature.hpp"

namespace fsq::bench {

MethodInfo hcubature_box_method() {
  auto run = [](const Problem& p, double tol) {
    Estimate e;
    const Box b = p.geometry().box();
    const double lo[2] = {b.x0, b.y0}, hi[2] = {b.x1, b.y1};
    const BoxIntegrand f = [&](const double* x, double* out) { p.volume(x[0], x[1], out); };
    const double abs = tol * p.scale();
    hcubature_add(p.components(), 2, f, lo, hi, tol, abs, kHcubatureMaxEval, e);
    hcubature_surface(p, tol, abs, kHcubatureMaxEval, e);
    return e;
  };
  return {"hcubature_box",
          "tolerance",
          "libcubature hcubature, bounding box x indicator",
          {1e-2, 1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9},
          {1e-4},
          run};
}

}  // namespace fsq::bench
