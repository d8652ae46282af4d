// Comparison of fsq's values with an independent reference file (reference_data/*.csv, made by
// tools/reference/: Cartesian strips, nested tanh-sinh in float128, no lib/ code), shared by the
// flat and the curved reference tests.
//
// Tolerance: |fsq - ref| <= 1e-13 |ref| + 1e-14 scale, where scale is the
// natural size of the quantity (1 for Gamma, 1/h for gradGamma, the bound P = sum |p_ij|
// delta^{i+j} of the field over the support for <p>, P/h for gradients, the same with u for
// divergences): the absolute part applies where the value is zero or the result of a
// cancellation. And every error estimate is at least the true error ("an estimate is a promise").
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "support/reference_rows.hpp"

namespace fsq::reference {

/// Checks every row against fsq (one evaluation per case, fields and point) and prints the
/// worst ratios; scene_for gives the scene JSON of a row. With sharp > 0, every estimate is also
/// at most sharp times its true error where that is above 1e-16 of the value's scale
/// (max(|value|, natural scale): below it, rounding alone sets the true error).
inline void expect_rows_match(const std::vector<Row>& rows, const std::string& label,
                              const std::function<nlohmann::json(const Row&)>& scene_for,
                              double sharp = 0.0) {
  std::map<std::string, nlohmann::json> cache;
  double worst_ratio = 0.0, worst_under = 0.0, worst_over = 0.0;
  int checked = 0;
  for (const Row& r : rows) {
    char key_text[200];
    std::snprintf(key_text, sizeof key_text, "%s|%s|%s|%a|%a|%a|%a", r.case_name.c_str(),
                  r.kernel.c_str(), r.fields.c_str(), r.h, r.b, r.x, r.y);
    const Scene scene = parse_scene(scene_for(r));
    auto it = cache.find(key_text);
    if (it == cache.end())
      it = cache.emplace(key_text, to_json(Oracle(scene).evaluate(scene.points[0]))).first;
    const auto [value, estimate] = fast_value(it->second, r);
    const double true_error = std::abs(value - r.value), natural = natural_scale(r, scene);
    const double allowed = 1e-13 * std::abs(r.value) + 1e-14 * natural;
    const std::string where = r.case_name + " " + r.kernel + " h=" + std::to_string(r.h) + " " +
                              r.fields + " (" + std::to_string(r.x) + ", " + std::to_string(r.y) +
                              ") " + r.quantity + "." + r.component;
    EXPECT_LE(true_error, allowed) << where << " fsq=" << value << " ref=" << r.value;
    // the promise: estimate >= true error (the reference's own error is far below)
    EXPECT_GE(estimate + 1e-300, true_error - r.error)
        << "estimate below the true error: " << where << " est=" << estimate
        << " true=" << true_error;
    if (sharp > 0 && true_error > 1e-16 * std::max(std::abs(r.value), natural)) {
      EXPECT_LE(estimate, sharp * true_error)
          << "estimate above " << sharp << "x the true error: " << where << " est=" << estimate
          << " true=" << true_error;
      worst_over = std::max(worst_over, estimate / true_error);
    }
    worst_ratio = std::max(worst_ratio, true_error / allowed);
    if (estimate > 0) worst_under = std::max(worst_under, (true_error - r.error) / estimate);
    ++checked;
  }
  std::printf("%s: %d values, worst |error|/allowed = %.3g, worst true/estimate = %.3g",
              label.c_str(), checked, worst_ratio, worst_under);
  if (sharp > 0) std::printf(", worst estimate/true above the floor = %.3g", worst_over);
  std::printf("\n");
}

/// The surfaces of group bench of the curved reference (tools/reference/CURVED_SPEC.md, the
/// work-precision study's drop and wave), whose rows are in bench_curved_gaussian_h0.1_b3.csv
/// but not in curved_cases.json: the disc of centre (0.1, -0.2) and radius 1 (fluid inside) and
/// the wave y = 0.04 sin(10 x + 0.3) (fluid below).
inline nlohmann::json bench_curved_surface(const std::string& case_name) {
  if (case_name == "bench_drop")
    return {{"type", "disc"}, {"center", {0.1, -0.2}}, {"radius", 1.0}, {"fluid", "inside"}};
  if (case_name == "bench_wave")
    return {{"type", "wave"}, {"amplitude", 0.04}, {"wavenumber", 10.0}, {"phase", 0.3}};
  throw std::runtime_error("case '" + case_name + "' is not of group bench");
}

/// The rows of bench_curved_gaussian_h0.1_b3.csv of one case whose quantity passes keep.
inline std::vector<Row> bench_curved_rows(const std::string& case_name,
                                          const std::function<bool(const std::string&)>& keep) {
  auto rows = read_rows(std::filesystem::path(FSQ_SOURCE_DIR) / "reference_data" /
                        "bench_curved_gaussian_h0.1_b3.csv");
  std::erase_if(rows, [&](const Row& r) { return r.case_name != case_name || !keep(r.quantity); });
  return rows;
}

/// Whether a quantity is one of the forms with 1/Gamma(x*) inside the integral (the band
/// integral: grad p C and D, div u C).
inline bool nested_form(const std::string& quantity) {
  return quantity == "gradp_C" || quantity == "gradp_D" || quantity == "divu_C";
}

}  // namespace fsq::reference
