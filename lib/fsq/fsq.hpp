// fsq's C++ interface in one header (docs/library.md): describe a problem with value types,
// evaluate it at a batch of points, read values and error estimates from contiguous arrays.
//
//   fsq::Problem problem;
//   problem.kernel = {"wendland_c2", 0.05};
//   problem.surface = fsq::DiscSurface{{0.0, 0.0}, 1.0, true};
//   problem.p = "1 - y";      // or a fsq::Polynomial2 by its coefficients
//   problem.quantities = {"Gamma", "gradGamma", "gradp:S"};
//   const fsq::Batch b = fsq::evaluate(problem, points);
//   b.at("Gamma").value[i], b.at("gradp:S").value[2 * i + 1], b.reached[i]
//
// Version: kVersion, the project's (CMakeLists.txt; a test keeps the two equal).
// Errors: bad input throws fsq::SceneError carrying the one-line message `fsq eval` prints for the
// same scene, less its "fsq: " (the field named: "scene: kernel.h: must be positive"; where the
// input has several faults, the first reported may differ: the points are checked last). A point
// whose estimate misses the tolerance is not an error: reached[i] is false (fsq eval's exit 2).
// Threads: evaluate() may run in many threads at once (it shares nothing mutable); each call runs
// its points in parallel with OpenMP, every point written to its own slot by the same code, so the
// result is bit-identical for any number of threads.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "fsq/fields/polynomial.hpp"
#include "fsq/geometry/surface.hpp"
#include "fsq/oracle/scene.hpp"

namespace fsq {

inline constexpr const char* kVersion = "0.1.0";

/// A kernel by its scene name (gaussian, wendland_c2, wendland_c4, wendland_c6, cubic_spline,
/// quintic_spline, lucy: fsq/kernels/kernel.hpp), smoothing length h and, for the Gaussian, b
/// (its support b h).
struct KernelChoice {
  std::string type = "gaussian";
  double h = 1.0;
  double b = 3.0;
};

/// A polynomial field: an expression in x and y as a scene writes it ("-y*(1 + x)"), or a
/// polynomial by its coefficients (Polynomial2::set_coeff), written out in the digits that read
/// back as the same doubles (Polynomial2::to_string): both reach the oracle as the same scene.
struct Field {
  // implicit, so that problem.p = "1 - y" and problem.p = polynomial both read as a scene does
  Field(const char* text) : expression(text) {}
  Field(std::string text) : expression(std::move(text)) {}
  Field(const Polynomial2& polynomial) : expression(polynomial.to_string()) {}
  std::string expression;
};

/// What to compute, as a scene says it (docs/scenes.md) without the points.
struct Problem {
  KernelChoice kernel;
  Surface surface = FlatSurface{};
  Field p = "-y";                     ///< the pressure field
  std::array<Field, 2> u{"x", "-y"};  ///< the velocity field
  /// "Gamma", "gradGamma", "gradGamma_surface", "p", "gradp:<forms>", "divu:<forms>"; empty:
  /// every quantity the surface computes by default.
  std::vector<std::string> quantities;
  double tolerance = kDefaultTolerance;
};

/// One quantity at every point: components values a point (1, or 2 for a vector), point-major,
/// and one error bound a point (for a vector, on its largest component).
struct Column {
  std::size_t components = 1;
  std::vector<double> value, error;
};

/// The results of a batch, one slot a point in input order.
struct Batch {
  std::size_t size = 0;
  /// by name: "Gamma", "gradGamma", "gradGamma_surface", "p", "gradp:<form>", "divu:<form>"
  std::map<std::string, Column> columns;
  /// the fields' exact values at the points: "p" (1), "gradp" (2), "divu" (1), where asked
  std::map<std::string, std::vector<double>> exact;
  std::vector<std::uint8_t> reached;   ///< 1: every estimate of the point within the tolerance
  std::vector<double> worst_relative;  ///< the largest error / max(|value|, natural scale)
  std::vector<int> evaluations;        ///< kernel-moment evaluations spent on the point
  const Column& at(const std::string& name) const;
  bool all_reached() const;
};

/// The problem at every point (in the fluid or on its surface). threads <= 0: OpenMP's default.
Batch evaluate(const Problem& problem, std::span<const std::array<double, 2>> points,
               int threads = 0);

/// The scene the problem and points make, validated as `fsq eval` validates a scene file.
Scene make_scene(const Problem& problem, std::span<const std::array<double, 2>> points);

}  // namespace fsq
