#include "fsq/paper/figures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "fsq/fields/expression.hpp"
#include "fsq/geometry/surface.hpp"
#include "fsq/numerics/format.hpp"
#include "fsq/oracle/oracle.hpp"
#include "fsq/oracle/scene.hpp"
#include "fsq/oracle/sweep.hpp"

namespace fsq::figures {

namespace {

// A parameter in a legend, a title or a CSV header: %g's shortest text (0.05, 6, 1e-05).
constexpr const char* kLabel = "%g";

std::string figure_name(int number) {
  return (number < 10 ? "fig0" : "fig") + std::to_string(number);
}

}  // namespace

std::string Curve::quantity() const {
  const char* comp = component == 0 ? "x" : "y";
  switch (source) {
    case Source::gamma:
      return "Gamma";
    case Source::grad_gamma_y:
      return "gradGamma (volume form), y component";
    case Source::gradp:
      return "gradp:" + gradient_form_name(gradient_form) + ", " + comp + " component";
    case Source::gradp_exact:
      return std::string("gradp:analytic, ") + comp + " component";
    case Source::divu:
      return "divu:" + divergence_form_name(divergence_form);
    case Source::divu_exact:
      return "divu:analytic";
  }
  return "?";
}

std::string Curve::field() const {
  switch (source) {
    case Source::gradp:
    case Source::gradp_exact:
      return "p = " + p;
    case Source::divu:
    case Source::divu_exact:
      return "u = (" + u[0] + ", " + u[1] + ")";
    default:
      return "-";
  }
}

std::string Curve::geometry() const {
  if (surface.empty()) return "flat";
  const Surface sf = parse_surface(nlohmann::json::parse(surface));
  auto pt = [](double x, double y) {
    std::string t = "(";
    t.append(format_number(kLabel, x)).append(", ").append(format_number(kLabel, y)).append(")");
    return t;
  };
  if (const auto* d = std::get_if<DiscSurface>(&sf)) {
    std::string t = "disc centre ";
    t.append(pt(d->centre[0], d->centre[1])).append(" R ").append(format_number(kLabel, d->radius));
    return t.append(d->fluid_inside ? " fluid inside" : " fluid outside");
  }
  if (const auto* poly = std::get_if<PolygonSurface>(&sf)) {
    std::string t = "polygon";
    for (const Vec2& v : poly->vertices) t.append(" ").append(pt(v[0], v[1]));
    return t;
  }
  return surface_name(sf);
}

std::vector<int> figure_numbers() { return {3, 6, 7, 8, 9, 10, 11}; }

namespace {

// Fig. 3, lower row: Gamma of the Gaussian near non-flat surfaces, each placed so that (0, 0) is
// the surface point (or the corner vertex) and x = (0, -d) runs along the inward normal (or the
// bisector) into the fluid. Radius 2 delta (a moderate curvature, kappa delta = 1/2); the
// polygons' far sides lie beyond the support of every point (d <= 3h, delta = 3h: 10 > 2 x 3).
std::string disc_json(double cy, double radius, bool inside) {
  return nlohmann::json{{"type", "disc"},
                        {"center", {0.0, cy}},
                        {"radius", radius},
                        {"fluid", inside ? "inside" : "outside"}}
      .dump();
}
std::string gaussian_label_of(double b) {
  return "Gaussian (B1), b = " + format_number(kLabel, b) + ", h = 1";
}
std::string polygon_json(const std::vector<std::array<double, 2>>& vertices) {
  return nlohmann::json{{"type", "polygon"}, {"vertices", vertices}}.dump();
}

// Fig. 3, upper row: Gamma (left) and dGamma/dy (right) of three kernels, h = 1, under y = 0.
std::array<Panel, 2> flat_row(double b) {
  struct K {
    const char* type;
    std::string label;
    const char* style;
  };
  const std::vector<K> kernels{{"gaussian", gaussian_label_of(b), "solid"},
                               {"wendland_c2", "Wendland C2, h = 1", "dashed"},
                               {"cubic_spline", "cubic B-spline, h = 1", "dotted"}};
  Panel left, right;
  left.title = "Γ = ∫_{Ω*} W dV*, flat surface y = 0";
  left.xlabel = "|y| / h";
  left.ylabel = "Γ";
  right.title = "∂Γ/∂y = ∫_{Ω*} ∂W/∂y dV*, flat surface y = 0";
  right.xlabel = "|y| / h";
  right.ylabel = "∂Γ/∂y  (× h)";
  left.key_position = right.key_position = "bottom right";
  Curve c;
  for (const auto& k : kernels) {
    c.label = k.label;
    c.kernel = k.type;
    c.h = 1.0;
    c.b = b;
    c.y_extent = std::max(b, 2.0);  // the Gaussian support b h, at least the 2h of the others
    c.style = k.style;
    c.source = Source::gamma;
    left.curves.push_back(c);
    c.source = Source::grad_gamma_y;
    right.curves.push_back(c);
  }
  return {left, right};
}

// Fig. 3, lower row: the Gaussian only, near a drop and a cavity (left) and along the bisectors
// of two corners (right), each after the flat curve `flat` (the Gaussian of the upper row).
std::array<Panel, 2> curved_row(Curve flat, double b) {
  flat.label = "flat y = 0";
  const double radius = 2.0 * b;  // R = 2 delta (h = 1)
  auto gaussian_on = [&](const std::string& label, const std::string& surface, const char* style) {
    Curve g = flat;
    g.label = label;
    g.surface = surface;
    g.style = style;
    return g;
  };
  // the corners' far sides: 10 h for b <= 3, (10/3) delta beyond (then always > d + delta)
  const double far = std::max(10.0, 10.0 * b / 3.0);
  Panel curved, corner;
  curved.title = "Γ inside a drop, outside a cavity (normal to the circle), R = 2δ = " +
                 format_number(kLabel, radius) + "h";
  curved.xlabel = "distance d from the surface / h";
  curved.ylabel = "Γ";
  curved.curves = {
      flat, gaussian_on("drop, Γ(0) ≈ 1/2 − 0.141 h/R", disc_json(-radius, radius, true), "dashed"),
      gaussian_on("cavity, Γ(0) ≈ 1/2 + 0.141 h/R", disc_json(radius, radius, false), "dotted")};
  corner.title = "Γ along the bisector of a corner";
  corner.xlabel = "distance s from the vertex / h";
  corner.ylabel = "Γ";
  corner.curves = {
      flat,
      gaussian_on("90° corner, Γ(vertex) = 1/4", polygon_json({{0, 0}, {-far, -far}, {far, -far}}),
                  "dashed"),
      gaussian_on("270° corner, Γ(vertex) = 3/4",
                  polygon_json({{0, 0}, {-far, far}, {-far, -far}, {far, -far}, {far, far}}),
                  "dotted")};
  curved.key_position = corner.key_position = "bottom right";
  corner.ytic_step = 0.25;  // the vertex values 1/4 and 3/4 on tics
  return {curved, corner};
}

Figure figure3(double b) {
  Figure f;
  f.number = 3;
  f.name = figure_name(3);
  f.caption = "Γ(x) near a flat, a curved and a cornered free surface (h = 1; lower row: " +
              gaussian_label_of(b) + ")";
  f.points = 241;  // |y|/h = 3 i / 240: the cubic spline's q = 1 (d = h) and d = 2h, 3h on the grid
  f.rows = 2;
  const auto [left, right] = flat_row(b);
  const auto [curved, corner] = curved_row(left.curves.front(), b);
  f.panels = {left, right, curved, corner};
  return f;
}

// ---------------------------------------------------------------------------------------------
// Figs. 6-11 (docs/paper.md#figures): each plots one SPH operator of one field against its
// analytic value along x = (0, y), with the Gaussian kernel at the paper's h = 0.05 and 0.02.

constexpr double kH1 = 0.05, kH2 = 0.02;

const char* kLinearP = "-y";  // p = -c0 y, c0 = 1 (Figs. 6, 8)
const char* kQuadraticP =
    "-y*(1 + x + y)";  // p = -c0 y (1 + c1 x + c2 y), c0 = c1 = c2 = 1 (Figs. 7, 9)
const std::array<std::string, 2> kLinearU{"x", "-y"};                                  // Fig. 10
const std::array<std::string, 2> kQuadraticU{"x^2 + x*y + y^2", "x^2 - 2*x*y + y^2"};  // Fig. 11

/// The operator a figure plots: the pressure gradient (Figs. 6-9) or the velocity divergence.
enum class Plot { gradp, divu };

/// One curve: an SPH form at one h, or (analytic) the exact value, in one of the paper's styles.
struct CurveRow {
  bool analytic = false;
  GradientForm gradient_form = GradientForm::std;
  DivergenceForm divergence_form = DivergenceForm::full;
  double h = kH1;
  const char* style = "solid";
};
CurveRow analytic(double h = kH1) {
  return {true, GradientForm::std, DivergenceForm::full, h, "solid"};
}
CurveRow form(GradientForm f, double h, const char* style) {
  return {false, f, DivergenceForm::full, h, style};
}
CurveRow form(DivergenceForm f, double h, const char* style) {
  return {false, GradientForm::std, f, h, style};
}

struct PanelRow {
  std::string title;
  std::vector<CurveRow> curves;
  int component = 1;  ///< of the gradient: 0 x, 1 y
  std::string key_position = "top right";
};

struct FigureRow {
  int number = 0;
  std::string caption;
  Plot plot = Plot::gradp;
  std::string p = kLinearP;                 ///< the field of the gradient figures
  std::array<std::string, 2> u = kLinearU;  ///< the field of the divergence figures
  std::vector<PanelRow> panels;
  std::string arrows_title{};  ///< a sketch of u after the panels (Figs. 10, 11); empty: none
};

const std::vector<FigureRow>& appendix_figures() {
  using G = GradientForm;
  using D = DivergenceForm;
  static const std::vector<FigureRow> rows{
      {.number = 6,
       .caption = "p = -y: the standard gradient halves at the surface; Bonet-Lok oscillates "
                  "around the exact value",
       .plot = Plot::gradp,
       .p = kLinearP,
       .panels = {{"p = -y, standard formula",
                   {analytic(), form(G::std, kH1, "dashed"), form(G::std, kH2, "dotted")}},
                  {"p = -y, h = 0.05",
                   {analytic(), form(G::B, kH1, "dashdot"), form(G::std, kH1, "dashed")}}}},
      {.number = 7,
       .caption = "p = -y(1 + x + y), h = 0.05: Shepard is best in y, worse than the standard "
                  "formula in x",
       .plot = Plot::gradp,
       .p = kQuadraticP,
       .panels = {{"p = -y(1 + x + y), h = 0.05, y derivative",
                   {analytic(), form(G::std, kH1, "dashed"), form(G::B, kH1, "dashdot"),
                    form(G::S, kH1, "dotted")}},
                  {.title = "p = -y(1 + x + y), h = 0.05, x derivative",
                   .curves = {analytic(), form(G::std, kH1, "dashed"), form(G::S, kH1, "dotted")},
                   .component = 0,
                   .key_position = "top left"}}},
      {.number = 8,
       .caption = "linear p = -y: symmetrised Shepard (C) against Bonet-Lok (B), h = 0.05 and 0.02",
       .plot = Plot::gradp,
       .p = kLinearP,
       .panels = {{"p = -y, h = 0.05",
                   {analytic(kH1), form(G::B, kH1, "dashdot"), form(G::C, kH1, "longdash")}},
                  {"p = -y, h = 0.02",
                   {analytic(kH2), form(G::B, kH2, "dashdot"), form(G::C, kH2, "longdash")}}}},
      {.number = 9,
       .caption = "quadratic p = -y(1 + x + y), h = 0.05: C against B, y and x derivatives",
       .plot = Plot::gradp,
       .p = kQuadraticP,
       .panels = {{"p = -y(1 + x + y), h = 0.05, y derivative",
                   {analytic(), form(G::B, kH1, "dashdot"), form(G::C, kH1, "longdash")}},
                  {.title = "p = -y(1 + x + y), h = 0.05, x derivative",
                   .curves = {analytic(), form(G::B, kH1, "dashdot"), form(G::C, kH1, "longdash")},
                   .component = 0,
                   .key_position = "top left"}}},
      {.number = 10,
       .caption = "u = (x, -y): the full divergence is exact; without surface terms (B) it is not, "
                  "for any h",
       .plot = Plot::divu,
       .u = kLinearU,
       .panels = {{"u = (x, -y)",
                   {analytic(), form(D::full, kH1, "dashed"), form(D::full, kH2, "longdash"),
                    form(D::B, kH1, "dashdot"), form(D::B, kH2, "dotted")}}},
       .arrows_title = "u = (x, -y) near the free surface y = 0"},
      {.number = 11,
       .caption = "u = (x^2+xy+y^2, x^2-2xy+y^2), h = 0.05: full and B divergences are both close "
                  "to div u = 3y",
       .plot = Plot::divu,
       .u = kQuadraticU,
       .panels = {{"u = (x^2+xy+y^2, x^2-2xy+y^2), h = 0.05",
                   {analytic(), form(D::full, kH1, "dashed"), form(D::B, kH1, "dashdot")}}},
       .arrows_title = "u near the free surface y = 0"},
  };
  return rows;
}

// The legend in the paper's notation (gnuplot enhanced text): ⟨∇p⟩, ⟨∇p⟩^B, ⟨div u⟩^B, ..., h.
std::string legend(Plot plot, const CurveRow& r) {
  if (r.analytic) return "analytic";
  const bool standard = plot == Plot::gradp ? r.gradient_form == GradientForm::std
                                            : r.divergence_form == DivergenceForm::full;
  std::string label =
      plot == Plot::gradp ? "⟨∇p⟩" : "⟨div {/:Bold u}⟩";  // appends: GCC 12's false -Wrestrict
  if (!standard)
    label.append("^").append(plot == Plot::gradp ? gradient_form_name(r.gradient_form)
                                                 : divergence_form_name(r.divergence_form));
  return label.append(", h = ").append(format_number(kLabel, r.h));
}

Curve appendix_curve(const FigureRow& f, const PanelRow& panel, const CurveRow& r, double b) {
  Curve c;
  c.label = legend(f.plot, r);
  if (f.plot == Plot::gradp)
    c.source = r.analytic ? Source::gradp_exact : Source::gradp;
  else
    c.source = r.analytic ? Source::divu_exact : Source::divu;
  c.gradient_form = r.gradient_form;
  c.divergence_form = r.divergence_form;
  c.component = panel.component;
  c.p = f.p;
  c.u = f.u;
  c.h = r.h;
  c.b = b;
  c.style = r.style;
  return c;
}

// The arrow sketch of Figs. 10 and 11: u on a 13 x 7 grid over the support delta under y = 0.
Panel arrow_panel(const FigureRow& f, double delta) {
  Panel p;
  p.title = f.arrows_title;
  p.xlabel = "x";
  p.ylabel = "y";
  p.is_arrow_plot = true;
  p.arrows.u = f.u;
  p.arrows.x_half_width = delta;
  p.arrows.depth = delta;
  p.arrows.nx = 13;
  p.arrows.ny = 7;
  return p;
}

Figure appendix_figure(const FigureRow& row, double b) {
  Figure f;
  f.number = row.number;
  f.name = figure_name(row.number);
  f.caption = row.caption;
  for (const PanelRow& r : row.panels) {
    Panel p;
    p.title = r.title;
    p.xlabel = "|y|";
    p.ylabel = row.plot == Plot::divu ? "div {/:Bold u}" : r.component == 0 ? "∂p/∂x" : "∂p/∂y";
    p.key_position = r.key_position;
    for (const CurveRow& c : r.curves) p.curves.push_back(appendix_curve(row, r, c, b));
    f.panels.push_back(p);
  }
  if (!row.arrows_title.empty()) f.panels.push_back(arrow_panel(row, b * kH1));
  return f;
}

}  // namespace

Figure make_figure(int n, double b) {
  if (n == 3) return figure3(b);
  for (const FigureRow& row : appendix_figures())
    if (row.number == n) return appendix_figure(row, b);
  std::string known;
  for (int m : figure_numbers()) known += (known.empty() ? "" : ", ") + std::to_string(m);
  throw std::invalid_argument("no figure " + std::to_string(n) + " (fsq reproduces " + known + ")");
}

namespace {

double support_of(const Curve& c) { return c.kernel == "gaussian" ? c.b * c.h : 2.0 * c.h; }

double curve_extent(const Curve& c) { return c.y_extent > 0 ? c.y_extent : support_of(c); }

// One oracle sweep: every curve with the same kernel, h, b, fields and extent.
using GroupKey = std::tuple<std::string, double, double, std::string, std::string, std::string,
                            double, std::string>;
GroupKey key_of(const Curve& c) {
  return {c.kernel, c.h, c.b, c.p, c.u[0], c.u[1], curve_extent(c), c.surface};
}

std::map<GroupKey, std::vector<Curve*>> curve_groups(Figure& fig) {
  std::map<GroupKey, std::vector<Curve*>> groups;
  for (auto& panel : fig.panels)
    for (auto& c : panel.curves) groups[key_of(c)].push_back(&c);
  return groups;
}

// The quantities a group needs, in scene syntax: the oracle computes only what is asked.
nlohmann::json quantities_of(const std::vector<Curve*>& curves) {
  std::vector<std::string> grad_forms, div_forms;
  bool grad_gamma = false;
  for (const Curve* c : curves) {
    if (c->source == Source::gradp) grad_forms.push_back(gradient_form_name(c->gradient_form));
    if (c->source == Source::divu) div_forms.push_back(divergence_form_name(c->divergence_form));
    if (c->source == Source::grad_gamma_y) grad_gamma = true;
  }
  auto join = [](std::vector<std::string> v) {
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
    std::string s;
    for (const auto& x : v) s += (s.empty() ? "" : ",") + x;
    return s;
  };
  nlohmann::json q = nlohmann::json::array({"Gamma"});
  if (grad_gamma) q.push_back("gradGamma_volume");
  if (!grad_forms.empty()) q.push_back("gradp:" + join(grad_forms));
  if (!div_forms.empty()) q.push_back("divu:" + join(div_forms));
  return q;
}

// The scene of a group: its kernel, fields and surface at the points x = (0, -|y|).
Scene group_scene(const Curve& c0, const std::vector<double>& abs_y,
                  const nlohmann::json& quantities) {
  nlohmann::json points = nlohmann::json::array();
  for (double d : abs_y) points.push_back({0.0, -d});
  nlohmann::json scene = {{"kernel", {{"type", c0.kernel}, {"h", c0.h}}},
                          {"points", points},
                          {"p", c0.p},
                          {"u", {c0.u[0], c0.u[1]}},
                          {"quantities", quantities}};
  if (c0.kernel == "gaussian") scene["kernel"]["b"] = c0.b;
  if (!c0.surface.empty()) scene["surface"] = nlohmann::json::parse(c0.surface);
  return parse_scene(scene);
}

// What curve c plots at one point, and its error estimate (0 for an analytic value).
std::pair<double, double> value_and_error(const Curve& c, const PointResult& r) {
  const auto k = std::size_t(c.component);
  switch (c.source) {
    case Source::gamma:
      return {r.gamma->value, r.gamma->error};
    case Source::grad_gamma_y:
      return {r.grad_gamma->value[1], r.grad_gamma->error};
    case Source::gradp_exact:
      return {r.gradp_exact[k], 0.0};
    case Source::divu_exact:
      return {r.divu_exact, 0.0};
    case Source::gradp:
      for (const auto& [form, est] : r.gradp)
        if (form == c.gradient_form) return {est.value[k], est.error};
      break;
    case Source::divu:
      for (const auto& [form, est] : r.divu)
        if (form == c.divergence_form) return {est.value, est.error};
      break;
  }
  return {0.0, 0.0};
}

// Fills every curve of one group from one sweep of the oracle over the group's abscissae.
void evaluate_group(const std::vector<Curve*>& curves, int n) {
  const double extent = curve_extent(*curves.front());
  std::vector<double> abs_y(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) abs_y[std::size_t(i)] = extent * double(i) / double(n - 1);
  const Scene scene = group_scene(*curves.front(), abs_y, quantities_of(curves));
  const std::vector<PointResult> results = evaluate_points(Oracle(scene), scene.points);
  for (Curve* c : curves) {
    c->abs_y = abs_y;
    c->value.assign(abs_y.size(), 0.0);
    c->error.assign(abs_y.size(), 0.0);
    for (std::size_t i = 0; i < abs_y.size(); ++i)
      std::tie(c->value[i], c->error[i]) = value_and_error(*c, results[i]);
  }
}

// The worst error estimate relative to each panel's scale (its largest |value|).
double worst_relative_error(const Figure& fig) {
  double worst = 0.0;
  for (const auto& panel : fig.panels) {
    double scale = 0.0;
    for (const auto& c : panel.curves)
      for (double v : c.value) scale = std::max(scale, std::abs(v));
    if (scale == 0.0) scale = 1.0;
    for (const auto& c : panel.curves)
      for (double e : c.error) worst = std::max(worst, e / scale);
  }
  return worst;
}

// An arrow sketch: the field on its grid (to_csv scales the arrows for plotting).
void fill_arrows(ArrowField& a) {
  const Polynomial2 u = parse_polynomial(a.u[0]), v = parse_polynomial(a.u[1]);
  a.arrows.clear();
  const double dx = 2 * a.x_half_width / (a.nx - 1), dy = a.depth / (a.ny - 1);
  for (int j = 0; j < a.ny; ++j)
    for (int i = 0; i < a.nx; ++i) {
      const double x = -a.x_half_width + dx * i, y = -a.depth + dy * j;
      a.arrows.push_back({x, y, u(x, y), v(x, y)});
    }
}

}  // namespace

double evaluate(Figure& fig, int n) {
  if (n == 0) n = fig.points;
  if (n < 2) throw std::invalid_argument("figures::evaluate: at least two points per curve");
  for (const auto& [key, curves] : curve_groups(fig)) evaluate_group(curves, n);
  for (auto& panel : fig.panels)
    if (panel.is_arrow_plot) fill_arrows(panel.arrows);
  return worst_relative_error(fig);
}

namespace {

std::string kernel_text(const Curve& c) {
  return c.kernel == "gaussian" ? "gaussian (B1), h=" + format_number(kLabel, c.h) +
                                      ", b=" + format_number(kLabel, c.b)
                                : c.kernel + ", h=" + format_number(kLabel, c.h) + ", support 2h";
}

// Arrow scale: the longest arrow spans 0.9 of the smaller grid cell.
double arrow_scale(const ArrowField& a) {
  double longest = 0;
  for (const auto& r : a.arrows) longest = std::max(longest, std::hypot(r[2], r[3]));
  const double cell = std::min(2 * a.x_half_width / (a.nx - 1), a.depth / (a.ny - 1));
  return longest > 0 ? 0.9 * cell / longest : 1.0;
}

bool has_curved_surface(const Figure& fig) {
  for (const auto& panel : fig.panels)
    for (const auto& c : panel.curves)
      if (!c.surface.empty()) return true;
  return false;
}

// The '#' lines before the blocks: the figure, where its points lie, how they were computed.
void write_csv_header(std::ostream& o, const Figure& fig, const std::string& command,
                      double worst_relative) {
  const bool curved = has_curved_surface(fig);
  o << "# fsq " << fig.name
    << ": Colagrossi, Antuono & Le Touze, Phys. Rev. E 79, 056701 (2009), Fig. " << fig.number
    << "\n";
  o << "# " << fig.caption << "\n";
  o << "# geometry: flat free surface y = 0, fluid y <= 0, points x = (0, y), abscissa |y|";
  if (curved)
    o << "; a curve with a surface= field: that surface (scene JSON), placed so that (0, 0) is its "
         "surface point or corner vertex and x = (0, -|y|) runs along the inward normal or "
         "bisector";
  o << "\n";
  o << "# command: " << command << "\n";
  o << "# precision: fsq's oracle (the flat surface's closed forms"
    << (curved ? "; the cone decomposition for a curve with a surface=" : "")
    << "; scene tolerance "
    << format_number(kLabel, Scene{}.tolerance)  // group_scene keeps the default
    << "); worst error estimate " << g17(worst_relative)
    << " relative to each panel's largest |value|. The data the pictures plot, NOT an independent "
       "reference: that is reference_data/"
    << fig.name << "_reference.csv" << (curved ? " and " + fig.name + "_curved_reference.csv" : "")
    << " (float128, tools/reference), which tests/paper/figures.test.cpp compares with these "
       "curves.\n";
  o << "# layout: one block per curve ('# curve k' then rows abs_y,value,error_estimate), blocks "
       "separated by two blank lines (gnuplot index k); arrow sketches follow as x,y,ux,uy,dx,dy\n";
}

}  // namespace

std::string to_csv(const Figure& fig, const std::string& command, double worst_relative) {
  std::ostringstream o;
  write_csv_header(o, fig, command, worst_relative);
  int k = 0;
  for (std::size_t p = 0; p < fig.panels.size(); ++p)
    for (const auto& c : fig.panels[p].curves) {
      if (k > 0) o << "\n\n";
      o << "# curve " << k++ << ": panel " << p + 1 << " | quantity=" << c.quantity()
        << " | field=" << c.field() << " | kernel=" << kernel_text(c) << " | abs_y in [0, "
        << g17(c.abs_y.empty() ? 0.0 : c.abs_y.back()) << "] | points=" << c.abs_y.size()
        << " | legend=" << c.label << (c.surface.empty() ? "" : " | surface=" + c.surface) << "\n";
      o << "abs_y,value,error_estimate\n";
      for (std::size_t i = 0; i < c.abs_y.size(); ++i)
        o << g17(c.abs_y[i]) << ',' << g17(c.value[i]) << ',' << g17(c.error[i]) << '\n';
    }
  for (std::size_t p = 0; p < fig.panels.size(); ++p) {
    const Panel& panel = fig.panels[p];
    if (!panel.is_arrow_plot) continue;
    const double s = arrow_scale(panel.arrows);
    if (k > 0) o << "\n\n";
    o << "# arrows " << k++ << ": panel " << p + 1 << " | field=u = (" << panel.arrows.u[0] << ", "
      << panel.arrows.u[1] << ") | dx,dy = u scaled by " << g17(s) << " for plotting\n";
    o << "x,y,ux,uy,dx,dy\n";
    for (const auto& r : panel.arrows.arrows)
      o << g17(r[0]) << ',' << g17(r[1]) << ',' << g17(r[2]) << ',' << g17(r[3]) << ','
        << g17(s * r[2]) << ',' << g17(s * r[3]) << '\n';
  }
  return o.str();
}

namespace {

// The paper's line styles (solid, dashed, dash-dotted, dotted), with one colour per form so that
// a form looks the same in every panel; the smaller h of a two-h figure gets a darker shade.
std::string style_spec(const Curve& c, int index_in_panel) {
  const std::string dt = c.style == "dashed"     ? "dt (12,6)"
                         : c.style == "dotted"   ? "dt (2,4)"
                         : c.style == "dashdot"  ? "dt (12,5,2,5)"
                         : c.style == "longdash" ? "dt (24,7)"
                                                 : "dt solid";
  const bool analytic = c.source == Source::gradp_exact || c.source == Source::divu_exact;
  if (analytic)  // wide and dark grey underneath, so that a form on top of it (Fig. 10) shows
    return "lc rgb '#505050' lw 5 " + dt;
  const bool fine = c.h < 0.05;
  std::string colour;
  if (c.source == Source::gradp) {
    switch (c.gradient_form) {
      case GradientForm::std:
        colour = fine ? "#7f0000" : "#d62728";
        break;
      case GradientForm::B:
        colour = fine ? "#08306b" : "#1f77b4";
        break;
      case GradientForm::S:
        colour = "#2ca02c";
        break;
      case GradientForm::C:
        colour = fine ? "#4a1486" : "#9467bd";
        break;
      default:
        colour = "#ff7f0e";
    }
  } else if (c.source == Source::divu) {
    colour = c.divergence_form == DivergenceForm::full ? (fine ? "#7f0000" : "#d62728")
                                                       : (fine ? "#08306b" : "#1f77b4");
  } else {
    static const char* kernel_colours[] = {"#ff7f0e", "#d62728", "#1f77b4"};
    colour = kernel_colours[index_in_panel % 3];
  }
  return "lc rgb '" + colour + "' lw 2.5 " + dt;
}

std::string quote(const std::string& s) {
  std::string r = "\"";
  for (char ch : s) {
    if (ch == '"' || ch == '\\') r += '\\';
    r += ch;
  }
  return r + "\"";
}

}  // namespace

namespace {

// A panel of curves: data blocks curve_index, curve_index + 1, ... (one per curve, as in to_csv).
void write_curve_panel(std::ostream& o, const Panel& panel, int& curve_index) {
  double xmax = 0;
  for (const auto& c : panel.curves) xmax = std::max(xmax, c.abs_y.empty() ? 0.0 : c.abs_y.back());
  o << "  set xrange [0:" << g17(xmax) << "]\n";
  // a margin above and below, so that no curve (the analytic -1 of Fig. 6) runs along the frame
  o << "  set offsets 0, 0, graph 0.05, graph 0.05\n";
  o << "  set key " << panel.key_position << " Left reverse box opaque spacing 1.3 width 1\n";
  o << "  plot ";
  int computed = 0;
  for (std::size_t i = 0; i < panel.curves.size(); ++i) {
    const auto& c = panel.curves[i];
    if (i) o << ", \\\n       ";
    const bool analytic = c.source == Source::gradp_exact || c.source == Source::divu_exact;
    o << "data index " << curve_index++ << " skip 1 using 1:2 with lines "
      << style_spec(c, analytic ? 0 : computed++) << " title " << quote(c.label);
  }
  o << "\n";
}

// An arrow sketch (data block arrow_index): the fluid box under the free surface, then the arrows.
void write_arrow_panel(std::ostream& o, const ArrowField& a, int& arrow_index) {
  const double w = a.x_half_width, d = a.depth;
  const double mx = 0.08 * w, my = 0.25 * d;
  o << "  set xrange [" << g17(-w - mx) << ":" << g17(w + mx) << "]\n";
  o << "  set yrange [" << g17(-d - my) << ":" << g17(my) << "]\n";
  o << "  set size ratio -1\n  set offsets 0, 0, 0, 0\n";
  o << "  set object 1 rect from " << g17(-w - mx) << "," << g17(-d - my) << " to " << g17(w + mx)
    << ",0 fc rgb '#dbe9f6' fs solid 1.0 noborder behind\n";
  o << "  set arrow 1 from " << g17(-w - mx) << ",0 to " << g17(w + mx)
    << ",0 nohead lw 2.5 lc rgb '#1f4e79' front\n";
  o << "  set label 1 'free surface y = 0' at " << g17(-w) << "," << g17(0.45 * my)
    << " tc rgb '#1f4e79' front\n";
  o << "  set label 2 'fluid' at " << g17(0.7 * w) << "," << g17(-d - 0.6 * my)
    << " tc rgb '#1f4e79' front\n";
  o << "  plot data index " << arrow_index++
    << " skip 1 using ($1-$5/2):($2-$6/2):5:6 with vectors head filled size screen 0.008,25 lw 1.6 "
       "lc rgb '#c0392b' notitle\n";
}

// The script's head: where it reads and writes, and the multiplot of the figure's panels.
void write_gnuplot_head(std::ostream& o, const Figure& fig) {
  o << "# " << fig.name << ".gp: Colagrossi et al. (2009), Fig. " << fig.number << ".\n";
  o << "# Written by `fsq figure " << fig.number
    << "` from lib/fsq/paper/figures.cpp (edit there, not here).\n";
  o << "# Run from plots/: gnuplot " << fig.name
    << ".gp   (or gnuplot -e \"datadir='...'; outdir='...'\" " << fig.name << ".gp)\n";
  // reset: a script's picture must not depend on the scripts run before it in the same gnuplot
  o << "reset\n";
  o << "if (!exists(\"datadir\")) datadir = 'data'\n";
  o << "if (!exists(\"outdir\")) outdir = '.'\n";
  o << "data = datadir.'/" << fig.name << ".csv'\n";
  o << "set encoding utf8\n";
  o << "do for [fmt in \"png svg\"] {\n";
  const int rows = std::max(fig.rows, 1),
            cols = int(fig.panels.size() + std::size_t(rows) - 1) / rows;
  const std::string size = "1500," + std::to_string(rows == 1 ? 600 : 560 * rows);
  o << "  if (fmt eq \"png\") { set terminal pngcairo size " << size
    << " enhanced font 'DejaVu Sans,14' }"
    << " else { set terminal svg size " << size << " enhanced font 'DejaVu Sans,14' }\n";
  o << "  set output outdir.'/" << fig.name << ".'.fmt\n";
  o << "  set multiplot layout " << rows << "," << cols << " title "
    << quote("Fig. " + std::to_string(fig.number) + ": " + fig.caption) << " font ',15'\n";
}

}  // namespace

std::string to_gnuplot(const Figure& fig) {
  std::ostringstream o;
  write_gnuplot_head(o, fig);
  // Block indices: all curves first (in panel order), then the arrow sketches (as in to_csv).
  int curve_index = 0, arrow_index = 0;
  bool any_ytic_step = false;
  for (const auto& panel : fig.panels) any_ytic_step = any_ytic_step || panel.ytic_step > 0;
  for (const auto& panel : fig.panels) arrow_index += int(panel.curves.size());
  for (const auto& panel : fig.panels) {
    o << "  unset object; unset arrow; unset label; unset key; set size noratio\n";
    o << "  set datafile separator ','\n";
    o << "  set title " << quote(panel.title) << "\n";
    o << "  set xlabel " << quote(panel.xlabel) << "\n  set ylabel " << quote(panel.ylabel) << "\n";
    o << "  set grid lc rgb '#dddddd'\n  set border lw 1.2\n  set autoscale y\n";
    if (any_ytic_step) {
      if (panel.ytic_step > 0)
        o << "  set ytics " << g17(panel.ytic_step) << "\n";
      else
        o << "  set ytics autofreq\n";
    }
    if (panel.is_arrow_plot)
      write_arrow_panel(o, panel.arrows, arrow_index);
    else
      write_curve_panel(o, panel, curve_index);
  }
  o << "  unset multiplot\n  set output\n}\n";
  return o.str();
}

std::vector<CsvCurve> read_csv_curves(const std::string& csv_text) {
  std::vector<CsvCurve> out;
  std::istringstream in(csv_text);
  std::string line;
  bool in_curve = false;
  while (std::getline(in, line)) {
    if (line.rfind("# curve ", 0) == 0) {
      out.push_back({line, {}, {}});
      in_curve = true;
      continue;
    }
    if (line.rfind("# arrows", 0) == 0) {
      in_curve = false;
      continue;
    }
    if (!in_curve || line.empty() || line[0] == '#' || line[0] == 'a') continue;
    double y = 0, v = 0, e = 0;
    if (std::sscanf(line.c_str(), "%lf,%lf,%lf", &y, &v, &e) == 3) {
      out.back().abs_y.push_back(y);
      out.back().value.push_back(v);
    }
  }
  return out;
}

}  // namespace fsq::figures
