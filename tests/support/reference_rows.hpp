// Reading the independent reference files (reference_data/*.csv, made by tools/reference/:
// Cartesian strips, nested tanh-sinh in float128, no lib/ code) and evaluating fsq at their
// points: shared by the reference tests (reference_compare.hpp) and the sharpness report
// (apps/fsq_sharpness.cpp). No test framework here.
//
// Natural scale of a value (as the oracle judges it, oracle.cpp): 1 for Gamma, 1/h for gradGamma,
// the bound P = sum |p_ij| delta^{i+j} of the field over the support for <p>, P/h for gradients,
// the same with u for divergences.
#pragma once

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "fsq/oracle/oracle.hpp"
#include "fsq/oracle/scene.hpp"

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

/// The field sets of tools/reference/SPEC.md: p, u_x, u_y.
inline const std::map<std::string, std::array<const char*, 3>>& field_sets() {
  static const std::map<std::string, std::array<const char*, 3>> sets = {
      {"none", {"-y", "x", "-y"}},
      {"linear", {"-y", "x", "-y"}},
      {"quadratic", {"-y*(1 + x + y)", "x^2 + x*y + y^2", "x^2 - 2*x*y + y^2"}},
      {"cubic", {"-y*(1 + x^2 - 2*x*y + y^2)", "x^3 - y^2*x", "y^3 - 3*x^2*y + x*y"}},
      {"cubic_p", {"x^3 - y^3 + x*y^2", "x^2 + x*y + y^2", "x^2 - 2*x*y + y^2"}}};
  return sets;
}

/// A one-point scene for a row: its kernel, point and fields; the surface given by the caller.
inline nlohmann::json scene_json(const Row& r, const nlohmann::json& surface,
                                 const nlohmann::json& quantities, double tolerance = 1e-13) {
  nlohmann::json k{{"type", r.kernel}, {"h", r.h}};
  if (r.kernel == "gaussian") k["b"] = r.b;
  const auto& f = field_sets().at(r.fields);
  nlohmann::json j{{"kernel", k}, {"surface", surface}, {"points", {{r.x, r.y}}},
                   {"p", f[0]},   {"u", {f[1], f[2]}},  {"tolerance", tolerance}};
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

/// The scene's quantity names (scene.hpp) that evaluate the listed reference quantities:
/// a polygon's or a wave's C and D forms are computed only when asked for by name.
inline nlohmann::json quantities_for(const std::vector<std::string>& reference_quantities) {
  nlohmann::json out = nlohmann::json::array();
  std::string gradp, divu;
  auto add_form = [](std::string& list, const std::string& form) {
    if (("," + list + ",").find("," + form + ",") == std::string::npos)
      list += (list.empty() ? "" : ",") + form;
  };
  auto add_name = [&](const char* name) {
    if (std::find(out.begin(), out.end(), name) == out.end()) out.push_back(name);
  };
  for (const std::string& q : reference_quantities) {
    if (q == "Gamma")
      add_name("Gamma");
    else if (q == "gradGamma")
      add_name("gradGamma_volume");
    else if (q == "gradGamma_surface")
      add_name("gradGamma_surface");
    else if (q == "p_mean")
      add_name("p");
    else if (q.rfind("gradp_", 0) == 0)
      add_form(gradp, q.substr(6));
    else if (q.rfind("divu_", 0) == 0)
      add_form(divu, q.substr(5));
    else
      throw std::runtime_error("unknown reference quantity " + q);
  }
  if (!gradp.empty()) out.push_back("gradp:" + gradp);
  if (!divu.empty()) out.push_back("divu:" + divu);
  return out;
}

/// The .csv files of dir whose names start with prefix and not with except (when given), sorted;
/// none when dir is missing.
inline std::vector<std::string> reference_files(const std::filesystem::path& dir,
                                                const std::string& prefix,
                                                const std::string& except = "") {
  std::vector<std::string> files;
  if (std::filesystem::exists(dir))
    for (const auto& e : std::filesystem::directory_iterator(dir)) {
      const std::string name = e.path().filename().string();
      if (name.starts_with(prefix) && (except.empty() || !name.starts_with(except)) &&
          e.path().extension() == ".csv")
        files.push_back(name);
    }
  std::sort(files.begin(), files.end());
  return files;
}

/// case name -> its surface JSON, from dir/curved_cases.json (empty when it is missing).
inline std::map<std::string, nlohmann::json> curved_surfaces(const std::filesystem::path& dir) {
  std::ifstream in(dir / "curved_cases.json");
  std::map<std::string, nlohmann::json> out;
  if (!in) return out;
  for (const auto& c : nlohmann::json::parse(in))
    out[c.at("case").get<std::string>()] = c.at("surface");
  return out;
}

/// The flat-surface reference files (tools/reference/SPEC.md), and a test name for a file.
inline std::vector<std::string> flat_reference_files() {
  return {"flat_gaussian_h1_b2.csv",    "flat_gaussian_h1_b3.csv", "flat_gaussian_h1_b4.csv",
          "flat_gaussian_h0.05_b3.csv", "flat_wendland_c2_h1.csv", "flat_cubic_spline_h1.csv",
          "flat_wendland_c4_h1.csv",    "flat_wendland_c6_h1.csv", "flat_lucy_h1.csv",
          "flat_quintic_spline_h1.csv", "flat_sharp_cd.csv"};
}
inline std::string test_name(const std::string& file, const std::string& prefix) {
  std::string n =
      file.substr(prefix.size(), file.size() - prefix.size() - 4);  // no prefix, no .csv
  for (char& ch : n)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return n;
}

}  // namespace fsq::reference
