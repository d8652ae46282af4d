// The flat-surface oracle against the independent float128 reference (reference_data/flat_*.csv,
// made by tools/reference: Cartesian strips, nested tanh-sinh in 113-bit precision).
//
// Tolerance (issue 2): |fsq - ref| <= 1e-13 |ref| + 1e-14 scale, where scale is the natural size
// of the quantity (1 for Gamma, 1/h for gradGamma, the bound P = sum |p_ij| delta^{i+j} of the
// field over the support for <p>, P/h for gradients, the same with u for divergences): the
// absolute part applies where the value is zero or the result of a cancellation.
// And every error estimate is at least the true error ("an estimate is a promise").
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "fsq/flat_oracle.hpp"
#include "fsq/scene.hpp"

namespace fsq {
namespace {

struct Row {
  std::string kernel, fields, quantity, component;
  double h, b, x, y, value, error;
};

std::vector<Row> read_rows(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::vector<Row> rows;
  std::string line;
  bool header = false;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (!header) {
      header = true;  // kernel,h,b,fields,x,y,d_over_delta,quantity,component,value,error
      continue;
    }
    std::stringstream ss(line);
    std::string f[11];
    for (auto& s : f) std::getline(ss, s, ',');
    rows.push_back({f[0], f[3], f[7], f[8], std::stod(f[1]), f[2].empty() ? 3.0 : std::stod(f[2]),
                    std::stod(f[4]), std::stod(f[5]), std::stod(f[9]), std::stod(f[10])});
  }
  return rows;
}

const std::map<std::string, std::array<const char*, 3>> kFields = {
    {"none", {"-y", "x", "-y"}},
    {"linear", {"-y", "x", "-y"}},
    {"quadratic", {"-y*(1 + x + y)", "x^2 + x*y + y^2", "x^2 - 2*x*y + y^2"}},
    {"cubic", {"-y*(1 + x^2 - 2*x*y + y^2)", "x^3 - y^2*x", "y^3 - 3*x^2*y + x*y"}}};

nlohmann::json scene_json(const Row& r) {
  nlohmann::json k{{"type", r.kernel}, {"h", r.h}};
  if (r.kernel == "gaussian") k["b"] = r.b;
  const auto& f = kFields.at(r.fields);
  return {{"kernel", k}, {"points", {{r.x, r.y}}}, {"p", f[0]}, {"u", {f[1], f[2]}},
          {"tolerance", 1e-13}};
}

/// The fast value and its estimate for a reference row, from the oracle's JSON output.
std::pair<double, double> fast_value(const nlohmann::json& point, const Row& r) {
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

double natural_scale(const Row& r, const Scene& s) {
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

class FlatReference : public ::testing::TestWithParam<std::string> {};

TEST_P(FlatReference, EveryValueWithinToleranceAndEveryEstimateHonest) {
  const auto path = std::filesystem::path(FSQ_SOURCE_DIR) / "reference_data" / GetParam();
  ASSERT_TRUE(std::filesystem::exists(path)) << path;
  const auto rows = read_rows(path);
  ASSERT_GT(rows.size(), 100u) << "reference file too small: " << path;
  std::map<std::string, nlohmann::json> cache;  // one evaluation per (fields, point)
  double worst_ratio = 0.0, worst_under = 0.0;
  int checked = 0;
  for (const Row& r : rows) {
    char key_text[96];
    std::snprintf(key_text, sizeof key_text, "%s|%a|%a", r.fields.c_str(), r.x, r.y);
    const std::string key = key_text;
    const Scene scene = parse_scene(scene_json(r));
    auto it = cache.find(key);
    if (it == cache.end()) {
      const FlatOracle oracle(scene);
      it = cache.emplace(key, to_json(oracle.evaluate(scene.points[0]))).first;
    }
    const auto [value, estimate] = fast_value(it->second, r);
    const double true_error = std::abs(value - r.value);
    const double allowed = 1e-13 * std::abs(r.value) + 1e-14 * natural_scale(r, scene);
    EXPECT_LE(true_error, allowed) << r.kernel << " " << r.fields << " y=" << r.y << " "
                                   << r.quantity << "." << r.component << " fsq=" << value
                                   << " ref=" << r.value;
    // the promise: estimate >= true error (the reference's own error is ~1e-25)
    EXPECT_GE(estimate + 1e-300, true_error - r.error)
        << "estimate below the true error: " << r.kernel << " " << r.fields << " y=" << r.y << " "
        << r.quantity << "." << r.component << " est=" << estimate << " true=" << true_error;
    worst_ratio = std::max(worst_ratio, true_error / allowed);
    if (estimate > 0) worst_under = std::max(worst_under, (true_error - r.error) / estimate);
    ++checked;
  }
  std::printf("%s: %d values, worst |error|/allowed = %.3g, worst true/estimate = %.3g\n",
              GetParam().c_str(), checked, worst_ratio, worst_under);
}

INSTANTIATE_TEST_SUITE_P(AllKernels, FlatReference,
                         ::testing::Values("flat_gaussian_h1_b2.csv", "flat_gaussian_h1_b3.csv",
                                           "flat_gaussian_h1_b4.csv", "flat_gaussian_h0.05_b3.csv",
                                           "flat_wendland_c2_h1.csv", "flat_cubic_spline_h1.csv"),
                         [](const auto& test_info) {
                           std::string n = test_info.param.substr(5, test_info.param.size() - 9);
                           for (char& ch : n)
                             if (ch == '.') ch = '_';
                           return n;
                         });

}  // namespace
}  // namespace fsq
