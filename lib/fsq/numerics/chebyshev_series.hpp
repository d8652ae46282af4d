// A smooth function on [0, 1] as a Chebyshev series sum c_m T_m(2 s - 1), built once from an
// accurate sampler, with a bound on its error over the whole interval: the fast path of a
// quantity that depends on one variable alone (the flat surface's Gamma cap, flat_moments.cpp;
// a disc's Gamma in the depth, curved_gamma.hpp).
//
// Construction: n = 32, 64, ... Chebyshev points s_j = (1 + cos(pi (j + 1/2)/n))/2, the
// coefficients by the discrete cosine sums, until the top quarter of the coefficients is below
// `converged_below` (the samples' rounding noise); a function whose series has not converged by
// `max_n` gives no series (ok() false: the caller keeps its adaptive path).
//
// Error bound (error()): the series against the sampler at 4 n check points between the nodes,
// twice the largest deviation (the series and the samples are smooth at that density: the
// coefficients decay geometrically), plus the samples' own largest estimate, plus twice the sum
// of the top quarter of the coefficients (truncation), plus 8 eps sum |c_m| (the sum's rounding)
// and eps sum m^2 |c_m| (T_m's own by doubling: each step multiplies an error by at most 4, so
// T_m errs by at most ~m^2 eps, as the three-term recurrence would).
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

namespace fsq {

/// T_0(x) .. T_{n-1}(x) into T[0..n) by doubling (T_2k = 2 T_k^2 - 1, T_2k+1 = 2 T_k T_k+1 - x):
/// a dependency chain of log2(n) steps where Clenshaw's recurrence has n. Doubling multiplies an
/// error by at most 4 a step, so T_m errs by at most ~m^2 eps (as the three-term recurrence
/// would): a series summed with these adds eps sum m^2 |c_m| to its rounding bound.
inline void chebyshev_by_doubling(double x, std::size_t n, double* T) {
  if (n == 0) return;
  T[0] = 1.0;
  if (n > 1) T[1] = x;
  for (std::size_t m = 2; m < n; ++m)
    T[m] = m % 2 == 0 ? 2 * T[m / 2] * T[m / 2] - 1 : 2 * T[m / 2] * T[m / 2 + 1] - x;
}

class ChebyshevSeries {
 public:
  /// f(s, &error): the function at s in [0, 1] and a bound on that sample's error.
  using Sampler = std::function<double(double, double*)>;
  ChebyshevSeries() = default;
  explicit ChebyshevSeries(const Sampler& f, double converged_below = 1e-15, int max_n = 512);
  bool ok() const { return ok_; }
  double error() const { return error_; }                ///< bound on |series - f| on [0, 1]
  double sample_error() const { return sample_error_; }  ///< the samples' largest estimate
  int terms() const { return int(c_.size()); }
  /// sum c_m T_m(2 s - 1), T_m by doubling (chebyshev_by_doubling; Clenshaw's latency chain would
  /// dominate a flat Gamma), then the sum in four independent accumulators.
  double operator()(double s) const {
    const std::size_t n = c_.size();
    double T[kMaxTerms];
    chebyshev_by_doubling(2 * s - 1, n, T);
    double acc[4] = {0.0, 0.0, 0.0, 0.0};
    std::size_t m = 0;
    for (; m + 4 <= n; m += 4)
      for (std::size_t k = 0; k < 4; ++k) acc[k] += c_[m + k] * T[m + k];
    for (; m < n; ++m) acc[0] += c_[m] * T[m];
    return (acc[0] + acc[1]) + (acc[2] + acc[3]);
  }
  static constexpr int kMaxTerms = 512;  ///< the largest max_n the constructor accepts

 private:
  std::vector<double> c_;
  double error_ = 0.0, sample_error_ = 0.0;
  bool ok_ = false;
};

}  // namespace fsq
