#include "fsq/paper/table2.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "fsq/numerics/format.hpp"
#include "fsq/oracle/oracle.hpp"
#include "fsq/paper/detail/domain_integral.hpp"
#include "fsq/paper/detail/exchanged_forms.hpp"

namespace fsq {

namespace {

using nlohmann::json;

// The forms the pairs use, in one order for the integrand's layout.
constexpr std::array<GradientForm, 5> kGrad{GradientForm::full, GradientForm::S, GradientForm::B,
                                            GradientForm::C, GradientForm::D};
constexpr std::array<DivergenceForm, 5> kDiv{DivergenceForm::full, DivergenceForm::S,
                                             DivergenceForm::B, DivergenceForm::C,
                                             DivergenceForm::D};
constexpr std::array<const char*, 5> kNames{"full", "S", "B", "C", "D"};

// Table I of the paper (consistency close to the free surface), in kNames order.
constexpr std::array<bool, 5> kPaperDivConsistent{true, true, true, false, true};
constexpr std::array<bool, 5> kPaperGradConsistent{false, true, false, true, false};

std::size_t form_index(const std::string& name) {
  for (std::size_t i = 0; i < kNames.size(); ++i)
    if (name == kNames[i]) return i;
  throw std::invalid_argument("table2: unknown form '" + name + "'");
}

// The integrand's components at x. Per gradient form g: dw.G, G_x, G_y, (x - xc) x G, |G|,
// |x - xc| |G|; per divergence form f: p <div dw>^f; then the surface integrals: dw.(grad-p
// surface term), p (div surface term), p (div surface term) / Gamma.
constexpr std::size_t kPerGrad = 6;
constexpr std::size_t grad_slot(std::size_t g, std::size_t k) { return kPerGrad * g + k; }
constexpr std::size_t div_slot(std::size_t f) { return kPerGrad * kGrad.size() + f; }
constexpr std::size_t kGradSurface = div_slot(kDiv.size());
constexpr std::size_t kDivSurface = kGradSurface + 1;
constexpr std::size_t kDivSurfaceShepard = kGradSurface + 2;
constexpr std::size_t kComponents = kGradSurface + 3;

const char* kQuantitiesBase[] = {"Gamma", "gradp:full,surface,S,B", "divu:full,surface,S,B,D"};
const char* kQuantitiesAll[] = {"Gamma", "gradp:full,surface,S,B,C,D", "divu:full,surface,S,B,C,D"};

struct DomainCase {
  Table2Domain info;
  json surface;
  std::array<double, 2> centre{};
  std::array<double, 4> box{};  ///< x0, x1, y0, y1: a box holding the domain
  DomainRule rule;
};

Scene make_scene(const Table2Config& c, const DomainCase& d,
                 std::span<const char* const> quantities) {
  json j{{"kernel", {{"type", "gaussian"}, {"h", c.h}, {"b", c.b}}},
         {"surface", d.surface},
         {"points", json::array({json::array({d.centre[0], d.centre[1]})})},
         {"p", d.info.p},
         {"u", {c.dw[0], c.dw[1]}},
         {"quantities", quantities},
         {"tolerance", kDefaultTolerance}};
  return parse_scene(j);
}

// The shortest text that reads back as v.
std::string number_text(double v) {
  char buf[32];
  const auto end = std::to_chars(buf, buf + sizeof buf, v).ptr;
  return std::string(buf, end);
}

// " + c*term" or " - |c|*term".
std::string signed_term(double c, const char* term) {
  std::string s = c < 0 ? " - " : " + ";
  if (std::abs(c) != 1.0) s.append(number_text(std::abs(c))).append("*");
  return s.append(term);
}

std::vector<DomainCase> domain_cases(const Table2Config& c) {
  const double delta = c.b * c.h;
  std::string asym = "(1";
  asym.append(signed_term(c.a, "x"))
      .append(signed_term(c.b_y, "y"))
      .append(signed_term(c.c_xy, "x*y"))
      .append(")");
  std::vector<DomainCase> out;
  {
    DomainCase d;
    d.info.name = "disc";
    d.info.description =
        "disc of radius " + number_text(c.radius) + " about the origin, fluid inside";
    const std::string r2 = number_text(c.radius * c.radius);
    d.info.p = "(" + r2;
    d.info.p.append(" - x^2 - y^2)*").append(asym);
    d.surface = {
        {"type", "disc"}, {"center", {0.0, 0.0}}, {"radius", c.radius}, {"fluid", "inside"}};
    d.box = {-c.radius, c.radius, -c.radius, c.radius};
    d.rule = disc_rule({0.0, 0.0}, c.radius, delta, c.kronrod, c.angles);
    out.push_back(std::move(d));
  }
  {
    DomainCase d;
    d.info.name = "rectangle";
    const std::string L = number_text(c.length), H = number_text(c.height);
    d.info.description = "rectangle [0, " + L;
    d.info.description.append("] x [0, ").append(H).append("], every side free");
    d.info.p = "x*(" + L;
    d.info.p.append(" - x)*y*(").append(H).append(" - y)*").append(asym);
    d.surface = {
        {"type", "polygon"},
        {"vertices", {{0.0, 0.0}, {c.length, 0.0}, {c.length, c.height}, {0.0, c.height}}}};
    d.centre = {c.length / 2, c.height / 2};
    d.box = {0.0, c.length, 0.0, c.height};
    d.rule = rectangle_rule(c.length, c.height, delta, c.kronrod);
    out.push_back(std::move(d));
  }
  for (auto& d : out) d.info.nodes = d.rule.size();
  return out;
}

const VectorEstimate* find(const PointResult& r, GradientForm f) {
  for (const auto& [g, e] : r.gradp)
    if (g == f) return &e;
  return nullptr;
}
const ScalarEstimate* find(const PointResult& r, DivergenceForm f) {
  for (const auto& [g, e] : r.divu)
    if (g == f) return &e;
  return nullptr;
}

// The integrand of every Table II integral at x (layout above).
void integrand(const Oracle& oracle, std::array<double, 2> centre, std::array<double, 2> x,
               std::span<double> v, std::span<double> e) {
  const PointResult r = oracle.evaluate(x);
  const Scene& s = oracle.scene();
  const double p = s.p(x[0], x[1]);
  const std::array<double, 2> w{s.u(x[0], x[1]), s.v(x[0], x[1])};
  const std::array<double, 2> rel{x[0] - centre[0], x[1] - centre[1]};
  const double w1 = std::abs(w[0]) + std::abs(w[1]), rel1 = std::abs(rel[0]) + std::abs(rel[1]);
  const double rel_norm = std::hypot(rel[0], rel[1]);
  for (std::size_t g = 0; g < kGrad.size(); ++g) {
    const VectorEstimate* G = find(r, kGrad[g]);
    if (G == nullptr) continue;  // not asked (pending): zeros
    const auto& gv = G->value;
    const double norm = std::hypot(gv[0], gv[1]);
    const double values[kPerGrad] = {w[0] * gv[0] + w[1] * gv[1],     gv[0], gv[1],
                                     rel[0] * gv[1] - rel[1] * gv[0], norm,  rel_norm * norm};
    // |G| - |G~| <= |G - G~| <= sqrt 2 max component error
    const double errors[kPerGrad] = {w1 * G->error,
                                     G->error,
                                     G->error,
                                     rel1 * G->error,
                                     std::sqrt(2.0) * G->error,
                                     rel_norm * std::sqrt(2.0) * G->error};
    for (std::size_t k = 0; k < kPerGrad; ++k) {
      v[grad_slot(g, k)] = values[k];
      e[grad_slot(g, k)] = errors[k];
    }
  }
  for (std::size_t f = 0; f < kDiv.size(); ++f) {
    const ScalarEstimate* D = find(r, kDiv[f]);
    if (D == nullptr) continue;
    v[div_slot(f)] = p * D->value;
    e[div_slot(f)] = std::abs(p) * D->error;
  }
  const VectorEstimate* gs = find(r, GradientForm::surface);
  const ScalarEstimate* ds = find(r, DivergenceForm::surface);
  v[kGradSurface] = w[0] * gs->value[0] + w[1] * gs->value[1];
  e[kGradSurface] = w1 * gs->error;
  v[kDivSurface] = p * ds->value;
  e[kDivSurface] = std::abs(p) * ds->error;
  const double gamma = r.gamma->value;
  v[kDivSurfaceShepard] = p * ds->value / gamma;
  e[kDivSurfaceShepard] =
      std::abs(p) * (ds->error + std::abs(ds->value) * r.gamma->error / gamma) / gamma;
}

constexpr std::size_t index_of(GradientForm f) {
  for (std::size_t i = 0; i < kGrad.size(); ++i)
    if (kGrad[i] == f) return i;
  return kGrad.size();
}
constexpr std::size_t kGradC = index_of(GradientForm::C), kGradD = index_of(GradientForm::D);
constexpr std::size_t kDivC = 3;
static_assert(kDiv[kDivC] == DivergenceForm::C);

// An upper bound of |grad p| on the box {x0, x1, y0, y1}: the largest value on a 200 x 200 grid,
// plus a bound of the Hessian's norm (Frobenius; each second derivative bounded by abs_bound about
// the box's centre) times the farthest a point of the box lies from a node.
double gradient_bound(const Polynomial2& p, const std::array<double, 4>& box) {
  const auto [x0, x1, y0, y1] = box;
  const Polynomial2 px = p.dx(), py = p.dy();
  constexpr int n = 200;
  double largest = 0.0;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) {
      const double x = x0 + (x1 - x0) * i / n, y = y0 + (y1 - y0) * j / n;
      largest = std::max(largest, std::hypot(px(x, y), py(x, y)));
    }
  const double cx = 0.5 * (x0 + x1), cy = 0.5 * (y0 + y1),
               radius = 0.5 * std::hypot(x1 - x0, y1 - y0);
  auto bound = [&](const Polynomial2& f) { return f.shifted(cx, cy).abs_bound(radius); };
  const double hxx = bound(px.dx()), hxy = bound(px.dy()), hyy = bound(py.dy());
  const double hessian = std::sqrt(hxx * hxx + 2 * hxy * hxy + hyy * hyy);
  const double reach = 0.5 * std::hypot((x1 - x0) / n, (y1 - y0) / n);
  return (largest + hessian * reach) * (1 + 1e-12);
}

// The weights of the Table II integrals of a gradient form, in the slot order above: dw, (1, 0),
// (0, 1), (x - xc) x . = (-(y - yc), x - xc); and for the two norms, which are not linear in the
// form, the weights of lower bounds: |G| >= G . grad p / M and |x - xc| |G| >= |x - xc|^2 G .
// grad p / (M rho), M >= max |grad p| and rho >= max |x - xc| over the domain.
std::vector<VectorWeight> table2_weights(const Scene& s, const DomainCase& d) {
  const Polynomial2 X = Polynomial2::x() - Polynomial2::constant(d.centre[0]);
  const Polynomial2 Y = Polynomial2::y() - Polynomial2::constant(d.centre[1]);
  const auto [x0, x1, y0, y1] = d.box;
  double rho = 0.0;
  for (double x : {x0, x1})
    for (double y : {y0, y1}) rho = std::max(rho, std::hypot(x - d.centre[0], y - d.centre[1]));
  const double M = gradient_bound(s.p, d.box);
  const Polynomial2 px = s.p.dx() * (1.0 / M), py = s.p.dy() * (1.0 / M),
                    r2 = (X * X + Y * Y) * (1.0 / rho);
  return {{s.u, s.v},
          {Polynomial2::constant(1.0), Polynomial2{}},
          {Polynomial2{}, Polynomial2::constant(1.0)},
          {-Y, X},
          {px, py},
          {r2 * px, r2 * py}};
}

// The C and D slots of the integrand at x, by the exchanged order (exchanged_forms.hpp).
void exchanged_integrand(const ExchangedForms& forms, std::array<double, 2> x, std::span<double> v,
                         std::span<double> e) {
  const ExchangedValues r = forms(x);
  for (std::size_t k = 0; k < kPerGrad; ++k) {
    v[grad_slot(kGradC, k)] = r.grad_C[k].value;
    e[grad_slot(kGradC, k)] = r.grad_C[k].error;
    v[grad_slot(kGradD, k)] = r.grad_D[k].value;
    e[grad_slot(kGradD, k)] = r.grad_D[k].error;
  }
  v[div_slot(kDivC)] = r.div_C.value;
  e[div_slot(kDivC)] = r.div_C.error;
}

// Table I's verdict for a form, from table1.json ({"rows": [{"form": "gradp:C", "geometry":
// "flat", "surface": {"consistent": true}, ...}]}) when it has the form, else the paper's.
struct Consistency {
  bool value;
  std::string source;
};
Consistency table1_consistency(const json& table1, const std::string& form,
                               const std::vector<std::string>& geometries, bool paper) {
  if (table1.is_object() && table1.contains("rows"))
    for (const auto& geometry : geometries)
      for (const auto& row : table1["rows"])
        if (row.value("form", "") == form && row.value("geometry", "") == geometry &&
            row.contains("surface") && row["surface"].contains("consistent") &&
            row["surface"]["consistent"].is_boolean())
          return {row["surface"]["consistent"].get<bool>(), "table1.json (" + geometry + ")"};
  return {paper, "paper Table I"};
}

json load_table1(const std::string& path) {
  if (path.empty()) return nullptr;
  std::ifstream in(path);
  if (!in) return nullptr;
  return json::parse(in, nullptr, /*allow_exceptions=*/false);
}

Measured ratio(double numerator, double numerator_error, double denominator,
               double denominator_error) {
  const double v = std::abs(numerator) / denominator;
  return {v, (numerator_error + v * denominator_error) / denominator};
}

Table2Row measure_row(const Table2Pair& pair, const DomainCase& d, const DomainIntegral& I,
                      const std::string& refusal, const json& table1, bool exchanged) {
  Table2Row row;
  row.div = pair.div;
  row.grad = pair.grad;
  row.domain = d.info.name;
  row.paper = pair.paper;
  const std::size_t f = form_index(pair.div), g = form_index(pair.grad);
  const std::vector<std::string> geometries = d.info.name == "disc"
                                                  ? std::vector<std::string>{"drop", "disc", "flat"}
                                                  : std::vector<std::string>{"flat"};
  const Consistency cd = table1_consistency(table1, std::string("divu:") + pair.div, geometries,
                                            kPaperDivConsistent[f]);
  const Consistency cg = table1_consistency(table1, std::string("gradp:") + pair.grad, geometries,
                                            kPaperGradConsistent[g]);
  row.consistent = cd.value && cg.value;
  row.consistency_source = cd.source == cg.source ? cd.source : cd.source + ", " + cg.source;
  row.surface_integral_in_definition = kDiv[f] == DivergenceForm::full ||
                                       kDiv[f] == DivergenceForm::S ||
                                       kGrad[g] == GradientForm::full;
  const auto needs_gamma_star = [](std::size_t i, bool grad) {
    return grad ? (kGrad[i] == GradientForm::C || kGrad[i] == GradientForm::D)
                : kDiv[i] == DivergenceForm::C;
  };
  const bool gamma_star = needs_gamma_star(f, false) || needs_gamma_star(g, true);
  if (gamma_star && !refusal.empty()) {
    row.pending = true;
    row.pending_reason = refusal;
    return row;
  }
  row.method = !gamma_star ? "pointwise" : exchanged ? "exchanged" : "nested";
  row.momentum_scale_lower_bound = exchanged && needs_gamma_star(g, true);
  const auto& val = I.value;
  const auto& err = I.error;
  row.pvw_div_term = {val[div_slot(f)], err[div_slot(f)]};
  row.pvw_grad_term = {val[grad_slot(g, 0)], err[grad_slot(g, 0)]};
  const double scale = std::abs(row.pvw_div_term.value) + std::abs(row.pvw_grad_term.value);
  const double scale_error = row.pvw_div_term.error + row.pvw_grad_term.error;
  row.pvw_residual =
      ratio(row.pvw_div_term.value + row.pvw_grad_term.value, scale_error, scale, scale_error);
  const double gx = val[grad_slot(g, 1)], gy = val[grad_slot(g, 2)];
  const double g_error = std::max(err[grad_slot(g, 1)], err[grad_slot(g, 2)]);
  row.momentum_linear = ratio(std::hypot(gx, gy), std::sqrt(2.0) * g_error, val[grad_slot(g, 4)],
                              err[grad_slot(g, 4)]);
  row.momentum_angular =
      ratio(val[grad_slot(g, 3)], err[grad_slot(g, 3)], val[grad_slot(g, 5)], err[grad_slot(g, 5)]);
  // the pair's surface integrals, as a share of the PVW terms
  double surface = 0.0, surface_error = 0.0;
  if (kDiv[f] == DivergenceForm::full || kDiv[f] == DivergenceForm::S) {
    const std::size_t k = kDiv[f] == DivergenceForm::full ? kDivSurface : kDivSurfaceShepard;
    surface += std::abs(val[k]);
    surface_error += err[k];
  }
  if (kGrad[g] == GradientForm::full) {
    surface += std::abs(val[kGradSurface]);
    surface_error += err[kGradSurface];
  }
  row.surface_terms = ratio(surface, surface_error, scale, scale_error);
  row.pvw = verdict(row.pvw_residual);
  const auto linear = verdict(row.momentum_linear), angular = verdict(row.momentum_angular);
  if (linear && angular) row.momenta = *linear && *angular;
  if ((linear && !*linear) || (angular && !*angular)) row.momenta = false;
  const auto vanish = verdict(row.surface_terms);
  if (vanish) row.no_surface_terms = *vanish;
  return row;
}

}  // namespace

const std::vector<Table2Pair>& table2_pairs() {
  // docs/paper.md#table-ii: consistency, PVW satisfied (h > 0), momenta conserved, no surface
  // terms needed
  static const std::vector<Table2Pair> pairs{
      {"full", "full", {false, false, false, false}}, {"S", "S", {true, false, false, false}},
      {"B", "full", {false, false, false, true}},     {"B", "S", {true, false, false, true}},
      {"B", "D", {false, false, true, true}},         {"C", "C", {false, true, true, true}},
      {"D", "D", {false, true, true, true}},          {"B", "B", {false, true, true, true}},
      {"B", "C", {true, false, true, true}}};
  return pairs;
}

std::optional<bool> verdict(const Measured& m) {
  if (m.value + m.error <= kSatisfiedBelow) return true;
  if (m.value - m.error >= kViolatedAbove) return false;
  return std::nullopt;
}

namespace {

// The nested and the exchanged C/D integrals on one domain (the linear slots: not the norms,
// whose exchanged slots are lower bounds): the largest difference over their summed estimates,
// and over the component's L1 norm.
ExchangeCheck compare_exchanged(const DomainIntegral& nested, const DomainIntegral& exchanged) {
  ExchangeCheck c;
  auto compare = [&](std::size_t slot, const std::string& name) {
    const double difference = std::abs(nested.value[slot] - exchanged.value[slot]);
    const double ratio = difference / (nested.error[slot] + exchanged.error[slot]);
    c.relative = std::max(c.relative, difference / nested.l1[slot]);
    if (ratio >= c.ratio) {
      c.ratio = ratio;
      c.worst = name;
    }
  };
  const char* slot_names[] = {"dw.G", "G_x", "G_y", "(x - xc) x G"};
  for (std::size_t k = 0; k < 4; ++k) {
    compare(grad_slot(kGradC, k), std::string("gradp:C ") + slot_names[k]);
    compare(grad_slot(kGradD, k), std::string("gradp:D ") + slot_names[k]);
  }
  compare(div_slot(kDivC), "p divu:C");
  return c;
}

}  // namespace

Table2 compute_table2(const Table2Config& config) {
  Table2 out;
  out.config = config;
  const json table1 = load_table1(config.table1_json);
  for (const DomainCase& d : domain_cases(config)) {
    Table2Domain info = d.info;
    const Scene base = make_scene(config, d, kQuantitiesBase);
    const ExchangedForms forms(base.kernel, base.surface, base.p, base.u, base.v,
                               table2_weights(base, d), base.p);
    auto exchanged_only = [&](std::array<double, 2> x, std::span<double> v, std::span<double> e) {
      exchanged_integrand(forms, x, v, e);
    };
    // The C and D rows: nested (the oracle's forms at each node) where that is fast (the disc),
    // else by the exchanged order. A polygon's nested C/D (polygon_inverse_gamma_moments.hpp) need
    // a Gamma(x*) at every radial node near the corners, too slow for the rectangle's outer rule.
    const bool polygon = std::holds_alternative<PolygonSurface>(base.surface);
    info.cd_method = polygon && !config.nested_polygon ? "exchanged" : "nested";
    std::optional<Oracle> oracle;
    std::string refusal;
    if (info.cd_method == "nested") {
      try {
        oracle.emplace(make_scene(config, d, kQuantitiesAll));
      } catch (const SceneError& e) {
        refusal = e.what();
      }
    }
    if (!oracle) oracle.emplace(base);
    const Oracle& o = *oracle;
    const bool exchanged = info.cd_method == "exchanged";
    auto progress = [&](const std::string& what) -> DomainProgress {
      if (!config.progress) return {};
      return [&config, what](std::size_t done, std::size_t total) {
        config.progress(what, done, total);
      };
    };
    const DomainIntegral I = integrate_domain(
        d.rule, kComponents,
        [&](std::array<double, 2> x, std::span<double> v, std::span<double> e) {
          integrand(o, d.centre, x, v, e);
          if (exchanged) exchanged_only(x, v, e);
        },
        config.threads, progress(d.info.name));
    if (!exchanged && refusal.empty())
      info.exchange_check =
          compare_exchanged(I, integrate_domain(d.rule, kComponents, exchanged_only, config.threads,
                                                progress(d.info.name + ", exchanged")));
    out.domains.push_back(info);
    for (const Table2Pair& pair : table2_pairs())
      out.rows.push_back(measure_row(pair, d, I, refusal, table1, exchanged));
  }
  return out;
}

namespace {

json optional_bool(const std::optional<bool>& b) { return b ? json(*b) : json(nullptr); }

}  // namespace

json to_json(const Table2& t) {
  json rows = json::array();
  for (const Table2Row& r : t.rows) {
    json j{{"div", r.div},
           {"grad", r.grad},
           {"domain", r.domain},
           {"consistent", r.consistent},
           {"consistency_source", r.consistency_source},
           {"pending", r.pending},
           {"method", r.method},
           {"surface_integral_in_definition", r.surface_integral_in_definition},
           {"paper",
            {{"consistent", r.paper.consistent},
             {"pvw", r.paper.pvw},
             {"momenta", r.paper.momenta},
             {"no_surface_terms", r.paper.no_surface_terms}}}};
    if (r.pending) {
      j["pending_reason"] = r.pending_reason;
      for (const char* k : {"pvw_residual", "pvw", "momentum_linear", "momentum_angular", "momenta",
                            "surface_terms", "no_surface_terms"})
        j[k] = nullptr;
    } else {
      j["pvw_residual"] = r.pvw_residual.value;
      j["pvw_residual_error"] = r.pvw_residual.error;
      j["pvw_div_term"] = {{"value", r.pvw_div_term.value}, {"error", r.pvw_div_term.error}};
      j["pvw_grad_term"] = {{"value", r.pvw_grad_term.value}, {"error", r.pvw_grad_term.error}};
      j["pvw"] = optional_bool(r.pvw);
      j["momentum_linear"] = r.momentum_linear.value;
      j["momentum_linear_error"] = r.momentum_linear.error;
      j["momentum_angular"] = r.momentum_angular.value;
      j["momentum_angular_error"] = r.momentum_angular.error;
      j["momentum_scale"] = r.momentum_scale_lower_bound
                                ? "lower bound: int <grad p>.grad p dV / max |grad p|"
                                : "int |<grad p>| dV";
      j["momenta"] = optional_bool(r.momenta);
      j["surface_terms"] = r.surface_terms.value;
      j["surface_terms_error"] = r.surface_terms.error;
      j["no_surface_terms"] = optional_bool(r.no_surface_terms);
    }
    rows.push_back(j);
  }
  json domains = json::array();
  for (const auto& d : t.domains) {
    json j{{"name", d.name},
           {"description", d.description},
           {"p", d.p},
           {"nodes", d.nodes},
           {"cd_method", d.cd_method}};
    if (d.exchange_check)
      j["exchange_check"] = {{"ratio", d.exchange_check->ratio},
                             {"relative", d.exchange_check->relative},
                             {"worst", d.exchange_check->worst}};
    domains.push_back(j);
  }
  const Table2Config& c = t.config;
  return {
      {"rows", rows},
      {"domains", domains},
      {"kernel", {{"type", "gaussian"}, {"h", c.h}, {"b", c.b}, {"delta", c.b * c.h}}},
      {"dw", {c.dw[0], c.dw[1]}},
      {"rule", {{"kronrod", c.kronrod}, {"angles", c.angles}}},
      {"thresholds", {{"satisfied_below", kSatisfiedBelow}, {"violated_above", kViolatedAbove}}}};
}

namespace {

std::string yes_no(bool b) { return b ? "Yes" : "No"; }

// "Yes" / "No" / "?" for a measured verdict, with a mark where it differs from the paper.
std::string measured_cell(const std::optional<bool>& m, bool paper) {
  if (!m) return "undecided";
  std::string s = yes_no(*m);
  if (*m != paper) s.append(" (paper: ").append(yes_no(paper)).append(")");
  return s;
}

constexpr const char* kRatio = "%.1e";  // a measured ratio in the table: two significant digits

}  // namespace

std::string to_markdown(const Table2& t) {
  std::ostringstream o;
  const Table2Config& c = t.config;
  o << "# Table II, measured (fsq table2)\n\n"
    << "Gaussian kernel, h = " << c.h << ", b = " << c.b << " (delta = " << c.b * c.h << "). "
    << "dw = (" << c.dw[0] << ", " << c.dw[1] << ").\n\n";
  for (const auto& d : t.domains)
    o << "- " << d.name << ": " << d.description << "; p = " << d.p << "; " << d.nodes
      << " quadrature nodes; C and D "
      << (d.cd_method == "nested" ? "nested (the oracle's forms at every node)"
                                  : "by the exchanged order (*)")
      << "\n";
  o << "\nPVW residual: |int p <div dw> + int dw.<grad p>| / (|int p <div dw>| + |int dw.<grad "
       "p>|) (eq. 28); "
       "momenta: |int <grad p>| / int |<grad p>| and |int (x - xc) x <grad p>| / int |x - xc| "
       "|<grad p>|; "
       "surface: the share of the pair's surface integrals in the PVW terms. Verdict Yes when "
       "value + "
       "estimate <= 1e-10, No when value - estimate >= 1e-4; the paper's verdict in brackets where "
       "it differs.\n\n"
    << "| div u | grad p | domain | consistent | PVW residual | PVW | linear momentum | angular "
       "momentum | "
       "momenta | surface terms | no surface terms |\n"
    << "|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const Table2Row& r : t.rows) {
    o << "| " << r.div << " | " << r.grad << " | " << r.domain
      << (r.method == "exchanged" ? " (*)" : "") << " | "
      << measured_cell(r.consistent, r.paper.consistent) << " | ";
    if (r.pending) {
      o << "pending | pending (paper: " << yes_no(r.paper.pvw)
        << ") | pending | pending | pending (paper: " << yes_no(r.paper.momenta)
        << ") | pending | pending (paper: " << yes_no(r.paper.no_surface_terms) << ") |\n";
      continue;
    }
    o << format_number(kRatio, r.pvw_residual.value) << " ± "
      << format_number(kRatio, r.pvw_residual.error) << " | " << measured_cell(r.pvw, r.paper.pvw)
      << " | " << format_number(kRatio, r.momentum_linear.value) << " | "
      << format_number(kRatio, r.momentum_angular.value) << " | "
      << measured_cell(r.momenta, r.paper.momenta) << " | "
      << format_number(kRatio, r.surface_terms.value) << " | "
      << measured_cell(r.no_surface_terms, r.paper.no_surface_terms) << " |\n";
  }
  o << "\nConsistency: " << (t.rows.empty() ? std::string("-") : t.rows.front().consistency_source)
    << " (a pair is consistent when both its forms are).\n";
  for (const auto& d : t.domains)
    if (d.exchange_check)
      o << "\nThe exchanged order against the nested C/D integrals on the " << d.name
        << ": largest difference " << format_number(kRatio, d.exchange_check->ratio)
        << " of their summed estimates (" << d.exchange_check->worst << "), "
        << format_number(kRatio, d.exchange_check->relative) << " of the integrand's L1 norm.\n";
  for (const auto& d : t.domains)
    if (d.cd_method == "exchanged") {
      o << "\n(*) On the " << d.name
        << ", C and D by exchanging the order of integration (exchanged_forms.hpp): int g(x) . int "
           "f(x*) "
           "grad W(x - x*) / Gamma(x*) dV* dV = - int f(x*) / Gamma(x*) <div g>^std(x*) dV*, which "
           "needs Gamma at "
           "one point a node (the nested form needs 10^4-10^5 near a corner). That exchange is "
           "also the paper's "
           "proof of the identities: the PVW residuals of (C, C), (D, D) and the momenta of C and "
           "D cancel node by "
           "node here, so they show round-off by construction; measured are the violated "
           "identities and the "
           "sizes. The momenta's denominators are lower bounds (int <grad p>.grad p dV / max |grad "
           "p|), so their "
           "ratios are upper bounds.\n";
      break;
    }
  std::string last_domain;
  for (const Table2Row& r : t.rows)
    if (r.pending && r.domain != last_domain) {
      last_domain = r.domain;
      o << "\nPending on the " << r.domain << ": these forms are not computed there (\""
        << r.pending_reason << "\").\n";
    }
  return o.str();
}

}  // namespace fsq
