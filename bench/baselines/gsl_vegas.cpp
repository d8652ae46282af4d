// GSL VEGAS Monte Carlo on the bounding box of Omega* with the indicator: a warm-up of a tenth of
// the calls to adapt the grid, then the rest; one run per component (VEGAS is scalar), the
// free-surface piece of div u full by plain Monte Carlo on its parameter interval with the same
// number of calls. Fixed seed (MT19937, seed 1): the same numbers every run. The error estimate
// is VEGAS's sigma.
#include <gsl/gsl_errno.h>
#include <gsl/gsl_monte_plain.h>
#include <gsl/gsl_monte_vegas.h>
#include <gsl/gsl_rng.h>

#include <algorithm>
#include <cmath>

#include "baselines.hpp"

namespace fsq::bench {
namespace {

struct Context {
  const Problem* p;
  int component;
  long evaluations = 0;
};

double volume_component(double* x, size_t, void* data) {
  auto* c = static_cast<Context*>(data);
  ++c->evaluations;
  double out[2];
  c->p->volume(x[0], x[1], out);
  return out[c->component];
}

double surface_value(double* t, size_t, void* data) {
  auto* c = static_cast<Context*>(data);
  ++c->evaluations;
  const SurfacePiece s = *c->p->geometry().surface();
  double xs[2], n[2], speed, out[1];
  s.at(t[0], xs, n, &speed);
  c->p->surface(xs, n, out);
  return out[0] * speed;
}

Estimate vegas(const Problem& p, double calls_d) {
  gsl_set_error_handler_off();
  const auto calls = static_cast<size_t>(calls_d);
  Estimate e;
  gsl_rng* rng = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(rng, 1);
  const Box b = p.geometry().box();
  double lo[2] = {b.x0, b.y0}, hi[2] = {b.x1, b.y1};
  for (int c = 0; c < p.components(); ++c) {
    Context ctx{&p, c};
    gsl_monte_function f{&volume_component, 2, &ctx};
    gsl_monte_vegas_state* s = gsl_monte_vegas_alloc(2);
    double res = 0, err = 0;
    gsl_monte_vegas_integrate(&f, lo, hi, 2, std::max<size_t>(calls / 10, 100), rng, s, &res, &err);
    gsl_monte_vegas_integrate(&f, lo, hi, 2, calls - calls / 10, rng, s, &res, &err);
    gsl_monte_vegas_free(s);
    if (p.has_surface()) {
      const SurfacePiece piece = *p.geometry().surface();
      double t0 = piece.t0, t1 = piece.t1, sres = 0, serr = 0;
      gsl_monte_function g{&surface_value, 1, &ctx};
      gsl_monte_plain_state* ps = gsl_monte_plain_alloc(1);
      gsl_monte_plain_integrate(&g, &t0, &t1, 1, calls, rng, ps, &sres, &serr);
      gsl_monte_plain_free(ps);
      res += sres;
      err = std::hypot(err, serr);
    }
    e.value[c] = res;
    e.error_estimate = std::max(e.error_estimate, err);
    e.evaluations += ctx.evaluations;
  }
  gsl_rng_free(rng);
  return e;
}

}  // namespace

MethodInfo gsl_vegas_method() {
  return {"gsl_vegas",
          "calls",
          "GSL VEGAS Monte Carlo, bounding box x indicator",
          {1e3, 1e4, 1e5, 1e6},  // not 1e7: as costly as the rest of the study, for one more decade
          {1e4},
          vegas};
}

}  // namespace fsq::bench
