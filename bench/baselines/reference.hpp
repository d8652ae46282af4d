// The float128 reference of the work-precision study (reference_data/bench_gaussian_h1_b3.csv,
// written by bench/reference) and the study's error measure.
#pragma once

#include <array>
#include <map>
#include <string>
#include <utility>

#include "problem.hpp"

namespace fsq::bench {

class Reference {
 public:
  /// Reads the CSV (tests/reference/SPEC.md format); throws std::invalid_argument if unreadable.
  explicit Reference(const std::string& path);
  /// The value at the point (x0, y), components x, y (or the scalar in [0]).
  std::array<double, 2> at(double y, Quantity q) const;

 private:
  std::map<std::pair<double, std::string>, std::array<double, 2>> values_;
};

/// The study's error: max_c |value_c - ref_c| / max(|ref|_inf, scale), the scale being the
/// quantity's natural size (Problem::scale); 1e300 for a value that is not finite.
double true_error(const std::array<double, 2>& value, const std::array<double, 2>& ref, int components, double scale);

}  // namespace fsq::bench
