#include "fsq/sph/walls.hpp"

#include <vector>

namespace fsq::sph {
namespace {

/// One ghost to make: the image of fluid particle i across x = cx (if mx) and y = cy (if my).
struct Image {
  Eigen::Index i;
  bool mx, my;
  double cx, cy;
};

void write_image(Cloud& c, Eigen::Index g, const Image& im, double fx, double fy,
                 const EquationOfState& eos) {
  const Eigen::Index i = im.i;
  c.x[g] = im.mx ? 2 * im.cx - c.x[i] : c.x[i];
  c.u[g] = im.mx ? -c.u[i] : c.u[i];
  c.y[g] = im.my ? 2 * im.cy - c.y[i] : c.y[i];
  c.v[g] = im.my ? -c.v[i] : c.v[i];
  c.p[g] = c.p[i] + c.rho[i] * (fx * (c.x[g] - c.x[i]) + fy * (c.y[g] - c.y[i]));
  c.rho[g] = eos.density(c.p[g]);
  c.m[g] = c.m[i];
  c.V[g] = c.m[g] / c.rho[g];
  c.gamma[g] = 1.0;  // overwritten by shepard_gamma() with the parent's
  c.parent[g] = static_cast<int>(i);
}

}  // namespace

void add_ghosts(const Walls& w, double support, double fx, double fy, const EquationOfState& eos,
                Cloud& c) {
  const Eigen::Index n = c.n_fluid;
  std::vector<Image> images;
  for (Eigen::Index i = 0; i < n; ++i) {
    bool nx = false, ny = false;
    double cx = 0, cy = 0;
    if (w.left && c.x[i] - *w.left < support) nx = true, cx = *w.left;
    if (w.right && *w.right - c.x[i] < support) nx = true, cx = *w.right;
    if (w.bottom && c.y[i] - *w.bottom < support) ny = true, cy = *w.bottom;
    if (w.top && *w.top - c.y[i] < support) ny = true, cy = *w.top;
    if (nx) images.push_back({i, true, false, cx, cy});
    if (ny) images.push_back({i, false, true, cx, cy});
    if (nx && ny) images.push_back({i, true, true, cx, cy});
  }
  c.resize(n + static_cast<Eigen::Index>(images.size()));
  for (std::size_t k = 0; k < images.size(); ++k)
    write_image(c, n + static_cast<Eigen::Index>(k), images[k], fx, fy, eos);
}

}  // namespace fsq::sph
