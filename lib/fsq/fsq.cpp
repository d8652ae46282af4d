#include "fsq/fsq.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "fsq/oracle/oracle.hpp"
#include "fsq/oracle/sweep.hpp"

namespace fsq {
namespace {

using nlohmann::json;

json point_json(Vec2 v) { return json::array({v[0], v[1]}); }

/// The surface as a scene writes it (scene.hpp), so that parse_scene checks it with its messages.
json surface_json(const Surface& s) {
  struct Writer {
    json operator()(const FlatSurface&) const { return {{"type", "flat"}}; }
    json operator()(const DiscSurface& d) const {
      return {{"type", "disc"},
              {"center", point_json(d.centre)},
              {"radius", d.radius},
              {"fluid", d.fluid_inside ? "inside" : "outside"}};
    }
    json operator()(const PolygonSurface& p) const {
      json vertices = json::array();
      for (Vec2 v : p.vertices) vertices.push_back(point_json(v));
      return {{"type", "polygon"}, {"vertices", vertices}};
    }
    json operator()(const WaveSurface& w) const {
      return {{"type", "wave"},
              {"amplitude", w.amplitude},
              {"wavenumber", w.wavenumber},
              {"phase", w.phase},
              {"level", w.level}};
    }
  };
  return std::visit(Writer{}, s);
}

json kernel_json(const KernelChoice& k) {
  json j{{"type", k.type}, {"h", k.h}};
  if (k.type == "gaussian") j["b"] = k.b;
  return j;
}

/// A column of n points with `components` values each, zero until filled.
Column& column(Batch& b, const std::string& name, std::size_t components) {
  Column& c = b.columns[name];
  c.components = components;
  c.value.assign(b.size * components, 0.0);
  c.error.assign(b.size, 0.0);
  return c;
}

void put(Column& c, std::size_t i, const ScalarEstimate& e) {
  c.value[i] = e.value;
  c.error[i] = e.error;
}

void put(Column& c, std::size_t i, const VectorEstimate& e) {
  c.value[2 * i] = e.value[0];
  c.value[2 * i + 1] = e.value[1];
  c.error[i] = e.error;
}

/// Where each of a point's results goes: found once per batch (the map's nodes stay put), not
/// looked up by name at every point. gradp[k] and divu[k] follow the request's order, as
/// PointResult's do.
struct Slots {
  Column *gamma = nullptr, *grad_gamma = nullptr, *grad_gamma_surface = nullptr, *p = nullptr;
  std::vector<Column*> gradp, divu;
  std::vector<double>*p_exact = nullptr, *gradp_exact = nullptr, *divu_exact = nullptr;
};

/// The columns of what the scene asks, laid out for n points.
Slots make_columns(const Request& r, Batch& b) {
  Slots s;
  if (r.gamma) s.gamma = &column(b, "Gamma", 1);
  if (r.grad_gamma) s.grad_gamma = &column(b, "gradGamma", 2);
  if (r.grad_gamma_surface) s.grad_gamma_surface = &column(b, "gradGamma_surface", 2);
  if (r.p_mean) s.p = &column(b, "p", 1);
  for (GradientForm f : r.gradp) s.gradp.push_back(&column(b, "gradp:" + gradient_form_name(f), 2));
  for (DivergenceForm f : r.divu)
    s.divu.push_back(&column(b, "divu:" + divergence_form_name(f), 1));
  auto exact = [&](const char* name, std::size_t n) {
    std::vector<double>& v = b.exact[name];
    v.assign(n, 0.0);
    return &v;
  };
  if (r.p_mean || !r.gradp.empty()) s.p_exact = exact("p", b.size);
  if (!r.gradp.empty()) s.gradp_exact = exact("gradp", 2 * b.size);
  if (!r.divu.empty()) s.divu_exact = exact("divu", b.size);
  return s;
}

void fill(const PointResult& r, std::size_t i, const Slots& s, Batch& b) {
  if (r.gamma) put(*s.gamma, i, *r.gamma);
  if (r.grad_gamma) put(*s.grad_gamma, i, *r.grad_gamma);
  if (r.grad_gamma_surface) put(*s.grad_gamma_surface, i, *r.grad_gamma_surface);
  if (r.p_mean) put(*s.p, i, *r.p_mean);
  for (std::size_t k = 0; k < r.gradp.size(); ++k) put(*s.gradp[k], i, r.gradp[k].second);
  for (std::size_t k = 0; k < r.divu.size(); ++k) put(*s.divu[k], i, r.divu[k].second);
  if (s.p_exact) (*s.p_exact)[i] = r.p_exact;
  if (s.gradp_exact) {
    (*s.gradp_exact)[2 * i] = r.gradp_exact[0];
    (*s.gradp_exact)[2 * i + 1] = r.gradp_exact[1];
  }
  if (s.divu_exact) (*s.divu_exact)[i] = r.divu_exact;
  b.evaluations[i] = r.evaluations;
  b.worst_relative[i] = r.worst_relative;
}

}  // namespace

Scene make_scene(const Problem& problem, std::span<const std::array<double, 2>> points) {
  if (points.empty()) throw SceneError("scene: points: is empty");  // as parse_scene says it
  // the scene reader checks all but the points with the first of them; set_points checks the
  // rest as it would, without writing every point into JSON
  json j{{"kernel", kernel_json(problem.kernel)},
         {"surface", surface_json(problem.surface)},
         {"points", json::array({point_json(points[0])})},
         {"p", problem.p.expression},
         {"u", {problem.u[0].expression, problem.u[1].expression}},
         {"tolerance", problem.tolerance}};
  if (!problem.quantities.empty()) j["quantities"] = problem.quantities;
  Scene scene = parse_scene(j);
  set_points(scene, points);
  return scene;
}

Batch evaluate(const Problem& problem, std::span<const std::array<double, 2>> points, int threads) {
  const Scene scene = make_scene(problem, points);
  const Oracle oracle(scene);
  const std::vector<PointResult> results = evaluate_points(oracle, points, threads);
  Batch b;
  b.size = points.size();
  const Slots slots = make_columns(scene.request, b);
  b.reached.assign(b.size, 0);
  b.worst_relative.assign(b.size, 0.0);
  b.evaluations.assign(b.size, 0);
  for (std::size_t i = 0; i < b.size; ++i) {
    fill(results[i], i, slots, b);
    b.reached[i] = results[i].converged && results[i].worst_relative <= scene.tolerance;
  }
  return b;
}

const Column& Batch::at(const std::string& name) const {
  const auto c = columns.find(name);
  if (c == columns.end()) throw std::out_of_range("fsq::Batch: no quantity \"" + name + "\"");
  return c->second;
}

bool Batch::all_reached() const {
  return std::all_of(reached.begin(), reached.end(), [](std::uint8_t r) { return r != 0; });
}

}  // namespace fsq
