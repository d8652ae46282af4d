// Particle summation on a square lattice: what an SPH code computes. Particles sit on the
// lattice of spacing dx given by Geometry::lattice_origin (flat surface: a column through x, rows
// at y = -(k + 1/2) dx, so the surface lies on cell faces), each with volume dx^2; the integral
// over Omega* becomes the sum over the particles inside it. The setting is h/dx (1.33 is the
// usual SPH ratio; finer lattices converge to the continuous integral).
//
// C forms: Gamma(x*) is the discrete Gamma_j = sum_m W(|x_j - x_m|) dx^2 at each particle j and
// Gamma(x) the same sum at x (nothing continuous is used). An SPH step computes every Gamma_j once
// and shares it among the particle's neighbours, so the amortised cost of one C evaluation is the
// operator sum plus one Gamma_j sum: each call does exactly that (the Gamma_j of all particles
// are kept between calls for one point and spacing, built by MethodInfo::prepare before timing).
//
// div u full: the free-surface piece by the midpoint rule at spacing ~dx along the surface (an SPH
// code has no such term; here it keeps the comparison on the same integral).
#include <algorithm>
#include <cmath>
#include <vector>

#include "baselines.hpp"

namespace fsq::bench {
namespace {

struct Lattice {
  double dx;
  std::array<double, 2> origin;
  /// particles of the fluid lattice within the support of the point c
  std::vector<std::array<double, 2>> around(const Geometry& g, std::array<double, 2> c) const {
    const double delta = g.support();
    std::vector<std::array<double, 2>> out;
    const auto lo_i = static_cast<long>(std::floor((c[0] - delta - origin[0]) / dx));
    const auto hi_i = static_cast<long>(std::ceil((c[0] + delta - origin[0]) / dx));
    const auto lo_k = static_cast<long>(std::floor((c[1] - delta - origin[1]) / dx));
    const auto hi_k = static_cast<long>(std::ceil((c[1] + delta - origin[1]) / dx));
    for (long k = lo_k; k <= hi_k; ++k)
      for (long i = lo_i; i <= hi_i; ++i) {
        const double x = origin[0] + static_cast<double>(i) * dx,
                     y = origin[1] + static_cast<double>(k) * dx;
        const double ex = x - c[0], ey = y - c[1];
        if (ex * ex + ey * ey < delta * delta && g.fluid(x, y)) out.push_back({x, y});
      }
    return out;
  }
};

double discrete_gamma(const Problem& p, const Lattice& lat, std::array<double, 2> c) {
  double sum = 0.0;
  for (const auto& xm : lat.around(p.geometry(), c)) {
    const double r = std::hypot(xm[0] - c[0], xm[1] - c[1]);
    sum += std::visit([r](const auto& k) { return k.W(r); }, p.kernel());
  }
  return sum * lat.dx * lat.dx;
}

/// The Gamma_j of the particles around one point, kept between calls (see the header).
struct GammaCache {
  std::array<double, 2> x{};
  double dx = 0.0, h = 0.0;
  double gamma_x = 1.0;
  std::vector<double> gamma_j;
};

Lattice lattice(const Problem& p, double h_over_dx) {
  const double h = std::visit([](const auto& k) { return k.h(); }, p.kernel());
  return {h / h_over_dx, p.geometry().lattice_origin(h / h_over_dx)};
}

/// The Gamma_j of the particles around p's point on this lattice (built on first use).
GammaCache& gamma_cache(const Problem& p, const Lattice& lat,
                        const std::vector<std::array<double, 2>>& particles) {
  static thread_local std::vector<GammaCache> caches;  // a few points and spacings
  const auto x = p.geometry().point();
  const double h = std::visit([](const auto& k) { return k.h(); }, p.kernel());
  for (auto& c : caches)
    if (c.x == x && c.dx == lat.dx && c.h == h && c.gamma_j.size() == particles.size()) return c;
  if (caches.size() >= 16) caches.erase(caches.begin());
  GammaCache c{x, lat.dx, h, discrete_gamma(p, lat, x), {}};
  for (const auto& xj : particles) c.gamma_j.push_back(discrete_gamma(p, lat, xj));
  caches.push_back(std::move(c));
  return caches.back();
}

Estimate lattice_sum(const Problem& p, double h_over_dx) {
  const Geometry& g = p.geometry();
  const Lattice lat = lattice(p, h_over_dx);
  const auto particles = lat.around(g, g.point());
  const double v = lat.dx * lat.dx;
  Estimate e;
  const bool cform = needs_gamma_star(p.quantity());
  GammaCache* found = nullptr;
  if (cform) {
    found = &gamma_cache(p, lat, particles);
    GammaCache& cache = *found;
    // the amortised share of an SPH step: one Gamma_j sum per evaluation (same value as cached)
    const std::size_t j = particles.size() / 2;
    cache.gamma_j[j] = discrete_gamma(p, lat, particles[j]);
    e.evaluations += static_cast<long>(lat.around(g, particles[j]).size());
  }
  double out[2];
  for (std::size_t j = 0; j < particles.size(); ++j) {
    p.volume_with(particles[j][0], particles[j][1], cform ? found->gamma_j[j] : 1.0,
                  cform ? found->gamma_x : 1.0, out);
    for (int c = 0; c < p.components(); ++c) e.value[c] += out[c] * v;
  }
  e.evaluations += static_cast<long>(particles.size());
  if (p.has_surface()) {
    const SurfacePiece s = *g.surface();
    const auto n = static_cast<long>(std::ceil((s.t1 - s.t0) / lat.dx));
    const double dt = (s.t1 - s.t0) / static_cast<double>(n);
    for (long i = 0; i < n; ++i) {
      double xs[2], normal[2], speed;
      s.at(s.t0 + (static_cast<double>(i) + 0.5) * dt, xs, normal, &speed);
      p.surface(xs, normal, out);
      e.value[0] += out[0] * speed * dt;
    }
    e.evaluations += n;
  }
  return e;
}

}  // namespace

MethodInfo particle_lattice_method() {
  MethodInfo m{
      "particle_lattice",      "h/dx",    "particle summation on a square lattice, volumes dx^2",
      {1.33, 2, 4, 8, 16, 32}, {1.33, 4}, lattice_sum};
  m.own_gamma_star = true;
  m.prepare = [](const Problem& p, double h_over_dx) {
    if (!needs_gamma_star(p.quantity())) return;
    const Lattice lat = lattice(p, h_over_dx);
    gamma_cache(p, lat, lat.around(p.geometry(), p.geometry().point()));
  };
  return m;
}

}  // namespace fsq::bench
