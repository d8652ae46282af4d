#include "fsq/scene.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "fsq/expression.hpp"

namespace fsq {
namespace {

using nlohmann::json;

[[noreturn]] void fail(const std::string& field, const std::string& what) {
  throw SceneError("scene: " + field + ": " + what);
}

double number(const json& j, const std::string& field) {
  if (!j.is_number()) fail(field, "expected a number, got " + std::string(j.type_name()));
  const double v = j.get<double>();
  if (!std::isfinite(v)) fail(field, "must be finite");
  return v;
}

const json* member(const json& j, const char* key) {
  const auto it = j.find(key);
  return it == j.end() ? nullptr : &*it;
}

void check_keys(const json& j, const std::string& where, std::initializer_list<const char*> keys) {
  for (const auto& [k, v] : j.items()) {
    bool known = false;
    for (const char* key : keys) known = known || k == key;
    if (!known) fail(where.empty() ? k : where + "." + k, "unknown key");
  }
}

Polynomial2 expression(const json& j, const std::string& field) {
  if (!j.is_string()) fail(field, "expected a polynomial expression as a string");
  try {
    return parse_polynomial(j.get<std::string>());
  } catch (const ExpressionError& e) {
    fail(field, e.what());
  }
}

const std::pair<const char*, GradientForm> kGradientForms[] = {
    {"full", GradientForm::full}, {"std", GradientForm::std}, {"surface", GradientForm::surface},
    {"B", GradientForm::B},       {"S", GradientForm::S},     {"C", GradientForm::C},
    {"D", GradientForm::D}};
const std::pair<const char*, DivergenceForm> kDivergenceForms[] = {
    {"raw", DivergenceForm::raw}, {"full", DivergenceForm::full},
    {"surface", DivergenceForm::surface}, {"B", DivergenceForm::B},
    {"S", DivergenceForm::S},     {"C", DivergenceForm::C},  {"D", DivergenceForm::D}};

template <class Form, std::size_t N>
void parse_forms(const std::string& list, const std::pair<const char*, Form> (&table)[N],
                 std::vector<Form>& out, const std::string& field) {
  if (list.empty()) {
    for (const auto& [name, f] : table) out.push_back(f);
    return;
  }
  std::stringstream ss(list);
  std::string item;
  while (std::getline(ss, item, ',')) {
    bool found = false;
    for (const auto& [name, f] : table) {
      if (item == name) {
        if (std::find(out.begin(), out.end(), f) == out.end()) out.push_back(f);
        found = true;
      }
    }
    if (!found) {
      std::string names;
      for (const auto& [name, f] : table) names += std::string(names.empty() ? "" : ", ") + name;
      fail(field, "unknown form '" + item + "' (expected " + names + ")");
    }
  }
}

Request parse_quantities(const json* q) {
  Request r;
  if (q == nullptr) {
    r.gamma = r.grad_gamma = r.grad_gamma_surface = r.p_mean = true;
    parse_forms("", kGradientForms, r.gradp, "");
    parse_forms("", kDivergenceForms, r.divu, "");
    return r;
  }
  if (!q->is_array()) fail("quantities", "expected an array of names");
  if (q->empty()) fail("quantities", "is empty: nothing to compute");
  for (std::size_t k = 0; k < q->size(); ++k) {
    const std::string field = "quantities[" + std::to_string(k) + "]";
    if (!(*q)[k].is_string()) fail(field, "expected a string");
    const std::string s = (*q)[k].get<std::string>();
    const auto colon = s.find(':');
    const std::string head = s.substr(0, colon), forms = colon == s.npos ? "" : s.substr(colon + 1);
    if (colon != s.npos && forms.empty()) fail(field, "no forms after ':' in '" + s + "'");
    if (head == "gradp") {
      parse_forms(forms, kGradientForms, r.gradp, field);
    } else if (head == "divu") {
      parse_forms(forms, kDivergenceForms, r.divu, field);
    } else if (colon != s.npos) {
      fail(field, "'" + head + "' takes no forms");
    } else if (s == "Gamma") {
      r.gamma = true;
    } else if (s == "gradGamma") {
      r.grad_gamma = r.grad_gamma_surface = true;
    } else if (s == "gradGamma_volume") {
      r.grad_gamma = true;
    } else if (s == "gradGamma_surface") {
      r.grad_gamma_surface = true;
    } else if (s == "p") {
      r.p_mean = true;
    } else {
      fail(field, "unknown quantity '" + s +
                      "' (expected Gamma, gradGamma, gradGamma_volume, gradGamma_surface, p, "
                      "gradp[:forms], divu[:forms])");
    }
  }
  return r;
}

std::array<double, 2> point(const json& j, const std::string& field) {
  if (!j.is_array() || j.size() != 2) fail(field, "expected a point [x, y]");
  return {number(j[0], field + "[0]"), number(j[1], field + "[1]")};
}

}  // namespace

bool Request::needs_inverse_gamma() const {
  for (auto f : gradp)
    if (f == GradientForm::C || f == GradientForm::D) return true;
  for (auto f : divu)
    if (f == DivergenceForm::C) return true;
  return false;
}

std::string gradient_form_name(GradientForm f) {
  for (const auto& [name, g] : kGradientForms)
    if (g == f) return name;
  return "?";
}
std::string divergence_form_name(DivergenceForm f) {
  for (const auto& [name, g] : kDivergenceForms)
    if (g == f) return name;
  return "?";
}

Surface parse_surface(const json& surf) {
  if (!surf.is_object()) fail("surface", "expected an object");
  const json* st = member(surf, "type");
  if (st == nullptr || !st->is_string()) fail("surface.type", "missing or not a string");
  const std::string type = st->get<std::string>();
  auto required = [&](const char* key) -> const json& {
    const json* v = member(surf, key);
    if (v == nullptr) fail(std::string("surface.") + key, "missing (a " + type + " surface needs it)");
    return *v;
  };
  if (type == "flat") {
    check_keys(surf, "surface", {"type"});
    return FlatSurface{};
  }
  if (type == "disc") {
    check_keys(surf, "surface", {"type", "center", "radius", "fluid"});
    DiscSurface d;
    d.centre = point(required("center"), "surface.center");
    d.radius = number(required("radius"), "surface.radius");
    if (!(d.radius > 0)) fail("surface.radius", "must be positive");
    if (const json* f = member(surf, "fluid")) {
      if (!f->is_string() || (*f != "inside" && *f != "outside"))
        fail("surface.fluid", "expected \"inside\" (a drop) or \"outside\" (a cavity)");
      d.fluid_inside = *f == "inside";
    }
    return d;
  }
  if (type == "polygon") {
    check_keys(surf, "surface", {"type", "vertices"});
    const json& v = required("vertices");
    if (!v.is_array()) fail("surface.vertices", "expected an array of [x, y]");
    PolygonSurface p;
    for (std::size_t i = 0; i < v.size(); ++i)
      p.vertices.push_back(point(v[i], "surface.vertices[" + std::to_string(i) + "]"));
    if (const std::string problem = polygon_problem(p); !problem.empty()) fail("surface.vertices", problem);
    return p;
  }
  if (type == "wave") {
    check_keys(surf, "surface", {"type", "amplitude", "wavenumber", "phase"});
    WaveSurface w;
    w.amplitude = number(required("amplitude"), "surface.amplitude");
    w.wavenumber = number(required("wavenumber"), "surface.wavenumber");
    if (!(w.wavenumber > 0)) fail("surface.wavenumber", "must be positive");
    if (const json* ph = member(surf, "phase")) w.phase = number(*ph, "surface.phase");
    return w;
  }
  fail("surface.type", "unknown surface '" + type + "' (expected flat, disc, polygon or wave)");
}

Scene parse_scene(const json& j) {
  if (!j.is_object()) fail("(top level)", "expected a JSON object");
  check_keys(j, "", {"kernel", "surface", "points", "sweep", "p", "u", "quantities", "tolerance",
                     "description"});
  Scene s;
  // kernel
  const json* k = member(j, "kernel");
  if (k == nullptr) fail("kernel", "missing (e.g. {\"type\": \"gaussian\", \"h\": 0.05, \"b\": 3})");
  if (!k->is_object()) fail("kernel", "expected an object");
  check_keys(*k, "kernel", {"type", "h", "b"});
  const json* type = member(*k, "type");
  if (type == nullptr || !type->is_string()) fail("kernel.type", "missing or not a string");
  s.kernel_type = type->get<std::string>();
  const json* h = member(*k, "h");
  if (h == nullptr) fail("kernel.h", "missing");
  s.h = number(*h, "kernel.h");
  if (!(s.h > 0)) fail("kernel.h", "must be positive");
  if (const json* b = member(*k, "b")) {
    if (s.kernel_type != "gaussian") fail("kernel.b", "only the gaussian kernel takes b");
    s.b = number(*b, "kernel.b");
    if (!(s.b > 0)) fail("kernel.b", "must be positive");
  }
  try {
    s.kernel = make_kernel(s.kernel_type, s.h, s.b);
  } catch (const std::invalid_argument& e) {
    fail(std::string(e.what()).find("type") != std::string::npos ? "kernel.type" : "kernel",
         e.what());
  }
  const double delta = std::visit([](const auto& kk) { return kk.support(); }, s.kernel);
  // surface
  if (const json* surf = member(j, "surface")) s.surface = parse_surface(*surf);
  // points or sweep
  const json* pts = member(j, "points");
  const json* sweep = member(j, "sweep");
  if ((pts == nullptr) == (sweep == nullptr)) fail("points", "give exactly one of points or sweep");
  if (pts != nullptr) {
    if (!pts->is_array()) fail("points", "expected an array of [x, y]");
    if (pts->empty()) fail("points", "is empty");
    for (std::size_t i = 0; i < pts->size(); ++i)
      s.points.push_back(point((*pts)[i], "points[" + std::to_string(i) + "]"));
  } else {
    if (!sweep->is_object())
      fail("sweep", "expected {\"x\": x, \"y\": [from, to], \"n\": n} or {\"from\": [x, y], \"to\": [x, y], \"n\": n}");
    check_keys(*sweep, "sweep", {"x", "y", "from", "to", "n"});
    const json* sn = member(*sweep, "n");
    if (sn == nullptr) fail("sweep.n", "missing");
    if (!sn->is_number_integer() || sn->get<long long>() < 1)
      fail("sweep.n", "expected a positive integer");
    const long long n = sn->get<long long>();
    if (n > 10'000'000) fail("sweep.n", "at most 10^7 points per scene");
    std::array<double, 2> from{}, to{};
    if (member(*sweep, "from") != nullptr || member(*sweep, "to") != nullptr) {
      if (member(*sweep, "x") != nullptr || member(*sweep, "y") != nullptr)
        fail("sweep", "give either x and y, or from and to");
      if (member(*sweep, "from") == nullptr || member(*sweep, "to") == nullptr)
        fail("sweep", "needs both from and to");
      from = point(*member(*sweep, "from"), "sweep.from");
      to = point(*member(*sweep, "to"), "sweep.to");
    } else {
      const json* sx = member(*sweep, "x");
      const json* sy = member(*sweep, "y");
      if (sx == nullptr || sy == nullptr) fail("sweep", "needs x, y and n (or from, to and n)");
      const double x = number(*sx, "sweep.x");
      const auto range = point(*sy, "sweep.y");
      from = {x, range[0]};
      to = {x, range[1]};
    }
    for (long long i = 0; i < n; ++i) {
      const double f = n == 1 ? 0.0 : double(i) / double(n - 1);
      s.points.push_back({from[0] + (to[0] - from[0]) * f, from[1] + (to[1] - from[1]) * f});
    }
  }
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    const Location where = locate(s.surface, s.points[i], delta);
    if (where.kind == Location::Kind::outside) {
      std::ostringstream msg;
      msg.precision(17);
      msg << "(" << s.points[i][0] << ", " << s.points[i][1] << ") is outside the fluid ("
          << (std::holds_alternative<FlatSurface>(s.surface) ? "above the free surface y = 0"
                                                             : "outside the " + surface_name(s.surface))
          << ", distance " << where.distance << ")";
      fail(pts ? "points[" + std::to_string(i) + "]" : "sweep", msg.str());
    }
  }
  // fields
  if (const json* p = member(j, "p")) {
    s.p_text = p->is_string() ? p->get<std::string>() : "";
    s.p = expression(*p, "p");
  } else {
    s.p = parse_polynomial(s.p_text);
  }
  if (const json* u = member(j, "u")) {
    if (!u->is_array() || u->size() != 2) fail("u", "expected two expressions [u_x, u_y]");
    s.u = expression((*u)[0], "u[0]");
    s.v = expression((*u)[1], "u[1]");
    s.u_text = {(*u)[0].get<std::string>(), (*u)[1].get<std::string>()};
  } else {
    s.u = parse_polynomial(s.u_text[0]);
    s.v = parse_polynomial(s.u_text[1]);
  }
  const int degree = std::max({s.p.degree(), s.u.degree(), s.v.degree()});
  if (degree + 1 > 20) fail(degree == s.p.degree() ? "p" : "u", "degree above 19 is not supported");
  s.request = parse_quantities(member(j, "quantities"));
  if (member(j, "quantities") == nullptr && !std::holds_alternative<FlatSurface>(s.surface)) {
    // gradp C and D and divu C need Gamma(x*) over the support: so far the flat surface's only
    // (oracle.hpp); divu D = B / Gamma(x) does not
    std::erase(s.request.gradp, GradientForm::C);
    std::erase(s.request.gradp, GradientForm::D);
    std::erase(s.request.divu, DivergenceForm::C);
  }
  if (const json* t = member(j, "tolerance")) {
    s.tolerance = number(*t, "tolerance");
    if (!(s.tolerance < 1)) fail("tolerance", "must be below 1");
    if (s.tolerance < kMinTolerance)
      fail("tolerance", "below what double precision can deliver: what can be reached is about "
                        "1e-15 relative (the round-off floor of fsq's estimates); ask for 1e-15 or more");
  }
  return s;
}

Scene parse_scene_text(const std::string& text) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    throw SceneError(std::string("scene: malformed JSON: ") + e.what());
  }
  return parse_scene(j);
}

}  // namespace fsq
