#include "nested_strips.hpp"

#include <algorithm>
#include <cmath>

namespace fsq::bench {

Estimate nested_strips(const Problem& problem, const OneDRule& rule, double tol, double floor) {
  const Geometry& g = problem.geometry();
  const auto ys = g.strip_breaks(problem.kinks());
  const double range = ys.back() - ys.front();
  const double abs_outer = tol * problem.scale();
  const double rel_inner = std::max(tol / 10, floor);
  const double abs_inner = abs_outer / 10 / std::max(range, 1e-300);
  Estimate e;
  double buf[2];
  for (int c = 0; c < problem.components(); ++c) {
    double value = 0.0, error = 0.0;
    for (std::size_t k = 0; k + 1 < ys.size(); ++k) {
      const int axis = g.strip_axis();
      auto outer = [&](double t) {
        const auto ends = g.strip(t);
        auto inner = [&](double s) {
          ++e.evaluations;
          double xs[2];
          xs[axis] = t;
          xs[1 - axis] = s;
          problem.volume(xs[0], xs[1], buf);
          return buf[c];
        };
        return rule(inner, ends[0], ends[1], rel_inner, abs_inner).value;
      };
      const OneDResult r = rule(outer, ys[k], ys[k + 1], tol, abs_outer);
      e.converged = e.converged && r.ok;
      value += r.value;
      error += r.error;
    }
    if (problem.has_surface()) {
      const SurfacePiece s = *g.surface();
      auto f = [&](double t) {
        double xs[2], n[2], speed;
        s.at(t, xs, n, &speed);
        ++e.evaluations;
        problem.surface(xs, n, buf);
        return buf[0] * speed;
      };
      const OneDResult r = rule(f, s.t0, s.t1, tol, abs_outer);
      e.converged = e.converged && r.ok;
      value += r.value;
      error += r.error;
    }
    e.value[c] = value;
    e.error_estimate = std::max(e.error_estimate, error);
  }
  return e;
}

MethodInfo nested_strips_method(const std::string& name, const std::string& description,
                                std::vector<double> tolerances, OneDRule rule, double floor) {
  return {name,
          "tolerance",
          description,
          std::move(tolerances),
          {1e-6},
          [rule = std::move(rule), floor](const Problem& p, double tol) {
            return nested_strips(p, rule, tol, floor);
          }};
}

}  // namespace fsq::bench
