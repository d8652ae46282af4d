// Every kernel on every surface. The flat surface has its own closed forms (flat_moments.cpp);
// a side of a large square polygon, far from its corners, is the same flat surface computed by
// the cone decomposition and, for C and D, the polar band: the two must agree within their
// estimates. On the drop, the wave and a corner every point must reach the default tolerance
// (the float128 files cover the flat surface: reference_data/flat_<kernel>_h1.csv).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>

#include "fsq/kernels/kernel.hpp"
#include "fsq/oracle/oracle.hpp"
#include "fsq/oracle/scene.hpp"

namespace fsq {
namespace {

using nlohmann::json;
constexpr double kEps = std::numeric_limits<double>::epsilon();

const json kForms = {"Gamma", "gradGamma", "p", "gradp:std,B,S", "divu:B,full"};
const json kCdForms = {"gradp:C,D", "divu:C,D"};

json scene_for(const std::string& kernel, const json& surface, const json& points,
               const json& quantities = kForms) {
  json scene;
  scene["kernel"] = {{"type", kernel}, {"h", 0.1}};
  scene["surface"] = surface;
  scene["points"] = points;
  scene["p"] = "-y*(1 + x + y)";
  scene["u"] = {"x^2 + x*y + y^2", "x^2 - 2*x*y + y^2"};
  scene["quantities"] = quantities;
  return scene;
}

std::vector<json> results(const json& scene_json) {
  const Scene scene = parse_scene(scene_json);
  const Oracle oracle(scene);
  std::vector<json> out;
  for (std::size_t i = 0; i < scene.point_count(); ++i) {
    const PointResult r = oracle.evaluate(scene.point(i));
    EXPECT_TRUE(r.converged) << scene_json.dump() << " point " << i;
    out.push_back(to_json(r));
  }
  return out;
}

/// Every {"value", "error"} of a and b at the same place: |a - b| within both estimates and
/// 8 eps of the value's size (each side rounds its sum once more than its estimate counts).
/// Returns how many were compared.
int expect_agree(const json& a, const json& b, const std::string& where, double* worst) {
  if (!a.is_object()) return 0;
  if (a.contains("value") && a.contains("error")) {
    const auto va = a["value"], vb = b["value"];
    const double ea = a["error"], eb = b["error"];
    int n = 0;
    for (std::size_t c = 0; c < (va.is_array() ? va.size() : 1); ++c) {
      const double x = va.is_array() ? double(va[c]) : double(va);
      const double y = vb.is_array() ? double(vb[c]) : double(vb);
      const double allowed = ea + eb + 8 * kEps * std::max(std::abs(x), 1.0);
      EXPECT_NEAR(x, y, allowed) << where;
      *worst = std::max(*worst, std::abs(x - y) / allowed);
      ++n;
    }
    return n;
  }
  int n = 0;
  for (auto it = a.begin(); it != a.end(); ++it)
    if (b.contains(it.key()))
      n += expect_agree(it.value(), b[it.key()], where + "/" + it.key(), worst);
  return n;
}

/// The flat surface's values against a polygon side's at the same points; returns how many.
int expect_side_agrees(const std::string& kernel, const json& points, const json& quantities) {
  // The square's top side y = 0 spans [-50, 50]: every support (delta <= 0.3) at x = 0.3 sees
  // only that side, as the flat surface's.
  const json square = {{"type", "polygon"},
                       {"vertices", {{-50.0, -100.0}, {50.0, -100.0}, {50.0, 0.0}, {-50.0, 0.0}}}};
  const auto flat = results(scene_for(kernel, {{"type", "flat"}}, points, quantities));
  const auto side = results(scene_for(kernel, square, points, quantities));
  double worst = 0;
  int compared = 0;
  for (std::size_t i = 0; i < flat.size(); ++i)
    compared += expect_agree(flat[i], side[i], kernel + " point " + std::to_string(i), &worst);
  std::printf("%-15s %3d values, worst |flat - polygon| / allowed %.2g\n", kernel.c_str(), compared,
              worst);
  return compared;
}

double support(const std::string& kernel) {
  return std::visit([](const auto& k) { return k.support(); }, make_kernel(kernel, 0.1));
}

TEST(EveryKernel, APolygonSideAgreesWithTheFlatSurfacesClosedForms) {
  for (const auto& kernel : kernel_names()) {
    json points = json::array();
    for (double f : {0.0, 0.01, 0.3, 0.5, 0.77, 0.99, 1.1})
      points.push_back({0.3, -f * support(kernel)});
    EXPECT_EQ(expect_side_agrees(kernel, points, kForms), 7 * 14);
  }
}

TEST(EveryKernel, APolygonSidesCAndDFormsAgreeWithTheFlatSurfaces) {
  // one depth a kernel, the kernels without float128 curved files: the polygon's C and D (the
  // polar band) take seconds a point
  for (const std::string kernel : {"wendland_c4", "wendland_c6", "quintic_spline", "lucy"})
    EXPECT_EQ(expect_side_agrees(kernel, {{0.3, -0.3 * support(kernel)}}, kCdForms), 6);
}

TEST(EveryKernel, EveryPointOfADropAWaveAndACornerReachesTheTolerance) {
  const json drop = {
      {"type", "disc"}, {"center", {0.0, 0.0}}, {"radius", 1.0}, {"fluid", "inside"}};
  const json wave = {{"type", "wave"}, {"amplitude", 0.04}, {"wavenumber", 10.0}, {"phase", 0.3}};
  const json corner = {{"type", "polygon"},
                       {"vertices", {{-1.0, -1.0}, {1.0, -1.0}, {1.0, 1.0}, {-1.0, 1.0}}}};
  for (const auto& kernel : kernel_names()) {
    results(scene_for(kernel, drop, {{0.0, 1.0}, {0.0, 0.95}, {0.6, 0.7}}));
    results(scene_for(kernel, wave, {{0.2, 0.0}, {0.2, -0.1}}));
    results(scene_for(kernel, corner, {{1.0, 1.0}, {0.95, 0.97}}));
  }
}

}  // namespace
}  // namespace fsq
