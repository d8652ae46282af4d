// The float128 references of the work-precision study and the study's error measure: the flat
// surface (reference_data/bench_gaussian_h1_b3.csv, written by tools/reference) and the drop and
// wave points (reference_data/bench_curved_gaussian_h0.1_b3.csv, group "bench" of
// tools/reference/fsq_curved_reference); both CSV layouts are read by their header names, the
// rows of the "linear" field set skipped.
#pragma once

#include <array>
#include <map>
#include <string>
#include <tuple>

#include "problem.hpp"

namespace fsq::bench {

class Reference {
 public:
  /// Reads the CSV (tools/reference/SPEC.md format); throws std::invalid_argument if unreadable.
  explicit Reference(const std::string& path);
  /// The value at the point x, components x, y (or the scalar in [0]).
  std::array<double, 2> at(std::array<double, 2> x, Quantity q) const;

 private:
  std::map<std::tuple<double, double, std::string>, std::array<double, 2>> values_;
};

/// The study's error: max_c |value_c - ref_c| / max(|ref|_inf, scale), the scale being the
/// quantity's natural size (Problem::scale); 1e300 for a value that is not finite.
double true_error(const std::array<double, 2>& value, const std::array<double, 2>& ref,
                  int components, double scale);

}  // namespace fsq::bench
