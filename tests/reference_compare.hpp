// Comparison of fsq's values with an independent reference file (reference_data/*.csv, made by
// tests/reference/: Cartesian strips, nested tanh-sinh in float128, no lib/ code), shared by the
// flat and the curved reference tests.
//
// Tolerance (issues 2 and 4): |fsq - ref| <= 1e-13 |ref| + 1e-14 scale, where scale is the
// natural size of the quantity (1 for Gamma, 1/h for gradGamma, the bound P = sum |p_ij|
// delta^{i+j} of the field over the support for <p>, P/h for gradients, the same with u for
// divergences): the absolute part applies where the value is zero or the result of a
// cancellation. And every error estimate is at least the true error ("an estimate is a promise").
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "fsq/oracle.hpp"
#include "fsq/scene.hpp"

namespace fsq::reference {

struct Row {
  std::string case_name, kernel, fields, quantity, component;
  double h = 1, b = 3, x = 0, y = 0, value = 0, error = 0;
};

/// Reads the rows of a reference CSV by its column names (kernel, h, b, fields, x, y, quantity,
/// component, value, error, and case when present); '#' lines are comments.
inline std::vector<Row> read_rows(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::vector<Row> rows;
  std::string line;
  std::map<std::string, int> column;
  auto split = [](const std::string& s) {
    std::vector<std::string> f;
    std::stringstream ss(s);
    std::string item;
    while (std::getline(ss, item, ',')) f.push_back(item);
    return f;
  };
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const auto f = split(line);
    if (column.empty()) {
      for (std::size_t i = 0; i < f.size(); ++i) column[f[i]] = int(i);
      continue;
    }
    auto text = [&](const char* name) {
      return column.count(name) ? f.at(column[name]) : std::string();
    };
    auto number = [&](const char* name, double fallback) {
      const std::string t = text(name);
      return t.empty() ? fallback : std::stod(t);
    };
    rows.push_back({text("case"), text("kernel"), text("fields"), text("quantity"),
                    text("component"), number("h", 1), number("b", 3), number("x", 0),
                    number("y", 0), number("value", 0), number("error", 0)});
  }
  return rows;
}

/// The field sets of tests/reference/SPEC.md: p, u_x, u_y.
inline const std::map<std::string, std::array<const char*, 3>>& field_sets() {
  static const std::map<std::string, std::array<const char*, 3>> sets = {
      {"none", {"-y", "x", "-y"}},
      {"linear", {"-y", "x", "-y"}},
      {"quadratic", {"-y*(1 + x + y)", "x^2 + x*y + y^2", "x^2 - 2*x*y + y^2"}},
      {"cubic", {"-y*(1 + x^2 - 2*x*y + y^2)", "x^3 - y^2*x", "y^3 - 3*x^2*y + x*y"}}};
  return sets;
}

/// A one-point scene for a row: its kernel, point and fields; the surface given by the caller.
inline nlohmann::json scene_json(const Row& r, const nlohmann::json& surface,
                                 const nlohmann::json& quantities) {
  nlohmann::json k{{"type", r.kernel}, {"h", r.h}};
  if (r.kernel == "gaussian") k["b"] = r.b;
  const auto& f = field_sets().at(r.fields);
  nlohmann::json j{{"kernel", k}, {"surface", surface}, {"points", {{r.x, r.y}}},
                   {"p", f[0]},   {"u", {f[1], f[2]}},  {"tolerance", 1e-13}};
  if (!quantities.is_null()) j["quantities"] = quantities;
  return j;
}

/// The fast value and its estimate for a reference row, from the oracle's JSON output.
inline std::pair<double, double> fast_value(const nlohmann::json& point, const Row& r) {
  const int c = r.component == "y" ? 1 : 0;
  auto pick = [&](const nlohmann::json& e) {
    const auto& v = e.at("value");
    return std::pair<double, double>{v.is_array() ? v[c].get<double>() : v.get<double>(),
                                     e.at("error").get<double>()};
  };
  const std::string& q = r.quantity;
  if (q == "Gamma" || q == "gradGamma" || q == "gradGamma_surface") return pick(point.at(q));
  if (q == "p_mean") return pick(point.at("p").at("mean"));
  if (q.rfind("gradp_", 0) == 0) return pick(point.at("gradp").at(q.substr(6)));
  if (q.rfind("divu_", 0) == 0) return pick(point.at("divu").at(q.substr(5)));
  throw std::runtime_error("unknown reference quantity " + q);
}

inline double natural_scale(const Row& r, const Scene& s) {
  const double delta = std::visit([](const auto& k) { return k.support(); }, s.kernel);
  const auto p = s.p.shifted(r.x, r.y), u = s.u.shifted(r.x, r.y), v = s.v.shifted(r.x, r.y);
  const double ps = p.abs_bound(delta), us = std::max(u.abs_bound(delta), v.abs_bound(delta));
  const std::string& q = r.quantity;
  if (q == "Gamma") return 1.0;
  if (q.rfind("gradGamma", 0) == 0) return 1.0 / r.h;
  if (q == "p_mean") return ps;
  if (q.rfind("gradp_", 0) == 0) return ps / r.h;
  return us / r.h;
}

/// Checks every row against fsq (one evaluation per case, fields and point) and prints the
/// worst ratios; scene_for gives the scene JSON of a row.
inline void expect_rows_match(const std::vector<Row>& rows, const std::string& label,
                              const std::function<nlohmann::json(const Row&)>& scene_for) {
  std::map<std::string, nlohmann::json> cache;
  double worst_ratio = 0.0, worst_under = 0.0;
  int checked = 0;
  for (const Row& r : rows) {
    char key_text[160];
    std::snprintf(key_text, sizeof key_text, "%s|%s|%s|%a|%a|%a", r.case_name.c_str(),
                  r.kernel.c_str(), r.fields.c_str(), r.h, r.x, r.y);
    const Scene scene = parse_scene(scene_for(r));
    auto it = cache.find(key_text);
    if (it == cache.end())
      it = cache.emplace(key_text, to_json(Oracle(scene).evaluate(scene.points[0]))).first;
    const auto [value, estimate] = fast_value(it->second, r);
    const double true_error = std::abs(value - r.value);
    const double allowed = 1e-13 * std::abs(r.value) + 1e-14 * natural_scale(r, scene);
    const std::string where = r.case_name + " " + r.kernel + " h=" + std::to_string(r.h) + " " +
                              r.fields + " (" + std::to_string(r.x) + ", " + std::to_string(r.y) +
                              ") " + r.quantity + "." + r.component;
    EXPECT_LE(true_error, allowed) << where << " fsq=" << value << " ref=" << r.value;
    // the promise: estimate >= true error (the reference's own error is far below)
    EXPECT_GE(estimate + 1e-300, true_error - r.error)
        << "estimate below the true error: " << where << " est=" << estimate
        << " true=" << true_error;
    worst_ratio = std::max(worst_ratio, true_error / allowed);
    if (estimate > 0) worst_under = std::max(worst_under, (true_error - r.error) / estimate);
    ++checked;
  }
  std::printf("%s: %d values, worst |error|/allowed = %.3g, worst true/estimate = %.3g\n",
              label.c_str(), checked, worst_ratio, worst_under);
}

/// The surfaces of group bench of the curved reference (tests/reference/CURVED_SPEC.md, the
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

/// The flat-surface reference files (tests/reference/SPEC.md), and a test name for a file.
inline std::vector<std::string> flat_reference_files() {
  return {"flat_gaussian_h1_b2.csv",    "flat_gaussian_h1_b3.csv", "flat_gaussian_h1_b4.csv",
          "flat_gaussian_h0.05_b3.csv", "flat_wendland_c2_h1.csv", "flat_cubic_spline_h1.csv"};
}
inline std::string test_name(const std::string& file, const std::string& prefix) {
  std::string n =
      file.substr(prefix.size(), file.size() - prefix.size() - 4);  // no prefix, no .csv
  for (char& ch : n)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return n;
}

}  // namespace fsq::reference
