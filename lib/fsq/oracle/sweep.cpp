#include "fsq/oracle/sweep.hpp"

#include <omp.h>

#include <exception>
#include <mutex>

namespace fsq {

std::vector<PointResult> evaluate_points(const Oracle& oracle,
                                         std::span<const std::array<double, 2>> points,
                                         int threads) {
  std::vector<PointResult> results(points.size());
  const int n_threads = threads > 0 ? threads : omp_get_max_threads();
  const auto n = static_cast<long>(points.size());
  std::exception_ptr failure;
  std::mutex failure_mutex;
#pragma omp parallel for schedule(dynamic, 4) num_threads(n_threads)
  for (long i = 0; i < n; ++i) {
    // An exception must not leave the parallel region (OpenMP would terminate the program): the
    // first one is kept and rethrown on the calling thread.
    try {
      results[static_cast<std::size_t>(i)] = oracle.evaluate(points[static_cast<std::size_t>(i)]);
    } catch (...) {
      const std::lock_guard<std::mutex> lock(failure_mutex);
      if (!failure) failure = std::current_exception();
    }
  }
  if (failure) std::rethrow_exception(failure);
  return results;
}

}  // namespace fsq
