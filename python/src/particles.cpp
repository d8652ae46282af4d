// fsq._fsq.particle_sums and fsq._fsq.crosscheck: the particle library (lib/fsq/particles/) over
// numpy arrays. The kernel, the quantities and the cross-check's scene are read by the scene
// reader, with its messages; the particle arrays are checked here as a snapshot's columns are
// (finite values, positive volumes), named by array and index. Both run with the GIL released.
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "arrays.hpp"
#include "fsq/particles/crosscheck.hpp"
#include "fsq/particles/particle_sum.hpp"
#include "json.hpp"
#include "module.hpp"

namespace fsq::python {
namespace py = pybind11;
namespace {

/// x, y, volume, p, u, v: equal lengths, at least one particle, finite, volumes positive.
ParticleField field_of(const InArray& x, const InArray& y, const InArray& volume, const InArray& p,
                       const InArray& u, const InArray& v) {
  ParticleField f;
  f.x = values_of(x, "x");
  const std::size_t n = f.x.size();
  if (n == 0) throw std::invalid_argument("x: has no particles");
  f.y = values_of(y, "y", n);
  f.volume = values_of(volume, "volume", n);
  f.p = values_of(p, "p", n);
  f.u = values_of(u, "u", n);
  f.v = values_of(v, "v", n);
  const std::pair<const char*, const std::vector<double>*> arrays[] = {
      {"x", &f.x}, {"y", &f.y}, {"volume", &f.volume}, {"p", &f.p}, {"u", &f.u}, {"v", &f.v}};
  for (const auto& [name, a] : arrays)
    for (std::size_t i = 0; i < n; ++i)
      if (!std::isfinite((*a)[i]))
        throw std::invalid_argument(std::string(name) + "[" + std::to_string(i) +
                                    "]: must be finite");
  for (std::size_t i = 0; i < n; ++i)
    if (!(f.volume[i] > 0))
      throw std::invalid_argument("volume[" + std::to_string(i) + "]: must be positive");
  return f;
}

/// The kernel and the request of a scene with these, read (and checked) by the scene reader.
Scene kernel_scene(const std::string& kernel, double h, double b,
                   const std::vector<std::string>& quantities) {
  nlohmann::json k{{"type", kernel}, {"h", h}};
  if (kernel == "gaussian") k["b"] = b;
  const nlohmann::json j{{"kernel", k}, {"points", {{0.0, -1.0}}}, {"quantities", quantities}};
  Scene s = parse_scene(j);
  // "gradGamma" asks for both forms, and its particle sum is the volume one
  if (std::find(quantities.begin(), quantities.end(), "gradGamma_surface") != quantities.end())
    throw SceneError(
        "scene: quantities: gradGamma_surface is not a particle sum (it is a "
        "free-surface integral): see crosscheck");
  for (GradientForm f : s.request.gradp)
    if (!is_particle_form(f))
      throw SceneError("scene: quantities: gradp:" + gradient_form_name(f) +
                       " is not a particle sum (it has a free-surface integral): see crosscheck");
  for (DivergenceForm f : s.request.divu)
    if (!is_particle_form(f))
      throw SceneError("scene: quantities: divu:" + divergence_form_name(f) +
                       " is not a particle sum (it has a free-surface integral): see crosscheck");
  return s;
}

struct SumColumns {
  std::vector<double> gamma, p, grad_gamma;
  std::vector<std::vector<double>> gradp, divu;
};

py::dict particle_sums(const std::string& kernel, double h, double b, const InArray& x,
                       const InArray& y, const InArray& volume, const InArray& p, const InArray& u,
                       const InArray& v, const std::vector<std::string>& quantities) {
  const Scene scene = kernel_scene(kernel, h, b, quantities);
  ParticleField field = field_of(x, y, volume, p, u, v);
  const std::size_t n = field.size();
  const Request& r = scene.request;
  SumColumns c;
  c.gradp.assign(r.gradp.size(), std::vector<double>(2 * n));
  c.divu.assign(r.divu.size(), std::vector<double>(n));
  c.gamma.resize(n), c.p.resize(n), c.grad_gamma.resize(2 * n);
  {
    py::gil_scoped_release release;
    const ParticleSummation sums(std::move(field), scene.kernel);
    for (std::size_t i = 0; i < n; ++i) {
      const ParticleValues pv = sums.at_particle(i, r);
      c.gamma[i] = pv.gamma, c.p[i] = pv.p_mean;
      c.grad_gamma[2 * i] = pv.grad_gamma[0], c.grad_gamma[2 * i + 1] = pv.grad_gamma[1];
      for (std::size_t k = 0; k < pv.gradp.size(); ++k)
        c.gradp[k][2 * i] = pv.gradp[k].second[0], c.gradp[k][2 * i + 1] = pv.gradp[k].second[1];
      for (std::size_t k = 0; k < pv.divu.size(); ++k) c.divu[k][i] = pv.divu[k].second;
    }
  }
  py::dict out;
  if (r.gamma) out["Gamma"] = numpy_of(std::move(c.gamma));
  if (r.grad_gamma) out["gradGamma"] = numpy_of(std::move(c.grad_gamma), 2);
  if (r.p_mean) out["p"] = numpy_of(std::move(c.p));
  for (std::size_t k = 0; k < r.gradp.size(); ++k)
    out[py::str("gradp:" + gradient_form_name(r.gradp[k]))] = numpy_of(std::move(c.gradp[k]), 2);
  for (std::size_t k = 0; k < r.divu.size(); ++k)
    out[py::str("divu:" + divergence_form_name(r.divu[k]))] = numpy_of(std::move(c.divu[k]));
  return out;
}

/// A snapshot of the arrays; code: the code's own values by snapshot column name, n each.
Snapshot snapshot_of(ParticleField&& f, const std::map<std::string, InArray>& code) {
  Snapshot s;
  s.source = "particles";
  const std::size_t n = f.size();
  s.x = std::move(f.x), s.y = std::move(f.y), s.volume = std::move(f.volume);
  s.p = std::move(f.p), s.u = std::move(f.u), s.v = std::move(f.v);
  for (std::size_t i = 0; i < n; ++i) s.line.push_back(i + 1);  // "particles:K: particle K"
  for (const auto& [name, a] : code) {
    std::vector<double>* to = name == "gradp_x"   ? &s.gradp_x
                              : name == "gradp_y" ? &s.gradp_y
                              : name == "divu"    ? &s.divu
                              : name == "gamma"   ? &s.gamma
                                                  : nullptr;
    if (to == nullptr)
      throw std::invalid_argument("code: unknown column \"" + name +
                                  "\" (gradp_x, gradp_y, divu, gamma)");
    *to = values_of(a, "code[\"" + name + "\"]", n);
  }
  if (s.gradp_x.empty() != s.gradp_y.empty())
    throw std::invalid_argument("code: gradp_x and gradp_y go together (both or neither)");
  return s;
}

py::dict crosscheck_of(Crosscheck&& c) {
  py::dict columns;
  for (auto& col : c.columns) {
    py::dict d;
    d["continuous"] = numpy_of(std::move(col.continuous));
    d["continuous_error"] = numpy_of(std::move(col.continuous_error));
    d["particle"] = numpy_of(std::move(col.particle));
    d["exact"] = numpy_of(std::move(col.exact));
    if (!col.code.empty()) d["code"] = numpy_of(std::move(col.code));
    columns[py::str(col.spec.name)] = d;
  }
  py::dict out;
  out["columns"] = columns;
  out["depth"] = numpy_of(std::move(c.depth));
  out["h"] = c.h;
  out["delta"] = c.delta;
  out["notes"] = c.notes;
  out["converged"] = c.converged;
  return out;
}

py::dict crosscheck(const py::object& scene, const InArray& x, const InArray& y,
                    const InArray& volume, const InArray& p, const InArray& u, const InArray& v,
                    const std::map<std::string, InArray>& code) {
  const std::string text =
      py::isinstance<py::str>(scene) ? scene.cast<std::string>() : json_of(scene, "scene").dump();
  Snapshot snapshot = snapshot_of(field_of(x, y, volume, p, u, v), code);
  Crosscheck c;
  {
    py::gil_scoped_release release;
    const Scene s = crosscheck_scene(text, snapshot);
    c = run_crosscheck(snapshot, s);
  }
  return crosscheck_of(std::move(c));
}

}  // namespace

void add_particles(py::module_& m) {
  m.def("particle_sums", &particle_sums, py::arg("kernel"), py::arg("h"), py::arg("b"),
        py::arg("x"), py::arg("y"), py::arg("volume"), py::arg("p"), py::arg("u"), py::arg("v"),
        py::arg("quantities"), "the particle sums at every particle (fsq.particle_sums wraps it)");
  m.def("crosscheck", &crosscheck, py::arg("scene"), py::arg("x"), py::arg("y"), py::arg("volume"),
        py::arg("p"), py::arg("u"), py::arg("v"), py::arg("code"),
        "fsq::run_crosscheck over arrays (fsq.crosscheck wraps it)");
}

}  // namespace fsq::python
