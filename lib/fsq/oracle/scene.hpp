// A scene: what a user asks fsq to compute (docs/scenes.md), read from JSON and validated.
//
//   {"kernel": {"type": "gaussian", "h": 0.05, "b": 3},     // or wendland_c2 / cubic_spline
//    "surface": {"type": "flat"},                             // or disc, polygon, wave
//    (surface.hpp) "points": [[0, -0.02], [0, -0.05]],                      // or "sweep": {"x": 0,
//    "y": [-0.15, 0], "n": 31}
//                                                             //  or {"from": [x, y], "to": [x, y],
//                                                             "n": 31}
//    "p": "-y*(1 + x + y)", "u": ["x^2 + x*y + y^2", "x^2 - 2*x*y + y^2"],
//    "quantities": ["Gamma", "gradGamma", "p", "gradp:std,B,S,C,D", "divu:full,B,C"],
//    "tolerance": 1e-13}
//
// Defaults: b = 3, p = "-y", u = ["x", "-y"], every quantity, tolerance kDefaultTolerance (1e-13).
// Every problem is reported as a SceneError whose message names the field ("kernel.h",
// "points[2]").
#pragma once

#include <array>
#include <cstddef>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "fsq/fields/polynomial.hpp"
#include "fsq/geometry/surface.hpp"
#include "fsq/kernels/kernel.hpp"
#include "fsq/operators/operators.hpp"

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

/// Evenly spaced points from + (to - from) i / (n - 1), the ends exact: made one at a time, so a
/// sweep of 10^7 points takes no memory. {"x": x, "y": [y0, y1]} is from (x, y0) to (x, y1).
struct Sweep {
  std::array<double, 2> from{}, to{};
  std::size_t n = 0;
  std::array<double, 2> at(std::size_t i) const;
};

/// The tolerance of a scene that gives none: every estimate within it of its natural scale.
inline constexpr double kDefaultTolerance = 1e-13;
/// The smallest tolerance fsq accepts: the round-off floor of its estimates is a few eps.
inline constexpr double kMinTolerance = 1e-15;
/// The Gaussian's b and the kernels' h that fsq accepts: where its error estimates are checked to
/// bound the error (docs/accuracy.md). b: the paper's b = O(1); outside [1, 10] the round-off of
/// the closed-form moments of the full disc, growing as 1/b^2 below and b^2 above, exceeds their
/// estimate. h: a length scale; the closed-form checks (Gamma = 1/2, 1, grad p of a linear p) hold
/// for 1e-40 <= h <= 1e60, and at h = 1e100 grad Gamma ~ 1/h underflows to 0: the limits keep ten
/// decades of margin.
inline constexpr double kMinB = 1.0, kMaxB = 10.0;
inline constexpr double kMinH = 1e-30, kMaxH = 1e30;
/// The most points a sweep may ask for: a guard against a typo (n = 1e12 would run for weeks);
/// the points are streamed, so the limit is one of time, not memory.
inline constexpr long long kMaxSweepPoints = 10'000'000;
/// The steepest wave fsq accepts (A k; a real wave breaks at ~0.45, so this leaves room for
/// every physical one).
inline constexpr double kMaxWaveSteepness = 1.0;
/// The highest degree of p and u: a field of degree n needs its moments to order n + 1 (its
/// gradient and divergence forms), which the moment tables (kMaxRadialOrder) serve with a margin.
inline constexpr int kMaxFieldDegree = 19;
static_assert(kMaxFieldDegree + 1 <= kMaxRadialOrder);

struct Scene {
  AnyKernel kernel = GaussianKernel(1.0, 3.0);
  std::string kernel_type = "gaussian";
  Surface surface = FlatSurface{};
  double h = 1.0, b = 3.0;
  std::vector<std::array<double, 2>> points;  ///< the points listed ("points"); empty for a sweep
  std::optional<Sweep> sweep;                 ///< the "sweep", if the scene gives one
  std::size_t point_count() const { return sweep ? sweep->n : points.size(); }
  std::array<double, 2> point(std::size_t i) const { return sweep ? sweep->at(i) : points[i]; }
  /// Every point, made (a sweep's too): for code that wants them at once.
  std::vector<std::array<double, 2>> all_points() const {
    std::vector<std::array<double, 2>> out;
    for (std::size_t i = 0; i < point_count(); ++i) out.push_back(point(i));
    return out;
  }
  std::string p_text = "-y";
  std::array<std::string, 2> u_text{"x", "-y"};
  Polynomial2 p, u, v;
  Request request;
  double tolerance = kDefaultTolerance;
};

Scene parse_scene(const nlohmann::json& j);
Surface parse_surface(const nlohmann::json& surface);  ///< the "surface" object
Scene parse_scene_text(const std::string& text);  ///< also reports malformed JSON as SceneError
/// Gives the scene these points instead of its own, checked as a scene's "points" are: each
/// coordinate finite ("points[i][k]: must be finite"), each point in the fluid (named as
/// "points[i]"), none missing ("points: is empty").
void set_points(Scene& s, std::span<const std::array<double, 2>> points);

std::string gradient_form_name(GradientForm f);
std::string divergence_form_name(DivergenceForm f);

}  // namespace fsq
