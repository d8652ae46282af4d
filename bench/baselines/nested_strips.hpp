// Nested 1-D adaptive quadrature over the Cartesian strips of Omega* (the GSL and Boost
// baselines): outer over the strip coordinate (y*, or x* for vertical strips) between the
// geometry's strip breaks, inner across the strip,
// each component of a vector integrand a separate nested integral (1-D codes are scalar), and the
// free-surface piece of div u full with the same 1-D rule.
//
// Tolerances: the outer rule gets (rel tol, abs tol x scale); the inner rule a tenth of both,
// the absolute part divided by the strip range, so that the inner errors add up to at most a
// tenth of the outer target. `converged` reflects the outer rules (and the surface piece): an
// inner rule that misses its target shows up in the outer estimate.
#pragma once

#include <functional>

#include "problem.hpp"

namespace fsq::bench {

struct OneDResult {
  double value = 0.0, error = 0.0;
  bool ok = true;
};

/// A 1-D rule: integrate f over [a, b] to relative tolerance rel and absolute tolerance abs.
using OneDRule = std::function<OneDResult(const std::function<double(double)>& f, double a,
                                          double b, double rel, double abs)>;

/// floor: the smallest relative tolerance the rule accepts (GSL: 50 eps).
Estimate nested_strips(const Problem& problem, const OneDRule& rule, double tol,
                       double floor = 0.0);

/// A baseline that runs nested_strips with `rule` over the given tolerances (quick mode: 1e-6).
MethodInfo nested_strips_method(const std::string& name, const std::string& description,
                                std::vector<double> tolerances, OneDRule rule, double floor = 0.0);

}  // namespace fsq::bench
