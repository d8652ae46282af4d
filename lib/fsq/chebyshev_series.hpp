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
// of the top quarter of the coefficients (truncation), plus 8 eps sum |c_m| (Clenshaw rounding).
#pragma once

#include <functional>
#include <vector>

namespace fsq {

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
  /// Clenshaw's recurrence for sum c_m T_m(2 s - 1).
  double operator()(double s) const {
    const double x = 2 * s - 1;
    double b1 = 0.0, b2 = 0.0;
    for (std::size_t m = c_.size() - 1; m >= 1; --m) {
      const double b0 = 2 * x * b1 - b2 + c_[m];
      b2 = b1;
      b1 = b0;
    }
    return x * b1 - b2 + c_[0];
  }

 private:
  std::vector<double> c_;
  double error_ = 0.0, sample_error_ = 0.0;
  bool ok_ = false;
};

}  // namespace fsq
