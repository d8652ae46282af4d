// Table I of Colagrossi, Antuono & Le Touzé (2009) as measured numbers (docs/paper.md#table-i):
// for each of the 12 forms, on the flat surface and on a drop, whether the error vanishes as
// h -> 0, how fast, and what it tends to when it does not.
//
// Measurement. For test fields satisfying the surface conditions (p = 0, div u = 0 on ∂Ω_F, eqs.
// 7-8) the oracle (oracle.hpp) evaluates every form at x = x0 + s h n_in, s = |y|/h = 0, 0.05,
// ..., b, where x0 is a point ON the surface and n_in the inward normal, for h = h0 2^-k. Two
// errors per h:
//   surface  e(h) = |form(x0) - exact(x0)|                     (the paper's "close to the free
//                                                               surface": x on ∂Ω_F, Appendix A)
//   layer    E(h) = max_s |form(x0 + s h n_in) - exact(...)|   (uniformly over 0 <= |y| <= δ at
//                                                               fixed y/h, Fig. 10)
// |.| is the Euclidean norm of the error vector for ∇p (both components), the absolute value for
// div u; "exact" is the analytic ∇p or div u at the same point.
//
// Fits (fit_convergence). The order is the least-squares slope of log e against log h over the
// asymptotic levels k >= fit_from (gsl_fit_linear). The limit is Richardson's on the last three
// levels for e = e_inf + C h^q: q = log2[(e_{K-2} - e_{K-1}) / (e_{K-1} - e_K)],
// e_inf = e_K - (e_{K-1} - e_K) / (2^q - 1); the same from the three levels before gives its
// uncertainty. A form is consistent when e_inf is below a tenth of its last error (a consistent
// form's e_inf is the O(h_K^2) remainder, ~h_K e_K; an inconsistent one's is ~e_K), or when every
// error is within 100 times the oracle's estimate (exact to quadrature accuracy).
//
// Theory (theory(); docs/paper.md#table-i): by Taylor expansion about x and integration by parts,
// ∫ ξ_k ∂_l W dV* = Γ δ_kl - ∫_{∂Ω_F∩B} ξ_k W n_l dS* (ξ = x* - x). With p = 0 on ∂Ω_F the
// surface term of eq. (15) vanishes, so full = std = ⟨∇p⟩ = Γ ∇p + O(h) -> ∇p/2 (eqs. 13, 20);
// B = std on the surface (p(x) = 0); S = ⟨∇p⟩/Γ = ∇p + O(h) at every depth; C = S on the surface
// (eq. 40) but C - S = p(x) ∫∇W/Γ(x*) = O(h) O(1/h) in the layer; D -> N^T ∇p with
// N_kl = ∫ ξ_k ∂_l W / Γ(x*) dV* ≠ δ_kl. div: raw = full = ⟨div u⟩ (eqs. 21-23) = O(h) at every
// depth since div u = O(h) there; B = full - ∫(u* - u)·n W dS* with the chord integral O(h) on the
// surface and (d ∂_n u_n) O(1/h) = O(1) in the layer; S = full/Γ, D = B/Γ; C -> Σ ∂_k u_l N_kl =
// ∂_t u_t (N_tt - N_nn) != 0. Every consistent form is O(h): order 1.
#pragma once

#include <array>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <vector>

#include "fsq/geometry/surface.hpp"
#include "fsq/operators/operators.hpp"

namespace fsq::table1 {

enum class Kind { gradp, divu };

/// One row of Table I: a pressure-gradient or a velocity-divergence form.
struct Form {
  Kind kind = Kind::gradp;
  GradientForm gradient = GradientForm::std;
  DivergenceForm divergence = DivergenceForm::full;
  std::string name() const;  ///< the scene's names: "gradp:C", "divu:raw"
};

/// The 12 forms: divu raw, full, B, S, C, D; gradp full, std, B, S, C, D.
std::vector<Form> forms();

enum class Geometry { flat, drop };
std::string geometry_name(Geometry g);  ///< "flat", "drop"

/// Where a geometry is probed: its surface, the point x0 on it, the inward unit normal.
struct Probe {
  Surface surface;
  std::string surface_json;  ///< the scene's "surface" object, as text
  std::array<double, 2> x0{}, inward{};
};
/// flat: y = 0, fluid below, x0 = (0.5, 0). drop: the unit disc, fluid inside, x0 at angle 0.6.
Probe probe(Geometry g);

/// A test field in scene syntax: p for the gradp rows, u = (u, v) for the divu rows.
struct TestField {
  std::string p;
  std::array<std::string, 2> u;
  std::string label(Kind k) const;  ///< "p = ..." or "u = (..., ...)"
};
/// Two fields per kind and geometry, each satisfying the surface conditions and not symmetric
/// about x0 (table1.cpp derives them).
std::vector<TestField> test_fields(Kind k, Geometry g);

struct Options {
  double h0 = 0.1;           ///< the coarsest h
  int levels = 11;           ///< h_k = h0 2^-k, k = 0 .. levels - 1 (k = 11, 12 on the drop: the
                             ///< bound of divu:raw, whose parts cancel as 1/h, nears its error)
  double b = 3.0;            ///< Gaussian support ratio δ/h (the paper's kernel, eq. B1)
  double layer_step = 0.05;  ///< s = |y|/h sampled on 0, step, ..., b
  int fit_from = 4;          ///< the asymptotic levels k >= fit_from enter the order fit
  std::vector<double> h() const;
};

/// What a sequence e(h_k) does as h -> 0.
struct Fit {
  bool consistent = false;
  bool exact = false;              ///< every error within 100x the oracle's estimate
  double order = 0.0;              ///< least-squares slope of log e vs log h over k = from .. to
  double approach_order = 0.0;     ///< Richardson's q (NaN when e is constant to round-off)
  double limit = 0.0;              ///< Richardson's e_inf (0 when exact)
  double limit_uncertainty = 0.0;  ///< |e_inf(last three) - e_inf(the three before)|
  int from = 0, to = 0;
};
/// Fits e(h) (h decreasing by 2 per level, at least 4 levels). estimate: the oracle's error
/// bound per level (same length as e), for the "exact" test.
Fit fit_convergence(const std::vector<double>& h, const std::vector<double>& e,
                    const std::vector<double>& estimate, int fit_from);

/// The measurement of one form, one field.
struct Series {
  TestField field;
  std::vector<double> surface, surface_estimate;  ///< e(h_k) and the oracle's bound on it
  std::vector<double> layer, layer_estimate;      ///< E(h_k)
  std::vector<double> layer_worst_s;              ///< the s = |y|/h where E(h_k) is attained
  /// The field's size at x0 that the limits scale with: |∇p(x0)| for ∇p, |∂_t u_t(x0)| (t the
  /// tangent; = |∂_n u_n| since div u(x0) = 0) for div u.
  double scale = 0.0;
  Fit surface_fit, layer_fit;
};

/// What the analysis above predicts (theory()) and what the paper says (paper()).
struct Prediction {
  bool surface = false, layer = false;  ///< consistent on the surface / across the layer
  double order = 1.0;                   ///< of the consistent ones
  std::string why;                      ///< one line, with equation numbers
};
Prediction theory(const Form& f);
/// The paper's verdict: Table I, or the text for the forms Table I leaves out (std: "(15) and
/// (17) will do the same", raw: "Eq. (21) converges", §III C); source says which.
struct PaperVerdict {
  bool consistent = false;
  std::string source;
};
PaperVerdict paper(const Form& f);

struct Row {
  Form form;
  Geometry geometry = Geometry::flat;
  std::string pending;         ///< non-empty: the oracle refuses the form here (its message)
  std::vector<Series> series;  ///< one per test field
  /// Over the fields: consistent if consistent for every field; order the smallest, limit the
  /// largest.
  Fit surface, layer;
};

struct Table {
  Options options;
  std::vector<Row> rows;  ///< forms() x {flat, drop}, geometry-major
};

/// Measures every row; rows whose form the oracle refuses on a geometry (SceneError) are marked
/// pending, never filled.
Table measure(const Options& opt = {});
/// One row (for tests with their own fields); fields empty: test_fields(f.kind, g).
Row measure_row(const Form& f, Geometry g, const Options& opt, std::vector<TestField> fields = {});

/// {"options": ..., "rows": [{"form", "geometry", "surface": {"consistent", "order",
/// "limit_error", ...}, "layer": {...}, "paper", "theory", "fields": [...]}]}; pending rows have
/// "pending" and null surface/layer.
nlohmann::json to_json(const Table& t);
/// The Markdown table with a header saying how it was made (`command` is quoted in it).
std::string to_markdown(const Table& t, const std::string& command);

}  // namespace fsq::table1
