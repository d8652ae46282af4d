#include "fsq/sph/neighbours.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace fsq::sph {

CellList::CellList(const Array& x, const Array& y, double cell_size) : size_(cell_size) {
  x0_ = x.size() ? x.minCoeff() : 0.0;
  y0_ = y.size() ? y.minCoeff() : 0.0;
  const double wx = x.size() ? x.maxCoeff() - x0_ : 0.0, wy = y.size() ? y.maxCoeff() - y0_ : 0.0;
  if (!std::isfinite(wx) || !std::isfinite(wy))
    throw std::runtime_error("neighbour search: non-finite particle position");
  nx_ = static_cast<int>(wx / size_) + 1;
  ny_ = static_cast<int>(wy / size_) + 1;
  if (double(nx_) * double(ny_) > 1e8)
    throw std::runtime_error("neighbour search: particles spread over more than 1e8 cells");
  start_.assign(static_cast<std::size_t>(nx_) * ny_ + 1, 0);
  std::vector<int> cell(static_cast<std::size_t>(x.size()));
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    cell[i] = cell_y(y[i]) * nx_ + cell_x(x[i]);
    ++start_[cell[i] + 1];
  }
  for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
  sorted_.resize(cell.size());
  std::vector<int> fill(start_.begin(), start_.end() - 1);
  for (std::size_t i = 0; i < cell.size(); ++i) sorted_[fill[cell[i]]++] = static_cast<int>(i);
}

int CellList::cell_x(double px) const {
  return std::clamp(static_cast<int>((px - x0_) / size_), 0, nx_ - 1);
}
int CellList::cell_y(double py) const {
  return std::clamp(static_cast<int>((py - y0_) / size_), 0, ny_ - 1);
}

namespace {

template <class K>
void build_pairs_with(const Cloud& c, const K& k, PairList& pl) {
  const double d2 = k.support() * k.support();
  const CellList cells(c.x, c.y, k.support());
  const Eigen::Index n = c.n_fluid;
  pl.w0 = k.W(0.0);
  pl.offset.assign(static_cast<std::size_t>(n) + 1, 0);
  auto visit_row = [&](Eigen::Index i, auto&& on_pair) {
    cells.for_each_candidate(c.x[i], c.y[i], [&](int j) {
      const double dx = c.x[i] - c.x[j], dy = c.y[i] - c.y[j];
      const double r2 = dx * dx + dy * dy;
      if (j != i && r2 < d2) on_pair(j, r2);
    });
  };
#pragma omp parallel for schedule(static) if (n > parallel_min_rows)
  for (Eigen::Index i = 0; i < n; ++i) {
    std::int64_t count = 0;
    visit_row(i, [&](int, double) { ++count; });
    pl.offset[i + 1] = count;
  }
  for (Eigen::Index i = 0; i < n; ++i) pl.offset[i + 1] += pl.offset[i];
  pl.j.resize(static_cast<std::size_t>(pl.pairs()));
  pl.W.resize(pl.j.size());
  pl.F.resize(pl.j.size());
#pragma omp parallel for schedule(static) if (n > parallel_min_rows)
  for (Eigen::Index i = 0; i < n; ++i) {
    std::int64_t e = pl.offset[i];
    visit_row(i, [&](int j, double r2) {
      const double r = std::sqrt(r2);
      pl.j[e] = j;
      pl.W[e] = k.W(r);
      pl.F[e] = k.dW_over_r(r);
      ++e;
    });
  }
}

}  // namespace

void build_pairs(const Cloud& cloud, const AnyKernel& kernel, PairList& out) {
  std::visit([&](const auto& k) { build_pairs_with(cloud, k, out); }, kernel);
}

PairList build_pairs(const Cloud& cloud, const AnyKernel& kernel) {
  PairList pl;
  build_pairs(cloud, kernel, pl);
  return pl;
}

void shepard_gamma(const PairList& pl, Cloud& c) {
#pragma omp parallel for schedule(static) if (c.n_fluid > parallel_min_rows)
  for (Eigen::Index i = 0; i < c.n_fluid; ++i) {
    double s = pl.w0 * c.V[i];
    for (std::int64_t e = pl.offset[i]; e < pl.offset[i + 1]; ++e) s += pl.W[e] * c.V[pl.j[e]];
    c.gamma[i] = s;
  }
  // A ghost carries its parent's Gamma (mirror symmetry across the wall).
  for (Eigen::Index g = c.n_fluid; g < c.size(); ++g) c.gamma[g] = c.gamma[c.parent[g]];
}

}  // namespace fsq::sph
