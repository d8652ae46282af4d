// The oracle: every requested quantity of a scene at a point, with error estimates.
//
// Plans only what the scene asks (docs/architecture.md, "model only what a scene needs"): the
// moment orders follow the fields' degrees, and the Gamma(x*) table and the 1/Gamma(x*)-weighted
// moments are built only when a C or D form is requested. The flat surface uses its dedicated
// closed forms (flat_moments.hpp); every other surface the cone decomposition
// (support_moments.hpp).
#pragma once

#include <array>
#include <memory>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <utility>
#include <vector>

#include "fsq/moments/inverse_gamma_moments.hpp"
#include "fsq/moments/support_moments.hpp"
#include "fsq/operators/operators.hpp"
#include "fsq/oracle/scene.hpp"

namespace fsq {

struct PointResult {
  std::array<double, 2> x{};
  std::optional<ScalarEstimate> gamma, p_mean;
  std::optional<VectorEstimate> grad_gamma, grad_gamma_surface;
  double p_exact = 0.0, divu_exact = 0.0;
  std::array<double, 2> gradp_exact{};
  std::vector<std::pair<GradientForm, VectorEstimate>> gradp;
  std::vector<std::pair<DivergenceForm, ScalarEstimate>> divu;
  bool converged = true;        ///< every adaptive quadrature met its tolerance
  double worst_relative = 0.0;  ///< max over values of error / max(|value|, natural scale)
  int evaluations = 0;
};

class Oracle {
 public:
  /// Throws SceneError when the scene asks for what this surface cannot give.
  explicit Oracle(const Scene& scene);
  PointResult evaluate(std::array<double, 2> x) const;
  /// The scene's Gamma(depth) table, where its C and D forms use one (flat, disc), or nullptr.
  const GammaTable* gamma_table() const { return band_ ? band_->table() : nullptr; }
  const Scene& scene() const { return scene_; }

 private:
  struct Moments;
  PointMoments flat_point_moments(double depth, Moments& m, PointResult& out) const;
  PointMoments general_point_moments(std::array<double, 2> x, Moments& m, PointResult& out) const;
  void evaluate_forms(std::array<double, 2> x, const PointMoments& m, PointResult& out) const;

  Scene scene_;
  std::unique_ptr<const InverseGammaBand> band_;  ///< the C and D forms' band, when asked
  FlatMomentOrders orders_;
  MomentOrders support_orders_;
  bool flat_ = true;
  int inverse_gamma_order_ = -1;
  double delta_ = 0.0, rel_tol_ = 0.0;
};

nlohmann::json to_json(const PointResult& r);

}  // namespace fsq
