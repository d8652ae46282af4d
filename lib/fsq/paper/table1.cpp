#include "fsq/paper/table1.hpp"

#include <gsl/gsl_fit.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string_view>

#include "fsq/fields/expression.hpp"
#include "fsq/fields/polynomial.hpp"
#include "fsq/numerics/format.hpp"
#include "fsq/oracle/oracle.hpp"
#include "fsq/oracle/scene.hpp"

namespace fsq::table1 {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// An error within this many times the oracle's bound is indistinguishable from zero.
constexpr double kExactFactor = 100.0;
// Consistent: the extrapolated limit below this fraction of the last error (see the header).
constexpr double kLimitFraction = 0.1;
// The drop's probe point: angle 0.6 rad on the unit circle (no symmetry axis of the fields).
constexpr double kDropAngle = 0.6;

Form gradp(GradientForm g) { return {Kind::gradp, g, DivergenceForm::full}; }
Form divu(DivergenceForm d) { return {Kind::divu, GradientForm::std, d}; }

std::string number(double v, const char* format = "%.3g") {
  if (std::isnan(v)) return "–";
  if (std::string_view(format) == "%.4f" && std::abs(v) < 5e-5) v = 0.0;  // no "-0.0000"
  return format_number(format, v);
}

// The error of one form at one oracle point, and the oracle's bound on it: the Euclidean norm of
// the error vector for ∇p (a component bound e gives a norm bound sqrt(2) e), |.| for div u.
std::array<double, 2> point_error(const Form& f, const PointResult& r) {
  if (f.kind == Kind::gradp) {
    for (const auto& [form, est] : r.gradp)
      if (form == f.gradient)
        return {std::hypot(est.value[0] - r.gradp_exact[0], est.value[1] - r.gradp_exact[1]),
                std::sqrt(2.0) * est.error};
  } else {
    for (const auto& [form, est] : r.divu)
      if (form == f.divergence) return {std::abs(est.value - r.divu_exact), est.error};
  }
  throw std::logic_error("table1: the oracle did not return " + f.name());
}

// The scene of one form, one field, one h: the points x0 + s h n_in, s = 0, step, ..., b.
Scene make_scene(const Form& f, const Probe& pr, const TestField& field, double h,
                 const Options& opt) {
  nlohmann::json pts = nlohmann::json::array();
  const int n = int(std::lround(opt.b / opt.layer_step));
  for (int j = 0; j <= n; ++j) {
    const double s = std::min(opt.b, j * opt.layer_step);
    pts.push_back({pr.x0[0] + s * h * pr.inward[0], pr.x0[1] + s * h * pr.inward[1]});
  }
  nlohmann::json j = {{"kernel", {{"type", "gaussian"}, {"h", h}, {"b", opt.b}}},
                      {"surface", nlohmann::json::parse(pr.surface_json)},
                      {"points", pts},
                      {"quantities", {f.name()}}};
  if (f.kind == Kind::gradp)
    j["p"] = field.p;
  else
    j["u"] = {field.u[0], field.u[1]};
  return parse_scene(j);
}

// |∇p(x0)|, or |t·(∇u)·t| at x0 (t = the tangent, (∇u)_kl = ∂_k u_l).
double field_scale(Kind k, const Probe& pr, const TestField& field) {
  const auto [x, y] = pr.x0;
  if (k == Kind::gradp) {
    const Polynomial2 p = parse_polynomial(field.p);
    return std::hypot(p.dx()(x, y), p.dy()(x, y));
  }
  const Polynomial2 u = parse_polynomial(field.u[0]), v = parse_polynomial(field.u[1]);
  const double tx = pr.inward[1], ty = -pr.inward[0];
  return std::abs(tx * tx * u.dx()(x, y) + tx * ty * (v.dx()(x, y) + u.dy()(x, y)) +
                  ty * ty * v.dy()(x, y));
}

Series measure_series(const Form& f, const Probe& pr, const TestField& field, const Options& opt) {
  Series s;
  s.field = field;
  s.scale = field_scale(f.kind, pr, field);
  for (double h : opt.h()) {
    const Scene scene = make_scene(f, pr, field, h, opt);  // SceneError: the caller marks pending
    const Oracle oracle(scene);
    double worst = -1, worst_estimate = 0, worst_s = 0;
    for (std::size_t j = 0; j < scene.points.size(); ++j) {
      const PointResult r = oracle.evaluate(scene.points[j]);
      const auto [e, bound] = point_error(f, r);
      const double bound_or_inf = r.converged ? bound : std::numeric_limits<double>::infinity();
      if (j == 0) {
        s.surface.push_back(e);
        s.surface_estimate.push_back(bound_or_inf);
      }
      if (e > worst) {
        worst = e;
        worst_estimate = bound_or_inf;
        worst_s = std::min(opt.b, double(j) * opt.layer_step);
      }
    }
    s.layer.push_back(worst);
    s.layer_estimate.push_back(worst_estimate);
    s.layer_worst_s.push_back(worst_s);
  }
  s.surface_fit = fit_convergence(opt.h(), s.surface, s.surface_estimate, opt.fit_from);
  s.layer_fit = fit_convergence(opt.h(), s.layer, s.layer_estimate, opt.fit_from);
  return s;
}

// The row's verdict over its fields: consistent for every field; the worst order and limit.
Fit combine(const std::vector<Series>& series, Fit Series::*which) {
  Fit out = series.front().*which;
  for (const Series& s : series) {
    const Fit& f = s.*which;
    out.consistent = out.consistent && f.consistent;
    out.exact = out.exact && f.exact;
    out.order = std::fmin(out.order, f.order);  // fmin: an exact field's NaN order does not count
    out.approach_order = std::fmin(out.approach_order, f.approach_order);
    out.limit = std::max(out.limit, f.limit);
    out.limit_uncertainty = std::max(out.limit_uncertainty, f.limit_uncertainty);
  }
  return out;
}

// Richardson's limit from e[K-2], e[K-1], e[K] (h halving): e = e_inf + C h^q.
void richardson(const std::vector<double>& e, const std::vector<double>& estimate, std::size_t K,
                double& q, double& limit) {
  const double d1 = e[K - 2] - e[K - 1], d2 = e[K - 1] - e[K];
  const double noise =
      4 * (estimate[K - 1] + estimate[K]) + 4 * std::numeric_limits<double>::epsilon() * e[K];
  q = kNaN;
  limit = e[K];  // constant, growing or oscillating: no extrapolation
  if (std::abs(d2) <= noise || !(d1 / d2 > 1.0)) {
    if (std::abs(d2) > noise && d1 / d2 > 0) q = std::log2(d1 / d2);  // <= 0: not converging
    return;
  }
  q = std::log2(d1 / d2);
  limit = e[K] - d2 / (std::exp2(q) - 1.0);
}

// A number, or null for NaN (what dump() would write; kept null in memory too).
nlohmann::json number_or_null(double v) {
  return std::isnan(v) ? nlohmann::json(nullptr) : nlohmann::json(v);
}

nlohmann::json fit_json(const Fit& f) {
  return {{"consistent", f.consistent},
          {"order", number_or_null(f.consistent ? f.order : kNaN)},
          {"limit_error", f.limit},
          {"fitted_slope", number_or_null(f.order)},
          {"approach_order", number_or_null(f.approach_order)},
          {"limit_uncertainty", f.limit_uncertainty},
          {"exact", f.exact},
          {"fit_levels", {f.from, f.to}}};
}

std::string verdict_text(const Fit& f) {
  if (f.exact) return "Yes (exact)";
  return f.consistent ? "Yes" : "No";
}

// The largest ratio of the oracle's bound to the measured error over every series not exact,
// and where it is.
struct WorstBound {
  double ratio = 0;
  std::string where;
};
WorstBound worst_bound(const Table& t) {
  WorstBound w;
  auto consider = [&w](double bound, double e, const Row& r, const char* part, std::size_t k) {
    if (bound / e <= w.ratio) return;
    w.ratio = bound / e;
    w.where = r.form.name() + ", " + geometry_name(r.geometry) + ", " + part +
              ", k = " + std::to_string(k);
  };
  for (const Row& r : t.rows)
    for (const Series& s : r.series)
      for (std::size_t k = 0; k < s.surface.size(); ++k) {
        if (!s.surface_fit.exact) consider(s.surface_estimate[k], s.surface[k], r, "surface", k);
        if (!s.layer_fit.exact) consider(s.layer_estimate[k], s.layer[k], r, "layer", k);
      }
  return w;
}

}  // namespace

std::string Form::name() const {
  return kind == Kind::gradp ? "gradp:" + gradient_form_name(gradient)
                             : "divu:" + divergence_form_name(divergence);
}

std::string geometry_name(Geometry g) { return g == Geometry::flat ? "flat" : "drop"; }

Probe probe(Geometry g) {
  if (g == Geometry::flat) return {FlatSurface{}, R"({"type": "flat"})", {0.5, 0.0}, {0.0, -1.0}};
  const double c = std::cos(kDropAngle), s = std::sin(kDropAngle);
  return {DiscSurface{{0.0, 0.0}, 1.0, true},
          R"({"type": "disc", "center": [0, 0], "radius": 1, "fluid": "inside"})",
          {c, s},
          {-c, -s}};
}

std::string TestField::label(Kind k) const {
  return k == Kind::gradp ? "p = " + p : "u = (" + u[0] + ", " + u[1] + ")";
}

// Flat (y = 0, fluid below, x0 = (0.5, 0)):
//   p1 = -y(1 + x + y) (Figs. 7, 9), p2 = -y(1 + x^2 - 2xy + y^2): both vanish on y = 0; their
//   Hessians at x0, [[0, -1], [-1, -2]] and [[0, -1], [-1, 2]], are not zero (at x = 0 the cubic's
//   would be, and its O(h) error would vanish by symmetry).
//   u1 = (x^2 + xy + y^2, x^2 - 2xy + y^2) (Fig. 11): div u1 = (2x + y) + (-2x + 2y) = 3y;
//   u2 = (x + x^2 y + y^2, -y + x y^2 + x^3): div u2 = (1 + 2xy) + (-1 + 2xy) = 4xy. Both vanish
//   on y = 0 with ∂u/∂x = 1 at x0 (at x = 0, u1's would be 0 and div C's error would vanish).
// Drop (unit disc, fluid inside, x0 = (cos 0.6, sin 0.6)):
//   p = (1 - r^2) q vanishes on r = 1, q1 = 1 + x + 2y, q2 = 2 + x + xy - y^2 (q != 0 at x0).
//   u = (1 - r^2) c (-y, x) + w with div w = 0 has div u = (1 - r^2)(x c_y - y c_x) (the
//   -2x, -2y of ∇(1 - r^2) are normal to the tangential (-y, x)): zero on r = 1.
//   u1: c = 1 + x, w = (x^2 + y, x - 2xy): div u1 = -y (1 - r^2);
//   u2: c = 2 - y, w = (x + y^2, -y + x^3): div u2 = -x (1 - r^2).
std::vector<TestField> test_fields(Kind k, Geometry g) {
  if (g == Geometry::flat) {
    if (k == Kind::gradp) return {{"-y*(1 + x + y)", {}}, {"-y*(1 + x^2 - 2*x*y + y^2)", {}}};
    return {{"", {"x^2 + x*y + y^2", "x^2 - 2*x*y + y^2"}},
            {"", {"x + x^2*y + y^2", "-y + x*y^2 + x^3"}}};
  }
  if (k == Kind::gradp)
    return {{"(1 - x^2 - y^2)*(1 + x + 2*y)", {}}, {"(1 - x^2 - y^2)*(2 + x + x*y - y^2)", {}}};
  return {{"", {"x^2 + y - (1 - x^2 - y^2)*(1 + x)*y", "x - 2*x*y + (1 - x^2 - y^2)*(1 + x)*x"}},
          {"", {"x + y^2 - (1 - x^2 - y^2)*(2 - y)*y", "-y + x^3 + (1 - x^2 - y^2)*(2 - y)*x"}}};
}

std::vector<double> Options::h() const {
  std::vector<double> out;
  for (int k = 0; k < levels; ++k) out.push_back(std::ldexp(h0, -k));
  return out;
}

Fit fit_convergence(const std::vector<double>& h, const std::vector<double>& e,
                    const std::vector<double>& estimate, int fit_from) {
  const std::size_t n = e.size();
  if (n < 4 || h.size() != n || estimate.size() != n || fit_from < 0 ||
      std::size_t(fit_from) + 3 > n)
    throw std::invalid_argument("fit_convergence: needs >= 4 levels and >= 3 in the fitted range");
  Fit f;
  f.from = fit_from;
  f.to = int(n) - 1;
  f.exact = true;
  for (std::size_t k = 0; k < n; ++k) f.exact = f.exact && e[k] <= kExactFactor * estimate[k];
  if (f.exact) {
    f.consistent = true;
    f.order = f.approach_order = kNaN;
    return f;
  }
  // order: least squares on log e = c0 + order log h, k = fit_from .. n - 1
  std::vector<double> lx, ly;
  for (std::size_t k = std::size_t(fit_from); k < n; ++k) {
    lx.push_back(std::log(h[k]));
    ly.push_back(e[k] > 0 ? std::log(e[k]) : kNaN);
  }
  double c0 = 0, c1 = 0, cov00 = 0, cov01 = 0, cov11 = 0, sumsq = 0;
  gsl_fit_linear(lx.data(), 1, ly.data(), 1, lx.size(), &c0, &c1, &cov00, &cov01, &cov11, &sumsq);
  f.order = c1;
  double q_before = 0, limit_before = 0;
  richardson(e, estimate, n - 1, f.approach_order, f.limit);
  richardson(e, estimate, n - 2, q_before, limit_before);
  f.limit_uncertainty = std::abs(f.limit - limit_before);
  f.consistent = f.approach_order > 0 && std::abs(f.limit) <= kLimitFraction * e[n - 1];
  return f;
}

namespace {

// Each row of Table I with what the analysis of table1.hpp predicts and what the paper says.
struct FormFacts {
  Form form;
  Prediction theory;
  PaperVerdict paper;
};

const std::vector<FormFacts>& facts() {
  const std::string table = "Table I";
  static const std::vector<FormFacts> all = {
      {divu(DivergenceForm::raw),
       {true, true, 1.0,
        "= ⟨div u⟩ by parts (21) = Γ div u + ∇div u·∫ξW = O(h): div u = O(h) within δ of ∂Ω_F"},
       {true, "§III C: \"Eq. (21) converges\""}},
      {divu(DivergenceForm::full),
       {true, true, 1.0, "= raw exactly (22 subtracts u(x)·0): O(h) at every depth (23)"},
       {true, table}},
      {divu(DivergenceForm::B),
       {true, false, 1.0,
        "= full − ∫(u*−u)·n*W dS* (29): the chord term is O(h) on the surface, d ∂_n u_n·O(1/h) = "
        "O(1) in the layer (Fig. 10)"},
       {true, table}},
      {divu(DivergenceForm::S),
       {true, true, 1.0, "= full/Γ (38): O(h) at every depth"},
       {true, table}},
      {divu(DivergenceForm::C),
       {false, false, 1.0, "→ Σ ∂_k u_l N_kl = ∂_t u_t (N_tt − N_nn) since div u = 0 (43): O(1)"},
       {false, table}},
      {divu(DivergenceForm::D), {true, false, 1.0, "= B/Γ (44): as B"}, {true, table}},
      {gradp(GradientForm::full),
       {false, false, 1.0,
        "p = 0 on ∂Ω_F: the surface term of (15) vanishes, full = ⟨∇p⟩ = Γ∇p + O(h) → ∇p/2 (13, "
        "20)"},
       {false, table}},
      {gradp(GradientForm::std),
       {false, false, 1.0,
        "= full when p = 0 on ∂Ω_F (its surface term is ∫p*Wn* = 0): → ∇p/2 (17, 20)"},
       {false, "§III C: \"Eqs. (15) and (17) will do the same\""}},
      {gradp(GradientForm::B),
       {false, false, 1.0,
        "= std + p(x)∇Γ (31): = std on the surface (p(x) = 0); in the layer p(x)∇Γ = O(h)·O(1/h)"},
       {false, table}},
      {gradp(GradientForm::S),
       {true, true, 1.0, "= ⟨∇p⟩/Γ (37) = ∇p + (∇∇p)∫ξW/Γ = ∇p + O(h) at every depth"},
       {true, table}},
      {gradp(GradientForm::C),
       {true, false, 1.0,
        "= S + p(x)∫∇W/Γ(x*) (40): = S on the surface; in the layer p(x) = O(h), ∫∇W/Γ(x*) = "
        "O(1/h)"},
       {true, table}},
      {gradp(GradientForm::D),
       {false, false, 1.0, "→ Nᵀ∇p, N_kl = ∫ξ_k ∂_lW/Γ(x*) ≠ δ_kl (44): O(1)"},
       {false, table}}};
  return all;
}

const FormFacts& facts_of(const Form& f) {
  for (const FormFacts& x : facts())
    if (x.form.name() == f.name()) return x;
  throw std::invalid_argument("table1: not a Table I form: " + f.name());
}

}  // namespace

std::vector<Form> forms() {
  std::vector<Form> out;
  for (const FormFacts& x : facts()) out.push_back(x.form);
  return out;
}

Prediction theory(const Form& f) { return facts_of(f).theory; }
PaperVerdict paper(const Form& f) { return facts_of(f).paper; }

Row measure_row(const Form& f, Geometry g, const Options& opt, std::vector<TestField> fields) {
  if (fields.empty()) fields = test_fields(f.kind, g);
  Row row;
  row.form = f;
  row.geometry = g;
  const Probe pr = probe(g);
  for (const TestField& field : fields) {
    try {
      row.series.push_back(measure_series(f, pr, field, opt));
    } catch (const SceneError& e) {  // the oracle refuses the form on this surface
      row.pending = e.what();
      row.series.clear();
      return row;
    }
  }
  row.surface = combine(row.series, &Series::surface_fit);
  row.layer = combine(row.series, &Series::layer_fit);
  return row;
}

Table measure(const Options& opt) {
  Table t;
  t.options = opt;
  for (Geometry g : {Geometry::flat, Geometry::drop})
    for (const Form& f : forms()) t.rows.push_back(measure_row(f, g, opt));
  return t;
}

nlohmann::json to_json(const Table& t) {
  using nlohmann::json;
  const Options& o = t.options;
  json probes = json::object();
  for (Geometry g : {Geometry::flat, Geometry::drop}) {
    const Probe pr = probe(g);
    probes[geometry_name(g)] = {
        {"surface", json::parse(pr.surface_json)}, {"x0", pr.x0}, {"inward", pr.inward}};
  }
  json out = {{"options",
               {{"kernel", "gaussian"},
                {"b", o.b},
                {"h0", o.h0},
                {"levels", o.levels},
                {"h", o.h()},
                {"layer_step", o.layer_step},
                {"fit_from", o.fit_from},
                {"probes", probes}}},
              {"worst_bound_ratio", worst_bound(t).ratio},
              {"rows", json::array()}};
  for (const Row& r : t.rows) {
    const Prediction th = theory(r.form);
    const PaperVerdict pv = paper(r.form);
    json row = {
        {"form", r.form.name()},
        {"geometry", geometry_name(r.geometry)},
        {"paper", pv.consistent},
        {"paper_source", pv.source},
        {"theory",
         {{"surface", th.surface}, {"layer", th.layer}, {"order", th.order}, {"why", th.why}}}};
    if (!r.pending.empty()) {
      row["pending"] = "C/D on curved surfaces";
      row["pending_reason"] = r.pending;
      row["surface"] = row["layer"] = nullptr;
      out["rows"].push_back(row);
      continue;
    }
    row["surface"] = fit_json(r.surface);
    row["layer"] = fit_json(r.layer);
    row["agrees_with_paper"] = r.surface.consistent == pv.consistent;
    row["fields"] = json::array();
    for (const Series& s : r.series)
      row["fields"].push_back({{"field", s.field.label(r.form.kind)},
                               {"surface", fit_json(s.surface_fit)},
                               {"layer", fit_json(s.layer_fit)},
                               {"scale", s.scale},
                               {"surface_error", s.surface},
                               {"surface_error_bound", s.surface_estimate},
                               {"layer_error", s.layer},
                               {"layer_error_bound", s.layer_estimate},
                               {"layer_worst_s", s.layer_worst_s}});
    out["rows"].push_back(row);
  }
  return out;
}

std::string to_markdown(const Table& t, const std::string& command) {
  const Options& o = t.options;
  const std::vector<double> h = o.h();
  std::ostringstream md;
  md << "# Table I, measured\n\n"
     << "Made by `" << command
     << "` (lib/fsq/paper/table1.hpp). Gaussian kernel (B1), b = " << number(o.b)
     << ", h = " << number(o.h0) << "·2^−k, k = 0…" << o.levels - 1
     << " (h_min = " << number(h.back())
     << "). Surface: e(h) = |form − exact| at a point x0 on ∂Ω_F (Euclidean norm of the error "
        "vector "
        "for ∇p). Layer: E(h) = max of the same over |y|/h = 0, "
     << number(o.layer_step) << ", …, " << number(o.b)
     << " along the inward normal. Order: least-squares slope of log e on log h, k = " << o.fit_from
     << "…" << o.levels - 1
     << ". Limit: Richardson's e_inf on the last three levels "
        "(e = e_inf + C h^q; for a consistent form it is the O(h_min^2) remainder, or round-off). "
        "Consistent: e_inf < e(h_min)/10. Flat: y = 0, x0 = (0.5, 0); drop: unit "
        "disc, fluid inside, x0 = (cos 0.6, sin 0.6). Two test fields per row (below), each with p "
        "= 0 "
        "or div u = 0 on the surface; the row's order is the smaller, its limit the larger.\n\n";
  md << "| form | geometry | paper | surface | order | e(h→0) | layer | order | E(h→0) | theory "
        "(surface, layer) |\n"
     << "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const Row& r : t.rows) {
    const Prediction th = theory(r.form);
    const PaperVerdict pv = paper(r.form);
    md << "| " << r.form.name() << " | " << geometry_name(r.geometry) << " | "
       << (pv.consistent ? "Yes" : "No") << (pv.source == "Table I" ? "" : " (text)") << " | ";
    if (!r.pending.empty()) {
      md << "pending: C/D on curved surfaces | | | | | | " << (th.surface ? "Yes" : "No") << ", "
         << (th.layer ? "Yes" : "No") << " |\n";
      continue;
    }
    auto cells = [&](const Fit& f, bool beside_paper) {
      md << verdict_text(f)
         << (!beside_paper || f.consistent == pv.consistent ? "" : " **≠ paper**") << " | "
         << (f.consistent ? number(f.order, "%.2f") : "–") << " | " << number(f.limit, "%.2e")
         << " | ";
    };
    cells(r.surface, true);
    cells(r.layer, false);
    md << (th.surface ? "Yes" : "No") << ", " << (th.layer ? "Yes" : "No") << " |\n";
  }
  const WorstBound wb = worst_bound(t);
  md << "\nEvery error comes with the oracle's bound on it: the largest bound is "
     << number(100 * wb.ratio, "%.2g") << " % of its error (" << wb.where
     << "); rows marked exact have errors within 100x their bound.\n";
  md << "\nThe paper's Table I is about the surface (x on ∂Ω_F, h → 0); the layer columns are "
        "fsq's. "
        "\"(text)\": a form Table I leaves out, with the verdict of the paper's text.\n\n";
  md << "## Per field\n\n"
     << "Scale: |∇p(x0)| for ∇p, |∂_t u_t(x0)| = |∂_n u_n(x0)| for div u; the theory's limits are "
        "multiples of it (table1.hpp). Slope: of log e on log h, k = "
     << o.fit_from << "…" << o.levels - 1 << " (≈ 0 for an inconsistent form).\n\n"
     << "| form | geometry | field | e(h0) | e(h_min) | slope | e_inf | e_inf/scale | E(h0) | "
        "E(h_min) | worst \\|y\\|/h | E_inf | E_inf/scale |\n"
     << "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const Row& r : t.rows)
    for (const Series& s : r.series)
      md << "| " << r.form.name() << " | " << geometry_name(r.geometry) << " | `"
         << s.field.label(r.form.kind) << "` | " << number(s.surface.front()) << " | "
         << number(s.surface.back()) << " | " << number(s.surface_fit.order, "%.3f") << " | "
         << number(s.surface_fit.limit, "%.2e") << " | "
         << number(s.surface_fit.limit / s.scale, "%.4f") << " | " << number(s.layer.front())
         << " | " << number(s.layer.back()) << " | " << number(s.layer_worst_s.back(), "%.2f")
         << " | " << number(s.layer_fit.limit, "%.2e") << " | "
         << number(s.layer_fit.limit / s.scale, "%.4f") << " |\n";
  md << "\n## Theory (the predicted verdicts; every consistent form O(h), order 1)\n\n";
  for (const Form& f : forms()) md << "- `" << f.name() << "`: " << theory(f).why << "\n";
  return md.str();
}

}  // namespace fsq::table1
