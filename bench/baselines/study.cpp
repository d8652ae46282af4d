#include "study.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "fsq/fields/expression.hpp"
#include "fsq/moments/disc_inverse_gamma_moments.hpp"
#include "fsq/moments/support_moments.hpp"

namespace fsq::bench::study {

std::array<double, 2> point(double d_over_h) {
  return {kX0 * kH, d_over_h > 0 ? -d_over_h * kH : 0.0};
}

Fields fields() { return {parse_polynomial(kP), parse_polynomial(kU), parse_polynomial(kV)}; }

AnyKernel kernel() { return GaussianKernel(kH, kB); }

namespace {
constexpr double kDropCx = 0.1, kDropCy = -0.2, kDropR = 1.0, kDropAngle = 0.7;
constexpr double kWaveA = 0.04, kWaveK = 10.0, kWavePhi = 0.3, kWaveX = 0.2;

nlohmann::json surface_json(const std::string& geometry) {
  if (geometry == "drop")
    return {
        {"type", "disc"}, {"center", {kDropCx, kDropCy}}, {"radius", kDropR}, {"fluid", "inside"}};
  if (geometry == "wave")
    return {{"type", "wave"}, {"amplitude", kWaveA}, {"wavenumber", kWaveK}, {"phase", kWavePhi}};
  if (geometry == "flat") return {{"type", "flat"}};
  throw std::invalid_argument("unknown geometry '" + geometry + "'");
}

double h_of(const std::string& geometry) { return geometry == "flat" ? kH : kCurvedH; }
}  // namespace

std::array<double, 2> point(const std::string& geometry, double d_over_h) {
  if (geometry == "flat") return point(d_over_h);
  if (geometry == "drop") {  // as tools/reference/curved_reference.cpp, group "bench"
    const double r = kDropR - d_over_h * kCurvedH;
    return {kDropCx + r * std::cos(kDropAngle), kDropCy + r * std::sin(kDropAngle)};
  }
  if (geometry == "wave")
    return {kWaveX, kWaveA * std::sin(kWaveK * kWaveX + kWavePhi) - d_over_h * kCurvedH};
  throw std::invalid_argument("unknown geometry '" + geometry + "'");
}

AnyKernel kernel(const std::string& geometry) { return GaussianKernel(h_of(geometry), kB); }

std::shared_ptr<const Geometry> geometry(const std::string& geometry, std::array<double, 2> x) {
  const double delta = kB * h_of(geometry);
  if (geometry == "flat") return std::make_shared<FlatGeometry>(x, delta);
  if (geometry == "drop")
    return std::make_shared<DiscGeometry>(x, delta, std::array{kDropCx, kDropCy}, kDropR);
  if (geometry == "wave") return std::make_shared<WaveGeometry>(x, delta, kWaveA, kWaveK, kWavePhi);
  throw std::invalid_argument("unknown geometry '" + geometry + "'");
}

bool has_quantity(const std::string& geometry, Quantity q) {
  if (geometry == "wave" && needs_gamma_star(q) && !kWaveCForms) return false;
  return std::find(kGeometries.begin(), kGeometries.end(), geometry) != kGeometries.end();
}

nlohmann::json scene_json(const std::vector<std::array<double, 2>>& points,
                          const nlohmann::json& quantities, double tolerance,
                          const std::string& geometry) {
  nlohmann::json pts = nlohmann::json::array();
  for (const auto& p : points) pts.push_back({p[0], p[1]});
  return {{"kernel", {{"type", "gaussian"}, {"h", h_of(geometry)}, {"b", kB}}},
          {"surface", surface_json(geometry)},
          {"points", pts},
          {"p", kP},
          {"u", {kU, kV}},
          {"quantities", quantities},
          {"tolerance", tolerance}};
}

const char* scene_quantity(Quantity q) {
  switch (q) {
    case Quantity::Gamma:
      return "Gamma";
    case Quantity::gradGamma:
      return "gradGamma_volume";
    case Quantity::gradp_B:
      return "gradp:B";
    case Quantity::gradp_C:
      return "gradp:C";
    case Quantity::divu_full:
      return "divu:full";
    case Quantity::divu_C:
      return "divu:C";
  }
  return "";
}

std::array<double, 2> fsq_value(const PointResult& r, Quantity q, double* estimate) {
  auto vec = [&](const VectorEstimate& e) {
    *estimate = e.error;
    return e.value;
  };
  auto sca = [&](const ScalarEstimate& e) {
    *estimate = e.error;
    return std::array<double, 2>{e.value, 0.0};
  };
  switch (q) {
    case Quantity::Gamma:
      return sca(*r.gamma);
    case Quantity::gradGamma:
      return vec(*r.grad_gamma);
    case Quantity::gradp_B:
    case Quantity::gradp_C:
      return vec(r.gradp.at(0).second);
    case Quantity::divu_full:
    case Quantity::divu_C:
      return sca(r.divu.at(0).second);
  }
  return {};
}

GammaStar table_gamma_star(const FlatGammaTable& table) {
  const FlatGammaTable* t = &table;
  return [t](double, double ys) { return t->gamma(-ys); };  // the flat surface: Gamma at depth -y*
}

Problem problem(Quantity q, double d_over_h, const FlatGammaTable& table) {
  return {q, kernel(), fields(), std::make_shared<FlatGeometry>(point(d_over_h), kB * kH),
          table_gamma_star(table)};
}

std::unique_ptr<GammaTable> drop_gamma_table() {
  const AnyKernel k = kernel("drop");
  const DiscSurface disc{{kDropCx, kDropCy}, kDropR, true};
  return std::make_unique<GammaTable>(k, [k, disc](double depth) {
    const auto [complement, error] = disc_gamma_complement(k, disc, depth);
    return std::pair{1.0 - complement, error};
  });
}

GammaStar drop_gamma_star(const GammaTable& table) {
  const GammaTable* t = &table;
  return [t](double xs, double ys) {
    const double depth = kDropR - std::hypot(xs - kDropCx, ys - kDropCy);
    return t->gamma(std::max(depth, 0.0));
  };
}

GammaStar wave_gamma_star() {
  const AnyKernel k = kernel("wave");
  const Surface wave = WaveSurface{kWaveA, kWaveK, kWavePhi};
  return [k, wave](double xs, double ys) {
    const Vec2 p{xs, std::min(ys, kWaveA * std::sin(kWaveK * xs + kWavePhi))};
    return support_moments(k, wave, p, MomentOrders{0, -1, -1}, 1e-14).W.value(0, 0);
  };
}

namespace {
// The wave's C forms: settings per baseline (loosest first; the budget stops each method at the
// first setting above it, as everywhere). Absent: skipped there (hcubature_box,
// hcubature_split_nested).
const std::map<std::string, std::vector<double>> kWaveCSettings = {
    {"hcubature_split", {1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9}},
    {"gsl_cquad", {1e-4, 1e-6, 1e-8}},
    {"boost_gauss_kronrod", {1e-4, 1e-6, 1e-8}},
    {"boost_tanh_sinh",
     {1e-4, 1e-6}},  // 1e-4 already reaches ~1e-12; 1e-6 costs several times more
    {"gsl_vegas", {1e3, 1e4}},
    {"particle_lattice", {1.33, 2, 4, 8, 16, 32}},
};
}  // namespace

std::vector<double> settings(const MethodInfo& m, const std::string& geometry, Quantity q,
                             bool quick) {
  if (geometry != "wave" || !needs_gamma_star(q)) return quick ? m.quick_settings : m.settings;
  const auto it = kWaveCSettings.find(m.name);
  if (it == kWaveCSettings.end()) return {};
  if (quick)
    return m.name == "particle_lattice" ? m.quick_settings
                                        : std::vector<double>{it->second.front()};
  return it->second;
}

Problem curved_problem(Quantity q, const std::string& g, double d_over_h,
                       const GammaTable* drop_table) {
  if (!has_quantity(g, q)) throw std::invalid_argument("no " + quantity_name(q) + " on the " + g);
  if (!needs_gamma_star(q)) return {q, kernel(g), fields(), geometry(g, point(g, d_over_h))};
  if (g == "wave")
    return {q, kernel(g), fields(), geometry(g, point(g, d_over_h)), wave_gamma_star()};
  if (drop_table == nullptr)
    throw std::invalid_argument("the drop's " + quantity_name(q) + " needs its Gamma table");
  return {q, kernel(g), fields(), geometry(g, point(g, d_over_h)), drop_gamma_star(*drop_table)};
}

}  // namespace fsq::bench::study
