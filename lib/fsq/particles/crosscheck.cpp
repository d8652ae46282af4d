#include "fsq/particles/crosscheck.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include "fsq/numerics/format.hpp"

namespace fsq {
namespace {

using json = nlohmann::json;

constexpr const char* kCell = "%.3g";  // a number in a summary table: three significant digits

template <class V, class F>
const typename V::value_type::second_type& form_value(const V& list, F form) {
  for (const auto& e : list)
    if (e.first == form) return e.second;
  throw std::logic_error("crosscheck: a form was not computed");
}

template <class F>
void add_once(std::vector<F>& list, F f) {
  if (std::find(list.begin(), list.end(), f) == list.end()) list.push_back(f);
}

bool has(const std::vector<GradientForm>& l, GradientForm f) {
  return std::find(l.begin(), l.end(), f) != l.end();
}
bool has(const std::vector<DivergenceForm>& l, DivergenceForm f) {
  return std::find(l.begin(), l.end(), f) != l.end();
}

}  // namespace

std::vector<ColumnSpec> columns_for(const Request& r, std::vector<std::string>* notes) {
  using K = ColumnSpec::Kind;
  std::vector<ColumnSpec> out;
  const char* xy[2] = {"_x", "_y"};
  if (r.gamma) out.push_back({K::gamma, 0, {}, {}, "Gamma"});
  if (r.grad_gamma)
    for (int c = 0; c < 2; ++c)
      out.push_back({K::grad_gamma, c, {}, {}, std::string("gradGamma") + xy[c]});
  if (r.p_mean) out.push_back({K::p_mean, 0, {}, {}, "p"});
  for (auto f : r.gradp) {
    if (f == GradientForm::surface) {
      if (notes) notes->push_back("gradp:surface is not compared (not a particle form)");
      continue;
    }
    for (int c = 0; c < 2; ++c)
      out.push_back({K::gradp, c, f, {}, "gradp_" + gradient_form_name(f) + xy[c]});
  }
  for (auto f : r.divu) {
    if (f == DivergenceForm::surface || f == DivergenceForm::raw) {
      if (notes)
        notes->push_back("divu:" + divergence_form_name(f) +
                         " is not compared (not a particle form; continuously raw = full)");
      continue;
    }
    out.push_back({K::divu, 0, {}, f, "divu_" + divergence_form_name(f)});
  }
  if (r.grad_gamma_surface && notes)
    notes->push_back("gradGamma_surface is not compared (a surface integral; gradGamma is)");
  return out;
}

Request oracle_request(const Request& r) {
  Request o = r;
  o.gamma = true;  // Gamma(x) divides div S
  if (has(r.gradp, GradientForm::full)) add_once(o.gradp, GradientForm::surface);
  if (has(r.divu, DivergenceForm::full) || has(r.divu, DivergenceForm::S))
    add_once(o.divu, DivergenceForm::surface);
  return o;
}

Request particle_request(const Request& r) {
  Request o = r;
  if (has(r.gradp, GradientForm::full)) add_once(o.gradp, GradientForm::std);
  if (has(r.divu, DivergenceForm::full) || has(r.divu, DivergenceForm::S))
    add_once(o.divu, DivergenceForm::B);
  return o;
}

double continuous_value(const ColumnSpec& c, const PointResult& r) {
  using K = ColumnSpec::Kind;
  switch (c.kind) {
    case K::gamma:
      return r.gamma->value;
    case K::grad_gamma:
      return r.grad_gamma->value[c.component];
    case K::p_mean:
      return r.p_mean->value;
    case K::gradp:
      return form_value(r.gradp, c.gradient).value[c.component];
    case K::divu:
      return form_value(r.divu, c.divergence).value;
  }
  return 0.0;
}

double continuous_error(const ColumnSpec& c, const PointResult& r) {
  using K = ColumnSpec::Kind;
  switch (c.kind) {
    case K::gamma:
      return r.gamma->error;
    case K::grad_gamma:
      return r.grad_gamma->error;
    case K::p_mean:
      return r.p_mean->error;
    case K::gradp:
      return form_value(r.gradp, c.gradient).error;
    case K::divu:
      return form_value(r.divu, c.divergence).error;
  }
  return 0.0;
}

double exact_value(const ColumnSpec& c, const PointResult& r) {
  using K = ColumnSpec::Kind;
  switch (c.kind) {
    case K::gamma:
      return 1.0;
    case K::grad_gamma:
      return 0.0;
    case K::p_mean:
      return r.p_exact;
    case K::gradp:
      return r.gradp_exact[c.component];
    case K::divu:
      return r.divu_exact;
  }
  return 0.0;
}

double particle_value(const ColumnSpec& c, const ParticleValues& pv, const PointResult& r) {
  using K = ColumnSpec::Kind;
  switch (c.kind) {
    case K::gamma:
      return pv.gamma;
    case K::grad_gamma:
      return pv.grad_gamma[c.component];
    case K::p_mean:
      return pv.p_mean;
    case K::gradp:
      if (c.gradient == GradientForm::full)  // volume part from particles, surface part exact
        return form_value(pv.gradp, GradientForm::std)[c.component] +
               form_value(r.gradp, GradientForm::surface).value[c.component];
      return form_value(pv.gradp, c.gradient)[c.component];
    case K::divu: {
      if (c.divergence != DivergenceForm::full && c.divergence != DivergenceForm::S)
        return form_value(pv.divu, c.divergence);
      const double full = form_value(pv.divu, DivergenceForm::B) +
                          form_value(r.divu, DivergenceForm::surface).value;
      return c.divergence == DivergenceForm::full ? full : full / pv.gamma;
    }
  }
  return 0.0;
}

Scene crosscheck_scene(const std::string& scene_text, const Snapshot& snapshot) {
  json j;
  try {
    j = json::parse(scene_text);
  } catch (const json::exception&) {
    return parse_scene_text(scene_text);  // reports the malformed JSON as a SceneError
  }
  if (j.is_object() && !j.contains("points") && !j.contains("sweep")) {
    // the particles are the points: give parse_scene one of them (in the fluid)
    const Surface surface =
        j.contains("surface") ? parse_surface(j["surface"]) : Surface{FlatSurface{}};
    std::size_t first = snapshot.size();
    for (std::size_t i = 0; i < snapshot.size() && first == snapshot.size(); ++i)
      if (in_fluid(surface, {snapshot.x[i], snapshot.y[i]}, 0.0)) first = i;
    if (first == snapshot.size()) check_in_fluid(snapshot, surface, 0.0);
    j["points"] = json::array({json::array({snapshot.x[first], snapshot.y[first]})});
  }
  Scene scene = parse_scene(j);
  check_in_fluid(snapshot, scene.surface,
                 std::visit([](const auto& k) { return k.support(); }, scene.kernel));
  return scene;
}

Crosscheck run_crosscheck(const Snapshot& s, const Scene& scene) {
  Crosscheck out;
  out.source = s.source;
  out.h = scene.h;
  out.delta = std::visit([](const auto& k) { return k.support(); }, scene.kernel);
  const auto specs = columns_for(scene.request, &out.notes);
  if (!s.ignored.empty()) {
    std::string n = "snapshot columns not read:";
    for (const auto& c : s.ignored) n.append(" '").append(printable(c)).append("'");
    out.notes.push_back(n);
  }
  if (s.volume_from_mass) out.notes.push_back("volumes V = mass / rho");
  Scene oracle_scene = scene;
  oracle_scene.request = oracle_request(scene.request);
  const Oracle oracle(oracle_scene);
  const Request preq = particle_request(scene.request);
  const ParticleSummation sums(ParticleField{s.x, s.y, s.volume, s.p, s.u, s.v}, scene.kernel);
  for (const auto& spec : specs) {
    CrosscheckColumn col;
    col.spec = spec;
    out.columns.push_back(col);
  }
  for (std::size_t i = 0; i < s.size(); ++i) {
    const Vec2d x{s.x[i], s.y[i]};
    out.x.push_back(x[0]);
    out.y.push_back(x[1]);
    out.depth.push_back(locate(scene.surface, x, out.delta).distance);
    const PointResult r = oracle.evaluate(x);
    out.converged = out.converged && r.converged;
    const ParticleValues pv = sums.at_particle(i, preq);
    for (auto& col : out.columns) {
      col.continuous.push_back(continuous_value(col.spec, r));
      col.continuous_error.push_back(continuous_error(col.spec, r));
      col.exact.push_back(exact_value(col.spec, r));
      col.particle.push_back(particle_value(col.spec, pv, r));
      using K = ColumnSpec::Kind;
      const std::vector<double>* code = col.spec.kind == K::gamma ? &s.gamma
                                        : col.spec.kind == K::gradp
                                            ? (col.spec.component == 0 ? &s.gradp_x : &s.gradp_y)
                                        : col.spec.kind == K::divu ? &s.divu
                                                                   : nullptr;
      if (code != nullptr && !code->empty()) col.code.push_back((*code)[i]);
    }
  }
  return out;
}

void shift_snapshot(Snapshot& s, double dx, double dy) {
  for (auto& x : s.x) x += dx;
  for (auto& y : s.y) y += dy;
}

std::vector<ColumnSummary> summarise(const Crosscheck& c, const std::optional<Region>& region) {
  // band edges in units of h: 0, 0.5, 1, ..., delta/h, then beyond
  std::vector<double> edges;
  const double dh = c.delta / c.h;
  for (int k = 0; 0.5 * k < dh - 1e-12; ++k) edges.push_back(0.5 * k);
  edges.push_back(dh);
  edges.push_back(std::numeric_limits<double>::infinity());
  std::vector<ColumnSummary> out;
  for (const auto& col : c.columns) {
    ColumnSummary s{col.spec.name, !col.code.empty(), {}};
    for (std::size_t b = 0; b + 1 < edges.size(); ++b) s.bands.push_back({edges[b], edges[b + 1]});
    for (std::size_t i = 0; i < c.depth.size(); ++i) {
      if (region && !region->contains(c.x[i], c.y[i])) continue;
      const double d = c.depth[i] / c.h;
      std::size_t b = 0;
      while (b + 1 < s.bands.size() && d >= s.bands[b].hi) ++b;
      BandStats& st = s.bands[b];
      const double sm = col.continuous[i] - col.exact[i], di = col.particle[i] - col.continuous[i];
      ++st.count;
      st.smoothing_max = std::max(st.smoothing_max, std::abs(sm));
      st.discretisation_max = std::max(st.discretisation_max, std::abs(di));
      st.smoothing_rms += sm * sm;
      st.discretisation_rms += di * di;
      if (!col.code.empty())
        st.code_max = std::max(st.code_max, std::abs(col.code[i] - col.continuous[i]));
    }
    for (auto& st : s.bands)
      if (st.count > 0) {
        st.smoothing_rms = std::sqrt(st.smoothing_rms / double(st.count));
        st.discretisation_rms = std::sqrt(st.discretisation_rms / double(st.count));
      }
    out.push_back(std::move(s));
  }
  return out;
}

namespace {
std::string band_label(const BandStats& b) {
  std::string t = std::isinf(b.hi) ? "≥ " : "[";  // appends: GCC 12's false -Wrestrict
  t.append(format_number(kCell, b.lo));
  if (!std::isinf(b.hi)) t.append(", ").append(format_number(kCell, b.hi)).append(")");
  return t;
}
}  // namespace

std::string summary_markdown(const Crosscheck& c, const std::vector<ColumnSummary>& summary) {
  std::ostringstream md;
  md << "fsq crosscheck: " << c.source << ", " << c.depth.size() << " particles, h = " << c.h
     << ", delta = " << c.delta << " (depth = distance to the surface, in h)\n";
  for (const auto& n : c.notes) md << "note: " << n << "\n";
  for (const auto& s : summary) {
    md << "\n### " << s.name
       << "\n\n| depth/h | n | smoothing max | smoothing rms | discretisation max | "
          "discretisation rms |"
       << (s.has_code ? " code − continuous max |" : "") << "\n|---|---|---|---|---|---|"
       << (s.has_code ? "---|" : "") << "\n";
    for (const auto& b : s.bands) {
      if (b.count == 0) continue;
      md << "| " << band_label(b) << " | " << b.count << " | "
         << format_number(kCell, b.smoothing_max) << " | " << format_number(kCell, b.smoothing_rms)
         << " | " << format_number(kCell, b.discretisation_max) << " | "
         << format_number(kCell, b.discretisation_rms) << " |";
      if (s.has_code) md << " " << format_number(kCell, b.code_max) << " |";
      md << "\n";
    }
  }
  return md.str();
}

json summary_json(const Crosscheck& c, const std::vector<ColumnSummary>& summary) {
  json j{{"snapshot", c.source},
         {"particles", c.depth.size()},
         {"h", c.h},
         {"delta", c.delta},
         {"notes", c.notes},
         {"oracle_converged", c.converged},
         {"columns", json::array()}};
  for (const auto& s : summary) {
    json bands = json::array();
    for (const auto& b : s.bands) {
      json jb{{"depth_h_from", b.lo},
              {"depth_h_to", std::isinf(b.hi) ? json(nullptr) : json(b.hi)},
              {"count", b.count},
              {"smoothing_max", b.smoothing_max},
              {"smoothing_rms", b.smoothing_rms},
              {"discretisation_max", b.discretisation_max},
              {"discretisation_rms", b.discretisation_rms}};
      if (s.has_code) jb["code_minus_continuous_max"] = b.code_max;
      bands.push_back(jb);
    }
    j["columns"].push_back({{"name", s.name}, {"bands", bands}});
  }
  return j;
}

std::vector<TableColumn> per_particle_columns(const Crosscheck& c) {
  std::vector<TableColumn> a{{"depth_h", [&c](std::size_t i) { return c.depth[i] / c.h; }}};
  for (const auto& col : c.columns) {
    const std::string& n = col.spec.name;
    a.push_back({n + "_continuous", [&col](std::size_t i) { return col.continuous[i]; }});
    a.push_back({n + "_particle", [&col](std::size_t i) { return col.particle[i]; }});
    a.push_back({n + "_exact", [&col](std::size_t i) { return col.exact[i]; }});
    a.push_back(
        {n + "_smoothing", [&col](std::size_t i) { return col.continuous[i] - col.exact[i]; }});
    a.push_back({n + "_discretisation",
                 [&col](std::size_t i) { return col.particle[i] - col.continuous[i]; }});
    if (!col.code.empty())
      a.push_back({n + "_code", [&col](std::size_t i) { return col.code[i]; }});
  }
  return a;
}

void write_crosscheck_csv(std::ostream& out, const Crosscheck& c) {
  const std::vector<TableColumn> columns = per_particle_columns(c);
  out.precision(17);
  out << "x,y";
  for (const auto& col : columns) out << ',' << col.name;
  out << '\n';
  for (std::size_t i = 0; i < c.x.size(); ++i) {
    out << c.x[i] << ',' << c.y[i];
    for (const auto& col : columns) out << ',' << col.value(i);
    out << '\n';
  }
}

void write_error_blocks(std::ostream& out, const Crosscheck& c,
                        const std::optional<Region>& region) {
  out.precision(6);
  for (std::size_t k = 0; k < c.columns.size(); ++k) {
    const auto& col = c.columns[k];
    out << "# " << col.spec.name << ": depth_h, |smoothing|, |discretisation|\n";
    for (std::size_t i = 0; i < c.x.size(); ++i)
      if (!region || region->contains(c.x[i], c.y[i]))
        out << c.depth[i] / c.h << ' ' << std::abs(col.continuous[i] - col.exact[i]) << ' '
            << std::abs(col.particle[i] - col.continuous[i]) << '\n';
    out << "\n\n";
  }
}

// ---- convergence study ------------------------------------------------------------------------

StudyResult convergence_study(const std::string& name, const Scene& scene,
                              const std::vector<Vec2d>& probes, const std::vector<double>& ratios) {
  StudyResult res;
  res.name = name;
  const auto specs = columns_for(scene.request, nullptr);
  for (const auto& s : specs) res.columns.push_back(s.name);
  Scene oracle_scene = scene;
  oracle_scene.request = oracle_request(scene.request);
  const Oracle oracle(oracle_scene);
  std::vector<PointResult> exact;
  for (const auto& x : probes) exact.push_back(oracle.evaluate(x));
  for (const auto& s : specs) res.limit.push_back(continuous_value(s, exact.front()));
  const double delta = std::visit([](const auto& k) { return k.support(); }, scene.kernel);
  double lo[2] = {probes[0][0], probes[0][1]}, hi[2] = {lo[0], lo[1]};
  for (const auto& x : probes)
    for (int c = 0; c < 2; ++c) lo[c] = std::min(lo[c], x[c]), hi[c] = std::max(hi[c], x[c]);
  const Request preq = particle_request(scene.request);
  for (double ratio : ratios) {
    const double dx = scene.h / ratio, margin = 2 * delta + 2 * dx;
    ParticleField f;
    const long i0 = std::lround(std::floor((lo[0] - margin) / dx)),
               i1 = std::lround(std::ceil((hi[0] + margin) / dx));
    const long j0 = std::lround(std::floor((lo[1] - margin) / dx)),
               j1 = std::lround(std::ceil((hi[1] + margin) / dx));
    for (long j = j0; j <= j1; ++j)
      for (long i = i0; i <= i1; ++i) {
        const Vec2d x{dx * double(i), dx * (double(j) + 0.5)};
        if (!in_fluid(scene.surface, x, delta)) continue;
        f.x.push_back(x[0]);
        f.y.push_back(x[1]);
        f.volume.push_back(dx * dx);
        f.p.push_back(scene.p(x[0], x[1]));
        f.u.push_back(scene.u(x[0], x[1]));
        f.v.push_back(scene.v(x[0], x[1]));
      }
    StudyRow row{ratio, f.size(), std::vector<double>(specs.size(), 0.0)};
    const ParticleSummation sums(std::move(f), scene.kernel);
    for (std::size_t k = 0; k < probes.size(); ++k) {
      const Vec2d& x = probes[k];
      const ParticleValues pv =
          sums.at_point(x, scene.p(x[0], x[1]), {scene.u(x[0], x[1]), scene.v(x[0], x[1])}, preq);
      for (std::size_t c = 0; c < specs.size(); ++c)
        row.error[c] = std::max(row.error[c], std::abs(particle_value(specs[c], pv, exact[k]) -
                                                       continuous_value(specs[c], exact[k])));
    }
    res.rows.push_back(std::move(row));
  }
  // the oracle's own accuracy is the floor below which an error is not measured
  for (std::size_t c = 0; c < specs.size(); ++c) {
    double floor = 0;
    for (const auto& r : exact) floor = std::max(floor, 100 * continuous_error(specs[c], r));
    res.order.push_back(fitted_order(res.rows, c, std::max(floor, 1e-13)));
  }
  return res;
}

double fitted_order(const std::vector<StudyRow>& rows, std::size_t column, double floor) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int n = 0;
  for (const auto& r : rows) {
    if (r.h_over_dx < 2 || !(r.error[column] > floor))
      continue;  // 1.33: before the asymptotic range
    const double lx = std::log(1.0 / r.h_over_dx), ly = std::log(r.error[column]);
    sx += lx, sy += ly, sxx += lx * lx, sxy += lx * ly, ++n;
  }
  if (n < 2) return std::numeric_limits<double>::quiet_NaN();
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

json to_json(const StudyResult& r) {
  json rows = json::array();
  for (const auto& row : r.rows) {
    json e;
    for (std::size_t c = 0; c < r.columns.size(); ++c) e[r.columns[c]] = row.error[c];
    rows.push_back({{"h_over_dx", row.h_over_dx}, {"particles", row.particles}, {"error", e}});
  }
  json order, limit;
  for (std::size_t c = 0; c < r.columns.size(); ++c) {
    order[r.columns[c]] = std::isnan(r.order[c]) ? json(nullptr) : json(r.order[c]);
    limit[r.columns[c]] = r.limit[c];
  }
  return {{"case", r.name}, {"rows", rows}, {"order", order}, {"continuous_limit", limit}};
}

std::string study_markdown(const std::vector<StudyResult>& results) {
  std::ostringstream md;
  for (const auto& r : results) {
    md << "\n### " << r.name
       << ": max |particle − continuous| over the probes\n\n| column | continuous (probe 1) |";
    for (const auto& row : r.rows) md << " h/Δx = " << format_number(kCell, row.h_over_dx) << " |";
    md << " order |\n|---|---|";
    for (std::size_t k = 0; k < r.rows.size(); ++k) md << "---|";
    md << "---|\n";
    for (std::size_t c = 0; c < r.columns.size(); ++c) {
      md << "| " << r.columns[c] << " | " << format_number(kCell, r.limit[c]) << " |";
      for (const auto& row : r.rows) md << " " << format_number(kCell, row.error[c]) << " |";
      md << " " << (std::isnan(r.order[c]) ? std::string("–") : format_number(kCell, r.order[c]))
         << " |\n";
    }
  }
  return md.str();
}

}  // namespace fsq
