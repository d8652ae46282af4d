#include "study.hpp"

#include "fsq/expression.hpp"

namespace fsq::bench::study {

std::array<double, 2> point(double d_over_h) { return {kX0 * kH, d_over_h > 0 ? -d_over_h * kH : 0.0}; }

Fields fields() { return {parse_polynomial(kP), parse_polynomial(kU), parse_polynomial(kV)}; }

AnyKernel kernel() { return GaussianKernel(kH, kB); }

nlohmann::json scene_json(const std::vector<std::array<double, 2>>& points, const nlohmann::json& quantities,
                          double tolerance) {
  nlohmann::json pts = nlohmann::json::array();
  for (const auto& p : points) pts.push_back({p[0], p[1]});
  return {{"kernel", {{"type", "gaussian"}, {"h", kH}, {"b", kB}}},
          {"points", pts},
          {"p", kP},
          {"u", {kU, kV}},
          {"quantities", quantities},
          {"tolerance", tolerance}};
}

const char* scene_quantity(Quantity q) {
  switch (q) {
    case Quantity::Gamma: return "Gamma";
    case Quantity::gradGamma: return "gradGamma_volume";
    case Quantity::gradp_B: return "gradp:B";
    case Quantity::gradp_C: return "gradp:C";
    case Quantity::divu_full: return "divu:full";
    case Quantity::divu_C: return "divu:C";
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
    case Quantity::Gamma: return sca(*r.gamma);
    case Quantity::gradGamma: return vec(*r.grad_gamma);
    case Quantity::gradp_B:
    case Quantity::gradp_C: return vec(r.gradp.at(0).second);
    case Quantity::divu_full:
    case Quantity::divu_C: return sca(r.divu.at(0).second);
  }
  return {};
}

GammaStar table_gamma_star(const FlatGammaTable& table) {
  const FlatGammaTable* t = &table;
  return [t](double, double ys) { return t->gamma(-ys); };  // the flat surface: Gamma at depth -y*
}

Problem problem(Quantity q, double d_over_h, const FlatGammaTable& table) {
  return {q, kernel(), fields(), std::make_shared<FlatGeometry>(point(d_over_h), kB * kH), table_gamma_star(table)};
}

}  // namespace fsq::bench::study
