#include "fsq/numerics/chebyshev_series.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace fsq {

ChebyshevSeries::ChebyshevSeries(const Sampler& f, double converged_below, int max_n) {
  constexpr double kEps = std::numeric_limits<double>::epsilon();
  if (max_n > kMaxTerms) throw std::invalid_argument("ChebyshevSeries: max_n above kMaxTerms");
  for (int n = 32; n <= max_n; n *= 2) {
    const auto un = static_cast<std::size_t>(n);
    std::vector<double> fs(un), theta(un);
    double sample_error = 0.0;
    for (std::size_t j = 0; j < un; ++j) {
      theta[j] = std::numbers::pi * (double(j) + 0.5) / n;
      double e = 0.0;
      fs[j] = f(0.5 * (1 + std::cos(theta[j])), &e);
      sample_error = std::max(sample_error, e);
    }
    c_.assign(un, 0.0);
    for (int m = 0; m < n; ++m) {
      double sum = 0.0;
      for (std::size_t j = 0; j < un; ++j) sum += fs[j] * std::cos(m * theta[j]);
      c_[std::size_t(m)] = (m == 0 ? 1.0 : 2.0) * sum / n;
    }
    double tail = 0.0, top = 0.0, total = 0.0, powers = 0.0;
    for (int m = 0; m < n; ++m) {
      total += std::abs(c_[std::size_t(m)]);
      powers += double(m) * m * std::abs(c_[std::size_t(m)]);
      if (m >= 3 * n / 4) {
        tail += std::abs(c_[std::size_t(m)]);
        top = std::max(top, std::abs(c_[std::size_t(m)]));
      }
    }
    if (top > converged_below) continue;
    // drop the negligible top coefficients (they only cost time; kept in the bound)
    while (c_.size() > 2 && std::abs(c_.back()) < 1e-20) c_.pop_back();
    double worst = 0.0;
    for (int j = 0; j < 4 * n; ++j) {
      const double sj = (j + 0.37) / (4 * n);
      double e = 0.0;
      worst = std::max(worst, std::abs((*this)(sj)-f(sj, &e)));
      sample_error = std::max(sample_error, e);
    }
    error_ = 2 * worst + sample_error + 2 * tail + kEps * (8 * total + powers);
    sample_error_ = sample_error;
    ok_ = true;
    return;
  }
  c_.assign(1, 0.0);
}

}  // namespace fsq
