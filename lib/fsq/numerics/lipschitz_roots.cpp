#include "fsq/numerics/lipschitz_roots.hpp"

#include <algorithm>
#include <boost/math/tools/toms748_solve.hpp>
#include <cmath>
#include <cstdint>
#include <limits>

namespace fsq {
namespace {
constexpr double kEps = std::numeric_limits<double>::epsilon();
}  // namespace

std::vector<double> lipschitz_roots(const std::function<double(double)>& F,
                                    const std::function<double(double)>& dF, double M, double a,
                                    double b) {
  std::vector<double> out;
  if (!(b > a)) return out;
  const double floor_width = 1e-13 * (b - a);
  struct Item {
    double a, b, fa, fb, da, db;
  };
  std::vector<Item> stack{{a, b, F(a), F(b), dF(a), dF(b)}};
  // an F that vanishes identically (a line through x on a flat surface, A = 0) would be bisected
  // to the floor everywhere: the callers treat those cases, this only stops the work
  for (int items = 0; !stack.empty() && items < 1000000; ++items) {
    const Item it = stack.back();
    stack.pop_back();
    const double width = it.b - it.a;
    if (it.fa == 0.0) out.push_back(it.a);
    if (std::abs(it.da) + std::abs(it.db) > M * width) {  // F' keeps its sign: F monotone
      if ((it.fa < 0) != (it.fb < 0) && it.fb != 0.0 && it.fa != 0.0) {
        std::uintmax_t iterations = 200;
        const auto tol = [](double lo, double hi) {
          return std::abs(hi - lo) <= 2 * kEps * std::max(std::abs(lo), std::abs(hi));
        };
        const auto [lo, hi] =
            boost::math::tools::toms748_solve(F, it.a, it.b, it.fa, it.fb, tol, iterations);
        out.push_back(0.5 * (lo + hi));
      }
      continue;
    }
    const double lipschitz = 0.5 * (std::abs(it.da) + std::abs(it.db) + M * width);
    if (std::abs(it.fa) + std::abs(it.fb) > lipschitz * width) continue;  // no root
    if (width < floor_width) {
      out.push_back(0.5 * (it.a + it.b));  // a (near-)touching root, or a sign change
      continue;
    }
    const double m = 0.5 * (it.a + it.b), fm = F(m), dm = dF(m);
    stack.push_back({m, it.b, fm, it.fb, dm, it.db});  // left half popped first: roots in order
    stack.push_back({it.a, m, it.fa, fm, it.da, dm});
  }
  if (F(b) == 0.0) out.push_back(b);
  std::sort(out.begin(), out.end());
  // the floor's adjacent intervals around one root give one point
  std::vector<double> merged;
  for (double t : out)
    if (merged.empty() || t - merged.back() > 4 * floor_width) merged.push_back(t);
  return merged;
}

}  // namespace fsq
