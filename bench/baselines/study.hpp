// The configuration of the work-precision study, shared by `fsq bench` and the Google
// Benchmark binary: Gaussian h = 1, b = 3, point x0 = 0.3 h at depths d/h, the "quadratic"
// fields of tools/reference/SPEC.md, and fsq itself as a method (scene, value extraction).
#pragma once

#include <array>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "fsq/moments/gamma_table.hpp"
#include "fsq/oracle/oracle.hpp"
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

// The curved rows (a drop and a wave point): Gaussian h = 0.1, b = 3 (delta = 0.3),
// the same fields; the drop is the disc of tools/reference/CURVED_SPEC.md (centre (0.1, -0.2),
// R = 1 >= delta, fluid inside), its points on the ray at angle 0.7 at radius R - d; the wave is
// y = 0.04 sin(10 x + 0.3), fluid below, its points at x = 0.2, a vertical distance d below it.
// Reference: reference_data/bench_curved_gaussian_h0.1_b3.csv (group "bench" of
// tools/reference/fsq_curved_reference, C forms included). The drop's C forms take Gamma(x*) from
// fsq's disc table (drop_gamma_table), the wave's from fsq's support_moments (wave_gamma_star).
inline const std::vector<std::string> kGeometries = {"flat", "drop", "wave"};
inline constexpr double kCurvedH = 0.1;
/// The study's point of `geometry` at depth d/h (the same doubles as the reference's).
std::array<double, 2> point(const std::string& geometry, double d_over_h);
AnyKernel kernel(const std::string& geometry);
/// The baselines' geometry at x.
std::shared_ptr<const Geometry> geometry(const std::string& geometry, std::array<double, 2> x);
/// The wave's C rows are in the study: reference_data/bench_curved_gaussian_h0.1_b3.csv holds them
/// (tools/reference/fsq_curved_reference --group bench; its cost: tools/reference/BENCH.md).
inline constexpr bool kWaveCForms = true;
/// Whether the study has quantity q on `geometry` (every quantity on each of kGeometries; the
/// wave's C forms when kWaveCForms).
bool has_quantity(const std::string& geometry, Quantity q);
/// A scene of the study's kernel, surface and fields at these points, for these scene quantities.
nlohmann::json scene_json(const std::vector<std::array<double, 2>>& points,
                          const nlohmann::json& quantities, double tolerance,
                          const std::string& geometry = "flat");
/// The scene quantity that computes q ("Gamma", "gradGamma_volume", "gradp:B", ...).
const char* scene_quantity(Quantity q);
/// q's value in an oracle result; *estimate gets fsq's error estimate.
std::array<double, 2> fsq_value(const PointResult& r, Quantity q, double* estimate);
/// Gamma(x*) of the flat surface from fsq's table (the C-form baselines' provider).
GammaStar table_gamma_star(const FlatGammaTable& table);
/// The problem of q at depth d/h with the table's Gamma(x*).
Problem problem(Quantity q, double d_over_h, const FlatGammaTable& table);
/// Gamma(depth) of the drop, tabulated as fsq's Oracle does for its C/D forms (GammaTable sampled
/// by disc_gamma_complement): the C-form baselines' Gamma(x*) provider on the drop.
std::unique_ptr<GammaTable> drop_gamma_table();
/// Gamma(x*) of the drop from that table (depth R - |x* - c|, clamped at 0).
GammaStar drop_gamma_star(const GammaTable& table);
/// Gamma(x*) under the wave from fsq's cone decomposition (support_moments, Gamma alone, relative
/// tolerance 1e-14, as the Oracle's wave C/D path takes it; a node above the surface by rounding
/// is moved onto it): the wave's C-form baselines' provider, an adaptive quadrature a call.
GammaStar wave_gamma_star();
/// The settings of baseline m for q on `geometry` (quick: its quick settings). The wave's C forms
/// cost one support_moments call per integrand node, so there the baselines are capped (study.cpp,
/// kWaveCSettings): the nested strips to 1e-6 or 1e-8, hcubature_split to 1e-9, VEGAS at 10^3-10^4
/// calls, the lattice unchanged; none for hcubature_box and hcubature_split_nested (10^6 nodes, or
/// a nested Gamma(x*) a node: far beyond the budget).
std::vector<double> settings(const MethodInfo& m, const std::string& geometry, Quantity q,
                             bool quick);
/// The problem of q on `geometry` at depth d/h; a C form on the drop needs drop_table.
Problem curved_problem(Quantity q, const std::string& geometry, double d_over_h,
                       const GammaTable* drop_table = nullptr);

}  // namespace fsq::bench::study
