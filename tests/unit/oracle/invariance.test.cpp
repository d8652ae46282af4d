// Results depend on the geometry inside the support only: a scene translated by up to 10^6
// delta, or with sides up to 10^6 delta long, gives the same values (within 1e-15 of their
// scale) and estimates within a factor 2. Every coordinate, the translation and the fields'
// shift are dyadic, so that the translated scene is exactly the same geometry and the same
// fields: any change is the oracle's own dependence on where the scene lies. The wave is
// translated with a dyadic wavenumber and its phase moved by exactly k T; its level by T.
//
// And the error-free transformations those offsets come from (exact_offsets.hpp), against
// float128: the wave's reduced phase, a side's distance from a point.
#include <gtest/gtest.h>
#include <quadmath.h>

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "fsq/geometry/polygon_frame.hpp"
#include "fsq/numerics/exact_offsets.hpp"
#include "fsq/numerics/format.hpp"
#include "fsq/oracle/oracle.hpp"
#include "fsq/oracle/scene.hpp"

namespace fsq {
namespace {

using nlohmann::json;

/// p and u of the reference files (quadratic), moved with the scene by (tx, ty).
json translated_fields(json scene, double tx, double ty) {
  const std::string x = "(x - " + g17(tx) + ")",
                    y = "(y - " + g17(ty) + ")";  // 17 digits: the same doubles
  scene["p"] = "-" + y + "*(1 + " + x + " + " + y + ")";
  scene["u"] = {x + "^2 + " + x + "*" + y + " + " + y + "^2",
                x + "^2 - 2*" + x + "*" + y + " + " + y + "^2"};
  return scene;
}

/// Every value of a point's results with its estimate and scale (oracle.cpp's judge).
struct Value {
  std::string name;
  double value, error, scale;
};
std::vector<Value> values_of(const Scene& scene, const PointResult& r) {
  const double delta = std::visit([](const auto& k) { return k.support(); }, scene.kernel);
  const double ps = scene.p.shifted(r.x[0], r.x[1]).abs_bound(delta);
  const double us = std::max(scene.u.shifted(r.x[0], r.x[1]).abs_bound(delta),
                             scene.v.shifted(r.x[0], r.x[1]).abs_bound(delta));
  std::vector<Value> out;
  auto vec = [&](const std::string& name, const VectorEstimate& e, double scale) {
    for (int c : {0, 1})
      out.push_back({name + (c == 0 ? ".x" : ".y"), e.value[c], e.error,
                     std::max(std::abs(e.value[c]), scale)});
  };
  if (r.gamma) out.push_back({"Gamma", r.gamma->value, r.gamma->error, 1.0});
  if (r.grad_gamma) vec("gradGamma", *r.grad_gamma, 1 / scene.h);
  if (r.p_mean)
    out.push_back({"p", r.p_mean->value, r.p_mean->error, std::max(std::abs(r.p_mean->value), ps)});
  for (const auto& [f, e] : r.gradp) vec("gradp_" + gradient_form_name(f), e, ps / scene.h);
  for (const auto& [f, e] : r.divu)
    out.push_back({"divu_" + divergence_form_name(f), e.value, e.error,
                   std::max(std::abs(e.value), us / scene.h)});
  return out;
}

/// The scene's points evaluated, one list of values per point.
std::vector<std::vector<Value>> evaluate(const json& j) {
  const Scene scene = parse_scene(j);
  const Oracle oracle(scene);
  std::vector<std::vector<Value>> out;
  for (const auto& x : scene.points) out.push_back(values_of(scene, oracle.evaluate(x)));
  return out;
}

/// Compares a moved scene's values with the base's: within 1e-15 of the scale, estimates within 2x.
void expect_same(const std::vector<std::vector<Value>>& base,
                 const std::vector<std::vector<Value>>& moved, const std::string& what,
                 double* worst_value, double* worst_estimate) {
  ASSERT_EQ(base.size(), moved.size()) << what;
  for (std::size_t p = 0; p < base.size(); ++p) {
    ASSERT_EQ(base[p].size(), moved[p].size()) << what;
    for (std::size_t q = 0; q < base[p].size(); ++q) {
      const Value &a = base[p][q], &b = moved[p][q];
      const double change = std::abs(a.value - b.value) / a.scale;
      const double ratio =
          a.error == b.error ? 1.0 : std::max(a.error / b.error, b.error / a.error);
      EXPECT_LE(change, 1e-15) << what << " point " << p << " " << a.name << ": " << a.value
                               << " -> " << b.value;
      EXPECT_LE(ratio, 2.0) << what << " point " << p << " " << a.name << ": estimate " << a.error
                            << " -> " << b.error;
      *worst_value = std::max(*worst_value, change);
      *worst_estimate = std::max(*worst_estimate, ratio);
    }
  }
}

/// Scenes that must give the same results: each against the first since start() (expect_same),
/// with the worst change and estimate ratio over all of them for print().
class SameResults {
 public:
  void start() { base_.clear(); }
  void expect(const json& scene, const std::string& what) {
    const auto values = evaluate(scene);
    if (base_.empty()) base_ = values;
    expect_same(base_, values, what, &worst_value_, &worst_estimate_);
  }
  void print(const char* what) const {
    std::printf("%s: worst change %.3g of the scale, worst estimate ratio %.3g\n", what,
                worst_value_, worst_estimate_);
  }

 private:
  std::vector<std::vector<Value>> base_;
  double worst_value_ = 0, worst_estimate_ = 1;
};

constexpr double kH = 0x1p-7;  // delta = 3 h = 0.0234

json polygon_scene(const std::vector<std::array<double, 2>>& vertices,
                   const std::vector<std::array<double, 2>>& points, const json& quantities) {
  json v = json::array(), p = json::array();
  for (const auto& a : vertices) v.push_back({a[0], a[1]});
  for (const auto& a : points) p.push_back({a[0], a[1]});
  return {{"kernel", {{"type", "gaussian"}, {"h", kH}, {"b", 3}}},
          {"surface", {{"type", "polygon"}, {"vertices", v}}},
          {"points", p},
          {"quantities", quantities}};
}

const json kFigureForms = {"Gamma", "gradGamma", "p", "gradp:std,B,S,full", "divu:raw,full,B,S,D"};

TEST(Invariance, TanksOfAnySizeAnywhereGiveTheSameValuesNearTheirCorner) {
  // tanks L x L/2 with their top-left corner at T, points near it: 0.5 h and 0.875 h from the
  // corner, 2 h and 3 h in, 0.25 h under the top side 0.125 from the corner
  SameResults same;
  for (double L : {0x1p-2, 0x1p3, 0x1p9, 0x1p15}) {
    for (std::array<double, 2> T :
         {std::array{0.0, 0.0}, std::array{0x1p14, -0x1p13}, std::array{-0x1.8p13, 0x1p12}}) {
      const auto at = [&](double dx, double dy) { return std::array{T[0] + dx, T[1] + dy}; };
      const json scene = translated_fields(
          polygon_scene({at(0, -L / 2), at(L, -L / 2), at(L, 0), at(0, 0)},
                        {at(0.5 * kH, -0.875 * kH), at(2 * kH, -3 * kH), at(0.125, -0.25 * kH)},
                        kFigureForms),
          T[0], T[1]);
      char what[96];
      std::snprintf(what, sizeof what, "tank L = %g at (%g, %g)", L, T[0], T[1]);
      same.expect(scene, what);
    }
  }
  same.print("tanks");
}

TEST(Invariance, CornersAndSlabsWithTheirCAndDFormsAnywhere) {
  // a 270 degree corner (an L-shaped tank) and a slab thinner than the support, every form
  const json all = {"Gamma", "gradGamma", "gradp:std,B,S,full,C,D", "divu:full,B,C"};
  struct Shape {
    const char* name;
    std::vector<std::array<double, 2>> vertices, points;
  };
  const double a = 0x1p4;
  const std::vector<Shape> shapes = {{"270 degree corner",
                                      {{-a, -a}, {a, -a}, {a, 0}, {0, 0}, {0, a}, {-a, a}},
                                      {{0.5 * kH, -0.5 * kH}, {-kH, kH}}},
                                     {"slab 0.5 delta thick",
                                      {{-a, -1.5 * kH}, {a, -1.5 * kH}, {a, 0}, {-a, 0}},
                                      {{0.0, -0.75 * kH}}}};
  SameResults same;
  for (const Shape& s : shapes) {
    same.start();
    for (std::array<double, 2> T : {std::array{0.0, 0.0}, std::array{0x1p14, -0x1p13}}) {
      auto moved = [&](std::vector<std::array<double, 2>> v) {
        for (auto& p : v) p = {p[0] + T[0], p[1] + T[1]};
        return v;
      };
      same.expect(
          translated_fields(polygon_scene(moved(s.vertices), moved(s.points), all), T[0], T[1]),
          s.name);
    }
  }
  same.print("corner, slab");
}

TEST(Invariance, DropsAndCavitiesAnywhere) {
  SameResults same;
  for (const char* fluid : {"inside", "outside"}) {
    same.start();
    for (std::array<double, 2> T :
         {std::array{0.0, 0.0}, std::array{0x1p14, 0x1p13}, std::array{-0x1p12, 0x1p14}}) {
      const double R = 0x1p-1, s = std::string(fluid) == "inside" ? -1 : 1;
      const json scene = translated_fields(
          {{"kernel", {{"type", "gaussian"}, {"h", kH}, {"b", 3}}},
           {"surface",
            {{"type", "disc"}, {"center", {T[0], T[1]}}, {"radius", R}, {"fluid", fluid}}},
           {"points",
            {{T[0], T[1] + R + s * 0.5 * kH}, {T[0] + 0.375, T[1] + (s < 0 ? 0.25 : 0.375)}}},
           {"quantities", {"Gamma", "gradGamma", "gradp:std,B,S,C,D", "divu:full,B,C"}}},
          T[0], T[1]);
      same.expect(scene, std::string("disc, fluid ") + fluid);
    }
  }
  same.print("discs");
}

TEST(Invariance, WavesAnywhere) {
  // y = level + A sin(k x + phase): moved by T, the phase by -k T (exact: k, T dyadic), the
  // level by T[1]; the support (delta = 0.0234) meets about a third of a wavelength
  const double A = 0x1.4p-5, k = 8.0, phase = 0.25;
  SameResults same;
  for (std::array<double, 2> T :
       {std::array{0.0, 0.0}, std::array{0x1p14, 0x1p13}, std::array{-0x1.8p14, -0x1p12}}) {
    const json scene = translated_fields(
        {{"kernel", {{"type", "gaussian"}, {"h", kH}, {"b", 3}}},
         {"surface",
          {{"type", "wave"},
           {"amplitude", A},
           {"wavenumber", k},
           {"phase", phase - k * T[0]},
           {"level", T[1]}}},
         {"points", {{T[0] + 0.5, T[1] - 0x1.8p-5}, {T[0] + 0.1875, T[1] + 0x1p-6}}},
         {"quantities", kFigureForms}},
        T[0], T[1]);
    same.expect(scene, "wave");
  }
  same.print("waves");
}

TEST(Invariance, WaveCAndDFormsAnywhere) {
  const double A = 0x1.4p-5, k = 8.0, phase = 0.25;
  SameResults same;
  for (std::array<double, 2> T : {std::array{0.0, 0.0}, std::array{0x1p14, 0x1p13}}) {
    const json scene = translated_fields({{"kernel", {{"type", "gaussian"}, {"h", kH}, {"b", 3}}},
                                          {"surface",
                                           {{"type", "wave"},
                                            {"amplitude", A},
                                            {"wavenumber", k},
                                            {"phase", phase - k * T[0]},
                                            {"level", T[1]}}},
                                          {"points", {{T[0] + 0.5, T[1] - 0x1.8p-5}}},
                                          {"quantities", {"gradp:C,D", "divu:C"}}},
                                         T[0], T[1]);
    same.expect(scene, "wave C and D");
  }
  same.print("wave C, D");
}

TEST(Invariance, FlatSurfaceAnywhereAlongIt) {
  SameResults same;
  for (double T : {0.0, 0x1p14, -0x1.8p16}) {
    const json scene = translated_fields(
        {{"kernel", {{"type", "gaussian"}, {"h", kH}, {"b", 3}}},
         {"points", {{T + 0.25, -0.5 * kH}, {T, -2.5 * kH}}},
         {"quantities", {"Gamma", "gradGamma", "gradp:std,B,S,C,D", "divu:full,B,C"}}},
        T, 0.0);
    same.expect(scene, "flat");
  }
  same.print("flat");
}

// ---- the error-free offsets against float128 ----------------------------------------------

TEST(ExactOffsets, ReducedPhaseWithinAFewUlpOfPiAgainstFloat128) {
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(-1, 1);
  const __float128 pi = 4 * atanq(1), two_pi = 2 * pi;
  double worst = 0;
  for (int n = 0; n < 20000; ++n) {
    const double k = std::ldexp(1 + std::abs(u(rng)), int(8 * u(rng)));
    const double X = std::ldexp(u(rng), int(24 * std::abs(u(rng))));
    const double phi = 4 * u(rng);
    const __float128 exact = __float128(k) * X + phi;  // a 106-bit product and a sum: exact
    __float128 r = fmodq(exact, two_pi);
    if (r > pi) r -= two_pi;
    if (r < -pi) r += two_pi;
    const DoubleDouble got = reduced_phase(k, X, phi);
    __float128 diff = (__float128(got.hi) + got.lo) - r;
    // the two reductions may land a whole turn apart at +-pi
    if (fabsq(diff) > 1) diff = fabsq(diff) - two_pi;
    worst = std::max(worst, double(fabsq(diff)));
  }
  std::printf("reduced phase: worst error %.3g rad\n", worst);
  EXPECT_LE(worst, 4 * 0x1p-52);  // a few ulp of pi, for |k X| up to 2^32
}

TEST(ExactOffsets, SideDistanceFromTheExactInputsAgainstFloat128) {
  // a long side far from the origin and points within 1e-12 .. 1 of it: x's signed distance c
  // from the side's line to a few eps of itself plus 2^-100 |x - a| (the double-double cross
  // product's rounding: 1e-25 of a side 1e5 long), where the double formula errs by eps |x|
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> u(-1, 1);
  double worst = 0;
  for (int n = 0; n < 20000; ++n) {
    const std::array<double, 2> a{1e6 * u(rng), 1e6 * u(rng)};
    const std::array<double, 2> b{a[0] + 1e5 * u(rng), a[1] + 1e5 * u(rng)};
    const double t = std::abs(u(rng)), off = std::ldexp(u(rng), -int(40 * std::abs(u(rng))));
    const std::array<double, 2> x{a[0] + t * (b[0] - a[0]) - off * (b[1] - a[1]) * 1e-5,
                                  a[1] + t * (b[1] - a[1]) + off * (b[0] - a[0]) * 1e-5};
    const PolygonFrame frame({a, b, {a[0] - 1e5, a[1] + 1e5}}, x, 1e30);
    const FrameSide* side = frame.side(0);
    ASSERT_NE(side, nullptr);
    const __float128 dx = __float128(b[0]) - a[0], dy = __float128(b[1]) - a[1];
    const __float128 wx = __float128(x[0]) - a[0], wy = __float128(x[1]) - a[1];
    const __float128 c = (dx * wy - dy * wx) / sqrtq(dx * dx + dy * dy);
    const double allowed =
        4 * 0x1p-52 * double(fabsq(c)) + 0x1p-100 * double(sqrtq(wx * wx + wy * wy));
    worst = std::max(worst, double(fabsq(side->line.c - c)) / allowed);
  }
  std::printf("side distance: worst error %.3g of (4 eps |c| + 2^-100 |x - a|)\n", worst);
  EXPECT_LE(worst, 1.0);
}

}  // namespace
}  // namespace fsq
