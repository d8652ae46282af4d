#include "fsq/oracle/scene.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <numbers>
#include <set>
#include <sstream>

#include "fsq/fields/expression.hpp"
#include "fsq/numerics/format.hpp"

namespace fsq {
namespace {

using nlohmann::json;

[[noreturn]] void fail(const std::string& field, const std::string& what) {
  throw SceneError("scene: " + field + ": " + what);
}

// Text from the input as it may appear in a message (one line, at most `width` characters).
std::string shown(const std::string& name, std::size_t width = 40) {
  return printable(name, width);
}

// A number as a message shows it: 6 significant digits ("0.02", "1e-300", "20").
std::string shown(double v) { return format_number("%.6g", v); }

// A power of ten as a range in a message shows it: "1e-30", "1e30".
std::string shown_power(double v) {
  std::string text = format_number("%.0e", v);
  if (const auto plus = text.find('+'); plus != std::string::npos) text.erase(plus, 1);
  return text;
}

// A count that is a power of ten, as "10^7".
std::string shown_power_of_ten(long long n) {
  int exponent = 0;
  for (; n >= 10; n /= 10) ++exponent;
  return "10^" + std::to_string(exponent);
}

// Levenshtein distance, to suggest the key meant by a typo ("kernal").
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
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
    if (known) continue;
    std::string
        hint;  // an unknown key is an error: a typo silently ignored would change the result
    for (const char* key : keys)
      if (hint.empty() && k.size() < 64 && edit_distance(k, key) <= 2)
        hint = std::string(" (did you mean '") + key + "'?)";
    std::string names;
    for (const char* key : keys) names.append(names.empty() ? "" : ", ").append(key);
    fail(where.empty() ? shown(k) : where + "." + shown(k),
         "unknown key" + (hint.empty() ? " (expected " + names + ")" : hint));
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
    {"raw", DivergenceForm::raw},
    {"full", DivergenceForm::full},
    {"surface", DivergenceForm::surface},
    {"B", DivergenceForm::B},
    {"S", DivergenceForm::S},
    {"C", DivergenceForm::C},
    {"D", DivergenceForm::D}};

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
      fail(field, "unknown form '" + shown(item) + "' (expected " + names + ")");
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
    if (colon != s.npos && forms.empty()) fail(field, "no forms after ':' in '" + shown(s) + "'");
    if (head == "gradp") {
      parse_forms(forms, kGradientForms, r.gradp, field);
    } else if (head == "divu") {
      parse_forms(forms, kDivergenceForms, r.divu, field);
    } else if (colon != s.npos) {
      fail(field, "'" + shown(head) + "' takes no forms");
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
      fail(field, "unknown quantity '" + shown(s) +
                      "' (expected Gamma, gradGamma, gradGamma_volume, gradGamma_surface, p, "
                      "gradp[:forms], divu[:forms])");
    }
  }
  return r;
}

std::array<double, 2> point(const json& j, const std::string& field,
                            const char* what = "a point [x, y]") {
  if (!j.is_array() || j.size() != 2) fail(field, std::string("expected ") + what);
  return {number(j[0], field + "[0]"), number(j[1], field + "[1]")};
}

}  // namespace

// The last point is `to` as given: from + (to - from) (n - 1) / (n - 1), rounded twice, can pass
// it by an ulp (a sweep to y = 0 would end above the surface); the points before it are at least
// |to - from| / (n - 1) away, far more than the rounding.
std::array<double, 2> Sweep::at(std::size_t i) const {
  if (n == 1) return from;
  if (i + 1 >= n) return to;
  const double f = double(i) / double(n - 1);
  return {from[0] == to[0] ? from[0] : from[0] + (to[0] - from[0]) * f,
          from[1] == to[1] ? from[1] : from[1] + (to[1] - from[1]) * f};
}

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
    if (v == nullptr)
      fail(std::string("surface.") + key, "missing (a " + type + " surface needs it)");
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
    if (const std::string problem = polygon_problem(p); !problem.empty())
      fail("surface.vertices", problem);
    return p;
  }
  if (type == "wave") {
    check_keys(surf, "surface", {"type", "amplitude", "wavenumber", "phase", "level"});
    WaveSurface w;
    w.amplitude = number(required("amplitude"), "surface.amplitude");
    w.wavenumber = number(required("wavenumber"), "surface.wavenumber");
    if (!(w.wavenumber > 0)) fail("surface.wavenumber", "must be positive");
    if (const json* ph = member(surf, "phase")) w.phase = number(*ph, "surface.phase");
    if (const json* level = member(surf, "level")) w.level = number(*level, "surface.level");
    return w;
  }
  fail("surface.type",
       "unknown surface '" + shown(type) + "' (expected flat, disc, polygon or wave)");
}

namespace {

// The kernel: its type, h and b, each within the range where fsq's estimates hold.
void parse_kernel(const json* k, Scene& s) {
  if (k == nullptr)
    fail("kernel", "missing (e.g. {\"type\": \"gaussian\", \"h\": 0.05, \"b\": 3})");
  if (!k->is_object()) fail("kernel", "expected an object");
  check_keys(*k, "kernel", {"type", "h", "b"});
  const json* type = member(*k, "type");
  if (type == nullptr || !type->is_string()) fail("kernel.type", "missing or not a string");
  s.kernel_type = type->get<std::string>();
  if (shown(s.kernel_type) != s.kernel_type)
    fail("kernel.type", "unknown kernel type '" + shown(s.kernel_type) + "'");
  const json* h = member(*k, "h");
  if (h == nullptr) fail("kernel.h", "missing");
  s.h = number(*h, "kernel.h");
  if (!(s.h > 0)) fail("kernel.h", "must be positive");
  if (!(s.h >= kMinH && s.h <= kMaxH))
    fail("kernel.h", "h = " + shown(s.h) + " is outside [" + shown_power(kMinH) + ", " +
                         shown_power(kMaxH) +
                         "], the range where fsq's values neither underflow nor overflow");
  if (const json* b = member(*k, "b")) {
    if (s.kernel_type != "gaussian") fail("kernel.b", "only the gaussian kernel takes b");
    s.b = number(*b, "kernel.b");
    if (!(s.b > 0)) fail("kernel.b", "must be positive");
    if (!(s.b >= kMinB && s.b <= kMaxB))
      fail("kernel.b", "b = " + shown(s.b) + " is outside [" + shown(kMinB) + ", " + shown(kMaxB) +
                           "], the range where fsq's error estimates hold (the paper's b = O(1))");
  }
  try {
    s.kernel = make_kernel(s.kernel_type, s.h, s.b);
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();  // "kernel b = ..." or "unknown kernel type ..."
    fail(what.find("type") != std::string::npos ? "kernel.type"
         : what.starts_with("kernel b")         ? "kernel.b"
         : what.starts_with("kernel h")         ? "kernel.h"
                                                : "kernel",
         what);
  }
}

// The cost of a point grows with the wave's steepness and with the wavelengths in one support;
// beyond these limits a wave is neither physical (Stokes: A k < 0.45) nor resolved by the kernel
// (a wavelength shorter than h).
void check_wave(const WaveSurface& w, double h) {
  if (!(std::abs(w.amplitude) * w.wavenumber <= kMaxWaveSteepness))
    fail("surface.amplitude", "steepness A k = " + shown(std::abs(w.amplitude) * w.wavenumber) +
                                  " is above " + shown(kMaxWaveSteepness) +
                                  " (a real wave breaks at A k ~ 0.45)");
  if (!(w.wavenumber * h <= 2 * std::numbers::pi))
    fail("surface.wavenumber",
         "the wavelength 2 pi / k = " + shown(2 * std::numbers::pi / w.wavenumber) +
             " is shorter than the kernel's h = " + shown(h) + ": no kernel resolves it");
}

// "sweep": {"x": x, "y": [from, to], "n": n} or {"from": [x, y], "to": [x, y], "n": n}.
Sweep parse_sweep(const json& sweep) {
  if (!sweep.is_object())
    fail("sweep",
         "expected {\"x\": x, \"y\": [from, to], \"n\": n} or {\"from\": [x, y], \"to\": [x, y], "
         "\"n\": n}");
  check_keys(sweep, "sweep", {"x", "y", "from", "to", "n"});
  const json* sn = member(sweep, "n");
  if (sn == nullptr) fail("sweep.n", "missing");
  // parsed text gives unsigned integers, a json built in C++ signed ones: both are accepted
  const bool positive = sn->is_number_unsigned()
                            ? sn->get<std::uint64_t>() >= 1
                            : sn->is_number_integer() && sn->get<std::int64_t>() >= 1;
  if (!positive) fail("sweep.n", "expected a positive integer, got " + shown(sn->dump()));
  if (sn->get<std::uint64_t>() > std::uint64_t(kMaxSweepPoints))
    fail("sweep.n", "at most " + shown_power_of_ten(kMaxSweepPoints) +
                        " points per scene (a guard against typos: split longer runs)");
  std::array<double, 2> from{}, to{};
  if (member(sweep, "from") != nullptr || member(sweep, "to") != nullptr) {
    if (member(sweep, "x") != nullptr || member(sweep, "y") != nullptr)
      fail("sweep", "give either x and y, or from and to");
    if (member(sweep, "from") == nullptr || member(sweep, "to") == nullptr)
      fail("sweep", "needs both from and to");
    from = point(*member(sweep, "from"), "sweep.from");
    to = point(*member(sweep, "to"), "sweep.to");
  } else {
    const json* sx = member(sweep, "x");
    const json* sy = member(sweep, "y");
    if (sx == nullptr || sy == nullptr) fail("sweep", "needs x, y and n (or from, to and n)");
    const double x = number(*sx, "sweep.x");
    const auto range = point(*sy, "sweep.y", "[from, to]");
    from = {x, range[0]};
    to = {x, range[1]};
  }
  return Sweep{from, to, sn->get<std::size_t>()};
}

// Exactly one of "points" and "sweep".
void parse_points(const json* pts, const json* sweep, Scene& s) {
  if ((pts == nullptr) == (sweep == nullptr)) fail("points", "give exactly one of points or sweep");
  if (pts == nullptr) {
    s.sweep = parse_sweep(*sweep);
    return;
  }
  if (!pts->is_array()) fail("points", "expected an array of [x, y]");
  if (pts->empty()) fail("points", "is empty");
  for (std::size_t i = 0; i < pts->size(); ++i)
    s.points.push_back(point((*pts)[i], "points[" + std::to_string(i) + "]"));
}

// Every point in the fluid: of a sweep in a convex fluid (flat, a drop, a convex polygon) its
// two ends suffice; elsewhere, or to name the first point outside, every point, by the cheap
// test of in_fluid(). `listed`: the scene gives "points", not a sweep.
void check_in_fluid(const Scene& s, bool listed, double delta) {
  const std::size_t n = s.point_count();
  const bool ends_only = !listed && convex_fluid(s.surface) &&
                         in_fluid(s.surface, s.point(0), delta) &&
                         in_fluid(s.surface, s.point(n - 1), delta);
  const bool flat = std::holds_alternative<FlatSurface>(s.surface);
  for (std::size_t i = 0; i < n; i = (ends_only && i + 1 < n) ? n - 1 : i + 1) {
    const auto x = s.point(i);
    if (!ends_only && in_fluid(s.surface, x, delta)) continue;
    const Location where = locate(s.surface, x, delta);
    if (where.kind != Location::Kind::outside) continue;
    const std::string field = listed ? "points[" + std::to_string(i) + "]" : "sweep";
    if (flat) {
      const bool vertical = !listed && s.sweep->from[0] == s.sweep->to[0];  // its y range is wrong
      fail(vertical ? "sweep.y" : field,
           "y = " + shown(x[1]) +
               " is above the free surface y = 0: the point is outside the fluid");
    }
    const std::string side =
        convex_fluid(s.surface) || !std::holds_alternative<DiscSurface>(s.surface)
            ? "outside the " + surface_name(s.surface)
            : std::string("inside the cavity");
    fail(field, "(" + g17(x[0]) + ", " + g17(x[1]) + ") is outside the fluid (" + side +
                    ", distance " + g17(where.distance) + ")");
  }
}

// The fields p and u, and their degree within what the moment tables serve.
void parse_fields(const json& j, Scene& s) {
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
  if (degree > kMaxFieldDegree)
    fail(degree == s.p.degree() ? "p" : "u", "degree " + std::to_string(degree) + " is above " +
                                                 std::to_string(kMaxFieldDegree) +
                                                 ", the most that is supported");
}

void parse_tolerance(const json& t, Scene& s) {
  s.tolerance = number(t, "tolerance");
  if (!(s.tolerance > 0 && s.tolerance < 1)) fail("tolerance", "must be in (0, 1)");
  if (s.tolerance < kMinTolerance)
    fail("tolerance", "below what double precision can deliver: what can be reached is about " +
                          shown(kMinTolerance) +
                          " relative (the round-off floor of fsq's estimates); ask for " +
                          shown(kMinTolerance) + " or more");
}

}  // namespace

void set_points(Scene& s, std::span<const std::array<double, 2>> points) {
  if (points.empty()) fail("points", "is empty");
  for (std::size_t i = 0; i < points.size(); ++i)
    for (std::size_t k = 0; k < 2; ++k)
      if (!std::isfinite(points[i][k]))
        fail("points[" + std::to_string(i) + "][" + std::to_string(k) + "]", "must be finite");
  s.sweep.reset();
  s.points.assign(points.begin(), points.end());
  check_in_fluid(s, true, std::visit([](const auto& k) { return k.support(); }, s.kernel));
}

Scene parse_scene(const json& j) {
  if (!j.is_object()) fail("(top level)", "expected a JSON object");
  check_keys(
      j, "",
      {"kernel", "surface", "points", "sweep", "p", "u", "quantities", "tolerance", "description"});
  Scene s;
  parse_kernel(member(j, "kernel"), s);
  const double delta = std::visit([](const auto& kk) { return kk.support(); }, s.kernel);
  if (const json* surf = member(j, "surface")) s.surface = parse_surface(*surf);
  if (const auto* w = std::get_if<WaveSurface>(&s.surface)) check_wave(*w, s.h);
  const json* pts = member(j, "points");
  parse_points(pts, member(j, "sweep"), s);
  check_in_fluid(s, pts != nullptr, delta);
  parse_fields(j, s);
  s.request = parse_quantities(member(j, "quantities"));
  if (member(j, "quantities") == nullptr && (std::holds_alternative<PolygonSurface>(s.surface) ||
                                             std::holds_alternative<WaveSurface>(s.surface))) {
    // gradp C and D and divu C need Gamma(x*) over the support: the flat surface's and a disc's
    // come from a table in the depth, a polygon's and a wave's from a band integral with Gamma(x*)
    // at every node, orders of magnitude dearer, so these are computed when asked for by name
    // only; divu D = B / Gamma(x) needs none
    std::erase(s.request.gradp, GradientForm::C);
    std::erase(s.request.gradp, GradientForm::D);
    std::erase(s.request.divu, DivergenceForm::C);
  }
  if (const json* t = member(j, "tolerance")) parse_tolerance(*t, s);
  return s;
}

Scene parse_scene_text(const std::string& text) {
  // JSON allows a key twice and the parser keeps the last one: a scene with "h" twice is a
  // mistake, so the keys of each open object are collected and a repeat is an error.
  struct Level {
    std::set<std::string> keys;
    std::string key;  // the last key read at this level
    bool array = false;
  };
  std::vector<Level> open;
  const auto check_duplicates = [&open](int, json::parse_event_t event, json& parsed) {
    using E = json::parse_event_t;
    if (event == E::object_start || event == E::array_start)
      open.push_back({{}, {}, event == E::array_start});
    if (event == E::object_end || event == E::array_end) open.pop_back();
    if (event == E::key && !open.empty()) {
      open.back().key = parsed.get<std::string>();
      if (!open.back().keys.insert(open.back().key).second) {
        std::string path;
        for (const Level& l : open) {
          if (l.array)
            path += "[]";
          else
            path.append(path.empty() ? "" : ".").append(shown(l.key));
        }
        fail(path, "duplicate key (JSON keeps only the last: give it once)");
      }
    }
    return true;
  };
  json j;
  try {
    j = json::parse(text, check_duplicates);
  } catch (const json::parse_error& e) {
    // "NaN", "Infinity" are not JSON; say so when the parser stopped on one
    std::size_t at = std::min<std::size_t>(e.byte > 0 ? e.byte - 1 : 0, text.size());
    while (at > 0 && std::isalpha(static_cast<unsigned char>(text[at - 1]))) --at;
    const std::string word = text.substr(at, 3);
    const bool non_finite = word == "NaN" || word == "nan" || word == "Inf" || word == "inf";
    throw SceneError(
        "scene: malformed JSON: " + shown(e.what(), 400) +
        (non_finite ? " (JSON has no NaN or Infinity: every number must be finite)" : ""));
  } catch (const json::exception& e) {  // e.g. out_of_range 406: a number beyond double's range
    throw SceneError("scene: malformed JSON: " + shown(e.what(), 400) +
                     " (every number must be finite and within the range of double)");
  }
  return parse_scene(j);
}

}  // namespace fsq
