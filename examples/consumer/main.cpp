// Gamma, grad Gamma and grad p (form S) at 1000 points under a flat surface, from the installed
// fsq, checked against what holds for every kernel: Gamma = 1/2 on the surface, 1 deeper than
// the support, grad Gamma along the surface 0 by symmetry, and every point within the scene's
// tolerance. Exits 1 and says which point failed otherwise.
#include <cmath>
#include <cstdio>
#include <fsq/oracle/oracle.hpp>
#include <fsq/oracle/scene.hpp>
#include <fsq/oracle/sweep.hpp>
#include <nlohmann/json.hpp>
#include <vector>

int main() {
  const double h = 0.1, delta = 0.3;  // the Gaussian's support: b h, b = 3
  const fsq::Scene scene =
      fsq::parse_scene(nlohmann::json{{"kernel", {{"type", "gaussian"}, {"h", h}, {"b", 3}}},
                                      {"surface", {{"type", "flat"}}},
                                      {"points", nlohmann::json::array({{0.0, 0.0}})},
                                      {"p", "-y"},
                                      {"quantities", {"Gamma", "gradGamma", "gradp:S"}}});
  std::vector<std::array<double, 2>> points;
  for (int i = 0; i < 40; ++i)    // along the surface, far from the origin too
    for (int j = 0; j < 25; ++j)  // depths 0 to 1.2 delta
      points.push_back({1e3 + 0.05 * i, -1.2 * delta * j / 24});
  const fsq::Oracle oracle(scene);
  const std::vector<fsq::PointResult> results = fsq::evaluate_points(oracle, points);
  int failed = 0;
  auto check = [&](bool ok, const fsq::PointResult& r, const char* what) {
    if (ok) return;
    ++failed;
    std::printf("point (%.17g, %.17g): %s\n", r.x[0], r.x[1], what);
  };
  for (const fsq::PointResult& r : results) {
    const double d = -r.x[1], gamma = r.gamma->value;
    check(r.converged && r.worst_relative <= scene.tolerance, r, "tolerance not reached");
    check(d > 0 || std::abs(gamma - 0.5) <= r.gamma->error + 1e-15, r,
          "Gamma != 1/2 on the surface");
    check(d < delta || std::abs(gamma - 1) <= r.gamma->error + 1e-15, r, "Gamma != 1 in the bulk");
    check(std::abs(r.grad_gamma->value[0]) <= r.grad_gamma->error + 1e-12, r, "grad Gamma_x != 0");
    check(std::isfinite(r.gradp.at(0).second.value[1]), r, "grad p^S not finite");
  }
  std::printf("fsq_consumer: %zu points, %d failed; Gamma at depth %.2f: %.16f +- %.1e\n",
              results.size(), failed, -results[12].x[1], results[12].gamma->value,
              results[12].gamma->error);
  return failed == 0 ? 0 : 1;
}
