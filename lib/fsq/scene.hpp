// A scene: what a user asks fsq to compute (DESIGN.md "scene"), read from JSON and validated.
//
//   {"kernel": {"type": "gaussian", "h": 0.05, "b": 3},     // or wendland_c2 / cubic_spline
//    "surface": {"type": "flat"},                             // or disc, polygon, wave (surface.hpp)
//    "points": [[0, -0.02], [0, -0.05]],                      // or "sweep": {"x": 0, "y": [-0.15, 0], "n": 31}
//                                                             //  or {"from": [x, y], "to": [x, y], "n": 31}
//    "p": "-y*(1 + x + y)", "u": ["x^2 + x*y + y^2", "x^2 - 2*x*y + y^2"],
//    "quantities": ["Gamma", "gradGamma", "p", "gradp:std,B,S,C,D", "divu:full,B,C"],
//    "tolerance": 1e-13}
//
// Defaults: b = 3, p = "-y", u = ["x", "-y"], every quantity, tolerance 1e-13.
// Every problem is reported as a SceneError whose message names the field ("kernel.h", "points[2]").
#pragma once

#include <array>
#include <nlohmann/json_fwd.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "fsq/kernel.hpp"
#include "fsq/operators.hpp"
#include "fsq/polynomial.hpp"
#include "fsq/surface.hpp"

namespace fsq {

class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Which quantities to compute; nothing else is.
struct Request {
  bool gamma = false, grad_gamma = false, grad_gamma_surface = false, p_mean = false;
  std::vector<GradientForm> gradp;
  std::vector<DivergenceForm> divu;
  bool needs_inverse_gamma() const;
};

struct Scene {
  AnyKernel kernel = GaussianKernel(1.0, 3.0);
  std::string kernel_type = "gaussian";
  Surface surface = FlatSurface{};
  double h = 1.0, b = 3.0;
  std::vector<std::array<double, 2>> points;
  std::string p_text = "-y";
  std::array<std::string, 2> u_text{"x", "-y"};
  Polynomial2 p, u, v;
  Request request;
  double tolerance = 1e-13;
};

/// The smallest tolerance fsq accepts: the round-off floor of its estimates is a few eps.
inline constexpr double kMinTolerance = 1e-15;

Scene parse_scene(const nlohmann::json& j);
Surface parse_surface(const nlohmann::json& surface);  ///< the "surface" object
Scene parse_scene_text(const std::string& text);  ///< also reports malformed JSON as SceneError

std::string gradient_form_name(GradientForm f);
std::string divergence_form_name(DivergenceForm f);

}  // namespace fsq
