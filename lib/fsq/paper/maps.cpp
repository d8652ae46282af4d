#include "fsq/paper/maps.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include "fsq/moments/support_moments.hpp"
#include "fsq/numerics/format.hpp"

namespace fsq::maps {
namespace {

std::string quote(const std::string& s) { return "\"" + s + "\""; }

/// gnuplot commands outlining the surface (drawn over both panels).
std::string outline(const Surface& s) {
  std::ostringstream o;
  if (const auto* d = std::get_if<DiscSurface>(&s)) {
    o << "  set object 1 circle at " << g17(d->centre[0]) << "," << g17(d->centre[1]) << " size "
      << g17(d->radius) << " fs empty border lc rgb '#1f4e79' lw 2.5 front\n";
  } else if (const auto* p = std::get_if<PolygonSurface>(&s)) {
    o << "  set object 1 polygon from ";
    for (std::size_t i = 0; i <= p->vertices.size(); ++i) {
      const Vec2 v = p->vertices[i % p->vertices.size()];
      o << (i ? " to " : "") << g17(v[0]) << "," << g17(v[1]);
    }
    o << " fs empty border lc rgb '#1f4e79' lw 2.5 front\n";
  }
  return o.str();
}

}  // namespace

std::vector<MapSpec> standard_maps(double b, int n) {
  const double delta = b, L = 12 * delta;
  MapSpec corner{
      "map_corner",
      "Corner of a block (interior angle 90°): Γ → 1/4 at the vertex, 1/2 along the sides",
      PolygonSurface{{{-L, -L}, {0, -L}, {0, 0}, {-L, 0}}},
      b,
      {-1.5 * delta, -1.5 * delta},
      {0.25 * delta, 0.25 * delta},
      n};
  const double R = 2 * delta;
  MapSpec drop{
      "map_drop",
      "Drop of radius R = 2δ: Γ below 1/2 on its convex surface, |∇Γ| over the whole layer",
      DiscSurface{{0, 0}, R, true},
      b,
      {-1.1 * R, -1.1 * R},
      {1.1 * R, 1.1 * R},
      n};
  return {corner, drop};
}

MapGrid evaluate(const MapSpec& spec) {
  const AnyKernel kernel = GaussianKernel(1.0, spec.b);
  const double delta = spec.b;
  MapGrid g;
  const int n = spec.n;
  for (int i = 0; i < n; ++i) {
    g.x.push_back(spec.lo[0] + (spec.hi[0] - spec.lo[0]) * i / (n - 1));
    g.y.push_back(spec.lo[1] + (spec.hi[1] - spec.lo[1]) * i / (n - 1));
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  g.gamma.assign(std::size_t(n) * n, nan);
  g.grad_gamma_norm.assign(std::size_t(n) * n, nan);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const Vec2 x{g.x[i], g.y[j]};
      if (locate(spec.surface, x, delta).kind == Location::Kind::outside) continue;
      const SupportMoments m = support_moments(kernel, spec.surface, x, {0, 1, -1}, 1e-14);
      // grad Gamma = -(mu^dW_10, mu^dW_01) (operators.hpp)
      const std::size_t k = std::size_t(j) * n + i;
      g.gamma[k] = m.W.value(0, 0);
      g.grad_gamma_norm[k] = std::hypot(m.dW.value(1, 0), m.dW.value(0, 1));
      g.worst_error =
          std::max({g.worst_error, m.W.error(0, 0), m.dW.error(1, 0), m.dW.error(0, 1)});
    }
  }
  return g;
}

std::string to_csv(const MapSpec& spec, const MapGrid& grid) {
  std::ostringstream o;
  o << "# what: " << spec.title << " (" << surface_name(spec.surface)
    << "), Gaussian kernel h = 1, b = " << spec.b << ", a " << spec.n << " x " << spec.n
    << " grid; NaN outside the fluid\n";
  o << "# how: fsq's cone decomposition (lib/fsq/moments/support_moments.hpp) at every grid point, "
       "tolerance 1e-14\n";
  o << "# command: fsq maps\n";
  o << "# precision: largest error estimate over the map "
    << format_number("%.1e", grid.worst_error) << " (absolute)\n";
  o << "x,y,Gamma,abs_gradGamma\n";
  const int n = spec.n;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const std::size_t k = std::size_t(j) * n + i;
      o << format_number("%.10g", grid.x[i]) << ',' << format_number("%.10g", grid.y[j]) << ',';
      if (std::isnan(grid.gamma[k])) {
        o << "NaN,NaN\n";
      } else {
        o << g17(grid.gamma[k]) << ',' << g17(grid.grad_gamma_norm[k]) << '\n';
      }
    }
    o << "\n";  // gnuplot: one block per row
  }
  return o.str();
}

std::string to_gnuplot(const MapSpec& spec, const std::string& data_dir) {
  std::ostringstream o;
  o << "# " << spec.name
    << ".gp, written by `fsq maps` from lib/fsq/paper/maps.cpp (edit there).\n";
  o << "# Run from its folder: gnuplot " << spec.name
    << ".gp   (or gnuplot -e \"datadir='...'; outdir='...'\" " << spec.name << ".gp)\n";
  o << "if (!exists(\"datadir\")) datadir = '" << data_dir << "'\n";
  o << "if (!exists(\"outdir\")) outdir = '.'\n";
  o << "data = datadir.'/" << spec.name << ".csv'\n";
  o << "set encoding utf8\nset datafile separator ','\n";
  o << "do for [fmt in \"png svg\"] {\n";
  o << "  if (fmt eq \"png\") { set terminal pngcairo size 1400,640 enhanced font 'DejaVu Sans,14' "
       "}"
       " else { set terminal svg size 1400,640 enhanced font 'DejaVu Sans,14' }\n";
  o << "  set output outdir.'/" << spec.name << ".'.fmt\n";
  o << "  set multiplot layout 1,2 title " << quote(spec.title) << " font ',15'\n";
  o << "  set size ratio -1\n  set xrange [" << g17(spec.lo[0]) << ":" << g17(spec.hi[0]) << "]\n";
  o << "  set yrange [" << g17(spec.lo[1]) << ":" << g17(spec.hi[1]) << "]\n";
  o << "  set xlabel 'x / h'\n  set ylabel 'y / h'\n  set tics out\n";
  o << outline(spec.surface);
  o << "  set title 'Γ (Gaussian, b = " << spec.b << ")'\n";
  o << "  set palette defined (0 '#2c7bb6', 0.5 '#ffffbf', 1 '#d7191c')\n  set cbrange [0:1]\n";
  o << "  plot data skip 5 using 1:2:3 with image notitle\n";
  o << "  set title '|∇Γ| h'\n  set palette defined (0 '#ffffff', 1 '#fdae61', 2 '#7b3294')\n  set "
       "autoscale cb\n";
  o << "  plot data skip 5 using 1:2:4 with image notitle\n";
  o << "  unset multiplot\n  set output\n}\n";
  return o.str();
}

}  // namespace fsq::maps
