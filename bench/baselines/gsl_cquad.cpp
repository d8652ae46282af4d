// GSL CQUAD (doubly adaptive Clenshaw-Curtis, robust at endpoint singularities such as the
// sqrt(delta - |eta|) of the strip lengths) nested over the Cartesian strips of Omega*.
// GSL's abort-on-error handler is turned off; a failure code (tolerance not reached, GSL refuses
// a relative tolerance below 50 eps) marks the estimate as not converged but keeps its value.
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>

#include <limits>
#include <memory>

#include "baselines.hpp"
#include "nested_strips.hpp"

namespace fsq::bench {
namespace {

constexpr double kGslFloor = 50 * std::numeric_limits<double>::epsilon();

struct Workspaces {
  // one per nesting level: the outer integrand runs an inner integral
  gsl_integration_cquad_workspace* level[2] = {gsl_integration_cquad_workspace_alloc(200),
                                               gsl_integration_cquad_workspace_alloc(200)};
  int depth = 0;
  ~Workspaces() {
    for (auto* w : level) gsl_integration_cquad_workspace_free(w);
  }
};

OneDResult cquad(const std::function<double(double)>& f, double a, double b, double rel,
                 double abs) {
  static thread_local Workspaces ws;
  gsl_set_error_handler_off();
  OneDResult r;
  if (!(b > a)) return r;
  gsl_function g;
  g.function = [](double x, void* p) {
    return (*static_cast<const std::function<double(double)>*>(p))(x);
  };
  g.params = const_cast<std::function<double(double)>*>(&f);
  size_t evals = 0;
  auto* w = ws.level[ws.depth];
  ++ws.depth;
  const int status =
      gsl_integration_cquad(&g, a, b, abs, std::max(rel, kGslFloor), w, &r.value, &r.error, &evals);
  --ws.depth;
  r.ok = status == GSL_SUCCESS;
  return r;
}

}  // namespace

MethodInfo gsl_cquad_method() {
  return nested_strips_method("gsl_cquad", "GSL CQUAD nested over Cartesian strips",
                              {1e-4, 1e-6, 1e-8, 1e-10, 1e-12, 1e-13}, cquad, kGslFloor);
}

}  // namespace fsq::bench
