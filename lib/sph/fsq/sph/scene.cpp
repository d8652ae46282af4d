#include "fsq/sph/scene.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>

namespace fsq::sph {
namespace {

using json = nlohmann::json;

[[noreturn]] void bad(const std::string& field, const std::string& what) {
  throw SceneError("scene field '" + field + "': " + what);
}

const json* find(const json& j, const std::string& key) {
  auto it = j.find(key);
  return it == j.end() || it->is_null() ? nullptr : &*it;
}

double number(const json& j, const std::string& key, const std::string& path, double fallback,
              bool positive = false) {
  const json* v = find(j, key);
  if (!v) return fallback;
  if (!v->is_number()) bad(path, "expected a number");
  const double x = v->get<double>();
  if (!std::isfinite(x) || (positive && !(x > 0))) bad(path, "expected a positive finite number");
  return x;
}

double required_positive(const json& j, const std::string& key, const std::string& path) {
  if (!find(j, key)) bad(path, "missing");
  return number(j, key, path, 0, true);
}

std::string text(const json& j, const std::string& key, const std::string& path,
                 const std::string& fallback) {
  const json* v = find(j, key);
  if (!v) return fallback;
  if (!v->is_string()) bad(path, "expected a string");
  return v->get<std::string>();
}

std::array<double, 2> point(const json& j, const std::string& path) {
  if (!j.is_array() || j.size() != 2 || !j[0].is_number() || !j[1].is_number())
    bad(path, "expected [x, y]");
  return {j[0].get<double>(), j[1].get<double>()};
}

const json& object(const json& j, const std::string& key, const std::string& path) {
  static const json empty = json::object();
  const json* v = find(j, key);
  if (!v) return empty;
  if (!v->is_object()) bad(path, "expected an object");
  return *v;
}

void parse_kernel(const json& root, Scene& s) {
  const json& k = object(root, "kernel", "kernel");
  s.kernel_type = text(k, "type", "kernel.type", "gaussian");
  s.h_over_dx = number(k, "h_over_dx", "kernel.h_over_dx", 1.33, true);
  s.b = number(k, "b", "kernel.b", 3.0, true);
  try {
    (void)make_kernel(s.kernel_type, 1.0, s.b);
  } catch (const std::exception& e) {
    bad("kernel", e.what());
  }
}

Block parse_block(const json& b, const std::string& path) {
  if (!b.is_object()) bad(path, "expected an object");
  Block out;
  const std::string shape = text(b, "shape", path + ".shape", "rectangle");
  if (shape == "rectangle") {
    if (!find(b, "min") || !find(b, "max")) bad(path, "a rectangle needs \"min\" and \"max\"");
    out.min = point(b["min"], path + ".min");
    out.max = point(b["max"], path + ".max");
    if (!(out.max[0] > out.min[0] && out.max[1] > out.min[1]))
      bad(path + ".max", "must exceed min in x and y");
  } else if (shape == "disc") {
    out.shape = Block::Shape::disc;
    if (!find(b, "center")) bad(path + ".center", "missing");
    out.center = point(b["center"], path + ".center");
    out.radius = required_positive(b, "radius", path + ".radius");
  } else {
    bad(path + ".shape", "expected \"rectangle\" or \"disc\", got \"" + shape + "\"");
  }
  return out;
}

double fluid_height(const Scene& s) {
  double lo = INFINITY, hi = -INFINITY;
  for (const Block& b : s.blocks) {
    const bool disc = b.shape == Block::Shape::disc;
    lo = std::min(lo, disc ? b.center[1] - b.radius : b.min[1]);
    hi = std::max(hi, disc ? b.center[1] + b.radius : b.max[1]);
  }
  return hi - lo;
}

void parse_fluid(const json& root, Scene& s) {
  if (!find(root, "fluid")) bad("fluid", "missing");
  const json& f = object(root, "fluid", "fluid");
  s.eos.rho0 = number(f, "rho0", "fluid.rho0", 1000, true);
  const json* blocks = find(f, "blocks");
  if (!blocks || !blocks->is_array() || blocks->empty())
    bad("fluid.blocks", "expected a non-empty array of blocks");
  for (std::size_t i = 0; i < blocks->size(); ++i)
    s.blocks.push_back(parse_block((*blocks)[i], "fluid.blocks[" + std::to_string(i) + "]"));
  const json& e = object(f, "eos", "fluid.eos");
  const std::string type = text(e, "type", "fluid.eos.type", "tait");
  if (type != "tait" && type != "linear")
    bad("fluid.eos.type", "expected \"tait\" or \"linear\", got \"" + type + "\"");
  s.eos.type = type == "tait" ? EquationOfState::Type::tait : EquationOfState::Type::linear;
  s.eos.gamma = number(e, "gamma", "fluid.eos.gamma", 7.0, true);
  const double g = std::hypot(s.gravity[0], s.gravity[1]);
  if (!find(e, "c0") && !(g > 0))
    bad("fluid.eos.c0", "missing (the default 10 sqrt(g H) needs gravity)");
  s.eos.c0 = number(e, "c0", "fluid.eos.c0", 10.0 * std::sqrt(g * fluid_height(s)), true);
  const json& in = object(f, "initial", "fluid.initial");
  const std::string it = text(in, "type", "fluid.initial.type", "rest");
  if (it == "rest")
    s.initial.type = Initial::Type::rest;
  else if (it == "hydrostatic")
    s.initial.type = Initial::Type::hydrostatic;
  else if (it == "elliptical_drop") {
    s.initial.type = Initial::Type::elliptical_drop;
    s.initial.A = number(in, "A", "fluid.initial.A", 0);
    if (s.blocks.size() != 1 || s.blocks[0].shape != Block::Shape::disc)
      bad("fluid.initial.type", "elliptical_drop needs exactly one disc block");
  } else if (it == "standing_wave") {
    s.initial.type = Initial::Type::standing_wave;
    s.initial.amplitude = number(in, "amplitude", "fluid.initial.amplitude", 0);
    s.initial.mode = static_cast<int>(number(in, "mode", "fluid.initial.mode", 1, true));
    if (s.blocks.size() != 1 || s.blocks[0].shape != Block::Shape::rectangle)
      bad("fluid.initial.type", "standing_wave needs exactly one rectangle block");
  } else if (it == "forced_sway") {
    s.initial.type = Initial::Type::forced_sway;
    if (s.blocks.size() != 1 || s.blocks[0].shape != Block::Shape::rectangle)
      bad("fluid.initial.type", "forced_sway needs exactly one rectangle block");
  } else {
    bad("fluid.initial.type",
        "expected \"rest\", \"hydrostatic\", \"elliptical_drop\", "
        "\"standing_wave\" or \"forced_sway\"");
  }
}

void parse_walls(const json& root, Scene& s) {
  const json& w = object(root, "walls", "walls");
  for (const auto& [key, value] : w.items()) {
    if (!value.is_number()) bad("walls." + key, "expected a number (wall position)");
    const double c = value.get<double>();
    if (key == "left")
      s.walls.left = c;
    else if (key == "right")
      s.walls.right = c;
    else if (key == "bottom")
      s.walls.bottom = c;
    else if (key == "top")
      s.walls.top = c;
    else
      bad("walls." + key, "unknown wall; expected left, right, bottom or top");
  }
  // A particle sees one wall per axis (walls.hpp): the tank must be wider than two supports.
  const double support = std::visit([](const auto& k) { return k.support(); }, s.kernel());
  if (s.walls.left && s.walls.right && *s.walls.right - *s.walls.left < 2 * support)
    bad("walls.right", "tank narrower than two kernel supports");
  if (s.walls.bottom && s.walls.top && *s.walls.top - *s.walls.bottom < 2 * support)
    bad("walls.top", "tank lower than two kernel supports");
}

void parse_time(const json& root, Scene& s) {
  const json& t = object(root, "time", "time");
  s.t_end = number(t, "end", "time.end", 1.0, true);
  const std::string in = text(t, "integrator", "time.integrator", "rk4");
  if (in == "rk4")
    s.integrator = Integrator::rk4;
  else if (in == "symplectic")
    s.integrator = Integrator::symplectic;
  else
    bad("time.integrator", "expected \"rk4\" or \"symplectic\", got \"" + in + "\"");
  s.cfl = number(t, "cfl", "time.cfl", s.integrator == Integrator::rk4 ? 0.5 : 0.25, true);
}

void parse_output(const json& root, Scene& s) {
  const json& o = object(root, "output", "output");
  s.output.dir = text(o, "dir", "output.dir", s.name + "_out");
  s.output.series_every = number(o, "series_every", "output.series_every", 0);
  s.output.snapshot_every = number(o, "snapshot_every", "output.snapshot_every", 0);
  if (const json* f = find(o, "formats")) {
    if (!f->is_array()) bad("output.formats", "expected an array such as [\"csv\", \"vtp\"]");
    s.output.csv = s.output.vtp = false;
    for (const json& x : *f) {
      const std::string v = x.is_string() ? x.get<std::string>() : "";
      if (v == "csv")
        s.output.csv = true;
      else if (v == "vtp")
        s.output.vtp = true;
      else
        bad("output.formats", "expected \"csv\" or \"vtp\" entries");
    }
  }
  if (const json* p = find(o, "probes")) {
    if (!p->is_array()) bad("output.probes", "expected an array of [x, y]");
    for (std::size_t i = 0; i < p->size(); ++i)
      s.output.probes.push_back(point((*p)[i], "output.probes[" + std::to_string(i) + "]"));
  }
}

}  // namespace

double TankMotion::acceleration(double t) const {
  if (t >= duration) return 0;
  return -amplitude * omega * omega * std::sin(omega * t);
}

Scene parse_scene(const json& root) {
  if (!root.is_object()) throw SceneError("scene: expected a JSON object at the top level");
  static const char* known[] = {"name",  "kernel",  "formulation", "dx",        "fluid",
                                "walls", "gravity", "tank_motion", "viscosity", "density_diffusion",
                                "time",  "output",  "description"};
  for (const auto& [key, value] : root.items())
    if (std::find(std::begin(known), std::end(known), key) == std::end(known))
      bad(key, "unknown field");
  Scene s;
  s.name = text(root, "name", "name", "scene");
  parse_kernel(root, s);
  try {
    s.formulation = parse_formulation(text(root, "formulation", "formulation", "B,C"));
  } catch (const std::invalid_argument& e) {
    bad("formulation", e.what());
  }
  s.dx = required_positive(root, "dx", "dx");
  if (const json* g = find(root, "gravity")) s.gravity = point(*g, "gravity");
  parse_fluid(root, s);
  parse_walls(root, s);
  const json& tm = object(root, "tank_motion", "tank_motion");
  s.tank.amplitude = number(tm, "amplitude", "tank_motion.amplitude", 0);
  s.tank.omega = number(tm, "omega", "tank_motion.omega", 0);
  s.tank.duration =
      number(tm, "duration", "tank_motion.duration", std::numeric_limits<double>::infinity());
  if (!(s.tank.duration > 0)) bad("tank_motion.duration", "must be positive");
  if (s.initial.type == Initial::Type::forced_sway &&
      !(s.tank.omega > 0 && s.tank.amplitude != 0 && std::isinf(s.tank.duration)))
    bad("fluid.initial.type",
        "forced_sway needs a continuous tank_motion (amplitude, omega > 0, no duration)");
  s.alpha = number(object(root, "viscosity", "viscosity"), "alpha", "viscosity.alpha", 0.02);
  s.delta = number(object(root, "density_diffusion", "density_diffusion"), "delta",
                   "density_diffusion.delta", 0.0);
  if (s.alpha < 0) bad("viscosity.alpha", "must not be negative");
  if (s.delta < 0) bad("density_diffusion.delta", "must not be negative");
  parse_time(root, s);
  parse_output(root, s);
  return s;
}

Scene load_scene(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw SceneError("scene: cannot open '" + path + "'");
  json j;
  try {
    j = json::parse(in, nullptr, true, /*ignore_comments=*/true);
  } catch (const json::parse_error& e) {
    throw SceneError("scene: '" + path + "' is not valid JSON (" + std::string(e.what()) + ")");
  }
  return parse_scene(j);
}

}  // namespace fsq::sph
