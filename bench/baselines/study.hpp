// The configuration of the work-precision study (issue 6), shared by `fsq bench` and the Google
// Benchmark binary: Gaussian h = 1, b = 3, point x0 = 0.3 h at depths d/h, the "quadratic"
// fields of tests/reference/SPEC.md, and fsq itself as a method (scene, value extraction).
#pragma once

#include <array>
#include <memory>
#include <nlohmann/json.hpp>
#include <vector>

#include "fsq/flat_oracle.hpp"
#include "fsq/gamma_table.hpp"
#include "problem.hpp"

namespace fsq::bench::study {

inline constexpr double kH = 1.0, kB = 3.0, kX0 = 0.3;
inline constexpr const char* kP = "-y*(1 + x + y)";
inline constexpr const char* kU = "x^2 + x*y + y^2";
inline constexpr const char* kV = "x^2 - 2*x*y + y^2";
inline const std::vector<double> kDepths = {0.0, 0.5, 1.0, 2.0, 2.99};  // d/h

/// The point at depth d/h (y = 0, not -0, on the surface).
std::array<double, 2> point(double d_over_h);
Fields fields();
AnyKernel kernel();
/// A scene of the study's kernel and fields at these points, for these scene quantities.
nlohmann::json scene_json(const std::vector<std::array<double, 2>>& points, const nlohmann::json& quantities,
                          double tolerance);
/// The scene quantity that computes q ("Gamma", "gradGamma_volume", "gradp:B", ...).
const char* scene_quantity(Quantity q);
/// q's value in an oracle result; *estimate gets fsq's error estimate.
std::array<double, 2> fsq_value(const PointResult& r, Quantity q, double* estimate);
/// Gamma(x*) of the flat surface from fsq's table (the C-form baselines' provider).
GammaStar table_gamma_star(const FlatGammaTable& table);
/// The problem of q at depth d/h with the table's Gamma(x*).
Problem problem(Quantity q, double d_over_h, const FlatGammaTable& table);

}  // namespace fsq::bench::study
