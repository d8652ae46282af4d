// Gamma, grad Gamma and grad p (form S) at 1000 points under a flat surface, from the installed
// fsq through its one-header interface, checked against what holds for every kernel: Gamma = 1/2
// on the surface, 1 deeper than the support, grad Gamma along the surface 0 by symmetry, and
// every point within the tolerance. Exits 1 and says which point failed otherwise.
#include <cmath>
#include <cstdio>
#include <fsq/fsq.hpp>
#include <vector>

int main() {
  fsq::Problem problem;
  problem.kernel = {"gaussian", 0.1, 3.0};  // support delta = b h
  problem.surface = fsq::FlatSurface{};
  problem.p = "-y";
  problem.quantities = {"Gamma", "gradGamma", "gradp:S"};
  const double delta = 0.3;
  std::vector<std::array<double, 2>> points;
  for (int i = 0; i < 40; ++i)    // along the surface, far from the origin too
    for (int j = 0; j < 25; ++j)  // depths 0 to 1.2 delta
      points.push_back({1e3 + 0.05 * i, -1.2 * delta * j / 24});
  const fsq::Batch b = fsq::evaluate(problem, points);
  const fsq::Column &gamma = b.at("Gamma"), &grad = b.at("gradGamma"), &gradp = b.at("gradp:S");
  int failed = 0;
  auto check = [&](bool ok, std::size_t i, const char* what) {
    if (ok) return;
    ++failed;
    std::printf("point (%.17g, %.17g): %s\n", points[i][0], points[i][1], what);
  };
  for (std::size_t i = 0; i < b.size; ++i) {
    const double d = -points[i][1], g = gamma.value[i], e = gamma.error[i];
    check(b.reached[i] != 0, i, "tolerance not reached");
    check(d > 0 || std::abs(g - 0.5) <= e + 1e-15, i, "Gamma != 1/2 on the surface");
    check(d < delta || std::abs(g - 1) <= e + 1e-15, i, "Gamma != 1 in the bulk");
    check(std::abs(grad.value[2 * i]) <= grad.error[i] + 1e-12, i, "grad Gamma_x != 0");
    check(std::isfinite(gradp.value[2 * i + 1]), i, "grad p^S not finite");
  }
  std::printf("fsq_consumer (fsq %s): %zu points, %d failed; Gamma at depth %.2f: %.16f +- %.1e\n",
              fsq::kVersion, b.size, failed, -points[12][1], gamma.value[12], gamma.error[12]);
  return failed == 0 ? 0 : 1;
}
